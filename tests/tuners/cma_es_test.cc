// CMA-ES (tuners/cma_es.h): it converges on functions whose minimum is known, stays inside
// the unit cube, ranks by order only, and the same seed gives the same points.
#include <gtest/gtest.h>

#include <cmath>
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

TEST(CmaEsTest, RefusesBadArguments) {
  EXPECT_THROW(CmaEs({}, 0.2, 0, 1), std::invalid_argument);
  EXPECT_THROW(CmaEs({0.5}, 0.0, 0, 1), std::invalid_argument);
  CmaEs cma({0.5, 0.5}, 0.2, 4, 1);
  cma.Ask();
  EXPECT_THROW(cma.Tell({1.0}), std::invalid_argument);
}

}  // namespace
}  // namespace ninatune::tuners
