// The motor reference of the cascade: the inverse of the elastic-torque map (paper Eq. (51)),
// in link-side coordinates, per joint,
//
//   beta_r_dot = -(k_s/k_d) beta_r + (tau_alpha + k_s alpha)/k_d + alpha_dot,
//
// i.e. tau_alpha = k_s (beta_r - alpha) + k_d (beta_r_dot - alpha_dot) exactly. It is a
// first-order lag with time constant k_d/k_s (0.57 ms / 0.37 ms on the Table 1 arm, 1.7 ms
// on the rig), so a 1 kHz controller must not update it with forward Euler. With the
// input c = (tau_alpha + k_s alpha)/k_d + alpha_dot held over one period T the exact update is
//
//   beta_r[k+1] = exp(-a T) beta_r[k] + (1 - exp(-a T)) c / a,   a = k_s/k_d.
//
// beta_r(0) = alpha(0) + tau_alpha(0)/k_s makes beta_r_dot(0) = alpha_dot(0) (otherwise it
// jumps by about tau_alpha/k_d). k_s and k_d here are the controller's nominal values (from
// identification), not the simulated plant's.
#pragma once

#include <cmath>

namespace ninatune::controllers {

struct InverseMap {
  double k_s = 1.0;  // N m/rad
  double k_d = 1.0;  // N m s/rad
};

template <typename T>
T MotorReferenceInput(const InverseMap& m, const T& tau_alpha, const T& alpha, const T& alpha_dot) {
  return (tau_alpha + T(m.k_s) * alpha) / T(m.k_d) + alpha_dot;
}

template <typename T>
T MotorReferenceRate(const InverseMap& m, const T& beta_r, const T& input) {
  return -T(m.k_s / m.k_d) * beta_r + input;
}

template <typename T>
T InitialMotorReference(const InverseMap& m, const T& alpha, const T& tau_alpha) {
  return alpha + tau_alpha / T(m.k_s);
}

// The exact zero-order-hold update of Eq. (51) over one period T, with its factors
// a = k_s/k_d and exp(-a T) computed once: a sampled run takes the same period every
// sample, and the exponential was a tenth of its controller's instructions.
class MotorReferenceStep {
 public:
  MotorReferenceStep(const InverseMap& m, double period)
      : a_(m.k_s / m.k_d), decay_(std::exp(-a_ * period)), gain_(1.0 - decay_) {}
  double operator()(double beta_r, double input) const { return decay_ * beta_r + gain_ * input / a_; }

 private:
  double a_;
  double decay_;
  double gain_;  // 1 - exp(-a T)
};

// Exact zero-order-hold update of Eq. (51) over one period.
inline double StepMotorReference(const InverseMap& m, double beta_r, double input, double period) {
  return MotorReferenceStep(m, period)(beta_r, input);
}

}  // namespace ninatune::controllers
