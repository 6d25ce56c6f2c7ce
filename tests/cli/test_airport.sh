#!/bin/sh
# [airport] and [pilot] end to end: a bad GeoJSON file exits 2 naming the scenario line, the file
# and the feature, with nothing written; a good one gives margin columns with numbers, the summary's
# pavement, clearance_min_m and path, and plot's swept.png.
# Usage: test_airport.sh TAXISIM SOURCE_DIR
SUITE=airport
. "$(dirname "$0")/common.sh" "$@"

sed -e "s#^file = .*#file = bad.geojson#" "$src/scenarios/taxiway_90_fillet.ini" > "$tmp/bad.ini"
printf '{"type":"FeatureCollection","features":[{"type":"Feature","properties":{"aeroway":"taxiway","ref":"K"},"geometry":{"type":"LineString","coordinates":[[10,45],[10.001,45]]}}]}' > "$tmp/bad.geojson"
"$bin" simulate "$tmp/bad.ini" -o "$tmp/bad.csv" --summary "$tmp/bad.json" 2>"$tmp/err"
[ $? -eq 2 ]; check "bad GeoJSON: exit 2" $?
grep -q "bad.ini:[0-9]*: \[airport\] file = bad.geojson: .*bad.geojson: feature 1 (aeroway=taxiway ref=K): a centreline (LineString) needs width" "$tmp/err"
check "bad GeoJSON: names the line, the file and the feature" $?
[ ! -e "$tmp/bad.csv" ] && [ ! -e "$tmp/bad.json" ]; check "bad GeoJSON: nothing written" $?

printf 'not json' > "$tmp/bad.geojson"
"$bin" simulate "$tmp/bad.ini" -o "$tmp/bad.csv" 2>"$tmp/err"
[ $? -eq 2 ] && grep -q "not valid JSON" "$tmp/err"; check "not JSON: exit 2" $?

"$bin" simulate "$src/scenarios/taxiway_90_fillet.ini" -o "$tmp/ok.csv" --summary "$tmp/ok.json" 2>"$tmp/err"
[ $? -eq 0 ]; check "airport scenario: exit 0" $?
head -n 1 "$tmp/ok.csv" | grep -q ',margin_n_m,margin_l_m,margin_r_m,clear_wl_m,clear_wr_m,clear_nose_m,clear_tail_m,xtrack_nose_m,xtrack_main_m$'
check "CSV: the appended columns" $?
[ "$(tail -n 1 "$tmp/ok.csv" | grep -c nan)" -eq 0 ]; check "CSV: margins and cross-track are numbers" $?
grep -q '"min_margin_m"' "$tmp/ok.json" && grep -q '"excursions":	\[\]' "$tmp/ok.json" \
  && grep -q '"clearance_min_m":	{' "$tmp/ok.json" && grep -q '"max_cross_track_m"' "$tmp/ok.json"
check "summary: pavement, clearance_min_m, path" $?

"$bin" simulate "$src/scenarios/lane_change_heavy_fwd.ini" --summary "$tmp/lc.json" > "$tmp/lc.csv" 2>"$tmp/err"
grep -q '"left_pavement":	true' "$tmp/lc.json" && grep -q '"gear":	"nose"' "$tmp/lc.json" \
  && grep -q '"clearance_min_m":	null' "$tmp/lc.json" && grep -q '"path":	null' "$tmp/lc.json"
check "no [airport]: margins against the generated runway (the lane change leaves it), no clearances, path null" $?

"$bin" plot "$src/scenarios/taxiway_90_fillet.ini" -o "$tmp/plots" --width 400 --height 300 >"$tmp/out" 2>"$tmp/err"
[ $? -eq 0 ] && [ -s "$tmp/plots/swept.png" ] && grep -q 'alpha_r.png, swept.png)$' "$tmp/out"; check "plot: swept.png, and the message says so" $?
"$bin" plot "$src/scenarios/lane_change_heavy_fwd.ini" -o "$tmp/plots2" --width 400 --height 300 >"$tmp/out" 2>"$tmp/err"
[ ! -e "$tmp/plots2/swept.png" ] && [ "$(grep -c swept "$tmp/out")" -eq 0 ]; check "plot without [airport]: no swept.png, none in the message" $?
finish
