#!/bin/sh
# Physics III frames (issue 13) at 640x360, 1280x720 and 1920x1080, compared through taxisim diff:
# the 25 kt crosswind take-off at t = 20 s in aviation units with the rudder and sideslip charts
# (the wind panel under the north arrow, the rudder and pedals in the telemetry), and the engine
# failure at t = 5 s (the left engine red and crossed, its thrust "failed", the castering nose
# wheel). TAXISIM_UPDATE_GOLDENS=1 rewrites tests/golden/physics3/.
# Usage: test_physics3_goldens.sh TAXISIM SOURCE_DIR
SUITE=physics3_goldens
. "$(dirname "$0")/common.sh" "$@"
g="$src/tests/golden/physics3"
for size in 640x360 1280x720 1920x1080; do
  w=${size%x*}; h=${size#*x}
  for case in crosswind engine_failure; do
    o="$tmp/$case$size"
    case $case in
      crosswind) name=crosswind_takeoff_25kt; at=20
        "$bin" run "$src/scenarios/$name.ini" -o "$o" --width "$w" --height "$h" --fps 1 --start $at --end $at \
          --units aviation --charts vx,rudder,beta --no-video --quiet ;;
      engine_failure) name=engine_failure_takeoff; at=5
        "$bin" run "$src/scenarios/$name.ini" -o "$o" --width "$w" --height "$h" --fps 1 --start $at --end $at \
          --no-video --quiet ;;
    esac
    check "$case $size: exit 0" $?
    f="$o/$name/frames/frame_000000.png"
    check_golden "$case $size t $at s" "$f" "$g/${case}_${size}_t$(printf %02d $at).png"
  done
done
finish
