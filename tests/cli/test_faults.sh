#!/bin/sh
# Fault injection: a full disk (small tmpfs), a read-only file system, ffmpeg killed mid-run, fonts
# missing. Each must end with exit 1, a message naming the path or the cause, and no truncated or
# partial file under a final name. Needs root to mount a tmpfs: otherwise exit 77 (skipped).
# Usage: test_faults.sh TAXISIM SOURCE_DIR
SUITE=faults
. "$(dirname "$0")/common.sh" "$@"
cleanup() {
  umount "$tmp/full" 2>/dev/null; umount "$tmp/full2" 2>/dev/null; umount "$tmp/full3" 2>/dev/null
  umount "$tmp/ro" 2>/dev/null
  rm -rf "$tmp"
}
trap cleanup EXIT
lc="$src/scenarios/lane_change_heavy_fwd.ini"
leftovers() { find "$1" -name '*.tmp.*' -o -name '*.partial' | wc -l; }

mkdir "$tmp/full" "$tmp/full2" "$tmp/full3" "$tmp/ro"
if ! mount -t tmpfs -o size=200k tmpfs "$tmp/full" 2>/dev/null; then
  echo "faults: cannot mount a tmpfs here (not root?): skipped"
  exit 77
fi
mount -t tmpfs -o size=1200k tmpfs "$tmp/full2"
mount -t tmpfs -o size=1000k tmpfs "$tmp/full3"
mount -t tmpfs -o size=1m tmpfs "$tmp/ro"

# CSV (415 kB) onto 200 kB: exit 1, path and OS error, no file under the final name
"$bin" simulate "$lc" -o "$tmp/full/x.csv" --summary "$tmp/full/x.json" 2>"$tmp/err"
[ $? -eq 1 ]; check "full disk, CSV: exit 1" $?
grep -q "$tmp/full/x.csv: .*No space left on device" "$tmp/err"; check "full disk, CSV: path and OS error" $?
[ ! -e "$tmp/full/x.csv" ] && [ ! -e "$tmp/full/x.json" ] && [ "$(leftovers "$tmp/full")" -eq 0 ]
check "full disk, CSV: nothing left behind" $?

# the JSON summary onto a disk that is full to the last block (the CSV goes elsewhere)
dd if=/dev/zero of="$tmp/full/filler" bs=4k 2>/dev/null
"$bin" simulate "$lc" -o "$tmp/ok.csv" --summary "$tmp/full/x.json" 2>"$tmp/err"
[ $? -eq 1 ] && grep -q "$tmp/full/x.json: .*No space left on device" "$tmp/err"; check "full disk, JSON: exit 1 with path and OS error" $?
[ ! -e "$tmp/full/x.json" ] && [ "$(leftovers "$tmp/full")" -eq 0 ]; check "full disk, JSON: no truncated summary" $?
rm -f "$tmp/full/filler"

# run onto 1.2 MB: CSV and summary fit, the frames and the video do not
"$bin" run "$lc" -o "$tmp/full2" --width 320 --height 180 --quiet 2>"$tmp/err"
[ $? -eq 1 ]; check "full disk, frames and video: exit 1" $?
grep -q "No space left on device" "$tmp/err"; check "full disk, frames and video: OS error shown" $?
d="$tmp/full2/lane_change_heavy_fwd"
[ -z "$(ls "$d" | grep -E '\.mp4$')" ] && [ "$(leftovers "$tmp/full2")" -eq 0 ]; check "full disk: no partial video, no temporary file" $?
n=$(ls "$d/frames" | wc -l)
[ "$n" -gt 0 ] && pngcheck -q "$d/frames/"*.png >/dev/null; check "full disk: the $n frames written are whole" $?

# the video onto a disk that fills under it (--no-frames: the CSV and summary fit, 753 kB of
# 1000 kB; the 413 kB video does not): ffmpeg 5.1 exits 0 after "Error writing trailer ...: No
# space left on device", which must still be a failure with no video left
"$bin" run "$lc" -o "$tmp/full3" --width 320 --height 180 --fps 10 --no-frames --quiet 2>"$tmp/err"
[ $? -eq 1 ]; check "full disk under the video: exit 1" $?
grep -q "No space left on device" "$tmp/err"; check "full disk under the video: OS error shown" $?
d="$tmp/full3/lane_change_heavy_fwd"
[ -z "$(ls -A "$d" | grep -E '\.(mp4|partial)$')" ] && [ "$(leftovers "$tmp/full3")" -eq 0 ]
check "full disk under the video: no video, no partial file" $?

# a read-only file system
echo keep >"$tmp/ro/old.csv"
mount -o remount,ro "$tmp/ro"
"$bin" simulate "$lc" -o "$tmp/ro/old.csv" 2>"$tmp/err"
[ $? -eq 1 ] && grep -q "$tmp/ro/old.csv: cannot create: Read-only file system" "$tmp/err"; check "read-only: exit 1 with the path" $?
[ "$(cat "$tmp/ro/old.csv")" = keep ]; check "read-only: the old file kept" $?
"$bin" run "$lc" -o "$tmp/ro/out" --quiet 2>"$tmp/err"
[ $? -eq 1 ] && grep -q "cannot create the folder: Read-only file system" "$tmp/err"; check "read-only: run exits 1 with the path" $?

# ffmpeg killed mid-run (SIGKILL): exit 1, the signal named, the partial video removed
"$bin" run "$lc" -o "$tmp/k" --width 320 --height 180 --quiet 2>"$tmp/err" &
pid=$!
ff=""
for i in $(seq 1 100); do
  for p in /proc/[0-9]*; do
    case "$(tr '\0' ' ' <"$p/cmdline" 2>/dev/null)" in *"$tmp/k/"*.partial*) ff=${p#/proc/} ;; esac
  done
  [ -n "$ff" ] && break
  sleep 0.05
done
[ -n "$ff" ] && sleep 0.3 && kill -9 "$ff"
wait "$pid"
[ $? -eq 1 ]; check "ffmpeg killed: exit 1" $?
grep -q "ffmpeg was killed by signal 9" "$tmp/err"; check "ffmpeg killed: said so" $?
[ -z "$(ls "$tmp/k/lane_change_heavy_fwd" | grep -E 'mp4|partial')" ]; check "ffmpeg killed: no video left" $?

# fonts missing: fontconfig with a configuration that knows no fonts
printf '<?xml version="1.0"?>\n<fontconfig></fontconfig>\n' >"$tmp/nofonts.conf"
FONTCONFIG_FILE="$tmp/nofonts.conf" "$bin" run "$lc" -o "$tmp/nf" --end 0.1 --quiet 2>"$tmp/err"
[ $? -eq 1 ] && grep -q "install fonts-dejavu-core" "$tmp/err"; check "fonts missing: exit 1, what to install" $?

finish
