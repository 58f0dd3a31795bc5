// Tests of the motor reference of the cascade (motor_reference.h, paper Eq. (51) with the
// consistent spring sign of DESIGN.md section 2):
//
//   beta_r_dot = -(k_s/k_d) beta_r + c,   c = (tau_alpha + k_s alpha)/k_d + alpha_dot,
//
// which must invert tau_alpha = k_s (beta_r - alpha) + k_d (beta_r_dot - alpha_dot) exactly;
// its initial value, and its exact zero-order-hold update over one controller period.
#include "src/controllers/motor_reference.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace ninatune::controllers {
namespace {

// Table 1, joint 2: k_s = 100 N m/rad, k_d = 0.0369 N m s/rad (time constant 0.369 ms).
constexpr InverseMap kJoint2{100.0, 0.0369};

double ElasticTorque(const InverseMap& m, double beta_r, double beta_r_dot, double alpha,
                     double alpha_dot) {
  return m.k_s * (beta_r - alpha) + m.k_d * (beta_r_dot - alpha_dot);
}

TEST(MotorReferenceTest, RateMatchesHandComputation) {
  // tau_alpha = 2.3, alpha = 0.4, alpha_dot = -0.7, beta_r = 0.43:
  //   c = (2.3 + 100 (0.4)) / 0.0369 - 0.7 = 42.3 / 0.0369 - 0.7 = 1146.3414634... - 0.7
  //   beta_r_dot = -(100 / 0.0369)(0.43) + c = -1165.3116531... + 1145.6414634...
  //              = -19.6701897...
  const double c = MotorReferenceInput(kJoint2, 2.3, 0.4, -0.7);
  EXPECT_NEAR(c, 42.3 / 0.0369 - 0.7, 1e-10);
  const double rate = MotorReferenceRate(kJoint2, 0.43, c);
  EXPECT_NEAR(rate, -43.0 / 0.0369 + 42.3 / 0.0369 - 0.7, 1e-10);
  EXPECT_NEAR(rate, -0.7 / 0.0369 - 0.7, 1e-10);  // = -19.67018970...
}

TEST(MotorReferenceTest, RateIsTheExactInverseOfTheElasticTorque) {
  // For any beta_r, the Eq. (51) rate makes the elastic-torque map return tau_alpha.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const InverseMap& map : {kJoint2, InverseMap{120.0, 6.79e-2}, InverseMap{927.0, 1.54}}) {
    for (int trial = 0; trial < 20; ++trial) {
      const double tau_alpha = 5.0 * u(rng), alpha = u(rng), alpha_dot = 2.0 * u(rng);
      const double beta_r = alpha + 0.05 * u(rng);
      const double c = MotorReferenceInput(map, tau_alpha, alpha, alpha_dot);
      const double beta_r_dot = MotorReferenceRate(map, beta_r, c);
      const double tau = ElasticTorque(map, beta_r, beta_r_dot, alpha, alpha_dot);
      EXPECT_NEAR(tau, tau_alpha, 1e-12 * (1.0 + map.k_s)) << "k_s " << map.k_s;
    }
  }
  // The sign matters: Eq. (50)'s printed map k_s (alpha - beta) + k_d (alpha_dot - beta_dot)
  // returns -tau_alpha at the same beta_r, beta_r_dot.
  const double c = MotorReferenceInput(kJoint2, 2.3, 0.4, -0.7);
  const double beta_r_dot = MotorReferenceRate(kJoint2, 0.43, c);
  EXPECT_GT(std::abs(kJoint2.k_s * (0.4 - 0.43) + kJoint2.k_d * (-0.7 - beta_r_dot) - 2.3), 1.0);
}

