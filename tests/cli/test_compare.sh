#!/bin/sh
# --compare: the four lane changes in one video. The frame count is that of the longest case;
# a golden frame (through taxisim diff); bad uses exit 2. TAXISIM_UPDATE_GOLDENS=1 rewrites the golden.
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
finish
