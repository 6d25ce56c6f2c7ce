#!/bin/sh
# bench_video: the cost of taxisim's video against ffmpeg alone, on the same frames with the same
# encoder settings, and the peak memory of long runs. Prints figures; never fails on a number.
#
#   bench/bench_video.sh [TAXISIM] [SECONDS]     (defaults: build/taxisim, 10 s = 301 frames at 30 fps)
#
# 1. A stand-in ffmpeg records the exact argument vector and raw RGBA stream taxisim sends (1280x720).
# 2. "ffmpeg alone": the real ffmpeg with those arguments, reading that stream from a file (tmpfs).
# 3. `taxisim run --no-frames` (render -> pipe -> ffmpeg) and `taxisim run` (PNG frames + video),
#    same segment; each timed REPS times (default 3, from the environment), interleaved, the median
#    reported; ratio = taxisim / ffmpeg alone. Also the CPU time (user + sys of the process and its
#    children, ffmpeg included) and its ratio: on a shared machine the wall-clock times swing with
#    the other jobs, the CPU times much less.
# 4. Peak RSS (VmHWM, polled) of `taxisim run` at 1920x1080 for a 30 s and a 60 s maneuver.
set -eu
bin=${1:-build/taxisim}
secs=${2:-10}
src=$(cd "$(dirname "$0")/.." && pwd)
base=/tmp; [ -w /dev/shm ] && base=/dev/shm
tmp=$(mktemp -d "$base/taxisim-bench-video-XXXXXX")
trap 'rm -rf "$tmp"' EXIT
lc="$src/scenarios/lane_change_heavy_fwd.ini"
ffmpeg=$(command -v ffmpeg)

reps=${REPS:-3}
now() { date +%s.%N; }
median() { printf '%s\n' "$@" | sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
# the children's CPU time so far [s]: `times` prints the shell's line, then its children's
# (run in this shell, not in a $(...) subshell, whose children are not these)
cpu_mark() { times >"$tmp/$1"; }
cpu_between() { awk 'FNR == 2 { split($1, u, "m"); split($2, s, "m"); sub("s", "", u[2]); sub("s", "", s[2]); t[FILENAME] = u[1] * 60 + u[2] + s[1] * 60 + s[2] } END { printf "%.3f", t[ARGV[2]] - t[ARGV[1]] }' "$tmp/$1" "$tmp/$2"; }
calc() { awk "BEGIN { printf \"%.4f\", $1 }"; }

cat >"$tmp/capture" <<SH
#!/bin/sh
for a in "\$@"; do printf '%s\n' "\$a"; last=\$a; done > "$tmp/args"
cat > "$tmp/frames.rgba"
: > "\$last"
SH
chmod +x "$tmp/capture"
TAXISIM_FFMPEG="$tmp/capture" "$bin" run "$lc" -o "$tmp/cap" --no-frames --end "$secs" --quiet
frames=$(( $(stat -c %s "$tmp/frames.rgba") / (1280 * 720 * 4) ))
echo "bench_video: $frames frames at 1280x720 ($(( $(stat -c %s "$tmp/frames.rgba") / 1048576 )) MB raw), scratch in $base"
echo "  encoder: $(sed -n '/^-c:v$/{n;p}' "$tmp/args") preset $(sed -n '/^-preset$/{n;p}' "$tmp/args") crf $(sed -n '/^-crf$/{n;p}' "$tmp/args") threads $(sed -n '/^-threads$/{n;p}' "$tmp/args")"

alone() { # the captured command, the real ffmpeg, output replaced
  n=$(wc -l <"$tmp/args")
  set --
  i=0
  while IFS= read -r a; do
    i=$((i + 1))
    [ $i -eq 1 ] && a=$ffmpeg
    [ $i -eq "$n" ] && a="$tmp/alone.mp4"
    set -- "$@" "$a"
  done <"$tmp/args"
  "$@" <"$tmp/frames.rgba"
}

t_alone=""; t_video=""; t_both=""; c_alone=""; c_video=""; c_both=""
rep=0
while [ $rep -lt "$reps" ]; do
  rep=$((rep + 1))
  cpu_mark c0; t0=$(now); alone; t1=$(now); cpu_mark c1
  t_alone="$t_alone $(calc "$t1 - $t0")"; c_alone="$c_alone $(cpu_between c0 c1)"
  cpu_mark c0; t0=$(now); "$bin" run "$lc" -o "$tmp/v" --no-frames --end "$secs" --quiet; t1=$(now); cpu_mark c1
  t_video="$t_video $(calc "$t1 - $t0")"; c_video="$c_video $(cpu_between c0 c1)"
  cpu_mark c0; t0=$(now); "$bin" run "$lc" -o "$tmp/b" --end "$secs" --quiet; t1=$(now); cpu_mark c1
  t_both="$t_both $(calc "$t1 - $t0")"; c_both="$c_both $(cpu_between c0 c1)"
done
# shellcheck disable=SC2086
a=$(median $t_alone); v=$(median $t_video); b=$(median $t_both)
# shellcheck disable=SC2086
ca=$(median $c_alone); cv=$(median $c_video); cb=$(median $c_both)
printf '  ffmpeg alone, raw frames from a file   %6.2f s  %6.1f frames/s   CPU %6.2f s            (runs:%s)\n' "$a" "$(calc "$frames / $a")" "$ca" "$t_alone"
printf '  taxisim run --no-frames (video only)   %6.2f s  %6.1f frames/s   CPU %6.2f s ratio %.2f  wall ratio %.2f (target <= 1.30)  (runs:%s)\n' "$v" "$(calc "$frames / $v")" "$cv" "$(calc "$cv / $ca")" "$(calc "$v / $a")" "$t_video"
printf '  taxisim run (PNG frames + video)       %6.2f s  %6.1f frames/s   CPU %6.2f s ratio %.2f  wall ratio %.2f (target <= 1.60)  (runs:%s)\n' "$b" "$(calc "$frames / $b")" "$cb" "$(calc "$cb / $ca")" "$(calc "$b / $a")" "$t_both"

peak() { # scenario file -> peak RSS in MB of a full run at 1080p
  "$bin" run "$1" -o "$tmp/rss" --width 1920 --height 1080 --quiet &
  pid=$!
  hwm=0
  while kill -0 "$pid" 2>/dev/null; do
    kb=$(sed -n 's/^VmHWM:[[:space:]]*\([0-9]*\) kB/\1/p' "/proc/$pid/status" 2>/dev/null || true)
    [ -n "$kb" ] && [ "$kb" -gt "$hwm" ] && hwm=$kb
    sleep 0.05
  done
  wait "$pid"
  echo $((hwm / 1024))
}
sed 's/^duration = .*/duration = 60/; s/^name = .*/name = lane_change_60s/' "$lc" >"$tmp/lc60.ini"
r30=$(peak "$lc"); r60=$(peak "$tmp/lc60.ini")
echo "  peak RSS, 1920x1080 PNG + video: 30 s maneuver ${r30} MB, 60 s maneuver ${r60} MB (target < 300 MB, flat)"
