// Tests of the NINA cascade (cascade_controller.h, DESIGN.md section 3) on the geared rig of
// the paper's Section 7 (Table 5 gains, eta = 50) and on the direct-drive two-link arm:
// the initial motor reference, the motor reference on the motor shaft (eta beta_r), one
// sampled-controller period (Advance), and zero feedback at zero error and zero estimates.
#include "src/controllers/cascade_controller.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace ninatune::controllers {
namespace {

using models::FlexibleJointState;

constexpr double kEta = 50.0;

NinaSubsystem Subsystem(double theta_s, double K, double A, double B, double Lambda) {
  NinaSubsystem s;
  s.gains.theta_s = theta_s;
  s.gains.K = K;
  s.gains.A = A;
  s.gains.B = B;
  s.gains.Lambda = Lambda;
  return s;
}

// configs/gains/rig_table5.yaml without the torque limit (so the law output is not clipped).
ControllerConfig RigTable5() {
  ControllerConfig c;
  c.sample_time = 1e-3;
  c.inverse_map = {InverseMap{927.0, 1.54}};
  c.load_torque_limit = {0.0};
  c.motor_torque_limit = {0.0};
  c.load = {Subsystem(1.125, 0.135, 1.8e-4, 1.25e5, 26.5)};
  c.motor = {Subsystem(0.03, 0.01, 1.0e-6, 1.0e5, 200.0)};
  return c;
}

LoadReference<double> Reference1(double ref, double ref_dot, double ref_ddot) {
  LoadReference<double> r;
  r.ref.resize(1);
  r.ref_dot.resize(1);
  r.ref_ddot.resize(1);
  r.ref << ref;
  r.ref_dot << ref_dot;
  r.ref_ddot << ref_ddot;
  return r;
}

FlexibleJointState<double> RigState(double q, double qm, double q_dot, double qm_dot) {
  const double x[4] = {q, qm, q_dot, qm_dot};
  return FlexibleJointState<double>::FromArray(1, x);
}

TEST(CascadeControllerTest, StateLayoutIsLoadThenMotorThenBetaR) {
  const CascadeController controller(RigTable5(), {kEta});
  EXPECT_EQ(controller.num_joints(), 1);
  EXPECT_EQ(controller.num_states(), 5);  // W_hat, F_hat_s (load), W_hat, F_hat_s (motor), beta_r
  EXPECT_EQ(controller.beta_offset(), 4);
  EXPECT_EQ(controller.gear_ratio(0), kEta);
}

TEST(CascadeControllerTest, InitialStateGivesBetaRDotEqualToAlphaDot) {
  ControllerConfig config = RigTable5();
  config.load[0].w_hat0 = 0.7;    // non-zero estimates, so tau_alpha(0) has every term
  config.load[0].fs_hat0 = -0.2;
  config.motor[0].w_hat0 = 0.01;
  const CascadeController controller(config, {kEta});
  const LoadReference<double> reference = Reference1(0.3, 0.2, -0.1);
  const FlexibleJointState<double> measured = RigState(0.25, kEta * 0.26, -0.4, kEta * 0.1);
  std::vector<double> state(controller.num_states(), -99.0);
  controller.InitialState(reference, measured, state.data());
  EXPECT_EQ(state[0], 0.7);
  EXPECT_EQ(state[1], -0.2);
  EXPECT_EQ(state[2], 0.01);
  EXPECT_EQ(state[3], 0.0);

  CascadeOutputs<double> out;
  std::vector<double> state_dot(controller.num_states());
  controller.Evaluate(reference, measured, state.data(), &out, state_dot.data());
  // tau_alpha(0) is far from zero (e = 0.05, e_dot = 0.6 -> xi = 1.925 rad/s).
  EXPECT_GT(std::abs(out.load.torque[0]), 0.2);
  // beta_r(0) = alpha(0) + tau_alpha(0) / k_s ...
  EXPECT_NEAR(state[4], 0.25 + out.load.torque[0] / 927.0, 1e-15);
  // ... so that beta_r_dot(0) = alpha_dot(0) (no jump of tau_alpha / k_d).
  EXPECT_NEAR(out.beta_r_dot[0], -0.4, 1e-9);
  EXPECT_NEAR(state_dot[4], -0.4, 1e-9);
}

TEST(CascadeControllerTest, MotorLawTracksEtaTimesBetaROnTheRig) {
  const CascadeController controller(RigTable5(), {kEta});
  const LoadReference<double> reference = Reference1(0.3, 0.2, -0.1);
  const FlexibleJointState<double> measured = RigState(0.25, 13.0, -0.4, 4.5);
  const double state[5] = {0.1, 0.05, 0.002, -0.001, 0.262};  // beta_r = 0.262 rad (link side)
  CascadeOutputs<double> out;
  double state_dot[5];
  controller.Evaluate(reference, measured, state, &out, state_dot);
  EXPECT_EQ(out.beta_r[0], 0.262);
  // Eq. (51) on the link side: beta_r_dot = -(k_s/k_d) beta_r + (tau_alpha + k_s alpha)/k_d
  // + alpha_dot.
  const double tau_alpha = out.load.torque[0];
  const double beta_r_dot = -927.0 / 1.54 * 0.262 + (tau_alpha + 927.0 * 0.25) / 1.54 - 0.4;
  EXPECT_NEAR(out.beta_r_dot[0], beta_r_dot, 1e-10);
  EXPECT_NEAR(out.beta_input[0], (tau_alpha + 927.0 * 0.25) / 1.54 - 0.4, 1e-10);
  // Motor shaft: e_m = eta beta_r - qm, xi_m = Lambda_m e_m + (eta beta_r_dot - qm_dot).
  const double e_motor = kEta * 0.262 - 13.0;
  const double xi_motor = 200.0 * e_motor + (kEta * beta_r_dot - 4.5);
  EXPECT_NEAR(out.motor.error[0], e_motor, 1e-12);
  EXPECT_NEAR(out.motor.xi[0], xi_motor, 1e-7);
  // Motor torque from the motor law with those errors: K xi + F_hat_s + W_hat sigma.
  const double sigma = xi_motor / (0.03 + std::abs(xi_motor));
  EXPECT_NEAR(out.motor.torque[0], 0.01 * xi_motor - 0.001 + 0.002 * sigma, 1e-9);
  // The derivative of beta_r in the controller state is the Eq. (51) rate.
  EXPECT_EQ(state_dot[4], out.beta_r_dot[0]);
}

TEST(CascadeControllerTest, DirectDriveArmUsesBetaRUnscaled) {
  ControllerConfig c;
  c.inverse_map = {InverseMap{120.0, 6.79e-2}, InverseMap{100.0, 3.69e-2}};
  c.load = {Subsystem(6, 5, 1, 1000, 5), Subsystem(6, 5, 1, 1000, 5)};
  c.motor = {Subsystem(0.3, 10, 0.3, 1000, 5), Subsystem(0.3, 10, 0.3, 1000, 5)};
  const CascadeController controller(c, {1.0, 1.0});
  ASSERT_EQ(controller.num_states(), 10);
  LoadReference<double> reference;
  reference.ref.resize(2);
  reference.ref_dot.resize(2);
  reference.ref_ddot.resize(2);
  reference.ref << 0.5, 0.6;
  reference.ref_dot << 0.1, -0.1;
  reference.ref_ddot << 0.0, 0.0;
  const double x[8] = {0.4, 0.55, 0.41, 0.56, 0.0, 0.1, 0.2, 0.0};
  const FlexibleJointState<double> measured = FlexibleJointState<double>::FromArray(2, x);
  const double state[10] = {0, 0, 0, 0, 0, 0, 0, 0, 0.43, 0.57};
  CascadeOutputs<double> out;
  controller.Evaluate(reference, measured, state, &out, static_cast<double*>(nullptr));
  EXPECT_NEAR(out.motor.error[0], 0.43 - 0.41, 1e-15);
  EXPECT_NEAR(out.motor.error[1], 0.57 - 0.56, 1e-15);
  EXPECT_NEAR(out.load.error[0], 0.1, 1e-15);
  EXPECT_NEAR(out.load.error[1], 0.05, 1e-15);
}

TEST(CascadeControllerTest, AdvanceUpdatesBetaRExactlyAndEstimatesByForwardEuler) {
  const CascadeController controller(RigTable5(), {kEta});
  const LoadReference<double> reference = Reference1(0.3, 0.2, -0.1);
  const FlexibleJointState<double> measured = RigState(0.25, 13.1, -0.4, 4.5);
  const std::vector<double> before = {0.1, 0.05, 0.002, -0.001, 0.262};
  CascadeOutputs<double> out;
  std::vector<double> state_dot(5);
  controller.Evaluate(reference, measured, before.data(), &out, state_dot.data());
  for (int i = 0; i < 4; ++i) EXPECT_NE(state_dot[i], 0.0) << "state " << i;

  constexpr double kPeriod = 1e-3;
  std::vector<double> after = before;
  controller.Advance(out, state_dot.data(), kPeriod, after.data());
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(after[i], before[i] + kPeriod * state_dot[i]) << "adaptive state " << i;
  }
  // beta_r[k+1] = exp(-a T) beta_r[k] + (1 - exp(-a T)) c / a, a = k_s / k_d = 601.95 1/s.
  const double a = 927.0 / 1.54;
  const double c = out.beta_input[0];
  const double exact = std::exp(-a * kPeriod) * 0.262 + (1.0 - std::exp(-a * kPeriod)) * c / a;
  EXPECT_NEAR(after[4], exact, 1e-14);
  // Not forward Euler: a T = 0.6 makes the difference visible.
  const double euler = 0.262 + kPeriod * out.beta_r_dot[0];
  EXPECT_GT(std::abs(after[4] - euler), 1e-3 * std::abs(euler - 0.262));
  EXPECT_GT(std::abs(after[4] - euler), 1e-6);
}

