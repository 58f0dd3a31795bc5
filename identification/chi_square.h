// The chi-square distribution with a real number of degrees of freedom k > 0: its
// distribution function and its quantile, written out because the stack has no
// special-function library.
//
// With X ~ chi-square(k), P(X <= x) = P(k / 2, x / 2), the regularised lower incomplete gamma
// function P(a, y) = gamma(a, y) / Gamma(a) = 1 - Q(a, y). Both are evaluated in their
// convergent region and the other one taken as the complement (Numerical Recipes 6.2):
//   y < a + 1:  P(a, y) = y^a e^-y / Gamma(a + 1) sum_{n >= 0} y^n / ((a + 1) ... (a + n)),
//               the series, positive terms falling at least like ((a + 1) / (a + n));
//   y >= a + 1: Q(a, y) = y^a e^-y / Gamma(a) 1 / (y + 1 - a - 1 (1 - a) / (y + 3 - a -
//               2 (2 - a) / (y + 5 - a - ...))), the even part of Legendre's continued
//               fraction, by the modified Lentz method.
// The prefactor y^a e^-y / Gamma(a + 1) is not taken as exp(a log y - y - lgamma(a + 1))
// throughout: that is only as good as its exponent's rounding, and its terms of about a log a
// made the distribution function 2e-10 wrong (relative) at k = 1e6. From a = 10 on it is
// exp(-a phi(y / a)) / (sqrt(2 pi a) e^s(a)), phi(t) = t - 1 - log t computed without
// cancellation near t = 1 and s the Stirling series of lgamma (Abramowitz and Stegun 6.1.40);
// below, in the series' region, pow(x, a) 2^-a exp(-y - lgamma(a + 1)), which keeps the digits
// at x = 1e-300 (|a log y| = 690) and at a subnormal x (whose half would round). Both loops
// stop at a relative change below the double epsilon and throw std::runtime_error after
// 100000 terms (about 5 sqrt(a) are needed: k beyond about 5e8 throws near the mean).
//
// Pitfall: the quantile near 1 must be solved on Q, not on 1 - P: P = 1 - 1e-9 holds only 7
// good digits of the tail, and the root moved by 3e-9 relative when solved that way.
//
// Accuracy measured against mpmath at 40 digits (chi_square_test.cc, k from 0.3 to 200 and
// 1e6): the distribution function to 6e-14 relative (x from 1e-300 to 250; the worst is a
// deep lower tail, P(200 / 2, 3 / 2) = 1e-141, where the error follows |log P| as the
// function's own sensitivity to a rounding of x does), the quantile to 5e-14 relative (the
// bisection's 1e-13 bracket), at 1e-6, 0.5, 0.95, 0.99 and 1 - 1e-9.
//
// Thread safety: pure functions.
#pragma once

namespace ninatune::identification {

// P(X <= x) for X ~ chi-square with `dof` > 0 (real) degrees of freedom: the regularised lower
// incomplete gamma P(dof / 2, x / 2). 0 for x <= 0, 1 for +inf, NaN for a NaN x or a dof that
// is not finite and > 0. Throws std::runtime_error if a series or continued fraction does not
// converge (only for dof beyond about 5e8).
double ChiSquareCdf(double x, double dof);

// The x with ChiSquareCdf(x, dof) = probability, for 0 < probability < 1 and a finite dof > 0
// (std::invalid_argument otherwise, naming the bad argument and its value): bracketing by
// factors of 2 from the mean, then bisection to a relative 1e-13. For probability > 1/2 the
// root is found on the upper tail Q, which keeps the relative accuracy at 1 - 1e-9. Relative
// accuracy 1e-12 or better (chi-square_{0.95}(1) = 3.841458820694124, (2) = 5.991464547107979).
// A quantile below the smallest normal double (dof 0.01 at probability 1e-3, say) throws
// std::underflow_error rather than return a number with no correct digits (one beyond the
// largest, std::overflow_error); a dof beyond about 5e8 throws std::runtime_error.
double ChiSquareQuantile(double probability, double dof);

}  // namespace ninatune::identification
