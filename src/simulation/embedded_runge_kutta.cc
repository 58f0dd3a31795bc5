#include "src/simulation/embedded_runge_kutta.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>

#include "src/core/check.h"

namespace ninatune::simulation {
namespace {

constexpr double kSafety = 0.9;
constexpr double kMinFactor = 0.2;
constexpr double kMaxFactor = 5.0;
constexpr int kMaxRhsRetries = 20;  // consecutive non-finite right-hand sides in one step

}  // namespace

EmbeddedRungeKuttaIntegrator::EmbeddedRungeKuttaIntegrator(OdeSystem* system,
                                                           const IntegratorOptions& options, double t0,
                                                           const double* x0, Pair pair)
    : system_(system),
      n_(system->size()),
      t_(t0),
      options_(options),
      exponent_(-1.0 / (pair.estimate_order + 1)),
      largest_growth_error_(pair.largest_growth_error) {
  NINATUNE_CHECK(options.relative_tolerance > 0.0 && options.absolute_tolerance > 0.0,
                 "tolerances must be positive");
  NINATUNE_CHECK(kSafety * std::pow(pair.largest_growth_error, exponent_) >= kMaxFactor,
                 "largest_growth_error too large for the growth cap");
  x_.assign(x0, x0 + n_);
  x_new_.resize(n_);
  error_.resize(n_);
  tmp_.resize(n_);
  k_.assign(pair.stages, std::vector<double>(n_));
}

void EmbeddedRungeKuttaIntegrator::CopyState(const double* from, double* to) const {
  // A loop of a size known at compile time is a few moves; std::copy of n_ doubles was a
  // library memcpy call, three of them a sample period.
  WithStateSize([&](auto size) {
    constexpr int kSize = decltype(size)::value;
    const int n = kSize > 0 ? kSize : n_;
    for (int i = 0; i < n; ++i) to[i] = from[i];
  });
}

void EmbeddedRungeKuttaIntegrator::Restart(double t, const double* x) {
  t_ = t;
  CopyState(x, x_.data());
  first_stage_valid_ = false;
  ++counters_.restarts;
}

void EmbeddedRungeKuttaIntegrator::ProvideDerivative(const double* x_dot) {
  CopyState(x_dot, k_[0].data());
  first_stage_valid_ = true;
}

int EmbeddedRungeKuttaIntegrator::FirstStage() {
  if (first_stage_valid_) return 0;
  const int flag = Rhs(t_, x_.data(), k_[0].data());
  first_stage_valid_ = flag == 0;
  return flag;
}

double EmbeddedRungeKuttaIntegrator::ErrorNorm() const {
  return WithStateSize([&](auto size) { return ErrorNormOfSize<decltype(size)::value>(); });
}

template <int N>
double EmbeddedRungeKuttaIntegrator::ErrorNormOfSize() const {
  const int size = N > 0 ? N : n_;
  double sum = 0.0;
  for (int i = 0; i < size; ++i) {
    const double scale = options_.relative_tolerance * std::max(std::abs(x_[i]), std::abs(x_new_[i])) +
                         options_.absolute_tolerance;
    const double e = error_[i] / scale;
    sum += e * e;
  }
  // For N = 4 or 8, 1/N is a power of two: sum * (1/N) is sum / N to the bit, without a
  // division.
  return std::sqrt(N > 0 ? sum * (1.0 / N) : sum / n_);
}

double EmbeddedRungeKuttaIntegrator::GrowthFactor(double err, bool rejected) const {
  // At or below largest_growth_error_ the factor is clamped to kMaxFactor anyway: no pow.
  const double factor = err > largest_growth_error_ ? kSafety * std::pow(err, exponent_) : kMaxFactor;
  return std::clamp(factor, kMinFactor, rejected ? 1.0 : kMaxFactor);
}

IntegratorStatus EmbeddedRungeKuttaIntegrator::AdvanceTo(double t_out, double /*t_stop*/, double* x) {
  const IntegratorStatus status = Step(t_out);
  // Like CVODE, the state reached is handed back on failure too (the trace ends there).
  CopyState(x_.data(), x);
  return status;
}

IntegratorStatus EmbeddedRungeKuttaIntegrator::Step(double t_out) {
  int rhs_retries = 0;
  bool rejected = false;       // the current step was rejected at least once
  bool rhs_rejected = false;   // ... last because its right-hand side was not finite
  while (t_out - t_ > 1e-12) {
    if (counters_.steps >= options_.max_steps) {
      message_ = fmt::format("more than {} integrator steps", options_.max_steps);
      return IntegratorStatus::kTooMuchWork;
    }
    const double remaining = t_out - t_;
    // The first step tries the whole interval; a step within 10 % of the rest lands on t_out.
    double h = h_ > 0.0 ? h_ : remaining;
    const bool lands = t_ + 1.1 * h >= t_out;
    if (lands) h = remaining;
    if (h <= 16.0 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::abs(t_))) {
      message_ = fmt::format("at t = {:.6g} s: step size {:.3g} s too small{}", t_, h,
                             rhs_rejected ? " (right-hand side not finite)" : "");
      return rhs_rejected ? IntegratorStatus::kRhsFailed : IntegratorStatus::kSolverFailed;
    }
    // The last stage of a landing step is evaluated at t_out itself.
    const int flag = Attempt(h, lands ? t_out : t_ + h);
    if (flag < 0) {
      message_ = fmt::format("at t = {:.6g} s: right-hand side failed", t_);
      return IntegratorStatus::kRhsFatal;
    }
    if (flag > 0) {
      ++counters_.error_test_failures;
      if (++rhs_retries > kMaxRhsRetries) {
        message_ = fmt::format("at t = {:.6g} s: right-hand side not finite", t_);
        return IntegratorStatus::kRhsFailed;
      }
      h_ = 0.25 * h;
      rejected = rhs_rejected = true;
      continue;
    }
    rhs_retries = 0;
    const double err = ErrorNorm();
    if (!(err <= 1.0)) {
      ++counters_.error_test_failures;
      const double factor = std::isfinite(err) ? kSafety * std::pow(err, exponent_) : kMinFactor;
      h_ = h * std::clamp(factor, kMinFactor, 1.0);
      rejected = true;
      rhs_rejected = false;
      continue;
    }
    ++counters_.steps;
    t_ = lands ? t_out : t_ + h;
    std::swap(x_, x_new_);
    std::swap(k_.front(), k_.back());  // first same as last
    h_ = h * GrowthFactor(err, rejected);
    rejected = rhs_rejected = false;
  }
  t_ = t_out;
  return IntegratorStatus::kOk;
}

}  // namespace ninatune::simulation
