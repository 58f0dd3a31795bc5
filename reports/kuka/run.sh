#!/bin/sh
# The KUKA KR300 R2500 ultra recordings (../shared/datasets/kuka_kr300/, axes 2 and 3,
# recordings A, B, C) through `ninatune identify` with the specs
# configs/identification/kuka_axis{2,3}[_prior|_damping_prior|_scale_priors].yaml (default settings otherwise: channel delays
# estimated, output error), one run per axis and recording. Writes
# reports/kuka/out/<axis>_<rec>[_variant].txt (the printed result) and the plant file or its rejected
# copy beside it, then prints a summary table. README.md quotes these files.
#
#   reports/kuka/run.sh [build/src/app/ninatune] [../shared/datasets/kuka_kr300] [main]
# (then run_starts.sh's 13 runs, about 28 min more on 2 cores, and run_jackknife.sh's 23,
# about 30 min; with the third argument `main`, the 31 runs above alone, leaving those
# scripts' outputs as they are)
set -u
BIN=${1:-build/src/app/ninatune}
HERE=$(dirname "$0")
DATA=${2:-$HERE/../../../shared/datasets/kuka_kr300}
OUT=$HERE/out
ONLY=${3:-all}
mkdir -p "$OUT"
if [ "$ONLY" = main ]; then
  # no stale plant or rejected file from an earlier run: every output but the starts' and
  # the jackknife's
  find "$OUT" -maxdepth 1 \( -name '*.yaml' -o -name '*.txt' \) ! -name '*_starts*' ! -name '*_jk*' -exec rm -f {} +
else
  rm -f "$OUT"/*.yaml "$OUT"/*.txt  # no stale plant or rejected file from an earlier run
fi
# Each axis four times: the spec as it is, with the stiffness prior (kuka_axis<N>_prior.yaml),
# with a damping prior as well (kuka_axis<N>_damping_prior.yaml), and with log-normal scale
# priors on k_s and k_d and the encoders' zeros within 10 mrad (kuka_axis<N>_scale_priors.yaml).
for variant in "" _prior _damping_prior _scale_priors; do
  for axis in 2 3; do
    for rec in A B C; do
      timeout 600 "$BIN" identify --model rig --log "$DATA/kuka_${rec}_axes23.csv" \
        --spec "$HERE/../../configs/identification/kuka_axis$axis$variant.yaml" \
        --out "$OUT/axis${axis}_$rec$variant.yaml" > "$OUT/axis${axis}_$rec$variant.txt" 2>&1
      echo "exit $?" >> "$OUT/axis${axis}_$rec$variant.txt"
    done
  done
done
# Axis 2 once more: the scale priors started from recording A's scale-prior estimates
# (kuka_axis2_scale_priors_start.yaml), for recordings B and C.
for rec in B C; do
  timeout 600 "$BIN" identify --model rig --log "$DATA/kuka_${rec}_axes23.csv" \
    --spec "$HERE/../../configs/identification/kuka_axis2_scale_priors_start.yaml" \
    --out "$OUT/axis2_${rec}_scale_priors_start.yaml" > "$OUT/axis2_${rec}_scale_priors_start.txt" 2>&1
  echo "exit $?" >> "$OUT/axis2_${rec}_scale_priors_start.txt"
done
# Axis 2, whether the start chooses the minimum: A from B's plant, B from C's estimates (both with
# the scale priors), and B from A's estimates without any prior.
for run in A:scale_priors_start_from_B B:scale_priors_start_from_C B:start_no_priors; do
  rec=${run%%:*}; variant=${run#*:}
  timeout 600 "$BIN" identify --model rig --log "$DATA/kuka_${rec}_axes23.csv" \
    --spec "$HERE/../../configs/identification/kuka_axis2_$variant.yaml" \
    --out "$OUT/axis2_${rec}_$variant.yaml" > "$OUT/axis2_${rec}_$variant.txt" 2>&1
  echo "exit $?" >> "$OUT/axis2_${rec}_$variant.txt"
done
# Axis 2's joint fits (uncertainty hac_and_logs over the logs), the same spec: A + B, A + B + C.
for recs in AB ABC; do
  logs=""
  for rec in $(echo $recs | sed 's/./& /g'); do logs="$logs --log $DATA/kuka_${rec}_axes23.csv"; done
  # shellcheck disable=SC2086
  timeout 900 "$BIN" identify --model rig $logs \
    --spec "$HERE/../../configs/identification/kuka_axis2_scale_priors_start.yaml" \
    --out "$OUT/axis2_${recs}_scale_priors_start.yaml" > "$OUT/axis2_${recs}_scale_priors_start.txt" 2>&1
  echo "exit $?" >> "$OUT/axis2_${recs}_scale_priors_start.txt"
done
# Several starts (run_starts.sh: 13 more runs) and the jackknife (run_jackknife.sh: 23 more).
if [ "$ONLY" != main ]; then
  sh "$HERE/run_starts.sh" "$BIN" "$DATA"
  sh "$HERE/run_jackknife.sh" "$BIN" "$DATA"
fi
for f in "$OUT"/axis*.txt; do
  echo "== $(basename "$f" .txt)"
  grep -E "^(channel delays|output error|J_load|b_load|g_load|k_s|k_d|J_motor|b_motor|tau_c_motor|q_load_offset|prior|fit on|starts|exit)|identify: [a-z_]+:" "$f"
done
