"""The python cmaes library (what Optuna's CmaEsSampler drives) on the same functions and settings
as cma_driver.cc. Usage: cmaes_driver.py FUNCTION BUDGET SIGMA [N_MAX_RESAMPLING]"""
import sys, numpy as np
from cmaes import CMA
def Fn(k, x):
    n = len(x)
    if k == 0: return float(np.sum((x-0.3)**2))
    if k == 1: return float(np.sum(10**(6*np.arange(n)/(n-1))*(x-0.3)**2))
    z = 4*x-2; return float(np.sum(100*(z[1:]-z[:-1]**2)**2 + (1-z[:-1])**2))
fn, budget, sigma = int(sys.argv[1]), int(sys.argv[2]), float(sys.argv[3])
nres = int(sys.argv[4]) if len(sys.argv) > 4 else 100
out = []
for seed in range(1, 12):
    cma = CMA(mean=np.full(10, 0.5), sigma=sigma, bounds=np.array([[0, 1]]*10), seed=seed, population_size=10, n_max_resampling=nres)
    best = 1e300; used = 0
    while used + 10 <= budget:
        sols = []
        for _ in range(10):
            x = cma.ask(); f = Fn(fn, x); best = min(best, f); sols.append((x, f))
        used += 10; cma.tell(sols)
    out.append(best)
print(" ".join("%g" % v for v in out))
