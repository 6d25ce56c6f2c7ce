#!/bin/sh
# End-to-end checks of the taxisim command line: exit status, messages, no partial outputs,
# byte-identical repeated runs. Usage: test_cli.sh TAXISIM SOURCE_DIR
SUITE=cli
. "$(dirname "$0")/common.sh" "$@"
expect_status() { # name expected command...
  name=$1; want=$2; shift 2
  "$@" >"$tmp/out" 2>"$tmp/err"
  got=$?
  [ "$got" -eq "$want" ]
  r=$?
  [ $r -eq 0 ] || { echo "  exit $got, wanted $want; stderr:"; sed 's/^/    /' "$tmp/err"; }
  check "$name" $r
}

expect_stderr() { # name needle
  grep -qF -- "$2" "$tmp/err"
  r=$?
  [ $r -eq 0 ] || { echo "  stderr lacks '$2':"; sed 's/^/    /' "$tmp/err"; }
  check "$1" $r
}

expect_status "version" 0 "$bin" --version
grep -q '^taxisim [0-9]' "$tmp/out"; check "version text" $?
expect_status "help" 0 "$bin" help
expect_status "help simulate" 0 "$bin" help simulate
grep -q 'taxisim simulate SCENARIO' "$tmp/out"; check "help simulate text" $?
expect_status "help unknown" 2 "$bin" help frobnicate
expect_status "no command" 2 "$bin"
expect_status "unknown command" 2 "$bin" frobnicate
expect_stderr "unknown command message" "unknown command 'frobnicate'"
expect_status "simulate without scenario" 2 "$bin" simulate
expect_status "unknown option" 2 "$bin" simulate "$src/scenarios/lane_change_heavy_fwd.ini" --bogus
expect_status "option without value" 2 "$bin" simulate "$src/scenarios/lane_change_heavy_fwd.ini" -o

# stdout: the exact header and duration x rate + 1 rows
expect_status "simulate to stdout" 0 "$bin" simulate "$src/scenarios/lane_change_heavy_fwd.ini"
head -n 1 "$tmp/out" | grep -qx 't_s,x_m,y_m,psi_deg,vx_mps,vy_mps,r_degps,delta_deg,alpha_n_deg,alpha_l_deg,alpha_r_deg,fx_n_N,fx_l_N,fx_r_N,fy_n_N,fy_l_N,fy_r_N,fz_n_N,fz_l_N,fz_r_N,drag_N,lift_N,thrust_l_N,thrust_r_N,brake_l_N,brake_r_N,brake_cmd_l_N,brake_cmd_r_N,slip_l_ratio,slip_r_ratio,use_n_ratio,use_l_ratio,use_r_ratio,flim_n_N,flim_l_N,flim_r_N,thrust_rev_N,drag_rwy_N,decel_mps2,autobrake_on,rudder_deg,beta_deg,airspeed_mps,delta_cmd_deg,ydev_m,wind_head_mps,wind_cross_mps,aero_y_N,aero_n_Nm,h_m,theta_deg,gamma_deg,margin_n_m,margin_l_m,margin_r_m,clear_wl_m,clear_wr_m,clear_nose_m,clear_tail_m,xtrack_nose_m,xtrack_main_m'
check "csv header" $?
[ "$(wc -l <"$tmp/out")" -eq 1502 ]; check "csv rows (30 s x 50 Hz + 1, + header)" $?
cp "$tmp/out" "$tmp/first.csv"

# determinism: byte-identical CSV and summary, to a file and to stdout
expect_status "simulate to files" 0 "$bin" simulate "$src/scenarios/lane_change_heavy_fwd.ini" -o "$tmp/a.csv" --summary "$tmp/a.json"
expect_status "simulate again" 0 "$bin" simulate "$src/scenarios/lane_change_heavy_fwd.ini" -o "$tmp/b.csv" --summary "$tmp/b.json"
cmp -s "$tmp/a.csv" "$tmp/b.csv"; check "repeat runs give identical CSV" $?
cmp -s "$tmp/a.json" "$tmp/b.json"; check "repeat runs give identical summary" $?
cmp -s "$tmp/a.csv" "$tmp/first.csv"; check "file and stdout CSV identical" $?
[ -z "$(ls -A "$tmp" | grep '\.tmp\.')" ]; check "no temporary files left" $?

