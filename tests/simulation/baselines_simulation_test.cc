// The reconstructed baselines run in the closed loop in both modes, and FT-SMC's robust exact
// differentiator estimates the error rate.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "src/controllers/ftsmc_side.h"
#include "src/io/gains_file.h"
#include "src/io/plant_file.h"
#include "src/io/scenario_file.h"
#include "src/simulation/simulator.h"

namespace ninatune::simulation {
namespace {

std::string Source(const std::string& relative) { return std::string(NINATUNE_SOURCE_DIR) + "/" + relative; }

struct PlantAndScenario {
  models::FlexiblePlant plant;
  Scenario scenario;
};

PlantAndScenario Section6(double duration) {
  const io::PlantFile plant = io::LoadPlantFile(Source("configs/plants/two_link_table1.yaml"));
  PlantAndScenario s{io::FlexiblePlantOrThrow(plant, "two_link_table1.yaml"),
          io::LoadScenarioFile(Source("configs/scenarios/section6_sinusoid.yaml"))};
  s.scenario.duration = duration;
  s.scenario.steady_state_start = duration / 2;
  s.scenario.estimation_steady_start = duration / 2;
  return s;
}

class BaselineClosedLoopTest : public ::testing::TestWithParam<std::string> {};

TEST_P(BaselineClosedLoopTest, RunsContinuousAndSampledAndTracks) {
  const PlantAndScenario s = Section6(2.0);
  controllers::ControllerConfig c = io::LoadGainsFile(Source("configs/gains/" + GetParam())).controller;
  c.ftsmc_load_options.boundary_layer = 1e-3;  // so that CVODE can take the continuous run
  c.ftsmc_motor_options.boundary_layer = 1e-3;
  SimulationOptions continuous;
  const SimulationResult a = Simulate(s.plant, c, s.scenario, continuous);
  ASSERT_EQ(a.status, SimulationStatus::kOk) << a.message;
  SimulationOptions sampled;
  sampled.mode = ControlMode::kSampled;
  sampled.sample_time = 2e-5;
  Scenario short_scenario = s.scenario;
  short_scenario.duration = 0.3;
  short_scenario.steady_state_start = short_scenario.estimation_steady_start = 0.15;
  const SimulationResult b = Simulate(s.plant, c, short_scenario, sampled);
  ASSERT_EQ(b.status, SimulationStatus::kOk) << b.message;
  // The initial 30 deg error of joint 1 is down to a third within 2 s, the estimate has
  // moved, and a 20 us digital controller follows the continuous one to a fraction of a
  // degree over its 0.3 s.
  const SubsystemTrace* load1 = a.trace.Find("load_1");
  ASSERT_NE(load1, nullptr);
  EXPECT_LT(std::abs(load1->e.back()), std::abs(load1->e.front()) / 3.0);
  bool estimate_moved = false;
  for (double f : load1->F_hat) estimate_moved = estimate_moved || f != 0.0;
  EXPECT_TRUE(estimate_moved);
  const std::size_t k = b.trace.time.size() - 1;
  ASSERT_DOUBLE_EQ(a.trace.time[k], b.trace.time[k]);
  for (const char* name : {"load_1", "load_2"}) {
    EXPECT_NEAR(a.trace.Find(name)->q[k], b.trace.Find(name)->q[k], 0.5 / 57.3) << name;
  }
}

INSTANTIATE_TEST_SUITE_P(Baselines, BaselineClosedLoopTest,
                         ::testing::Values("two_link_ftsmc.yaml", "two_link_rbfn.yaml"),
                         [](const ::testing::TestParamInfo<std::string>& p) {
                           return p.param.substr(9, p.param.size() - 14);
                         });

TEST(FtSmcDifferentiatorTest, RobustExactDifferentiatorTracksTheErrorRate) {
  // Integrate the RED alone (forward Euler, 1 us) on e(t) = 0.1 sin(2 t): z1 -> e_dot.
  controllers::FtSmcGains<double> g;
  controllers::FtSmcOptions options;
  options.boundary_layer = 0.0;
  options.differentiator_lipschitz = 10.0;  // > max |e_ddot| = 0.4
  const controllers::FtSmcSide side({g}, options, false, {0.0}, true);
  ASSERT_EQ(side.num_states(), 3);
  controllers::SideSignals<double> in;
  in.ref.setZero(1);
  in.ref_dot.setZero(1);
  in.ref_ddot.setZero(1);
  in.position.setZero(1);
  in.velocity.setZero(1);
  double state[3];
  side.InitialState(in, state);
  double state_dot[3];
  controllers::SideResult<double> out;
  const double h = 1e-6;
  double worst_late = 0.0;
  for (int k = 0; k < 2'000'000; ++k) {
    const double t = k * h;
    in.ref[0] = 0.1 * std::sin(2.0 * t);  // e = r - q with q = 0
    side.Evaluate(in, state, &out, state_dot);
    if (t > 1.0) worst_late = std::max(worst_late, std::abs(state[2] - 0.2 * std::cos(2.0 * t)));
    for (int i = 0; i < 3; ++i) state[i] += h * state_dot[i];
  }
  EXPECT_LT(worst_late, 0.01);  // rad/s, against an amplitude of 0.2
}

}  // namespace
}  // namespace ninatune::simulation
