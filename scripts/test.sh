#!/usr/bin/env bash
# Builds ninatune with warnings as errors and runs the whole test suite through ctest.
# Usage: scripts/test.sh [BUILD_DIR]   (default: build). Extra CMake options: $NINATUNE_CMAKE_ARGS.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${1:-build}
# shellcheck disable=SC2086
cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release -DNINATUNE_WERROR=ON ${NINATUNE_CMAKE_ARGS:-}
cmake --build "$build_dir" --parallel "$(nproc)"
ctest --test-dir "$build_dir" --output-on-failure --parallel "$(nproc)" --timeout 600
