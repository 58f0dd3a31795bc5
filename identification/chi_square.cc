#include "identification/chi_square.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace ninatune::identification {

namespace {

constexpr double kEpsilon = std::numeric_limits<double>::epsilon();
constexpr int kMaxTerms = 100000;             // about 5 sqrt(a) are needed: dof up to about 5e8
constexpr double kQuantileTolerance = 1e-13;  // relative width of the final bracket

// The shortest text that reads back as `value` ("nan", "inf" included), for messages.
std::string Num(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

bool IsValidDof(double dof) { return std::isfinite(dof) && dof > 0.0; }

// Both tails of the gamma(a, 1) distribution at y: lower = P(a, y), upper = Q(a, y). The one
// computed directly keeps its relative accuracy however small it is; the other is 1 minus it.
struct GammaTails {
  double lower;
  double upper;
};

// sum_{n >= 0} y^n / ((a + 1) ... (a + n)), for y < a + 1 (so every ratio is below 1).
double LowerSeriesSum(double a, double y) {
  double term = 1.0, sum = 1.0;
  for (int n = 1; n <= kMaxTerms; ++n) {
    term *= y / (a + n);
    sum += term;
    if (term <= sum * kEpsilon) return sum;
  }
  throw std::runtime_error(
      "chi-square distribution: the incomplete gamma series did not converge in " +
      std::to_string(kMaxTerms) + " terms (a = " + Num(a) + ", y = " + Num(y) + ")");
}

// The continued fraction 1 / (y + 1 - a - 1 (1 - a) / (y + 3 - a - 2 (2 - a) / ...)) of
// Q(a, y) Gamma(a) e^y y^-a, for y >= a + 1, by modified Lentz: f_n = f_{n-1} C_n D_n with
// C_n = b_n + a_n / C_{n-1}, D_n = 1 / (b_n + a_n D_{n-1}), zeros replaced by a tiny number.
double UpperContinuedFraction(double a, double y) {
  constexpr double kTiny = 1e-300;
  double b = y + 1.0 - a;
  double c = 1.0 / kTiny, d = 1.0 / b, fraction = d;
  for (int n = 1; n <= kMaxTerms; ++n) {
    const double numerator = -n * (n - a);
    b += 2.0;
    d = numerator * d + b;
    if (std::abs(d) < kTiny) d = kTiny;
    c = b + numerator / c;
    if (std::abs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    const double step = c * d;
    fraction *= step;
    if (std::abs(step - 1.0) <= kEpsilon) return fraction;
  }
  throw std::runtime_error(
      "chi-square distribution: the incomplete gamma continued fraction did not converge in " +
      std::to_string(kMaxTerms) + " terms (a = " + Num(a) + ", y = " + Num(y) + ")");
}

// a phi(y / a) = y - a - a log(y / a) >= 0, the exponent of the prefactor for a large a. Near
// y = a the direct form cancels, so there, with d = y - a and v = d / (y + a) (|v| <= 1/3 for
// a / 2 <= y <= 2 a), log(y / a) = 2 atanh v turns it into d v - 2 a (v^3 / 3 + v^5 / 5 + ...),
// whose leading terms do not cancel; v^2 <= 1/9 makes 20 terms more than enough.
double LargeShapeExponent(double a, double y) {
  const double d = y - a;
  if (y < 0.5 * a || y > 2.0 * a) return d - a * std::log(y / a);
  const double v = d / (y + a), v2 = v * v;
  double power = v * v2, series = power / 3.0;
  for (int k = 2; k < 20 && std::abs(power) > kEpsilon * std::abs(series); ++k) {
    power *= v2;
    series += power / (2 * k + 1);
  }
  return d * v - 2.0 * a * series;
}

// s(a) = lgamma(a + 1) - (a + 1/2) log a + a - log(2 pi) / 2, the Stirling series
// 1 / (12 a) - 1 / (360 a^3) + ... (Abramowitz and Stegun 6.1.40) to the a^-13 term, whose
// successor is below 3e-17 for a >= 10.
double StirlingCorrection(double a) {
  const double r2 = 1.0 / (a * a);
  return (1.0 / 12 -
          r2 * (1.0 / 360 -
                r2 * (1.0 / 1260 -
                      r2 * (1.0 / 1680 - r2 * (1.0 / 1188 - r2 * (691.0 / 360360 - r2 / 156)))))) /
         a;
}

// y^a e^-y / Gamma(a + 1) at y = x / 2, the series' prefactor (a times it is the continued
// fraction's). Three forms, because exp(a log y - y - lgamma(a + 1)) is only as good as its
// exponent's rounding, about |a log y| + |lgamma(a + 1)| epsilons relative:
//  - a >= 10: exp(-a phi(y / a)) / (sqrt(2 pi a) e^s(a)), whose exponent is small wherever
//    the result is not tiny (the plain form was 2e-10 wrong at dof 1e6);
//  - a < 10, y < a + 1: pow(x, a) 2^-a exp(-y - lgamma(a + 1)), pow being good to an ulp
//    where a log y is not (8e-14 at x = 1e-300), and x kept whole (x / 2 of a subnormal
//    rounds);
//  - a < 10, y >= a + 1: the plain form, whose error is then about y epsilons, no more than
//    the function's own sensitivity to a rounding of y (and pow(y, a) could overflow).
double LowerPrefactor(double a, double x) {
  constexpr double kLargeShape = 10.0;
  const double y = 0.5 * x;
  if (a >= kLargeShape) {
    return std::exp(-LargeShapeExponent(a, y) - 0.5 * std::log(2.0 * std::numbers::pi * a) -
                    StirlingCorrection(a));
  }
  if (y < a + 1.0) return std::pow(x, a) * std::exp2(-a) * std::exp(-y - std::lgamma(a + 1.0));
  return std::exp(a * std::log(y) - y - std::lgamma(a + 1.0));
}

// P(a, y) and Q(a, y) of y = x / 2, for a > 0 and a finite x > 0.
GammaTails ChiSquareTails(double x, double dof) {
  const double a = 0.5 * dof, y = 0.5 * x;
  if (y < a + 1.0) {
    const double lower = LowerPrefactor(a, x) * LowerSeriesSum(a, y);
    return {lower, 1.0 - lower};
  }
  // y^a e^-y / Gamma(a) = a y^a e^-y / Gamma(a + 1).
  const double upper = a * LowerPrefactor(a, x) * UpperContinuedFraction(a, y);
  return {1.0 - upper, upper};
}

}  // namespace

double ChiSquareCdf(double x, double dof) {
  if (!IsValidDof(dof) || std::isnan(x)) return std::numeric_limits<double>::quiet_NaN();
  if (x <= 0.0) return 0.0;
  if (std::isinf(x)) return 1.0;
  return ChiSquareTails(x, dof).lower;
}

namespace {

// The root of an increasing `residual` over x > 0: from `start`, doubled or halved until the
// sign changes, then bisection to kQuantileTolerance. The bracket is kept within the normal
// doubles, where a relative width of 1e-13 is representable (among the subnormals the
// bisection could stall); a root outside them throws.
template <typename Residual>
double IncreasingRoot(double start, const Residual& residual) {
  constexpr double kSmallest = std::numeric_limits<double>::min();
  constexpr double kLargest = std::numeric_limits<double>::max();
  double lo = std::clamp(start, kSmallest, kLargest), hi = lo;
  if (residual(lo) < 0.0) {
    do {
      lo = hi;
      hi = std::min(2.0 * hi, kLargest);
      if (hi == lo) throw std::overflow_error("ChiSquareQuantile: the quantile overflows");
    } while (residual(hi) < 0.0);
  } else {
    do {
      hi = lo;
      lo = std::max(0.5 * lo, kSmallest);
      if (lo == hi) {
        throw std::underflow_error(
            "ChiSquareQuantile: the quantile is below the smallest normal double");
      }
    } while (residual(lo) >= 0.0);
  }
  while (hi - lo > kQuantileTolerance * hi) {
    const double mid = lo + 0.5 * (hi - lo);  // lo + hi could overflow
    (residual(mid) < 0.0 ? lo : hi) = mid;
  }
  return lo + 0.5 * (hi - lo);
}

}  // namespace

double ChiSquareQuantile(double probability, double dof) {
  if (!(probability > 0.0 && probability < 1.0)) {
    throw std::invalid_argument("ChiSquareQuantile: probability must be in (0, 1), got " +
                                Num(probability));
  }
  if (!IsValidDof(dof)) {
    throw std::invalid_argument("ChiSquareQuantile: dof must be finite and > 0, got " + Num(dof));
  }
  // Solve on the smaller tail: 1 - probability is exact for probability >= 1/2 (Sterbenz).
  if (probability <= 0.5) {
    return IncreasingRoot(dof,
                          [&](double x) { return ChiSquareTails(x, dof).lower - probability; });
  }
  const double upper = 1.0 - probability;
  return IncreasingRoot(dof, [&](double x) { return upper - ChiSquareTails(x, dof).upper; });
}

}  // namespace ninatune::identification
