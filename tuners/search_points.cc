#include "tuners/search_points.h"

#include <fmt/format.h>

#include <algorithm>
#include <limits>
#include <numeric>

#include "src/simulation/trace.h"
#include "tuners/split_mix64.h"

namespace ninatune::tuners {

std::vector<std::vector<double>> LatinHypercube(int count, const std::vector<double>& lower,
                                                const std::vector<double>& upper,
                                                std::uint64_t seed) {
  const std::size_t n = lower.size();
  std::vector<std::vector<double>> points(count, std::vector<double>(n));
  SplitMix64 rng{seed ^ 0x4C48535F53454544ULL};
  for (std::size_t d = 0; d < n; ++d) {
    std::vector<int> strata(count);
    std::iota(strata.begin(), strata.end(), 0);
    for (int i = count - 1; i > 0; --i) {
      std::swap(strata[i], strata[rng.Below(static_cast<std::uint64_t>(i) + 1)]);
    }
    for (int i = 0; i < count; ++i) {
      const double u = (strata[i] + rng.Uniform()) / count;
      points[i][d] = lower[d] + u * (upper[d] - lower[d]);
    }
  }
  return points;
}

// Feasible first (by cost), then infeasible by violation, then cost; earliest on ties.
bool BetterPoint(const PointRecord& a, const PointRecord& b) {
  if (a.feasible != b.feasible) return a.feasible;
  if (!a.feasible && a.violation != b.violation) return a.violation < b.violation;
  if (a.cost != b.cost) return a.cost < b.cost;
  return a.index < b.index;
}

double MaxViolation(const std::vector<double>& constraints) {
  double v = -std::numeric_limits<double>::infinity();
  for (const double c : constraints) v = std::max(v, c);
  return constraints.empty() ? 0.0 : v;
}

std::string FailureSummary(const FailureCounts& f) {
  std::string out;
  long total = 0;
  for (std::size_t k = 1; k < f.size(); ++k) {
    total += f[k];
    if (f[k] > 0) {
      out += fmt::format("{}{} {}", out.empty() ? "" : ", ", f[k],
                         simulation::StatusName(static_cast<simulation::SimulationStatus>(k)));
    }
  }
  return out.empty() ? "0" : fmt::format("{} ({})", total, out);
}

std::vector<double> LocalSteps(const std::vector<double>& lower, const std::vector<double>& upper,
                               double step_fraction, double step,
                               const std::vector<double>& deviations) {
  const bool from_cmaes = !deviations.empty() && deviations.size() == lower.size();
  std::vector<double> out(lower.size());
  for (std::size_t i = 0; i < lower.size(); ++i) {
    const double fraction =
        from_cmaes ? std::min(step_fraction, deviations[i] * step_fraction / step) : step_fraction;
    out[i] = fraction * (upper[i] - lower[i]);
  }
  return out;
}

}  // namespace ninatune::tuners
