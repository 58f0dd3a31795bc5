// Tests of the simulator (simulator.h, DESIGN.md section 4) on the shipped Section 6 configs
// (Table 1 arm, Table 2 gains, the sinusoid and the step/impulse scenarios): the continuous
// run, the sampled run that must diverge at 1 ms, RK4 against CVODE, the typed endings
// (diverged, budget_exceeded, non_finite; never a crash), seeded measurement noise, and
// the disturbance pulse.
#include "src/simulation/simulator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "src/core/input_error.h"
#include "src/io/gains_file.h"
#include "src/io/plant_file.h"
#include "src/io/scenario_file.h"

#ifndef NINATUNE_SOURCE_DIR
#error "NINATUNE_SOURCE_DIR (the repository root, a string literal) must be defined"
#endif

namespace ninatune::simulation {
namespace {

constexpr double kRadToDeg = 180.0 / 3.141592653589793;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Must equal kSection6Rk4Step in tests/bench/section6_bench.cc (the benchmark's RK4 step).
constexpr double kSection6Rk4Step = 4e-6;

std::string Config(const std::string& relative) {
  return std::string(NINATUNE_SOURCE_DIR) + "/configs/" + relative;
}

struct Section6 {
  models::FlexiblePlant plant;
  controllers::ControllerConfig controller;
  Scenario sinusoid;
  Scenario step_impulse;
};

const Section6& Load() {
  static const Section6 loaded = [] {
    const std::string plant_path = Config("plants/two_link_table1.yaml");
    return Section6{io::FlexiblePlantOrThrow(io::LoadPlantFile(plant_path), plant_path),
                    io::LoadGainsFile(Config("gains/two_link_table2.yaml")).controller,
                    io::LoadScenarioFile(Config("scenarios/section6_sinusoid.yaml")),
                    io::LoadScenarioFile(Config("scenarios/section6_step_impulse.yaml"))};
  }();
  return loaded;
}

Scenario Shortened(const Scenario& scenario, double duration) {
  Scenario s = scenario;
  s.duration = duration;
  return s;
}

bool AllFinite(const Trace& trace) {
  for (const SubsystemTrace& s : trace.subsystems) {
    for (const std::vector<double>* v : {&s.ref, &s.q, &s.e, &s.xi, &s.tau, &s.F, &s.F_hat}) {
      for (double x : *v) {
        if (!std::isfinite(x)) return false;
      }
    }
  }
  return true;
}

TEST(SimulatorTest, Section6ContinuousRunCompletesOk) {
  const Section6& s = Load();
  ASSERT_EQ(s.sinusoid.duration, 10.0);
  const SimulationResult result = Simulate(s.plant, s.controller, s.sinusoid, SimulationOptions{});
  ASSERT_EQ(result.status, SimulationStatus::kOk) << result.message;
  EXPECT_TRUE(result.message.empty());
  EXPECT_EQ(result.end_time, 10.0);
  const Trace& trace = result.trace;
  ASSERT_EQ(trace.time.size(), 10001u);  // 0 to 10 s every 1 ms
  EXPECT_EQ(trace.time.back(), 10.0);
  ASSERT_EQ(trace.subsystems.size(), 4u);
  EXPECT_EQ(trace.subsystems[0].name, "load_1");
  EXPECT_EQ(trace.subsystems[1].name, "motor_1");
  EXPECT_EQ(trace.subsystems[2].name, "load_2");
  EXPECT_EQ(trace.subsystems[3].name, "motor_2");
  EXPECT_TRUE(AllFinite(trace));
  // The loop tracks: after t_M1 = 4 s every error stays well below 1 degree (the arm starts
  // 30-60 degrees away from the reference).
  const std::size_t k4 = 4000;
  for (const SubsystemTrace& sub : trace.subsystems) {
    double worst = 0.0;
    for (std::size_t k = k4; k < trace.time.size(); ++k) worst = std::max(worst, std::abs(sub.e[k]));
    EXPECT_LT(worst * kRadToDeg, 1.0) << sub.name;
  }
  EXPECT_GT(std::abs(trace.Find("load_2")->e[0]), 0.5);  // pi/6 (1 + cos 0) = 60 deg at t = 0
  // CVODE with the analytic Jacobian did the work.
  EXPECT_GT(result.counters.steps, 0);
  EXPECT_GT(result.counters.jacobian_evaluations, 0);
  EXPECT_GT(result.counters.rhs_evaluations, result.counters.steps);
}

TEST(SimulatorTest, Section6SampledAtOneMillisecondDivergesWithoutCrashing) {
  // Table 2's motor loop has K/J ~ 1.6e4 1/s: a 1 ms zero-order hold cannot stabilise it
  // (DESIGN.md section 3), so the run ends early as `diverged`, keeping its trace.
  const Section6& s = Load();
  SimulationOptions options;
  options.mode = ControlMode::kSampled;
  options.sample_time = 1e-3;
  const SimulationResult result = Simulate(s.plant, s.controller, Shortened(s.sinusoid, 1.0), options);
  EXPECT_EQ(result.status, SimulationStatus::kDiverged) << result.message;
  EXPECT_STREQ(StatusName(result.status), "diverged");
  EXPECT_FALSE(result.message.empty());
  EXPECT_LT(result.end_time, 1.0);
  ASSERT_FALSE(result.trace.time.empty());
  EXPECT_EQ(result.trace.time.front(), 0.0);
  EXPECT_EQ(result.trace.subsystems[0].q.size(), result.trace.time.size());
  EXPECT_TRUE(AllFinite(result.trace));
}

TEST(SimulatorTest, Section6SampledAtATenthOfAMillisecondTracks) {
  // The benchmark's sampled case: at T_c = 0.1 ms the same gains are stable.
  const Section6& s = Load();
  SimulationOptions options;
  options.mode = ControlMode::kSampled;
  options.sample_time = 1e-4;
  const SimulationResult result = Simulate(s.plant, s.controller, Shortened(s.sinusoid, 0.5), options);
  EXPECT_EQ(result.status, SimulationStatus::kOk) << result.message;
  EXPECT_NEAR(result.end_time, 0.5, 1e-12);
  EXPECT_EQ(result.trace.time.size(), 501u);  // output period 1 ms = every 10th sample
}

TEST(SimulatorTest, Rk4AgreesWithCvodeOnSection6) {
  // Over the first second (the transient from rest, the hardest part), RK4 at the
  // benchmark's step agrees with a tight CVODE run to 1e-4 degrees in every load and motor
  // angle at every output.
  const Section6& s = Load();
  const Scenario scenario = Shortened(s.sinusoid, 1.0);
  SimulationOptions cvode;
  cvode.integrator.relative_tolerance = 1e-8;
  cvode.integrator.absolute_tolerance = 1e-10;
  SimulationOptions rk4;
  rk4.integrator.kind = IntegratorKind::kRk4;
  rk4.integrator.rk4_step = kSection6Rk4Step;
  const SimulationResult a = Simulate(s.plant, s.controller, scenario, cvode);
  const SimulationResult b = Simulate(s.plant, s.controller, scenario, rk4);
  ASSERT_EQ(a.status, SimulationStatus::kOk) << a.message;
  ASSERT_EQ(b.status, SimulationStatus::kOk) << b.message;
  ASSERT_EQ(a.trace.time.size(), 1001u);
  ASSERT_EQ(b.trace.time.size(), a.trace.time.size());
  for (std::size_t i = 0; i < a.trace.subsystems.size(); ++i) {
    const SubsystemTrace& x = a.trace.subsystems[i];
    const SubsystemTrace& y = b.trace.subsystems[i];
    double worst = 0.0;
    for (std::size_t k = 0; k < a.trace.time.size(); ++k) {
      EXPECT_EQ(a.trace.time[k], b.trace.time[k]);
      worst = std::max(worst, std::abs(x.q[k] - y.q[k]) * kRadToDeg);
    }
    EXPECT_LT(worst, 1e-4) << x.name << ": RK4 at h = " << kSection6Rk4Step << " s";
  }
  // RK4 took exactly duration / h steps (outputs every 1 ms are multiples of 4 us).
  EXPECT_NEAR(static_cast<double>(b.counters.steps), 1.0 / kSection6Rk4Step, 2.0);
}

TEST(SimulatorTest, TinyWallClockBudgetGivesBudgetExceeded) {
  const Section6& s = Load();
  SimulationOptions options;
  options.wall_clock_budget = 1e-4;  // s; the 10 s run takes tens of milliseconds
  const SimulationResult result = Simulate(s.plant, s.controller, s.sinusoid, options);
  EXPECT_EQ(result.status, SimulationStatus::kBudgetExceeded) << result.message;
  EXPECT_STREQ(StatusName(result.status), "budget_exceeded");
  EXPECT_LT(result.end_time, s.sinusoid.duration);
  EXPECT_FALSE(result.message.empty());
}

models::FlexiblePlant WithNaNMass(const models::FlexiblePlant& plant) {
  const auto& arm = std::get<models::TwoLinkFlexibleArm<double>>(plant);
  models::TwoLinkParameters<double> p = arm.parameters();
  p.m_2 = kNaN;
  return models::TwoLinkFlexibleArm<double>(p, arm.link_inertia());
}

TEST(SimulatorTest, NaNPlantParameterGivesNonFinite) {
  const Section6& s = Load();
  const models::FlexiblePlant bad = WithNaNMass(s.plant);
  for (ControlMode mode : {ControlMode::kContinuous, ControlMode::kSampled}) {
    SimulationOptions options;
    options.mode = mode;
    options.sample_time = 1e-4;
    const SimulationResult result = Simulate(bad, s.controller, Shortened(s.sinusoid, 0.1), options);
    EXPECT_EQ(result.status, SimulationStatus::kNonFinite) << result.message;
    EXPECT_STREQ(StatusName(result.status), "non_finite");
    EXPECT_FALSE(result.message.empty());
    EXPECT_TRUE(AllFinite(result.trace));  // nothing non-finite is recorded
  }
}

TEST(SimulatorTest, NaNDisturbanceMidRunGivesNonFiniteAndKeepsTheTraceBeforeIt) {
  const Section6& s = Load();
  Scenario scenario = Shortened(s.sinusoid, 1.0);
  scenario.disturbances = {Disturbance{0, kNaN, 0.5, 0.7}};
  for (IntegratorKind kind : {IntegratorKind::kCvode, IntegratorKind::kRk4}) {
    SimulationOptions options;
    options.integrator.kind = kind;
    options.integrator.rk4_step = kSection6Rk4Step;
    const SimulationResult result = Simulate(s.plant, s.controller, scenario, options);
    EXPECT_EQ(result.status, SimulationStatus::kNonFinite) << result.message;
    EXPECT_NEAR(result.end_time, 0.5, 1.5e-3);
    EXPECT_GE(result.trace.time.size(), 499u);
    EXPECT_TRUE(AllFinite(result.trace));
  }
}

// Sampled mode at 0.1 ms with noisy measurements.
SimulationResult NoisyRun(std::uint64_t seed, bool noisy = true) {
  const Section6& s = Load();
  Scenario scenario = Shortened(s.sinusoid, 0.2);
  if (noisy) {
    scenario.noise.load_position_std = 1e-5;
    scenario.noise.motor_position_std = 1e-5;
    scenario.noise.load_velocity_std = 1e-3;
    scenario.noise.motor_velocity_std = 1e-3;
  }
  scenario.noise.seed = seed;
  SimulationOptions options;
  options.mode = ControlMode::kSampled;
  options.sample_time = 1e-4;
  return Simulate(s.plant, s.controller, scenario, options);
}

bool SameTrace(const Trace& a, const Trace& b) {
  if (a.time != b.time || a.subsystems.size() != b.subsystems.size()) return false;
  for (std::size_t i = 0; i < a.subsystems.size(); ++i) {
    const SubsystemTrace& x = a.subsystems[i];
    const SubsystemTrace& y = b.subsystems[i];
    if (x.q != y.q || x.e != y.e || x.xi != y.xi || x.tau != y.tau || x.F_hat != y.F_hat) return false;
  }
  return true;
}

TEST(SimulatorTest, SampledNoiseIsDeterministicForAFixedSeed) {
  const SimulationResult first = NoisyRun(7);
  const SimulationResult again = NoisyRun(7);
  const SimulationResult other = NoisyRun(8);
  const SimulationResult clean = NoisyRun(7, false);
  for (const SimulationResult* r : {&first, &again, &other, &clean}) {
    ASSERT_EQ(r->status, SimulationStatus::kOk) << r->message;
  }
  EXPECT_TRUE(SameTrace(first.trace, again.trace)) << "same seed, different trace";
  EXPECT_FALSE(SameTrace(first.trace, other.trace)) << "another seed gave the same trace";
  EXPECT_FALSE(SameTrace(first.trace, clean.trace)) << "the noise had no effect";
  // The noise perturbs, it does not dominate: the noisy and clean runs stay close.
  const std::vector<double>& q_noisy = first.trace.Find("load_1")->q;
  const std::vector<double>& q_clean = clean.trace.Find("load_1")->q;
  double worst = 0.0;
  for (std::size_t k = 0; k < q_clean.size(); ++k) worst = std::max(worst, std::abs(q_noisy[k] - q_clean[k]));
  EXPECT_LT(worst, 1e-2);
}

// The Section 6.3 pulse run (shortened to 4.5 s) with the pulse and with the same pulse at
// zero magnitude: the baseline keeps the pulse's breakpoints, so both runs stop and restart
// the solver at the same instants and differ only where the disturbance is evaluated.
struct PulsePair {
  SimulationResult with, without;
};

PulsePair RunPulsePair() {
  const Section6& s = Load();
  const Scenario with = Shortened(s.step_impulse, 4.5);
  Scenario without = with;
  for (Disturbance& d : without.disturbances) d.magnitude = 0.0;
  return {Simulate(s.plant, s.controller, with, SimulationOptions{}),
          Simulate(s.plant, s.controller, without, SimulationOptions{})};
}

double MaxAngleDifference(const Trace& a, const Trace& b, std::size_t k) {
  double d = 0.0;
  for (std::size_t i = 0; i < a.subsystems.size(); ++i) {
    d = std::max(d, std::abs(a.subsystems[i].q[k] - b.subsystems[i].q[k]));
  }
  return d;
}

TEST(SimulatorTest, DisturbancePulseChangesTheTraceOnlyAfterFourSeconds) {
  const Section6& s = Load();
  ASSERT_EQ(s.step_impulse.disturbances.size(), 2u);
  for (const Disturbance& d : s.step_impulse.disturbances) {
    EXPECT_EQ(d.start, 4.0);
    EXPECT_EQ(d.stop, 6.0);
    EXPECT_EQ(d.magnitude, 10.0);
  }
  const PulsePair runs = RunPulsePair();
  const Trace& a = runs.with.trace;
  const Trace& b = runs.without.trace;
  ASSERT_EQ(runs.with.status, SimulationStatus::kOk) << runs.with.message;
  ASSERT_EQ(runs.without.status, SimulationStatus::kOk) << runs.without.message;
  ASSERT_EQ(a.time, b.time);
  const std::size_t k4 = 4000;
  ASSERT_DOUBLE_EQ(a.time[k4], 4.0);
  // Up to 4 s the two runs agree to 1e-8 rad (not bit for bit: the solver's last step before
  // the breakpoint ends on it and sees the pulse; see
  // DISABLED_DisturbancePulseLeavesTheTraceBitIdenticalBeforeItStarts).
  for (std::size_t k = 0; k <= k4; ++k) {
    ASSERT_LT(MaxAngleDifference(a, b, k), 1e-8) << "t = " << a.time[k];
    const double expected = k < k4 ? 0.0 : 10.0;  // the pulse starts at 4 s (inclusive)
    EXPECT_EQ(a.disturbance[0][k], expected) << "t = " << a.time[k];
    EXPECT_EQ(a.disturbance[1][k], expected) << "t = " << a.time[k];
  }
  // After 4 s the pulse pushes the links: by 4.01 s the load angles differ visibly (0.6 mrad
  // on joint 1).
  for (const char* name : {"load_1", "load_2"}) {
    EXPECT_GT(std::abs(a.Find(name)->q[4010] - b.Find(name)->q[4010]), 1e-4) << name;
  }
  for (std::size_t k = k4; k < a.time.size(); ++k) {
    EXPECT_EQ(a.disturbance[0][k], 10.0);
    EXPECT_EQ(b.disturbance[0][k], 0.0);
  }
}

// CVODE's last step before a breakpoint ends on it (t_n + h rounds to t_stop); the
// simulator then reads inputs at the left limit, so nothing of the pulse leaks before 4 s.
TEST(SimulatorTest, DisturbancePulseLeavesTheTraceBitIdenticalBeforeItStarts) {
  const PulsePair runs = RunPulsePair();
  ASSERT_EQ(runs.with.trace.time, runs.without.trace.time);
  for (std::size_t k = 0; k <= 4000; ++k) {
    ASSERT_EQ(MaxAngleDifference(runs.with.trace, runs.without.trace, k), 0.0)
        << "t = " << runs.with.trace.time[k];
  }
}

TEST(SimulatorTest, WithoutTraceRecordingOnlyTheStatusIsKept) {
  const Section6& s = Load();
  SimulationOptions options;
  options.record_trace = false;
  const SimulationResult result = Simulate(s.plant, s.controller, Shortened(s.sinusoid, 0.5), options);
  EXPECT_EQ(result.status, SimulationStatus::kOk) << result.message;
  EXPECT_EQ(result.end_time, 0.5);
  EXPECT_TRUE(result.trace.time.empty());
  EXPECT_GT(result.counters.steps, 0);
}

TEST(SimulatorTest, BadOptionsAreInputErrors) {
  const Section6& s = Load();
  const Scenario scenario = Shortened(s.sinusoid, 0.01);
  SimulationOptions rk4;
  rk4.integrator.kind = IntegratorKind::kRk4;
  rk4.integrator.rk4_step = 0.0;
  EXPECT_THROW(Simulate(s.plant, s.controller, scenario, rk4), core::InputError);
  SimulationOptions sampled;
  sampled.mode = ControlMode::kSampled;
  sampled.sample_time = -1e-3;
  EXPECT_THROW(Simulate(s.plant, s.controller, scenario, sampled), core::InputError);
  SimulationOptions tolerance;
  tolerance.integrator.relative_tolerance = kNaN;
  EXPECT_THROW(Simulate(s.plant, s.controller, scenario, tolerance), core::InputError);
  EXPECT_THROW(Simulate(s.plant, s.controller, Shortened(s.sinusoid, 0.0), SimulationOptions{}),
               core::InputError);
}

}  // namespace
}  // namespace ninatune::simulation