# bad input: exit 2, one message naming file:line, nothing created and nothing truncated
printf '[scenario]\nname = x\nduration = 10\n[aircraft]\ntype = a319\nmass = 90000\ncg = 21\n[controls]\nthrust = 10\n' >"$tmp/bad.ini"
echo "precious" >"$tmp/keep.csv"
expect_status "bad mass" 2 "$bin" simulate "$tmp/bad.ini" -o "$tmp/keep.csv" --summary "$tmp/new.json"
expect_stderr "bad mass message" "bad.ini:6: [aircraft] mass = 90000: Airbus A319-100 operating mass out of range; allowed 35400 to 75500 kg"
[ "$(cat "$tmp/keep.csv")" = "precious" ]; check "existing output untouched on bad input" $?
[ ! -e "$tmp/new.json" ]; check "no summary created on bad input" $?
[ "$(wc -l <"$tmp/err")" -eq 1 ]; check "one message line" $?

expect_status "missing scenario" 2 "$bin" simulate "$tmp/none.ini" -o "$tmp/none.csv"
expect_stderr "missing scenario message" "none.ini: cannot open: No such file or directory"
[ ! -e "$tmp/none.csv" ]; check "no csv created for missing scenario" $?

# runtime failure: unwritable output directory -> exit 1 naming the path
expect_status "unwritable output" 1 "$bin" simulate "$src/scenarios/lane_change_heavy_fwd.ini" -o "$tmp/no/such/dir/x.csv"
expect_stderr "unwritable output message" "$tmp/no/such/dir/x.csv: cannot create: No such file or directory"

# full disk -> exit 1, the final name never appears
if [ -w /dev/full ]; then
  expect_status "stdout to a full disk" 1 sh -c "'$bin' simulate '$src/scenarios/lane_change_heavy_fwd.ini' >/dev/full"
  expect_stderr "full disk message" "write failed"
fi

# assets: an explicit directory without the aircraft is reported with the places searched
expect_status "assets flag" 0 "$bin" simulate "$src/scenarios/takeoff_validation.ini" --assets "$src/assets" -o "$tmp/t.csv"

# Physics II: the paper scenarios print no warning; a linear-law run past the friction bound says so
# on one stderr line and in the summary, and still succeeds; a bad runway condition is exit 2
expect_status "paper scenario, no warning" 0 "$bin" simulate "$src/scenarios/lane_change_heavy_fwd.ini" -o "$tmp/p.csv"
[ ! -s "$tmp/err" ]; check "paper scenario: stderr empty" $?
printf '[scenario]\nname = skid\nduration = 3\n[aircraft]\ntype = a319\nmass = 62400\ncg = 21\ntyres = linear\n[initial]\nvx = 30\n[controls]\nthrust = 0\nsteering = 0:0, 1:0, 1.02:75\n' >"$tmp/skid.ini"
expect_status "linear law past the bound" 0 "$bin" simulate "$tmp/skid.ini" -o "$tmp/skid.csv" --summary "$tmp/skid.json"
# (the step in steering is slewed at the nose wheel's 12 deg/s since Physics III: the bound is passed later)
expect_stderr "friction warning" "taxisim: skid: warning: tyres = linear goes past the tyre friction bound (|F| <= mu Fz): nose gear from t = 2.06 s"
[ "$(wc -l <"$tmp/err")" -eq 1 ]; check "friction warning: one line" $?
grep -q '"kind":	"friction_exceeded"' "$tmp/skid.json" && grep -q 'tyres = linear goes past' "$tmp/skid.json"
check "friction warning in the summary" $?
sed 's/^tyres = linear/tyres = saturating/' "$tmp/skid.ini" >"$tmp/skid2.ini"
expect_status "saturating law, same input" 0 "$bin" simulate "$tmp/skid2.ini" -o "$tmp/skid2.csv"
[ ! -s "$tmp/err" ]; check "saturating law: no warning" $?
expect_status "rto summary" 0 "$bin" simulate "$src/scenarios/rto_dry.ini" -o "$tmp/rto.csv" --summary "$tmp/rto.json"
grep -q '"stop":	{' "$tmp/rto.json" && grep -q '"decel_mps2"' "$tmp/rto.json" && grep -q '"kind":	"autobrake_engaged"' "$tmp/rto.json"
check "rto summary: stop, peak deceleration, events" $?
printf '[scenario]\nname = r\nduration = 2\n[aircraft]\ntype = a319\nmass = 60000\ncg = 25\n[controls]\nthrust = 10\n[environment]\nrunway_condition = mud\n' >"$tmp/mud.ini"
echo "precious" >"$tmp/keep2.csv"
expect_status "bad runway condition" 2 "$bin" simulate "$tmp/mud.ini" -o "$tmp/keep2.csv"
expect_stderr "bad runway condition message" "mud.ini:11: [environment] runway_condition = mud: unknown runway condition; allowed: dry | wet"
[ "$(cat "$tmp/keep2.csv")" = "precious" ]; check "bad runway condition: output untouched" $?