TEST(CascadeControllerTest, ZeroErrorAndZeroEstimatesGiveZeroLoadTorque) {
  const CascadeController controller(RigTable5(), {kEta});
  // Reference equal to the measured link state (position and velocity): e = e_dot = xi = 0.
  const LoadReference<double> reference = Reference1(0.8, -0.3, 2.0);
  const FlexibleJointState<double> measured = RigState(0.8, kEta * 0.81, -0.3, 7.0);
  const double state[5] = {0.0, 0.0, 0.3, -0.2, 0.81};
  CascadeOutputs<double> out;
  double state_dot[5];
  controller.Evaluate(reference, measured, state, &out, state_dot);
  EXPECT_EQ(out.load.error[0], 0.0);
  EXPECT_EQ(out.load.xi[0], 0.0);
  EXPECT_EQ(out.load.torque[0], 0.0);
  EXPECT_EQ(out.load.f_hat[0], 0.0);
  EXPECT_EQ(state_dot[0], 0.0);
  EXPECT_EQ(state_dot[1], 0.0);
  // With tau_alpha = 0, Eq. (51) only tracks the link: c = k_s alpha / k_d + alpha_dot.
  EXPECT_NEAR(out.beta_input[0], 927.0 * 0.8 / 1.54 - 0.3, 1e-10);
  // Non-zero estimates do act at zero error: F_hat = F_hat_s (sigma(0) = 0).
  const double with_estimates[5] = {0.4, 0.25, 0.3, -0.2, 0.81};
  controller.Evaluate(reference, measured, with_estimates, &out, state_dot);
  EXPECT_EQ(out.load.torque[0], 0.25);
}

