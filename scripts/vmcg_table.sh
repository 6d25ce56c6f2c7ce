#!/bin/sh
# The rudder-only VMCG table (CS 25.149(e), docs/validation.md section 5): runs
# scenarios/engine_failure_takeoff.ini (or FILE) with the engine failing at each V_EF in knots and
# prints the largest deviation towards the dead engine until the ground track is parallel to the
# initial one again, and the lowest V_EF that keeps it within 9.14 m (30 ft).
#   scripts/vmcg_table.sh [TAXISIM [FILE [KT...]]]     e.g. scripts/vmcg_table.sh build/taxisim
set -eu
bin=${1:-build/taxisim}
file=${2:-$(dirname "$0")/../scenarios/engine_failure_takeoff.ini}
[ $# -gt 2 ] && shift 2 || set -- 90 95 100 105 110 115 120 125 130
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
printf 'V_EF_kt deviation_m recovered\n'
vmcg=none
for kt in "$@"; do
  vx=$(awk -v k="$kt" 'BEGIN { printf "%.6f", k * 0.514444 }')
  sed "s/^vx = .*/vx = $vx/" "$file" >"$tmp/s.ini"
  "$bin" simulate "$tmp/s.ini" -o "$tmp/t.csv" >/dev/null
  # columns by name; the deviation is ydev (+ right); the left engine fails, so the dead side is -
  line=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    { if (done) next
      d = $c["ydev_m"]; chi = $c["psi_deg"] + atan2($c["vy_mps"], $c["vx_mps"]) * 57.29577951308232
      if (d < dmin) dmin = d
      if (chi < cmin) cmin = chi
      if (cmin < 0 && chi >= 0) done = 1 }
    END { printf "%.2f %s", -dmin, done ? "yes" : "no" }' "$tmp/t.csv")
  printf '%s %s\n' "$kt" "$line"
  dev=${line% *}
  rec=${line#* }
  if [ "$vmcg" = none ] && [ "$rec" = yes ] && awk -v d="$dev" 'BEGIN { exit !(d <= 9.144) }'; then vmcg=$kt; fi
done
printf 'VMCG (lowest V_EF listed within 9.14 m): %s kt\n' "$vmcg"
