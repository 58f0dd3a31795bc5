#!/usr/bin/env python3
"""Whether the 95 % intervals of two or more KUKA runs overlap, parameter by parameter.

Reads the parameter table that `ninatune identify` prints (reports/kuka/out/<run>.txt: name,
value, 1-sigma, [lower, upper]) and the run's exit line, and prints one row per parameter
with each run's interval and whether all of them share a point. Only runs that ended with a
plant (exit 0) are compared; the others are named and left out.

    /usr/bin/python3 reports/kuka/overlap.py reports/kuka/out/axis2_A_scale_priors_starts16.txt \
        reports/kuka/out/axis2_B_scale_priors_start_starts16.txt
"""
import math
import re
import sys

ROW = re.compile(r"^(\w+)\s+(\S+)\s+(\S+)\s+\[(\S+), (\S+)\]\s*$")
HELD = re.compile(r"^(\w+)\s+\S+\s+(fixed|n/a)\b")
PARAMETERS = ["J_load", "b_load", "g_load", "k_s", "k_d", "J_motor", "b_motor", "tau_c_motor",
              "q_load_offset", "tau_load_bias"]


def read_run(path):
    """(exit code, {parameter: (lower, upper)}) of one run's printed output."""
    intervals, code = {}, None
    with open(path, encoding="utf-8") as f:
        for line in f:
            if line.startswith("exit "):
                code = int(line.split()[1])
            m = ROW.match(line.rstrip("\n"))
            if m and m.group(1) in PARAMETERS:
                intervals[m.group(1)] = (float(m.group(4)), float(m.group(5)))
            held = HELD.match(line)
            if held and held.group(1) in PARAMETERS:  # fixed, or at zero: no interval
                intervals[held.group(1)] = held.group(2)
    return code, intervals


def main(paths):
    runs = []
    for path in paths:
        code, intervals = read_run(path)
        name = path.rsplit("/", 1)[-1].removesuffix(".txt")
        if code != 0:
            print(f"{name}: exit {code}, no plant: left out")
            continue
        runs.append((name, intervals))
    if len(runs) < 2:
        print("fewer than two plants: nothing to compare")
        return 1
    print("| parameter | " + " | ".join(n for n, _ in runs) + " | overlap |")
    print("|---|" + "---|" * len(runs) + "---|")
    all_overlap = True
    for p in PARAMETERS:
        cells, lows, highs = [], [], []
        for _, intervals in runs:
            if isinstance(intervals.get(p), str) or p not in intervals:
                cells.append({"n/a": "at zero"}.get(intervals.get(p), "fixed"))
                continue
            lo, hi = intervals[p]
            cells.append(f"[{lo:.4g}, {hi:.4g}]")
            lows.append(lo)
            highs.append(hi)
        if len(lows) < 2:
            print(f"| {p} | " + " | ".join(cells) + " | n/a |")
            continue
        shared = max(lows) <= min(highs) or (math.isinf(min(highs)) and math.isinf(max(lows)))
        all_overlap = all_overlap and shared
        print(f"| {p} | " + " | ".join(cells) + f" | {'yes' if shared else '**no**'} |")
    print(f"\nevery interval of all {len(runs)} runs overlaps: {'yes' if all_overlap else 'no'}")
    print("\npairs (the parameters whose intervals are disjoint):")
    for i, (a, ia) in enumerate(runs):
        for b, ib in runs[i + 1:]:
            disjoint = [p for p in PARAMETERS
                        if isinstance(ia.get(p), tuple) and isinstance(ib.get(p), tuple)
                        and (ia[p][1] < ib[p][0] or ib[p][1] < ia[p][0])]
            print(f"- {a} / {b}: {', '.join(disjoint) if disjoint else 'none: every interval overlaps'}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
