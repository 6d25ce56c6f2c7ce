#!/bin/sh
# Quick start: install what is missing, build, and run the main job on the default scenario.
set -eu
cd "$(dirname "$0")/.."
scripts/setup.sh build
mkdir -p out/lane_change_heavy_fwd
build/taxisim simulate scenarios/lane_change_heavy_fwd.ini \
  -o out/lane_change_heavy_fwd/trajectory.csv \
  --summary out/lane_change_heavy_fwd/summary.json
echo "taxisim: outputs in $(pwd)/out/lane_change_heavy_fwd/ (trajectory.csv, summary.json)"
