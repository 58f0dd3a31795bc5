// The CMA-ES stage with restarts (tuners/search_cmaes.h): a run restarts exactly when its best
// has not improved for `stall` generations, from the best point so far, with the population
// grown; never without room in the budget for one generation (the rest may stay unused);
// without restarts it is plain CMA-ES point for point; and the best it reports is the best
// point it was told.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "tuners/cma_es.h"
#include "tuners/search_cmaes.h"

namespace ninatune::tuners {
namespace {

double Sphere(const std::vector<double>& x) {
  double f = 0.0;
  for (const double v : x) f += (v - 0.3) * (v - 0.3);
  return f;
}

CmaesRunSettings Settings(int restarts, int stall, int growth) {
  CmaesRunSettings s;
  s.mean = {0.5, 0.5, 0.5};
  s.sigma = 0.2;
  s.population = 6;
  s.seed = 11;
  s.restarts = restarts;
  s.stall = stall;
  s.growth = growth;
  return s;
}

// A plateau: one generation finds a value, then nothing improves on it. The run must restart
// after exactly `stall` generations without improvement, from that best point, with the
// population times `growth`.
TEST(RestartingCmaEsTest, RestartsFromTheBestPointAfterStallGenerationsWithoutImprovement) {
  RestartingCmaEs cma(Settings(1, 3, 2));
  std::vector<std::vector<double>> first = cma.Ask();
  std::vector<double> fitness(first.size(), 5.0);
  fitness[2] = 1.0;  // the best of all, never beaten
  EXPECT_FALSE(cma.Tell(fitness, 1000));
  EXPECT_EQ(cma.best_x(), first[2]);
  EXPECT_EQ(cma.best_fitness(), 1.0);
  for (int g = 1; g <= 3; ++g) {
    EXPECT_EQ(cma.restarts_done(), 0);
    const std::vector<std::vector<double>> xs = cma.Ask();
    const bool restarted = cma.Tell(std::vector<double>(xs.size(), 2.0), 1000);
    EXPECT_EQ(restarted, g == 3) << "generation " << g << " without improvement";
  }
  EXPECT_EQ(cma.restarts_done(), 1);
  EXPECT_EQ(cma.population(), 12);
  EXPECT_EQ(cma.Mean(), first[2]);
  EXPECT_EQ(cma.generations_without_improvement(), 0);
  // The best survives the restart; no restarts are left, so the plateau goes on in this run.
  for (int g = 0; g < 6; ++g) {
    const std::vector<std::vector<double>> xs = cma.Ask();
    EXPECT_EQ(xs.size(), 12u);
    EXPECT_FALSE(cma.Tell(std::vector<double>(xs.size(), 2.0), 1000));
  }
  EXPECT_EQ(cma.restarts_done(), 1);
  EXPECT_EQ(cma.best_x(), first[2]);
}

// A stalled run does not restart when the next run's first generation does not fit into the
// remaining budget (no evaluation is left unused); it goes on as it was.
TEST(RestartingCmaEsTest, NoRestartWithoutRoomForOneGeneration) {
  RestartingCmaEs cma(Settings(2, 1, 2));
  cma.Ask();
  EXPECT_FALSE(cma.Tell(std::vector<double>(6, 1.0), 100));
  cma.Ask();
  EXPECT_FALSE(cma.Tell(std::vector<double>(6, 1.0), 11));  // stalled; 12 points needed
  EXPECT_EQ(cma.restarts_done(), 0);
  EXPECT_EQ(cma.population(), 6);
  cma.Ask();
  EXPECT_TRUE(cma.Tell(std::vector<double>(6, 1.0), 12));
  EXPECT_EQ(cma.population(), 12);
}

// On a sphere every run keeps improving: no restart, and the points are those of plain
// CMA-ES with the same seed, so the option changes nothing where nothing stalls.
TEST(RestartingCmaEsTest, AnImprovingRunIsPlainCmaEsPointForPoint) {
  RestartingCmaEs restarting(Settings(3, 8, 2));
  CmaEs plain({0.5, 0.5, 0.5}, 0.2, 6, 11);
  double best = INFINITY;
  for (int g = 0; g < 40; ++g) {
    const std::vector<std::vector<double>> xs = restarting.Ask();
    ASSERT_EQ(xs, plain.Ask()) << "generation " << g;
    std::vector<double> fitness;
    for (const std::vector<double>& x : xs) fitness.push_back(Sphere(x));
    best = std::min(best, *std::min_element(fitness.begin(), fitness.end()));
    EXPECT_FALSE(restarting.Tell(fitness, 1000));
    plain.Tell(fitness);
  }
  EXPECT_EQ(restarting.restarts_done(), 0);
  EXPECT_EQ(restarting.best_fitness(), best);
  EXPECT_LT(best, 1e-6);
}

// Two basins: a broad one whose floor (value 1) CMA-ES at a small step settles in, and a
// narrow deeper one (value 0) at the far corner. Restarts are the only way out; each run
// reports its best, and the overall best is the lowest value any run was told, whatever the
// run that found it.
double TwoBasins(const std::vector<double>& x) {
  double broad = 0.0, narrow = 0.0;
  for (const double v : x) {
    broad += (v - 0.3) * (v - 0.3);
    narrow += (v - 0.9) * (v - 0.9);
  }
  return std::min(1.0 + broad, 50.0 * narrow);
}

TEST(RestartingCmaEsTest, TheBestIsTheLowestValueOfEveryRunAndIsNeverLost) {
  CmaesRunSettings s = Settings(4, 4, 2);
  s.sigma = 0.05;
  RestartingCmaEs cma(s);
  double lowest = INFINITY;
  std::vector<double> lowest_x;
  int restarts = 0;
  for (int g = 0; g < 80; ++g) {
    const std::vector<std::vector<double>> xs = cma.Ask();
    std::vector<double> fitness;
    for (const std::vector<double>& x : xs) {
      fitness.push_back(TwoBasins(x));
      if (fitness.back() < lowest) {
        lowest = fitness.back();
        lowest_x = x;
      }
    }
    restarts += cma.Tell(fitness, 1000);
    EXPECT_EQ(cma.best_fitness(), lowest);
    EXPECT_EQ(cma.best_x(), lowest_x);
  }
  EXPECT_GE(restarts, 1) << "the run settles on the broad floor and must stall";
  EXPECT_EQ(restarts, cma.restarts_done());
}

TEST(RestartingCmaEsTest, RefusesBadSettings) {
  EXPECT_THROW(RestartingCmaEs(Settings(-1, 3, 1)), std::invalid_argument);
  EXPECT_THROW(RestartingCmaEs(Settings(1, -1, 1)), std::invalid_argument);
  EXPECT_THROW(RestartingCmaEs(Settings(1, 3, 0)), std::invalid_argument);
  EXPECT_THROW(RestartingCmaEs(Settings(1, 0, 1)), std::invalid_argument);
  EXPECT_THROW(RestartingCmaEs(Settings(1, 3, kMaxCmaesGrowth + 1)), std::invalid_argument);
  EXPECT_THROW(RestartingCmaEs(Settings(1, 3, 1000000000)), std::invalid_argument);
  RestartingCmaEs cma(Settings(1, 3, 1));
  cma.Ask();
  EXPECT_THROW(cma.Tell({1.0}, 10), std::invalid_argument);
}

// A search that has seen no finite value (every point failed: +inf or NaN) has no best point
// to restart from: the stalled run goes on, and restarts once a finite value was told.
TEST(RestartingCmaEsTest, NoRestartBeforeAFiniteValueWasTold) {
  RestartingCmaEs cma(Settings(1, 1, 2));
  for (int g = 0; g < 4; ++g) {
    const std::vector<std::vector<double>> xs = cma.Ask();
    std::vector<double> fitness(xs.size(), INFINITY);
    fitness[1] = NAN;
    EXPECT_FALSE(cma.Tell(fitness, 1000)) << "generation " << g;
  }
  EXPECT_EQ(cma.restarts_done(), 0);
  EXPECT_TRUE(cma.best_x().empty());
  std::vector<std::vector<double>> xs = cma.Ask();
  std::vector<double> fitness(xs.size(), INFINITY);
  fitness[3] = 2.0;
  EXPECT_FALSE(cma.Tell(fitness, 1000));  // an improvement, not a stall
  xs = cma.Ask();
  EXPECT_TRUE(cma.Tell(std::vector<double>(xs.size(), INFINITY), 1000));
  EXPECT_EQ(cma.population(), 12);
  EXPECT_EQ(cma.best_fitness(), 2.0);
}

// The exact rule for the budget: a restart needs room for one generation of the grown
// population; what is left after the stage's last whole generation stays unused. With 18
// evaluations left, population 6 and growth 2 the restart happens, its first generation
// takes 12, and the 6 left are fewer than a generation of 12.
TEST(RestartingCmaEsTest, RestartWithRoomForOneGrownGenerationLeavesTheRestUnused) {
  RestartingCmaEs cma(Settings(1, 1, 2));
  cma.Ask();
  EXPECT_FALSE(cma.Tell(std::vector<double>(6, 1.0), 100));
  cma.Ask();
  EXPECT_TRUE(cma.Tell(std::vector<double>(6, 1.0), 18));
  EXPECT_EQ(cma.Ask().size(), 12u);
  EXPECT_GT(cma.population(), 18 - 12);
}

}  // namespace
}  // namespace ninatune::tuners
