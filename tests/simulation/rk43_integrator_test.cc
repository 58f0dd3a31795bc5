// RK4(3) (rk43_integrator.h) against the analytic two-mass spring of integrators_test.cc:
// its order, its solution (RK4's), and its error estimate and step control. What it shares
// with Dormand-Prince (landing, first same as last, the provided first stage, failures,
// counters) is checked on both in embedded_pairs_test.cc, the sampled loop's choice of it
// in dormand_prince_test.cc.
#include "src/simulation/rk43_integrator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "src/simulation/open_loop_plant.h"
#include "src/simulation/rk4_integrator.h"
#include "tests/simulation/two_mass_spring.h"

namespace ninatune::simulation {
namespace {

// Steps of exactly h (outputs every h, a tolerance no step fails) to t = 1 s; the largest
// error at the outputs.
double FixedStepError(double h) {
  OpenLoopPlant plant(testing::TwoMassSpring());
  const std::vector<double> x0 = testing::TwoMassExact(0.0);
  Rk43Integrator rk(&plant, testing::WithTolerances(1e3, 1e3), 0.0, x0.data());
  std::vector<double> x(4);
  const int steps = static_cast<int>(std::lround(1.0 / h));
  double worst = 0.0;
  for (int k = 1; k <= steps; ++k) {
    EXPECT_EQ(rk.AdvanceTo(k * h, k * h, x.data()), IntegratorStatus::kOk);
    worst = std::max(worst, testing::TwoMassRelativeError(x, k * h));
  }
  EXPECT_EQ(rk.counters().steps, steps);
  EXPECT_EQ(rk.counters().error_test_failures, 0);
  return worst;
}

TEST(Rk43IntegratorTest, IsOfFourthOrder) {
  // h lambda = 0.08 and 0.04: halving h divides a fourth-order global error by 16.
  const double coarse = FixedStepError(1.0 / 512.0);
  const double fine = FixedStepError(1.0 / 1024.0);
  EXPECT_GT(fine, 1e-9);  // well above rounding
  EXPECT_NEAR(coarse / fine, 16.0, 1.5) << coarse << " " << fine;
}

TEST(Rk43IntegratorTest, OneAcceptedStepIsClassicalRk4BitForBit) {
  // Dyadic step and output times: the fixed-step RK4 takes the same h.
  OpenLoopPlant plant(testing::TwoMassSpring());
  const std::vector<double> x0 = testing::TwoMassExact(0.0);
  constexpr double kStep = 1.0 / 1024.0;
  Rk43Integrator rk43(&plant, testing::WithTolerances(1e-6, 1e-8), 0.0, x0.data());
  Rk4Integrator rk4(&plant, kStep, 0.0, x0.data());
  std::vector<double> x(4), y(4);
  for (int k = 1; k <= 256; ++k) {
    ASSERT_EQ(rk43.AdvanceTo(k * kStep, k * kStep, x.data()), IntegratorStatus::kOk);
    ASSERT_EQ(rk4.AdvanceTo(k * kStep, k * kStep, y.data()), IntegratorStatus::kOk);
    for (int i = 0; i < 4; ++i) ASSERT_EQ(x[i], y[i]) << "output " << k << ", state " << i;
  }
  EXPECT_EQ(rk43.counters().steps, 256);
}

TEST(Rk43IntegratorTest, TheErrorEstimateRejectsATooLargeStepAndTheResultMeetsTheTolerance) {
  // The first step tries the whole 0.1 s (h lambda = 4, outside RK4's stability region):
  // the estimate must reject it and the steps that follow must be accurate to about rtol
  // per step.
  OpenLoopPlant plant(testing::TwoMassSpring());
  const std::vector<double> x0 = testing::TwoMassExact(0.0);
  Rk43Integrator rk(&plant, testing::WithTolerances(1e-8, 1e-10), 0.0, x0.data());
  std::vector<double> x(4);
  ASSERT_EQ(rk.AdvanceTo(0.1, 0.1, x.data()), IntegratorStatus::kOk);
  EXPECT_GE(rk.counters().error_test_failures, 1);
  EXPECT_GT(rk.counters().steps, 10);
  EXPECT_LT(testing::TwoMassRelativeError(x, 0.1), 1e-6);
  // Tighter tolerance, more steps, smaller error.
  Rk43Integrator tight(&plant, testing::WithTolerances(1e-11, 1e-13), 0.0, x0.data());
  std::vector<double> y(4);
  ASSERT_EQ(tight.AdvanceTo(0.1, 0.1, y.data()), IntegratorStatus::kOk);
  EXPECT_GT(tight.counters().steps, rk.counters().steps);
  EXPECT_LT(testing::TwoMassRelativeError(y, 0.1), 1e-2 * testing::TwoMassRelativeError(x, 0.1));
}

}  // namespace
}  // namespace ninatune::simulation
