// The NINA adaptive law of one subsystem (paper Eq. (7), (18), (27), (29)-(30), (36)):
//
//   e = r - y,   xi = Lambda e + e_dot                                   (7)
//   sigma(xi) = xi / (theta_s + |xi|)                                   (18)
//   tau = K xi + F_hat_s + W_hat sigma(xi)                              (36)
//   W_hat_dot   = -A xi^2 W_hat   + B sigma(xi) xi                      (29)
//   F_hat_s_dot = -A xi^2 F_hat_s + B xi                                (30)
//
// The estimate of the lumped nonlinearity is F_hat = F_hat_s + W_hat sigma(xi) (27).
// The law is model-free: it sees only its own subsystem's tracking error.
#pragma once

#include <array>

#include "src/core/smooth.h"
#include "src/models/parameter_set.h"

namespace ninatune::controllers {

template <typename T>
struct NinaGains : models::ParameterSet<NinaGains, T> {
  T theta_s = T(1.0);  // shaping factor of sigma, same unit as xi (rad/s)
  T K = T(1.0);        // feedback gain, N m s/rad
  T A = T(0.0);        // squared-error correction gain (leakage), 1/(rad/s)^2/s
  T B = T(0.0);        // adaptation gain, N m/(rad/s)/s
  T Lambda = T(1.0);   // error-filter corner, 1/s

  static constexpr auto Fields() {
    using P = NinaGains;
    return std::array<models::ParameterField<P, T>, 5>{{
        {"theta_s", "rad/s", &P::theta_s},
        {"K", "N m s/rad", &P::K},
        {"A", "s/rad^2", &P::A},
        {"B", "N m/rad", &P::B},
        {"Lambda", "1/s", &P::Lambda},
    }};
  }
};

// Index of the adaptive states of one subsystem.
enum NinaState { kWHat = 0, kFsHat = 1, kNinaStateCount = 2 };

template <typename T>
struct NinaOutput {
  T xi;          // synthetic error, rad/s
  T sigma;       // sigma(xi), dimensionless
  T torque;      // unsaturated law output, N m
  T f_hat;       // F_hat_s + W_hat sigma(xi), N m
  T w_hat_dot;   // dW_hat/dt
  T fs_hat_dot;  // dF_hat_s/dt
};

template <typename T>
NinaOutput<T> EvaluateNina(const NinaGains<double>& g, const T& e, const T& e_dot,
                           const T& w_hat, const T& fs_hat) {
  NinaOutput<T> out;
  out.xi = T(g.Lambda) * e + e_dot;
  out.sigma = out.xi / (T(g.theta_s) + core::Abs(out.xi));
  out.f_hat = fs_hat + w_hat * out.sigma;
  out.torque = T(g.K) * out.xi + out.f_hat;
  const T leak = T(g.A) * out.xi * out.xi;
  out.w_hat_dot = -leak * w_hat + T(g.B) * out.sigma * out.xi;
  out.fs_hat_dot = -leak * fs_hat + T(g.B) * out.xi;
  return out;
}

// Conditional integration (an addition to the paper, DESIGN.md section 3): while the output
// is saturated in `direction` (+1 above the limit, -1 below), an estimate does not integrate
// in the direction that would push the output further into saturation.
template <typename T>
void HoldNinaIntegration(int direction, NinaOutput<T>* out) {
  if (direction == 0) return;
  const T d = T(direction);
  if (d * out->fs_hat_dot > T(0)) out->fs_hat_dot = T(0);
  if (d * out->w_hat_dot * out->sigma > T(0)) out->w_hat_dot = T(0);
}

}  // namespace ninatune::controllers
