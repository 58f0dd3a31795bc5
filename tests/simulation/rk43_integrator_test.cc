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

// y' = lambda y: one RK4(3) step of z = h lambda estimates its error as z^4/72 - z^5/144 times
// y (h (k4 - k5) / 6 with k5 = lambda y_1, y_1 = (1 + z + z^2/2 + z^3/6 + z^4/24) y).
class Decay final : public OdeSystem {
 public:
  explicit Decay(double lambda) : lambda_(lambda) {}
  int size() const override { return 1; }
  int Derivative(double /*t*/, const double* x, double* x_dot) override {
    x_dot[0] = lambda_ * x[0];
    return 0;
  }

 private:
  double lambda_;
};

double Rk4Amplification(double z) { return 1.0 + z + z * z / 2.0 + z * z * z / 6.0 + z * z * z * z / 24.0; }

// The estimate's scale and the step control's exponent: a step of z = -0.1 from y = 1 is
// accepted when rtol is 10 % above z^4/72 - z^5/144 (the scale rtol max(|y|, |y_1|) is rtol
// there), rejected when 10 % below; the retry takes h 0.9 err^(-1/4), the exponent of a
// third-order estimate, and a second step lands on t_out.
TEST(Rk43IntegratorTest, TheEstimateIsTheThirdOrderCompanionsAndTheRetryUsesItsExponent) {
  Decay decay(-1.0);
  constexpr double kH = 0.1;
  const double z = -kH;
  const double estimate = z * z * z * z / 72.0 - z * z * z * z * z / 144.0;
  const double y0 = 1.0;
  double y = 0.0;
  Rk43Integrator accepted(&decay, testing::WithTolerances(1.1 * estimate, 1e-300), 0.0, &y0);
  ASSERT_EQ(accepted.AdvanceTo(kH, kH, &y), IntegratorStatus::kOk);
  EXPECT_EQ(accepted.counters().steps, 1);
  EXPECT_EQ(accepted.counters().error_test_failures, 0);
  EXPECT_NEAR(y, Rk4Amplification(z), 1e-15);

  Rk43Integrator rejected(&decay, testing::WithTolerances(0.9 * estimate, 1e-300), 0.0, &y0);
  ASSERT_EQ(rejected.AdvanceTo(kH, kH, &y), IntegratorStatus::kOk);
  EXPECT_EQ(rejected.counters().error_test_failures, 1);
  EXPECT_EQ(rejected.counters().steps, 2);
  const double h1 = kH * 0.9 * std::pow(1.0 / 0.9, -0.25);
  const double expected = Rk4Amplification(-h1) * Rk4Amplification(-(kH - h1));
  EXPECT_NEAR(y, expected, 1e-14);
  // With a fifth-order exponent (-1/5) the first step would be 0.0881 instead of 0.0877, and
  // y 1.1e-9 away, far outside the tolerance above.
  const double h1_fifth = kH * 0.9 * std::pow(1.0 / 0.9, -0.2);
  EXPECT_GT(std::abs(Rk4Amplification(-h1_fifth) * Rk4Amplification(-(kH - h1_fifth)) - expected), 1e-12);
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
