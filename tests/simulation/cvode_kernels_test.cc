// IntegratorOptions::cvode_kernels: the adapter's compiled copies of CVODE's serial vector,
// dense-matrix and dense-LU operations must give the same bits as the library's own, on every
// path that uses them: the continuous loop with difference-quotient and with exact Jacobians,
// a stiff tuning candidate (many error-test failures and Jacobian updates), a run with
// restarts at breakpoints and the sampled plant on CVODE.
#include <gtest/gtest.h>

#include <string>

#include "src/io/gains_file.h"
#include "src/io/plant_file.h"
#include "src/io/scenario_file.h"
#include "src/simulation/simulator.h"

namespace ninatune::simulation {
namespace {

std::string Config(const std::string& relative) {
  return std::string(NINATUNE_SOURCE_DIR) + "/configs/" + relative;
}

models::FlexiblePlant Plant(const std::string& relative) {
  const std::string path = Config(relative);
  return io::FlexiblePlantOrThrow(io::LoadPlantFile(path), path);
}

// Runs with both kernel sets and expects identical counters and identical trace bits.
void ExpectSameBits(const models::FlexiblePlant& plant, const controllers::ControllerConfig& controller,
                    const Scenario& scenario, SimulationOptions options, const std::string& name) {
  options.integrator.cvode_kernels = CvodeKernels::kLibrary;
  const SimulationResult library = Simulate(plant, controller, scenario, options);
  options.integrator.cvode_kernels = CvodeKernels::kCompiled;
  const SimulationResult compiled = Simulate(plant, controller, scenario, options);
  ASSERT_EQ(library.status, SimulationStatus::kOk) << name << ": " << library.message;
  ASSERT_EQ(compiled.status, SimulationStatus::kOk) << name << ": " << compiled.message;
  ASSERT_GT(library.counters.steps, 0) << name;
  EXPECT_EQ(compiled.counters.steps, library.counters.steps) << name;
  EXPECT_EQ(compiled.counters.error_test_failures, library.counters.error_test_failures) << name;
  EXPECT_EQ(compiled.counters.rhs_evaluations, library.counters.rhs_evaluations) << name;
  EXPECT_EQ(compiled.counters.jacobian_evaluations, library.counters.jacobian_evaluations) << name;
  EXPECT_EQ(compiled.counters.linear_setups, library.counters.linear_setups) << name;
  ASSERT_EQ(compiled.trace.time, library.trace.time) << name;
  for (std::size_t s = 0; s < library.trace.subsystems.size(); ++s) {
    const SubsystemTrace& a = library.trace.subsystems[s];
    const SubsystemTrace& b = compiled.trace.subsystems[s];
    // operator== on vector<double> compares exactly.
    EXPECT_EQ(b.q, a.q) << name << " " << a.name;
    EXPECT_EQ(b.q_dot, a.q_dot) << name << " " << a.name;
    EXPECT_EQ(b.tau, a.tau) << name << " " << a.name;
    EXPECT_EQ(b.W_hat, a.W_hat) << name << " " << a.name;
    EXPECT_EQ(b.F, a.F) << name << " " << a.name;
  }
}

TEST(CvodeKernelsTest, CompiledKernelsGiveTheSameBitsOnTheSection6Run) {
  const models::FlexiblePlant arm = Plant("plants/two_link_table1.yaml");
  const controllers::ControllerConfig table2 = io::LoadGainsFile(Config("gains/two_link_table2.yaml")).controller;
  Scenario scenario = io::LoadScenarioFile(Config("scenarios/section6_sinusoid.yaml"));
  scenario.duration = 3.0;
  ExpectSameBits(arm, table2, scenario, SimulationOptions{}, "difference-quotient Jacobian");
  SimulationOptions exact;
  exact.integrator.analytic_jacobian = true;
  ExpectSameBits(arm, table2, scenario, exact, "exact Jacobian");
  SimulationOptions sampled;
  sampled.mode = ControlMode::kSampled;
  sampled.sample_time = 1e-4;
  sampled.integrator.sampled_plant = SampledPlantIntegrator::kCvode;
  scenario.duration = 0.2;
  ExpectSameBits(arm, table2, scenario, sampled, "sampled plant on CVODE");
}

// Latin-hypercube point 8 of the seed-5 two-link tuning: motor-loop eigenvalues near -7e5 1/s,
// thousands of error-test failures and Jacobian updates in 1 s.
TEST(CvodeKernelsTest, CompiledKernelsGiveTheSameBitsOnAStiffCandidate) {
  const models::FlexiblePlant arm = Plant("plants/two_link_table1.yaml");
  controllers::ControllerConfig c = io::LoadGainsFile(Config("gains/two_link_table2.yaml")).controller;
  for (auto& s : c.load) {
    s.gains.theta_s = 1.5103882664384989;
    s.gains.K = 1.9475848554679076;
    s.gains.A = 0.34492888598237476;
    s.gains.B = 2163.967993452916;
    s.gains.Lambda = 7.447237399257088;
  }
  for (auto& s : c.motor) {
    s.gains.theta_s = 0.03927151092646181;
    s.gains.K = 27.70102587657359;
    s.gains.A = 0.014445734864474287;
    s.gains.B = 2148.671055316074;
    s.gains.Lambda = 7.0821800995519535;
  }
  Scenario scenario = io::LoadScenarioFile(Config("scenarios/section6_sinusoid.yaml"));
  scenario.duration = 1.0;
  ExpectSameBits(arm, c, scenario, SimulationOptions{}, "seed-5 point 8");
}

// The rig's ramp-and-swing: torque limits (saturation, conditional integration) and
// reference breakpoints, where the solver restarts.
TEST(CvodeKernelsTest, CompiledKernelsGiveTheSameBitsAcrossRestarts) {
  const models::FlexiblePlant rig = Plant("plants/rig_2kg.yaml");
  const controllers::ControllerConfig tuned = io::LoadGainsFile(Config("gains/rig_tuned.yaml")).controller;
  Scenario scenario = io::LoadScenarioFile(Config("scenarios/section7_ramp_swing.yaml"));
  scenario.duration = 6.0;
  ExpectSameBits(rig, tuned, scenario, SimulationOptions{}, "rig ramp-and-swing");
}

}  // namespace
}  // namespace ninatune::simulation
