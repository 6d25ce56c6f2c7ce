#!/bin/sh
# The layout's golden set (issue 16): the follow, overview and compare views at 640x360, 1280x720
# and 1920x1080 with strip charts, captions and cards, compared through taxisim diff. For each view
# and size: the title card at t = 0 and, at t = 10 s, the caption "steering reverses to -10 deg"
# with the end card; the compare view at t = 0 and at 25 s, after its 20 s case has ended (greyed).
# TAXISIM_UPDATE_GOLDENS=1 rewrites tests/golden/layout/.
# Usage: test_layout_goldens.sh TAXISIM SOURCE_DIR
SUITE=layout_goldens
. "$(dirname "$0")/common.sh" "$@"
g="$src/tests/golden/layout"
lc="$src/scenarios/lane_change_heavy_fwd.ini"
sed 's/^duration = .*/duration = 20/; s/^name = .*/name = short_case/; /^\[captions\]/,$d' "$src/scenarios/lane_change_light_rwd.ini" >"$tmp/short.ini"
for size in 640x360 1280x720 1920x1080; do
  w=${size%x*}; h=${size#*x}
  for view in follow overview compare; do
    o="$tmp/$view$size"
    case $view in
      compare) "$bin" run "$lc" "$tmp/short.ini" --compare -o "$o" --width "$w" --height "$h" --fps 1 \
                 --charts vx,r --no-video --quiet 2>/dev/null; d="$o/compare/frames" ;;
      *) "$bin" run "$lc" -o "$o" --camera "$view" --width "$w" --height "$h" --fps 1 --end 10 --end-card 2 \
           --charts vx,r,delta --no-video --quiet; d="$o/lane_change_heavy_fwd/frames" ;;
    esac
    check "$view $size: exit 0" $?
    late=10; [ $view = compare ] && late=25
    for k in 0 $late; do
      f="$d/frame_0000$(printf %02d $k).png"
      check_golden "$view $size t $k s" "$f" "$g/${view}_${size}_t$(printf %02d $k).png"
    done
  done
done
finish