# ---- taxisim run -------------------------------------------------------------------------------
lc="$src/scenarios/lane_change_heavy_fwd.ini"
expect_status "help run" 0 "$bin" help run
grep -q 'taxisim run SCENARIO' "$tmp/out"; check "help run text" $?

# bad render settings: exit 2 before anything is written
for bad in "--width 15" "--height 7681" "--width 12.5" "--fps 0" "--fps 241" "--camera sideways" "--png-level 10" \
           "--start 5 --end 2" "--end 31" "--backend glx" "--view-width 3"; do
  # shellcheck disable=SC2086
  expect_status "run $bad" 2 "$bin" run "$lc" -o "$tmp/badrun" $bad --quiet
  [ ! -e "$tmp/badrun" ]; check "nothing written for $bad" $?
done
expect_status "run unknown camera" 2 "$bin" run "$lc" -o "$tmp/badrun" --camera sideways --quiet
expect_stderr "camera message" "--camera sideways: unknown camera; allowed: follow | follow_north | overview"
expect_status "run bad width" 2 "$bin" run "$lc" -o "$tmp/badrun" --width 15 --quiet
expect_stderr "width message" "--width 15: frame size out of range; allowed 16 to 7680 px"
printf '[scenario]\nname = r\nduration = 2\n[aircraft]\ntype = a319\nmass = 60000\ncg = 25\n[controls]\nthrust = 10\n[render]\nwidth = 8000\n' >"$tmp/badrender.ini"
expect_status "scenario render width" 2 "$bin" run "$tmp/badrender.ini" -o "$tmp/badrun" --quiet
expect_stderr "scenario render width message" "badrender.ini:11: [render] width = 8000: frame size out of range; allowed 16 to 7680 px"
[ ! -e "$tmp/badrun" ]; check "nothing written for a bad [render] section" $?
expect_status "bad backend variable" 2 env TAXISIM_GL_BACKEND=glide "$bin" run "$lc" -o "$tmp/badrun" --quiet
expect_stderr "bad backend variable message" "TAXISIM_GL_BACKEND=glide is not a backend"

# a GL context that cannot be created: exit 1, naming the backend and why
expect_status "no GL context" 1 env GALLIUM_DRIVER=zink "$bin" run "$lc" -o "$tmp/noctx" --end 0.1 --quiet
expect_stderr "no GL context message" "backend osmesa: GALLIUM_DRIVER=zink"

# frames: (end - start) x fps + 1, valid PNGs, byte-identical across runs, thread counts and backends
expect_status "run short" 0 "$bin" run "$lc" -o "$tmp/r1" --width 320 --height 180 --fps 10 --start 6 --end 8 --quiet
[ "$(ls "$tmp/r1/lane_change_heavy_fwd/frames" | wc -l)" -eq 21 ]; check "21 frames for 2 s at 10 fps" $?
[ -s "$tmp/r1/lane_change_heavy_fwd/trajectory.csv" ] && [ -s "$tmp/r1/lane_change_heavy_fwd/summary.json" ]
check "run writes trajectory and summary" $?
pngcheck -q "$tmp/r1/lane_change_heavy_fwd/frames/"*.png >/dev/null; check "pngcheck accepts every frame" $?
expect_status "run again, 1 thread" 0 "$bin" run "$lc" -o "$tmp/r2" --width 320 --height 180 --fps 10 --start 6 --end 8 --threads 1 --quiet
expect_status "run again, egl" 0 "$bin" run "$lc" -o "$tmp/r3" --width 320 --height 180 --fps 10 --start 6 --end 8 --threads 3 --backend egl --quiet
diff -r "$tmp/r1/lane_change_heavy_fwd/frames" "$tmp/r2/lane_change_heavy_fwd/frames" >/dev/null
check "frames byte-identical across runs and thread counts" $?
diff -r "$tmp/r1/lane_change_heavy_fwd/frames" "$tmp/r3/lane_change_heavy_fwd/frames" >/dev/null
check "frames byte-identical across backends" $?
cmp -s "$tmp/r1/lane_change_heavy_fwd/trajectory.csv" "$tmp/a.csv"; check "run's CSV equals simulate's" $?

