// Tests of the step-response metrics (paper Section 6.3) against closed-form responses:
// a first-order lag, for which rise and settling times are exact logarithms, and an
// underdamped second-order system, whose overshoot is exp(-zeta pi / sqrt(1 - zeta^2)) and
// whose rise and settling times are roots of its closed-form response (bisection here).
#include "src/metrics/step_metrics.h"

#include <cmath>
#include <cstddef>
#include <functional>
#include <numbers>
#include <optional>
#include <vector>

#include <gtest/gtest.h>

namespace ninatune::metrics {
namespace {

constexpr double kPi = std::numbers::pi;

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

// Root of g in [a, b] with g(a) and g(b) of opposite signs.
double Bisect(const std::function<double(double)>& g, double a, double b) {
  const bool a_negative = g(a) < 0.0;
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (a + b);
    ((g(mid) < 0.0) == a_negative ? a : b) = mid;
  }
  return 0.5 * (a + b);
}

// Unit step response of w_n^2 / (s^2 + 2 zeta w_n s + w_n^2), 0 < zeta < 1.
double SecondOrderStep(double t, double zeta, double w_n) {
  if (t <= 0.0) return 0.0;
  const double root = std::sqrt(1.0 - zeta * zeta);
  const double w_d = w_n * root;
  return 1.0 - std::exp(-zeta * w_n * t) / root * std::sin(w_d * t + std::acos(zeta));
}

// First-order lag y = 1 - e^{-(t - t_s)/T} after t_s, 0 before.
double FirstOrderStep(double t, double time_constant, double step_time) {
  return t < step_time ? 0.0 : 1.0 - std::exp(-(t - step_time) / time_constant);
}

TEST(StepMetricsTest, FirstOrderLagHasClosedFormRiseAndSettling) {
  // y(t) = 0.1 at T ln(10/9), 0.9 at T ln 10: rise = T ln 9; |y - 1| = 0.02 at T ln 50.
  constexpr double kT = 0.2, kStep = 0.5;
  const std::vector<double> time = UniformTime(0.0, 3.0, 1e-4);
  const std::vector<double> q = Sample(time, [](double t) { return FirstOrderStep(t, kT, kStep); });
  const StepMetrics m = ComputeStepMetrics(time, q, 0.0, 1.0, kStep);
  EXPECT_NEAR(m.rise_time_s, kT * std::log(9.0), 1e-6);
  EXPECT_NEAR(m.settling_time_s, kT * std::log(50.0), 1e-6);
  EXPECT_DOUBLE_EQ(m.overshoot_percent, 0.0);
}

TEST(StepMetricsTest, NegativeStepGivesTheSameMetrics) {
  constexpr double kT = 0.2, kStep = 0.5, kInitial = 2.0, kFinal = -1.0;
  const std::vector<double> time = UniformTime(0.0, 3.0, 1e-4);
  const std::vector<double> q = Sample(time, [](double t) {
    return kInitial + (kFinal - kInitial) * FirstOrderStep(t, kT, kStep);
  });
  const StepMetrics m = ComputeStepMetrics(time, q, kInitial, kFinal, kStep);
  EXPECT_NEAR(m.rise_time_s, kT * std::log(9.0), 1e-6);
  EXPECT_NEAR(m.settling_time_s, kT * std::log(50.0), 1e-6);
  EXPECT_DOUBLE_EQ(m.overshoot_percent, 0.0);
}

TEST(StepMetricsTest, SettlingFractionIsAnOption) {
  constexpr double kT = 0.2, kStep = 0.5;
  const std::vector<double> time = UniformTime(0.0, 3.0, 1e-4);
  const std::vector<double> q = Sample(time, [](double t) { return FirstOrderStep(t, kT, kStep); });
  EXPECT_NEAR(ComputeStepMetrics(time, q, 0.0, 1.0, kStep, 0.05).settling_time_s,
              kT * std::log(20.0), 1e-6);
}

TEST(StepMetricsTest, UnderdampedSecondOrderMatchesClosedForm) {
  constexpr double kZeta = 0.3, kWn = 10.0;
  auto y = [](double t) { return SecondOrderStep(t, kZeta, kWn); };
  const std::vector<double> time = UniformTime(0.0, 3.0, 1e-4);
  const StepMetrics m = ComputeStepMetrics(time, Sample(time, y), 0.0, 1.0, 0.0);

  const double root = std::sqrt(1.0 - kZeta * kZeta);
  EXPECT_NEAR(m.overshoot_percent, 100.0 * std::exp(-kZeta * kPi / root), 1e-4);

  // y rises monotonically up to the peak time pi / w_d.
  const double t_peak = kPi / (kWn * root);
  const double t10 = Bisect([&](double t) { return y(t) - 0.1; }, 0.0, t_peak);
  const double t90 = Bisect([&](double t) { return y(t) - 0.9; }, 0.0, t_peak);
  EXPECT_NEAR(m.rise_time_s, t90 - t10, 1e-6);

  // Settling: the last time |y - 1| = 0.02; the envelope e^{-zeta w_n t} / sqrt(1 - zeta^2)
  // bounds it from above.
  const double envelope_bound = std::log(1.0 / (0.02 * root)) / (kZeta * kWn);
  auto excess = [&](double t) { return std::abs(y(t) - 1.0) - 0.02; };
  double b = envelope_bound;
  while (excess(b) <= 0.0) b -= 1e-5;  // backward scan to the last sample outside
  const double t_settle = Bisect(excess, b, b + 1e-5);
  EXPECT_LE(m.settling_time_s, envelope_bound);
  EXPECT_NEAR(m.settling_time_s, t_settle, 1e-6);
}

TEST(StepMetricsTest, InterpolatesLevelCrossingsOnACoarseGrid) {
  // y = min(t, 1) sampled every 0.25 s: 10 % at 0.1, 90 % at 0.9, inside 2 % from 0.98.
  const std::vector<double> time = UniformTime(0.0, 2.0, 0.25);
  const std::vector<double> q = Sample(time, [](double t) { return std::min(t, 1.0); });
  const StepMetrics m = ComputeStepMetrics(time, q, 0.0, 1.0, 0.0);
  EXPECT_NEAR(m.rise_time_s, 0.8, 1e-12);
  EXPECT_NEAR(m.settling_time_s, 0.98, 1e-12);
  EXPECT_DOUBLE_EQ(m.overshoot_percent, 0.0);
}

TEST(StepMetricsTest, SamplesBeforeStepTimeAreIgnored) {
  // Before the step, q sits far beyond `final` (a would-be 500 % overshoot and an early
  // "crossing" of both levels); after it, the first-order lag.
  constexpr double kT = 0.2, kStep = 0.5;
  const std::vector<double> time = UniformTime(0.0, 3.0, 1e-4);
  const std::vector<double> q = Sample(time, [](double t) {
    return t < kStep ? 6.0 : FirstOrderStep(t, kT, kStep);
  });
  const StepMetrics m = ComputeStepMetrics(time, q, 0.0, 1.0, kStep);
  EXPECT_NEAR(m.rise_time_s, kT * std::log(9.0), 1e-6);
  EXPECT_NEAR(m.settling_time_s, kT * std::log(50.0), 1e-6);
  EXPECT_DOUBLE_EQ(m.overshoot_percent, 0.0);
}

TEST(StepMetricsTest, RiseTimeIsNaNWhenNinetyPercentIsNeverReached) {
  const std::vector<double> time = UniformTime(0.0, 3.0, 1e-3);
  const std::vector<double> q =
      Sample(time, [](double t) { return 0.8 * (1.0 - std::exp(-5.0 * t)); });
  const StepMetrics m = ComputeStepMetrics(time, q, 0.0, 1.0, 0.0);
  EXPECT_TRUE(std::isnan(m.rise_time_s));
  EXPECT_TRUE(std::isnan(m.settling_time_s));  // never within 2 % of final
  EXPECT_DOUBLE_EQ(m.overshoot_percent, 0.0);
}

TEST(StepMetricsTest, SettlingTimeIsNaNWhenStillOscillatingAtTheEnd) {
  // y = 1 - cos(w t): rises (rise time = (acos(0.1) - acos(0.9)) / w), overshoots by 100 %
  // and never settles.
  constexpr double kW = 2.0 * kPi;
  const std::vector<double> time = UniformTime(0.0, 3.0, 1e-4);
  const std::vector<double> q = Sample(time, [](double t) { return 1.0 - std::cos(kW * t); });
  const StepMetrics m = ComputeStepMetrics(time, q, 0.0, 1.0, 0.0);
  EXPECT_NEAR(m.rise_time_s, (std::acos(0.1) - std::acos(0.9)) / kW, 1e-6);
  EXPECT_TRUE(std::isnan(m.settling_time_s));
  EXPECT_NEAR(m.overshoot_percent, 100.0, 1e-6);
}

TEST(StepMetricsTest, ResponseAlreadyAtFinalHasZeroTimes) {
  const std::vector<double> time = UniformTime(0.0, 1.0, 0.1);
  const std::vector<double> q(time.size(), 1.0);
  const StepMetrics m = ComputeStepMetrics(time, q, 0.0, 1.0, 0.3);
  EXPECT_DOUBLE_EQ(m.rise_time_s, 0.0);
  EXPECT_DOUBLE_EQ(m.settling_time_s, 0.0);
  EXPECT_DOUBLE_EQ(m.overshoot_percent, 0.0);
}

TEST(StepMetricsTest, DegenerateInputsGiveNaNTimesAndNoOvershoot) {
  const std::vector<double> time = UniformTime(0.0, 1.0, 0.1);
  const std::vector<double> q(time.size(), 1.0);
  for (const StepMetrics& m : {ComputeStepMetrics(time, q, 1.0, 1.0, 0.0),  // zero step
                               ComputeStepMetrics(time, q, 0.0, 1.0, 5.0),  // step after end
                               ComputeStepMetrics({}, {}, 0.0, 1.0, 0.0)}) {
    EXPECT_TRUE(std::isnan(m.rise_time_s));
    EXPECT_TRUE(std::isnan(m.settling_time_s));
    EXPECT_DOUBLE_EQ(m.overshoot_percent, 0.0);
  }
}

}  // namespace
}  // namespace ninatune::metrics

