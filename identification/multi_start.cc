#include "identification/multi_start.h"

#include <Eigen/Dense>
#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <exception>
#include <limits>
#include <mutex>
#include <random>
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

// True when `a` is the best's own minimum: within its one-sigma ellipsoid over the free
// parameters with a finite sigma (multi_start.h), or without a covariance every such
// parameter within 0.1 of its sigma.
bool SameMinimum(const std::vector<ParameterEstimate>& a, const StartOutcome& best) {
  std::vector<std::size_t> free;
  for (std::size_t k = 0; k < best.parameters.size(); ++k) {
    const ParameterEstimate& e = best.parameters[k];
    if (!e.fixed && std::isfinite(e.sigma) && e.sigma > 0.0) free.push_back(k);
  }
  const Eigen::Index n = static_cast<Eigen::Index>(free.size());
  if (n == 0) return true;  // nothing free with a sigma: no parameter tells them apart
  Eigen::VectorXd d(n);
  for (Eigen::Index i = 0; i < n; ++i) d[i] = a[free[i]].value - best.parameters[free[i]].value;
  const std::vector<std::vector<double>>& cov = best.covariance;
  if (cov.size() < best.parameters.size()) {
    for (Eigen::Index i = 0; i < n; ++i) {
      if (!(std::abs(d[i]) <= 0.1 * best.parameters[free[i]].sigma)) return false;
    }
    return true;
  }
  Eigen::MatrixXd sigma(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) sigma(i, j) = cov[free[i]][free[j]];
  }
  // Scaled to unit diagonal (the parameters' scales span decades), then pseudo-inverted.
  const Eigen::VectorXd scale = sigma.diagonal().cwiseMax(1e-300).cwiseSqrt();
  const Eigen::MatrixXd r = scale.cwiseInverse().asDiagonal() * sigma * scale.cwiseInverse().asDiagonal();
  const Eigen::VectorXd u = scale.cwiseInverse().asDiagonal() * d;
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(0.5 * (r + r.transpose()));
  const double largest = eig.eigenvalues().maxCoeff();
  const Eigen::VectorXd projected = eig.eigenvectors().transpose() * u;
  double distance = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double l = eig.eigenvalues()[i];
    if (l > 1e-12 * largest) distance += projected[i] * projected[i] / l;
  }
  return distance <= 1.0;
}

// The passing start of the lowest cost at `sigma` (the first of equal ones), -1 for none.
int LowestCost(const std::vector<StartOutcome>& outcomes, const std::vector<double>& sigma,
               const std::vector<ParameterStart>& start) {
  int best = -1;
  double lowest = INFINITY;
  for (std::size_t i = 0; i < outcomes.size(); ++i) {
    if (!outcomes[i].passed) continue;
    const double cost = CostAtNoiseLevels(outcomes[i], sigma, start);
    if (!std::isfinite(cost)) continue;
    if (best < 0 || cost < lowest) best = static_cast<int>(i), lowest = cost;
  }
  return best;
}

// Each passing start's statistic against d->best, whether it is in the set and whether it is
// the best's own minimum; the test's scale, degrees of freedom and threshold.
void TestAgainstBest(const std::vector<StartOutcome>& outcomes, const std::vector<ParameterStart>& start,
                     StartsDecision* d) {
  const StartOutcome& best = outcomes[static_cast<std::size_t>(d->best)];
  d->scale = d->dof = d->threshold = 0.0;
  for (StartRecord& r : d->records) r.statistic = kNan, r.in_set = r.same_as_best = false;
  // The lambdas at or below 0 are rounding of directions the covariance does not widen.
  std::vector<double> lambda;
  for (const double l : best.variance_inflation) {
    if (l > 0.0) lambda.push_back(l);
  }
  if (lambda.empty()) return;  // no covariance: no test, the best alone
  const Satterthwaite s = SatterthwaiteOf(lambda);
  d->scale = s.scale;
  d->dof = s.dof;
  d->threshold = ChiSquareQuantile(0.95, s.dof);
  const double best_cost = CostAtNoiseLevels(best, best.channel_sigma, start);
  for (std::size_t i = 0; i < outcomes.size(); ++i) {
    if (!outcomes[i].passed) continue;
    StartRecord& r = d->records[i];
    // Below 0 only within the solver's tolerance or after a cycle of the re-picks: no
    // evidence against the start.
    const double ratio = 2.0 * (CostAtNoiseLevels(outcomes[i], best.channel_sigma, start) - best_cost);
    r.statistic = std::max(ratio, 0.0) / s.scale;
    r.in_set = r.statistic <= d->threshold;
    r.same_as_best = SameMinimum(outcomes[i].parameters, best);
  }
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
  o.join_defect_squares = fit.join_defect_squares;
  o.join_sigma_channel = fit.join_sigma_channel;
  o.join_sigma_factor = fit.join_sigma_factor;
  o.covariance = fit.covariance;
  return o;
}

