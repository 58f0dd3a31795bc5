// A tuning candidate whose motor loop is stiff and slaved to the load side through a high
// gain: point 1 of the Latin hypercube of `tune --problem configs/tune/two_link.yaml --seed 5`
// (load theta_s 0.996, K 4.67, A 2.20, B 5681, Lambda 3.72; motor theta_s 0.0809, K 20.3,
// A 1.46, B 5142, Lambda 2.73). Its adapted motor loop has eigenvalues near -1.9e6 1/s; with
// CVODE's default step growth (10x a step) the run sat at BDF order 1 with every other step
// failing the error test (1.14e6 steps, 5.7e5 of them failed, for the 10 s run). These tests
// count the integrator's work (a count, not a time) and check the answer against a run at
// 1000x tighter tolerances.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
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

controllers::ControllerConfig StiffCandidate() {
  controllers::ControllerConfig c =
      io::LoadGainsFile(Config("gains/two_link_table2.yaml")).controller;
  for (auto& s : c.load) {
    s.gains.theta_s = 0.9956713215555046;
    s.gains.K = 4.671126001464984;
    s.gains.A = 2.198356688777309;
    s.gains.B = 5680.809417432641;
    s.gains.Lambda = 3.7249566419408633;
  }
  for (auto& s : c.motor) {
    s.gains.theta_s = 0.0809023451076356;
    s.gains.K = 20.294807827972758;
    s.gains.A = 1.457602484487851;
    s.gains.B = 5142.409587961897;
    s.gains.Lambda = 2.7313916468884507;
  }
  return c;
}

struct Runs {
  SimulationResult standard, tight;
};

const Runs& Simulated() {
  static const Runs runs = [] {
    const std::string plant_path = Config("plants/two_link_table1.yaml");
    const models::FlexiblePlant plant =
        io::FlexiblePlantOrThrow(io::LoadPlantFile(plant_path), plant_path);
    Scenario scenario = io::LoadScenarioFile(Config("scenarios/section6_sinusoid.yaml"));
    scenario.duration = 6.0;  // as in configs/tune/two_link.yaml
    const controllers::ControllerConfig controller = StiffCandidate();
    SimulationOptions standard;
    SimulationOptions tight;
    tight.integrator.relative_tolerance = 1e-9;
    tight.integrator.absolute_tolerance = 1e-11;
    return Runs{Simulate(plant, controller, scenario, standard),
                Simulate(plant, controller, scenario, tight)};
  }();
  return runs;
}

TEST(StiffCandidateTest, DefaultSettingsDoNotTrapCvodeAtOrderOne) {
  const SimulationResult& r = Simulated().standard;
  ASSERT_EQ(r.status, SimulationStatus::kOk) << r.message;
  // The Table 2 run takes about 3k steps for 6 s; this one took ~48k with the step growth
  // capped at 1.5x and ~690k with CVODE's default 10x.
  EXPECT_LT(r.counters.steps, 100'000);
  EXPECT_LT(r.counters.error_test_failures, r.counters.steps / 4);
}

TEST(StiffCandidateTest, LoadAndMotorAnglesAgreeWithATightToleranceRun) {
  const Runs& runs = Simulated();
  ASSERT_EQ(runs.standard.status, SimulationStatus::kOk);
  ASSERT_EQ(runs.tight.status, SimulationStatus::kOk);
  ASSERT_EQ(runs.standard.trace.time.size(), runs.tight.trace.time.size());
  for (std::size_t s = 0; s < runs.standard.trace.subsystems.size(); ++s) {
    const SubsystemTrace& a = runs.standard.trace.subsystems[s];
    const SubsystemTrace& b = runs.tight.trace.subsystems[s];
    double worst = 0.0;
    for (std::size_t i = 0; i < a.q.size(); ++i) worst = std::max(worst, std::abs(a.q[i] - b.q[i]));
    // rtol 1e-6 on angles below 1.5 rad (both runs at their own tolerance).
    EXPECT_LT(worst, 2e-5) << a.name;
  }
}

}  // namespace
}  // namespace ninatune::simulation
