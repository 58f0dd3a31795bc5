#include "identification/multi_start.h"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <exception>
#include <limits>
#include <random>
#include <mutex>
#include <stdexcept>
#include <system_error>
#include <thread>

#include "identification/chi_square.h"

namespace ninatune::identification {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// The top 53 bits of the generator as a uniform number in [0, 1): the same on every
// standard library (std::uniform_real_distribution is not).
double Uniform(std::mt19937_64* generator) {
  return static_cast<double>((*generator)() >> 11) * 0x1.0p-53;
}

// True when every free parameter of `a` is within 0.1 of the best's sigma of `best`'s value
// (relative 1e-6 where the best has no finite sigma).
bool SameMinimum(const std::vector<ParameterEstimate>& a, const std::vector<ParameterEstimate>& best) {
  for (std::size_t k = 0; k < best.size(); ++k) {
    if (best[k].fixed) continue;
    const double tolerance = std::isfinite(best[k].sigma) && best[k].sigma > 0.0
                                 ? 0.1 * best[k].sigma
                                 : 1e-6 * std::abs(best[k].value);
    if (!(std::abs(a[k].value - best[k].value) <= tolerance)) return false;
  }
  return true;
}

}  // namespace

StartOutcome OutcomeOf(const std::vector<IdentificationFault>& faults,
                       const std::vector<ParameterEstimate>& parameters, const OutputErrorResult& fit) {
  StartOutcome o;
  o.passed = faults.empty();
  o.outcome = o.passed ? "plant" : FaultKindName(faults.front().kind);
  o.parameters = parameters;
  o.residual_rms_channel = fit.residual_rms_channel;
  o.residual_count_channel = fit.residual_count_channel;
  o.channel_sigma = fit.channel_sigma;
  o.data_noise_sigma = fit.data_noise_sigma;
  o.variance_inflation = fit.variance_inflation;
  return o;
}

