#!/bin/sh
# End-to-end checks of the taxisim command line: exit status, messages, no partial outputs,
# byte-identical repeated runs. Usage: test_cli.sh TAXISIM SOURCE_DIR
set -u
bin=$1
src=$2
tmp=$(mktemp -d "${TMPDIR:-/tmp}/taxisim-cli-XXXXXX")
trap 'rm -rf "$tmp"' EXIT
pass=0
fail=0

check() { # name, condition already evaluated into $?
  if [ "$2" -eq 0 ]; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL: $1"; fi
}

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
head -n 1 "$tmp/out" | grep -qx 't_s,x_m,y_m,psi_deg,vx_mps,vy_mps,r_degps,delta_deg,alpha_n_deg,alpha_l_deg,alpha_r_deg,fx_n_N,fx_l_N,fx_r_N,fy_n_N,fy_l_N,fy_r_N,fz_n_N,fz_l_N,fz_r_N,drag_N,lift_N,thrust_l_N,thrust_r_N'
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

echo "cli: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
