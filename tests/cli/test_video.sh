#!/bin/sh
# The video of taxisim run: ffprobe checks, reproducibility (framemd5), the fast path, and every
# failure mode: ffmpeg missing, ffmpeg failing mid-run, interrupt, one failing scenario of several.
# Usage: test_video.sh TAXISIM SOURCE_DIR
SUITE=video
. "$(dirname "$0")/common.sh" "$@"
lc="$src/scenarios/lane_change_heavy_fwd.ini"
probe() { ffprobe -v error -select_streams v:0 -count_frames -show_entries "stream=$2" -of default=nw=1:nk=1 "$1"; }

# a short scenario: 3 s at 10 fps = 31 frames
"$bin" run "$lc" -o "$tmp/a" --width 320 --height 180 --fps 10 --start 6 --end 9 --quiet 2>"$tmp/err"
check "run with video" $?
mp4="$tmp/a/lane_change_heavy_fwd/lane_change_heavy_fwd.mp4"
[ "$(probe "$mp4" codec_name)" = h264 ]; check "codec h264" $?
[ "$(probe "$mp4" pix_fmt)" = yuv420p ]; check "pix_fmt yuv420p" $?
[ "$(probe "$mp4" width)" = 320 ] && [ "$(probe "$mp4" height)" = 180 ]; check "size 320x180" $?
[ "$(probe "$mp4" r_frame_rate)" = 10/1 ]; check "10 frames/s" $?
[ "$(probe "$mp4" color_space)" = bt709 ] && [ "$(probe "$mp4" color_range)" = tv ]; check "BT.709 tags" $?
frames=$(ls "$tmp/a/lane_change_heavy_fwd/frames" | wc -l)
[ "$(probe "$mp4" nb_read_frames)" = "$frames" ] && [ "$frames" -eq 31 ]; check "video frames = PNG frames = 31" $?
dur=$(ffprobe -v error -show_entries format=duration -of default=nw=1:nk=1 "$mp4")
awk -v d="$dur" 'BEGIN { exit !(d >= 3.0 && d <= 3.2 + 0.001) }'; check "duration $dur s within one frame of 31/10" $?
head -c 256 "$mp4" | grep -qa moov; check "+faststart: the moov atom leads the file" $?
[ ! -e "$tmp/a/lane_change_heavy_fwd/ffmpeg.log" ]; check "no log kept after a clean encode" $?

# reproducible: two runs decode to identical frames; the fast path (--no-frames) to the same
"$bin" run "$lc" -o "$tmp/b" --width 320 --height 180 --fps 10 --start 6 --end 9 --quiet
"$bin" run "$lc" -o "$tmp/c" --width 320 --height 180 --fps 10 --start 6 --end 9 --quiet --no-frames
for d in a b c; do ffmpeg -v error -i "$tmp/$d/lane_change_heavy_fwd/lane_change_heavy_fwd.mp4" -f framemd5 - | grep -v '^#' >"$tmp/$d.md5"; done
cmp -s "$tmp/a.md5" "$tmp/b.md5"; check "two runs give identical decoded frames (framemd5)" $?
cmp -s "$tmp/a.md5" "$tmp/c.md5"; check "--no-frames video decodes identically" $?
[ ! -e "$tmp/c/lane_change_heavy_fwd/frames" ]; check "--no-frames writes no PNG" $?
"$bin" run "$lc" -o "$tmp/d" --width 320 --height 180 --fps 10 --end 1 --quiet --no-video
[ ! -e "$tmp/d/lane_change_heavy_fwd/lane_change_heavy_fwd.mp4" ] && [ -d "$tmp/d/lane_change_heavy_fwd/frames" ]
check "--no-video writes PNGs only" $?
"$bin" run "$lc" -o "$tmp/w" --width 160 --height 90 --fps 10 --end 1 --quiet --no-frames --codec vp9
[ "$(probe "$tmp/w/lane_change_heavy_fwd/lane_change_heavy_fwd.webm" codec_name)" = vp9 ]; check "vp9 WebM" $?

# bad video options and odd sizes: exit 2, nothing written
for bad in "--codec hevc" "--crf 52" "--preset warp" "--width 321" "-j 0"; do
  # shellcheck disable=SC2086
  "$bin" run "$lc" -o "$tmp/bad" $bad --quiet 2>"$tmp/err"
  [ $? -eq 2 ] && [ ! -e "$tmp/bad" ]; check "exit 2 and nothing written for $bad" $?
done
grep -q "needs an even width and height" "$tmp/err" || true
"$bin" run "$lc" -o "$tmp/bad" --width 321 --quiet 2>"$tmp/err"
grep -q "the video needs an even width and height" "$tmp/err"; check "odd size message" $?

