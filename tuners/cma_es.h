// CMA-ES (Hansen's covariance matrix adaptation evolution strategy, the (mu/mu_w, lambda)
// variant of "The CMA Evolution Strategy: A Tutorial", arXiv:1604.00772, with its default
// parameters, active CMA with negative weights included) as an ask/tell object, for the tuner's
// global stage (tuner.h).
//
// The search runs in the unit cube: the caller maps its box onto [0, 1]^n. Samples outside
// the cube are drawn again (up to a limit, as the python `cmaes` library does) and then clamped
// onto it (the update uses the clamped points, so the distribution follows what was evaluated).
// Fitness: lower is better; only the order of a generation's values matters (ties keep the order of
// Ask), so a penalised cost ranks infeasible points.
//
// Determinism: the normals come from SplitMix64 seeded with `seed`; the eigendecomposition
// is Eigen's SelfAdjointEigenSolver on the calling thread. Same seed, same points.
// Thread safety: one object per search, not shared.
#pragma once

#include <Eigen/Dense>
#include <cstdint>
#include <vector>

#include "tuners/split_mix64.h"

namespace ninatune::tuners {

class CmaEs {
 public:
  // `mean` in [0, 1]^n; `sigma` the initial step (fraction of the cube's side);
  // `population` lambda (0 = the default 4 + floor(3 ln n)); `scales` (empty = all 1) the
  // initial standard deviation of each coordinate relative to `sigma` (C_0 = diag(scales^2));
  // a sample outside the cube is drawn again up to `max_resamples` times, then clamped.
  CmaEs(const std::vector<double>& mean, double sigma, int population, std::uint64_t seed,
        const std::vector<double>& scales = {}, int max_resamples = 0);

  int population() const { return lambda_; }
  double sigma() const { return sigma_; }
  // The search distribution's standard deviation of each coordinate, sigma sqrt(C_ii).
  std::vector<double> StandardDeviations() const;
  // The search distribution's mean, in [0, 1]^n up to the clamping of the samples.
  std::vector<double> Mean() const { return {mean_.data(), mean_.data() + n_}; }
  // The next generation: `population()` points in [0, 1]^n.
  std::vector<std::vector<double>> Ask();
  // Fitness of the points of the last Ask, in their order (as many as were asked).
  void Tell(const std::vector<double>& fitness);

 private:
  int n_, lambda_, mu_;
  Eigen::VectorXd weights_;
  double mueff_, cc_, cs_, c1_, cmu_, damps_, chi_n_;
  Eigen::VectorXd mean_, pc_, ps_, d_;
  Eigen::MatrixXd c_, b_;
  double sigma_;
  int max_resamples_;
  int generation_ = 0;
  SplitMix64 rng_;
  std::vector<Eigen::VectorXd> asked_;
};

}  // namespace ninatune::tuners
