#!/bin/sh
# The main commands under valgrind memcheck on a short scenario: no invalid access, no leak
# "definitely lost" (third-party process state suppressed in tests/sanitizers/valgrind.supp).
# Usage: test_valgrind.sh TAXISIM SOURCE_DIR
SUITE=valgrind
. "$(dirname "$0")/common.sh" "$@"
lc="$src/scenarios/lane_change_heavy_fwd.ini"
vg() {
  name=$1
  shift
  valgrind -q --leak-check=full --errors-for-leak-kinds=definite --error-exitcode=99 \
    --suppressions="$src/tests/sanitizers/valgrind.supp" "$@" >"$tmp/out" 2>"$tmp/vg"
  rc=$?
  if [ $rc -eq 99 ] || grep -q '^==[0-9]*== ' "$tmp/vg"; then
    fail=$((fail + 1))
    echo "FAIL: $name under valgrind (exit $rc)"
    head -n 40 "$tmp/vg"
  else
    pass=$((pass + 1))
  fi
}
vg "simulate" "$bin" simulate "$lc" -o "$tmp/s.csv" --summary "$tmp/s.json"
vg "run with frames and video" "$bin" run "$lc" -o "$tmp/r" --width 64 --height 36 --fps 10 --end 0.5 --quiet
f="$tmp/r/lane_change_heavy_fwd/frames"
vg "diff of two frames" "$bin" diff "$f/frame_000000.png" "$f/frame_000005.png" --diff-out "$tmp/d.png"
vg "diff of folders" "$bin" diff "$f" "$f" --threads 2
vg "bad input" "$bin" simulate "$src/tests/golden/metadata.json"
printf '[sweep]\nname = vg\nbase = %s\nseed = 5\nruns = 2\n[vary]\nscenario.duration = 5\naircraft.mass = 50000, 60000\ninitial.vx = normal(5, 5)\ncontrols.steering = shift uniform(-1, 1)\n' "$lc" >"$tmp/vg.ini"
vg "sweep on 2 threads, a failed case" "$bin" sweep "$tmp/vg.ini" -o "$tmp/sw" -j 2
vg "sweep merge" "$bin" sweep merge "$tmp/sw/vg"
vg "plot --sweep" "$bin" plot --sweep "$tmp/sw/vg/results.csv" --x aircraft.mass --y initial.vx --metric final.y_m -o "$tmp/sp" --width 160 --height 160
finish
