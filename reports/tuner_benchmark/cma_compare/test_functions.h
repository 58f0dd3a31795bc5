// Test functions on [0, 1]^10 for cma_driver.cc and cmaes_driver.py: 0 sphere, 1 ellipsoid
// (condition 1e6, minimum 0 at 0.3), 2 Rosenbrock (mapped from [-2, 2], minimum 0 at 0.75).
#pragma once
#include <cmath>
#include <vector>
inline double Fn(int k, const std::vector<double>& x) {
  const int n = x.size();
  double s = 0;
  if (k == 0) {
    for (double v : x) s += (v - 0.3) * (v - 0.3);
    return s;
  }
  if (k == 1) {
    for (int i = 0; i < n; ++i)
      s += std::pow(10.0, 6.0 * i / (n - 1)) * (x[i] - 0.3) * (x[i] - 0.3);
    return s;
  }
  for (int i = 0; i + 1 < n; ++i) {
    double a = 4 * x[i] - 2, b = 4 * x[i + 1] - 2;
    s += 100 * (b - a * a) * (b - a * a) + (1 - a) * (1 - a);
  }
  return s;
}
