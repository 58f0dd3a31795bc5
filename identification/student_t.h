// Student's t distribution: with an integer number of degrees of freedom its distribution
// function in closed form, with a real number by the incomplete beta function, and their
// quantiles by bisection (no special-function library in the stack). Used by the
// cluster-robust intervals over logs (identification/long_run_covariance.h), whose degrees of
// freedom are each parameter's Bell-McCaffrey ones, real and at most the number of logs less
// one.
//
// The closed form (Abramowitz and Stegun 26.7.3-4): with theta = atan(t / sqrt(nu)),
// A(t | nu) = P(|T| < t) is, for odd nu, (2 / pi) (theta + sin theta (cos theta +
// 2/3 cos^3 theta + ... + (2 4 ... (nu - 3)) / (1 3 ... (nu - 2)) cos^(nu - 2) theta)) (only
// the 2 theta / pi for nu = 1), and for even nu sin theta (1 + 1/2 cos^2 theta + 1 3 / (2 4)
// cos^4 theta + ... + (1 3 ... (nu - 3)) / (2 4 ... (nu - 2)) cos^(nu - 2) theta).
//
// Thread safety: pure functions.
#pragma once

namespace ninatune::identification {

// P(T <= t) for T ~ Student-t with `dof` >= 1 degrees of freedom; NaN for a NaN t (0 and 1
// for -inf and +inf).
double StudentTCdf(double t, int dof);

// The t with P(T <= t) = probability, 0.5 <= probability < 1, `dof` >= 1 (bisection to a
// relative 1e-13; t_{0.975, 1} = 12.706, t_{0.975, 2} = 4.303, t_{0.975, 30} = 2.042).
double StudentTQuantile(double probability, int dof);

// The same for a real number of degrees of freedom `dof` > 0 (a Satterthwaite approximation's,
// long_run_covariance.h): P(|T| > |t|) = I_{dof / (dof + t^2)}(dof / 2, 1 / 2), the regularised
// incomplete beta function by its continued fraction (modified Lentz). The quantile needs a
// finite 0 < dof <= kMaxFractionalDof (std::invalid_argument otherwise): against 40-digit
// values it is good to 1e-13 relative at dof 1.179 and 1.5 and to 1e-10 at 1e6, but the
// continued fraction loses it beyond (1e15 gave 0.25); in use dof <= logs - 1.
constexpr double kMaxFractionalDof = 1e6;
double StudentTCdfFractional(double t, double dof);
double StudentTQuantileFractional(double probability, double dof);

}  // namespace ninatune::identification