void ForEachStart(std::size_t count, int threads, const std::function<const char*(std::size_t)>& fit,
                  const char* what) {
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
        fmt::print(stderr, "identify: {} {} of {}: {}\n", what, i + 1, count, outcome);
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
      if (s.fixed || (table[j].sign == ParameterSign::kAny && !table[j].drawn_signed)) continue;
      const double u = 2.0 * Uniform(&generator) - 1.0;
      double v = table[j].drawn_signed ? base[j].value + std::abs(base[j].value) * (spec.factor - 1.0) * u
                                       : base[j].value * std::exp(u * log_factor);
      if (!table[j].drawn_signed) v = std::max(v, table[j].start_floor);  // 0: no floor, not a bound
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
  for (std::size_t i = 0; i < s.join_defect_squares.size(); ++i) {
    const double level = s.join_sigma_factor[i] * sigma[static_cast<std::size_t>(s.join_sigma_channel[i])];
    cost += 0.5 * s.join_defect_squares[i] / (level * level);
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
  }
  d.best = outcomes.empty() ? -1 : LowestCost(outcomes, outcomes.front().data_noise_sigma, start);
  if (d.best < 0) return d;
  // Until the best is the lowest at its own weights (a cycle ends after one pass per start).
  for (std::size_t pass = 0; pass < outcomes.size(); ++pass) {
    const int next = LowestCost(outcomes, outcomes[d.best].channel_sigma, start);
    if (next == d.best) break;
    d.best = next;
  }
  TestAgainstBest(outcomes, start, &d);
  // The best's own minimum, reached first by an earlier start, is that start's (within the
  // solver's tolerance): the plant fewer starts give when they find it.
  for (int i = 0; i < d.best; ++i) {
    if (!d.records[static_cast<std::size_t>(i)].same_as_best) continue;
    d.best = i;
    TestAgainstBest(outcomes, start, &d);
    break;
  }
  return d;
}

namespace {

// The half-width in z (log p for a log-scaled parameter) from `value` to the end `to`; 0 for
// a log-scaled end at or below 0 (no side to measure).
double HalfWidthInZ(double value, double to, bool log_scaled) {
  if (!log_scaled) return std::abs(to - value);
  return to > 0.0 && value > 0.0 ? std::abs(std::log(to) - std::log(value)) : 0.0;
}

}  // namespace

double WidenInterval(double lower, double upper, bool log_scaled, std::size_t k, ParameterEstimate* e,
                     std::vector<std::vector<double>>* covariance, double min_sigma) {
  // The wider side against the wider side as it stands: after an earlier, one-sided widening
  // (which scaled sigma to that side) a second one does not compound.
  const double before = std::max(HalfWidthInZ(e->value, e->upper95, log_scaled),
                                 HalfWidthInZ(e->value, e->lower95, log_scaled));
  e->lower95 = std::min(e->lower95, lower);
  e->upper95 = std::max(e->upper95, upper);
  const double after = std::max(HalfWidthInZ(e->value, e->upper95, log_scaled),
                                HalfWidthInZ(e->value, e->lower95, log_scaled));
  double factor = before > 0.0 ? std::max(1.0, after / before) : 1.0;
  if (e->sigma > 0.0) factor = std::max(factor, min_sigma / e->sigma);
  e->sigma *= factor;
  if (covariance->empty()) return factor;
  for (std::size_t m = 0; m < covariance->size(); ++m) {
    (*covariance)[k][m] *= factor;
    (*covariance)[m][k] *= factor;
  }
  return factor;
}

void WidenToStartSet(const std::vector<StartOutcome>& outcomes, const std::vector<ParameterInfo>& table,
                     StartsDecision* decision, std::vector<ParameterEstimate>* best,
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
    decision->widened.push_back(e.name);
    decision->widened_lower.push_back(lower);
    decision->widened_upper.push_back(upper);
    decision->widening.push_back(WidenInterval(lower, upper, table[k].log_scaled, k, &e, covariance));
  }
}

}  // namespace ninatune::identification
