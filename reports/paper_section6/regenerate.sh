#!/usr/bin/env bash
# Regenerates the Section 6 reproduction: runs `ninatune compare` for both Table 2 readings
# and the three robustness studies into out/paper_section6/, then copies the tables, the
# metrics and the figures (not the multi-megabyte traces) next to this script.
# Usage: reports/paper_section6/regenerate.sh   (after scripts/setup.sh; builds if needed)
set -euo pipefail
cd "$(dirname "$0")/../.."
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build build --parallel "$(nproc)" --target ninatune
here=reports/paper_section6
for study in section6 section6_swapped section6_step_impulse section6_link_length section6_stiffness; do
  out=out/paper_section6/$study
  ./build/src/app/ninatune compare --config configs/paper/$study.yaml --out "$out"
  rm -rf "${here:?}/$study"
  mkdir -p "$here/$study"
  cp "$out"/*.md "$out"/*.png "$out"/compare.json "$here/$study/"
  (cd "$out" && find . -name metrics.json) | while read -r m; do
    mkdir -p "$here/$study/$(dirname "$m")"
    cp "$out/$m" "$here/$study/$m"
  done
done
echo "regenerated $here"
