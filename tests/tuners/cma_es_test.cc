// CMA-ES (tuners/cma_es.h): it converges on functions whose minimum is known, stays inside
// the unit cube, ranks by order only, and the same seed gives the same points.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "tuners/cma_es.h"

namespace ninatune::tuners {
namespace {

// An ill-conditioned ellipsoid (axis scales 1 .. 1e3) with its minimum 0 at 0.3 in every
// coordinate, inside the cube.
double Ellipsoid(const std::vector<double>& x) {
  double f = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double scale = std::pow(1e3, static_cast<double>(i) / (x.size() - 1));
    f += scale * scale * (x[i] - 0.3) * (x[i] - 0.3);
  }
  return f;
}

double Minimise(CmaEs* cma, int generations, double (*f)(const std::vector<double>&)) {
  double best = INFINITY;
  for (int g = 0; g < generations; ++g) {
    std::vector<double> fitness;
    for (const std::vector<double>& x : cma->Ask()) {
      for (const double v : x) {
        EXPECT_GE(v, 0.0);
        EXPECT_LE(v, 1.0);
      }
      fitness.push_back(f(x));
      best = std::min(best, fitness.back());
    }
    cma->Tell(fitness);
  }
  return best;
}

TEST(CmaEsTest, ConvergesOnAnIllConditionedEllipsoid) {
  CmaEs cma(std::vector<double>(6, 0.8), 0.2, 0, 1);
  EXPECT_EQ(cma.population(), 4 + 5);  // 4 + floor(3 ln 6)
  const double start = Ellipsoid(std::vector<double>(6, 0.8));
  const double best = Minimise(&cma, 400, &Ellipsoid);
  EXPECT_LT(best, 1e-8 * start);
}

// The 10-D ellipsoid of condition 1e6 (axis scales 1 .. 1e3) from the cube's centre, with the
// tuner's population and step, over 3000 evaluations: the python `cmaes` library (0.9, which
// Optuna's CmaEsSampler drives) reaches a median of 1.0e-3 over seeds 1-11 there. Without the
// negative weights of active CMA (the tutorial's default) this implementation's median over
// seeds 1-5 was 0.31 (per seed 0.31, 0.082, 0.55, 0.0062, 0.71): the covariance learnt the
// ellipsoid's shape too slowly.
TEST(CmaEsTest, LearnsA10DEllipsoidAsFastAsTheReferenceImplementation) {
  std::vector<double> best;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    CmaEs cma(std::vector<double>(10, 0.5), 0.167, 10, seed);
    best.push_back(Minimise(&cma, 300, &Ellipsoid));
  }
  std::sort(best.begin(), best.end());
  EXPECT_LT(best[2], 0.02) << "median of the best values over seeds 1-5";
}

// The minimum on the cube's face (x_0 = 0): clamped samples still lead there.
double Corner(const std::vector<double>& x) {
  double f = x[0];
  for (std::size_t i = 1; i < x.size(); ++i) f += (x[i] - 0.5) * (x[i] - 0.5);
  return f;
}

TEST(CmaEsTest, FindsAMinimumOnTheBoundary) {
  CmaEs cma(std::vector<double>(4, 0.7), 0.2, 8, 5);
  EXPECT_LT(Minimise(&cma, 150, &Corner), 1e-6);
}

TEST(CmaEsTest, SameSeedSamePointsAndOnlyTheOrderMatters) {
  CmaEs a(std::vector<double>(3, 0.5), 0.3, 6, 42);
  CmaEs b(std::vector<double>(3, 0.5), 0.3, 6, 42);
  CmaEs c(std::vector<double>(3, 0.5), 0.3, 6, 43);
  for (int g = 0; g < 5; ++g) {
    const auto xa = a.Ask();
    const auto xb = b.Ask();
    const auto xc = c.Ask();
    EXPECT_EQ(xa, xb);
    EXPECT_NE(xa, xc);
    std::vector<double> fa, fb, fc;
    for (const auto& x : xa) fa.push_back(Ellipsoid(x));
    // A monotone transform of the fitness changes nothing.
    for (const auto& x : xb) fb.push_back(std::sqrt(Ellipsoid(x)) + 7.0);
    for (const auto& x : xc) fc.push_back(Ellipsoid(x));
    a.Tell(fa);
    b.Tell(fb);
    c.Tell(fc);
  }
  EXPECT_EQ(a.Ask(), b.Ask());
  EXPECT_EQ(a.sigma(), b.sigma());
}

