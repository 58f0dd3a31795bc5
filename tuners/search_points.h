// The points a search has evaluated and how they rank (tuner.cc), and the seeded Latin
// hypercube of its second stage. Internal to the tuner.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "tuners/objective.h"

namespace ninatune::tuners {

// One evaluated point of the search: its index in evaluation order, the decision vector, the
// cost, and the Theorem-2 constraints (<= 0 holds) with their largest value.
struct PointRecord {
  int index;
  std::vector<double> x;
  double cost;
  bool feasible;
  double violation;
  std::vector<double> constraints;
};

// Feasible first (by cost), then infeasible by violation, then cost; earliest on ties.
bool BetterPoint(const PointRecord& a, const PointRecord& b);

// The largest constraint value (0 for none).
double MaxViolation(const std::vector<double>& constraints);

// `count` points in the box [lower, upper], each dimension's strata permuted by Fisher-Yates
// from `seed`.
std::vector<std::vector<double>> LatinHypercube(int count, const std::vector<double>& lower,
                                                const std::vector<double>& upper,
                                                std::uint64_t seed);

// The local stage's initial step per variable: `step_fraction` of each range (the problem's
// `local.step`, halved for each restart: `step_fraction / step` is 1, 1/2, 1/4, ...), or with
// the CMA-ES stage's final standard deviations (`deviations`, fractions of each range; empty,
// or a size other than the box's, for none) at most that deviation times the same factor.
std::vector<double> LocalSteps(const std::vector<double>& lower, const std::vector<double>& upper,
                               double step_fraction, double step,
                               const std::vector<double>& deviations);

// "0", or "3 (2 diverged, 1 budget_exceeded)": the failed simulations by kind, for the
// progress line.
std::string FailureSummary(const FailureCounts& failures);

}  // namespace ninatune::tuners
