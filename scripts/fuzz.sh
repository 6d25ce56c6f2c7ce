#!/bin/sh
# Runs each libFuzzer harness for SECONDS (default 20) from the seed corpus in tests/fuzz/corpus,
# and prints how many inputs each ran. New interesting inputs go to a scratch corpus, not the
# repository. A crash stops with exit 1 and leaves the input in build-fuzz/crashes/: add it to
# tests/fuzz/corpus/<harness>/ (ctest replays it from then on) and fix the bug.
#   scripts/fuzz.sh [SECONDS]
set -eu
cd "$(dirname "$0")/.."
secs=${1:-20}
CC=clang scripts/setup.sh build-fuzz -DTAXISIM_FUZZ=ON -DTAXISIM_TESTS=ON >/dev/null
mkdir -p build-fuzz/crashes
status=0
for h in scenario schedule png plan; do
  work=$(mktemp -d)
  cp tests/fuzz/corpus/$h/* "$work/"
  log=build-fuzz/fuzz_$h.log
  if build-fuzz/tests/fuzz/fuzz_$h -max_total_time="$secs" -print_final_stats=1 -max_len=65536 \
       -artifact_prefix=build-fuzz/crashes/$h- -close_fd_mask=3 "$work" >"$log" 2>&1; then
    runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
    cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1)
    echo "fuzz $h: $runs inputs in $secs s, $cov, no crash (corpus grew to $(ls "$work" | wc -l) files)"
  else
    echo "fuzz $h: CRASH; see $log and build-fuzz/crashes/" >&2
    tail -n 30 "$log" >&2
    status=1
  fi
  rm -rf "$work"
done
exit $status
