#include "identification/student_t.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace ninatune::identification {

namespace {

// The `probability` quantile (0.5 <= probability < 1) of a distribution function rising from
// 0.5 at 0: the upper end doubled from 1 until it passes, then bisection to 1e-13 relative.
template <typename Cdf>
double QuantileByBisection(double probability, const Cdf& cdf) {
  double lo = 0.0, hi = 1.0;
  while (cdf(hi) < probability) {
    lo = hi;
    hi *= 2.0;
  }
  while (hi - lo > 1e-13 * hi) {
    const double mid = 0.5 * (lo + hi);
    (cdf(mid) < probability ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

double StudentTCdf(double t, int dof) {
  if (dof < 1) throw std::invalid_argument("StudentTCdf: dof must be >= 1");
  const double theta = std::atan(std::abs(t) / std::sqrt(static_cast<double>(dof)));
  const double c = std::cos(theta), s = std::sin(theta);
  double central = 0.0;  // A(|t| | nu) = P(|T| < |t|)
  if (dof % 2 == 1) {
    double sum = 0.0;
    if (dof > 1) {
      double term = c;  // cos theta, then (2/3) cos^3 theta, ...
      sum = term;
      for (int k = 3; k <= dof - 2; k += 2) {
        term *= c * c * (k - 1.0) / k;
        sum += term;
      }
    }
    central = 2.0 / std::numbers::pi * (theta + s * sum);
  } else {
    double term = 1.0;  // 1, then (1/2) cos^2 theta, ...
    double sum = term;
    for (int k = 2; k <= dof - 2; k += 2) {
      term *= c * c * (k - 1.0) / k;
      sum += term;
    }
    central = s * sum;
  }
  return t >= 0.0 ? 0.5 + 0.5 * central : 0.5 - 0.5 * central;
}

double StudentTQuantile(double probability, int dof) {
  if (dof < 1 || !(probability >= 0.5 && probability < 1.0)) {
    throw std::invalid_argument("StudentTQuantile: needs dof >= 1 and 0.5 <= probability < 1");
  }
  return QuantileByBisection(probability, [dof](double t) { return StudentTCdf(t, dof); });
}

namespace {

// The continued fraction of the regularised incomplete beta function I_x(a, b) (Numerical
// Recipes' betacf, modified Lentz), valid for x < (a + 1) / (a + b + 2).
double BetaContinuedFraction(double a, double b, double x) {
  constexpr double kTiny = 1e-300;
  double c = 1.0, d = 1.0 - (a + b) * x / (a + 1.0);
  if (std::abs(d) < kTiny) d = kTiny;
  d = 1.0 / d;
  double h = d;
  for (int m = 1; m <= 10000; ++m) {
    const double m2 = 2.0 * m;
    double aa = m * (b - m) * x / ((a + m2 - 1.0) * (a + m2));
    d = 1.0 + aa * d;
    d = std::abs(d) < kTiny ? kTiny : d;
    c = 1.0 + aa / c;
    c = std::abs(c) < kTiny ? kTiny : c;
    d = 1.0 / d;
    h *= d * c;
    aa = -(a + m) * (a + b + m) * x / ((a + m2) * (a + m2 + 1.0));
    d = 1.0 + aa * d;
    d = std::abs(d) < kTiny ? kTiny : d;
    c = 1.0 + aa / c;
    c = std::abs(c) < kTiny ? kTiny : c;
    d = 1.0 / d;
    const double step = d * c;
    h *= step;
    if (std::abs(step - 1.0) < 1e-15) break;
  }
  return h;
}

double RegularisedIncompleteBeta(double a, double b, double x) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  const double front = std::exp(std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) +
                                a * std::log(x) + b * std::log1p(-x));
  if (x < (a + 1.0) / (a + b + 2.0)) return front * BetaContinuedFraction(a, b, x) / a;
  return 1.0 - front * BetaContinuedFraction(b, a, 1.0 - x) / b;
}

}  // namespace

double StudentTCdfFractional(double t, double dof) {
  if (!(dof > 0.0)) throw std::invalid_argument("StudentTCdfFractional: dof must be > 0");
  if (std::isnan(t)) return t;
  if (std::isinf(t)) return t > 0.0 ? 1.0 : 0.0;
  const double tail = 0.5 * RegularisedIncompleteBeta(0.5 * dof, 0.5, dof / (dof + t * t));
  return t >= 0.0 ? 1.0 - tail : tail;
}

double StudentTQuantileFractional(double probability, double dof) {
  if (!(dof > 0.0 && dof <= kMaxFractionalDof) || !(probability >= 0.5 && probability < 1.0)) {
    throw std::invalid_argument(
        "StudentTQuantileFractional: needs 0 < dof <= 1e6 (finite) and 0.5 <= probability < 1");
  }
  return QuantileByBisection(probability,
                             [dof](double t) { return StudentTCdfFractional(t, dof); });
}

}  // namespace ninatune::identification
