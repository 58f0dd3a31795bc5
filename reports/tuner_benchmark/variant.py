"""One search variant of the rig problem over several seeds: best feasible cost per seed.

Writes configs/tune/_v_NAME.yaml, a copy of configs/tune/rig.yaml whose search block has the
given `global:` and `local:` contents (an empty local = no local stage), runs `ninatune tune`
at one thread per seed (two seeds at a time) and prints the median and per-seed best feasible
cost. Delete the _v_ files afterwards. NT=path picks another ninatune binary.

    /usr/bin/python3 reports/tuner_benchmark/variant.py p6 \
        "algorithm: cmaes, evals: 162, population: 6, sigma: 0.167, sigma_of: shortest, from: centre" \
        "algorithm: cobyla, evals: 37, starts: 1, step: 0.05" 1 2 3 4 5 6
"""
import concurrent.futures as cf
import json
import os
import re
import statistics
import subprocess
import sys

# usage: variant.py NAME "global contents" "local contents" SEED...
name, gl, lo = sys.argv[1], sys.argv[2], sys.argv[3]
seeds = [int(s) for s in sys.argv[4:]]
wt = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
src = open(f"{wt}/configs/tune/rig.yaml").read()
src = re.sub(r"    global: \{.*?\}\n", f"    global: {{{gl}}}\n", src, flags=re.S)
src = re.sub(r"    local: \{.*?\}\n", f"    local: {{{lo}}}\n" if lo else "", src, flags=re.S)
assert f"global: {{{gl}}}" in src
path = f"{wt}/configs/tune/_v_{name}.yaml"
open(path, "w").write(src)
def run(seed):
    d = os.path.join(os.environ.get("TMPDIR", "/tmp"), f"variant_{name}_{seed}")
    os.makedirs(d, exist_ok=True)
    subprocess.run([os.environ.get("NT", f"{wt}/build/src/app/ninatune"), "tune", "--problem", path, "--seed", str(seed),
                    "--out", f"{d}/g.yaml", "--history", f"{d}/h.jsonl", "--threads", "1", "--quiet", "--force"],
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    lines = [json.loads(l) for l in open(f"{d}/h.jsonl").read().splitlines()[1:]]
    fe = [l["cost"] for l in lines if l["feasible"]]
    return (min(fe) if fe else float("inf")), len(lines), sum(l["feasible"] for l in lines)
with cf.ThreadPoolExecutor(2) as ex:
    res = list(ex.map(run, seeds))
best = [r[0] for r in res]
print(f"{name}: median {statistics.median(best):.4f}  per seed " + " / ".join(f"{b:.4f}" for b in best)
      + "  evals " + ",".join(str(r[1]) for r in res) + " feasible " + ",".join(str(r[2]) for r in res), flush=True)
