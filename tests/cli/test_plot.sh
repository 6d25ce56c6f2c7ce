#!/bin/sh
# taxisim plot: every figure, at the size asked for, valid PNG; one figure against its golden
# (taxisim diff); bad options exit 2. TAXISIM_UPDATE_GOLDENS=1 rewrites the golden.
# Usage: test_plot.sh TAXISIM SOURCE_DIR
SUITE=plot
. "$(dirname "$0")/common.sh" "$@"
g="$src/tests/golden/plot"
size() { od -An -tu1 -j16 -N8 "$1" | awk '{ printf "%dx%d", $3 * 256 + $4, $7 * 256 + $8 }'; }
"$bin" plot "$src"/scenarios/lane_change_*.ini -o "$tmp/p" --width 640 --height 400 >/dev/null
check "plot: exit 0" $?
for f in vx vy r psi xy delta alpha_n alpha_l alpha_r; do
  [ -s "$tmp/p/$f.png" ] && pngcheck -q "$tmp/p/$f.png" >/dev/null && [ "$(size "$tmp/p/$f.png")" = 640x400 ]
  check "$f.png: a 640x400 PNG" $?
done
if [ "${TAXISIM_UPDATE_GOLDENS:-0}" = 1 ]; then
  update_golden "$tmp/p/r.png" "$g/r_640x400.png"
fi
"$bin" diff "$g/r_640x400.png" "$tmp/p/r.png" --max-diff-ratio 0.0005 --quiet >/dev/null; check "r.png matches its golden" $?
"$bin" plot "$src/scenarios/takeoff_validation.ini" -o "$tmp/q" --width 100 2>/dev/null; [ $? -eq 2 ]; check "--width 100: exit 2" $?
"$bin" plot "$src/scenarios/takeoff_validation.ini" 2>/dev/null; [ $? -eq 2 ]; check "no -o: exit 2" $?
"$bin" plot "$src/tests/golden/metadata.json" -o "$tmp/q" 2>/dev/null; [ $? -eq 2 ] && [ ! -e "$tmp/q" ]; check "bad scenario: exit 2, nothing written" $?
finish
