#!/usr/bin/python3
"""Figures of reports/tuning/README.md: start vs tuned gains, simulated with `ninatune simulate`.

    /usr/bin/python3 reports/plot_tuning.py [--binary build/src/app/ninatune]

Writes reports/tuning/two_link_sinusoid_error.png (Table 2 vs two_link_tuned.yaml, Section 6.2
sinusoid, continuous) and reports/tuning/rig_swing_error.png (rig_tuned.yaml as a 1 kHz
sampled controller, Section 7.2 ramp-and-swing at 2 kg and 4 kg, with the 0.25 deg line).
Use /usr/bin/python3: it has Debian's matplotlib.
"""
import argparse
import csv
import os
import subprocess
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def simulate(binary, plant, gains, scenario, out, sampled=False):
    cmd = [binary, "simulate", "--plant", plant, "--gains", gains, "--scenario", scenario,
           "--out", out]
    if sampled:
        cmd += ["--mode", "sampled"]
    subprocess.run(cmd, check=False, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    with open(os.path.join(out, "trace.csv")) as f:
        rows = list(csv.DictReader(f))
    return rows


def column(rows, name, scale=1.0):
    return [float(r[name]) * scale for r in rows]


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--binary", default=os.path.join(ROOT, "build/src/app/ninatune"))
    args = parser.parse_args()
    c = lambda p: os.path.join(ROOT, "configs", p)  # noqa: E731
    deg = 180.0 / 3.141592653589793
    tmp = tempfile.mkdtemp(prefix="ninatune_plot_")

    fig, axes = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    for label, gains in (("Table 2", "gains/two_link_table2.yaml"),
                         ("tuned", "gains/two_link_tuned.yaml")):
        rows = simulate(args.binary, c("plants/two_link_table1.yaml"), c(gains),
                        c("scenarios/section6_sinusoid.yaml"), os.path.join(tmp, label))
        t = column(rows, "t")
        for j, ax in enumerate(axes):
            ax.plot(t, column(rows, f"load_{j + 1}.e", deg), label=label, lw=0.8)
    for j, ax in enumerate(axes):
        ax.set_ylabel(f"load_{j + 1} error (deg)")
        ax.set_ylim(-1.5, 1.5)
        ax.grid(True, lw=0.3)
        ax.legend(loc="upper right")
    axes[-1].set_xlabel("t (s)")
    fig.suptitle("Two-link arm, Section 6.2 sinusoid (continuous): Table 2 vs tuned")
    fig.tight_layout()
    fig.savefig(os.path.join(ROOT, "reports/tuning/two_link_sinusoid_error.png"), dpi=110)

    fig, ax = plt.subplots(figsize=(8, 4))
    for plant in ("rig_2kg", "rig_4kg"):
        rows = simulate(args.binary, c(f"plants/{plant}.yaml"), c("gains/rig_tuned.yaml"),
                        c("scenarios/section7_ramp_swing_encoders.yaml"), os.path.join(tmp, plant),
                        sampled=True)
        ax.plot(column(rows, "t"), column(rows, "load_1.e", deg), label=plant, lw=0.8)
    for y in (0.25, -0.25):
        ax.axhline(y, color="k", ls="--", lw=0.6)
    ax.axvline(10.0, color="grey", ls=":", lw=0.6)
    ax.set_ylim(-1.0, 1.0)
    ax.set_xlabel("t (s)")
    ax.set_ylabel("load error (deg)")
    ax.grid(True, lw=0.3)
    ax.legend(loc="upper right")
    ax.set_title("Rig, rig_tuned.yaml at 1 kHz, 6 N m, encoder velocities: ramp-and-swing (0.25 deg dashed)")
    fig.tight_layout()
    fig.savefig(os.path.join(ROOT, "reports/tuning/rig_swing_error.png"), dpi=110)


if __name__ == "__main__":
    main()
