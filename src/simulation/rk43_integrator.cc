#include "src/simulation/rk43_integrator.h"

namespace ninatune::simulation {
namespace {

// Below this error norm 0.9 err^(-1/4) exceeds the growth cap 5 (0.9 x 1.04e-3^(-1/4) = 5.01).
constexpr double kLargestGrowthError = 1.04e-3;

// point = x + a h k for a state of N components (0: n known at run time only).
// `point` is none of the inputs (restrict lets the compiler pair the components).
template <int N>
void Offset(const double* __restrict x, double a, double h, const double* __restrict k, int n,
            double* __restrict point) {
  const int size = N > 0 ? N : n;
  for (int i = 0; i < size; ++i) point[i] = x[i] + a * h * k[i];
}

}  // namespace

Rk43Integrator::Rk43Integrator(OdeSystem* system, const IntegratorOptions& options, double t0,
                               const double* x0)
    : EmbeddedPairOfSize(system, options, t0, x0, Pair{kStages, 3, kLargestGrowthError}) {}

template <int N>
int Rk43Integrator::AttemptOfSize(double h, double t_end) {
  const int n = n_;
  const int size = N > 0 ? N : n;
  if (const int flag = FirstStage(); flag != 0) return flag;
  const double* x = x_.data();
  double* k1 = k_[0].data();
  double* k2 = k_[1].data();
  double* k3 = k_[2].data();
  double* k4 = k_[3].data();
  double* k5 = k_[4].data();
  const double t_half = t_ + 0.5 * h;
  // The stage points in the operations of rk4_integrator.cc, so the same bits.
  Offset<N>(x, 0.5, h, k1, n, tmp_.data());
  if (const int flag = Rhs(t_half, tmp_.data(), k2); flag != 0) return flag;
  Offset<N>(x, 0.5, h, k2, n, tmp_.data());
  if (const int flag = Rhs(t_half, tmp_.data(), k3); flag != 0) return flag;
  Offset<N>(x, 1.0, h, k3, n, tmp_.data());
  if (const int flag = Rhs(t_end, tmp_.data(), k4); flag != 0) return flag;
  double* x_new = x_new_.data();
  for (int i = 0; i < size; ++i) x_new[i] = x[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
  if (const int flag = Rhs(t_end, x_new, k5); flag != 0) return flag;
  double* error = error_.data();
  for (int i = 0; i < size; ++i) error[i] = h / 6.0 * (k4[i] - k5[i]);
  return 0;
}

// The sizes EmbeddedPairOfSize::Attempt (inline in the header, so compiled wherever the
// class's virtual table is) calls, instantiated here where the definition is.
template int Rk43Integrator::AttemptOfSize<0>(double, double);
template int Rk43Integrator::AttemptOfSize<4>(double, double);
template int Rk43Integrator::AttemptOfSize<8>(double, double);

}  // namespace ninatune::simulation