// Per-coordinate scales: the first generation spreads sigma * scale_i along coordinate i.
TEST(CmaEsTest, ScalesSetTheInitialSpreadOfEachCoordinate) {
  CmaEs cma({0.5, 0.5}, 0.1, 400, 3, {1.0, 0.1});
  double s0 = 0.0, s1 = 0.0;
  for (const std::vector<double>& x : cma.Ask()) {
    s0 += (x[0] - 0.5) * (x[0] - 0.5);
    s1 += (x[1] - 0.5) * (x[1] - 0.5);
  }
  EXPECT_NEAR(std::sqrt(s0 / 400), 0.1, 0.01);
  EXPECT_NEAR(std::sqrt(s1 / 400), 0.01, 0.001);
}

// The spread the local stage's `step_of: cmaes` takes: sigma sqrt(C_ii), at the start
// sigma times each coordinate's scale.
TEST(CmaEsTest, StandardDeviationsAreSigmaTimesTheRootOfTheDiagonal) {
  CmaEs cma({0.5, 0.5}, 0.1, 8, 3, {1.0, 0.1});
  EXPECT_NEAR(cma.StandardDeviations()[0], 0.1, 1e-15);
  EXPECT_NEAR(cma.StandardDeviations()[1], 0.01, 1e-15);
  // On a sphere centred off the mean, the spread shrinks as the mean closes in.
  for (int g = 0; g < 60; ++g) {
    std::vector<double> f;
    for (const std::vector<double>& x : cma.Ask()) {
      f.push_back((x[0] - 0.3) * (x[0] - 0.3) + (x[1] - 0.6) * (x[1] - 0.6));
    }
    cma.Tell(f);
  }
  EXPECT_LT(cma.StandardDeviations()[0], 0.01);
  EXPECT_GT(cma.StandardDeviations()[0], 0.0);
  EXPECT_LT(cma.StandardDeviations()[1], 0.01);
}

// Near a corner of the cube, clamping puts many samples on its faces; drawing again keeps
// them inside (a point that is feasible once in three draws is never clamped here).
int OnTheFaces(CmaEs* cma) {
  int on = 0;
  for (const std::vector<double>& x : cma->Ask()) {
    for (const double v : x) on += v == 0.0 || v == 1.0;
  }
  return on;
}

TEST(CmaEsTest, ResamplingKeepsSamplesOffTheFaces) {
  CmaEs clamped({0.02, 0.02}, 0.1, 100, 7);
  CmaEs resampled({0.02, 0.02}, 0.1, 100, 7, {}, 100);
  EXPECT_GT(OnTheFaces(&clamped), 40);
  EXPECT_EQ(OnTheFaces(&resampled), 0);
}

TEST(CmaEsTest, RefusesBadArguments) {
  EXPECT_THROW(CmaEs({0.5, 0.5}, 0.2, 0, 1, {1.0}), std::invalid_argument);
  EXPECT_THROW(CmaEs({0.5, 0.5}, 0.2, 0, 1, {1.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(CmaEs({}, 0.2, 0, 1), std::invalid_argument);
  EXPECT_THROW(CmaEs({0.5}, 0.0, 0, 1), std::invalid_argument);
  CmaEs cma({0.5, 0.5}, 0.2, 4, 1);
  cma.Ask();
  EXPECT_THROW(cma.Tell({1.0}), std::invalid_argument);
}

}  // namespace
}  // namespace ninatune::tuners
