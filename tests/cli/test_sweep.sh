#!/bin/sh
# taxisim sweep: -j 2, GNU parallel (--index env from PARALLEL_SEQ) and a Slurm-style loop
# (SLURM_ARRAY_TASK_ID) give byte-identical results.csv; a killed sweep re-run gives the same
# table; same seed same draws, another seed other draws; a failed case is a row; exit codes.
# Usage: test_sweep.sh TAXISIM SOURCE_DIR
SUITE=sweep
. "$(dirname "$0")/common.sh" "$@"
base="$src/scenarios/lane_change_heavy_fwd.ini"
# 3 masses x 2 CGs x 2 draws of the initial speed = 12 cases; a speed drawn below 0 (the
# scenario allows 0 to 120 m/s) is a failed case
plan() { # plan FILE NAME SEED [EXTRA VARY LINE]
  cat >"$1" <<EOT
[sweep]
name = $2
base = $base
seed = $3
runs = 2
metrics = final.y_m, peaks.abs_yaw_rate_degps, final.at_rest, stop.distance_m
[vary]
scenario.duration = 20
aircraft.mass = 50000, 60000, 70000
aircraft.cg = 20, 30
initial.vx = normal(5, 5)
${4:-}
EOT
}
plan "$tmp/p.ini" mc 7
n=12

"$bin" sweep "$tmp/p.ini" --list >"$tmp/list" 2>"$tmp/err"; check "--list: exit 0" $?
head -1 "$tmp/list" | grep -q "mc: 12 cases (6 grid points x 2 runs), seed 7"; check "--list: the count" $?
[ "$(wc -l <"$tmp/list")" -eq $((n + 2)) ]; check "--list: a line per case" $?
sed -n 2p "$tmp/list" | grep -qx "case,scenario.duration_s,aircraft.mass_kg,aircraft.cg_pct_mac,initial.vx_mps"; check "--list: value columns with units" $?
[ ! -e out ] && [ ! -e "$tmp/out" ]; check "--list writes nothing" $?

"$bin" sweep "$tmp/p.ini" -o "$tmp/j2" -j 2 2>"$tmp/err"; check "-j 2: exit 0 with failed cases" $?
nfail=$(awk -F, 'NR > 2 && $5 < 0 { k++ } END { print k + 0 }' "$tmp/list")
[ "$nfail" -gt 0 ] && grep -q "12 cases: $((n - nfail)) ran, $nfail failed" "$tmp/err"; check "-j 2: $nfail cases failed (speed < 0)" $?
"$bin" sweep merge "$tmp/j2/mc" >"$tmp/merge.out" 2>"$tmp/err"; check "merge: exit 0" $?
[ ! -s "$tmp/merge.out" ] && grep -qx "taxisim sweep merge: $tmp/j2/mc/results.csv: 12 rows, every case" "$tmp/err"
check "merge: says where and how many rows, on stderr" $?
# `help sweep` lists -q: merge takes it (no report line), and refuses the options that are not its own
cp -r "$tmp/j2/mc" "$tmp/mq" && rm "$tmp/mq/results.csv"
"$bin" sweep merge "$tmp/mq" -q >"$tmp/merge.out" 2>"$tmp/err"; [ $? -eq 0 ] && [ ! -s "$tmp/err" ] && [ ! -s "$tmp/merge.out" ] \
  && cmp -s "$tmp/j2/mc/results.csv" "$tmp/mq/results.csv"
