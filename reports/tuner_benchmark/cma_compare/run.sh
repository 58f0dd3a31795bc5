#!/bin/sh
# Side by side: ninatune's CMA-ES and the cmaes library, best value per seed (1-11) on the
# 10-D sphere (0), ellipsoid (1) and Rosenbrock (2) at 200, 1000 and 3000 evaluations.
# Run from the repository root: sh reports/tuner_benchmark/cma_compare/run.sh
set -e
dir=reports/tuner_benchmark/cma_compare
g++ -O2 -std=c++20 -I. -I/usr/include/eigen3 $dir/cma_driver.cc tuners/cma_es.cc -o /tmp/cma_driver
for f in 0 1 2; do for b in 200 1000 3000; do
  echo "function $f, $b evaluations: ninatune / cmaes"
  /tmp/cma_driver $f $b 0.167
  /usr/bin/python3 $dir/cmaes_driver.py $f $b 0.167
done; done
