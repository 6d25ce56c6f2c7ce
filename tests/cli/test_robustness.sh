#!/bin/sh
# What a user can do to taxisim's outputs and options, and what must hold (docs/robustness.md):
# special files written through (never replaced), no world-writable outputs, -j never signals a
# stranger, same-named scenarios refused, a run's folder holding exactly its own outputs, each
# aircraft with its own silhouette in compare mode, pipes, GNU options, refused combinations,
# durations that end exactly. Usage: test_robustness.sh TAXISIM SOURCE_DIR
SUITE=robustness
. "$(dirname "$0")/common.sh" "$@"
lc="$src/scenarios/lane_change_heavy_fwd.ini"
st() { "$@" >"$tmp/out" 2>"$tmp/err"; echo $?; }
has() { grep -qF -- "$1" "$tmp/err" || { echo "  stderr lacks '$1':"; sed 's/^/    /' "$tmp/err"; return 1; }; }
small="--width 64 --height 36 --fps 5 --quiet"

# ---- special files are written through; a symlink's target is replaced, the link kept ----------
if mknod "$tmp/full" c 1 7 2>/dev/null; then
  [ "$(st "$bin" simulate "$lc" -o "$tmp/full")" -eq 1 ] && has "$tmp/full: write failed: No space left on device"
  check "-o a full device: exit 1 with ENOSPC" $?
  [ -c "$tmp/full" ]; check "-o a device: still a device" $?
  [ "$(st "$bin" simulate "$lc" -o "$tmp/a.csv" --summary "$tmp/full")" -eq 1 ]; check "--summary a full device: exit 1" $?
  [ -c "$tmp/full" ]; check "--summary a device: still a device" $?
fi
mkfifo "$tmp/fifo"
timeout 20 cat "$tmp/fifo" >"$tmp/from_fifo" &
reader=$!
[ "$(st "$bin" simulate "$lc" -o "$tmp/fifo")" -eq 0 ]; check "-o a FIFO: exit 0" $?
wait "$reader"
[ -p "$tmp/fifo" ] && [ "$(wc -l <"$tmp/from_fifo")" -eq 1502 ]; check "-o a FIFO: still a FIFO, its reader got every row" $?
mkdir "$tmp/real"
echo old >"$tmp/real/target.csv"
ln -s real/target.csv "$tmp/link.csv"
[ "$(st "$bin" simulate "$lc" -o "$tmp/link.csv" --summary "$tmp/link.csv.json")" -eq 0 ]; check "-o a symlink: exit 0" $?
[ -L "$tmp/link.csv" ] && [ "$(wc -l <"$tmp/real/target.csv")" -eq 1502 ]; check "-o a symlink: the link kept, its target written" $?
"$bin" simulate "$lc" -o /dev/stdout >"$tmp/stdout.csv" 2>"$tmp/err"
[ $? -eq 0 ] && [ "$(wc -l <"$tmp/stdout.csv")" -eq 1502 ] && [ -L /dev/stdout ]; check "-o /dev/stdout: written through" $?
g="$src/tests/golden/lane_change_heavy_fwd"
ln -s real/diff.png "$tmp/diff_link.png"
"$bin" diff "$g/follow_t07.png" "$g/follow_t14.png" --diff-out "$tmp/diff_link.png" >/dev/null 2>&1
[ $? -eq 1 ] && [ -L "$tmp/diff_link.png" ] && pngcheck -q "$tmp/real/diff.png" >/dev/null; check "--diff-out a symlink: the target is the image" $?
mkdir -p "$tmp/plot"
ln -s ../real/vx.png "$tmp/plot/vx.png"
[ "$(st "$bin" plot "$lc" -o "$tmp/plot" --width 320 --height 200)" -eq 0 ] && [ -L "$tmp/plot/vx.png" ] \
  && pngcheck -q "$tmp/real/vx.png" >/dev/null; check "plot into a symlinked figure: the target written" $?

# ---- no output is group- or world-writable under umask 022, whatever the thread count -----------
# tiny frames, so that file creation dominates (the old race showed in about 2 runs of 3 here)
for run in 1 2 3; do
  (umask 022; "$bin" run "$lc" -o "$tmp/mask$run" --width 16 --height 16 --fps 120 --quiet --no-video --threads 16 --acmi)
