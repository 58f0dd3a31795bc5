#!/usr/bin/python3
"""ninatune's default search against Optuna (CMA-ES, TPE) and random search at equal budget.

Every method drives the same objective: ninatune's default search through `ninatune tune`
(its history lists every evaluation), the others through `ninatune evaluate --stdin`, which
answers each point with the cost, feasibility and Theorem-2 constraints `tune` computes
(tuners/search_space.h). One evaluation = one point simulated over the problem's scenario set.
The figure of merit is the best FEASIBLE cost after n evaluations (lower is better).

Optuna sees the constrained problem as `tune` does not: it gets one number per trial,
cost if feasible, else cost + 1000 (1 + max(0, worst constraint)), so that every infeasible
point ranks below every feasible one. Optuna's samplers run with their defaults
(CmaEsSampler(seed), TPESampler(seed)), the variables as the free list of
`tune --print-space` (log scale, the problem's bounds). Random search draws uniformly in
log10 space from numpy's seeded generator.

Usage (Debian's python3-optuna 3.1 and python3-matplotlib; the runs are CPU heavy, so nice):
  nice -n 10 /usr/bin/python3 reports/tuner_benchmark/benchmark.py \\
      --problem configs/tune/rig.yaml --budget 200 --seeds 1 2 3 --out results_rig.json
Results accumulate: a (method, seed) already in --out is not run again. `--jobs N` runs N
(method, seed) pairs at a time (use --threads 1 then); ninatune's, TPE's and random search's
results are the same at any N, Optuna CMA-ES's not always (README.md: use --jobs 1 for it).
"""
import argparse
import concurrent.futures
import json
import math
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BINARY = os.path.join(ROOT, "build", "src", "app", "ninatune")
METHODS = ["ninatune", "optuna_cmaes", "optuna_tpe", "random"]


def search_space(problem):
    out = subprocess.run([BINARY, "tune", "--problem", problem, "--print-space"],
                         check=True, capture_output=True, text=True).stdout
    return json.loads(out)


class Evaluator:
    """`ninatune evaluate --stdin` as a function: one request line, one answer line."""

    def __init__(self, problem, threads):
        self.proc = subprocess.Popen(
            [BINARY, "evaluate", "--problem", problem, "--stdin", "--threads", str(threads)],
            stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True, bufsize=1)

    def __call__(self, gains):
        self.proc.stdin.write(json.dumps({"gains": gains}) + "\n")
        self.proc.stdin.flush()
        answer = json.loads(self.proc.stdout.readline())
        if "error" in answer:
            raise RuntimeError(answer["error"])
        return answer

    def close(self):
        self.proc.stdin.close()
        self.proc.wait()


def penalised(answer):
    if answer["feasible"]:
        return answer["cost"]
    worst = max(answer["constraints"]) if answer["constraints"] else 1.0
    return answer["cost"] + 1000.0 * (1.0 + max(0.0, worst))


def run_ninatune(problem, budget, seed, threads):
    with tempfile.TemporaryDirectory() as tmp:
        history = os.path.join(tmp, "h.jsonl")
        subprocess.run([BINARY, "tune", "--problem", problem, "--out", os.path.join(tmp, "g.yaml"),
                        "--seed", str(seed), "--max-evals", str(budget), "--history", history,
                        "--threads", str(threads), "--quiet"],
                       check=False, stdout=subprocess.DEVNULL)
        with open(history) as f:
            lines = [json.loads(l) for l in f.read().splitlines()[1:]]
    return [(l["cost"], l["feasible"]) for l in lines]


def run_optuna(problem, budget, seed, threads, sampler_name):
    import optuna
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    space = search_space(problem)
    sampler = (optuna.samplers.CmaEsSampler(seed=seed) if sampler_name == "cmaes"
               else optuna.samplers.TPESampler(seed=seed))
    study = optuna.create_study(sampler=sampler, direction="minimize")
    evaluate = Evaluator(problem, threads)
    trace = []

    def objective(trial):
        gains = {v["name"]: trial.suggest_float(v["name"], v["lower"], v["upper"], log=v["log"])
                 for v in space}
        answer = evaluate(gains)
        trace.append((answer["cost"], answer["feasible"]))
        return penalised(answer)

    study.optimize(objective, n_trials=budget)
    evaluate.close()
    return trace


def run_random(problem, budget, seed, threads):
    import numpy as np
    rng = np.random.default_rng(seed)
    space = search_space(problem)
    evaluate = Evaluator(problem, threads)
    trace = []
    for _ in range(budget):
        gains = {v["name"]: 10.0 ** rng.uniform(math.log10(v["lower"]), math.log10(v["upper"]))
                 for v in space}
        answer = evaluate(gains)
        trace.append((answer["cost"], answer["feasible"]))
    evaluate.close()
    return trace


def best_feasible(trace):
    best, out = math.inf, []
    for cost, feasible in trace:
        if feasible:
            best = min(best, cost)
        out.append(best)
    return out


def run_job(problem, budget, threads, method, seed):
    if method == "ninatune":
        return run_ninatune(problem, budget, seed, threads)
    if method == "random":
        return run_random(problem, budget, seed, threads)
    return run_optuna(problem, budget, seed, threads, method.split("_")[1])


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--problem", required=True)
    parser.add_argument("--budget", type=int, required=True)
    parser.add_argument("--seeds", type=int, nargs="+", required=True)
    parser.add_argument("--methods", nargs="+", default=METHODS, choices=METHODS)
    parser.add_argument("--threads", type=int, default=2, help="threads per evaluation")
    parser.add_argument("--jobs", type=int, default=1, help="(method, seed) runs at a time")
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    results = {}
    if os.path.exists(args.out):
        with open(args.out) as f:
            results = json.load(f)
    if results and (results["problem"] != args.problem or results["budget"] != args.budget):
        sys.exit(f"{args.out} holds another problem or budget")
    results.update({"problem": args.problem, "budget": args.budget})
    runs = results.setdefault("runs", {})
    todo = [(method, seed) for seed in args.seeds for method in args.methods
            if f"{method}/{seed}" not in runs]

    # --jobs N runs N (method, seed) pairs at a time, each in a process of its own: Optuna's
    # samplers are not deterministic when two studies share a process's threads (seed 7 of
    # Optuna CMA-ES gave another trial 31), so only separate processes keep every run
    # deterministic on its own and the results independent of N (only the order of the
    # lines printed changes).
    with concurrent.futures.ProcessPoolExecutor(max(1, args.jobs)) as pool:
        futures = {pool.submit(run_job, args.problem, args.budget, args.threads, method, seed):
                   (method, seed) for method, seed in todo}
        for future in concurrent.futures.as_completed(futures):
            method, seed = futures[future]
            key = f"{method}/{seed}"
            trace = future.result()
            runs[key] = {"cost": [c for c, _ in trace], "feasible": [f for _, f in trace]}
            final = best_feasible(trace)[-1] if trace else math.inf
            print(f"{args.problem} {key}: {len(trace)} evaluations, best feasible {final:.6g}",
                  flush=True)
            results["runs"] = dict(sorted(runs.items()))
            with open(args.out + ".tmp", "w") as f:
                json.dump(results, f)
            os.replace(args.out + ".tmp", args.out)
            runs = results["runs"]

if __name__ == "__main__":
    main()