TEST(MotorReferenceTest, InitialReferenceMakesTheRateEqualAlphaDot) {
  for (const InverseMap& map : {kJoint2, InverseMap{927.0, 1.54}}) {
    for (double tau_alpha : {-3.0, 0.0, 2.5}) {
      const double alpha = 0.3, alpha_dot = -1.25;
      const double beta_r0 = InitialMotorReference(map, alpha, tau_alpha);
      EXPECT_NEAR(beta_r0, alpha + tau_alpha / map.k_s, 1e-15);
      const double rate =
          MotorReferenceRate(map, beta_r0, MotorReferenceInput(map, tau_alpha, alpha, alpha_dot));
      EXPECT_NEAR(rate, alpha_dot, 1e-9) << "tau_alpha " << tau_alpha;
      // Without it (beta_r(0) = alpha) the rate jumps by tau_alpha / k_d.
      const double naive =
          MotorReferenceRate(map, alpha, MotorReferenceInput(map, tau_alpha, alpha, alpha_dot));
      EXPECT_NEAR(naive - alpha_dot, tau_alpha / map.k_d, 1e-9);
    }
  }
}

// RK4 of beta' = -a beta + c with c held, n steps over `period`.
double Rk4LinearOde(const InverseMap& m, double beta, double c, double period, int steps) {
  const double a = m.k_s / m.k_d;
  const double h = period / steps;
  auto f = [&](double b) { return -a * b + c; };
  for (int i = 0; i < steps; ++i) {
    const double k1 = f(beta), k2 = f(beta + 0.5 * h * k1), k3 = f(beta + 0.5 * h * k2),
                 k4 = f(beta + h * k3);
    beta += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  return beta;
}

TEST(MotorReferenceTest, StepEqualsTheExactSolutionWithHeldInput) {
  const double beta0 = 0.2, c = 1500.0;  // c / a = 0.5535 rad: the reference moves a lot
  for (double period : {1e-4, 1e-3, 5e-3}) {
    const double step = StepMotorReference(kJoint2, beta0, c, period);
    // a T = 2.71 at 1 ms: RK4 with 20000 sub-steps is exact to rounding.
    const double reference = Rk4LinearOde(kJoint2, beta0, c, period, 20000);
    EXPECT_NEAR(step, reference, 1e-12) << "period " << period;
    const double a = kJoint2.k_s / kJoint2.k_d;
    EXPECT_NEAR(step, std::exp(-a * period) * beta0 + (1.0 - std::exp(-a * period)) * c / a, 1e-14);
  }
  // Limits: no time, no change; a long hold settles at the equilibrium c / a.
  EXPECT_EQ(StepMotorReference(kJoint2, beta0, c, 0.0), beta0);
  EXPECT_NEAR(StepMotorReference(kJoint2, beta0, c, 1.0), c * kJoint2.k_d / kJoint2.k_s, 1e-12);
}

TEST(MotorReferenceTest, StepDiffersFromForwardEulerAtOneMillisecond) {
  // a T = (100 / 0.0369)(1e-3) = 2.71: forward Euler's factor 1 - a T = -1.71 overshoots and
  // is unstable, the exact factor exp(-2.71) = 0.0665 decays.
  const double period = 1e-3, beta0 = 0.2, c = 1500.0;
  const double a = kJoint2.k_s / kJoint2.k_d;
  const double equilibrium = c / a;
  const double exact = StepMotorReference(kJoint2, beta0, c, period);
  const double euler = beta0 + period * MotorReferenceRate(kJoint2, beta0, c);
  EXPECT_GT(std::abs(exact - euler), 0.5 * std::abs(beta0 - equilibrium));
  // The exact update approaches the equilibrium from below; Euler overshoots past it.
  EXPECT_LT(exact, equilibrium);
  EXPECT_GT(euler, equilibrium);
  // Iterated, the exact update converges and Euler diverges.
  double b_exact = beta0, b_euler = beta0;
  for (int k = 0; k < 20; ++k) {
    b_exact = StepMotorReference(kJoint2, b_exact, c, period);
    b_euler += period * MotorReferenceRate(kJoint2, b_euler, c);
  }
  EXPECT_NEAR(b_exact, equilibrium, 1e-12);
  EXPECT_GT(std::abs(b_euler - equilibrium), 100.0 * std::abs(beta0 - equilibrium));
}

}  // namespace
}  // namespace ninatune::controllers
