#!/usr/bin/env bash
# Builds ninatune and runs the bundled example end to end: the example rig logs in
# configs/examples/ -> identify -> tune (1 kHz, 6 N m limit, on the identified plant) ->
# verify -> export (YAML, JSON, C header, ros2_control) -> report (HTML + Markdown).
# Usage: scripts/run_example.sh [OUT_DIR]   (default: runs/rig). About 25 s on 2 cores after the build.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-runs/rig}
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build build --parallel "$(nproc)" --target ninatune
./build/src/app/ninatune run configs/pipeline/rig.yaml --out "$out"