// The subsystem names every file uses: the side as a word, the joint counted from 1, load
// before motor (kSubsystemSides is the order of the gains file and of every per-subsystem list).
TEST(CascadeControllerTest, SubsystemNamesSayTheSideAndTheJointFromOne) {
  EXPECT_EQ(SubsystemName(SubsystemSide::kLoad, 0), "load_1");
  EXPECT_EQ(SubsystemName(SubsystemSide::kMotor, 0), "motor_1");
  EXPECT_EQ(SubsystemName(SubsystemSide::kMotor, 1), "motor_2");
  EXPECT_EQ(kSubsystemSides[0], SubsystemSide::kLoad);
  EXPECT_EQ(kSubsystemSides[1], SubsystemSide::kMotor);
  // lambda() of a side is that side's gains (Table 5: Lambda 26.5 link side, 200 motor side).
  const CascadeController c(RigTable5(), {kEta});
  EXPECT_EQ(c.lambda(SubsystemSide::kLoad, 0), RigTable5().load[0].gains.Lambda);
  EXPECT_EQ(c.lambda(SubsystemSide::kMotor, 0), RigTable5().motor[0].gains.Lambda);
  EXPECT_NE(c.lambda(SubsystemSide::kLoad, 0), c.lambda(SubsystemSide::kMotor, 0));
}

}  // namespace
}  // namespace ninatune::controllers
