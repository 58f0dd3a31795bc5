#!/usr/bin/python3
"""Measured vs simulated figures from `ninatune identify --report DIR`.

    ninatune identify ... --validate C.csv --out plant.yaml --report DIR
    /usr/bin/python3 reports/plot_identification.py DIR [--out figure.png] [--window T0 T1]

Every DIR/*_validation.csv (columns t, <channel>_measured, <channel>_simulated, written by
`identify`) becomes one figure: one panel per channel with measured and simulated signals and
a panel of their difference below it. Rig logs: the free-run simulation from the measured
motor torque; rigid axis (EMPS): the inverse model's force against the measured force.
Use /usr/bin/python3: it has Debian's matplotlib.
"""
import argparse
import csv
import glob
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, data = rows[0], rows[1:]
    columns = {name: [float(r[i]) for r in data] for i, name in enumerate(header)}
    channels = [h[: -len("_measured")] for h in header if h.endswith("_measured")]
    return columns, channels


def plot(path, out, window):
    columns, channels = read(path)
    t = columns["t"]
    keep = [i for i, ti in enumerate(t) if window is None or window[0] <= ti <= window[1]]
    fig, axes = plt.subplots(2 * len(channels), 1, figsize=(9, 2.6 * len(channels) + 1.2),
                             sharex=True, gridspec_kw={"height_ratios": [3, 1] * len(channels)})
    for k, channel in enumerate(channels):
        measured = [columns[channel + "_measured"][i] for i in keep]
        simulated = [columns[channel + "_simulated"][i] for i in keep]
        time = [t[i] for i in keep]
        top, bottom = axes[2 * k], axes[2 * k + 1]
        top.plot(time, measured, lw=0.8, label="measured")
        top.plot(time, simulated, lw=0.8, ls="--", label="simulated")
        top.set_ylabel(channel)
        top.legend(loc="upper right", fontsize=8)
        bottom.plot(time, [m - s for m, s in zip(measured, simulated)], lw=0.6, color="k")
        bottom.set_ylabel("difference")
    axes[-1].set_xlabel("t (s)")
    fig.suptitle(os.path.basename(path).replace("_validation.csv", "") + ": measured vs simulated")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)
    print("wrote", out)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("report_dir")
    parser.add_argument("--out", help="figure path (only with a single CSV in the directory)")
    parser.add_argument("--window", nargs=2, type=float, metavar=("T0", "T1"))
    args = parser.parse_args()
    paths = sorted(glob.glob(os.path.join(args.report_dir, "*_validation.csv")))
    if not paths:
        raise SystemExit(f"no *_validation.csv in {args.report_dir}")
    for path in paths:
        out = args.out if args.out and len(paths) == 1 else path[: -len(".csv")] + ".png"
        plot(path, out, args.window)


if __name__ == "__main__":
    main()
