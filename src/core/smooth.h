// Scalar helpers for non-smooth physics, templated so that the same expression runs with
// double, ceres::Jet and Eigen::AutoDiffScalar. Math is called unqualified (`using std::tanh`)
// so that argument-dependent lookup finds the Jet / AutoDiff overloads.
#pragma once

#include <cmath>

namespace ninatune::core {

// Smoothed sign for Coulomb friction: tanh(v / v_c). v_c > 0 is the velocity (rad/s) at
// which the friction reaches 76 % of its full value; sign(v) is the limit v_c -> 0.
template <typename T>
T SmoothSign(const T& velocity, double transition_velocity) {
  using std::tanh;
  return tanh(velocity / T(transition_velocity));
}

// |x| that keeps the derivative of `double` code: d|x|/dx = sign(x), 0 at x = 0.
template <typename T>
T Abs(const T& x) {
  return x < T(0) ? T(-x) : x;
}

// Clip to [-limit, limit]; limit <= 0 or infinite means no limit. Derivative zero when
// clipped, which is what a saturating actuator does.
template <typename T>
T Saturate(const T& value, double limit) {
  if (!(limit > 0.0) || std::isinf(limit)) return value;
  if (value > T(limit)) return T(limit);
  if (value < T(-limit)) return T(-limit);
  return value;
}

// +1 when `value` is beyond +limit, -1 beyond -limit, 0 otherwise (no limit gives 0).
template <typename T>
int SaturationDirection(const T& value, double limit) {
  if (!(limit > 0.0) || std::isinf(limit)) return 0;
  if (value > T(limit)) return 1;
  if (value < T(-limit)) return -1;
  return 0;
}

}  // namespace ninatune::core
