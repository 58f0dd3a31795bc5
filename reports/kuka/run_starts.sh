#!/bin/sh
# The KUKA recordings through `ninatune identify --starts 16` (and 48; identification/multi_start.h):
# each fit from 16 starts, the best passing minimum, its intervals widened to the hull of the
# minima the quasi-likelihood-ratio test does not reject. Axis 2 with the scale priors from
# the equation-error start (kuka_axis2_scale_priors.yaml) and from recording A's estimates
# (kuka_axis2_scale_priors_start.yaml), axis 3 with its scale priors; recordings A, B, C.
# Writes reports/kuka/out/axis<N>_<rec>_<variant>_starts<count>[_seed<S>].{txt,yaml} (run.sh
# calls it too): 13 runs, about 28 min on 2 cores.
#
#   reports/kuka/run_starts.sh [build/src/app/ninatune] [../shared/datasets/kuka_kr300]
set -u
BIN=${1:-build/src/app/ninatune}
HERE=$(dirname "$0")
DATA=${2:-$HERE/../../../shared/datasets/kuka_kr300}
OUT=$HERE/out
mkdir -p "$OUT"
rm -f "$OUT"/*_starts[0-9]*.yaml "$OUT"/*_starts[0-9]*.txt
# One run: axis, recording, spec variant, seed of the draws; named ..._starts16 (seed 1) or
# ..._starts16_seed<S>.
run() {
  count=${5:-16}
  name=axis$1_$2_$3_starts$count$( [ "$4" = 1 ] || echo "_seed$4")
  timeout 3600 "$BIN" identify --model rig --log "$DATA/kuka_$2_axes23.csv" \
    --spec "$HERE/../../configs/identification/kuka_axis$1_$3.yaml" \
    --starts "$count" --start-seed "$4" --out "$OUT/$name.yaml" > "$OUT/$name.txt" 2>&1
  echo "exit $?" >> "$OUT/$name.txt"
}
for rec in A B C; do
  run 2 $rec scale_priors 1
  run 2 $rec scale_priors_start 1
  run 3 $rec scale_priors 1
done
# Whether the draws decide: recordings A and B from A's estimates again, another seed.
for rec in A B; do run 2 $rec scale_priors_start 2; done
# Whether more starts move the best: 48 from seed 1 (its first 16 are the runs above).
for rec in A B; do run 2 $rec scale_priors_start 1 48; done
