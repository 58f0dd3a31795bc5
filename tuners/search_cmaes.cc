#include "tuners/search_cmaes.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace ninatune::tuners {

RestartingCmaEs::RestartingCmaEs(CmaesRunSettings settings) : settings_(std::move(settings)) {
  if (settings_.restarts < 0 || settings_.stall < 1 || settings_.growth < 1 ||
      settings_.growth > kMaxCmaesGrowth) {
    throw std::invalid_argument(
        "RestartingCmaEs: restarts < 0, stall < 1 or growth outside [1, 16]");
  }
  StartRun(settings_.mean, settings_.population);
}

void RestartingCmaEs::StartRun(const std::vector<double>& mean, int population) {
  // The first run draws from the seed itself (a search without restarts is plain CMA-ES,
  // point for point); restart k from the seed moved by k golden-ratio increments.
  const std::uint64_t seed =
      settings_.seed + static_cast<std::uint64_t>(restarts_done_) * 0x9E3779B97F4A7C15ULL;
  run_ = std::make_unique<CmaEs>(mean, settings_.sigma, population, seed, settings_.scales,
                                 settings_.max_resamples);
  stalled_for_ = 0;
  run_best_ = std::numeric_limits<double>::infinity();
}

std::vector<std::vector<double>> RestartingCmaEs::Ask() {
  asked_ = run_->Ask();
  return asked_;
}

bool RestartingCmaEs::Tell(const std::vector<double>& fitness, int remaining) {
  if (fitness.size() != asked_.size()) throw std::invalid_argument("RestartingCmaEs::Tell: size");
  double generation_best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < fitness.size(); ++k) {
    generation_best = std::min(generation_best, fitness[k]);
    if (fitness[k] < best_fitness_) {
      best_fitness_ = fitness[k];
      best_x_ = asked_[k];
    }
  }
  run_->Tell(fitness);
  if (generation_best < run_best_) {
    run_best_ = generation_best;
    stalled_for_ = 0;
  } else {
    ++stalled_for_;
  }
  // In 64 bits: a population times the growth need not fit into an int, and then no budget
  // has room for it.
  const std::int64_t next_population =
      static_cast<std::int64_t>(run_->population()) * settings_.growth;
  // Without a finite value told yet there is no best point to restart from (every point
  // failed): the run goes on until one is found.
  if (best_x_.empty() || stalled_for_ < settings_.stall ||
      restarts_done_ >= settings_.restarts || remaining < next_population) {
    return false;
  }
  ++restarts_done_;
  StartRun(best_x_, static_cast<int>(next_population));
  return true;
}

std::vector<double> ShortestRangeScales(const std::vector<double>& lower,
                                        const std::vector<double>& upper) {
  double shortest = INFINITY;
  for (std::size_t i = 0; i < lower.size(); ++i) shortest = std::min(shortest, upper[i] - lower[i]);
  std::vector<double> scales;
  for (std::size_t i = 0; i < lower.size(); ++i) scales.push_back(shortest / (upper[i] - lower[i]));
  return scales;
}

}  // namespace ninatune::tuners