done
[ -z "$(find "$tmp"/mask? -perm /022 -type f)" ] && [ "$(find "$tmp"/mask? -type f | wc -l)" -ge 10000 ]
check "16 encoder threads, umask 022: no file group/other-writable" $?

# ---- -j: a failed fork leaves no slot to signal; an interrupt signals live children only --------
if [ "$(id -u)" -eq 0 ] && command -v strace >/dev/null && command -v setpriv >/dev/null; then
  chmod 755 "$tmp"   # that user must reach the scenarios
  mkdir "$tmp/nproc" && chmod 777 "$tmp/nproc"
  for n in a b c; do sed "s/^name = .*/name = nproc_$n/" "$lc" >"$tmp/nproc/$n.ini"; done
  chmod 644 "$tmp/nproc"/*.ini
  # the one child that starts blocks on its CSV, a FIFO nobody reads yet: it is alive at the interrupt
  mkdir -p "$tmp/nproc/out/nproc_a" && mkfifo "$tmp/nproc/out/nproc_a/trajectory.csv" && chmod -R 777 "$tmp/nproc/out"
  # as a user of our own, at most 2 processes: taxisim and one child; the other two forks fail. The
  # limit counts every process of that user, so not `nobody`: another run of this test (a parallel
  # ctest, a second checkout) would take its slots
  uid=$((40000 + $$ % 20000))
  setsid timeout 60 strace -f -qq -e trace=kill,clone,fork,vfork -o "$tmp/strace" \
    setpriv --reuid=$uid --regid=$uid --clear-groups prlimit --nproc=2 \
    "$bin" run "$tmp/nproc/a.ini" "$tmp/nproc/b.ini" "$tmp/nproc/c.ini" -j 3 --no-video --no-frames -o "$tmp/nproc/out" \
    >"$tmp/out" 2>"$tmp/err" &
  job=$!
  for i in $(seq 1 100); do [ "$(grep -c "cannot start a process" "$tmp/err" 2>/dev/null)" -ge 2 ] && break; sleep 0.1; done
  sleep 1   # the child is on its way to the FIFO
  # the interrupt goes to taxisim alone (strace's child), not to its child: that one must hear it from taxisim
  tracer=$(pgrep -f "^strace -f -qq -e trace=kill,clone,fork,vfork -o $tmp/strace" | head -n 1)
  kill -INT "$(pgrep -P "$tracer" | head -n 1)" 2>/dev/null
  sleep 0.5
  timeout 10 cat "$tmp/nproc/out/nproc_a/trajectory.csv" >/dev/null  # lets the child see its SIGTERM and stop
  wait "$job"
  [ "$(grep -c "cannot start a process" "$tmp/err")" -eq 2 ]; check "-j 3 under RLIMIT_NPROC: the two failed forks reported" $?
  # every kill() taxisim made targets one of its own children (a clone() result)
  children=$(sed -n 's/.*\(clone\|fork\|vfork\)(.*= \([0-9][0-9]*\)$/\2/p' "$tmp/strace" | sort -u)
  bad=0
  for target in $(sed -n 's/.*kill(\(-\{0,1\}[0-9][0-9]*\), SIG.*/\1/p' "$tmp/strace"); do
    echo "$children" | grep -qx -- "$target" || { bad=$((bad + 1)); echo "  kill($target) is not a child of taxisim"; }
  done
  [ "$bad" -eq 0 ] && [ "$(grep -c " kill(" "$tmp/strace")" -ge 1 ]
  r=$?
  [ $r -eq 0 ] || { echo "  strace kill/clone lines:"; grep -E "kill\(|clone\(" "$tmp/strace" | head -10 | sed 's/^/    /'; sed 's/^/    stderr: /' "$tmp/err"; }
  check "-j interrupt: kill() only on the live child" $r
fi

# ---- a second Ctrl-C ends a run that cannot stop cleanly (blocked on a FIFO nobody reads) -----------
mkfifo "$tmp/stuck"
"$bin" simulate "$lc" -o "$tmp/stuck" 2>"$tmp/err" &
job=$!
sleep 0.5
kill -INT "$job"
sleep 0.5
kill -0 "$job" 2>/dev/null; check "first SIGINT, blocked on a FIFO: still waiting for a reader" $?
t0=$(date +%s%N)
kill -INT "$job"
wait "$job"
status=$?
ms=$(( ($(date +%s%N) - t0) / 1000000 ))
[ "$status" -eq 130 ] && [ "$ms" -lt 2000 ] && [ -p "$tmp/stuck" ]
check "second SIGINT: ended at once (exit $status, $ms ms), the FIFO still a FIFO" $?

# ---- two scenarios with one name: refused before anything is written ----------------------------
sed 's/^description = .*/description = the other one/' "$lc" >"$tmp/twin.ini"
[ "$(st "$bin" run "$lc" "$tmp/twin.ini" -o "$tmp/twins" $small)" -eq 2 ] && [ ! -e "$tmp/twins" ]
check "same [scenario] name: exit 2, nothing written" $?
has "lane_change_heavy_fwd.ini:5 and $tmp/twin.ini:5: both scenarios are named 'lane_change_heavy_fwd'" \
  && has "$tmp/twins/lane_change_heavy_fwd/"; check "same name: both files and the shared folder named" $?

# ---- a run's folder holds exactly this run's outputs ---------------------------------------------
d="$tmp/stale/lane_change_heavy_fwd"
"$bin" run "$lc" -o "$tmp/stale" $small --end 4 --acmi
echo mine >"$d/notes.txt"
"$bin" run "$lc" -o "$tmp/stale" $small --end 1 --no-frames
[ ! -e "$d/frames" ] && [ ! -e "$d/lane_change_heavy_fwd.acmi" ] && [ -s "$d/lane_change_heavy_fwd.mp4" ]
check "--no-frames after a run with frames: no old frames, no old ACMI" $?
"$bin" run "$lc" -o "$tmp/stale" $small --end 1 --codec vp9
[ -s "$d/lane_change_heavy_fwd.webm" ] && [ ! -e "$d/lane_change_heavy_fwd.mp4" ]; check "another codec: only its video" $?
"$bin" run "$lc" -o "$tmp/stale" $small --end 1 --no-video
[ ! -e "$d/lane_change_heavy_fwd.webm" ] && [ "$(ls "$d/frames" | wc -l)" -eq 6 ]; check "--no-video: no old video" $?
printf '#!/bin/sh\ncat >/dev/null\nexit 1\n' >"$tmp/silent-ffmpeg"
chmod +x "$tmp/silent-ffmpeg"
"$bin" run "$lc" -o "$tmp/stale" $small --end 1 >/dev/null 2>&1
[ "$(st env TAXISIM_FFMPEG="$tmp/silent-ffmpeg" "$bin" run "$lc" -o "$tmp/stale" $small --end 2)" -eq 1 ] \
  && [ ! -e "$d/lane_change_heavy_fwd.mp4" ] && [ -s "$d/trajectory.csv" ]
check "ffmpeg failing: exit 1, no old video beside the new CSV" $?
[ ! -e "$d/ffmpeg.log" ] && has "ffmpeg exited with status 1; no video written (it printed nothing)"; check "no empty ffmpeg.log left" $?
[ "$(cat "$d/notes.txt")" = mine ]; check "a user's own file in the folder is left alone" $?

# ---- compare: each aircraft with its own silhouette ----------------------------------------------
mkdir -p "$tmp/assets/aircraft"
cp "$src/assets/aircraft/a319.ini" "$tmp/assets/aircraft/big.ini"
printf '[outline]\nlemac_from_nose = 14.71\n[block]\nshade = fuselage\npoints = 0:-15, 0:15, 30:15, 30:-15\n' \
  >"$tmp/assets/aircraft/big_outline.ini"
sed 's/^type = .*/type = big/; s/^name = .*/name = big_one/' "$src/scenarios/lane_change_light_rwd.ini" >"$tmp/big.ini"
sed 's/^name = .*/name = small_one/' "$src/scenarios/lane_change_light_rwd.ini" >"$tmp/small.ini"
"$bin" run "$lc" "$tmp/big.ini" --compare -o "$tmp/cmp1" $small --end 0 --no-video --title-card 0 --assets "$tmp/assets"
"$bin" run "$lc" "$tmp/small.ini" --compare -o "$tmp/cmp2" $small --end 0 --no-video --title-card 0 --assets "$tmp/assets"
"$bin" diff "$tmp/cmp1/compare/frames/frame_000000.png" "$tmp/cmp2/compare/frames/frame_000000.png" --quiet >/dev/null
[ $? -eq 1 ]; check "compare: a larger silhouette for the second case shows" $?

# ---- pipes: a reader that stops early is no error ------------------------------------------------
rc=$({ "$bin" simulate "$lc" 2>"$tmp/err"; echo $? >"$tmp/rc"; } | head -n 2 >/dev/null; cat "$tmp/rc")
[ "$rc" -eq 0 ] && [ ! -s "$tmp/err" ]; check "simulate | head: exit 0, nothing on stderr" $?

# ---- options: GNU forms, help, refused combinations -----------------------------------------------
[ "$(st "$bin" run "$lc" -o "$tmp/gnu" --width=64 --height=36 --fps=2 --end=1 --no-video --quiet -- )" -eq 0 ] \
  && [ "$(ls "$tmp/gnu/lane_change_heavy_fwd/frames" | wc -l)" -eq 3 ]; check "--opt=value and --" $?
[ "$(st "$bin" help help)" -eq 0 ]; check "help help" $?
[ "$(st "$bin" plot "$lc")" -eq 2 ] && has "give a folder with -o DIR"; check "plot without -o says what is missing" $?
for bad in "--compare --camera follow" "--codec vp9 --preset fast" "--charts vx,vx" "--charts vx,,r" \
           "--assets $tmp/none" "--no-video --crf 20" "--no-frames --png-level 3" "--camera overview --view-width 300"; do
  # shellcheck disable=SC2086
  [ "$(st "$bin" run "$lc" "$src/scenarios/lane_change_light_fwd.ini" -o "$tmp/refused" $bad --quiet)" -eq 2 ] && [ ! -e "$tmp/refused" ]
  check "refused, nothing written: $bad" $?
done
mkdir "$tmp/ffdir"
[ "$(st env TAXISIM_FFMPEG="$tmp/ffdir" "$bin" run "$lc" -o "$tmp/ffd" $small)" -eq 1 ] && [ ! -e "$tmp/ffd" ] \
  && has "TAXISIM_FFMPEG=$tmp/ffdir is not an executable file"; check "TAXISIM_FFMPEG a folder: exit 1 before writing" $?
printf '[scenario]\nname = odd\nduration = 1\n[aircraft]\ntype = a319\nmass = 60000\ncg = 25\n[controls]\nthrust = 10\n[render]\nwidth = 321\n' >"$tmp/odd.ini"
[ "$(st "$bin" run "$tmp/odd.ini" -o "$tmp/oddrun" --quiet)" -eq 2 ] && has "odd.ini:11: [render] width"
check "odd width: the file, line and key where it came from" $?
[ "$(st "$bin" run "$lc" -o "$tmp/oddrun" --width 321 --quiet)" -eq 2 ] && has "(--width)"; check "odd width from --width: named" $?

# ---- INI: indented lines and repeated sections ------------------------------------------------------
printf '[scenario]\nname = ini\nduration = 1\n[aircraft]\ntype = a319\n  mass = 60000\ncg = 25\n[controls]\nthrust = 10\n' >"$tmp/indent.ini"
[ "$(st "$bin" simulate "$tmp/indent.ini" -o "$tmp/i.csv")" -eq 2 ] && has "indent.ini:6: this indented line continues [aircraft] type (line 5)"
check "an indented key: exit 2 naming its line" $?
printf '[scenario]\nname = ini\nduration = 1\n[aircraft]\ntype = a319\nmass = 60000\ncg = 25\n[controls]\nthrust = 10\n[aircraft]\nflaps = 1+F\n' >"$tmp/twice.ini"
[ "$(st "$bin" simulate "$tmp/twice.ini" -o "$tmp/i.csv")" -eq 2 ] && has "twice.ini:10: [aircraft] is given twice (first at line 4)"
check "a repeated section: exit 2" $?

# ---- UTF-8: text in any script, paths with it; a Latin-1 file refused with its line and column ---------
u8="$tmp/D\303\251port"   # "Déport"
mkdir "$(printf "$u8")" && u8="$(printf "$u8")"
cap63="$(printf '\320\241\320\274\321\217\320\275\320\260 \320\275\320\260 \320\273\320\265\320\275\321\202\320\260\321\202\320\260: \316\264 = 10\302\260 \342\206\222 r 9.7\302\260/s; \303\274ber 12 m/s, \303\251cart 3.5 m.')"   # 63 characters, 84 bytes
printf '[scenario]\nname = u8\ndescription = Spurwechsel \342\200\224 \316\264 and \317\210\nduration = 2\n[aircraft]\ntype = a319\nmass = 60000\ncg = 25\n[initial]\nvx = 10\n[controls]\nthrust = 10\n[captions]\n0.5 = %s\n' "$cap63" >"$u8/$(printf '\321\201\320\274\321\217\320\275\320\260').ini"
delta="$(printf '\316\264')"
[ "$(st "$bin" run "$u8"/*.ini -o "$u8/$delta" $small --title-card 0.4)" -eq 0 ] \
  && [ "$(ls "$u8/$delta/u8/frames" | wc -l)" -ge 10 ] && grep -qF "$(printf '"description":\t"Spurwechsel \342\200\224 \316\264 and \317\210"')" "$u8/$delta/u8/summary.json"
check "UTF-8 folder, file name, description and a 63-character caption: exit 0, frames, the text kept in JSON" $?
printf '[scenario]\nname = l1\nduration = 2\n[aircraft]\ntype = a319\nmass = 60000\ncg = 25\n[controls]\nthrust = 10\n[captions]\n1 = caf\351\n' >"$tmp/latin1.ini"
[ "$(st "$bin" run "$tmp/latin1.ini" -o "$tmp/l1" $small)" -eq 2 ] && has "latin1.ini:11: byte 0xE9 (column 8) is not UTF-8" \
  && [ ! -e "$tmp/l1" ]
check "a Latin-1 caption: exit 2 naming line and column, nothing written" $?
printf '[scenario]\nname = long\nduration = 2\n[aircraft]\ntype = a319\nmass = 60000\ncg = 25\n[controls]\nthrust = 10\n[captions]\n1 = %s!\n' "$cap63" >"$tmp/long.ini"
[ "$(st "$bin" simulate "$tmp/long.ini" -o "$tmp/long.csv")" -eq 2 ] && has "a caption is at most 63 characters (it has 64)"
check "a 64-character caption: exit 2, counted in characters, not bytes" $?

# ---- a run ends exactly at its duration ---------------------------------------------------------------
minimal() { printf '[scenario]\nname = dur\nduration = %s\n[aircraft]\ntype = a319\nmass = 60000\ncg = 25\n[initial]\nvx = 10\n[controls]\nthrust = 10\n' "$1"; }
minimal 10.019 >"$tmp/dur.ini"
"$bin" simulate "$tmp/dur.ini" -o "$tmp/dur.csv" --summary "$tmp/dur.json"
[ "$(tail -n 1 "$tmp/dur.csv" | cut -d, -f1)" = 10.019 ] && grep -q '"t_s":	10.019' "$tmp/dur.json"
check "duration 10.019: the last sample and the summary at 10.019 s" $?
minimal 0.01 >"$tmp/short.ini"
"$bin" simulate "$tmp/short.ini" -o "$tmp/short.csv"
[ "$(wc -l <"$tmp/short.csv")" -eq 3 ]; check "a duration under one sample period: two samples (0 and the duration)" $?

# ---- two runs into one folder at once: the second is refused while the first writes -----------
# (before: both wrote the same temporary video; one exited 1 "rename failed", the other 0 beside
# a video ffprobe rejected and the first run's frames). The first run's stand-in ffmpeg reads
# nothing for 2 s, so the run holds its folder that long.
cat >"$tmp/slow-ffmpeg" <<'SH'
#!/bin/sh
for a in "$@"; do last=$a; done
sleep 2
cat >"$last"
SH
chmod +x "$tmp/slow-ffmpeg"
TAXISIM_FFMPEG="$tmp/slow-ffmpeg" "$bin" run "$lc" -o "$tmp/two" $small 2>"$tmp/err1" &
first=$!
for i in $(seq 1 100); do [ -e "$tmp/two/lane_change_heavy_fwd/trajectory.csv" ] && break; sleep 0.05; done
[ "$(st "$bin" run "$lc" -o "$tmp/two" $small --no-video)" -eq 1 ] \
  && has "$tmp/two/lane_change_heavy_fwd: another taxisim run is writing this folder; wait for it to end"
check "two runs into one folder: the second exits 1 and says why" $?
wait "$first"
[ $? -eq 0 ] && [ -s "$tmp/two/lane_change_heavy_fwd/lane_change_heavy_fwd.mp4" ] \
  && [ "$(ls "$tmp/two/lane_change_heavy_fwd/frames" | wc -l)" -eq 151 ]
check "two runs into one folder: the first finishes whole (its 151 frames, its video)" $?
[ "$(st "$bin" run "$lc" -o "$tmp/two" $small --no-video)" -eq 0 ] && [ -z "$(ls -A "$tmp/two/lane_change_heavy_fwd" | grep -i lock)" ]
check "two runs into one folder: once the first has ended the folder is free, no lock file left" $?
# ---- the outputs of one command appear together or not at all ----------------------------------
echo old >"$tmp/both.csv"
[ "$(st "$bin" simulate "$lc" -o "$tmp/both.csv" --summary /dev/full)" -eq 1 ] && [ "$(cat "$tmp/both.csv")" = old ] \
  && [ -z "$(ls -A "$tmp" | grep '\.tmp\.')" ]
check "simulate -o old.csv --summary /dev/full: exit 1, old.csv unchanged, no temporary" $?
mkdir -p "$tmp/figs/psi.png"   # the fourth figure cannot be written
for f in vx vy r; do echo old >"$tmp/figs/$f.png"; done
[ "$(st "$bin" plot "$lc" -o "$tmp/figs" --width 320 --height 200)" -eq 1 ] && has "psi.png: is a folder" \
  && [ "$(cat "$tmp/figs/vx.png" "$tmp/figs/vy.png" "$tmp/figs/r.png")" = "$(printf 'old\nold\nold')" ] \
  && [ "$(ls -A "$tmp/figs" | wc -l)" -eq 4 ]
check "plot with one figure unwritable: exit 1, the figures before it unchanged, none added" $?

# ---- an empty path is a usage error naming the option (it would mean "/NAME", or nothing) ----------
# scenario and sweep names of this run alone: the old code wrote /NAME/ (as root); never left there
uniq="empty_path_check_$$"
sed "s/^name = .*/name = $uniq/" "$lc" >"$tmp/uniq.ini"
printf '[sweep]\nname = %s\nbase = %s\n[vary]\naircraft.mass = 60000\n' "$uniq" "$tmp/uniq.ini" >"$tmp/uniq_plan.ini"
for cmdline in "simulate|$tmp/uniq.ini|-o|--output (-o)" "simulate|$tmp/uniq.ini|--summary|--summary" \
               "simulate|$tmp/uniq.ini|--assets|--assets" "run|$tmp/uniq.ini|-o|--output (-o)" "run|$tmp/uniq.ini|--output=|--output (-o)" \
               "plot|$tmp/uniq.ini|-o|--output (-o)" "plot|--x=aircraft.mass|--sweep|--sweep" "sweep|$tmp/uniq_plan.ini|-o|--output (-o)" \
               "sweep|$tmp/uniq_plan.ini|--assets|--assets" "diff|$lc $lc|--diff-out|--diff-out"; do
  IFS='|' read -r c operands opt named <<EOT
$cmdline
EOT
  if [ "$opt" = "--output=" ]; then set -- "$opt"; else set -- "$opt" ""; fi
  # shellcheck disable=SC2086
  status=$(cd "$tmp" && st "$bin" $c $operands "$@")
  [ "$status" -eq 2 ] && has "taxisim $c: $named is empty" && [ ! -e "/$uniq" ] && [ ! -e "$tmp/$uniq" ]
  check "$c $opt\"\": exit 2 naming the option, nothing written" $?
  rm -rf "/$uniq" 2>/dev/null
done

# ---- an output that is an input is refused before anything is written ---------------------------
mkdir "$tmp/self"
cp "$lc" "$tmp/self/self.ini"
ln -s self.ini "$tmp/self/link.ini"
for args in "-o $tmp/self/self.ini" "--summary $tmp/self/./self.ini" "-o $tmp/self/link.ini" "-o $tmp/self/out.csv --summary $tmp/self/self.ini"; do
  # shellcheck disable=SC2086
  [ "$(st "$bin" simulate "$tmp/self/self.ini" $args)" -eq 2 ] && has "is the scenario being read" && cmp -s "$lc" "$tmp/self/self.ini" \
    && [ "$(ls -A "$tmp/self" | wc -l)" -eq 2 ]
  check "simulate self.ini $args: exit 2, the scenario unchanged, nothing written" $?
done
[ "$(cd "$tmp/self" && st "$bin" simulate self.ini -o ./self.ini)" -eq 2 ] && has "-o ./self.ini is the scenario being read (self.ini)"
check "simulate self.ini -o ./self.ini: exit 2, the message names both spellings" $?
[ "$(st "$bin" simulate "$lc" -o "$tmp/self/one" --summary "$tmp/self/one")" -eq 2 ] && has "are one file" && [ ! -e "$tmp/self/one" ]
check "simulate -o F --summary F: exit 2" $?
[ "$(st "$bin" simulate "$lc" -o /dev/null --summary /dev/null)" -eq 0 ]; check "simulate -o /dev/null --summary /dev/null: still fine" $?
mkdir "$tmp/self/figs" && cp "$lc" "$tmp/self/figs/vx.png"
[ "$(st "$bin" plot "$tmp/self/figs/vx.png" -o "$tmp/self/figs" --width 320 --height 200)" -eq 2 ] \
  && has "figs/vx.png is a scenario being read" && cmp -s "$lc" "$tmp/self/figs/vx.png" && [ "$(ls -A "$tmp/self/figs" | wc -l)" -eq 1 ]
check "plot into the folder of a scenario named vx.png: exit 2, nothing written" $?
mkdir "$tmp/self/a" "$tmp/self/b"
gold="$src/tests/golden/lane_change_heavy_fwd"
cp "$gold/follow_t07.png" "$tmp/self/a/f.png" && cp "$gold/follow_t14.png" "$tmp/self/b/f.png"
[ "$(st "$bin" diff "$tmp/self/a/f.png" "$tmp/self/b/f.png" --diff-out "$tmp/self/a/f.png")" -eq 2 ] && has "is A being read" \
  && cmp -s "$gold/follow_t07.png" "$tmp/self/a/f.png"
check "diff A B --diff-out A: exit 2, A unchanged" $?
[ "$(st "$bin" diff "$tmp/self/a" "$tmp/self/b" --diff-out "$tmp/self/b/")" -eq 2 ] && has "is B being read" \
  && cmp -s "$gold/follow_t14.png" "$tmp/self/b/f.png"
check "diff folders A B --diff-out B/: exit 2, B's frames unchanged" $?

# ---- regenerating goldens removes the stale alternates (<tag>_N.png) ---------------------------------
mkdir -p "$tmp/golden/case"
for f in follow_t07 follow_t07_1 follow_t07_2 title_t0.5 orphan_3; do : >"$tmp/golden/case/$f.png"; done
sh "$src/scripts/prune-golden-alternates.sh" "$tmp/golden" >/dev/null
[ "$(ls "$tmp/golden/case" | tr '\n' ' ')" = "follow_t07.png orphan_3.png title_t0.5.png " ]
check "update-goldens: stale alternates of a regenerated golden removed, others kept" $?
grep -q "prune-golden-alternates.sh" "$src/scripts/update-goldens.sh"; check "update-goldens.sh prunes them" $?

finish
