#!/usr/bin/env bash
# Builds ninatune and runs the bundled example: the paper's Section 6 closed loop (two-link
# flexible arm of Table 1, NINA with the Table 2 gains, the 10 s sinusoid), continuous mode.
# Usage: scripts/run_example.sh [OUT_DIR]   (default: out/section6)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/section6}
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build build --parallel "$(nproc)" --target ninatune
./build/src/app/ninatune simulate \
  --plant configs/plants/two_link_table1.yaml \
  --gains configs/gains/two_link_table2.yaml \
  --scenario configs/scenarios/section6_sinusoid.yaml \
  --out "$out"
