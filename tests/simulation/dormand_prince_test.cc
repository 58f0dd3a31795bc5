// Dormand-Prince 5(4) (dormand_prince_integrator.h) against the analytic two-mass spring of
// integrators_test.cc, its failure endings, and the sampled loop it runs: on the rig's
// 1 kHz ramp-and-swing it must give the converged CVODE trajectory to 1e-6 rad at a fraction
// of the work, and a plant too stiff for a period-long explicit step must stay with CVODE.
#include "src/simulation/dormand_prince_integrator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "src/io/gains_file.h"
#include "src/io/plant_file.h"
#include "src/io/scenario_file.h"
#include "src/models/flexible_joint_rig.h"
#include "src/simulation/open_loop_plant.h"
#include "src/simulation/simulator.h"
#include "tests/simulation/failing_system.h"
#include "tests/simulation/two_mass_spring.h"

namespace ninatune::simulation {
namespace {

constexpr double kDeflection = 0.01;  // rad, initial spring deflection (link side)
constexpr double kEta = 50.0;

using testing::TwoMassSpring;

// [q, qm, q_dot, qm_dot] of the undamped two-mass spring from q = 0, theta = d0, at rest.
std::vector<double> Exact(double t) {
  static const testing::TwoMassSolution solution(TwoMassSpring(), kDeflection);
  return solution.At(t, kDeflection, kEta);
}

IntegratorOptions Tolerances(double rtol, double atol) {
  IntegratorOptions o;
  o.relative_tolerance = rtol;
  o.absolute_tolerance = atol;
  return o;
}

// Largest error of q and of qm / eta relative to d0 at `outputs` output times over [0, 1 s].
double MaxRelativeError(Integrator& integrator, int outputs, bool restart_each_output = false) {
  std::vector<double> x(4);
  double worst = 0.0;
  for (int k = 1; k <= outputs; ++k) {
    const double t = static_cast<double>(k) / outputs;
    EXPECT_EQ(integrator.AdvanceTo(t, t, x.data()), IntegratorStatus::kOk) << integrator.last_message();
    const std::vector<double> e = Exact(t);
    worst = std::max(worst, std::abs(x[0] - e[0]) / kDeflection);
    worst = std::max(worst, std::abs(x[1] - e[1]) / (kEta * kDeflection));
    if (restart_each_output) integrator.Restart(t, x.data());
  }
  return worst;
}

TEST(DormandPrinceIntegratorTest, MatchesTheAnalyticTwoMassSpringAndTightensWithTheTolerance) {
  OpenLoopPlant plant(TwoMassSpring());
  const std::vector<double> x0 = Exact(0.0);
  DormandPrinceIntegrator loose(&plant, Tolerances(1e-6, 1e-8), 0.0, x0.data());
  DormandPrinceIntegrator tight(&plant, Tolerances(1e-10, 1e-12), 0.0, x0.data());
  const double loose_error = MaxRelativeError(loose, 100);
  const double tight_error = MaxRelativeError(tight, 100);
  EXPECT_LT(loose_error, 1e-4);
  EXPECT_LT(tight_error, 1e-8);
  EXPECT_LT(tight_error, 1e-2 * loose_error);
  EXPECT_GT(tight.counters().steps, loose.counters().steps);
  EXPECT_EQ(tight.counters().jacobian_evaluations, 0);
  EXPECT_TRUE(tight.last_message().empty());
}

TEST(DormandPrinceIntegratorTest, LandsExactlyOnEveryOutputTime) {
  OpenLoopPlant plant(TwoMassSpring());
  const std::vector<double> x0 = Exact(0.0);
  DormandPrinceIntegrator dp(&plant, Tolerances(1e-9, 1e-11), 0.0, x0.data());
  // Output times that no step grid would hit: the state at each is the exact one there.
  std::vector<double> x(4);
  for (double t : {1e-4, 0.0370001, 0.1, 0.3333333, 0.5}) {
    ASSERT_EQ(dp.AdvanceTo(t, t, x.data()), IntegratorStatus::kOk);
    EXPECT_NEAR(x[0], Exact(t)[0], 1e-8 * kDeflection) << "t = " << t;
  }
}

TEST(DormandPrinceIntegratorTest, RestartKeepsTheStepSize) {
  // Restarting at every 1 ms output (what the sampled loop does) costs no accuracy and no
  // extra steps beyond the one first stage per restart: one step per period, no rejections
  // after the first period.
  OpenLoopPlant plant(TwoMassSpring());
  const std::vector<double> x0 = Exact(0.0);
  DormandPrinceIntegrator dp(&plant, Tolerances(1e-6, 1e-8), 0.0, x0.data());
  EXPECT_LT(MaxRelativeError(dp, 1000, /*restart_each_output=*/true), 1e-5);
  const SolverCounters c = dp.counters();
  EXPECT_EQ(c.restarts, 1000);
  EXPECT_EQ(c.steps, 1000);
  EXPECT_LE(c.error_test_failures, 3);  // the first period's tries from a whole-period step
  EXPECT_LE(c.rhs_evaluations, 7 * (c.steps + c.error_test_failures));
}

TEST(DormandPrinceIntegratorTest, AProvidedDerivativeReplacesTheFirstStageBitForBit) {
  // The sampled loop hands the trace record's plant derivative to the integrator after each
  // restart: the run must be the same to the bit as one that evaluates it itself, at one
  // evaluation less a restart.
  OpenLoopPlant plant(TwoMassSpring());
  const std::vector<double> x0 = Exact(0.0);
  DormandPrinceIntegrator evaluating(&plant, Tolerances(1e-6, 1e-8), 0.0, x0.data());
  DormandPrinceIntegrator provided(&plant, Tolerances(1e-6, 1e-8), 0.0, x0.data());
  constexpr int kPeriods = 200;
  std::vector<double> x(4), y(4), y_dot(4);
  for (int k = 1; k <= kPeriods; ++k) {
    const double t = 1e-3 * k;
    ASSERT_EQ(evaluating.AdvanceTo(t, t, x.data()), IntegratorStatus::kOk);
    ASSERT_EQ(provided.AdvanceTo(t, t, y.data()), IntegratorStatus::kOk);
    for (int i = 0; i < 4; ++i) ASSERT_EQ(x[i], y[i]) << "t = " << t << ", state " << i;
    evaluating.Restart(t, x.data());
    provided.Restart(t, y.data());
    ASSERT_EQ(plant.Derivative(t, y.data(), y_dot.data()), 0);
    provided.ProvideDerivative(y_dot.data());
  }
  EXPECT_EQ(provided.counters().steps, evaluating.counters().steps);
  EXPECT_EQ(provided.counters().rhs_evaluations, evaluating.counters().rhs_evaluations - (kPeriods - 1));
}

TEST(DormandPrinceIntegratorTest, RightHandSideFailuresAndTheStepLimitAreReported) {
  using Failing = testing::FailingAfterTenthSecond;
  const double x0 = 1.0;
  double x = 0.0;
  Failing fatal(-1), recoverable(1);
  DormandPrinceIntegrator dp_fatal(&fatal, Tolerances(1e-6, 1e-8), 0.0, &x0);
  EXPECT_EQ(dp_fatal.AdvanceTo(1.0, 1.0, &x), IntegratorStatus::kRhsFatal);
  EXPECT_FALSE(dp_fatal.last_message().empty());
  DormandPrinceIntegrator dp_recoverable(&recoverable, Tolerances(1e-6, 1e-8), 0.0, &x0);
  EXPECT_EQ(dp_recoverable.AdvanceTo(1.0, 1.0, &x), IntegratorStatus::kRhsFailed);
  EXPECT_FALSE(dp_recoverable.last_message().empty());
  EXPECT_NEAR(x, std::exp(-0.1), 1e-3);  // the state where it stopped, just past t = 0.1

  OpenLoopPlant plant(TwoMassSpring());
  const std::vector<double> start = Exact(0.0);
  IntegratorOptions limited = Tolerances(1e-10, 1e-12);
  limited.max_steps = 20;
  DormandPrinceIntegrator dp_limited(&plant, limited, 0.0, start.data());
  std::vector<double> y(4);
  EXPECT_EQ(dp_limited.AdvanceTo(1.0, 1.0, y.data()), IntegratorStatus::kTooMuchWork);
  EXPECT_FALSE(dp_limited.last_message().empty());
}

std::string Source(const std::string& relative) {
  return std::string(NINATUNE_SOURCE_DIR) + "/" + relative;
}

struct SampledRig {
  models::FlexiblePlant plant;
  controllers::ControllerConfig controller;
  Scenario scenario;
};

SampledRig LoadRig() {
  const std::string plant = Source("configs/plants/rig_2kg.yaml");
  return {io::FlexiblePlantOrThrow(io::LoadPlantFile(plant), plant),
          io::LoadGainsFile(Source("configs/gains/rig_tuned.yaml")).controller,
          io::LoadScenarioFile(Source("configs/scenarios/section7_ramp_swing.yaml"))};
}

SimulationResult RunSampled(const SampledRig& rig, SampledPlantIntegrator method,
                            double rtol = 1e-6, double atol = 1e-8) {
  SimulationOptions options;
  options.mode = ControlMode::kSampled;
  options.sample_time = *rig.controller.sample_time;
  options.integrator.sampled_plant = method;
  options.integrator.relative_tolerance = rtol;
  options.integrator.absolute_tolerance = atol;
  return Simulate(rig.plant, rig.controller, rig.scenario, options);
}

// Largest |q| difference of the load (rad) and of the motor referred to the link side.
std::pair<double, double> LargestDifference(const SimulationResult& a, const SimulationResult& b) {
  double load = 0.0, motor = 0.0;
  for (std::size_t k = 0; k < a.trace.time.size(); ++k) {
    load = std::max(load, std::abs(a.trace.subsystems[0].q[k] - b.trace.subsystems[0].q[k]));
    motor = std::max(motor, std::abs(a.trace.subsystems[1].q[k] - b.trace.subsystems[1].q[k]) / kEta);
  }
  return {load, motor};
}

TEST(SampledPlantIntegratorTest, RigAtOneKilohertzAgreesWithConvergedCvodeToAMicroradian) {
  // The reference is CVODE at rtol 1e-10, atol 1e-12 (its result moves by 3e-9 rad from
  // 1e-10 to 1e-11). CVODE at the default 1e-6 / 1e-8 is itself 2.5e-4 rad (load) and
  // 1.6e-3 rad (motor, link side) away from it (7.3e-5 and 5.4e-4 before its Newton
  // coefficient went to 0.01), at the switch near 8.3 s where the motor torque saturates:
  // restarted every period at order 1, it spends its error budget in the first steps of
  // each period. Dormand-Prince at the same tolerances is within 2.0e-8 (load) and 1.0e-7
  // rad (motor). A third-order pair fails this test: Bogacki-Shampine 3(2) at the default
  // tolerances is 9.2e-6 / 4.6e-5 rad away (reports/simulation_benchmark).
  const SampledRig rig = LoadRig();
  const SimulationResult reference = RunSampled(rig, SampledPlantIntegrator::kCvode, 1e-10, 1e-12);
  const SimulationResult cvode = RunSampled(rig, SampledPlantIntegrator::kCvode);
  const SimulationResult automatic = RunSampled(rig, SampledPlantIntegrator::kAuto);
  for (const SimulationResult* r : {&reference, &cvode, &automatic}) {
    ASSERT_EQ(r->status, SimulationStatus::kOk) << r->message;
    ASSERT_EQ(r->trace.time.size(), reference.trace.time.size());
  }
  // The rig's plant (eigenvalues |lambda| <= 45 1/s) takes Dormand-Prince at 1 kHz: no
  // Jacobians, one step per period (20,000 periods), where CVODE took 87.6k steps.
  EXPECT_GT(cvode.counters.jacobian_evaluations, 1000);
  EXPECT_EQ(automatic.counters.jacobian_evaluations, 0);
  EXPECT_LT(automatic.counters.steps, 21000);
  EXPECT_LT(automatic.counters.rhs_evaluations, cvode.counters.rhs_evaluations / 2);
  const auto [load, motor] = LargestDifference(automatic, reference);
  const auto [cvode_load, cvode_motor] = LargestDifference(cvode, reference);
  std::printf("to converged CVODE: Dormand-Prince load %.3g rad, motor %.3g rad; "
              "CVODE at the default tolerances load %.3g rad, motor %.3g rad\n",
              load, motor, cvode_load, cvode_motor);
  EXPECT_LT(load, 1e-6);
  EXPECT_LT(motor, 1e-6);
}

TEST(SampledPlantIntegratorTest, AStiffPlantStaysWithCvode) {
  // k_s x 1e4: the motor-spring mode at |lambda| ~ 2.8e3 1/s puts |lambda| T_c near 3 at
  // 1 kHz, x 1e5 well beyond: CVODE integrates it (Jacobians counted).
  SampledRig rig = LoadRig();
  auto& model = std::get<models::FlexibleJointRig<double>>(rig.plant);
  models::RigParameters<double> p = model.parameters();
  p.k_s *= 1e5;
  rig.plant = models::FlexibleJointRig<double>(p, model.constants());
  rig.scenario.duration = 0.2;
  const SimulationResult r = RunSampled(rig, SampledPlantIntegrator::kAuto);
  EXPECT_GT(r.counters.jacobian_evaluations, 0) << StatusName(r.status);
}

}  // namespace
}  // namespace ninatune::simulation
