#!/bin/sh
# The KUKA recordings through `ninatune identify --jackknife K` (identification/jackknife.h):
# each fit repeated K times without one K-th of the log, its intervals widened to the
# jackknife's. K = 5 and 10 on: axis 2 A from the equation-error start
# (kuka_axis2_scale_priors.yaml); axis 2 A, B, C from recording A's estimates
# (kuka_axis2_scale_priors_start.yaml); the two start checks of run.sh (A from B's plant, B
# from C's estimates), whose intervals excluded the reported ones; axis 3 A, B, C
# (kuka_axis3_scale_priors.yaml); the joint fit of A and B. Then K = 10 after 16 starts
# (seed 1) on axis 2 A and B, the best minima of run_starts.sh. Writes
# reports/kuka/out/axis<N>_<rec>_<variant>[_starts16,_starts48]_jk<K>.{txt,yaml}: 23 runs, about 30 min
# on 2 cores (run.sh calls it too). `--max-iterations 5000` (the specs' 1000 per solve): a
# refit without a block starts at the whole log's minimum, which moves under it, and at 1000
# some refits stopped short (seen on a first run of this script, whose outputs were
# overwritten); one that does not converge leaves no interval. At 5000 three still do not
# converge (A from B's plant at K 5, block 5; C at K 10, block 6; A and B jointly at K 5,
# block 4). It changes no fit that converged at 1000 (a solve that converges within 1000
# iterations stops at the same point), but it does change those that did not: axis 3 B
# converges to a plant; 3 A, rejected at 1000 (windowed fit 23 %, two of its solves stopped
# at 1000), ends in no_convergence (its re-solve stops at 5000); 3 C is rejected at a
# residual RMS of 346 instead of 412; and, with 16 starts, which starts pass (A 12 of 16
# instead of 13, B 14 instead of 11; the best start and its minimum are those of
# run_starts.sh).
#
#   reports/kuka/run_jackknife.sh [build/src/app/ninatune] [../shared/datasets/kuka_kr300]
set -u
BIN=${1:-build/src/app/ninatune}
HERE=$(dirname "$0")
DATA=${2:-$HERE/../../../shared/datasets/kuka_kr300}
OUT=$HERE/out
mkdir -p "$OUT"
rm -f "$OUT"/*_jk[0-9]*.yaml "$OUT"/*_jk[0-9]*.txt
# One run: axis, recordings (AB: both logs), spec variant, K, then any further flags; named
# axis<N>_<recs>_<variant>[_starts16]_jk<K>.
run() {
  axis=$1 recs=$2 variant=$3 k=$4
  shift 4
  name=axis${axis}_${recs}_$variant$( [ $# -gt 0 ] && echo "_starts$2")_jk$k  # flags: --starts N --start-seed S
  logs=""
  for rec in $(echo "$recs" | sed 's/./& /g'); do logs="$logs --log $DATA/kuka_${rec}_axes23.csv"; done
  # shellcheck disable=SC2086
  timeout 1800 "$BIN" identify --model rig $logs \
    --spec "$HERE/../../configs/identification/kuka_axis${axis}_$variant.yaml" \
    --jackknife "$k" --threads 2 --max-iterations 5000 "$@" --out "$OUT/$name.yaml" > "$OUT/$name.txt" 2>&1
  echo "exit $?" >> "$OUT/$name.txt"
}
for k in 5 10; do
  run 2 A scale_priors "$k"
  for rec in A B C; do run 2 $rec scale_priors_start "$k"; done
  run 2 A scale_priors_start_from_B "$k"
  run 2 B scale_priors_start_from_C "$k"
  for rec in A B C; do run 3 $rec scale_priors "$k"; done
  run 2 AB scale_priors_start "$k"
done
run 2 A scale_priors 10 --starts 16 --start-seed 1
run 2 B scale_priors_start 10 --starts 16 --start-seed 1
# B's lowest minimum found (48 starts: run_starts.sh) under the jackknife too.
run 2 B scale_priors_start 10 --starts 48 --start-seed 1
