#!/bin/sh
# taxisim diff end to end: files, folders, videos, exit codes, messages, JSON, diff images.
# Usage: test_diff.sh TAXISIM SOURCE_DIR
SUITE=diff
. "$(dirname "$0")/common.sh" "$@"
status() { "$@" >"$tmp/out" 2>"$tmp/err"; echo $?; }

g="$src/tests/golden/lane_change_heavy_fwd"
[ "$(status "$bin" diff "$g/follow_t07.png" "$g/follow_t07.png")" -eq 0 ]; check "same file: exit 0" $?
grep -q "0 of 57600 pixels differ" "$tmp/out"; check "same file: 0 pixels" $?
[ "$(status "$bin" diff "$g/follow_t07.png" "$g/follow_north_t07.png" --diff-out "$tmp/d.png")" -eq 1 ]; check "different: exit 1" $?
grep -q "DIFFERENT" "$tmp/out" && grep -q "box x" "$tmp/out" && grep -q "PSNR" "$tmp/out"; check "report: box and PSNR" $?
pngcheck -q "$tmp/d.png" >/dev/null; check "diff image written" $?
n=$(sed -n 's/.*: \([0-9]*\) of 57600 pixels differ.*/\1/p' "$tmp/out")
[ "$(status "$bin" diff "$g/follow_t07.png" "$g/follow_north_t07.png" --max-diff-pixels "$n")" -eq 0 ]; check "--max-diff-pixels at the count passes" $?
[ "$(status "$bin" diff "$g/follow_t07.png" "$g/follow_north_t07.png" --max-diff-ratio 1)" -eq 0 ]; check "--max-diff-ratio 1 passes" $?
[ "$(status "$bin" diff "$g/follow_t07.png" "$g/follow_north_t07.png" --json)" -eq 1 ]; check "--json exit 1" $?
grep -q '"diff_pixels":' "$tmp/out" && grep -q '"bbox":' "$tmp/out" && grep -q '"result":	"different"' "$tmp/out"
check "--json fields" $?

# errors: exit 2 with a message
[ "$(status "$bin" diff "$g/follow_t07.png" "$src/tests/golden/metadata.json")" -eq 2 ]; check "not a PNG: exit 2" $?
grep -q "metadata.json: not a PNG file" "$tmp/err"; check "not a PNG message" $?
[ "$(status "$bin" diff "$g/follow_t07.png" "$tmp/none.png")" -eq 2 ]; check "missing file: exit 2" $?
grep -q "none.png: No such file or directory" "$tmp/err"; check "missing file message" $?
"$bin" run "$src/scenarios/lane_change_heavy_fwd.ini" -o "$tmp/r" --width 160 --height 90 --fps 5 --end 2 --quiet
[ "$(status "$bin" diff "$g/follow_t07.png" "$tmp/r/lane_change_heavy_fwd/frames/frame_000000.png")" -eq 2 ]; check "sizes differ: exit 2" $?
grep -q "is 320x180, .* is 160x90" "$tmp/err"; check "sizes message names both" $?
mkdir "$tmp/empty"
[ "$(status "$bin" diff "$tmp/empty" "$tmp/r/lane_change_heavy_fwd/frames")" -eq 2 ]; check "empty folder: exit 2" $?
grep -q "no PNG files in the folder" "$tmp/err"; check "empty folder message" $?
[ "$(status "$bin" diff "$tmp/empty" "$g/follow_t07.png")" -eq 2 ]; check "folder against file: exit 2" $?
[ "$(status "$bin" diff "$g/follow_t07.png" "$g/follow_t07.png" --threshold 2)" -eq 2 ]; check "bad threshold: exit 2" $?

