// The tuner's CMA-ES stage as one ask/tell object over a sequence of CMA-ES runs (cma_es.h):
// a run that stalls is replaced by a restart from the best point found so far.
//
// Stall: the run's best fitness has not improved (strictly) for `stall` consecutive
// generations. A stalled run with restarts left, and with room in the remaining budget for
// one generation of the next run, is ended, unless no finite fitness has been told yet (no
// best point: the run goes on until one is seen); the next run starts at the best point of
// all the runs so far (lowest fitness, earliest on ties) with the initial step and scales,
// its population `growth` times the previous one (IPOP's increase with growth 2; growth 1
// keeps it), its normals seeded from the seed and the run's number. Without restarts left,
// or without room, the stalled run goes on. The caller spends whole generations only, so
// what is left after the last one that fits stays unused; with growth > 1 a restart can make
// that rest larger (18 left, population 6, growth 2: the restart's first generation takes
// 12 and 6 stay unused, where the stalled run would have spent all 18).
// A restart only moves where the next points are drawn: every point asked is evaluated and
// recorded by the caller, so the search's result (its best evaluated point) can only get
// better or stay.
//
// Points and fitness as in CmaEs: [0, 1]^n, lower is better, only the order of a
// generation's values matters (the tuner passes the penalised cost, so a feasible point
// always beats an infeasible one), except the comparison with the best so far, which uses
// the values themselves.
//
// Determinism: everything follows from the seed and the fitness values. Thread safety: one
// object per search, not shared.
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "tuners/cma_es.h"

namespace ninatune::tuners {

// The largest population factor per restart (`global.growth`): 16 already takes a default
// population of 10 to 2560 after two restarts.
inline constexpr int kMaxCmaesGrowth = 16;

struct CmaesRunSettings {
  std::vector<double> mean{};  // the first run's, in [0, 1]^n
  double sigma = 0.2;          // every run's initial step (fraction of the cube's side)
  int population = 0;          // the first run's lambda (0 = CMA-ES's default)
  std::uint64_t seed = 1;
  std::vector<double> scales{};  // as CmaEs's (empty = all 1)
  int max_resamples = 0;
  int restarts = 0;            // at most this many restarts (0 = one run, plain CMA-ES)
  int stall = 10;              // generations without improvement that end a run (>= 1)
  int growth = 1;              // population factor per restart, 1..kMaxCmaesGrowth
};

class RestartingCmaEs {
 public:
  explicit RestartingCmaEs(CmaesRunSettings settings);

  // The current run's next generation: `population()` points in [0, 1]^n.
  std::vector<std::vector<double>> Ask();
  // Fitness of the points of the last Ask, in their order. `remaining` is the number of
  // evaluations the stage has left after this generation: a restart happens only when the
  // next run's first generation fits into it (the rest after it may be left unused). Returns true when this call started a restart
  // (the next Ask is the new run's).
  bool Tell(const std::vector<double>& fitness, int remaining);

  int population() const { return run_->population(); }
  int restarts_done() const { return restarts_done_; }
  // Generations of the current run since its best last improved.
  int generations_without_improvement() const { return stalled_for_; }
  // The best point of all runs so far and its fitness (empty and +inf before any Tell).
  const std::vector<double>& best_x() const { return best_x_; }
  double best_fitness() const { return best_fitness_; }
  // The current run's standard deviation of each coordinate (CmaEs::StandardDeviations).
  std::vector<double> StandardDeviations() const { return run_->StandardDeviations(); }
  // The current run's mean.
  std::vector<double> Mean() const { return run_->Mean(); }

 private:
  void StartRun(const std::vector<double>& mean, int population);

  CmaesRunSettings settings_;
  std::unique_ptr<CmaEs> run_;
  std::vector<std::vector<double>> asked_;
  int restarts_done_ = 0;
  int stalled_for_ = 0;
  double run_best_ = std::numeric_limits<double>::infinity();
  std::vector<double> best_x_;
  double best_fitness_ = std::numeric_limits<double>::infinity();
};

// `sigma_of: shortest`: per-variable scales of the unit cube that give every coordinate the
// same step in log10 units, sigma times the shortest range (upper - lower, in log10).
std::vector<double> ShortestRangeScales(const std::vector<double>& lower,
                                        const std::vector<double>& upper);

}  // namespace ninatune::tuners
