#!/usr/bin/env python3
"""Schedules of a tuning run's batches, replayed from its history.

Reads a JSON-lines history of `ninatune tune` (each evaluation ends with the `wall_seconds`
of its simulations, in scenario order), groups the evaluations into the batches the tuner
ran (the start point alone, all Latin-hypercube points together, then one evaluation per
batch), and replays each batch on P workers under four schedules:

  static i mod P     the MPI executor before (job i on rank i mod P)
  dynamic in order   the OpenMP executor, and the MPI executor now (the next job to the
                     first free worker; tuners/mpi_evaluator.h, a shared job counter)
  longest first LPT  a longest-processing-time split with each scenario's wall time in
                     the previous batch as the estimate (not used: see below)
  dynamic LPT order  dynamic, in that longest-first order (not used)

The two longest-first schedules are here because they were tried: on the two-link problem
a job's cost depends on the candidate far more than on the scenario (one Latin-hypercube
point takes 19 s where another takes 0.25 s), so the previous batch predicts little and
the longest-first schedules came out no better than dynamic in job order.

and prints each schedule's speedup bound: the summed work over the summed makespans (no
communication or start-up cost, so an upper bound of what P processes can reach on these
batches). Measured job times come from the history, so run the tune at one thread on a
quiet machine for the truest figures.

  python3 tests/bench/batch_balance.py H.jsonl [P]
"""
import heapq
import json
import sys


def batches(path):
    evals = [json.loads(line) for line in open(path) if '"eval"' in line]
    out, lhs = [], []
    for e in evals:
        if e.get("stage") == "lhs":
            lhs.append(e)
            continue
        if lhs:
            out.append(lhs)
            lhs = []
        out.append([e])
    if lhs:
        out.append(lhs)
    return out


def jobs_of(batch):
    """(scenario index, seconds) per job, in job order."""
    return [(s, t) for e in batch for s, t in enumerate(e["wall_seconds"])]


def static(times, p):
    load = [0.0] * p
    for i, t in enumerate(times):
        load[i % p] += t
    return max(load)


def dynamic(times, order, p):
    free = [0.0] * p
    for i in order:
        heapq.heappush(free, heapq.heappop(free) + times[i])
    return max(free)


def lpt(estimates, times, p):
    order = sorted(range(len(times)), key=lambda i: -estimates[i])  # stable: ties by index
    load, work = [0.0] * p, [0.0] * p
    for i in order:
        w = min(range(p), key=lambda r: (load[r], r))
        load[w] += estimates[i]
        work[w] += times[i]
    return max(work), order


def main():
    path = sys.argv[1]
    p = int(sys.argv[2]) if len(sys.argv) > 2 else 2
    known = {}
    total = {"static i mod P": 0.0, "dynamic in order": 0.0, "longest first LPT": 0.0,
             "dynamic LPT order": 0.0}
    work = 0.0
    for batch in batches(path):
        jobs = jobs_of(batch)
        times = [t for _, t in jobs]
        largest = max(known.values()) if known else 1.0
        estimates = [known.get(s, largest) for s, _ in jobs]
        work += sum(times)
        total["static i mod P"] += static(times, p)
        total["dynamic in order"] += dynamic(times, range(len(times)), p)
        makespan, order = lpt(estimates, times, p)
        total["longest first LPT"] += makespan
        total["dynamic LPT order"] += dynamic(times, order, p)
        for s, t in jobs:
            known[s] = max(t, 1e-9)
    print(f"{len(batches(path))} batches, {work:.2f} s of simulation, {p} workers")
    for name, makespan in total.items():
        print(f"{name:<20} makespan {makespan:7.2f} s   speedup bound {work / makespan:.3f}x")


if __name__ == "__main__":
    main()
