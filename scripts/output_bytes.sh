#!/bin/bash
# Writes every output file of the shipped commands into OUT, for a byte comparison of two
# builds (a change of a writer must not change a file):
#
#   scripts/output_bytes.sh OLD_BINARY /tmp/out && mv /tmp/out /tmp/before
#   scripts/output_bytes.sh build/src/app/ninatune /tmp/out && mv /tmp/out /tmp/after
#   diff -r /tmp/before /tmp/after
#
# Commands: simulate (continuous and sampled), identify on the example logs (both methods,
# with --report), a small-budget tune on one thread, verify (with --json and Monte Carlo
# samples), export in every format, and `run configs/pipeline/rig.yaml` (about 3 minutes).
# Console output goes to OUT/*.log (minus wall times, which differ from run to run).
# Set SKIP_PIPELINE=1 to leave out the pipeline run.
set -u
BIN=$(realpath "$1")
OUT=$2
ROOT=$(cd "$(dirname "$0")/.." && pwd)
rm -rf "$OUT" && mkdir -p "$OUT"
cd "$ROOT" || exit 1
run() {  # name, command...
  local name=$1; shift
  "$@" > "$OUT/$name.log" 2>&1
  echo "exit $?" >> "$OUT/$name.log"
}
run simulate_cont "$BIN" simulate --plant configs/plants/rig_2kg.yaml --gains configs/gains/rig_tuned.yaml \
  --scenario configs/scenarios/section7_ramp_swing.yaml --out "$OUT/simulate_cont"
run simulate_sampled "$BIN" simulate --plant configs/plants/two_link_table1.yaml --gains configs/gains/two_link_table2_sampled.yaml \
  --scenario configs/scenarios/section6_sinusoid.yaml --mode sampled --out "$OUT/simulate_sampled"
run identify_oe "$BIN" identify --model rig --log configs/examples/rig_2kg_estimation.csv \
  --validate configs/examples/rig_2kg_validation.csv --out "$OUT/identify_oe/plant.yaml" --report "$OUT/identify_oe/report"
run identify_ee "$BIN" identify --model rig --log configs/examples/rig_4kg_estimation.csv --method equation_error \
  --out "$OUT/identify_ee/plant.yaml"
mkdir -p "$OUT/tune" "$OUT/export"
run tune "$BIN" tune --problem configs/tune/rig.yaml --plant "$OUT/identify_oe/plant.yaml" --out "$OUT/tune/gains.yaml" \
  --threads 1 --max-evals 6 --quiet
run verify "$BIN" verify --plant "$OUT/identify_oe/plant.yaml" --gains "$OUT/tune/gains.yaml" --json "$OUT/verify.json" \
  --samples 2 --threads 1
run verify_table5 "$BIN" verify --plant configs/plants/rig_2kg.yaml --gains configs/gains/rig_tuned.yaml \
  --json "$OUT/verify_tuned.json" --threads 1
for f in yaml json c-header ros2; do
  run "export_$f" "$BIN" export --gains configs/gains/rig_tuned.yaml --format $f --out "$OUT/export/rig_tuned.$f" --force
  run "export_tuned_$f" "$BIN" export --gains "$OUT/tune/gains.yaml" --format $f --out "$OUT/export/tune.$f" --force
done
run export_c_controller "$BIN" export --gains configs/gains/rig_tuned.yaml --format c-controller \
  --plant configs/plants/rig_2kg.yaml --out "$OUT/export/c_controller" --force
if [ "${SKIP_PIPELINE:-0}" != 1 ]; then
  run pipeline "$BIN" run configs/pipeline/rig.yaml --out "$OUT/pipeline" --quiet
fi
# Wall times are not part of a file's bytes to compare (the logs, the history's wall_seconds,
# the "...seconds" keys of the JSON files); the report's stage table and method line keep
# theirs, so report/index.html and report.md differ by those numbers only.
find "$OUT" -name '*.json' -exec sed -i -E 's/"([a-z_]*seconds)": ?[-+0-9.eE]+/"\1":<time>/g' {} +
find "$OUT" -name '*.jsonl' -exec sed -i -E 's/"wall_seconds":\[[^]]*\]/"wall_seconds":<time>/' {} +
sed -i -E -e "s|$OUT|<OUT>|g" -e 's/[0-9]+(\.[0-9]+)? ?(s|ms|evaluations\/s)\b/<time>/g' "$OUT"/*.log
