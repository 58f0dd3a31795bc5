// Theorem-2 unit (tuners/theorem2_bound.h) against hand-computed cases.
#include "tuners/theorem2_bound.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace ninatune::tuners {
namespace {

std::vector<double> Grid(int n, double step) {
  std::vector<double> t(n);
  for (int i = 0; i < n; ++i) t[i] = i * step;
  return t;
}

controllers::NinaGains<double> Gains(double theta_s, double k, double a, double b) {
  controllers::NinaGains<double> g;
  g.theta_s = theta_s;
  g.K = k;
  g.A = a;
  g.B = b;
  g.Lambda = 5.0;
  return g;
}

TEST(Theorem2BoundsTest, ConstantNonlinearityIsAllSteady) {
  const std::vector<double> t = Grid(100, 0.01);  // 1 s, ten windows of 0.1 s
  const std::vector<double> f(100, -3.5);
  const NonlinearityBounds b = EstimateNonlinearityBounds(t, f, {0.1, 1.0});
  EXPECT_DOUBLE_EQ(b.steady, 3.5);
  EXPECT_DOUBLE_EQ(b.alternating, 0.0);
}

TEST(Theorem2BoundsTest, ZeroMeanAlternationIsAllAlternating) {
  const std::vector<double> t = Grid(100, 0.01);
  std::vector<double> f(100);
  for (int i = 0; i < 100; ++i) f[i] = i % 2 == 0 ? 2.0 : -2.0;  // 10 samples a window: mean 0
  const NonlinearityBounds b = EstimateNonlinearityBounds(t, f, {0.1, 1.0});
  EXPECT_NEAR(b.steady, 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(b.alternating, 2.0);
}

TEST(Theorem2BoundsTest, WindowMeansAndDeviationsByHand) {
  // Two windows of 10 samples: the first all 1 except one 3 (mean 1.2, deviation 1.8), the
  // second all 4 (mean 4, deviation 0). F_s = 4, W_s = 1.8; times a safety factor of 1.5.
  const std::vector<double> t = Grid(20, 0.01);
  std::vector<double> f(20, 1.0);
  f[3] = 3.0;
  for (int i = 10; i < 20; ++i) f[i] = 4.0;
  const NonlinearityBounds b = EstimateNonlinearityBounds(t, f, {0.1, 1.5});
  EXPECT_DOUBLE_EQ(b.steady, 1.5 * 4.0);
  EXPECT_NEAR(b.alternating, 1.5 * 1.8, 1e-12);
}

TEST(Theorem2BoundsTest, ShortTrailingWindowIsMergedIntoThePreviousOne) {
  // 11 samples 0..0.10: the last sample alone would be a window with mean 10 and no
  // deviation; merged, the window mean is 10/11 and the deviation 10 - 10/11.
  const std::vector<double> t = Grid(11, 0.01);
  std::vector<double> f(11, 0.0);
  f[10] = 10.0;
  const NonlinearityBounds b = EstimateNonlinearityBounds(t, f, {0.1, 1.0});
  EXPECT_NEAR(b.steady, 10.0 / 11.0, 1e-12);
  EXPECT_NEAR(b.alternating, 10.0 - 10.0 / 11.0, 1e-12);
}

TEST(Theorem2BoundsTest, NonFiniteSampleMakesTheBoundsInfinite) {
  const std::vector<double> t = Grid(10, 0.01);
  std::vector<double> f(10, 1.0);
  f[4] = std::numeric_limits<double>::quiet_NaN();
  const NonlinearityBounds b = EstimateNonlinearityBounds(t, f, {0.1, 1.0});
  EXPECT_TRUE(std::isinf(b.steady));
  EXPECT_TRUE(std::isinf(b.alternating));
  EXPECT_FALSE(CheckTheorem2(Gains(1.0, 100.0, 1.0, 1.0), b, 0.0).holds);
}

TEST(Theorem2BoundsTest, EmptyTraceGivesZeroAndMergeKeepsTheLargest) {
  const NonlinearityBounds b = EstimateNonlinearityBounds({}, {}, {});
  EXPECT_EQ(b.steady, 0.0);
  EXPECT_EQ(b.alternating, 0.0);
  const NonlinearityBounds m = MergeBounds({1.0, 5.0}, {3.0, 2.0});
  EXPECT_EQ(m.steady, 3.0);
  EXPECT_EQ(m.alternating, 5.0);
}

TEST(Theorem2CheckTest, KMinMarginAndBoundByHand) {
  // A = 1, B = 1000, W = 30, F = 40: K_min = (900 + 1600) / 4000 = 0.625; K = 5 gives
  // G = 4.375 and |xi| <= sqrt(30 * 6 / 4.375).
  const Theorem2Check c = CheckTheorem2(Gains(6.0, 5.0, 1.0, 1000.0), {40.0, 30.0}, 0.1);
  EXPECT_DOUBLE_EQ(c.k_min, 0.625);
  EXPECT_DOUBLE_EQ(c.margin, 4.375);
  EXPECT_DOUBLE_EQ(c.ultimate_xi_bound, std::sqrt(30.0 * 6.0 / 4.375));
  EXPECT_TRUE(c.holds);
  EXPECT_DOUBLE_EQ(c.constraint, (1.1 * 0.625 - 5.0) / 5.0);
  EXPECT_LT(c.constraint, 0.0);
}

TEST(Theorem2CheckTest, RequiredMarginIsEnforced) {
  // K = 1.05 K_min: the bound exists (G > 0) but the 10 % margin is not met.
  const double k_min = 0.625;
  const Theorem2Check c = CheckTheorem2(Gains(6.0, 1.05 * k_min, 1.0, 1000.0), {40.0, 30.0}, 0.1);
  EXPECT_GT(c.margin, 0.0);
  EXPECT_TRUE(std::isfinite(c.ultimate_xi_bound));
  EXPECT_FALSE(c.holds);
  EXPECT_GT(c.constraint, 0.0);
  EXPECT_TRUE(CheckTheorem2(Gains(6.0, 1.05 * k_min, 1.0, 1000.0), {40.0, 30.0}, 0.0).holds);
}

TEST(Theorem2CheckTest, KBelowKMinHasNoBound) {
  const Theorem2Check c = CheckTheorem2(Gains(6.0, 0.5, 1.0, 1000.0), {40.0, 30.0}, 0.0);
  EXPECT_LT(c.margin, 0.0);
  EXPECT_TRUE(std::isinf(c.ultimate_xi_bound));
  EXPECT_FALSE(c.holds);
}

TEST(Theorem2CheckTest, ZeroAdaptationGainAndZeroLeakage) {
  const Theorem2Check no_b = CheckTheorem2(Gains(1.0, 10.0, 1.0, 0.0), {1.0, 1.0}, 0.0);
  EXPECT_TRUE(std::isinf(no_b.k_min));
  EXPECT_FALSE(no_b.holds);
  EXPECT_GT(no_b.constraint, 0.0);
  const Theorem2Check no_a = CheckTheorem2(Gains(2.0, 10.0, 0.0, 5.0), {3.0, 4.0}, 0.5);
  EXPECT_EQ(no_a.k_min, 0.0);
  EXPECT_TRUE(no_a.holds);
  EXPECT_DOUBLE_EQ(no_a.ultimate_xi_bound, std::sqrt(4.0 * 2.0 / 10.0));
}

}  // namespace
}  // namespace ninatune::tuners
