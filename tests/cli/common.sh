# Sourced by the end-to-end test scripts, after setting SUITE:
#   SUITE=name; . "$(dirname "$0")/common.sh" "$@"
# gives $bin and $src (the script's two arguments), $tmp (a scratch folder removed at exit),
# check NAME STATUS to count a result, and finish to print "SUITE: N passed, N failed" and
# exit non-zero on a failure.
set -u
bin=$1
src=$2
tmp=$(mktemp -d "${TMPDIR:-/tmp}/taxisim-$SUITE-XXXXXX")
trap 'rm -rf "$tmp"' EXIT
pass=0
fail=0
check() { if [ "$2" -eq 0 ]; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL: $1"; fi; }
finish() {
  echo "$SUITE: $pass passed, $fail failed"
  [ "$fail" -eq 0 ]
}
# update_golden NEW GOLDEN: with TAXISIM_UPDATE_GOLDENS=1, copies NEW over GOLDEN unless their
# pixels are the same (a golden is then kept byte for byte: no churn from another deflate)
update_golden() {
  mkdir -p "$(dirname "$2")"
  if [ -f "$2" ] && "$bin" diff "$2" "$1" --threshold 0 >/dev/null 2>&1; then
    echo "$SUITE: kept $2 (same pixels)"
  else
    cp "$1" "$2" && echo "$SUITE: wrote $2"
  fi
}
# check_golden WHAT NEW GOLDEN: NEW against GOLDEN through taxisim diff (at most 0.05 % of the
# pixels differing), counted as "WHAT matches its golden"; with TAXISIM_UPDATE_GOLDENS=1 the
# golden is rewritten first (update_golden)
check_golden() {
  if [ "${TAXISIM_UPDATE_GOLDENS:-0}" = 1 ]; then
    update_golden "$2" "$3"
  fi
  "$bin" diff "$3" "$2" --max-diff-ratio 0.0005 --quiet >/dev/null
  check "$1 matches its golden" $?
}
