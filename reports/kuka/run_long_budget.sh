#!/bin/sh
# The KUKA runs of `run_signed_gravity.sh` that ended without a plant because a fit stopped at
# its iteration budget, rerun with --max-iterations 20000 (4x the jackknife runs' 5000):
# whether the budget or the cost decides them. Axis 2, `gravity_sign: any`, the jackknife
# (K = 10): A from A's estimates (its refit without block 9 stopped at 5000), the best of 16
# starts on A (block 3) and on B from A's estimates (blocks 7 and 10); axis 3 A, one start (its
# last solve stopped at the spec's 1000). Writes reports/kuka/out/long_budget/<name>.{txt,yaml}:
# 4 runs, 19 minutes on 2 cores.
#
#   reports/kuka/run_long_budget.sh [build/src/app/ninatune] [../shared/datasets/kuka_kr300]
set -u
BIN=${1:-build/src/app/ninatune}
HERE=$(dirname "$0")
DATA=${2:-$HERE/../../../shared/datasets/kuka_kr300}
OUT=$HERE/out/long_budget
mkdir -p "$OUT"
rm -f "$OUT"/*.yaml "$OUT"/*.txt  # no stale plant or rejected file from an earlier run
# One run: its name, the axis, the recording, the spec variant, then any further flags.
run() {
  name=$1 axis=$2 rec=$3 variant=$4
  shift 4
  timeout 3600 "$BIN" identify --model rig --log "$DATA/kuka_${rec}_axes23.csv" \
    --spec "$HERE/../../configs/identification/kuka_axis${axis}_$variant.yaml" \
    "$@" --out "$OUT/$name.yaml" > "$OUT/$name.txt" 2>&1
  echo "exit $?" >> "$OUT/$name.txt"
}
JK="--jackknife 10 --threads 2 --max-iterations 20000"
# shellcheck disable=SC2086
run axis2_A_scale_priors_start_signed_gravity_jk10_20k 2 A scale_priors_start_signed_gravity $JK
# shellcheck disable=SC2086
run axis2_A_scale_priors_signed_gravity_starts16_jk10_20k 2 A scale_priors_signed_gravity --starts 16 --start-seed 1 $JK
# shellcheck disable=SC2086
run axis2_B_scale_priors_start_signed_gravity_starts16_jk10_20k 2 B scale_priors_start_signed_gravity --starts 16 --start-seed 1 $JK
run axis3_A_scale_priors_signed_gravity_20k 3 A scale_priors_signed_gravity --threads 2 --max-iterations 20000