check "merge DIR -q: exit 0, results.csv, no report line" $?
"$bin" sweep merge "$tmp/mq" -j 2 2>"$tmp/err"; [ $? -eq 2 ] && grep -qF -- "-j does not apply to merge; it takes DIR/NAME and -q only" "$tmp/err"
check "merge DIR -j 2: exit 2, naming what merge takes" $?
"$bin" help sweep | grep -qF "merge DIR/NAME [-q]"; check "help sweep: says merge takes -q" $?
r="$tmp/j2/mc/results.csv"
head -1 "$r" | grep -qx "case,scenario.duration_s,aircraft.mass_kg,aircraft.cg_pct_mac,initial.vx_mps,final.y_m,peaks.abs_yaw_rate_degps,final.at_rest,stop.distance_m,error"
check "results.csv: header" $?
[ "$(wc -l <"$r")" -eq $((n + 1)) ]; check "results.csv: a row per case" $?
[ "$(awk -F, 'NR > 1 && $5 < 0 && $NF ~ /vx/ { k++ } END { print k + 0 }' "$r")" -eq "$nfail" ]; check "speed < 0: an error row each" $?
[ "$(awk -F, 'NR > 1 && $5 >= 0 && $NF == "" && $6 != "" && $8 == 0 { k++ } END { print k + 0 }' "$r")" -eq $((n - nfail)) ]
check "the others: metrics, no error" $?
grep -q '^[0-9]*,20,[0-9]*,[23]0,-[0-9.e-]*,,,,,.*p.ini:11: \[initial\] vx = -' "$r"; check "error row: the plan's line and the scenario's words" $?
# the drawn speed of case K is the case's alone: rows agree with --list
[ "$(cut -d, -f1-5 "$r" | tail -n +2)" = "$(tail -n +3 "$tmp/list")" ]; check "values in results.csv = --list" $?

# GNU parallel, each call one case from PARALLEL_SEQ
if command -v parallel >/dev/null 2>&1; then
  seq 1 $n | parallel -N0 -j 2 "'$bin' sweep '$tmp/p.ini' -o '$tmp/gp' --index env -q" 2>"$tmp/err"; check "parallel: exit 0" $?
  grep -q "from PARALLEL_SEQ" "$tmp/err"; check "parallel: says where the index came from" $?
  "$bin" sweep merge "$tmp/gp/mc" && cmp -s "$r" "$tmp/gp/mc/results.csv"; check "parallel + merge = -j 2, byte for byte" $?
else
  check "GNU parallel is installed (scripts/setup.sh)" 1
fi

# a Slurm job array, one task per case
k=0
while [ $k -lt $n ]; do
  SLURM_ARRAY_TASK_ID=$k PARALLEL_SEQ=99 "$bin" sweep "$tmp/p.ini" -o "$tmp/sl" --index env 2>>"$tmp/slerr" || echo "case $k failed"
  k=$((k + 1))
done
grep -q "case 11 from SLURM_ARRAY_TASK_ID=11" "$tmp/slerr"; check "Slurm: the index from SLURM_ARRAY_TASK_ID first" $?
"$bin" sweep merge "$tmp/sl/mc" && cmp -s "$r" "$tmp/sl/mc/results.csv"; check "Slurm loop + merge = -j 2, byte for byte" $?
JOB_COMPLETION_INDEX=3 "$bin" sweep "$tmp/p.ini" -o "$tmp/k8" --index env 2>"$tmp/err" && grep -q "case 3 from JOB_COMPLETION_INDEX=3" "$tmp/err"
check "Kubernetes: JOB_COMPLETION_INDEX" $?
cmp -s "$tmp/k8/mc/cases/3/summary.json" "$tmp/j2/mc/cases/3/summary.json"; check "one case alone = the same case in -j 2" $?

# merge names what is missing, writes the rest, exit 1
"$bin" sweep merge "$tmp/k8/mc" 2>"$tmp/err"; [ $? -eq 1 ]; check "merge with missing cases: exit 1" $?
grep -q "11 of 12 cases missing: 0-2, 4-11" "$tmp/err"; check "merge: the missing indices" $?
[ "$(wc -l <"$tmp/k8/mc/results.csv")" -eq 2 ]; check "merge: the cases that are there" $?

# re-runs skip finished cases; --force runs them again, to the same bytes
"$bin" sweep "$tmp/p.ini" -o "$tmp/j2" -j 2 2>"$tmp/err" && grep -q "0 ran, 0 failed (an error in their row), 12 already done" "$tmp/err"
check "re-run: skips finished cases" $?
cp "$tmp/j2/mc/cases/5/summary.json" "$tmp/c5"
"$bin" sweep "$tmp/p.ini" -o "$tmp/j2" --force --index 5 2>"$tmp/err" && grep -q "1 ran" "$tmp/err" && cmp -s "$tmp/c5" "$tmp/j2/mc/cases/5/summary.json"
check "--force: runs again, same bytes" $?

