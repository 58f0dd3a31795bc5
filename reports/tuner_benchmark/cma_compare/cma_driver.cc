// ninatune's CMA-ES (tuners/cma_es.h) on a test function: best value after BUDGET evaluations for
// seeds 1-11, population 10, from the centre. Usage: cma_driver FUNCTION BUDGET SIGMA
#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "test_functions.h"
#include "tuners/cma_es.h"
using namespace ninatune::tuners;
int main(int argc, char** argv) {
  int fn = atoi(argv[1]), budget = atoi(argv[2]);
  double sigma = atof(argv[3]);
  for (int seed = 1; seed <= 11; ++seed) {
    CmaEs cma(std::vector<double>(10, 0.5), sigma, 10, seed);
    double best = 1e300;
    int used = 0;
    while (used + cma.population() <= budget) {
      auto xs = cma.Ask();
      std::vector<double> f;
      for (auto& x : xs) {
        f.push_back(Fn(fn, x));
        best = std::min(best, f.back());
      }
      used += xs.size();
      cma.Tell(f);
    }
    printf("%g ", best);
  }
  printf("\n");
}
