#include "src/metrics/tracking_metrics.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <utility>

namespace ninatune::metrics {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;
constexpr double kZeroWidthEnlargement = 1e-12;  // absolute, in the signal's units
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::size_t CommonLength(const std::vector<double>& time, const std::vector<double>& values) {
  return std::min(time.size(), values.size());
}

// Index of the first sample with time > t_from (time is increasing), or n.
std::size_t FirstIndexAfter(const std::vector<double>& time, std::size_t n, double t_from) {
  const auto end = time.begin() + static_cast<std::ptrdiff_t>(n);
  return static_cast<std::size_t>(std::upper_bound(time.begin(), end, t_from) - time.begin());
}

// max |v_k| over [first, n), NaN-propagating; 0 for an empty range.
double MaxAbs(const std::vector<double>& values, std::size_t first, std::size_t n) {
  double result = 0.0;
  for (std::size_t k = first; k < n; ++k) {
    if (std::isnan(values[k])) return kNaN;
    result = std::max(result, std::abs(values[k]));
  }
  return result;
}

// sqrt(mean v_k^2) over [first, n); 0 for an empty range.
double SampleRms(const std::vector<double>& values, std::size_t first, std::size_t n) {
  if (first >= n) return 0.0;
  double sum_of_squares = 0.0;
  for (std::size_t k = first; k < n; ++k) sum_of_squares += values[k] * values[k];
  return std::sqrt(sum_of_squares / static_cast<double>(n - first));
}

std::pair<double, double> ToDegrees(std::pair<double, double> band) {
  return {band.first * kRadToDeg, band.second * kRadToDeg};
}

}  // namespace

std::pair<double, double> SteadyBand(const std::vector<double>& time,
                                     const std::vector<double>& values, double t_from) {
  const std::size_t n = CommonLength(time, values);
  const std::size_t first = FirstIndexAfter(time, n, t_from);
  if (first >= n) return {0.0, 0.0};
  double lower = values[first];
  double upper = values[first];
  for (std::size_t k = first; k < n; ++k) {
    if (std::isnan(values[k])) return {kNaN, kNaN};
    lower = std::min(lower, values[k]);
    upper = std::max(upper, values[k]);
  }
  return {lower, upper};
}

double ConvergenceTime(const std::vector<double>& time, const std::vector<double>& values,
                       std::pair<double, double> band, double enlargement) {
  const std::size_t n = CommonLength(time, values);
  if (n == 0) return 0.0;
  const double band_lower = std::min(band.first, band.second);
  const double band_upper = std::max(band.first, band.second);
  const double width = band_upper - band_lower;
  const double growth = width > 0.0 ? enlargement * width : kZeroWidthEnlargement;
  const double lower = band_lower - growth;
  const double upper = band_upper + growth;
  // NaN samples (and a NaN band) fail both comparisons and count as outside.
  auto inside = [&](double v) { return v >= lower && v <= upper; };

  std::size_t k = n;  // one past the last sample outside the band
  while (k > 0 && inside(values[k - 1])) --k;
  if (k == 0) return time[0];
  if (k == n) return time[n - 1];

  // Sample k - 1 is outside and sample k inside: interpolate to the boundary crossing.
  const double outside_value = values[k - 1];
  const double inside_value = values[k];
  if (!std::isfinite(outside_value)) return time[k];
  const double boundary = outside_value > upper ? upper : lower;
  const double fraction = (outside_value - boundary) / (outside_value - inside_value);
  return time[k - 1] + fraction * (time[k] - time[k - 1]);
}

double Integrate(const std::vector<double>& time, const std::vector<double>& f) {
  const std::size_t n = CommonLength(time, f);
  double integral = 0.0;
  for (std::size_t k = 1; k < n; ++k) {
    integral += 0.5 * (time[k] - time[k - 1]) * (f[k] + f[k - 1]);
  }
  return integral;
}

double TotalVariationPerSecond(const std::vector<double>& time, const std::vector<double>& values) {
  const std::size_t n = CommonLength(time, values);
  if (n < 2) return 0.0;
  const double span = time[n - 1] - time[0];
  if (!(span > 0.0)) return 0.0;
  double variation = 0.0;
  for (std::size_t k = 1; k < n; ++k) variation += std::abs(values[k] - values[k - 1]);
  return variation / span;
}

SubsystemMetrics ComputeSubsystemMetrics(const std::vector<double>& time,
                                         const simulation::SubsystemTrace& trace,
                                         const MetricsOptions& options) {
  SubsystemMetrics m;

  // Position tracking error e = ref - q (rad).
  const std::vector<double>& e = trace.e;
  const std::size_t n_e = CommonLength(time, e);
  if (n_e > 0) {
    const std::pair<double, double> ssp = SteadyBand(time, e, options.steady_state_start);
    m.ssp_deg = ToDegrees(ssp);
    m.ctp_s = ConvergenceTime(time, e, ssp, options.band_enlargement);

    const std::size_t first = FirstIndexAfter(time, n_e, options.steady_state_start);
    m.rms_deg = SampleRms(e, first, n_e) * kRadToDeg;
    m.max_abs_deg = MaxAbs(e, first, n_e) * kRadToDeg;

    std::vector<double> abs_e(n_e), e_squared(n_e), t_abs_e(n_e);
    for (std::size_t k = 0; k < n_e; ++k) {
      abs_e[k] = std::abs(e[k]);
      e_squared[k] = e[k] * e[k];
      t_abs_e[k] = time[k] * abs_e[k];
    }
    m.iae = Integrate(time, abs_e);
    m.ise = Integrate(time, e_squared);
    m.itae = Integrate(time, t_abs_e);
  }

  // Estimation error F_tilde = F - F_hat (N m), over the common prefix of F and F_hat.
  const std::size_t n_f = std::min({time.size(), trace.F.size(), trace.F_hat.size()});
  if (n_f > 0) {
    std::vector<double> f_tilde(n_f);
    for (std::size_t k = 0; k < n_f; ++k) f_tilde[k] = trace.F[k] - trace.F_hat[k];
    m.sse = SteadyBand(time, f_tilde, options.estimation_steady_start);
    m.cte_s = ConvergenceTime(time, f_tilde, m.sse, options.band_enlargement);
  }

  // Control effort.
  m.peak_tau = MaxAbs(trace.tau, 0, CommonLength(time, trace.tau));
  m.tau_tv_per_s = TotalVariationPerSecond(time, trace.tau);

  // Saturation: sample k covers [t_k, t_k+1) (zero-order hold).
  const std::size_t n_sat = std::min(time.size(), trace.saturated.size());
  for (std::size_t k = 0; k + 1 < n_sat; ++k) {
    if (trace.saturated[k] != 0) m.saturated_s += time[k + 1] - time[k];
  }
  return m;
}

TraceMetrics ComputeTraceMetrics(const simulation::Trace& trace, const MetricsOptions& options,
                                 std::string controller, std::string scenario,
                                 std::string status) {
  TraceMetrics metrics;
  metrics.controller = std::move(controller);
  metrics.scenario = std::move(scenario);
  metrics.status = std::move(status);
  for (const simulation::SubsystemTrace& subsystem : trace.subsystems) {
    metrics.subsystems.insert_or_assign(subsystem.name,
                                        ComputeSubsystemMetrics(trace.time, subsystem, options));
  }
  return metrics;
}

}  // namespace ninatune::metrics
