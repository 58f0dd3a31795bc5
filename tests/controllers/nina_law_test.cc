// Tests of the NINA law of one subsystem (nina_law.h, paper Eq. (7), (18), (27), (29)-(30),
// (36)), of the conditional integration that ninatune adds (DESIGN.md section 3), and of
// NinaSide, which runs one law per joint with a torque limit.
#include "src/controllers/nina_law.h"

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "src/controllers/nina_side.h"

namespace ninatune::controllers {
namespace {

// theta_s = 0.5, K = 2, A = 0.1, B = 10, Lambda = 3.
NinaGains<double> HandGains() {
  NinaGains<double> g;
  g.theta_s = 0.5;
  g.K = 2.0;
  g.A = 0.1;
  g.B = 10.0;
  g.Lambda = 3.0;
  return g;
}

TEST(NinaLawTest, EvaluateMatchesHandComputation) {
  // e = 0.2, e_dot = -0.1, W_hat = 1.5, F_hat_s = -0.4:
  //   xi        = Lambda e + e_dot           = 3 (0.2) - 0.1            = 0.5
  //   sigma     = xi / (theta_s + |xi|)      = 0.5 / (0.5 + 0.5)        = 0.5
  //   F_hat     = F_hat_s + W_hat sigma      = -0.4 + 1.5 (0.5)         = 0.35
  //   tau       = K xi + F_hat               = 2 (0.5) + 0.35           = 1.35
  //   leak      = A xi^2                     = 0.1 (0.25)               = 0.025
  //   W_hat_dot = -leak W_hat + B sigma xi   = -0.0375 + 10 (0.25)      = 2.4625
  //   Fs_dot    = -leak F_hat_s + B xi       = 0.01 + 10 (0.5)          = 5.01
  const NinaOutput<double> out = EvaluateNina(HandGains(), 0.2, -0.1, 1.5, -0.4);
  EXPECT_NEAR(out.xi, 0.5, 1e-15);
  EXPECT_NEAR(out.sigma, 0.5, 1e-15);
  EXPECT_NEAR(out.f_hat, 0.35, 1e-15);
  EXPECT_NEAR(out.torque, 1.35, 1e-15);
  EXPECT_NEAR(out.w_hat_dot, 2.4625, 1e-14);
  EXPECT_NEAR(out.fs_hat_dot, 5.01, 1e-14);
}

TEST(NinaLawTest, EvaluateMatchesHandComputationForNegativeError) {
  // e = -0.2, e_dot = 0, W_hat = 2, F_hat_s = 0.3:
  //   xi = -0.6, sigma = -0.6 / (0.5 + 0.6) = -6/11
  //   F_hat = 0.3 + 2 (-6/11) = 0.3 - 12/11,   tau = 2 (-0.6) + F_hat = -1.2 + 0.3 - 12/11
  //   leak = 0.1 (0.36) = 0.036
  //   W_hat_dot = -0.036 (2) + 10 (-6/11)(-0.6) = -0.072 + 36/11
  //   Fs_dot    = -0.036 (0.3) + 10 (-0.6)       = -0.0108 - 6
  const NinaOutput<double> out = EvaluateNina(HandGains(), -0.2, 0.0, 2.0, 0.3);
  EXPECT_NEAR(out.xi, -0.6, 1e-15);
  EXPECT_NEAR(out.sigma, -6.0 / 11.0, 1e-15);
  EXPECT_NEAR(out.f_hat, 0.3 - 12.0 / 11.0, 1e-15);
  EXPECT_NEAR(out.torque, -1.2 + 0.3 - 12.0 / 11.0, 1e-14);
  EXPECT_NEAR(out.w_hat_dot, -0.072 + 36.0 / 11.0, 1e-14);
  EXPECT_NEAR(out.fs_hat_dot, -6.0108, 1e-14);
}

TEST(NinaLawTest, JetEvaluationMatchesDoubleAndItsDerivatives) {
  // d tau / d e = K Lambda + W_hat dsigma/dxi Lambda, dsigma/dxi = theta_s / (theta_s + |xi|)^2.
  using Jet = ceres::Jet<double, 2>;
  const NinaGains<double> g = HandGains();
  const NinaOutput<Jet> out = EvaluateNina(g, Jet(0.2, 0), Jet(-0.1, 1), Jet(1.5), Jet(-0.4));
  EXPECT_DOUBLE_EQ(out.torque.a, 1.35);
  const double dsigma = 0.5 / (1.0 * 1.0);  // theta_s / (theta_s + |xi|)^2 at xi = 0.5
  EXPECT_NEAR(out.torque.v[0], (g.K + 1.5 * dsigma) * g.Lambda, 1e-14);
  EXPECT_NEAR(out.torque.v[1], g.K + 1.5 * dsigma, 1e-14);
}

TEST(NinaLawTest, SigmaSaturatesAtPlusMinusOne) {
  const NinaGains<double> g = HandGains();
  // sigma(0) = 0, sigma(theta_s) = 1/2, odd, |sigma| < 1, -> +-1 as |xi| -> infinity.
  EXPECT_EQ(EvaluateNina(g, 0.0, 0.0, 0.0, 0.0).sigma, 0.0);
  EXPECT_DOUBLE_EQ(EvaluateNina(g, 0.0, g.theta_s, 0.0, 0.0).sigma, 0.5);
  double previous = -1.0;
  for (double xi : {-1e9, -1e3, -1.0, -1e-3, 0.0, 1e-3, 1.0, 1e3, 1e9}) {
    const double sigma = EvaluateNina(g, 0.0, xi, 0.0, 0.0).sigma;
    const double mirrored = EvaluateNina(g, 0.0, -xi, 0.0, 0.0).sigma;
    EXPECT_LT(std::abs(sigma), 1.0) << "xi = " << xi;
    EXPECT_EQ(sigma, -mirrored) << "xi = " << xi;
    EXPECT_GT(sigma, previous) << "sigma must increase with xi, xi = " << xi;
    previous = sigma;
  }
  EXPECT_NEAR(EvaluateNina(g, 0.0, 1e9, 0.0, 0.0).sigma, 1.0, 1e-9);
  EXPECT_NEAR(EvaluateNina(g, 0.0, -1e9, 0.0, 0.0).sigma, -1.0, 1e-9);
  // The W_hat part of the output is therefore bounded by |W_hat| for any error.
  const NinaOutput<double> huge = EvaluateNina(g, 0.0, 1e12, 3.0, 0.0);
  EXPECT_LE(huge.f_hat, 3.0);
  EXPECT_GT(huge.f_hat, 3.0 - 1e-9);
}

NinaOutput<double> Rates(double xi, double w_hat_dot, double fs_hat_dot) {
  NinaOutput<double> out{};
  out.xi = xi;
  out.sigma = xi / (1.0 + std::abs(xi));
  out.w_hat_dot = w_hat_dot;
  out.fs_hat_dot = fs_hat_dot;
  return out;
}

TEST(NinaLawTest, HoldIntegrationWithoutSaturationChangesNothing) {
  NinaOutput<double> out = Rates(0.5, 2.0, 3.0);
  HoldNinaIntegration(0, &out);
  EXPECT_EQ(out.w_hat_dot, 2.0);
  EXPECT_EQ(out.fs_hat_dot, 3.0);
}

TEST(NinaLawTest, HoldIntegrationAboveTheLimitStopsIncreasingEstimates) {
  // Saturated high (+1): F_hat_s must not grow; W_hat must not change in the direction that
  // raises W_hat sigma (W_hat_dot sigma > 0). Decreasing moves pass.
  NinaOutput<double> deepen = Rates(0.5, 2.0, 3.0);  // sigma > 0: both raise the output
  HoldNinaIntegration(+1, &deepen);
  EXPECT_EQ(deepen.fs_hat_dot, 0.0);
  EXPECT_EQ(deepen.w_hat_dot, 0.0);

  NinaOutput<double> relieve = Rates(0.5, -2.0, -3.0);  // both lower the output
  HoldNinaIntegration(+1, &relieve);
  EXPECT_EQ(relieve.fs_hat_dot, -3.0);
  EXPECT_EQ(relieve.w_hat_dot, -2.0);

  // With sigma < 0 a growing W_hat lowers the output: allowed.
  NinaOutput<double> negative_sigma = Rates(-0.5, 2.0, 3.0);
  HoldNinaIntegration(+1, &negative_sigma);
  EXPECT_EQ(negative_sigma.w_hat_dot, 2.0);
  EXPECT_EQ(negative_sigma.fs_hat_dot, 0.0);
}

TEST(NinaLawTest, HoldIntegrationBelowTheLimitStopsDecreasingEstimates) {
  NinaOutput<double> deepen = Rates(-0.5, 2.0, -3.0);  // sigma < 0, W_hat_dot sigma < 0
  HoldNinaIntegration(-1, &deepen);
  EXPECT_EQ(deepen.fs_hat_dot, 0.0);
  EXPECT_EQ(deepen.w_hat_dot, 0.0);

  NinaOutput<double> relieve = Rates(-0.5, -2.0, 3.0);
  HoldNinaIntegration(-1, &relieve);
  EXPECT_EQ(relieve.fs_hat_dot, 3.0);
  EXPECT_EQ(relieve.w_hat_dot, -2.0);

  NinaOutput<double> positive_sigma = Rates(0.5, -2.0, 3.0);  // W_hat_dot sigma < 0: deepens
  HoldNinaIntegration(-1, &positive_sigma);
  EXPECT_EQ(positive_sigma.w_hat_dot, 0.0);
  EXPECT_EQ(positive_sigma.fs_hat_dot, 3.0);
}

// --- NinaSide ---------------------------------------------------------------------------------

NinaSide TwoJointSide(std::vector<double> limits, bool conditional) {
  NinaSubsystem s;
  s.gains = HandGains();
  return NinaSide({s, s}, std::move(limits), conditional);
}

SideSignals<double> Signals(double e0, double e0_dot, double e1, double e1_dot) {
  // position and velocity chosen so that e = ref - position.
  SideSignals<double> in;
  in.ref.resize(2);
  in.ref_dot.resize(2);
  in.ref_ddot.setZero(2);
  in.position.resize(2);
  in.velocity.resize(2);
  in.ref << 1.0, -1.0;
  in.ref_dot << 0.5, 0.25;
  in.position << 1.0 - e0, -1.0 - e1;
  in.velocity << 0.5 - e0_dot, 0.25 - e1_dot;
  return in;
}

TEST(NinaSideTest, TorqueLimitClipsAndReportsSaturationDirection) {
  // Joint 0: the hand case above (tau = 1.35) with limit 1: clipped to +1, direction +1.
  // Joint 1: e = -0.2, e_dot = 0, estimates (2, 0.3): tau = -1.99090909 with limit 1.5:
  //          clipped to -1.5, direction -1.
  const NinaSide side = TwoJointSide({1.0, 1.5}, true);
  ASSERT_EQ(side.num_states(), 4);
  const double state[4] = {1.5, -0.4, 2.0, 0.3};  // [W_hat_0, Fs_hat_0, W_hat_1, Fs_hat_1]
  double state_dot[4] = {-9, -9, -9, -9};
  SideResult<double> out;
  side.Evaluate(Signals(0.2, -0.1, -0.2, 0.0), state, &out, state_dot);

  EXPECT_NEAR(out.error[0], 0.2, 1e-15);
  EXPECT_NEAR(out.xi[0], 0.5, 1e-15);
  EXPECT_NEAR(out.raw_torque[0], 1.35, 1e-14);
  EXPECT_EQ(out.torque[0], 1.0);
  EXPECT_EQ(out.saturation[0], 1);
  EXPECT_NEAR(out.f_hat[0], 0.35, 1e-15);
  EXPECT_EQ(out.w_hat[0], 1.5);
  EXPECT_EQ(out.fs_hat[0], -0.4);
  // Both estimates would raise the output further: held.
  EXPECT_EQ(state_dot[kNinaStateCount * 0 + kWHat], 0.0);
  EXPECT_EQ(state_dot[kNinaStateCount * 0 + kFsHat], 0.0);

  EXPECT_NEAR(out.raw_torque[1], -1.2 + 0.3 - 12.0 / 11.0, 1e-14);
  EXPECT_EQ(out.torque[1], -1.5);
  EXPECT_EQ(out.saturation[1], -1);
  // F_hat_s_dot = -6.0108 deepens the negative saturation: held. W_hat_dot = 3.2007 with
  // sigma < 0 lowers the output too (W_hat_dot sigma < 0): held.
  EXPECT_EQ(state_dot[kNinaStateCount * 1 + kFsHat], 0.0);
  EXPECT_EQ(state_dot[kNinaStateCount * 1 + kWHat], 0.0);
}

TEST(NinaSideTest, WithoutConditionalIntegrationSaturatedEstimatesKeepIntegrating) {
  const NinaSide side = TwoJointSide({1.0, 1.5}, false);
  const double state[4] = {1.5, -0.4, 2.0, 0.3};
  double state_dot[4] = {};
  SideResult<double> out;
  side.Evaluate(Signals(0.2, -0.1, -0.2, 0.0), state, &out, state_dot);
  EXPECT_EQ(out.torque[0], 1.0);       // still clipped
  EXPECT_EQ(out.saturation[0], 1);     // and reported
  EXPECT_NEAR(state_dot[0], 2.4625, 1e-14);
  EXPECT_NEAR(state_dot[1], 5.01, 1e-14);
  EXPECT_NEAR(state_dot[2], -0.072 + 36.0 / 11.0, 1e-14);
  EXPECT_NEAR(state_dot[3], -6.0108, 1e-14);
}

TEST(NinaSideTest, NoLimitOrInsideTheLimitPassesTheLawOutput) {
  const double state[4] = {1.5, -0.4, 2.0, 0.3};
  for (const std::vector<double>& limits :
       {std::vector<double>{0.0, 0.0}, std::vector<double>{10.0, 10.0}, std::vector<double>{},
        std::vector<double>{std::numeric_limits<double>::infinity(), 0.0}}) {
    const NinaSide side = TwoJointSide(limits, true);
    double state_dot[4] = {};
    SideResult<double> out;
    side.Evaluate(Signals(0.2, -0.1, -0.2, 0.0), state, &out, state_dot);
    EXPECT_NEAR(out.torque[0], 1.35, 1e-14);
    EXPECT_EQ(out.saturation[0], 0);
    EXPECT_EQ(out.saturation[1], 0);
    EXPECT_EQ(out.torque[1], out.raw_torque[1]);
    EXPECT_NEAR(state_dot[0], 2.4625, 1e-14);
    EXPECT_NEAR(state_dot[1], 5.01, 1e-14);
  }
}

TEST(NinaSideTest, InitialStateComesFromTheConfig) {
  NinaSubsystem a, b;
  a.w_hat0 = 0.25;
  a.fs_hat0 = -1.5;
  b.w_hat0 = 3.0;
  b.fs_hat0 = 4.0;
  const NinaSide side({a, b}, {}, true);
  double state[4] = {};
  side.InitialState(SideSignals<double>{}, state);
  EXPECT_EQ(state[0], 0.25);
  EXPECT_EQ(state[1], -1.5);
  EXPECT_EQ(state[2], 3.0);
  EXPECT_EQ(state[3], 4.0);
}

}  // namespace
}  // namespace ninatune::controllers
