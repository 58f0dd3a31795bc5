#!/bin/sh
# Axis 3 with its angles measured from the rigid torque balance's gravity zero: the one-start
# runs of `kuka_axis3_scale_priors_signed_gravity.yaml` on copies of the recordings whose
# axis 3 angle columns (act_pos_se_deg_3 and act_pos_mot_deg_3, both link-side degrees) are
# shifted by -79 degrees, so that the rig model's g_load sin q is the balance's
# g sin(q - q_h) (rigid_regression.py, its third table: q_h 77.1 [72.7, 81.6] on A and
# 80.9 [78.0, 83.8] on B; 79 is between them). The copies go to a temporary folder, the
# output to reports/kuka/out/gravity_zero/<name>.{txt,yaml}: 3 runs, under a minute on 2 cores.
# The shifted angles are written with 17 significant digits (every double as it is); a third
# argument writes them with that many instead, into out/gravity_zero_digits<N>/ (15: one unit
# in the last place, about 1.4e-14 degrees, on some rows: how much the fits move with it).
#
#   reports/kuka/run_gravity_zero.sh [build/src/app/ninatune] [../shared/datasets/kuka_kr300] [digits]
set -u
BIN=${1:-build/src/app/ninatune}
HERE=$(dirname "$0")
DATA=${2:-$HERE/../../../shared/datasets/kuka_kr300}
DIGITS=${3:-17}
OUT=$HERE/out/gravity_zero
[ "$DIGITS" = 17 ] || OUT=$HERE/out/gravity_zero_digits$DIGITS
SHIFTED=$(mktemp -d)
trap 'rm -rf "$SHIFTED"' EXIT
mkdir -p "$OUT"
rm -f "$OUT"/*.yaml "$OUT"/*.txt  # no stale plant or rejected file from an earlier run
for rec in A B C; do
  # Comment lines as they are; the header names the columns; every row's two angles - 79.
  awk -F, -v OFS=, -v digits="$DIGITS" '
    /^#/ { print; next }
    !header { for (i = 1; i <= NF; ++i) if ($i == "act_pos_se_deg_3" || $i == "act_pos_mot_deg_3") shift[i] = 1
              header = 1; print; next }
    { for (i in shift) $i = sprintf("%." digits "g", $i - 79.0); print }' \
    "$DATA/kuka_${rec}_axes23.csv" > "$SHIFTED/kuka_${rec}_axes23.csv"
  timeout 3600 "$BIN" identify --model rig --log "$SHIFTED/kuka_${rec}_axes23.csv" \
    --spec "$HERE/../../configs/identification/kuka_axis3_scale_priors_signed_gravity.yaml" \
    --threads 2 --out "$OUT/axis3_${rec}_gravity_zero_79.yaml" > "$OUT/axis3_${rec}_gravity_zero_79.txt" 2>&1
  echo "exit $?" >> "$OUT/axis3_${rec}_gravity_zero_79.txt"
done
