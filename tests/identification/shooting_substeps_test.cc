// RK4 sub-steps of the output error's step (identification/shooting_model.h StableSubsteps,
// spec shooting_substeps): 1 where one step is stable, enough where the Coulomb band's
// friction slope puts one step outside RK4's stability interval (the KUKA logs at 4 ms).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "identification/experiment_spec.h"
#include "identification/shooting_model.h"
#include "tests/io/io_test_util.h"

namespace ninatune::identification {
namespace {

// ParameterNames order: J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor,
// tau_sensor_offset, q_load_offset, tau_load_bias.
constexpr double kTruth[11] = {1.25, 0.08, 16.5, 850.0, 1.8, 5.2e-4, 3e-4, 0.012, 0.0, 0.0, 0.0};
// The axis 2 A plant of reports/kuka/ (gear ratio 267.43, v_c 0.005654, 4 ms samples).
constexpr double kKuka[11] = {24.1, 0.0, 1205.0, 3.37e5, 600.0, 0.0366, 0.027, 2.24, 0.0, 0.0, 0.0};
const ShootingConstants kTruthConstants{50.0, 0.05};
const ShootingConstants kKukaConstants{267.42857142857144, 0.005654};

TEST(ShootingSubstepsTest, OneStepWhereOneStepIsStableEnoughWhereItIsNot) {
  // The truth rig at 1 ms: h lambda = 1e-3 (3e-4 + 0.012 / 0.05 + 1.8 / 2500) / 5.2e-4 = 0.46.
  EXPECT_NEAR(1e-3 * RigShootingModel::StiffestSlope(kTruth, kTruthConstants),
              1e-3 * (3e-4 + 0.012 / 0.05 + 1.8 / 2500.0) / 5.2e-4, 1e-12);
  EXPECT_EQ(StableSubsteps<RigShootingModel>(kTruth, kTruthConstants, 1e-3), 1);
  // The KUKA plant at 4 ms: h lambda = 43.3, so ceil(43.3 / 2) = 22 sub-steps.
  const double eta = kKukaConstants.gear_ratio;
  const double h_lambda = 4e-3 * (0.027 + 2.24 / 0.005654 + 600.0 / (eta * eta)) / 0.0366;
  EXPECT_NEAR(4e-3 * RigShootingModel::StiffestSlope(kKuka, kKukaConstants), h_lambda, 1e-9);
  EXPECT_NEAR(h_lambda, 43.3, 0.05);
  EXPECT_EQ(StableSubsteps<RigShootingModel>(kKuka, kKukaConstants, 4e-3),
            static_cast<int>(std::ceil(h_lambda / 2.0)));
  // Just inside RK4's interval (2.785) one step stays; just outside, two.
  EXPECT_EQ(StableSubsteps<RigShootingModel>(kKuka, kKukaConstants, 4e-3 * 2.78 / h_lambda), 1);
  EXPECT_EQ(StableSubsteps<RigShootingModel>(kKuka, kKukaConstants, 4e-3 * 2.79 / h_lambda), 2);
  // The rigid axis: (F_v + F_c / v_c) / M.
  const double axis[4] = {2.0, 5.0, 0.3, 0.0};
  EXPECT_NEAR(RigidAxisShootingModel::StiffestSlope(axis, {1.0, 1e-3}), (5.0 + 0.3 / 1e-3) / 2.0,
              1e-12);
}

// The motor coasting inside the Coulomb band (0.001 rad/s, v_c 0.0057): one RK4 step of 4 ms
// throws its velocity out of the band, to more than 30x where it started (h lambda 43: the
// step amplifies by about 43^4 / 24 until tanh saturates), the sub-steps let it decay as
// friction does.
TEST(ShootingSubstepsTest, SubstepsKeepTheCoulombBandStable) {
  const auto plant = RigShootingModel::Rig(kKuka, kKukaConstants);
  const int n = StableSubsteps<RigShootingModel>(kKuka, kKukaConstants, 4e-3);
  auto largest_velocity = [&](int substeps) {
    double x[4] = {0.0, 0.0, 0.0, 1e-3};
    double largest = 0.0;
    for (int k = 0; k < 50; ++k) {
      Rk4Substeps<RigShootingModel>(plant, 0.0, 4e-3, substeps, x);
      largest = std::max(largest, std::isfinite(x[3]) ? std::abs(x[3]) : INFINITY);
    }
    return largest;
  };
  EXPECT_GT(largest_velocity(1), 30.0 * 1e-3);
  EXPECT_LE(largest_velocity(n), 1e-3);
  // One sub-step is exactly one RK4 step of h.
  double a[4] = {0.01, 2.0, 0.1, -0.5}, b[4] = {0.01, 2.0, 0.1, -0.5};
  Rk4Substeps<RigShootingModel>(plant, 3.0, 4e-3, 1, a);
  Rk4Step<RigShootingModel>(plant, 3.0, 4e-3, b);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(a[i], b[i]);
}

TEST(ShootingSubstepsTest, TheSpecKeyIsAutoOrACount) {
  auto parse = [](const std::string& value) {
    return ParseExperimentSpec("identification:\n  shooting_substeps: " + value + "\n", "s.yaml");
  };
  EXPECT_EQ(ParseExperimentSpec("identification:\n  max_jitter: 0.1\n", "s.yaml").shooting_substeps, 0);
  EXPECT_EQ(parse("auto").shooting_substeps, 0);
  EXPECT_EQ(parse("8").shooting_substeps, 8);
  for (const char* bad : {"0", "1001", "2.5", "fast"}) {
    EXPECT_TRUE(io::testing::ThrowsInputError([&] { parse(bad); }, "s.yaml", 2,
                                              "identification.shooting_substeps", ""))
        << bad;
  }
}

}  // namespace
}  // namespace ninatune::identification
