// The continuous mode's CVODE settings (IntegratorOptions::nonlinear_convergence_coefficient
// and motor_velocity_tolerance_scale, integrator.h): on the Section 6 run and on the two
// slowest candidates of `tune --problem configs/tune/two_link.yaml --max-evals 13 --seed 5`
// they cut the integrator's work (counts, not times), and the angles stay as accurate as
// with CVODE's default Newton coefficient and one scalar absolute tolerance, measured against
// runs at rtol 1e-10. And the step log (IntegratorOptions::record_steps) in both modes:
// one record per step, the same run as without it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <tuple>

#include "src/io/gains_file.h"
#include "src/io/plant_file.h"
#include "src/io/scenario_file.h"
#include "src/simulation/simulator.h"

namespace ninatune::simulation {
namespace {

std::string Config(const std::string& relative) {
  return std::string(NINATUNE_SOURCE_DIR) + "/configs/" + relative;
}

const models::FlexiblePlant& Arm() {
  static const models::FlexiblePlant plant = [] {
    const std::string path = Config("plants/two_link_table1.yaml");
    return io::FlexiblePlantOrThrow(io::LoadPlantFile(path), path);
  }();
  return plant;
}

const controllers::ControllerConfig& Table2() {
  static const controllers::ControllerConfig c =
      io::LoadGainsFile(Config("gains/two_link_table2.yaml")).controller;
  return c;
}

const Scenario& Sinusoid() {
  static const Scenario s = io::LoadScenarioFile(Config("scenarios/section6_sinusoid.yaml"));
  return s;
}

struct Gains {
  double theta_s, K, A, B, Lambda;
};

// The Table 2 file with every load and every motor subsystem set to the given gains.
controllers::ControllerConfig Candidate(const Gains& load, const Gains& motor) {
  controllers::ControllerConfig c = Table2();
  for (auto* side : {&c.load, &c.motor}) {
    const Gains& g = side == &c.load ? load : motor;
    for (auto& s : *side) {
      s.gains.theta_s = g.theta_s;
      s.gains.K = g.K;
      s.gains.A = g.A;
      s.gains.B = g.B;
      s.gains.Lambda = g.Lambda;
    }
  }
  return c;
}

// CVODE's default Newton coefficient and one scalar absolute tolerance (the settings before).
SimulationOptions ScalarToleranceOptions() {
  SimulationOptions o;
  o.integrator.nonlinear_convergence_coefficient = 0.1;
  o.integrator.motor_velocity_tolerance_scale = 1.0;
  return o;
}

// Largest |angle difference| over the trace, load and motor angles separately.
struct AngleErrors {
  double load = 0.0, motor = 0.0;
};

AngleErrors Difference(const Trace& a, const Trace& b) {
  AngleErrors e;
  for (std::size_t s = 0; s < a.subsystems.size(); ++s) {
    const SubsystemTrace& x = a.subsystems[s];
    const SubsystemTrace& y = b.subsystems[s];
    double& worst = x.motor_side ? e.motor : e.load;
    for (std::size_t k = 0; k < x.q.size(); ++k) worst = std::max(worst, std::abs(x.q[k] - y.q[k]));
  }
  return e;
}

TEST(ContinuousSettingsTest, Table2RunTakesFewerStepsAndFewerErrorTestFailures) {
  const SimulationResult now = Simulate(Arm(), Table2(), Sinusoid(), SimulationOptions{});
  const SimulationResult before = Simulate(Arm(), Table2(), Sinusoid(), ScalarToleranceOptions());
  ASSERT_EQ(now.status, SimulationStatus::kOk) << now.message;
  ASSERT_EQ(before.status, SimulationStatus::kOk) << before.message;
  // Measured: 2,963 steps and 173 failures, against 5,027 and 411 before.
  EXPECT_LT(now.counters.steps, 3500);
  EXPECT_LT(now.counters.error_test_failures, now.counters.steps / 14);
  EXPECT_LT(now.counters.steps, 0.7 * static_cast<double>(before.counters.steps));
  EXPECT_LT(now.counters.error_test_failures, before.counters.error_test_failures / 2);
}

TEST(ContinuousSettingsTest, RecordingTheStepsDoesNotChangeTheRun) {
  Scenario shorter = Sinusoid();
  shorter.duration = 2.0;
  SimulationOptions logged;
  logged.integrator.record_steps = true;
  const SimulationResult plain = Simulate(Arm(), Table2(), shorter, SimulationOptions{});
  const SimulationResult r = Simulate(Arm(), Table2(), shorter, logged);
  ASSERT_EQ(r.status, SimulationStatus::kOk) << r.message;
  EXPECT_TRUE(plain.step_log.empty());
  EXPECT_EQ(r.counters.steps, plain.counters.steps);
  EXPECT_EQ(r.counters.error_test_failures, plain.counters.error_test_failures);
  EXPECT_EQ(r.counters.rhs_evaluations, plain.counters.rhs_evaluations);
  ASSERT_EQ(r.trace.time.size(), plain.trace.time.size());
  for (std::size_t s = 0; s < r.trace.subsystems.size(); ++s) {
    EXPECT_EQ(r.trace.subsystems[s].q, plain.trace.subsystems[s].q) << r.trace.subsystems[s].name;
  }
  ASSERT_EQ(static_cast<long>(r.step_log.size()), r.counters.steps);
  long failures = 0;
  double t = 0.0;
  for (const StepRecord& step : r.step_log) {
    failures += step.error_test_failures;
    EXPECT_GT(step.t, t);
    EXPECT_NEAR(step.t - t, step.h, 1e-12 + 1e-9 * step.h);
    EXPECT_GE(step.order, 1);
    EXPECT_LE(step.order, 5);
    EXPECT_LT(step.dominant_state, 18);
    t = step.t;
  }
  EXPECT_EQ(failures, r.counters.error_test_failures);
  EXPECT_NEAR(t, 2.0, 1e-9);
}

TEST(ContinuousSettingsTest, SampledPlantOnCvodeRecordsItsStepsToo) {
  Scenario shorter = Sinusoid();
  shorter.duration = 0.05;
  SimulationOptions o;
  o.mode = ControlMode::kSampled;
  o.sample_time = 1e-4;
  o.integrator.sampled_plant = SampledPlantIntegrator::kCvode;
  const SimulationResult plain = Simulate(Arm(), Table2(), shorter, o);
  o.integrator.record_steps = true;
  const SimulationResult r = Simulate(Arm(), Table2(), shorter, o);
  ASSERT_EQ(r.status, SimulationStatus::kOk) << r.message;
  EXPECT_EQ(r.counters.steps, plain.counters.steps);
  EXPECT_EQ(r.counters.rhs_evaluations, plain.counters.rhs_evaluations);
  ASSERT_EQ(static_cast<long>(r.step_log.size()), r.counters.steps);
  long failures = 0;
  for (const StepRecord& step : r.step_log) {
    failures += step.error_test_failures;
    EXPECT_LT(step.dominant_state, 8);  // the plant alone
  }
  EXPECT_EQ(failures, r.counters.error_test_failures);
  EXPECT_NEAR(r.step_log.back().t, 0.05, 1e-9);
}

TEST(ContinuousSettingsTest, Table2AnglesAreAsAccurateAsWithTheScalarTolerance) {
  SimulationOptions tight;
  tight.integrator.relative_tolerance = 1e-10;
  tight.integrator.absolute_tolerance = 1e-12;
  const SimulationResult reference = Simulate(Arm(), Table2(), Sinusoid(), tight);
  const SimulationResult now = Simulate(Arm(), Table2(), Sinusoid(), SimulationOptions{});
  const SimulationResult before = Simulate(Arm(), Table2(), Sinusoid(), ScalarToleranceOptions());
  ASSERT_EQ(reference.status, SimulationStatus::kOk) << reference.message;
  const AngleErrors e_now = Difference(now.trace, reference.trace);
  const AngleErrors e_before = Difference(before.trace, reference.trace);
  // Measured: load 7.1e-7 rad (before 8.8e-7), motor 5.6e-6 rad (before 6.9e-6).
  EXPECT_LT(e_now.load, 1.5 * e_before.load);
  EXPECT_LT(e_now.motor, 1.5 * e_before.motor);
  EXPECT_LT(e_now.load, 2e-6);
  EXPECT_LT(e_now.motor, 1e-5);
}

// Latin-hypercube points 8 and 7 of the seed-5 run (the history's gains): adapted motor-loop eigenvalues down to -7e5 1/s. Before, point 8 took 282,571
// steps (42,820 failures) on the nominal 6 s sinusoid and point 7 142,845 steps on the +20 %
// stiffness one, 50x and 25x the Table 2 run.
TEST(ContinuousSettingsTest, StiffSeed5CandidatesNoLongerTakeHundredsOfThousandsOfSteps) {
  const controllers::ControllerConfig point8 =
      Candidate({1.5103882664384989, 1.9475848554679076, 0.34492888598237476, 2163.967993452916, 7.447237399257088},
                {0.03927151092646181, 27.70102587657359, 0.014445734864474287, 2148.671055316074, 7.0821800995519535});
  const controllers::ControllerConfig point7 =
      Candidate({0.7072854476508872, 6.429215700574637, 0.009933206102523972, 170.91381339489402, 8.765190668796892},
                {0.14160112674791353, 49.468378723862095, 0.7183855902130155, 791.0253277585052, 5.7842188859899695});
  Scenario nominal = Sinusoid();
  nominal.duration = 6.0;
  Scenario stiffer = nominal;
  stiffer.perturbation.stiffness_scale = 1.2;
  for (const auto& [controller, scenario, name] :
       {std::tuple{&point8, &nominal, "point 8, nominal"}, std::tuple{&point7, &stiffer, "point 7, stiffness +20 %"}}) {
    const SimulationResult r = Simulate(Arm(), *controller, *scenario, SimulationOptions{});
    ASSERT_EQ(r.status, SimulationStatus::kOk) << name << ": " << r.message;
    EXPECT_LT(r.counters.steps, 15'000) << name;
    EXPECT_LT(r.counters.error_test_failures, r.counters.steps / 8) << name;
  }
}

}  // namespace
}  // namespace ninatune::simulation