# the whole maneuver: duration x fps + 1 frames; a shorter rerun leaves no stale frames behind
expect_status "run full length" 0 "$bin" run "$lc" -o "$tmp/full" --width 64 --height 36 --quiet
[ "$(ls "$tmp/full/lane_change_heavy_fwd/frames" | wc -l)" -eq 901 ]; check "901 frames for 30 s at 30 fps" $?
expect_status "rerun shorter" 0 "$bin" run "$lc" -o "$tmp/full" --width 64 --height 36 --end 1 --quiet
[ "$(ls "$tmp/full/lane_change_heavy_fwd/frames" | wc -l)" -eq 31 ]; check "no stale frames after a shorter rerun" $?

# several scenarios in one command; an unwritable output folder fails with exit 1
expect_status "two scenarios" 0 "$bin" run "$lc" "$src/scenarios/takeoff_validation.ini" -o "$tmp/two" --width 64 --height 36 --end 0.5 --quiet
[ -d "$tmp/two/takeoff_validation/frames" ] && [ -d "$tmp/two/lane_change_heavy_fwd/frames" ]; check "one folder per scenario" $?
expect_status "unwritable run folder" 1 "$bin" run "$lc" -o /proc/taxisim --end 0.1 --quiet
expect_stderr "unwritable run folder message" "/proc/taxisim: cannot create the folder"

# slow motion: --speed 0.5 doubles the frames of a segment
expect_status "speed 0.5" 0 "$bin" run "$lc" -o "$tmp/slow" --width 64 --height 36 --fps 10 --end 2 --no-video --speed 0.5 --quiet
[ "$(ls "$tmp/slow/lane_change_heavy_fwd/frames" | wc -l)" -eq 41 ]; check "speed 0.5: 41 frames for 2 s at 10 fps" $?
expect_status "speed out of range" 2 "$bin" run "$lc" -o "$tmp/slow2" --speed 0 --quiet

# strip charts: known channels only
expect_status "charts" 0 "$bin" run "$lc" -o "$tmp/ch" --width 320 --height 180 --fps 5 --end 1 --no-video --charts vx,r,alpha_l --quiet
expect_status "charts unknown" 2 "$bin" run "$lc" -o "$tmp/ch2" --charts vx,speed --quiet
expect_stderr "charts message" "--charts vx,speed: unknown channel 'speed'; channels: psi, vx, vy, r, delta, alpha_n, alpha_l, alpha_r"

printf '[scenario]\nname = rc\nduration = 1\n[aircraft]\ntype = a319\nmass = 60000\ncg = 25\n[controls]\nthrust = 10\n[render]\ncharts = vx,bogus\n' >"$tmp/rc.ini"
expect_status "[render] charts unknown" 2 "$bin" run "$tmp/rc.ini" -o "$tmp/rc" --quiet
expect_stderr "[render] charts message" "rc.ini:11: [render] charts = vx,bogus"

# display units: aviation is accepted, anything else refused; the CSV stays SI either way
expect_status "units aviation" 0 "$bin" run "$lc" -o "$tmp/kt" --width 64 --height 36 --fps 5 --end 1 --no-video --units aviation --quiet
head -n 1 "$tmp/kt/lane_change_heavy_fwd/trajectory.csv" | grep -q '^t_s,x_m,y_m,psi_deg,vx_mps'; check "units: the CSV stays SI" $?
expect_status "units unknown" 2 "$bin" run "$lc" -o "$tmp/kt2" --units imperial --quiet
expect_stderr "units message" "--units imperial: unknown units; use si or aviation"