# folders: paired by name, missing and extra reported
f="$tmp/r/lane_change_heavy_fwd/frames"
cp -r "$f" "$tmp/same"
[ "$(status "$bin" diff "$f" "$tmp/same")" -eq 0 ]; check "same folders: exit 0" $?
grep -q "11 pairs compared: 0 differ, 0 missing in B, 0 extra in B" "$tmp/out"; check "folder summary" $?
cp -r "$f" "$tmp/changed"
rm "$tmp/changed/frame_000003.png"
cp "$f/frame_000001.png" "$tmp/changed/frame_000002.png"
cp "$f/frame_000001.png" "$tmp/changed/frame_000099.png"
[ "$(status "$bin" diff "$f" "$tmp/changed" --diff-out "$tmp/dd" --threads 3)" -eq 1 ]; check "changed folders: exit 1" $?
grep -q "frame_000003.png: missing in" "$tmp/out" && grep -q "frame_000099.png: extra in" "$tmp/out"; check "missing and extra named" $?
grep -q "frame_000002.png: .*DIFFERENT" "$tmp/out"; check "the changed frame found" $?
grep -q "10 pairs compared: 1 differ, 1 missing in B, 1 extra in B" "$tmp/out"; check "folder summary counts (11 frames, 1 missing)" $?
[ "$(ls "$tmp/dd")" = "frame_000002.png" ]; check "diff images for the differing pairs" $?

# videos: decoded frame by frame
"$bin" run "$src/scenarios/lane_change_heavy_fwd.ini" -o "$tmp/v1" --width 160 --height 90 --fps 5 --end 2 --no-frames --quiet
"$bin" run "$src/scenarios/lane_change_heavy_fwd.ini" -o "$tmp/v2" --width 160 --height 90 --fps 5 --end 2 --no-frames --quiet
"$bin" run "$src/scenarios/lane_change_light_rwd.ini" -o "$tmp/v3" --width 160 --height 90 --fps 5 --end 2.4 --no-frames --quiet
[ "$(status "$bin" diff "$tmp/v1/lane_change_heavy_fwd/lane_change_heavy_fwd.mp4" "$tmp/v2/lane_change_heavy_fwd/lane_change_heavy_fwd.mp4")" -eq 0 ]
check "same videos: exit 0" $?
grep -q "11 pairs compared: 0 differ" "$tmp/out"; check "video summary" $?
[ "$(status "$bin" diff "$tmp/v1/lane_change_heavy_fwd/lane_change_heavy_fwd.mp4" "$tmp/v3/lane_change_light_rwd/lane_change_light_rwd.mp4")" -eq 1 ]
check "different videos: exit 1" $?
grep -q "frame_000011: extra in" "$tmp/out"; check "the longer video's extra frames reported" $?

# video error paths: a decode that could not see every frame never passes, and no ffmpeg is left
v1="$tmp/v1/lane_change_heavy_fwd/lane_change_heavy_fwd.mp4"
v2="$tmp/v2/lane_change_heavy_fwd/lane_change_heavy_fwd.mp4"
printf '#!/bin/sh\nhead -c 1000 /dev/zero\n' >"$tmp/short-ffmpeg"   # half a frame, then a clean exit
chmod +x "$tmp/short-ffmpeg"
[ "$(status env TAXISIM_FFMPEG="$tmp/short-ffmpeg" "$bin" diff "$v1" "$v2")" -eq 2 ]; check "a cut-short frame: exit 2, not a pass" $?
grep -q "frame 0 is cut short" "$tmp/err"; check "a cut-short frame: said so" $?
printf '#!/bin/sh\nexec sleep 29.25\n' >"$tmp/slow-ffmpeg"          # a decoder that never answers
chmod +x "$tmp/slow-ffmpeg"
[ "$(status env TAXISIM_FFMPEG="$tmp/slow-ffmpeg" "$bin" diff "$v1" "$v2" --diff-out /proc/taxisim-diff)" -eq 2 ]
check "unwritable --diff-out with videos: exit 2" $?
grep -q "/proc/taxisim-diff: cannot create the folder" "$tmp/err"; check "unwritable --diff-out: path named" $?
left=0
for p in /proc/[0-9]*; do
  case "$(cat "$p/cmdline" 2>/dev/null | tr '\0' ' ')" in *"sleep 29.25"*) left=$((left + 1)); kill "${p#/proc/}" 2>/dev/null ;; esac
done
[ "$left" -eq 0 ]; check "unwritable --diff-out: both decoders ended and reaped ($left left)" $?

finish