# killed mid-way (SIGKILL: nothing can clean up), then re-run: the same table
cat >"$tmp/slow.ini" <<EOT
[sweep]
name = slow
base = $base
[vary]
scenario.duration = 120
scenario.sample_rate = 1000
aircraft.mass = 50000, 55000, 60000, 65000, 70000, 75000
EOT
"$bin" sweep "$tmp/slow.ini" -o "$tmp/ref" -j 2 -q && "$bin" sweep merge "$tmp/ref/slow"; check "slow plan: reference" $?
"$bin" sweep "$tmp/slow.ini" -o "$tmp/kill" -q &
pid=$!
sleep 0.5
kill -KILL $pid
wait $pid 2>/dev/null
done_n=$(ls "$tmp"/kill/slow/cases/*/summary.json 2>/dev/null | wc -l)
[ "$done_n" -lt 6 ]; check "SIGKILL: stopped mid-way ($done_n of 6 done)" $?
"$bin" sweep "$tmp/slow.ini" -o "$tmp/kill" -j 2 2>"$tmp/err" && grep -q "$done_n already done" "$tmp/err"
check "re-run after SIGKILL: the finished cases skipped" $?
"$bin" sweep merge "$tmp/kill/slow" && cmp -s "$tmp/ref/slow/results.csv" "$tmp/kill/slow/results.csv"; check "killed and re-run = uninterrupted" $?
# SIGTERM: stops cleanly, 143
"$bin" sweep "$tmp/slow.ini" -o "$tmp/term" -q 2>/dev/null &
pid=$!
sleep 0.5
kill -TERM $pid
wait $pid; [ $? -eq 143 ]; check "SIGTERM: exit 143" $?
[ -z "$(find "$tmp/term" -name '*.tmp*')" ]; check "SIGTERM: no temporary left" $?

# the same seed gives the same draws, another seed others (the grid the same)
"$bin" sweep "$tmp/p.ini" --list >"$tmp/list2"; cmp -s "$tmp/list" "$tmp/list2"; check "same seed: same draws" $?
plan "$tmp/p8.ini" mc 8
"$bin" sweep "$tmp/p8.ini" --list | tail -n +3 >"$tmp/list8"
[ "$(cut -d, -f1-4 "$tmp/list8")" = "$(tail -n +3 "$tmp/list" | cut -d, -f1-4)" ]; check "other seed: the same grid" $?
[ "$(tail -n +3 "$tmp/list" | cut -d, -f5 | sort | comm -12 - "$(cut -d, -f5 "$tmp/list8" | sort >"$tmp/v8"; echo "$tmp/v8")" | wc -l)" -eq 0 ]
check "other seed: other draws" $?
"$bin" sweep "$tmp/p8.ini" -o "$tmp/j2" 2>/dev/null; [ $? -eq 2 ]; check "another plan in the folder: exit 2" $?

# bad input: exit 2, the plan's line, nothing written
cd "$tmp" || exit 1
plan "$tmp/bad.ini" bad 7 "aircraft.cg = 20, 90"
"$bin" sweep "$tmp/bad.ini" 2>"$tmp/err"; [ $? -eq 2 ]; check "bad: vary line given twice: exit 2" $?
sed 's/60000,/80000,/' "$tmp/p.ini" >"$tmp/bad.ini"
"$bin" sweep "$tmp/bad.ini" 2>"$tmp/err"; [ $? -eq 2 ] && grep -q "bad.ini:9: \[aircraft\] mass = 80000: .*allowed 35400 to 75500 kg" "$tmp/err"
check "bad: a list value over the aircraft's limit: exit 2 before any case" $?
plan "$tmp/bad.ini" bad 7 "aircraft.flaps = clean, 3"
"$bin" sweep "$tmp/bad.ini" 2>"$tmp/err"; [ $? -eq 2 ]; check "bad: a list value the scenario refuses: exit 2" $?
grep -q "bad.ini:12: \[aircraft\] flaps = 3: " "$tmp/err"; check "bad: the plan's file and line" $?
plan "$tmp/bad.ini" bad 7 "aircraft.wingspan = 1"
"$bin" sweep "$tmp/bad.ini" 2>"$tmp/err"; [ $? -eq 2 ] && grep -q "bad.ini:12: \[vary\] aircraft.wingspan = 1: \[aircraft\] wingspan: unknown key" "$tmp/err"; check "bad: unknown scenario key: exit 2" $?
# an unknown section or key is the plan's (its file and line, never the base's), before any case
plan "$tmp/bad.ini" bad 7 "aircraf.cg = 15:5:40"
"$bin" sweep "$tmp/bad.ini" 2>"$tmp/err"; [ $? -eq 2 ] \
  && grep -qF "bad.ini:12: [vary] aircraf.cg = 15:5:40: unknown section [aircraf] (a typo?); allowed: [scenario], [aircraft]," "$tmp/err" \
  && [ "$(grep -c lane_change_heavy_fwd "$tmp/err")" -eq 0 ]
check "bad: unknown section in [vary]: exit 2, the plan's file and line, the allowed sections" $?
plan "$tmp/bad.ini" bad 7 "aircraft.cgg = normal(25, 2)"
"$bin" sweep "$tmp/bad.ini" -o "$tmp/cgg" 2>"$tmp/err"; [ $? -eq 2 ] && [ ! -e "$tmp/cgg" ] \
  && grep -qF "bad.ini:12: [vary] aircraft.cgg = normal(25, 2): [aircraft] cgg: unknown key (a typo?); keys of [aircraft]: type, mass, cg," "$tmp/err"
check "bad: a distribution on an unknown key: exit 2 before any case (was: every case failed, exit 0)" $?
# a misspelt metric is a plan error; one that only some runs have (a stop distance) is allowed
sed 's/^metrics = .*/metrics = final.y_m,\n  final.nope/' "$tmp/p.ini" >"$tmp/bad.ini"
"$bin" sweep "$tmp/bad.ini" -o "$tmp/nope" 2>"$tmp/err"; [ $? -eq 2 ] && [ ! -e "$tmp/nope" ] \
  && grep -qF "bad.ini:6: [sweep] metrics: unknown metric final.nope: summary.json has no final.nope; final has t_s, x_m, y_m," "$tmp/err"
check "bad: a misspelt metric: exit 2, the plan's line, the keys there (was: an empty column, exit 0)" $?
sed 's/^metrics = .*/metrics = peaks.abs_slip_deg/' "$tmp/p.ini" >"$tmp/bad.ini"
"$bin" sweep "$tmp/bad.ini" --list 2>"$tmp/err" >/dev/null; [ $? -eq 2 ] && grep -qF "give one of its members: nose, left, right" "$tmp/err"
check "bad: a metric that is a group: exit 2, its members named" $?
sed 's/^metrics = .*/metrics = stop.distance_m, pavement.min_margin_m.nose, sweep.values.aircraft.mass_kg, sweep.case/' "$tmp/p.ini" >"$tmp/ok.ini"
"$bin" sweep "$tmp/ok.ini" --list >/dev/null 2>"$tmp/err"; check "metrics that apply to some runs only (a stop, an [airport]), sweep.*: accepted" $?
printf '[sweep]\nname = x\nbase = nothere.ini\n' >"$tmp/bad.ini"
"$bin" sweep "$tmp/bad.ini" 2>"$tmp/err"; [ $? -eq 2 ] && grep -q "bad.ini:3: \[sweep\] base = nothere.ini" "$tmp/err"; check "bad: missing base: exit 2" $?
[ ! -e "$tmp/out" ]; check "bad plans write nothing" $?
"$bin" sweep "$tmp/p.ini" --index 12 -o "$tmp/i" 2>/dev/null; [ $? -eq 2 ]; check "--index 12 of 12: exit 2" $?
"$bin" sweep "$tmp/p.ini" --index x -o "$tmp/i" 2>/dev/null; [ $? -eq 2 ]; check "--index x: exit 2" $?
env -u SLURM_ARRAY_TASK_ID -u JOB_COMPLETION_INDEX -u PARALLEL_SEQ "$bin" sweep "$tmp/p.ini" --index env -o "$tmp/i" 2>/dev/null
[ $? -eq 2 ]; check "--index env without a variable: exit 2" $?
PARALLEL_SEQ=0 "$bin" sweep "$tmp/p.ini" --index env -o "$tmp/i" 2>/dev/null; [ $? -eq 2 ]; check "PARALLEL_SEQ=0: exit 2" $?
[ ! -e "$tmp/i" ]; check "bad --index writes nothing" $?
"$bin" sweep "$tmp/p.ini" --list --index 1 2>/dev/null; [ $? -eq 2 ]; check "--list with --index: exit 2" $?
"$bin" sweep "$tmp/p.ini" -j 0 2>/dev/null; [ $? -eq 2 ]; check "-j 0: exit 2" $?
"$bin" sweep merge 2>/dev/null; [ $? -eq 2 ]; check "merge without a folder: exit 2" $?
"$bin" sweep merge "$tmp/nothere" 2>/dev/null; [ $? -eq 1 ]; check "merge of no sweep: exit 1" $?
# figures of the results: spread over one value, heat map over two, bad keys refused
"$bin" plot --sweep "$r" --x aircraft.mass --metric peaks.abs_yaw_rate_degps -o "$tmp/fig" --width 640 --height 400 >/dev/null \
  && pngcheck -q "$tmp/fig/peaks.abs_yaw_rate_degps_by_aircraft.mass.png" >/dev/null; check "plot --sweep: line plot" $?
"$bin" plot --sweep "$r" --x aircraft.mass --y aircraft.cg --metric final.y_m -o "$tmp/fig" >/dev/null \
  && pngcheck -q "$tmp/fig/final.y_m_by_aircraft.mass_and_aircraft.cg.png" >/dev/null; check "plot --sweep: heat map" $?
"$bin" plot --sweep "$r" --x aircraft.mas --metric final.y_m -o "$tmp/fig2" 2>"$tmp/err"; [ $? -eq 2 ] && grep -q "no such column" "$tmp/err" && [ ! -e "$tmp/fig2" ]
check "plot --sweep: unknown column, exit 2" $?
"$bin" plot --sweep "$r" --metric final.y_m -o "$tmp/fig2" 2>/dev/null; [ $? -eq 2 ]; check "plot --sweep without --x: exit 2" $?
"$bin" plot "$base" --x a -o "$tmp/fig2" 2>/dev/null; [ $? -eq 2 ] && [ ! -e "$tmp/fig2" ]; check "plot --x without --sweep: exit 2" $?

# --render: the worst case by a metric, rendered as run does (small frames, 2 fps)
cat >"$tmp/r.ini" <<EOT
[sweep]
name = rend
base = $base
metrics = final.y_m
[vary]
scenario.duration = 20
render.width = 160
render.height = 96
render.fps = 2
aircraft.mass = 50000, 70000, 60000
EOT
"$bin" sweep "$tmp/r.ini" -o "$tmp/rd" -q -j 2 && "$bin" sweep merge "$tmp/rd/rend"; check "render plan: run and merge" $?
worst=$(awk -F, 'NR > 1 && (w == "" || $7 > best) { best = $7; w = $1 } END { print w }' "$tmp/rd/rend/results.csv")
"$bin" sweep "$tmp/r.ini" -o "$tmp/rd" --render worst --metric final.y_m 2>"$tmp/err"; check "--render worst: exit 0" $?
grep -q "the worst case by final.y_m is $worst " "$tmp/err"; check "--render worst: the case with the largest metric ($worst)" $?
ls "$tmp/rd/rend/render/case_$worst/frames/"*.png >/dev/null 2>&1 && [ -s "$tmp/rd/rend/render/case_$worst/case_$worst.mp4" ]
check "--render worst: frames and video in DIR/NAME/render/case_K/" $?
"$bin" sweep "$tmp/r.ini" -o "$tmp/rd" --render 3 2>"$tmp/err"; [ $? -eq 2 ] && grep -q -- "--render 3: not a case" "$tmp/err"; check "--render 3 of 3: exit 2" $?
"$bin" sweep "$tmp/r.ini" -o "$tmp/rd" --render worst --metric stop.distance_m 2>"$tmp/err"; [ $? -eq 1 ] \
  && grep -q "no case that ran has a number at stop.distance_m" "$tmp/err"
check "--render worst by a metric no case has (none stops): exit 1" $?
"$bin" sweep "$tmp/r.ini" -o "$tmp/rd" --render worst --metric nothere.x 2>"$tmp/err"; [ $? -eq 2 ] \
  && grep -qF -- "--metric nothere.x: summary.json has no nothere; its top level has scenario," "$tmp/err"
check "--render worst by a metric no summary can have: exit 2" $?
"$bin" sweep "$tmp/r.ini" --render 1 -j 2 2>/dev/null; [ $? -eq 2 ]; check "--render with -j: exit 2" $?

# a schedule shifted in time: shift 0 is the base scenario itself, 2 s later is another run
cat >"$tmp/sh.ini" <<EOT
[sweep]
name = sh
base = $base
metrics = final.y_m, final.psi_deg
[vary]
controls.steering = shift 0, 2
EOT
"$bin" sweep "$tmp/sh.ini" -o "$tmp/sh" -q --csv && "$bin" sweep merge "$tmp/sh/sh"; check "shift: run and merge" $?
head -1 "$tmp/sh/sh/results.csv" | grep -qx "case,controls.steering_shift_s,final.y_m,final.psi_deg,error"; check "shift: its column" $?
"$bin" simulate "$base" -o "$tmp/base.csv" --summary "$tmp/base.json"
cmp -s "$tmp/base.csv" "$tmp/sh/sh/cases/0/trajectory.csv"; check "--csv: shift 0's samples = the base's, byte for byte" $?
[ ! -e "$tmp/j2/mc/cases/0/trajectory.csv" ]; check "no --csv: no trajectory.csv" $?
cmp -s "$tmp/base.json" "$tmp/sh/sh/cases/0/summary.json"; [ $? -ne 0 ]  # the case file has "sweep" besides
check "shift 0: a case file of its own" $?
y0=$(sed -n 2p "$tmp/sh/sh/results.csv" | cut -d, -f3); y2=$(sed -n 3p "$tmp/sh/sh/results.csv" | cut -d, -f3)
grep -q "\"y_m\":[[:space:]]*$y0," "$tmp/base.json"; check "shift 0: the base's final y ($y0 m)" $?
[ "$y0" != "$y2" ]; check "shift 2: another run ($y2 m)" $?
printf '[sweep]\nname = s\nbase = %s\n[vary]\ncontrols.brake = scale 0.5\n' "$base" >"$tmp/bad.ini"
"$bin" sweep "$tmp/bad.ini" 2>"$tmp/err"; [ $? -eq 2 ] && grep -q "bad.ini:5: \[vary\] controls.brake: a scale needs the key in the base scenario" "$tmp/err"
check "scale of a key the base lacks: exit 2" $?

# the shipped plan: valid, 5 masses x 6 CGs
"$bin" sweep "$src/sweeps/lane_change_mass_cg.ini" --list >"$tmp/cw" && head -1 "$tmp/cw" | grep -q "30 cases (30 grid points x 1 run)"
check "sweeps/lane_change_mass_cg.ini: 30 cases" $?
# the other shipped plans: valid, with the counts their files say
"$bin" sweep "$src/sweeps/crosswind_envelope.ini" --list >"$tmp/cw" && head -1 "$tmp/cw" | grep -q "32 cases (32 grid points x 1 run)"
check "sweeps/crosswind_envelope.ini: 8 winds x 4 runway conditions" $?
"$bin" sweep "$src/sweeps/turn_180_window.ini" --list >"$tmp/cw" && head -1 "$tmp/cw" | grep -q "108 cases (108 grid points x 1 run)"
check "sweeps/turn_180_window.ini: 12 speeds x 9 timings" $?
"$bin" sweep "$src/sweeps/turn_180_dispersion.ini" --list >"$tmp/cw" && head -1 "$tmp/cw" | grep -q "1000 cases (1 grid points x 1000 runs)"
check "sweeps/turn_180_dispersion.ini: 1000 draws" $?
finish
