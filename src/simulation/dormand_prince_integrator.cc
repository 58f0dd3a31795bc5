#include "src/simulation/dormand_prince_integrator.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>

#include "src/core/check.h"

namespace ninatune::simulation {
namespace {

// The Butcher tableau (Hairer, Norsett & Wanner, Table II.5.2). Row 6 is the fifth-order
// solution, whose derivative is the first stage of the next step (first same as last).
constexpr double kC[7] = {0.0, 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0, 1.0};
constexpr double kA[7][6] = {
    {},
    {1.0 / 5.0},
    {3.0 / 40.0, 9.0 / 40.0},
    {44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0},
    {19372.0 / 6561.0, -25360.0 / 2187.0, 64448.0 / 6561.0, -212.0 / 729.0},
    {9017.0 / 3168.0, -355.0 / 33.0, 46732.0 / 5247.0, 49.0 / 176.0, -5103.0 / 18656.0},
    {35.0 / 384.0, 0.0, 500.0 / 1113.0, 125.0 / 192.0, -2187.0 / 6784.0, 11.0 / 84.0}};
// Fifth- minus fourth-order weights: the local error estimate is h sum_i kE[i] k_i.
constexpr double kE[7] = {71.0 / 57600.0,      0.0,         -71.0 / 16695.0, 71.0 / 1920.0,
                          -17253.0 / 339200.0, 22.0 / 525.0, -1.0 / 40.0};

constexpr double kSafety = 0.9;
constexpr double kMinFactor = 0.2;
constexpr double kMaxFactor = 5.0;
// Below this error norm kSafety err^(-1/5) exceeds kMaxFactor (0.9 x 1.8e-4^(-1/5) = 5.05).
constexpr double kLargestGrowthError = 1.8e-4;
constexpr int kMaxRhsRetries = 20;  // consecutive non-finite right-hand sides in one step

// Stage S's point x + h sum_j kA[S][j] k_j, and the error estimate h sum_j kE[j] k_j, with
// the coefficient index a template argument, so that each sum is unrolled over constant
// coefficients. Every term (the zero coefficients included) is added in index order to a
// sum that starts at 0.0, as plain loops over j would do: the same bits.
template <int S, int J>
double StageSumFrom(const double* const* k, int i, double sum) {
  if constexpr (J == S) {
    return sum;
  } else {
    return StageSumFrom<S, J + 1>(k, i, sum + kA[S][J] * k[J][i]);
  }
}

template <int J>
double ErrorSumFrom(const double* const* k, int i, double sum) {
  if constexpr (J == 7) {
    return sum;
  } else {
    return ErrorSumFrom<J + 1>(k, i, sum + kE[J] * k[J][i]);
  }
}

// Stage S's point for a state of N components (N a template argument where the caller
// knows it: the loops unroll, and the compiler may pair components in vector registers;
// every component is still computed by the same operations in the same order).
template <int S, int N>
void StagePoint(const double* x, const double* const* k, double h, int n, double* point) {
  const int size = N > 0 ? N : n;
  for (int i = 0; i < size; ++i) point[i] = x[i] + h * StageSumFrom<S, 0>(k, i, 0.0);
}

template <int N>
void ErrorEstimate(const double* const* k, double h, int n, double* error) {
  const int size = N > 0 ? N : n;
  for (int i = 0; i < size; ++i) error[i] = h * ErrorSumFrom<0>(k, i, 0.0);
}

// Stage s's point (1 <= s <= 6).
template <int N>
void StagePoint(int s, const double* x, const double* const* k, double h, int n, double* point) {
  switch (s) {
    case 1: return StagePoint<1, N>(x, k, h, n, point);
    case 2: return StagePoint<2, N>(x, k, h, n, point);
    case 3: return StagePoint<3, N>(x, k, h, n, point);
    case 4: return StagePoint<4, N>(x, k, h, n, point);
    case 5: return StagePoint<5, N>(x, k, h, n, point);
    default: return StagePoint<6, N>(x, k, h, n, point);
  }
}

}  // namespace

DormandPrinceIntegrator::DormandPrinceIntegrator(OdeSystem* system, const IntegratorOptions& options,
                                                 double t0, const double* x0)
    : system_(system), options_(options), t_(t0) {
  NINATUNE_CHECK(options.relative_tolerance > 0.0 && options.absolute_tolerance > 0.0,
                 "tolerances must be positive");
  const int n = system_->size();
  x_.assign(x0, x0 + n);
  x_new_.resize(n);
  error_.resize(n);
  tmp_.resize(n);
  for (std::vector<double>& k : k_) k.resize(n);
}

void DormandPrinceIntegrator::Restart(double t, const double* x) {
  t_ = t;
  std::copy(x, x + system_->size(), x_.begin());
  first_stage_valid_ = false;
  ++counters_.restarts;
}

void DormandPrinceIntegrator::ProvideDerivative(const double* x_dot) {
  std::copy(x_dot, x_dot + system_->size(), k_[0].begin());
  first_stage_valid_ = true;
}

int DormandPrinceIntegrator::Attempt(double h, double t_end) {
  // The state sizes of the shipped plants (4 per joint) with the size fixed at compile time.
  switch (system_->size()) {
    case 4: return AttemptOfSize<4>(h, t_end);
    case 8: return AttemptOfSize<8>(h, t_end);
    default: return AttemptOfSize<0>(h, t_end);
  }
}

template <int N>
int DormandPrinceIntegrator::AttemptOfSize(double h, double t_end) {
  const int n = system_->size();
  auto rhs = [&](double t, const double* state, double* out) {
    ++counters_.rhs_evaluations;
    return system_->Derivative(t, state, out);
  };
  if (!first_stage_valid_) {
    if (const int flag = rhs(t_, x_.data(), k_[0].data()); flag != 0) return flag;
    first_stage_valid_ = true;
  }
  std::array<const double*, kStages> k;
  for (int s = 0; s < kStages; ++s) k[s] = k_[s].data();
  for (int s = 1; s < kStages; ++s) {
    double* point = s == kStages - 1 ? x_new_.data() : tmp_.data();
    StagePoint<N>(s, x_.data(), k.data(), h, n, point);
    const double t = kC[s] == 1.0 ? t_end : t_ + kC[s] * h;
    if (const int flag = rhs(t, point, k_[s].data()); flag != 0) return flag;
  }
  ErrorEstimate<N>(k.data(), h, n, error_.data());
  return 0;
}

double DormandPrinceIntegrator::ErrorNorm() const {
  const int n = system_->size();
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const double scale = options_.relative_tolerance * std::max(std::abs(x_[i]), std::abs(x_new_[i])) +
                         options_.absolute_tolerance;
    const double e = error_[i] / scale;
    sum += e * e;
  }
  return std::sqrt(sum / n);
}

