#!/bin/sh
# Quick start: install what is missing, build, and run the main job on the default scenario:
# simulate the heavy/forward-CG lane change, render it to PNG frames and assemble the MP4.
set -eu
cd "$(dirname "$0")/.."
scripts/setup.sh build
build/taxisim run scenarios/lane_change_heavy_fwd.ini -o out
echo "taxisim: outputs in $(pwd)/out/lane_change_heavy_fwd/ (trajectory.csv, summary.json, frames/, lane_change_heavy_fwd.mp4)"