namespace ninatune::metrics {
namespace {

// e(t) = 0.5 exp(-(t - 1) / 0.1) after a disturbance edge at t = 1 s on a 1 ms grid: it stays
// within 0.01 from t = 1 + 0.1 ln 50 = 1.391 s on, so the recovery time is the last sample
// outside, 0.391 s (to the grid).
TEST(RecoveryTimeTest, ExponentialDecayRecoversWhenItEntersTheBand) {
  std::vector<double> t, e;
  for (int k = 0; k <= 3000; ++k) {
    t.push_back(k * 1e-3);
    e.push_back(t.back() < 1.0 ? 0.0 : 0.5 * std::exp(-(t.back() - 1.0) / 0.1));
  }
  const double recovery = RecoveryTime(t, e, 1.0, 3.0, 0.01);
  EXPECT_NEAR(recovery, 0.1 * std::log(50.0), 1e-3);
  EXPECT_LE(recovery, 0.1 * std::log(50.0));
  // Inside the band throughout: 0; never back inside before `until`: NaN; no samples: NaN.
  EXPECT_EQ(RecoveryTime(t, e, 2.0, 3.0, 0.01), 0.0);
  EXPECT_TRUE(std::isnan(RecoveryTime(t, e, 1.0, 1.2 + 5e-10, 0.01)));  // outside at t = 1.2
  EXPECT_NEAR(RecoveryTime(t, e, 1.0, 1.2, 0.01), 0.199, 1e-12);        // the window ends first
  EXPECT_TRUE(std::isnan(RecoveryTime(t, e, 5.0, 6.0, 0.01)));
}

TEST(HoldingErrorTest, IsTheLargestAbsoluteErrorInTheWindow) {
  const std::vector<double> t = {0.0, 0.5, 1.0, 1.5, 2.0};
  const std::vector<double> e = {9.0, -0.3, 0.2, -0.7, 9.0};
  EXPECT_EQ(HoldingError(t, e, 0.5, 2.0), 0.7);  // [0.5, 2.0): the end is left out
  EXPECT_EQ(HoldingError(t, e, 0.5, 1.5), 0.3);
  EXPECT_EQ(HoldingError(t, e, 3.0, 4.0), 0.0);
}

// A step run with a disturbance on [2, 3) s and another from 3 s on: the edges 2 and 3 (3 once),
// the holding error over [1, 2) s, the recovery after each edge until the next one or the end.
TEST(DisturbanceStepResponseTest, EdgesHoldingWindowAndRecoveriesOfAStepRun) {
  simulation::Scenario scenario;
  scenario.duration = 5.0;
  scenario.reference = {{controllers::StepReference{0.0, 1.0, 0.5}, 0.0},
                        {controllers::RampSwingReference{}, 0.0}};
  scenario.disturbances = {{0, 1.0, 3.0}, {0, 2.0, 2.0, 3.0}, {1, -1.0, 3.0}};
  EXPECT_EQ(DisturbanceEdges(scenario), (std::vector<double>{2.0, 3.0}));

  simulation::Trace trace;
  trace.time = UniformTime(0.0, 5.0, 0.01);
  simulation::SubsystemTrace load;
  load.name = "load_1";
  load.q = Sample(trace.time, [](double t) { return t < 0.5 ? 0.0 : 1.0 - std::exp(-(t - 0.5) / 0.1); });
  load.e = Sample(trace.time, [](double t) {
    if (t < 1.0) return 0.5;                        // before the window: left out
    if (t < 2.0) return t > 1.195 && t < 1.205 ? -0.004 : 0.001;  // holding: 0.004 at 1.2 s
    if (t < 2.395) return 0.05;                     // outside 0.01 until 2.39 s
    if (t < 3.0) return 0.001;
    if (t < 3.995) return -0.05;                    // outside until 3.99 s
    return 0.001;
  });
  trace.subsystems = {load};
  const std::optional<DisturbanceStepResponse> r =
      ComputeDisturbanceStepResponse(trace, scenario, 0, 0.01);
  ASSERT_TRUE(r.has_value());
  const StepMetrics direct = ComputeStepMetrics(trace.time, load.q, 0.0, 1.0, 0.5);
  EXPECT_EQ(r->step.rise_time_s, direct.rise_time_s);
  EXPECT_NEAR(r->step.rise_time_s, 0.1 * std::log(9.0), 2e-3);
  EXPECT_EQ(r->step.settling_time_s, direct.settling_time_s);
  EXPECT_EQ(r->step.overshoot_percent, direct.overshoot_percent);
  EXPECT_EQ(r->holding_error, 0.004);
  ASSERT_EQ(r->recovery_times.size(), 2u);
  EXPECT_NEAR(r->recovery_times[0], 0.39, 1e-12);
  EXPECT_NEAR(r->recovery_times[1], 0.99, 1e-12);

  // Still outside at the last sample: never recovered from the last edge.
  simulation::Trace stuck = trace;
  stuck.subsystems[0].e.back() = 0.05;
  EXPECT_TRUE(std::isnan(ComputeDisturbanceStepResponse(stuck, scenario, 0, 0.01)->recovery_times[1]));

  // Without disturbances: no edges, the holding window is the last second of the run.
  simulation::Scenario calm = scenario;
  calm.disturbances.clear();
  EXPECT_TRUE(DisturbanceEdges(calm).empty());
  stuck.subsystems[0].e[450] = -0.007;  // t = 4.5 s
  const std::optional<DisturbanceStepResponse> c = ComputeDisturbanceStepResponse(stuck, calm, 0, 0.01);
  ASSERT_TRUE(c.has_value());
  EXPECT_TRUE(c->recovery_times.empty());
  EXPECT_EQ(c->holding_error, 0.007);  // [4, 5): the sample at 5 s is left out

  // Not a step (joint 2 has its load trace, so only its reference can refuse it), no such
  // joint, no load trace, an empty trace: nothing.
  simulation::Trace two_joints = trace;
  two_joints.subsystems.push_back(load);
  two_joints.subsystems.back().name = "load_2";
  ASSERT_TRUE(ComputeDisturbanceStepResponse(two_joints, scenario, 0, 0.01).has_value());
  EXPECT_FALSE(ComputeDisturbanceStepResponse(two_joints, scenario, 1, 0.01).has_value());
  EXPECT_FALSE(ComputeDisturbanceStepResponse(trace, scenario, 2, 0.01).has_value());
  simulation::Trace empty = trace;
  empty.time.clear();
  empty.subsystems[0].q.clear();
  empty.subsystems[0].e.clear();
  EXPECT_FALSE(ComputeDisturbanceStepResponse(empty, scenario, 0, 0.01).has_value());
  simulation::Trace motor_only = trace;
  motor_only.subsystems[0].name = "motor_1";
  EXPECT_FALSE(ComputeDisturbanceStepResponse(motor_only, scenario, 0, 0.01).has_value());
}

}  // namespace
}  // namespace ninatune::metrics
