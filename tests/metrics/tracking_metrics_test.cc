// Tests of the trace metrics (DESIGN.md section 5) on synthetic signals whose answers are
// known in closed form or from a root of the closed-form signal, found by bisection here
// independently of the sampled implementation.
#include "src/metrics/tracking_metrics.h"

#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

namespace ninatune::metrics {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kRadToDeg = 180.0 / kPi;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// t_k = t0 + k dt for k = 0..round((t1 - t0) / dt); index-based to avoid drift.
std::vector<double> UniformTime(double t0, double t1, double dt) {
  const auto count = static_cast<std::size_t>(std::llround((t1 - t0) / dt)) + 1;
  std::vector<double> time(count);
  for (std::size_t k = 0; k < count; ++k) time[k] = t0 + static_cast<double>(k) * dt;
  return time;
}

std::vector<double> Sample(const std::vector<double>& time,
                           const std::function<double(double)>& f) {
  std::vector<double> values(time.size());
  for (std::size_t k = 0; k < time.size(); ++k) values[k] = f(time[k]);
  return values;
}

// The last root of g in [t_lo, t_hi] at which g changes from > 0 to <= 0, found by a fine
// backward scan and bisection of the continuous g. NaN if there is none.
double LastDownCrossing(const std::function<double(double)>& g, double t_lo, double t_hi) {
  constexpr double kScanStep = 1e-5;
  for (double b = t_hi; b - kScanStep >= t_lo; b -= kScanStep) {
    double a = b - kScanStep;
    if (g(a) > 0.0 && g(b) <= 0.0) {
      double hi = b;
      for (int i = 0; i < 80; ++i) {
        const double mid = 0.5 * (a + hi);
        (g(mid) > 0.0 ? a : hi) = mid;
      }
      return 0.5 * (a + hi);
    }
  }
  return kNaN;
}

simulation::SubsystemTrace TraceWithError(std::vector<double> e) {
  simulation::SubsystemTrace trace;
  trace.name = "load_1";
  trace.e = std::move(e);
  return trace;
}

// ---------------------------------------------------------------------------------------
// SteadyBand

TEST(TrackingMetricsTest, SteadyBandIgnoresSamplesBeforeWindow) {
  const std::vector<double> time = UniformTime(0.0, 10.0, 0.01);
  // Large values before t = 4 must not widen the band of 0.5 cos(2 pi t) after it.
  const std::vector<double> values = Sample(time, [](double t) {
    if (t <= 4.0) return t < 1.0 ? -7.0 : 5.0;
    return 0.5 * std::cos(2.0 * kPi * t);
  });
  const auto [lower, upper] = SteadyBand(time, values, 4.0);
  EXPECT_NEAR(lower, -0.5, 1e-12);
  EXPECT_NEAR(upper, 0.5, 1e-12);
}

TEST(TrackingMetricsTest, SteadyBandWindowIsStrict) {
  const std::vector<double> time = {0.0, 1.0, 2.0, 3.0};
  const std::vector<double> values = {9.0, 8.0, 1.0, 2.0};
  const auto [lower, upper] = SteadyBand(time, values, 1.0);  // the sample at t = 1 is out
  EXPECT_DOUBLE_EQ(lower, 1.0);
  EXPECT_DOUBLE_EQ(upper, 2.0);
}

TEST(TrackingMetricsTest, SteadyBandOfEmptyWindowIsZero) {
  const std::vector<double> time = {0.0, 1.0, 2.0};
  const std::vector<double> values = {3.0, 4.0, 5.0};
  EXPECT_EQ(SteadyBand(time, values, 2.0), std::make_pair(0.0, 0.0));
  EXPECT_EQ(SteadyBand({}, {}, 0.0), std::make_pair(0.0, 0.0));
}

TEST(TrackingMetricsTest, SteadyBandPropagatesNaN) {
  const std::vector<double> time = {0.0, 1.0, 2.0, 3.0};
  const std::vector<double> values = {0.0, 1.0, kNaN, 2.0};
  const auto [lower, upper] = SteadyBand(time, values, 0.5);
  EXPECT_TRUE(std::isnan(lower));
  EXPECT_TRUE(std::isnan(upper));
}

// ---------------------------------------------------------------------------------------
// ConvergenceTime

TEST(TrackingMetricsTest, ConvergenceTimeOfDecayPlusSineMatchesAnalyticCrossing) {
  // e(t) = A e^{-t} + B sin(w t) against the band [-B, B] enlarged by 10 % of its width 2 B
  // on each side: e leaves [-1.2 B, 1.2 B] only above it, and for the last time where
  // A e^{-t} + B sin(w t) falls through 1.2 B. That time T_c is bounded by T* = ln(5 A / B)
  // (afterwards A e^{-t} < 0.2 B) and T* - 2 pi / w (a sine peak in the last period before
  // T* is above 1.2 B).
  constexpr double kA = 1.0, kB = 0.05, kW = 4.0 * kPi;
  auto e = [&](double t) { return kA * std::exp(-t) + kB * std::sin(kW * t); };
  const std::vector<double> time = UniformTime(0.0, 10.0, 1e-3);
  const double t_c = ConvergenceTime(time, Sample(time, e), {-kB, kB}, 0.10);

  const double t_star = std::log(5.0 * kA / kB);
  EXPECT_LE(t_c, t_star);
  EXPECT_GE(t_c, t_star - 2.0 * kPi / kW);
  const double expected =
      LastDownCrossing([&](double t) { return e(t) - 1.2 * kB; }, t_star - 2.0 * kPi / kW, t_star);
  ASSERT_FALSE(std::isnan(expected));
  EXPECT_NEAR(t_c, expected, 1e-5);
}

TEST(TrackingMetricsTest, ConvergenceTimeInterpolatesTheBoundaryCrossing) {
  // v = max(1 - t, 0) on a coarse grid: it enters [-0.1, 0.1] at t = 0.9 exactly (linear
  // between the samples at 0.75 and 1.0), and the 50 %-enlarged band [-0.2, 0.2] at 0.8.
  const std::vector<double> time = UniformTime(0.0, 2.0, 0.25);
  const std::vector<double> v = Sample(time, [](double t) { return std::max(1.0 - t, 0.0); });
  EXPECT_NEAR(ConvergenceTime(time, v, {-0.1, 0.1}, 0.0), 0.9, 1e-12);
  EXPECT_NEAR(ConvergenceTime(time, v, {-0.1, 0.1}, 0.5), 0.8, 1e-12);
  // The same from below, through the lower boundary; a reversed band is reordered.
  const std::vector<double> w = Sample(time, [](double t) { return -std::max(1.0 - t, 0.0); });
  EXPECT_NEAR(ConvergenceTime(time, w, {0.1, -0.1}, 0.0), 0.9, 1e-12);
}

TEST(TrackingMetricsTest, ConvergenceTimeIsFirstTimeWhenInsideThroughout) {
  const std::vector<double> time = {0.5, 1.0, 1.5};
  const std::vector<double> values = {0.2, -0.2, 0.1};
  // Band [-0.2, 0.2]; 0.2 and -0.2 are on its (closed) boundary.
  EXPECT_DOUBLE_EQ(ConvergenceTime(time, values, {-0.2, 0.2}, 0.0), 0.5);
}

TEST(TrackingMetricsTest, ConvergenceTimeIsLastTimeWhenNeverSettling) {
  const std::vector<double> time = {0.0, 1.0, 2.0, 3.0};
  const std::vector<double> values = {0.0, 0.0, 0.0, 1.0};
  EXPECT_DOUBLE_EQ(ConvergenceTime(time, values, {-0.5, 0.5}, 0.1), 3.0);
}

TEST(TrackingMetricsTest, ConvergenceTimeEnlargesZeroWidthBandByTinyMargin) {
  const std::vector<double> time = {0.0, 1.0, 2.0, 3.0, 4.0};
  // A step from 1 to 0 enters the zero-width band {0, 0} at t = 2 (to 1e-12).
  EXPECT_NEAR(ConvergenceTime(time, {1.0, 1.0, 0.0, 0.0, 0.0}, {0.0, 0.0}, 0.1), 2.0, 1e-11);
  // Within 1e-12 of the band counts as inside; 1e-9 does not.
  EXPECT_DOUBLE_EQ(ConvergenceTime(time, {0.0, 1e-13, -1e-13, 0.0, 0.0}, {0.0, 0.0}, 0.1), 0.0);
  EXPECT_DOUBLE_EQ(ConvergenceTime(time, {0.0, 0.0, 0.0, 0.0, 1e-9}, {0.0, 0.0}, 0.1), 4.0);
}

TEST(TrackingMetricsTest, ConvergenceTimeTreatsNaNAsOutside) {
  const std::vector<double> time = {0.0, 1.0, 2.0, 3.0};
  const std::vector<double> values = {0.0, kNaN, 0.0, 0.0};
  EXPECT_DOUBLE_EQ(ConvergenceTime(time, values, {-1.0, 1.0}, 0.1), 2.0);
}

TEST(TrackingMetricsTest, ConvergenceTimeOfEmptySignalIsZero) {
  EXPECT_DOUBLE_EQ(ConvergenceTime({}, {}, {-1.0, 1.0}, 0.1), 0.0);
  EXPECT_DOUBLE_EQ(ConvergenceTime({0.0, 1.0}, {}, {-1.0, 1.0}, 0.1), 0.0);
}

// ---------------------------------------------------------------------------------------
// Integrate and TotalVariationPerSecond

TEST(TrackingMetricsTest, IntegrateIsExactForARampOnANonUniformGrid) {
  const std::vector<double> time = {0.0, 0.1, 0.5, 0.6, 1.3, 2.0};
  const std::vector<double> f = Sample(time, [](double t) { return 3.0 * t - 1.0; });
  EXPECT_NEAR(Integrate(time, f), 1.5 * 4.0 - 2.0, 1e-12);  // int_0^2 (3 t - 1) dt = 4
  EXPECT_DOUBLE_EQ(Integrate({1.0}, {5.0}), 0.0);
  EXPECT_DOUBLE_EQ(Integrate({}, {}), 0.0);
}

TEST(TrackingMetricsTest, TotalVariationOfASquareWave) {
  // +-a square wave, half period 0.5 s, over 10 s: 20 switches of 2 a, so 4 a per second.
  constexpr double kAmplitude = 2.0;
  const std::vector<double> time = UniformTime(0.0, 10.0, 1e-3);
  std::vector<double> tau(time.size());
  for (std::size_t k = 0; k < tau.size(); ++k) {
    tau[k] = (k / 500) % 2 == 0 ? kAmplitude : -kAmplitude;
  }
  EXPECT_NEAR(TotalVariationPerSecond(time, tau), 4.0 * kAmplitude, 1e-9);
}

TEST(TrackingMetricsTest, TotalVariationNeedsTwoSamplesAndAPositiveSpan) {
  EXPECT_DOUBLE_EQ(TotalVariationPerSecond({0.0}, {3.0}), 0.0);
  EXPECT_DOUBLE_EQ(TotalVariationPerSecond({}, {}), 0.0);
  EXPECT_DOUBLE_EQ(TotalVariationPerSecond({1.0, 1.0}, {0.0, 5.0}), 0.0);
  EXPECT_DOUBLE_EQ(TotalVariationPerSecond({1.0, 3.0}, {0.0, -5.0}), 2.5);
}

// ---------------------------------------------------------------------------------------
// ComputeSubsystemMetrics

TEST(TrackingMetricsTest, PositionMetricsOfDecayPlusSine) {
  // e(t) = A e^{-5 t} + B sin(2 pi t), t in [0, 10]: after t_M1 = 4 the decay is
  // A e^{-20} ~ 1e-9 rad, so SSP = [-B, B], RMS = B / sqrt(2) (six whole periods, uniform
  // samples) and max |e| = B, all in degrees. CTP is the last fall of e through
  // B + 10 % of 2 B = 1.2 B, within [T* - 1, T*] for T* = ln(5 A / B) / 5.
  constexpr double kA = 0.5, kB = 0.01;
  auto e = [&](double t) { return kA * std::exp(-5.0 * t) + kB * std::sin(2.0 * kPi * t); };
  const std::vector<double> time = UniformTime(0.0, 10.0, 1e-3);
  const SubsystemMetrics m = ComputeSubsystemMetrics(time, TraceWithError(Sample(time, e)), {});

  EXPECT_NEAR(m.ssp_deg.first, -kB * kRadToDeg, 1e-6);
  EXPECT_NEAR(m.ssp_deg.second, kB * kRadToDeg, 1e-6);
  EXPECT_NEAR(m.rms_deg, kB / std::sqrt(2.0) * kRadToDeg, 1e-6);
  EXPECT_NEAR(m.max_abs_deg, kB * kRadToDeg, 1e-6);

  const double t_star = std::log(5.0 * kA / kB) / 5.0;
  EXPECT_LE(m.ctp_s, t_star);
  EXPECT_GE(m.ctp_s, t_star - 1.0);
  const double expected =
      LastDownCrossing([&](double t) { return e(t) - 1.2 * kB; }, t_star - 1.0, t_star);
  ASSERT_FALSE(std::isnan(expected));
  EXPECT_NEAR(m.ctp_s, expected, 1e-5);
}

TEST(TrackingMetricsTest, SteadyWindowFollowsTheOption) {
  // e = 0.1 for t <= 6, 0 afterwards: with t_M1 = 4 the band is [0, 0.1] rad, with t_M1 = 6
  // it is {0, 0} and e is inside it only after t = 6.
  const std::vector<double> time = UniformTime(0.0, 10.0, 0.5);
  const auto trace = TraceWithError(Sample(time, [](double t) { return t <= 6.0 ? 0.1 : 0.0; }));
  MetricsOptions options;
  options.steady_state_start = 4.0;
  SubsystemMetrics m = ComputeSubsystemMetrics(time, trace, options);
  EXPECT_NEAR(m.ssp_deg.second, 0.1 * kRadToDeg, 1e-12);
  EXPECT_DOUBLE_EQ(m.ctp_s, 0.0);
  EXPECT_NEAR(m.rms_deg, std::sqrt(4.0 / 12.0) * 0.1 * kRadToDeg, 1e-12);  // 4 of 12 at 0.1
  options.steady_state_start = 6.0;
  m = ComputeSubsystemMetrics(time, trace, options);
  EXPECT_EQ(m.ssp_deg, std::make_pair(0.0, 0.0));
  EXPECT_NEAR(m.ctp_s, 6.5, 1e-9);
  EXPECT_DOUBLE_EQ(m.max_abs_deg, 0.0);
}

TEST(TrackingMetricsTest, IntegralMetricsOfARampHaveClosedForms) {
  // e = -c t on [0, T]: IAE = c T^2 / 2 (trapezoid exact), ISE = c^2 T^3 / 3 and
  // ITAE = c T^3 / 3, each with trapezoid error T h^2 f'' / 12.
  constexpr double kC = 0.1, kT = 2.0, kH = 1e-3;
  const std::vector<double> time = UniformTime(0.0, kT, kH);
  const SubsystemMetrics m = ComputeSubsystemMetrics(
      time, TraceWithError(Sample(time, [](double t) { return -kC * t; })), {});
  EXPECT_NEAR(m.iae, kC * kT * kT / 2.0, 1e-12);
  EXPECT_NEAR(m.ise, kC * kC * kT * kT * kT / 3.0, kT * kH * kH * 2.0 * kC * kC / 12.0 + 1e-14);
  EXPECT_NEAR(m.itae, kC * kT * kT * kT / 3.0, kT * kH * kH * 2.0 * kC / 12.0 + 1e-14);
  EXPECT_GT(m.itae - kC * kT * kT * kT / 3.0, 0.0);  // trapezoid over-estimates a convex f
}

TEST(TrackingMetricsTest, ItaeWeightsByTheTraceTime) {
  // |e| = c on [1, 3]: ITAE = c (3^2 - 1^2) / 2 = 4 c, not c 2^2 / 2 from a shifted clock.
  constexpr double kC = 0.25;
  const std::vector<double> time = UniformTime(1.0, 3.0, 0.01);
  const SubsystemMetrics m = ComputeSubsystemMetrics(
      time, TraceWithError(std::vector<double>(time.size(), -kC)), {});
  EXPECT_NEAR(m.itae, 4.0 * kC, 1e-12);
  EXPECT_NEAR(m.iae, 2.0 * kC, 1e-12);
  EXPECT_NEAR(m.ise, 2.0 * kC * kC, 1e-12);
}

TEST(TrackingMetricsTest, EstimationBandUsesItsOwnWindow) {
  // F_tilde = F - F_hat = e^{-t} with t_M2 = 6 (t_M1 = 4 must not be used): SSE =
  // [e^{-10}, e^{-t1}] for t1 the first sample after 6, and CTE is where e^{-t} falls
  // through the upper edge enlarged by 10 % of the band width.
  const std::vector<double> time = UniformTime(0.0, 10.0, 1e-3);
  simulation::SubsystemTrace trace = TraceWithError(std::vector<double>(time.size(), 0.0));
  trace.F = Sample(time, [](double t) { return 2.0 + std::sin(t); });
  trace.F_hat = Sample(time, [](double t) { return 2.0 + std::sin(t) - std::exp(-t); });
  MetricsOptions options;
  options.steady_state_start = 4.0;
  options.estimation_steady_start = 6.0;
  const SubsystemMetrics m = ComputeSubsystemMetrics(time, trace, options);

  std::size_t first = 0;
  while (time[first] <= 6.0) ++first;
  const double t1 = time[first];
  ASSERT_NEAR(t1, 6.0, 1.01e-3);
  const double upper = std::exp(-t1);
  const double lower = std::exp(-10.0);
  EXPECT_NEAR(m.sse.first, lower, 1e-12);
  EXPECT_NEAR(m.sse.second, upper, 1e-12);
  EXPECT_NEAR(m.cte_s, -std::log(upper + 0.1 * (upper - lower)), 1e-6);
  // e = 0 throughout: inside its zero band from the first sample.
  EXPECT_EQ(m.ssp_deg, std::make_pair(0.0, 0.0));
  EXPECT_DOUBLE_EQ(m.ctp_s, 0.0);
}

TEST(TrackingMetricsTest, PeakTauIsTheLargestMagnitude) {
  const std::vector<double> time = {0.0, 1.0, 2.0, 3.0};
  simulation::SubsystemTrace trace = TraceWithError({0.0, 0.0, 0.0, 0.0});
  trace.tau = {1.0, -3.5, 2.0, 0.5};
  const SubsystemMetrics m = ComputeSubsystemMetrics(time, trace, {});
  EXPECT_DOUBLE_EQ(m.peak_tau, 3.5);
  EXPECT_DOUBLE_EQ(m.tau_tv_per_s, (4.5 + 5.5 + 1.5) / 3.0);
}

TEST(TrackingMetricsTest, SaturatedTimeCountsEachSampleUntilTheNext) {
  const std::vector<double> time = {0.0, 0.1, 0.3, 0.6, 1.0};
  simulation::SubsystemTrace trace = TraceWithError({0.0, 0.0, 0.0, 0.0, 0.0});
  trace.saturated = {1, 0, 1, 1, 1};  // [0, 0.1) + [0.3, 0.6) + [0.6, 1.0); the last adds 0
  EXPECT_NEAR(ComputeSubsystemMetrics(time, trace, {}).saturated_s, 0.1 + 0.3 + 0.4, 1e-12);
  trace.saturated = {1, 1, 1, 1, 1};
  EXPECT_NEAR(ComputeSubsystemMetrics(time, trace, {}).saturated_s, 1.0, 1e-12);
  trace.saturated = {0, 0, 0, 0, 1};
  EXPECT_DOUBLE_EQ(ComputeSubsystemMetrics(time, trace, {}).saturated_s, 0.0);
}

void ExpectAllZero(const SubsystemMetrics& m) {
  EXPECT_EQ(m.ssp_deg, std::make_pair(0.0, 0.0));
  EXPECT_DOUBLE_EQ(m.ctp_s, 0.0);
  EXPECT_EQ(m.sse, std::make_pair(0.0, 0.0));
  EXPECT_DOUBLE_EQ(m.cte_s, 0.0);
  EXPECT_DOUBLE_EQ(m.rms_deg, 0.0);
  EXPECT_DOUBLE_EQ(m.max_abs_deg, 0.0);
  EXPECT_DOUBLE_EQ(m.iae, 0.0);
  EXPECT_DOUBLE_EQ(m.ise, 0.0);
  EXPECT_DOUBLE_EQ(m.itae, 0.0);
  EXPECT_DOUBLE_EQ(m.peak_tau, 0.0);
  EXPECT_DOUBLE_EQ(m.tau_tv_per_s, 0.0);
  EXPECT_DOUBLE_EQ(m.saturated_s, 0.0);
}

TEST(TrackingMetricsTest, EmptyAndOneSampleTracesGiveZeros) {
  ExpectAllZero(ComputeSubsystemMetrics({}, simulation::SubsystemTrace{}, {}));
  // A trace with signals but no time, and a one-sample trace at rest.
  simulation::SubsystemTrace trace = TraceWithError({0.3});
  trace.tau = {0.0};
  trace.F = {1.0};
  trace.F_hat = {1.0};
  trace.saturated = {1};
  ExpectAllZero(ComputeSubsystemMetrics({}, trace, {}));
  ExpectAllZero(ComputeSubsystemMetrics({0.0}, TraceWithError({0.0}), {}));
}

TEST(TrackingMetricsTest, MissingEstimateGivesZeroEstimationMetrics) {
  const std::vector<double> time = UniformTime(0.0, 6.0, 0.5);
  simulation::SubsystemTrace trace = TraceWithError(std::vector<double>(time.size(), 0.01));
  trace.F = std::vector<double>(time.size(), 3.0);  // no F_hat recorded
  const SubsystemMetrics m = ComputeSubsystemMetrics(time, trace, {});
  EXPECT_EQ(m.sse, std::make_pair(0.0, 0.0));
  EXPECT_DOUBLE_EQ(m.cte_s, 0.0);
  EXPECT_NEAR(m.max_abs_deg, 0.01 * kRadToDeg, 1e-12);  // the position metrics still work
}

TEST(TrackingMetricsTest, MismatchedLengthsUseTheCommonPrefix) {
  const std::vector<double> time = {0.0, 1.0, 2.0};
  simulation::SubsystemTrace trace = TraceWithError({1.0, 1.0, 1.0, 100.0, 100.0});
  trace.tau = {1.0, 2.0};
  trace.saturated = {1, 1, 1, 1, 1, 1};
  const SubsystemMetrics m = ComputeSubsystemMetrics(time, trace, {});
  EXPECT_DOUBLE_EQ(m.iae, 2.0);
  EXPECT_DOUBLE_EQ(m.peak_tau, 2.0);
  EXPECT_DOUBLE_EQ(m.tau_tv_per_s, 1.0);
  EXPECT_DOUBLE_EQ(m.saturated_s, 2.0);
}

TEST(TrackingMetricsTest, NaNInTheSteadyWindowPropagates) {
  const std::vector<double> time = {0.0, 5.0, 6.0, 7.0};
  const SubsystemMetrics m =
      ComputeSubsystemMetrics(time, TraceWithError({0.0, 0.1, kNaN, 0.1}), {});
  EXPECT_TRUE(std::isnan(m.ssp_deg.first));
  EXPECT_TRUE(std::isnan(m.ssp_deg.second));
  EXPECT_TRUE(std::isnan(m.rms_deg));
  EXPECT_TRUE(std::isnan(m.max_abs_deg));
  EXPECT_TRUE(std::isnan(m.iae));
  EXPECT_DOUBLE_EQ(m.ctp_s, 7.0);  // a NaN band contains nothing: never settles
}

// ---------------------------------------------------------------------------------------
// ComputeTraceMetrics

TEST(TrackingMetricsTest, TraceMetricsAreKeyedBySubsystemName) {
  simulation::Trace trace;
  trace.time = {0.0, 1.0, 2.0};
  simulation::SubsystemTrace motor = TraceWithError({-0.5, -0.5, -0.5});
  motor.name = "motor_1";
  motor.motor_side = true;
  simulation::SubsystemTrace load = TraceWithError({0.25, 0.25, 0.25});
  trace.subsystems = {motor, load};

  const TraceMetrics metrics =
      ComputeTraceMetrics(trace, {}, "nina", "section6_sinusoid", "ok");
  EXPECT_EQ(metrics.controller, "nina");
  EXPECT_EQ(metrics.scenario, "section6_sinusoid");
  EXPECT_EQ(metrics.status, "ok");
  ASSERT_EQ(metrics.subsystems.size(), 2u);
  ASSERT_TRUE(metrics.subsystems.contains("load_1"));
  ASSERT_TRUE(metrics.subsystems.contains("motor_1"));
  EXPECT_DOUBLE_EQ(metrics.subsystems.at("load_1").iae, 0.5);
  EXPECT_DOUBLE_EQ(metrics.subsystems.at("motor_1").iae, 1.0);
  EXPECT_EQ(metrics.subsystems.begin()->first, "load_1");  // sorted, deterministic order
}

TEST(TrackingMetricsTest, EmptyTraceGivesNoSubsystems) {
  const TraceMetrics metrics = ComputeTraceMetrics({}, {}, "nina", "s", "diverged");
  EXPECT_TRUE(metrics.subsystems.empty());
  EXPECT_EQ(metrics.status, "diverged");
}

}  // namespace
}  // namespace ninatune::metrics
