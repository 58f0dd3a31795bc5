#!/bin/sh
# The KUKA recordings with `gravity_sign: any` (g_load of either sign; identification/
# experiment_spec.h GravitySign): the specs kuka_axis{2,3}_scale_priors_signed_gravity.yaml and
# kuka_axis2_scale_priors_start_signed_gravity.yaml, which are the scale-prior specs of run.sh
# with that one line more. One start on every axis and recording (on axis 2 from the equation
# error's and from A's estimates, and A + B jointly), the
# jackknife (K = 10) on axis 2 from A's estimates, the best of 16 starts under the jackknife on
# axis 2 A and B (as run_jackknife.sh's last runs) and without it or with K = 5, and 16 starts
# on axis 3. Writes
# reports/kuka/out/signed_gravity/<name>.{txt,yaml} (a folder of its own: run.sh and
# run_jackknife.sh clear theirs): 23 runs.
#
#   reports/kuka/run_signed_gravity.sh [build/src/app/ninatune] [../shared/datasets/kuka_kr300]
set -u
BIN=${1:-build/src/app/ninatune}
HERE=$(dirname "$0")
DATA=${2:-$HERE/../../../shared/datasets/kuka_kr300}
OUT=$HERE/out/signed_gravity
mkdir -p "$OUT"
rm -f "$OUT"/*.yaml "$OUT"/*.txt  # no stale plant or rejected file from an earlier run
# One run: its name, the axis, the recordings (AB: both logs in one fit), the spec variant,
# then any further flags.
run() {
  name=$1 axis=$2 recs=$3 variant=$4
  shift 4
  logs=""
  for rec in $(echo "$recs" | sed 's/./& /g'); do logs="$logs --log $DATA/kuka_${rec}_axes23.csv"; done
  # shellcheck disable=SC2086
  timeout 3600 "$BIN" identify --model rig $logs \
    --spec "$HERE/../../configs/identification/kuka_axis${axis}_$variant.yaml" \
    "$@" --out "$OUT/$name.yaml" > "$OUT/$name.txt" 2>&1
  echo "exit $?" >> "$OUT/$name.txt"
}
# The jackknife as run_jackknife.sh runs it (5000 iterations per solve: its header says why).
JK="--jackknife 10 --threads 2 --max-iterations 5000"
for rec in A B C; do
  run axis2_${rec}_scale_priors_signed_gravity 2 $rec scale_priors_signed_gravity
  run axis2_${rec}_scale_priors_start_signed_gravity 2 $rec scale_priors_start_signed_gravity
  run axis3_${rec}_scale_priors_signed_gravity 3 $rec scale_priors_signed_gravity
done
run axis2_AB_scale_priors_start_signed_gravity 2 AB scale_priors_start_signed_gravity
for rec in A B C; do
  # shellcheck disable=SC2086
  run axis2_${rec}_scale_priors_start_signed_gravity_jk10 2 $rec scale_priors_start_signed_gravity $JK
done
# shellcheck disable=SC2086
run axis2_AB_scale_priors_start_signed_gravity_jk10 2 AB scale_priors_start_signed_gravity $JK
# shellcheck disable=SC2086
run axis2_A_scale_priors_signed_gravity_starts16_jk10 2 A scale_priors_signed_gravity --starts 16 --start-seed 1 $JK
# shellcheck disable=SC2086
run axis2_B_scale_priors_start_signed_gravity_starts16_jk10 2 B scale_priors_start_signed_gravity --starts 16 --start-seed 1 $JK
# The same best of 16 without the jackknife (1000 iterations, as run_starts.sh) and with K = 5.
run axis2_A_scale_priors_signed_gravity_starts16 2 A scale_priors_signed_gravity --starts 16 --start-seed 1 --threads 2
run axis2_B_scale_priors_start_signed_gravity_starts16 2 B scale_priors_start_signed_gravity --starts 16 --start-seed 1 --threads 2
JK5="--jackknife 5 --threads 2 --max-iterations 5000"
# shellcheck disable=SC2086
run axis2_A_scale_priors_signed_gravity_starts16_jk5 2 A scale_priors_signed_gravity --starts 16 --start-seed 1 $JK5
# shellcheck disable=SC2086
run axis2_B_scale_priors_start_signed_gravity_starts16_jk5 2 B scale_priors_start_signed_gravity --starts 16 --start-seed 1 $JK5
for rec in A B C; do
  run axis3_${rec}_scale_priors_signed_gravity_starts16 3 $rec scale_priors_signed_gravity --starts 16 --start-seed 1 --threads 2
done
for f in "$OUT"/axis*.txt; do
  echo "== $(basename "$f" .txt)"
  grep -E "^(channel delays|output error|J_load|b_load|g_load|k_s|k_d|J_motor|b_motor|tau_c_motor|q_load_offset|tau_load_bias|fit on|starts|exit)|identify: [a-z_]+:" "$f"
done
