#include "identification/student_t.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace ninatune::identification {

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
  double lo = 0.0, hi = 1.0;
  while (StudentTCdf(hi, dof) < probability) {
    lo = hi;
    hi *= 2.0;
  }
  while (hi - lo > 1e-13 * hi) {
    const double mid = 0.5 * (lo + hi);
    (StudentTCdf(mid, dof) < probability ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace ninatune::identification
