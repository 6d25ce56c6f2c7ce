#!/bin/sh
# --compare: the four lane changes in one video. The frame count is that of the longest case;
# a golden frame (through taxisim diff); --layout overlay is the default's frame; --layout grid: the
# four lane changes in a 2 x 2 grid at 1280x720, a golden frame at 12 s; bad uses exit 2.
# TAXISIM_UPDATE_GOLDENS=1 rewrites the goldens.
# Usage: test_compare.sh TAXISIM SOURCE_DIR
SUITE=compare
. "$(dirname "$0")/common.sh" "$@"
g="$src/tests/golden/compare"
sed 's/^duration = .*/duration = 20/; s/^name = .*/name = short_case/' "$src/scenarios/lane_change_light_fwd.ini" >"$tmp/short.ini"
"$bin" run "$src"/scenarios/lane_change_*.ini "$tmp/short.ini" --compare -o "$tmp/c" --width 320 --height 180 --fps 1 \
  --title-card 0 --charts vx,r --quiet
check "compare run: exit 0" $?
[ "$(ls "$tmp/c/compare/frames" | wc -l)" -eq 31 ]; check "frames of the longest case (30 s at 1 fps + 1)" $?
[ "$(ffprobe -v error -count_frames -show_entries stream=nb_read_frames -of csv=p=0 "$tmp/c/compare/compare.mp4")" = 31 ]
check "one video, 31 frames" $?
for n in lane_change_heavy_fwd lane_change_light_rwd short_case; do
  [ -s "$tmp/c/$n/trajectory.csv" ]; check "$n: its own trajectory" $?
done
if [ "${TAXISIM_UPDATE_GOLDENS:-0}" = 1 ]; then
  update_golden "$tmp/c/compare/frames/frame_000010.png" "$g/five_cases_t10.png"
fi
"$bin" diff "$g/five_cases_t10.png" "$tmp/c/compare/frames/frame_000010.png" --max-diff-ratio 0.0005 --quiet >/dev/null
check "compare frame at 10 s matches its golden" $?
"$bin" run "$src/scenarios/lane_change_heavy_fwd.ini" --compare -o "$tmp/bad" --quiet 2>"$tmp/err"
[ $? -eq 2 ] && grep -q "takes 2 to 6 scenarios" "$tmp/err" && [ ! -e "$tmp/bad" ]; check "one scenario: exit 2" $?
# --layout overlay is today's view, pixel for pixel
"$bin" run "$src"/scenarios/lane_change_*.ini "$tmp/short.ini" --compare --layout overlay -o "$tmp/ov" --width 320 \
  --height 180 --fps 1 --start 10 --end 10 --title-card 0 --charts vx,r --quiet 2>/dev/null
check "--layout overlay: exit 0" $?
"$bin" diff "$g/five_cases_t10.png" "$tmp/ov/compare/frames/frame_000000.png" --threshold 0 --quiet >/dev/null
check "--layout overlay is the default's frame" $?
# --layout grid: the four lane changes, each in its tile
"$bin" run "$src"/scenarios/lane_change_*.ini --compare --layout grid -o "$tmp/grid" --width 1280 --height 720 --fps 1 \
  --start 12 --end 12 --charts vx,r --no-video --quiet 2>/dev/null
check "--layout grid: exit 0" $?
if [ "${TAXISIM_UPDATE_GOLDENS:-0}" = 1 ]; then
  update_golden "$tmp/grid/compare/frames/frame_000000.png" "$g/grid_four_lane_changes_1280x720_t12.png"
fi
"$bin" diff "$g/grid_four_lane_changes_1280x720_t12.png" "$tmp/grid/compare/frames/frame_000000.png" \
  --max-diff-ratio 0.0005 --quiet >/dev/null
check "grid frame at 12 s matches its golden" $?
# --layout: only with --compare, and only its two names
for bad in "--layout grid" "--layout overlay"; do
  "$bin" run "$src/scenarios/lane_change_heavy_fwd.ini" $bad -o "$tmp/bad" --quiet 2>"$tmp/err"
  [ $? -eq 2 ] && grep -q "add --compare" "$tmp/err" && [ ! -e "$tmp/bad" ]; check "$bad without --compare: exit 2" $?
done
"$bin" run "$src"/scenarios/lane_change_heavy_*.ini --compare --layout tiles -o "$tmp/bad" --quiet 2>"$tmp/err"
[ $? -eq 2 ] && grep -q "overlay" "$tmp/err" && [ ! -e "$tmp/bad" ]; check "--layout tiles: exit 2" $?
"$bin" run "$src"/scenarios/lane_change_heavy_*.ini --compare --layout grid --camera follow -o "$tmp/bad" --quiet \
  2>"$tmp/err"
[ $? -eq 2 ] && grep -q "overview camera" "$tmp/err" && [ ! -e "$tmp/bad" ]; check "--layout grid --camera follow: exit 2" $?
# one ground for all the cases: a case on an [airport] beside one on the generated runway (either
# order, either layout) would be drawn on the wrong pavement
for order in "lane_change_heavy_fwd taxiway_90_fillet" "taxiway_90_fillet lane_change_heavy_fwd"; do
  for layout in overlay grid; do
    set -- $order
    "$bin" run "$src/scenarios/$1.ini" "$src/scenarios/$2.ini" --compare --layout $layout -o "$tmp/bad" --quiet 2>"$tmp/err"
    [ $? -eq 2 ] && grep -q "are not on the same pavement (\[airport\] file = " "$tmp/err" && [ ! -e "$tmp/bad" ]
    check "--compare $1 + $2, $layout: exit 2, not on the same pavement" $?
  done
done
{ cat "$src/scenarios/lane_change_heavy_rwd.ini"; printf '\n[render]\nthreshold_behind = 400\n'; } >"$tmp/other_runway.ini"
"$bin" run "$src/scenarios/lane_change_heavy_fwd.ini" "$tmp/other_runway.ini" --assets "$src/assets" --compare \
  -o "$tmp/bad" --quiet 2>"$tmp/err"
[ $? -eq 2 ] && grep -q "start on different runways" "$tmp/err" && [ ! -e "$tmp/bad" ]
check "--compare of cases on different generated runways: exit 2" $?
sed 's/^heading = 183$/heading = 90/' "$src/scenarios/lane_change_heavy_rwd.ini" >"$tmp/other_place.ini"
grep -q '^heading = 90$' "$tmp/other_place.ini" && "$bin" run "$src/scenarios/lane_change_heavy_fwd.ini" "$tmp/other_place.ini" \
  --assets "$src/assets" --compare -o "$tmp/bad" --quiet 2>"$tmp/err"
[ $? -eq 2 ] && grep -q "their \[location\] differs" "$tmp/err" && [ ! -e "$tmp/bad" ]
check "--compare of cases at two [location]s: exit 2" $?
finish
