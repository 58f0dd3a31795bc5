#include "src/simulation/rk4_integrator.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "src/core/check.h"

namespace ninatune::simulation {

Rk4Integrator::Rk4Integrator(OdeSystem* system, double step, double t0, const double* x0)
    : system_(system), step_(step), t_(t0) {
  NINATUNE_CHECK(step > 0.0, "RK4 step must be positive");
  const int n = system_->size();
  x_.assign(x0, x0 + n);
  k1_.resize(n);
  k2_.resize(n);
  k3_.resize(n);
  k4_.resize(n);
  tmp_.resize(n);
}

void Rk4Integrator::Restart(double t, const double* x) {
  t_ = t;
  std::copy(x, x + system_->size(), x_.begin());
  ++counters_.restarts;
}

IntegratorStatus Rk4Integrator::AdvanceTo(double t_out, double /*t_stop*/, double* x) {
  const int n = system_->size();
  auto rhs = [&](double t, const double* state, double* out) {
    ++counters_.rhs_evaluations;
    return system_->Derivative(t, state, out);
  };
  // Steps end within 1e-12 s of t_out; the remaining sliver is taken as one short step.
  while (t_out - t_ > 1e-12) {
    const double h = std::min(step_, t_out - t_);
    int flag = rhs(t_, x_.data(), k1_.data());
    for (int i = 0; i < n && flag == 0; ++i) tmp_[i] = x_[i] + 0.5 * h * k1_[i];
    if (flag == 0) flag = rhs(t_ + 0.5 * h, tmp_.data(), k2_.data());
    for (int i = 0; i < n && flag == 0; ++i) tmp_[i] = x_[i] + 0.5 * h * k2_[i];
    if (flag == 0) flag = rhs(t_ + 0.5 * h, tmp_.data(), k3_.data());
    for (int i = 0; i < n && flag == 0; ++i) tmp_[i] = x_[i] + h * k3_[i];
    if (flag == 0) flag = rhs(t_ + h, tmp_.data(), k4_.data());
    if (flag != 0) {
      message_ = fmt::format("right-hand side failed at t = {:.6g} s", t_);
      return flag < 0 ? IntegratorStatus::kRhsFatal : IntegratorStatus::kRhsFailed;
    }
    for (int i = 0; i < n; ++i) x_[i] += h / 6.0 * (k1_[i] + 2.0 * k2_[i] + 2.0 * k3_[i] + k4_[i]);
    t_ += h;
    ++counters_.steps;
  }
  t_ = t_out;
  std::copy(x_.begin(), x_.end(), x);
  return IntegratorStatus::kOk;
}

}  // namespace ninatune::simulation
