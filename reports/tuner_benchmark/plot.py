#!/usr/bin/python3
"""Figure and table of the tuner benchmark (benchmark.py results).

  /usr/bin/python3 reports/tuner_benchmark/plot.py reports/tuner_benchmark/results_rig.json \\
      [more results files] --out reports/tuner_benchmark/best_feasible.png

Prints the Markdown table (per method: seeds, median, min, max of the best feasible cost at
the full budget, and every seed's value) and draws best feasible cost against evaluations
(median over seeds, min-max band). Only seeds that every method finished are counted, so
the methods are compared on the same seeds.
"""
import argparse
import json
import math
import statistics

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

LABELS = {"ninatune": "ninatune default search", "optuna_cmaes": "Optuna CMA-ES",
          "optuna_tpe": "Optuna TPE", "random": "random search"}


def best_feasible(costs, feasible, budget):
    best, out = math.inf, []
    for i in range(budget):
        if i < len(costs) and feasible[i]:
            best = min(best, costs[i])
        out.append(best)
    return out


def load(path):
    with open(path) as f:
        results = json.load(f)
    by_method = {}
    for key, run in results["runs"].items():
        method, seed = key.split("/")
        by_method.setdefault(method, {})[int(seed)] = best_feasible(
            run["cost"], run["feasible"], results["budget"])
    common = set.intersection(*(set(s) for s in by_method.values())) if by_method else set()
    return results, {m: {s: t for s, t in seeds.items() if s in common}
                     for m, seeds in by_method.items()}, sorted(common)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("results", nargs="+")
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    fig, axes = plt.subplots(1, len(args.results), figsize=(6.5 * len(args.results), 4.5),
                             squeeze=False)
    for ax, path in zip(axes[0], args.results):
        results, runs, seeds = load(path)
        print(f"\n{results['problem']}, budget {results['budget']} evaluations, seeds "
              f"{', '.join(map(str, seeds))} (best feasible cost at the budget, lower is better)\n")
        print("| method | median | min | max | per seed |")
        print("|---|---:|---:|---:|---|")
        for method in ["ninatune", "optuna_cmaes", "optuna_tpe", "random"]:
            if method not in runs or not runs[method]:
                continue
            finals = [runs[method][s][-1] for s in seeds]
            print(f"| {LABELS[method]} | {statistics.median(finals):.4g} | {min(finals):.4g} | "
                  f"{max(finals):.4g} | {' / '.join(f'{v:.4g}' for v in finals)} |")
            x = list(range(1, results["budget"] + 1))
            columns = list(zip(*(runs[method][s] for s in seeds)))
            median = [statistics.median(c) for c in columns]
            ax.plot(x, median, label=LABELS[method])
            ax.fill_between(x, [min(c) for c in columns], [max(c) for c in columns], alpha=0.15)
        ax.set_yscale("log")
        ax.set_ylim(top=5.0 if "rig" in results["problem"] else None)
        ax.set_xlabel("evaluations")
        ax.set_ylabel("best feasible cost (median over seeds; band: min-max)")
        ax.set_title(f"{results['problem']} ({len(seeds)} seeds)")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend()
    fig.tight_layout()
    fig.savefig(args.out, dpi=110)


if __name__ == "__main__":
    main()