void ForEachStart(std::size_t count, int threads, const std::function<const char*(std::size_t)>& fit) {
  const std::size_t wanted =
      threads > 0 ? static_cast<std::size_t>(threads) : std::max(1u, std::thread::hardware_concurrency());
  std::vector<std::exception_ptr> errors(count);
  std::atomic<std::size_t> next{0};
  std::mutex print;
  auto work = [&] {
    for (std::size_t i = next++; i < count; i = next++) {
      try {
        const char* outcome = fit(i);
        const std::lock_guard<std::mutex> lock(print);
        fmt::print(stderr, "identify: start {} of {}: {}\n", i + 1, count, outcome);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (std::size_t t = 1; t < std::min(wanted, count); ++t) {
    try {
      pool.emplace_back(work);
    } catch (const std::system_error&) {
      break;  // no more threads to be had: those there are share the starts
    }
  }
  work();
  for (std::thread& t : pool) t.join();
  for (const std::exception_ptr& e : errors) {
    if (e) std::rethrow_exception(e);
  }
}

std::vector<std::vector<ParameterStart>> DrawStarts(const std::vector<ParameterStart>& base,
                                                    const std::vector<ParameterInfo>& table,
                                                    const StartsSpec& spec) {
  std::vector<std::vector<ParameterStart>> starts(static_cast<std::size_t>(spec.count), base);
  std::mt19937_64 generator(static_cast<std::uint64_t>(spec.seed));
  const double log_factor = std::log(spec.factor);
  for (std::size_t i = 1; i < starts.size(); ++i) {
    for (std::size_t j = 0; j < base.size(); ++j) {
      ParameterStart& s = starts[i][j];
      if (s.fixed || table[j].sign == ParameterSign::kAny) continue;
      double v = base[j].value * std::exp((2.0 * Uniform(&generator) - 1.0) * log_factor);
      v = std::max(v, table[j].start_floor);
      if (s.lower) v = std::max(v, *s.lower);
      if (s.upper) v = std::min(v, *s.upper);
      s.value = v;
      s.below_floor.reset();
    }
  }
  return starts;
}

double CostAtNoiseLevels(const StartOutcome& s, const std::vector<double>& sigma,
                         const std::vector<ParameterStart>& start) {
  double cost = 0.0;
  for (std::size_t c = 0; c < s.residual_rms_channel.size(); ++c) {
    if (!(s.residual_count_channel[c] > 0.0)) continue;
    const double ratio = s.residual_rms_channel[c] / sigma[c];
    cost += 0.5 * s.residual_count_channel[c] * ratio * ratio;
  }
  for (std::size_t j = 0; j < start.size(); ++j) {
    if (!start[j].prior) continue;
    const double r = start[j].prior->Residual(s.parameters[j].value);
    cost += 0.5 * r * r;
  }
  return cost;
}

Satterthwaite SatterthwaiteOf(const std::vector<double>& lambda) {
  if (lambda.empty()) throw std::invalid_argument("Satterthwaite: no eigenvalues");
  double sum = 0.0, sum_squares = 0.0;
  for (const double l : lambda) {
    if (!(std::isfinite(l) && l > 0.0)) {
      throw std::invalid_argument("Satterthwaite: an eigenvalue is not finite and positive");
    }
    sum += l;
    sum_squares += l * l;
  }
  return {sum_squares / sum, sum * sum / sum_squares};
}

StartsDecision DecideStarts(const std::vector<StartOutcome>& outcomes,
                            const std::vector<ParameterStart>& start) {
  StartsDecision d;
  d.records.resize(outcomes.size());
  for (std::size_t i = 0; i < outcomes.size(); ++i) {
    StartRecord& r = d.records[i];
    r.start = static_cast<int>(i);
    r.outcome = outcomes[i].outcome;
    r.statistic = kNan;
    r.objective = outcomes[i].passed
                      ? CostAtNoiseLevels(outcomes[i], outcomes[i].data_noise_sigma, start)
                      : kNan;
    // The first of equal objectives: the same choice at any thread count.
    if (outcomes[i].passed && (d.best < 0 || r.objective < d.records[d.best].objective)) {
      d.best = static_cast<int>(i);
    }
  }
  if (d.best < 0) return d;
  const StartOutcome& best = outcomes[d.best];
  // The lambdas at or below 0 are rounding of directions the covariance does not widen.
  std::vector<double> lambda;
  for (const double l : best.variance_inflation) {
    if (l > 0.0) lambda.push_back(l);
  }
  if (lambda.empty()) return d;  // no covariance: no test, the best alone
  const Satterthwaite s = SatterthwaiteOf(lambda);
  d.scale = s.scale;
  d.dof = s.dof;
  d.threshold = ChiSquareQuantile(0.95, s.dof);
  const double best_cost = CostAtNoiseLevels(best, best.channel_sigma, start);
  for (std::size_t i = 0; i < outcomes.size(); ++i) {
    if (!outcomes[i].passed) continue;
    StartRecord& r = d.records[i];
    // Chosen at the data's levels, a start can be lower at the best's own: no evidence against it.
    const double ratio = 2.0 * (CostAtNoiseLevels(outcomes[i], best.channel_sigma, start) - best_cost);
    r.statistic = std::max(ratio, 0.0) / s.scale;
    r.in_set = r.statistic <= d.threshold;
    r.same_as_best = SameMinimum(outcomes[i].parameters, best.parameters);
  }
  return d;
}

void WidenToStartSet(const std::vector<StartOutcome>& outcomes, StartsDecision* decision,
                     std::vector<ParameterEstimate>* best,
                     std::vector<std::vector<double>>* covariance) {
  for (std::size_t k = 0; k < best->size(); ++k) {
    ParameterEstimate& e = (*best)[k];
    if (e.fixed || !e.identifiable || e.at_zero || !std::isfinite(e.sigma)) continue;
    double lower = e.lower95, upper = e.upper95;
    for (std::size_t i = 0; i < outcomes.size(); ++i) {
      // The best's own minimum, reached from another start, differs by the solver's tolerance.
      const StartRecord& r = decision->records[i];
      if (!r.in_set || r.same_as_best || static_cast<int>(i) == decision->best) continue;
      const ParameterEstimate& other = outcomes[i].parameters[k];
      const bool interval = std::isfinite(other.lower95) && std::isfinite(other.upper95);
      lower = std::min(lower, interval ? std::min(other.lower95, other.value) : other.value);
      upper = std::max(upper, interval ? std::max(other.upper95, other.value) : other.value);
    }
    if (!(lower < e.lower95) && !(upper > e.upper95)) continue;
    const double factor =
        std::max((upper - e.value) / (e.upper95 - e.value), (e.value - lower) / (e.value - e.lower95));
    decision->widened.push_back(e.name);
    decision->widened_lower.push_back(lower);
    decision->widened_upper.push_back(upper);
    decision->widening.push_back(factor);
    e.lower95 = lower;
    e.upper95 = upper;
    e.sigma *= factor;
    if (covariance->empty()) continue;
    for (std::size_t m = 0; m < covariance->size(); ++m) {
      (*covariance)[k][m] *= factor;
      (*covariance)[m][k] *= factor;
    }
  }
}

}  // namespace ninatune::identification