IntegratorStatus DormandPrinceIntegrator::AdvanceTo(double t_out, double t_stop, double* x) {
  const IntegratorStatus status = Step(t_out, t_stop);
  // Like CVODE, the state reached is handed back on failure too (the trace ends there).
  std::copy(x_.begin(), x_.end(), x);
  return status;
}

IntegratorStatus DormandPrinceIntegrator::Step(double t_out, double /*t_stop*/) {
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
      const double factor = std::isfinite(err) ? kSafety * std::pow(err, -0.2) : kMinFactor;
      h_ = h * std::clamp(factor, kMinFactor, 1.0);
      rejected = true;
      rhs_rejected = false;
      continue;
    }
    ++counters_.steps;
    t_ = lands ? t_out : t_ + h;
    std::swap(x_, x_new_);
    std::swap(k_[0], k_[kStages - 1]);  // first same as last
    // At or below kLargestGrowthError the factor is clamped to kMaxFactor anyway: no pow.
    double factor = err > kLargestGrowthError ? kSafety * std::pow(err, -0.2) : kMaxFactor;
    factor = std::clamp(factor, kMinFactor, rejected ? 1.0 : kMaxFactor);
    h_ = h * factor;
    rejected = rhs_rejected = false;
  }
  t_ = t_out;
  return IntegratorStatus::kOk;
}

}  // namespace ninatune::simulation
