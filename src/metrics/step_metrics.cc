#include "src/metrics/step_metrics.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <variant>

#include "src/controllers/controller_config.h"

namespace ninatune::metrics {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Time at which the normalised response y first reaches `level` (y_k >= level), searching
// samples [first, n); interpolated between the sample before and the crossing sample when
// the sample before is in the range. nullopt if never reached.
std::optional<double> FirstCrossing(const std::vector<double>& time, const std::vector<double>& y,
                                    std::size_t first, std::size_t n, double level) {
  for (std::size_t k = first; k < n; ++k) {
    if (!(y[k] >= level)) continue;
    if (k == first || !std::isfinite(y[k - 1]) || !std::isfinite(y[k])) return time[k];
    const double fraction = (level - y[k - 1]) / (y[k] - y[k - 1]);
    return time[k - 1] + fraction * (time[k] - time[k - 1]);
  }
  return std::nullopt;
}

}  // namespace

StepMetrics ComputeStepMetrics(const std::vector<double>& time, const std::vector<double>& position,
                               double initial, double final, double step_time,
                               double settling_fraction) {
  StepMetrics metrics{kNaN, kNaN, 0.0};
  const double step = final - initial;
  const std::size_t n = std::min(time.size(), position.size());
  const auto end = time.begin() + static_cast<std::ptrdiff_t>(n);
  const auto first_it = std::lower_bound(time.begin(), end, step_time);
  const std::size_t first = static_cast<std::size_t>(first_it - time.begin());
  if (!(step != 0.0) || !std::isfinite(step) || first >= n) return metrics;

  // Normalised response: 0 at `initial`, 1 at `final`, whatever the step's sign.
  std::vector<double> y(n, 0.0);
  for (std::size_t k = first; k < n; ++k) y[k] = (position[k] - initial) / step;

  // Rise time, 10 % -> 90 %.
  const std::optional<double> t10 = FirstCrossing(time, y, first, n, 0.1);
  const std::optional<double> t90 = FirstCrossing(time, y, first, n, 0.9);
  if (t10 && t90) metrics.rise_time_s = *t90 - *t10;

  // Settling time: |y - 1| <= settling_fraction from then on.
  const double tolerance = std::abs(settling_fraction);
  auto inside = [&](double value) { return std::abs(value - 1.0) <= tolerance; };  // NaN: outside
  std::size_t k = n;  // one past the last sample outside the band
  while (k > first && inside(y[k - 1])) --k;
  if (k == first) {
    metrics.settling_time_s = 0.0;
  } else if (k < n) {
    // Sample k - 1 is outside and sample k inside: interpolate to the boundary crossing.
    const double outside_value = y[k - 1];
    double entry_time = time[k];
    if (std::isfinite(outside_value)) {
      const double boundary = outside_value > 1.0 ? 1.0 + tolerance : 1.0 - tolerance;
      const double fraction = (outside_value - boundary) / (outside_value - y[k]);
      entry_time = time[k - 1] + fraction * (time[k] - time[k - 1]);
    }
    metrics.settling_time_s = entry_time - step_time;
  }

  // Overshoot, sampled maximum beyond `final`.
  double peak = -std::numeric_limits<double>::infinity();
  for (std::size_t j = first; j < n; ++j) {
    if (std::isnan(y[j])) {
      peak = kNaN;
      break;
    }
    peak = std::max(peak, y[j]);
  }
  metrics.overshoot_percent = std::isnan(peak) ? kNaN : 100.0 * std::max(0.0, peak - 1.0);
  return metrics;
}

double RecoveryTime(const std::vector<double>& time, const std::vector<double>& error, double edge,
                    double until, double tolerance) {
  double last_outside = edge;
  bool any = false;
  for (std::size_t k = 0; k < time.size() && k < error.size(); ++k) {
    if (time[k] < edge || time[k] >= until) continue;
    any = true;
    if (std::abs(error[k]) > tolerance) last_outside = time[k];
  }
  if (!any || last_outside >= until - 1e-9) return std::nan("");
  return last_outside - edge;
}

double HoldingError(const std::vector<double>& time, const std::vector<double>& error, double from,
                    double to) {
  double holding = 0.0;
  for (std::size_t k = 0; k < time.size() && k < error.size(); ++k) {
    if (time[k] >= from && time[k] < to) holding = std::max(holding, std::abs(error[k]));
  }
  return holding;
}

std::vector<double> DisturbanceEdges(const simulation::Scenario& scenario) {
  std::vector<double> edges;
  for (const simulation::Disturbance& d : scenario.disturbances) {
    edges.push_back(d.start);
    if (std::isfinite(d.stop)) edges.push_back(d.stop);
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return edges;
}

std::optional<DisturbanceStepResponse> ComputeDisturbanceStepResponse(
    const simulation::Trace& trace, const simulation::Scenario& scenario, int joint,
    double tolerance) {
  if (joint < 0 || static_cast<std::size_t>(joint) >= scenario.reference.size()) return std::nullopt;
  const auto* step =
      std::get_if<controllers::StepReference>(&scenario.reference[static_cast<std::size_t>(joint)].shape);
  const simulation::SubsystemTrace* load =
      trace.Find(controllers::SubsystemName(controllers::SubsystemSide::kLoad, joint));
  if (step == nullptr || load == nullptr || trace.time.empty()) return std::nullopt;
  const std::vector<double> edges = DisturbanceEdges(scenario);
  const double first_edge = edges.empty() ? scenario.duration : edges.front();
  DisturbanceStepResponse out;
  out.step = ComputeStepMetrics(trace.time, load->q, step->initial, step->final, step->time);
  out.holding_error = HoldingError(trace.time, load->e, first_edge - 1.0, first_edge);
  for (std::size_t k = 0; k < edges.size(); ++k) {
    const double until = k + 1 < edges.size() ? edges[k + 1] : scenario.duration + 1e-9;
    out.recovery_times.push_back(RecoveryTime(trace.time, load->e, edges[k], until, tolerance));
  }
  return out;
}

}  // namespace ninatune::metrics
