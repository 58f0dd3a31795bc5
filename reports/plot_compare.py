#!/usr/bin/python3
"""Figures of `ninatune compare` (paper Figures 4-10), drawn with matplotlib from the traces.

Usage: /usr/bin/python3 reports/plot_compare.py DIR
Reads DIR/compare.json and DIR/<run>/trace.csv (DESIGN.md section 9) and writes PNGs into DIR:
  fig4_link_errors.png, fig5_motor_errors.png, fig6_estimation_errors.png,
  fig7_torques.png (one column per controller), fig8_step.png when the runs are a step study,
  sweep_<parameter>.png for a sweep.
"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

DEG = 180.0 / np.pi


def load_trace(path):
    with open(path) as f:
        header = f.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return {name: data[:, i] for i, name in enumerate(header)}


def subsystems(trace, side, joints):
    return [f"{side}_{j}" for j in range(1, joints + 1) if f"{side}_{j}.e" in trace]


def side_by_side(runs, traces, joints, rows, filename, title):
    """rows: list of (label, side, signal function, unit)."""
    fig, axes = plt.subplots(len(rows), len(runs), figsize=(4.2 * len(runs), 2.8 * len(rows)),
                             squeeze=False, sharex=True)
    for c, run in enumerate(runs):
        trace = traces[run["directory"]]
        t = trace["t"]
        for r, (label, side, signal, unit) in enumerate(rows):
            ax = axes[r][c]
            for name in subsystems(trace, side, joints):
                ax.plot(t, signal(trace, name), linewidth=0.8, label=f"joint {name.split('_')[1]}")
            ax.set_title(f"{run['controller']}: {label}", fontsize=9)
            ax.set_ylabel(unit)
            ax.grid(True, alpha=0.3)
            if r == len(rows) - 1:
                ax.set_xlabel("time (s)")
            ax.legend(fontsize=7, loc="upper right")
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(filename, dpi=110)
    plt.close(fig)


def error_deg(trace, name):
    return trace[f"{name}.e"] * DEG


def estimation_error(trace, name):
    return trace[f"{name}.F"] - trace[f"{name}.F_hat"]


def torque(trace, name):
    return trace[f"{name}.tau"]


def zoom_rows(label, side, signal, unit):
    return (label, side, signal, unit)


def main():
    out = sys.argv[1]
    with open(os.path.join(out, "compare.json")) as f:
        manifest = json.load(f)
    joints = manifest["joints"]
    runs = manifest["runs"]
    traces = {run["directory"]: load_trace(os.path.join(out, run["directory"], "trace.csv")) for run in runs}

    if manifest["sweep"] is None:
        side_by_side(runs, traces, joints,
                     [("link-side tracking error", "load", error_deg, "e (deg)")],
                     os.path.join(out, "fig4_link_errors.png"), "Link-side tracking errors (Figure 4)")
        side_by_side(runs, traces, joints,
                     [("motor-side tracking error", "motor", error_deg, "e (deg)")],
                     os.path.join(out, "fig5_motor_errors.png"), "Motor-side tracking errors (Figure 5)")
        side_by_side(runs, traces, joints,
                     [("link side F - F_hat", "load", estimation_error, "N m"),
                      ("motor side F - F_hat", "motor", estimation_error, "N m")],
                     os.path.join(out, "fig6_estimation_errors.png"),
                     "Nonlinearity estimation errors (Figure 6)")
        side_by_side(runs, traces, joints,
                     [("link side tau_alpha", "load", torque, "N m"),
                      ("motor torque", "motor", torque, "N m")],
                     os.path.join(out, "fig7_torques.png"), "Control torques (Figure 7)")
        if os.path.exists(os.path.join(out, "step.md")):
            side_by_side(runs, traces, joints,
                         [("link position", "load", lambda tr, n: tr[f"{n}.q"] * DEG, "q (deg)"),
                          ("link tracking error", "load", error_deg, "e (deg)")],
                         os.path.join(out, "fig8_step.png"), "Step change and disturbance (Figure 8)")
        return

    parameter = manifest["sweep"]
    controllers = sorted({run["controller"] for run in runs})
    for controller in controllers:
        mine = [run for run in runs if run["controller"] == controller]
        fig, axes = plt.subplots(2, joints, figsize=(5.0 * joints, 6.0), squeeze=False, sharex=True)
        for run in mine:
            trace = traces[run["directory"]]
            for j in range(joints):
                for r, side in enumerate(("load", "motor")):
                    name = f"{side}_{j + 1}"
                    axes[r][j].plot(trace["t"], trace[f"{name}.e"] * DEG, linewidth=0.8,
                                    label=f"{parameter} = {run['value']:g}")
        for j in range(joints):
            for r, side in enumerate(("link", "motor")):
                ax = axes[r][j]
                ax.set_title(f"{controller}: {side} joint {j + 1}", fontsize=9)
                ax.set_ylabel("e (deg)")
                ax.grid(True, alpha=0.3)
                ax.legend(fontsize=7)
            axes[1][j].set_xlabel("time (s)")
        fig.suptitle(f"Tracking errors under {parameter} (Figures 9-10)")
        fig.tight_layout()
        suffix = "" if len(controllers) == 1 else f"_{controller}"
        fig.savefig(os.path.join(out, f"sweep_{parameter}{suffix}.png"), dpi=110)
        plt.close(fig)


if __name__ == "__main__":
    main()
