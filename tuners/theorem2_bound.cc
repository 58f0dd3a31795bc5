#include "tuners/theorem2_bound.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

#include "src/core/check.h"

namespace ninatune::tuners {

NonlinearityBounds EstimateNonlinearityBounds(const std::vector<double>& time,
                                              const std::vector<double>& f,
                                              const Theorem2Options& options) {
  NINATUNE_CHECK(options.window > 0.0, "Theorem-2 window must be positive");
  const std::size_t n = std::min(time.size(), f.size());
  NonlinearityBounds out;
  if (n == 0) return out;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(f[i])) return {kInf, kInf};
  }
  // Window boundaries: [begin, end) sample ranges.
  std::vector<std::size_t> starts;
  const double t0 = time.front();
  long current = -1;
  for (std::size_t i = 0; i < n; ++i) {
    // The 1e-9 absorbs round-off of grid times (0.7 = 70 * 0.01 may come out as 0.69999...).
    const long k = static_cast<long>(std::floor((time[i] - t0) / options.window + 1e-9));
    if (k != current) {
      starts.push_back(i);
      current = k;
    }
  }
  starts.push_back(n);
  // Merge a short trailing window (less than half a window of time) into its predecessor.
  if (starts.size() > 2) {
    const std::size_t last_begin = starts[starts.size() - 2];
    const double span = time[n - 1] - time[last_begin];
    if (span < 0.5 * options.window) starts.erase(starts.end() - 2);
  }
  for (std::size_t w = 0; w + 1 < starts.size(); ++w) {
    double sum = 0.0;
    for (std::size_t i = starts[w]; i < starts[w + 1]; ++i) sum += f[i];
    const double mean = sum / static_cast<double>(starts[w + 1] - starts[w]);
    out.steady = std::max(out.steady, std::abs(mean));
    for (std::size_t i = starts[w]; i < starts[w + 1]; ++i) {
      out.alternating = std::max(out.alternating, std::abs(f[i] - mean));
    }
  }
  out.steady *= options.safety_factor;
  out.alternating *= options.safety_factor;
  return out;
}

NonlinearityBounds MergeBounds(const NonlinearityBounds& a, const NonlinearityBounds& b) {
  return {std::max(a.steady, b.steady), std::max(a.alternating, b.alternating)};
}

Theorem2Check CheckTheorem2(const controllers::NinaGains<double>& gains,
                            const NonlinearityBounds& bounds, double required_margin) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  Theorem2Check c;
  c.k = gains.K;
  c.bounds = bounds;
  const double w = bounds.alternating;
  const double fs = bounds.steady;
  const double numerator = gains.A * (w * w + fs * fs);
  if (!std::isfinite(numerator)) {
    c.k_min = kInf;
  } else if (numerator == 0.0) {
    c.k_min = 0.0;
  } else {
    c.k_min = gains.B > 0.0 ? numerator / (4.0 * gains.B) : kInf;
  }
  c.margin = c.k - c.k_min;
  c.ultimate_xi_bound =
      c.margin > 0.0 && std::isfinite(c.margin) ? std::sqrt(w * gains.theta_s / c.margin) : kInf;
  const double required = (1.0 + required_margin) * c.k_min;
  c.holds = std::isfinite(c.k_min) && c.k > 0.0 && c.k > required;
  c.constraint = std::isfinite(required) && c.k > 0.0 ? (required - c.k) / c.k : 1.0;
  return c;
}

}  // namespace ninatune::tuners
