#!/bin/sh
# taxisim plot: every figure, at the size asked for, valid PNG; one figure against its golden
# (taxisim diff); bad options exit 2. TAXISIM_UPDATE_GOLDENS=1 rewrites the golden.
# Usage: test_plot.sh TAXISIM SOURCE_DIR
SUITE=plot
. "$(dirname "$0")/common.sh" "$@"
g="$src/tests/golden/plot"
size() { od -An -tu1 -j16 -N8 "$1" | awk '{ printf "%dx%d", $3 * 256 + $4, $7 * 256 + $8 }'; }
"$bin" plot "$src"/scenarios/lane_change_*.ini -o "$tmp/p" --width 640 --height 400 >"$tmp/p.out"
check "plot: exit 0" $?
# the message names the files written, each of which exists, and no others
names=$(sed -n 's/^plot: [^ ]* (\(.*\))$/\1/p' "$tmp/p.out" | tr -d ' ' | tr ',' ' ')
ok=0; [ -n "$names" ] || ok=1
for f in $names; do [ -s "$tmp/p/$f" ] || ok=1; done
[ "$(echo $names | wc -w)" -eq "$(ls "$tmp/p" | wc -l)" ] || ok=1
check "plot: the message lists exactly the files written ($names)" $ok
for f in vx vy r psi xy delta alpha_n alpha_l alpha_r; do
  [ -s "$tmp/p/$f.png" ] && pngcheck -q "$tmp/p/$f.png" >/dev/null && [ "$(size "$tmp/p/$f.png")" = 640x400 ]
  check "$f.png: a 640x400 PNG" $?
done
check_golden "r.png" "$tmp/p/r.png" "$g/r_640x400.png"
"$bin" plot "$src/scenarios/takeoff_validation.ini" -o "$tmp/q" --width 100 2>/dev/null; [ $? -eq 2 ]; check "--width 100: exit 2" $?
"$bin" plot "$src/scenarios/takeoff_validation.ini" 2>/dev/null; [ $? -eq 2 ]; check "no -o: exit 2" $?
"$bin" plot "$src/tests/golden/metadata.json" -o "$tmp/q" 2>/dev/null; [ $? -eq 2 ] && [ ! -e "$tmp/q" ]; check "bad scenario: exit 2, nothing written" $?
# plot --sweep: a results.csv as a heat map (against its golden) and as a line with its spread
r="$tmp/sw/results.csv"
mkdir -p "$tmp/sw"
{
  echo 'case,environment.wind_speed_mps,aircraft.cg_pct,peaks.abs_r_degps,excursion,error'
  k=0
  for w in 0 5 10 15; do for cg in 21 28 36; do for run in 1 2 3; do
    echo "$k,$w,$cg,$(( w * w / 5 + cg + run )).5,$(( (w + run) > 12 )),"; k=$((k + 1))
  done; done; done
  echo "$k,15,36,,,\"integration failed, \"\"t = 3 s\"\"\""
} >"$r"
"$bin" plot --sweep "$r" --x environment.wind_speed --y aircraft.cg --metric peaks.abs_r_degps --width 640 --height 400 >"$tmp/sw.out"
check "plot --sweep heat map: exit 0" $?
hm="$tmp/sw/peaks.abs_r_degps_by_environment.wind_speed_and_aircraft.cg.png"
grep -q "(36 cases; 1 left out: an error" "$tmp/sw.out"; check "plot --sweep: says what it left out" $?
pngcheck -q "$hm" >/dev/null && [ "$(size "$hm")" = 640x400 ]; check "plot --sweep: a 640x400 PNG beside results.csv" $?
check_golden "heat map" "$hm" "$g/sweep_heatmap_640x400.png"
"$bin" plot --sweep "$r" --x environment.wind_speed_mps --metric excursion -o "$tmp/swl" --width 640 --height 400 >/dev/null
check "plot --sweep line (a flag: its probability): exit 0" $?
pngcheck -q "$tmp/swl/excursion_by_environment.wind_speed_mps.png" >/dev/null; check "plot --sweep line: a PNG in -o" $?
"$bin" plot --sweep "$r" --x wind --metric excursion -o "$tmp/swq" 2>"$tmp/err"; [ $? -eq 2 ] && [ ! -e "$tmp/swq" ]
check "plot --sweep unknown column: exit 2, nothing written" $?
grep -q -- "--x wind: no such column in .*; its columns: environment.wind_speed_mps, aircraft.cg_pct" "$tmp/err"; check "unknown column: the columns listed" $?
"$bin" plot --sweep "$r" --metric excursion 2>/dev/null; [ $? -eq 2 ]; check "plot --sweep without --x: exit 2" $?
"$bin" plot --sweep "$r" "$src/scenarios/rto_dry.ini" --x a --metric b 2>/dev/null; [ $? -eq 2 ]; check "plot --sweep with a scenario: exit 2" $?
"$bin" plot "$src/scenarios/rto_dry.ini" -o "$tmp/swz" --metric b 2>/dev/null; [ $? -eq 2 ] && [ ! -e "$tmp/swz" ]; check "--metric without --sweep: exit 2" $?
"$bin" plot --sweep "$tmp/none.csv" --x a --metric b 2>/dev/null; [ $? -eq 2 ]; check "plot --sweep missing file: exit 2" $?
finish
