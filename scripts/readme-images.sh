#!/bin/sh
# Regenerates the pictures of README.md and docs/ (docs/images/) with the commands the text shows,
# after a change to the frames. Review before committing: look at each changed PNG.
# Usage: scripts/readme-images.sh [TAXISIM]      (default build/taxisim)
set -eu
cd "$(dirname "$0")/.."
bin=$(cd "$(dirname "${1:-build/taxisim}")" && pwd)/$(basename "${1:-build/taxisim}")
img=docs/images
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
one() { # NAME then run's arguments: the one frame of a --start T --end T run, as docs/images/NAME.png
  name=$1; shift
  "$bin" run "$@" -o "$tmp/$name" --no-video --quiet
  cp "$(find "$tmp/$name" -name 'frame_000000.png' | head -n 1)" "$img/$name.png"
}
lc=scenarios/lane_change_heavy_fwd.ini
one lane_change_heavy_fwd_t07 "$lc" --start 7 --end 7 --title-card 0
one rto_dry_t46 scenarios/rto_dry.ini --start 46 --end 46 --title-card 0 \
  --charts vx,decel,brake_l,slip_l,use_l --view-width 150
one crosswind_takeoff_25kt_t20 scenarios/crosswind_takeoff_25kt.ini --start 20 --end 20 --title-card 0 \
  --units aviation --charts vx,rudder,beta,ydev
one briefing_charts_caption_t10 "$lc" --start 10 --end 10 --title-card 0 --charts vx,vy,r,psi,delta,alpha_n
one compare_four_cases_t08 scenarios/lane_change_*.ini --compare --charts vx,vy,r,psi --start 8 --end 8 --title-card 0
one compare_grid_four_cases_t12 scenarios/lane_change_*.ini --compare --layout grid --charts vx,r --start 12 --end 12 \
  --title-card 0
one turn_180_runway45_fast_t11_excursion scenarios/turn_180_runway45_fast.ini --start 11 --end 11 --title-card 0 \
  --view-width 110
one lane_change_light_rwd_overview scenarios/lane_change_light_rwd.ini --camera overview --start 30 --end 30 --title-card 0

# the diff image: half a degree more steering in the default scenario, at 8 s, 640x360
cp "$lc" "$tmp/more.ini"
sed -i 's/^steering = .*/steering = 0:0, 2:0, 4:10.5, 9:10.5, 11:-10.5, 15.2:-10.5, 17.2:0/' "$tmp/more.ini"
grep -q '^steering = 0:0, 2:0, 4:10.5' "$tmp/more.ini"
"$bin" run "$lc" -o "$tmp/a" --start 8 --end 8 --title-card 0 --width 640 --height 360 --no-video --quiet
"$bin" run "$tmp/more.ini" --assets "$PWD/assets" -o "$tmp/b" --start 8 --end 8 --title-card 0 --width 640 --height 360 \
  --no-video --quiet
set +e
"$bin" diff "$tmp/a/lane_change_heavy_fwd/frames/frame_000000.png" "$tmp/b/lane_change_heavy_fwd/frames/frame_000000.png" \
  --diff-out "$img/diff_steering_plus_half_degree.png" >/dev/null
[ $? -eq 1 ] || { echo "readme-images: the steering change was not seen by diff" >&2; exit 1; }
set -e

# the paper's figures and the swept-path plan (1000x620 and 1200x900 in the README)
"$bin" plot scenarios/lane_change_*.ini -o "$tmp/fig" --width 1000 --height 620 >/dev/null
for f in vx vy r psi xy; do cp "$tmp/fig/$f.png" "$img/fig_$f.png"; done
"$bin" plot scenarios/taxiway_90_fillet.ini scenarios/taxiway_90_fillet_oversteer.ini -o "$tmp/sw" --width 1200 --height 900 >/dev/null
cp "$tmp/sw/swept.png" "$img/swept_taxiway_90_fillet.png"

# the sweeps' figures
"$bin" sweep sweeps/crosswind_envelope.ini -j 2 -o "$tmp/s" --quiet
"$bin" sweep merge "$tmp/s/crosswind_envelope" -q
"$bin" plot --sweep "$tmp/s/crosswind_envelope/results.csv" --x environment.wind_speed --y environment.runway_condition \
  --metric peaks.abs_lateral_deviation_m --width 1000 --height 620 -o "$tmp/p1" >/dev/null
cp "$tmp"/p1/*.png "$img/sweep_crosswind_envelope.png"
"$bin" sweep sweeps/turn_180_window.ini -j 2 -o "$tmp/s" --quiet
"$bin" sweep merge "$tmp/s/turn_180_window" -q
"$bin" plot --sweep "$tmp/s/turn_180_window/results.csv" --x initial.vx --y controls.tiller \
  --metric pavement.min_margin_m.left --width 1000 --height 620 -o "$tmp/p2" >/dev/null
cp "$tmp"/p2/*.png "$img/sweep_turn_180_window.png"
git status --short "$img"
