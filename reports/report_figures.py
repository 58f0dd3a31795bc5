"""The PNG figures of the `ninatune run` report (render_report.py): the validation fits, the
parameter correlations, the search's convergence and the start/tuned traces."""
import csv
import json
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_csv(path, wanted=None):
    with open(path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        index = {name: i for i, name in enumerate(header)}
        names = [n for n in header if wanted is None or n in wanted]
        columns = {n: [] for n in names}
        for row in reader:
            for n in names:
                columns[n].append(float(row[index[n]]))
    return columns


def save(fig, out, name):
    fig.tight_layout()
    fig.savefig(os.path.join(out, name), dpi=90)
    plt.close(fig)
    return name


def figure_validation(csv_path, out, name):
    columns = read_csv(csv_path)
    t = columns["t"]
    channels = [k[: -len("_measured")] for k in columns if k.endswith("_measured")]
    fig, axes = plt.subplots(len(channels), 1, figsize=(10, 2.4 * len(channels)), sharex=True,
                             squeeze=False)
    for ax, ch in zip(axes[:, 0], channels):
        ax.plot(t, columns[ch + "_measured"], lw=0.8, label="measured")
        ax.plot(t, columns[ch + "_simulated"], lw=0.8, ls="--", label="simulated")
        ax.set_ylabel(ch)
        ax.grid(alpha=0.3)
        ax.legend(loc="upper right", fontsize=8)
    axes[-1, 0].set_xlabel("t (s)")
    return save(fig, out, name)


def figure_correlation(corr, out):
    names, m = corr["names"], corr["matrix"]
    fig, ax = plt.subplots(figsize=(6.5, 5.5))
    im = ax.imshow([[v if v is not None else float("nan") for v in row] for row in m],
                   cmap="RdBu_r", vmin=-1, vmax=1)
    ax.set_xticks(range(len(names)), names, rotation=60, ha="right", fontsize=8)
    ax.set_yticks(range(len(names)), names, fontsize=8)
    fig.colorbar(im, ax=ax)
    ax.set_title("correlation of the identified parameters")
    return save(fig, out, "correlation.png")


def figure_convergence(history_path, out):
    evals, costs, best, best_so_far = [], [], [], float("inf")
    with open(history_path) as f:
        for line in f:
            try:
                rec = json.loads(line)
            except ValueError:
                continue
            if "eval" not in rec:
                continue
            cost = rec.get("cost")
            evals.append(rec["eval"])
            costs.append(cost if cost is not None else float("nan"))
            if rec.get("feasible") and cost is not None:
                best_so_far = min(best_so_far, cost)
            best.append(best_so_far if math.isfinite(best_so_far) else float("nan"))
    fig, ax = plt.subplots(figsize=(10, 3.6))
    ax.semilogy(evals, costs, ".", ms=4, alpha=0.5, label="evaluated cost")
    ax.semilogy(evals, best, "-", lw=1.5, label="best feasible so far")
    ax.set_xlabel("evaluation")
    ax.set_ylabel("objective")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8)
    return save(fig, out, "convergence.png"), len(evals)


def figure_traces(run, out, scenario):
    wanted = {"t", "load_1.ref", "load_1.q", "load_1.e", "motor_1.tau"}
    start = read_csv(os.path.join(run, "tune", "trace_start.csv"), wanted)
    tuned = read_csv(os.path.join(run, "tune", "trace_tuned.csv"), wanted)
    deg = 180.0 / math.pi
    fig, axes = plt.subplots(2, 1, figsize=(10, 5.6), sharex=True)
    axes[0].plot(tuned["t"], [v * deg for v in tuned["load_1.ref"]], "k", lw=0.8, label="reference")
    axes[0].plot(start["t"], [v * deg for v in start["load_1.q"]], lw=0.8, label="start gains")
    axes[0].plot(tuned["t"], [v * deg for v in tuned["load_1.q"]], lw=0.8, ls="--", label="tuned gains")
    axes[0].set_ylabel("q_load (deg)")
    axes[0].legend(fontsize=8)
    axes[1].plot(start["t"], [v * deg for v in start["load_1.e"]], lw=0.8, label="start gains")
    axes[1].plot(tuned["t"], [v * deg for v in tuned["load_1.e"]], lw=0.8, label="tuned gains")
    axes[1].set_ylabel("tracking error (deg)")
    axes[1].set_xlabel("t (s)")
    lim = max([abs(v) * deg for v in tuned["load_1.e"]] + [1e-3]) * 3
    axes[1].set_ylim(-lim, lim)
    axes[1].legend(fontsize=8)
    for ax in axes:
        ax.grid(alpha=0.3)
    fig.suptitle(f"tracking, scenario {scenario}")
    tracking = save(fig, out, "tracking.png")
    fig, ax = plt.subplots(figsize=(10, 3.2))
    ax.plot(start["t"], start["motor_1.tau"], lw=0.6, label="start gains")
    ax.plot(tuned["t"], tuned["motor_1.tau"], lw=0.6, label="tuned gains")
    ax.set_ylabel("motor torque (N m)")
    ax.set_xlabel("t (s)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    return tracking, save(fig, out, "torque.png")
