#include "src/simulation/dormand_prince_integrator.h"

#include <array>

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

// Below this error norm 0.9 err^(-1/5) exceeds the growth cap 5 (0.9 x 1.8e-4^(-1/5) = 5.05).
constexpr double kLargestGrowthError = 1.8e-4;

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
    : EmbeddedPairOfSize(system, options, t0, x0, Pair{kStages, 4, kLargestGrowthError}) {}

template <int N>
int DormandPrinceIntegrator::AttemptOfSize(double h, double t_end) {
  const int n = n_;
  if (const int flag = FirstStage(); flag != 0) return flag;
  std::array<const double*, kStages> k;
  for (int s = 0; s < kStages; ++s) k[s] = k_[s].data();
  for (int s = 1; s < kStages; ++s) {
    double* point = s == kStages - 1 ? x_new_.data() : tmp_.data();
    StagePoint<N>(s, x_.data(), k.data(), h, n, point);
    const double t = kC[s] == 1.0 ? t_end : t_ + kC[s] * h;
    if (const int flag = Rhs(t, point, k_[s].data()); flag != 0) return flag;
  }
  ErrorEstimate<N>(k.data(), h, n, error_.data());
  return 0;
}

// The sizes EmbeddedPairOfSize::Attempt (inline in the header, so compiled wherever the
// class's virtual table is) calls, instantiated here where the definition is.
template int DormandPrinceIntegrator::AttemptOfSize<0>(double, double);
template int DormandPrinceIntegrator::AttemptOfSize<4>(double, double);
template int DormandPrinceIntegrator::AttemptOfSize<8>(double, double);

}  // namespace ninatune::simulation