# Tacview: --acmi needs a [location]; with one, NAME.acmi at the video's frame times
expect_status "acmi without location" 2 "$bin" run "$src/scenarios/takeoff_validation.ini" -o "$tmp/acmi0" --acmi --quiet
expect_stderr "acmi without location message" "--acmi needs a [location] section"
[ ! -e "$tmp/acmi0" ]; check "acmi without location: nothing written" $?
expect_status "acmi" 0 "$bin" run "$lc" -o "$tmp/acmi" --width 64 --height 36 --fps 10 --end 2 --no-video --acmi --quiet
a="$tmp/acmi/lane_change_heavy_fwd/lane_change_heavy_fwd.acmi"
head -n 1 "$a" | grep -qx 'FileType=text/acmi/tacview'; check "acmi header" $?
[ "$(grep -c '^#' "$a")" -eq 21 ]; check "acmi: one time frame per video frame (21)" $?
expect_status "acmi slow motion" 0 "$bin" run "$lc" -o "$tmp/acmi2" --width 64 --height 36 --fps 10 --end 2 --no-video --acmi --speed 0.5 --quiet
a2="$tmp/acmi2/lane_change_heavy_fwd/lane_change_heavy_fwd.acmi"
[ "$(grep -c '^#' "$a2")" -eq 41 ] && [ "$(grep '^#' "$a2" | tail -n 1)" = "#4.0000" ]; check "acmi at --speed 0.5: 41 frames on the video's 4 s clock" $?

# progress on a terminal (a pseudo-terminal from script(1), 50 columns): one line, cut to fit,
# no estimate before one is known; -j shows every scenario in it and ends with the output paths
on_tty() { script -qec "stty cols 50; $*" /dev/null; }
# the widest progress line: split at carriage returns, drop the erase-line sequence
widest() { tr '\r' '\n' <"$1" | sed 's/\x1b\[K//g' | awk '{ if (length($0) > w) w = length($0) } END { print w + 0 }'; }
on_tty "'$bin' run '$lc' '$src/scenarios/rto_dry.ini' -j 2 -o '$tmp/tty' --width 320 --height 180 --fps 10 --end 3 --no-video" >"$tmp/tty.log" 2>&1
grep -q '/2 done; ' "$tmp/tty.log"; check "progress -j: one line for the scenarios" $?
! tr '\r' '\n' <"$tmp/tty.log" | grep -q '^.*done;.*done;'; check "progress -j: one line at a time" $?
grep -q 'rto_dry: .*tty/rto_dry/ (trajectory.csv' "$tmp/tty.log" && grep -q 'lane_change_heavy_fwd: .*tty/lane_change_heavy_fwd/ (' "$tmp/tty.log"
check "progress -j: ends with each scenario's output paths" $?
on_tty "'$bin' run '$lc' -o '$tmp/tty1' --width 320 --height 180 --fps 10 --end 3 --no-video" >"$tmp/tty1.log" 2>&1
grep -q 'lane_change_heavy_fwd: rendered' "$tmp/tty1.log"; check "progress: shown on a terminal" $?
! grep -q ' 0 s left' "$tmp/tty1.log" "$tmp/tty.log"; check "progress: no '0 s left'" $?
on_tty "'$bin' diff '$tmp/tty/rto_dry/frames' '$tmp/tty/rto_dry/frames'" >"$tmp/tty2.log" 2>&1
grep -q 'diff: [0-9]*/31 pairs' "$tmp/tty2.log"; check "progress: diff of folders" $?
for f in tty tty1 tty2; do
  # output path lines go to stdout and may be longer; progress lines are the ones with \r before them
  w=$(tr '\n' '\r' <"$tmp/$f.log" | tr '\r' '\n' | grep -E 'rendered|done|diff:' | grep -v '(trajectory' | sed 's/\x1b\[K//g' |
      awk '{ if (length($0) > w) w = length($0) } END { print w + 0 }')
  [ "$w" -le 49 ] && [ "$w" -gt 10 ]; check "progress fits 50 columns ($f: widest $w)" $?
done

finish
