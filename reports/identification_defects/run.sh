#!/bin/sh
# Synthetic-defect recoveries: `synth-log` of the 2 kg truth rig
# (configs/identification/rig_2kg_truth.yaml) with real-rig sensor defects (channel delays,
# no torque sensor), then `identify` with default settings (alignment: auto) on the
# estimation log and a held-out chirp log with the same defects. Prints one table row per case:
# the delays found against the truth and each parameter's error in %.
#
#   reports/identification_defects/run.sh [build/src/app/ninatune]   (about 10 s per case)
set -eu
BIN=${1:-build/src/app/ninatune}
HERE=$(dirname "$0")
ROOT=$HERE/../..
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
TRUTH=$ROOT/configs/identification/rig_2kg_truth.yaml

# name | sensors line (YAML flow map entries) | true q_load delay | true tau_motor delay (s, relative to q_motor)
cat > "$WORK/cases" <<'CASES'
none|q_load_delay: 0|0|0
q_load 1 ms|q_load_delay: 0.001|0.001|0
q_load 2.7 ms|q_load_delay: 0.0027|0.0027|0
q_load 4 ms|q_load_delay: 0.004|0.004|0
q_motor 3 ms|q_motor_delay: 0.003|-0.003|-0.003
tau_motor 2 ms|tau_motor_delay: 0.002|0|0.002
tau_motor 2.7 ms|tau_motor_delay: 0.0027|0|0.0027
q_load 2.7 ms, tau 1 ms|q_load_delay: 0.0027, tau_motor_delay: 0.001|0.0027|0.001
offset 1.2 mrad|q_load_offset: 0.0012|0|0
q_load 2.7 ms, offset 1.2 mrad|q_load_delay: 0.0027, q_load_offset: 0.0012|0.0027|0
CASES

printf '| case | q_load delay found (truth) ms | tau_motor delay found (truth) ms | q_load offset found (1-sigma) mrad | J_load | g_load | k_s | J_motor | k_d | b_load | b_motor | validation fit q_load / q_motor %% | exit |\n'
printf '| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n'
while IFS='|' read -r name sensors dq dt; do
  for kind in estimation validation; do
    if [ $kind = estimation ]; then
      signal="{type: multisine, amplitude: 0.3, f_min: 0.2, f_max: 15.0, num_tones: 30}"; seed=3
    else
      signal="{type: chirp, amplitude: 0.3, f_min: 0.2, f_max: 12.0}"; seed=4
    fi
    cat > "$WORK/$kind.yaml" <<YAML
excitation:
  duration: 20.0
  signal: $signal
  sensors: {load_encoder_counts: 65536, motor_encoder_counts: 4096, torque_sensor: false, $sensors}
YAML
    "$BIN" synth-log --plant "$TRUTH" --excitation "$WORK/$kind.yaml" --out "$WORK/$kind.csv" --seed $seed > /dev/null
  done
  set +e
  "$BIN" identify --model rig --log "$WORK/estimation.csv" --validate "$WORK/validation.csv" \
    --out "$WORK/plant.yaml" > "$WORK/out.txt" 2>&1
  code=$?
  set -e
  awk -v name="$name" -v dq="$dq" -v dt="$dt" -v code=$code '
    BEGIN { split("J_load g_load k_s J_motor k_d b_load b_motor", order, " ");
            truth["J_load"] = 1.25; truth["b_load"] = 0.08; truth["g_load"] = 16.5; truth["k_s"] = 850;
            truth["k_d"] = 1.8; truth["J_motor"] = 5.2e-4; truth["b_motor"] = 3e-4 }
    /^channel delays/ { for (i = 1; i <= NF; ++i) { if ($i == "q_load") q = $(i + 1); if ($i == "tau_motor") t = $(i + 1) } }
    ($1 in truth) && NF >= 2 { value[$1] = $2 }
    $1 == "q_load_offset" { offset = sprintf("%.4f (%.2g)", 1000 * $2, 1000 * $3) }
    /^fit on validation log/ { for (i = 1; i <= NF; ++i) if ($i == "fit" && $(i + 1) ~ /^[-0-9]/) fits = fits (fits == "" ? "" : " / ") $(i + 1) }
    END {
      row = sprintf("| %s | %s (%g) | %s (%g) | %s |", name, q, dq * 1000, t, dt * 1000, offset);
      for (k = 1; k <= 7; ++k) { p = order[k]; row = row sprintf(" %+.2f %% |", 100 * (value[p] / truth[p] - 1)) }
      print row sprintf(" %s | %d |", fits, code) }' "$WORK/out.txt"
done < "$WORK/cases"
