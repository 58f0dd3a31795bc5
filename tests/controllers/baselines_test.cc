// FT-SMC and RBFN (reconstructed baselines) against hand-computed values, and every
// controller through one contract suite.
#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "src/controllers/cascade_controller.h"
#include "src/controllers/ftsmc_side.h"
#include "src/controllers/rbfn_side.h"

namespace ninatune::controllers {
namespace {

SideSignals<double> OneJoint(double ref, double ref_dot, double ref_ddot, double q, double q_dot) {
  SideSignals<double> in;
  in.ref.setConstant(1, ref);
  in.ref_dot.setConstant(1, ref_dot);
  in.ref_ddot.setConstant(1, ref_ddot);
  in.position.setConstant(1, q);
  in.velocity.setConstant(1, q_dot);
  return in;
}

TEST(FtSmcSideTest, SuperTwistingLawMatchesHandComputation) {
  FtSmcGains<double> g;
  g.Lambda = 5.0;
  g.K = 2.0;
  g.k1 = 3.0;
  g.k2 = 40.0;
  FtSmcOptions options;
  options.boundary_layer = 0.0;  // exact sign
  const FtSmcSide side({g}, options, false, {0.0}, true);
  ASSERT_EQ(side.num_states(), 1);
  // e = 0.1 - 0.02 = 0.08, e_dot = 0.5 - 0.1 = 0.4, s = 5 * 0.08 + 0.4 = 0.8,
  // tau = 2 * 0.8 + 3 * sqrt(0.8) + nu = 1.6 + 2.683281573 + 1.5 = 5.783281573,
  // nu_dot = k2 sgn(s) = 40, F_hat = nu = 1.5.
  const double state[1] = {1.5};
  double state_dot[1] = {0.0};
  SideResult<double> out;
  side.Evaluate(OneJoint(0.1, 0.5, 0.0, 0.02, 0.1), state, &out, state_dot);
  EXPECT_NEAR(out.xi[0], 0.8, 1e-15);
  EXPECT_NEAR(out.torque[0], 1.6 + 3.0 * std::sqrt(0.8) + 1.5, 1e-12);
  EXPECT_DOUBLE_EQ(out.f_hat[0], 1.5);
  EXPECT_DOUBLE_EQ(state_dot[0], 40.0);
  // Negative surface: sgn flips, sig^(1/2) is odd.
  side.Evaluate(OneJoint(0.0, 0.0, 0.0, 0.02, 0.3), state, &out, state_dot);
  const double s = 5.0 * -0.02 - 0.3;  // -0.4
  EXPECT_NEAR(out.torque[0], 2.0 * s - 3.0 * std::sqrt(0.4) + 1.5, 1e-12);
  EXPECT_DOUBLE_EQ(state_dot[0], -40.0);
}

TEST(FtSmcSideTest, BoundaryLayerSmoothsTheSign) {
  FtSmcGains<double> g;
  g.k2 = 10.0;
  FtSmcOptions options;
  options.boundary_layer = 0.1;
  const FtSmcSide side({g}, options, false, {0.0}, true);
  const double state[1] = {0.0};
  double state_dot[1] = {0.0};
  SideResult<double> out;
  // s = Lambda e + e_dot = 5 * 0 + 0.1 = 0.1: sgn ~ 0.1 / (0.1 + 0.1) = 0.5.
  side.Evaluate(OneJoint(0.0, 0.1, 0.0, 0.0, 0.0), state, &out, state_dot);
  EXPECT_NEAR(state_dot[0], 5.0, 1e-12);
}

TEST(FtSmcSideTest, ReferenceShapingStartsAtTheMeasuredState) {
  FtSmcGains<double> g;
  FtSmcOptions options;
  options.reference_shaping = 5.0;
  const FtSmcSide side({g}, options, /*shaping_allowed=*/true, {0.0}, true);
  ASSERT_EQ(side.num_states(), 3);
  const SideSignals<double> in = OneJoint(0.5, 1.0, 0.0, 0.0, 0.0);
  double state[3];
  side.InitialState(in, state);
  EXPECT_EQ(state[1], 0.0);  // x1(0) = measured position
  EXPECT_EQ(state[2], 0.0);  // x2(0) = measured velocity
  double state_dot[3];
  SideResult<double> out;
  side.Evaluate(in, state, &out, state_dot);
  // The law tracks the shaped reference: no initial error, so s = 0 and tau = 0.
  EXPECT_EQ(out.xi[0], 0.0);
  EXPECT_EQ(out.torque[0], 0.0);
  // x2_dot = r_ddot - 2 R (x2 - r_dot) - R^2 (x1 - r) = 0 + 10 * 1 + 25 * 0.5 = 22.5.
  EXPECT_DOUBLE_EQ(state_dot[2], 22.5);
  EXPECT_EQ(out.error[0], 0.5);  // errors are reported against the true reference
}

TEST(RbfnSideTest, NetworkAndWeightLawMatchHandComputation) {
  RbfnJointGains g{2.0, 3.0};  // Lambda, K
  RbfnOptions options;
  options.units = 2;
  options.width = 1.0;
  options.gamma = 10.0;
  options.kappa = 0.5;
  options.input_scale = {1.0, 1.0, 1.0, 1.0};
  const RbfnSide side({g}, options, {0.0}, true);
  ASSERT_EQ(side.num_states(), 2);
  // e = 0.5, e_dot = 0: x = [r_dot + 2 e, r_ddot + 2 e_dot, q, q_dot] = [1, 0, 0, 0];
  // centres -1 and +1 in every component: |x - c1|^2 = 4 + 1 + 1 + 1 = 7, |x - c2|^2 = 0 + 3,
  // h = exp(-d^2 / 2) = {exp(-3.5), exp(-1.5)}.
  const SideSignals<double> in = OneJoint(0.5, 0.0, 0.0, 0.0, 0.0);
  const double w[2] = {1.0, 2.0};
  double w_dot[2];
  SideResult<double> out;
  side.Evaluate(in, w, &out, w_dot);
  const double h1 = std::exp(-3.5), h2 = std::exp(-1.5);
  const double zeta = 2.0 * 0.5;  // 1
  EXPECT_NEAR(out.f_hat[0], 1.0 * h1 + 2.0 * h2, 1e-14);
  EXPECT_NEAR(out.torque[0], 3.0 * zeta + h1 + 2.0 * h2, 1e-14);
  // W_dot = Gamma (h zeta - kappa |zeta| W).
  EXPECT_NEAR(w_dot[0], 10.0 * (h1 * zeta - 0.5 * 1.0 * 1.0), 1e-13);
  EXPECT_NEAR(w_dot[1], 10.0 * (h2 * zeta - 0.5 * 1.0 * 2.0), 1e-13);
}

TEST(RbfnSideTest, InputsAreClippedToTheNormalisedBox) {
  RbfnOptions options;
  options.input_scale = {1.0, 1.0, 1.0, 1.0};
  const RbfnSide side({RbfnJointGains{}}, options, {0.0}, true);
  double h_far[5], h_edge[5];
  side.Hidden(OneJoint(0.0, 50.0, 0.0, 0.0, 0.0), SideSignals<double>().ref_ddot.setZero(1), h_far);
  side.Hidden(OneJoint(0.0, 2.0, 0.0, 0.0, 0.0), SideSignals<double>().ref_ddot.setZero(1), h_edge);
  for (int i = 0; i < 5; ++i) EXPECT_DOUBLE_EQ(h_far[i], h_edge[i]) << i;
}

TEST(RbfnSideTest, DirtyDerivativeEstimatesTheReferenceAcceleration) {
  RbfnOptions options;
  options.ref_ddot_filter = 0.01;
  const RbfnSide side({RbfnJointGains{}}, options, {0.0}, true);
  ASSERT_EQ(side.num_states(), 6);
  double state[6] = {0, 0, 0, 0, 0, 0.4};  // filter state y = 0.4
  double state_dot[6];
  SideResult<double> out;
  side.Evaluate(OneJoint(0.0, 0.5, 0.0, 0.0, 0.0), state, &out, state_dot);
  EXPECT_NEAR(state_dot[5], (0.5 - 0.4) / 0.01, 1e-12);
}

// The contract every law meets, through the cascade: finite outputs, zero feedback at zero
// error with zero estimates, state sizes, and an exposed F_hat.
class ControllerContractTest : public ::testing::TestWithParam<ControllerType> {
 protected:
  static ControllerConfig Config(ControllerType type) {
    ControllerConfig c;
    c.type = type;
    c.inverse_map = {{120.0, 0.0679}, {100.0, 0.0369}};
    c.load_torque_limit = {0.0, 0.0};
    c.motor_torque_limit = {0.0, 0.0};
    for (int j = 0; j < 2; ++j) {
      c.load.push_back(NinaSubsystem{});
      c.motor.push_back(NinaSubsystem{});
      c.ftsmc_load.push_back(FtSmcGains<double>{});
      c.ftsmc_motor.push_back(FtSmcGains<double>{});
      c.rbfn_load.push_back(RbfnJointGains{});
      c.rbfn_motor.push_back(RbfnJointGains{});
    }
    return c;
  }
};

TEST_P(ControllerContractTest, ZeroErrorAndZeroEstimateGiveZeroFeedback) {
  const CascadeController controller(Config(GetParam()), {1.0, 1.0});
  LoadReference<double> reference;
  reference.ref = models::JointVector<double>::Constant(2, 0.3);
  reference.ref_dot.setZero(2);
  reference.ref_ddot.setZero(2);
  std::array<double, 8> x = {0.3, 0.3, 0.3, 0.3, 0, 0, 0, 0};
  const auto measured = models::FlexibleJointState<double>::FromArray(2, x.data());
  std::vector<double> state(controller.num_states(), 0.0);
  controller.InitialState(reference, measured, state.data());
  std::vector<double> state_dot(state.size(), 1.0);
  CascadeOutputs<double> out;
  controller.Evaluate(reference, measured, state.data(), &out, state_dot.data());
  // beta_r_dot = -(k_s/k_d) beta_r + k_s alpha / k_d cancels only to roundoff (k_s/k_d ~ 2.7e3),
  // so the motor side sees an error of ~1e-13 rad/s.
  constexpr double kRoundoff = 1e-9;
  for (int j = 0; j < 2; ++j) {
    EXPECT_EQ(out.load.torque[j], 0.0) << j;
    EXPECT_EQ(out.load.f_hat[j], 0.0) << j;
    EXPECT_NEAR(out.motor.torque[j], 0.0, kRoundoff) << j;
    EXPECT_NEAR(out.motor.f_hat[j], 0.0, kRoundoff) << j;
    EXPECT_EQ(out.beta_r[j], 0.3) << j;  // beta_r(0) = alpha(0) + 0 / k_s
  }
  for (double d : state_dot) EXPECT_NEAR(d, 0.0, kRoundoff);
}

TEST_P(ControllerContractTest, OutputsAreFiniteAndEstimatesExposed) {
  const CascadeController controller(Config(GetParam()), {1.0, 1.0});
  EXPECT_GT(controller.num_states(), 2);
  LoadReference<double> reference;
  reference.ref = models::JointVector<double>::Constant(2, 0.5);
  reference.ref_dot = models::JointVector<double>::Constant(2, 1.0);
  reference.ref_ddot = models::JointVector<double>::Constant(2, -2.0);
  std::array<double, 8> x = {0.1, -0.2, 0.12, -0.18, 0.3, 0.1, 0.2, -0.1};
  const auto measured = models::FlexibleJointState<double>::FromArray(2, x.data());
  std::vector<double> state(controller.num_states(), 0.0);
  controller.InitialState(reference, measured, state.data());
  for (std::size_t i = 0; i < static_cast<std::size_t>(controller.beta_offset()); ++i) state[i] += 0.01 * (i + 1);
  std::vector<double> state_dot(state.size(), 0.0);
  CascadeOutputs<double> out;
  controller.Evaluate(reference, measured, state.data(), &out, state_dot.data());
  bool any_estimate = false;
  for (int j = 0; j < 2; ++j) {
    EXPECT_TRUE(std::isfinite(out.load.torque[j]) && std::isfinite(out.motor.torque[j]));
    EXPECT_TRUE(std::isfinite(out.load.f_hat[j]) && std::isfinite(out.motor.f_hat[j]));
    any_estimate = any_estimate || out.load.f_hat[j] != 0.0 || out.motor.f_hat[j] != 0.0;
    EXPECT_GT(controller.lambda(SubsystemSide::kLoad, j), 0.0);
  }
  EXPECT_TRUE(any_estimate) << "non-zero adaptive states must show in F_hat";
  for (double d : state_dot) EXPECT_TRUE(std::isfinite(d));
}

// One scalar template for double and ceres::Jet (STYLE.md habit 3), as the models are checked:
// the cascade evaluated on Jets gives the double values (to 4 ulp, as the models: the Jet
// arithmetic rounds differently), and the Jet derivatives of the
// torques and of the controller-state rates with respect to the measured state match
// central differences. The state is away from the laws' non-smooth points (s = 0 of the
// super-twisting sqrt, the boundary layer, the RBFN's input clipping at +-2 normalised
// units: q_load,1 = 0.1 would put its first input exactly there), where differences resolve
// the slope.
TEST_P(ControllerContractTest, JetValuesEqualDoubleAndDerivativesMatchCentralDifferences) {
  constexpr int kStates = 8;  // q, q_motor, q_dot, q_motor_dot of two joints
  using Jet = ceres::Jet<double, kStates>;
  const CascadeController controller(Config(GetParam()), {1.0, 1.0});
  LoadReference<double> reference;
  reference.ref = models::JointVector<double>::Constant(2, 0.5);
  reference.ref_dot = models::JointVector<double>::Constant(2, 1.0);
  reference.ref_ddot = models::JointVector<double>::Constant(2, -2.0);
  const std::array<double, kStates> x = {0.2, -0.2, 0.12, -0.18, 0.3, 0.1, 0.2, -0.1};
  std::vector<double> state(controller.num_states(), 0.0);
  controller.InitialState(reference, models::FlexibleJointState<double>::FromArray(2, x.data()),
                          state.data());
  for (std::size_t i = 0; i < state.size(); ++i) state[i] += 0.01 * static_cast<double>(i + 1);

  // Torques and state rates of the double evaluation at `at`.
  const auto evaluate = [&](const std::array<double, kStates>& at) {
    CascadeOutputs<double> out;
    std::vector<double> state_dot(state.size(), 0.0);
    controller.Evaluate(reference, models::FlexibleJointState<double>::FromArray(2, at.data()),
                        state.data(), &out, state_dot.data());
    std::vector<double> f = {out.load.torque[0], out.load.torque[1], out.motor.torque[0],
                             out.motor.torque[1]};
    f.insert(f.end(), state_dot.begin(), state_dot.end());
    return f;
  };
  LoadReference<Jet> reference_jet;
  reference_jet.ref = reference.ref.cast<Jet>();
  reference_jet.ref_dot = reference.ref_dot.cast<Jet>();
  reference_jet.ref_ddot = reference.ref_ddot.cast<Jet>();
  std::array<Jet, kStates> xj;
  for (int i = 0; i < kStates; ++i) xj[i] = Jet(x[i], i);
  const std::vector<Jet> state_jet(state.begin(), state.end());
  std::vector<Jet> state_dot_jet(state.size(), Jet(0.0));
  CascadeOutputs<Jet> out_jet;
  controller.Evaluate(reference_jet, models::FlexibleJointState<Jet>::FromArray(2, xj.data()),
                      state_jet.data(), &out_jet, state_dot_jet.data());
  std::vector<Jet> fj = {out_jet.load.torque[0], out_jet.load.torque[1], out_jet.motor.torque[0],
                         out_jet.motor.torque[1]};
  fj.insert(fj.end(), state_dot_jet.begin(), state_dot_jet.end());

  const std::vector<double> f = evaluate(x);
  ASSERT_EQ(fj.size(), f.size());
  for (std::size_t row = 0; row < f.size(); ++row) EXPECT_DOUBLE_EQ(fj[row].a, f[row]) << row;
  int nonzero = 0;
  for (int col = 0; col < kStates; ++col) {
    const double h = 1e-6 * std::max(1.0, std::abs(x[col]));
    std::array<double, kStates> plus = x, minus = x;
    plus[col] += h;
    minus[col] -= h;
    const std::vector<double> f_plus = evaluate(plus), f_minus = evaluate(minus);
    for (std::size_t row = 0; row < f.size(); ++row) {
      const double fd = (f_plus[row] - f_minus[row]) / (2.0 * h);
      // The difference's own error: truncation (1e-6 relative) plus the rounding of f,
      // eps |f| / h, which dominates for the RBFN's weight rates (|f| ~ 1e5 with Gamma = 1000).
      const double roundoff = 4.0 * std::numeric_limits<double>::epsilon() * std::abs(f[row]) / h;
      EXPECT_NEAR(fj[row].v[col], fd, 1e-6 * std::max(1.0, std::abs(fd)) + roundoff)
          << "output " << row << ", state " << col << ", value " << f[row];
      nonzero += fj[row].v[col] != 0.0;
    }
  }
  EXPECT_GT(nonzero, 8);  // the torques depend on the measured state
}

INSTANTIATE_TEST_SUITE_P(AllControllers, ControllerContractTest,
                         ::testing::Values(ControllerType::kNina, ControllerType::kFtSmc,
                                           ControllerType::kRbfn),
                         [](const ::testing::TestParamInfo<ControllerType>& p) { return std::string(ControllerTypeName(p.param)); });

}  // namespace
}  // namespace ninatune::controllers