# ffmpeg missing: exit 1 before any rendering, a message that says how to install it
TAXISIM_FFMPEG=/nonexistent/ffmpeg "$bin" run "$lc" -o "$tmp/m" --quiet 2>"$tmp/err"
[ $? -eq 1 ]; check "ffmpeg missing: exit 1" $?
grep -q "TAXISIM_FFMPEG=/nonexistent/ffmpeg is not an executable file" "$tmp/err"; check "ffmpeg missing message" $?
[ ! -e "$tmp/m" ]; check "ffmpeg missing: nothing written" $?
PATH=/nonexistent "$bin" run "$lc" -o "$tmp/m" --quiet 2>"$tmp/err"
grep -q "apt-get install ffmpeg" "$tmp/err"; check "ffmpeg not on PATH: install hint" $?

# ffmpeg failing mid-run: exit 1, its words shown and kept in ffmpeg.log, no partial video
cat >"$tmp/fake-ffmpeg" <<'SH'
#!/bin/sh
head -c 300000 >/dev/null
echo "stand-in ffmpeg: out of disk space" >&2
exit 1
SH
chmod +x "$tmp/fake-ffmpeg"
TAXISIM_FFMPEG="$tmp/fake-ffmpeg" "$bin" run "$lc" -o "$tmp/f" --width 320 --height 180 --quiet 2>"$tmp/err"
[ $? -eq 1 ]; check "failing ffmpeg: exit 1" $?
grep -q "ffmpeg exited with status 1" "$tmp/err" && grep -q "stand-in ffmpeg: out of disk space" "$tmp/err"
check "failing ffmpeg: its last lines shown" $?
grep -q "out of disk space" "$tmp/f/lane_change_heavy_fwd/ffmpeg.log"; check "failing ffmpeg: log kept" $?
[ -z "$(ls -A "$tmp/f/lane_change_heavy_fwd" | grep -E 'mp4|partial')" ]; check "failing ffmpeg: no partial video" $?
pngcheck -q "$tmp/f/lane_change_heavy_fwd/frames/"*.png >/dev/null; check "failing ffmpeg: the PNGs written are whole" $?

# interrupt: stop within a second, end ffmpeg, keep whole PNGs, remove the partial video, exit 143 / 130
for sig in TERM INT; do
  "$bin" run "$lc" -o "$tmp/i$sig" --quiet 2>"$tmp/err" &
  pid=$!
  sleep 2
  t0=$(date +%s%N)
  kill -"$sig" "$pid"
  wait "$pid"
  status=$?
  t1=$(date +%s%N)
  want=143; [ "$sig" = INT ] && want=130
  [ "$status" -eq "$want" ]; check "SIG$sig: exit $want (got $status)" $?
  # a second on an idle machine; on a busier one (other jobs, ctest -j), the allowance grows with the
  # load average per CPU, since the stop waits on ffmpeg and the encoders to drain
  limit=$(awk -v n="$(nproc)" '{ f = $1 / n; print int(1000 * (f > 1 ? f : 1)) }' /proc/loadavg)
  ms=$(( (t1 - t0) / 1000000 ))
  [ "$ms" -lt "$limit" ]; check "SIG$sig: stopped within a second ($ms ms, allowed $limit ms at load $(cut -d' ' -f1 /proc/loadavg))" $?
  d="$tmp/i$sig/lane_change_heavy_fwd"
  [ -z "$(ls -A "$d" | grep -E 'mp4|partial')" ]; check "SIG$sig: no video left" $?
  n=$(ls "$d/frames" | wc -l)
  [ "$n" -gt 0 ] && pngcheck -q "$d/frames/"*.png >/dev/null; check "SIG$sig: $n whole PNG frames kept" $?
  [ -z "$(ls -A "$d/frames" | grep tmp)" ]; check "SIG$sig: no temporary frame" $?
  left=0
  for p in /proc/[0-9]*; do
    case "$(tr '\0' ' ' <"$p/cmdline" 2>/dev/null)" in *"$tmp/i$sig"*) left=$((left + 1)) ;; esac
  done
  [ "$left" -eq 0 ]; check "SIG$sig: no process of this run left (ffmpeg ended)" $?
done

# several scenarios, -j 2, one fails: the other completes and the exit status says one failed
sed 's/^name = .*/name = bad_case/' "$lc" >"$tmp/bad_case.ini"
cat >"$tmp/picky-ffmpeg" <<SH
#!/bin/sh
for a in "\$@"; do case "\$a" in *bad_case*) cat >/dev/null; echo "picky: no" >&2; exit 1;; esac; done
exec $(command -v ffmpeg) "\$@"
SH
chmod +x "$tmp/picky-ffmpeg"
TAXISIM_FFMPEG="$tmp/picky-ffmpeg" "$bin" run "$lc" "$tmp/bad_case.ini" -j 2 -o "$tmp/j" --width 160 --height 90 --fps 10 --quiet 2>"$tmp/err"
[ $? -eq 1 ]; check "-j 2 with one failing scenario: exit 1" $?
[ -s "$tmp/j/lane_change_heavy_fwd/lane_change_heavy_fwd.mp4" ]; check "-j 2: the good scenario's video exists" $?
[ ! -e "$tmp/j/bad_case/bad_case.mp4" ] && grep -q "bad_case: ffmpeg exited with status 1" "$tmp/err"; check "-j 2: the bad one reported" $?

finish
