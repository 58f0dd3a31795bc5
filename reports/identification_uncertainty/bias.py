#!/usr/bin/python3
"""Error of identify's estimates against the truth, by shooting_substeps: mean over seeds +- SE.

For seed i (first_seed + i, i < --seeds) `ninatune synth-log` simulates the 2 kg truth rig
(configs/identification/rig_2kg_truth.yaml) under the coverage study's excitation (6 s of the
estimation multisine after a 1 s ramp, set point --set-point + i --set-point-step, the
generator's --gen-substeps, the sensors of --sensors) and `ninatune identify` fits that one log
once per value of --substeps (`identification.shooting_substeps`). Prints one line per value:
the mean error of k_s, q_load_offset, J_load, k_d and J_motor over the seeds (% of the truth;
rad for the offset), its standard error, and the mean printed sigma of one log.

    /usr/bin/python3 reports/identification_uncertainty/bias.py [--bin build/src/app/ninatune]
        [--seeds 10] [--substeps 1,2,4] [--set-point 0.6] [--set-point-step 0]
        [--sensors '{load_encoder_counts: 0, motor_encoder_counts: 0, torque_sensor_std: 0.0,
                     torque_sensor_offset: 0.15}'] [--duration 6] [--gen-substeps 4]

Exits 0; a failed synth-log stops it (non-zero), a failed identify leaves that fit out.
"""
import argparse
import math
import os
import re
import statistics
import subprocess
import tempfile

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
TRUTH = {"J_load": 1.25, "b_load": 0.08, "g_load": 16.5, "k_s": 850.0, "k_d": 1.8,
         "J_motor": 5.2e-4, "b_motor": 3.0e-4, "tau_c_motor": 0.012,
         "tau_sensor_offset": 0.15, "q_load_offset": 0.0}
REPORTED = ("k_s", "q_load_offset", "J_load", "k_d", "J_motor")
REAL_SENSORS = ("{load_encoder_counts: 65536, motor_encoder_counts: 4096, torque_sensor_std: 0.05, "
                "torque_sensor_offset: 0.15}")


def write_excitation(path, args, set_point):
    with open(path, "w") as f:
        f.write(f"""excitation:
  set_point: {set_point!r}
  duration: {args.duration}
  ramp_time: 1.0
  substeps: {args.gen_substeps}
  signal: {{type: multisine, amplitude: 0.3, f_min: 0.2, f_max: 15.0, num_tones: 30}}
  sensors: {args.sensors}
""")


def fit(binary, log, spec, plant):
    """identify's printed (value, sigma) per parameter, {} when it fails."""
    out = subprocess.run([binary, "identify", "--model", "rig", "--log", log, "--spec", spec,
                          "--out", plant], capture_output=True, text=True)
    rows = {}
    if out.returncode != 0:
        return rows
    for line in out.stdout.splitlines():
        m = re.match(r"^(\w+)\s+(\S+)\s+(\S+)\s+\[(\S+), (\S+)\]$", line.strip())
        if m and m.group(1) in TRUTH:
            rows[m.group(1)] = (float(m.group(2)), float(m.group(3)))
    return rows


def summary(name, fits):
    """'name mean (se, sigma1)': errors in % of the truth, or rad where the truth is 0."""
    truth = TRUTH[name]
    scale = (lambda x: (x - truth) / truth * 100.0) if truth else (lambda x: x)
    errors = [scale(value) for value, _ in fits]
    if not errors:
        return f"{name} -"
    se = statistics.stdev(errors) / math.sqrt(len(errors)) if len(errors) > 1 else 0.0
    sigma = statistics.mean([s / truth * 100.0 if truth else s for _, s in fits])
    unit = "%" if truth else " rad"
    return f"{name} {statistics.mean(errors):+.5g}{unit} (se {se:.2g}, sigma1 {sigma:.2g})"


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--bin", default=os.path.join(ROOT, "build/src/app/ninatune"))
    parser.add_argument("--seeds", type=int, default=10)
    parser.add_argument("--first-seed", type=int, default=1000)
    parser.add_argument("--substeps", default="1,2,4", help="shooting_substeps values, comma-separated")
    parser.add_argument("--gen-substeps", type=int, default=4)
    parser.add_argument("--sensors", default=REAL_SENSORS, help="the excitation's sensors: flow map")
    parser.add_argument("--duration", type=float, default=6.0)
    parser.add_argument("--set-point", type=float, default=0.6)
    parser.add_argument("--set-point-step", type=float, default=0.0, help="rad added per seed")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as work:
        excitation = os.path.join(work, "excitation.yaml")
        log = os.path.join(work, "log.csv")
        plant = os.path.join(work, "plant.yaml")
        fits = {}
        for n in args.substeps.split(","):
            with open(os.path.join(work, f"spec{n}.yaml"), "w") as f:
                f.write(f"identification:\n  shooting_substeps: {n}\n")
            fits[n] = {k: [] for k in TRUTH}
        for i in range(args.seeds):
            write_excitation(excitation, args, args.set_point + i * args.set_point_step)
            subprocess.run([args.bin, "synth-log", "--plant",
                            os.path.join(ROOT, "configs/identification/rig_2kg_truth.yaml"),
                            "--excitation", excitation, "--out", log,
                            "--seed", str(args.first_seed + i)], check=True, stdout=subprocess.DEVNULL)
            for n, by_name in fits.items():
                rows = fit(args.bin, log, os.path.join(work, f"spec{n}.yaml"), plant)
                for name, row in rows.items():
                    by_name[name].append(row)
        for n, by_name in fits.items():
            print(f"shooting_substeps {n}, N {len(by_name['k_s'])}: " +
                  "; ".join(summary(name, by_name[name]) for name in REPORTED), flush=True)


if __name__ == "__main__":
    main()
