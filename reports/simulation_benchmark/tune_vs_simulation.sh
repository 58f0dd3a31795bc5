#!/usr/bin/env bash
# The 13-evaluation seed-5 two-link tuning against one 10 s Table-2 simulation, side by side,
# for one or more ninatune executables (e.g. a build before and after a change):
#
#   reports/simulation_benchmark/tune_vs_simulation.sh [BINARY ...]   (default build/src/app/ninatune)
#
# Per binary: 5 `simulate` runs of the Section 6 sinusoid with the Table 2 gains, then
# `tune --problem configs/tune/two_link.yaml --max-evals 13 --seed 5 --threads 2`, then 5
# more `simulate` runs; the unit is the median simulation wall time that `simulate` prints.
# Printed: the tuning's simulations wall time ("78 simulations in X s") over the unit
# (target <= 60), the slowest simulation of the history over the unit (target <= 10), and in
# integrator steps, which load on the machine does not move: the history's total and largest
# over the Table-2 run's steps. (The in-process benchmark of the same is
# `build/tests/ninatune_bench --benchmark_filter=TwoLinkSeed5`.)
set -euo pipefail
cd "$(dirname "$0")/../.."
binaries=("$@")
[ ${#binaries[@]} -eq 0 ] && binaries=(build/src/app/ninatune)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
echo "uptime: $(uptime)"
for bin in "${binaries[@]}"; do
  sims=()
  simulate() {
    "$bin" simulate --plant configs/plants/two_link_table1.yaml --gains configs/gains/two_link_table2.yaml \
      --scenario configs/scenarios/section6_sinusoid.yaml --out "$work/sim" > "$work/sim.log"
    sims+=("$(sed -n 's/.* simulated in \([0-9.]*\) s wall.*/\1/p' "$work/sim.log")")
    steps=$(sed -n 's/^integrator: \([0-9]*\) steps.*/\1/p' "$work/sim.log")
  }
  for _ in 1 2 3 4 5; do simulate; done
  rm -rf "$work/tune" && mkdir -p "$work/tune"
  "$bin" tune --quiet --problem configs/tune/two_link.yaml --max-evals 13 --seed 5 --threads 2 \
    --force --out "$work/tune/gains.yaml" > "$work/tune.log" 2>&1
  for _ in 1 2 3 4 5; do simulate; done
  tune_wall=$(sed -n 's/.* simulations in \([0-9.]*\) s.*/\1/p' "$work/tune.log")
  /usr/bin/python3 - "$bin" "$tune_wall" "$steps" "$work/tune/gains.yaml.history.jsonl" "${sims[@]}" <<'EOF'
import json, statistics, sys
binary, tune_wall, unit_steps, history = sys.argv[1], float(sys.argv[2]), int(sys.argv[3]), sys.argv[4]
unit = statistics.median(float(s) for s in sys.argv[5:])
rows = [json.loads(line) for line in open(history)][1:]
walls = [w for r in rows for w in r["wall_seconds"]]
steps = [s for r in rows for s in r["steps"]]
failures = sum(e for r in rows for e in r["error_test_failures"])
print(f"{binary}: Table-2 10 s simulation {1e3 * unit:.1f} ms wall (median of 10), {unit_steps} steps; "
      f"tune 13 evaluations: {len(walls)} simulations in {tune_wall:.2f} s, {sum(steps)} steps, "
      f"{failures} error-test failures, slowest simulation {max(walls):.3f} s / {max(steps)} steps")
print(f"  ratio tune / simulation: {tune_wall / unit:.1f}x wall; slowest simulation {max(walls) / unit:.1f}x "
      f"wall, {max(steps) / unit_steps:.1f}x steps; total steps {sum(steps) / unit_steps:.1f}x")
EOF
done
