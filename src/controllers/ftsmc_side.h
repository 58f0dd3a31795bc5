// FT-SMC baseline (the paper's ref. [46]) on one side of the cascade. A RECONSTRUCTION: the
// cited paper could not be identified; this is the super-twisting finite-time sliding-mode
// law that ../shared/baselines.md section 2 derives from what the paper says of [46]
// (Levant's super-twisting algorithm with an integral term that estimates the lumped
// nonlinearity, plus the optional asymptotically convergent differentiators). Per channel j:
//
//   s_j = xi_j = Lambda_j e_j + e_dot_j     (+ lambda2 sig(e_j)^gamma, optional terminal term)
//   tau_j = K_j s_j + k1_j sig(s_j)^(1/2) + nu_j,    nu_dot_j = k2_j sgn(s_j),    F_hat_j = nu_j
//
// with sig(x)^a = |x|^a sgn(x). For integration, sgn and sig^(1/2) pass through a boundary
// layer eps (sgn(s) ~ s / (|s| + eps), sig(s)^(1/2) ~ s / sqrt(|s| + eps)); eps = 0 gives the
// exact functions. Options (off by default, as in the paper's comparison):
//   reference shaping (load side): a critically damped filter per joint, started at the
//     measured state and fed forward with the reference derivatives,
//       x1_dot = x2,  x2_dot = r_ddot - 2 R (x2 - r_dot) - R^2 (x1 - r);
//     the law then tracks (x1, x2, x2_dot) instead of (r, r_dot, r_ddot);
//   Levant's robust exact differentiator of order 1 on e (when velocities are not measured):
//       z0_dot = -1.5 L^(1/2) sig(z0 - e)^(1/2) + z1,  z1_dot = -1.1 L sgn(z0 - e);
//     z1 replaces e_dot.
// State per joint: [nu, (x1, x2 with shaping), (z0, z1 with the differentiator)].
#pragma once

#include <array>
#include <cmath>
#include <vector>

#include "src/controllers/side_law.h"
#include "src/core/smooth.h"
#include "src/models/parameter_set.h"

namespace ninatune::controllers {

template <typename T>
struct FtSmcGains : models::ParameterSet<FtSmcGains, T> {
  T Lambda = T(5.0);          // 1/s, sliding-surface corner
  T K = T(5.0);               // N m s/rad, linear feedback
  T k1 = T(1.0);              // N m/(rad/s)^(1/2), super-twisting proportional gain
  T k2 = T(1.0);              // N m/s, super-twisting integral gain (must exceed |F_dot|)
  T terminal_lambda = T(0.0); // N m... lambda2 of the fast-terminal term; 0 = off
  T terminal_gamma = T(0.6);  // gamma in [1/2, 1)

  static constexpr auto Fields() {
    using P = FtSmcGains;
    return std::array<models::ParameterField<P, T>, 6>{{
        {"Lambda", "1/s", &P::Lambda},
        {"K", "N m s/rad", &P::K},
        {"k1", "N m s^0.5/rad^0.5", &P::k1},
        {"k2", "N m/s", &P::k2},
        {"terminal_lambda", "1/s", &P::terminal_lambda},
        {"terminal_gamma", "", &P::terminal_gamma},
    }};
  }
};

struct FtSmcOptions {
  double boundary_layer = 1e-3;      // eps, rad/s; 0 = exact sign
  double reference_shaping = 0.0;    // R, rad/s; 0 = off (used on the load side only)
  double differentiator_lipschitz = 0.0;  // L of the RED, rad/s^2; 0 = off
};

template <typename T>
T SmoothedSign(const T& s, double eps) {
  if (eps <= 0.0) return s > T(0) ? T(1) : (s < T(0) ? T(-1) : T(0));
  return s / (core::Abs(s) + T(eps));
}

// sig(s)^(1/2) with the boundary layer.
template <typename T>
T SmoothedSqrtSig(const T& s, double eps) {
  using std::sqrt;
  if (eps <= 0.0) {
    const T a = core::Abs(s);
    return a > T(0) ? T(sqrt(a) * SmoothedSign(s, 0.0)) : T(0);
  }
  return s / sqrt(core::Abs(s) + T(eps));
}

class FtSmcSide {
 public:
  FtSmcSide(std::vector<FtSmcGains<double>> gains, FtSmcOptions options, bool shaping_allowed,
            std::vector<double> torque_limit, bool conditional_integration)
      : gains_(std::move(gains)),
        options_(options),
        shaping_(shaping_allowed && options.reference_shaping > 0.0),
        differentiator_(options.differentiator_lipschitz > 0.0),
        torque_limit_(std::move(torque_limit)),
        conditional_integration_(conditional_integration) {}

  int num_joints() const { return static_cast<int>(gains_.size()); }
  int states_per_joint() const { return 1 + (shaping_ ? 2 : 0) + (differentiator_ ? 2 : 0); }
  int num_states() const { return states_per_joint() * num_joints(); }
  double lambda(int joint) const { return gains_[joint].Lambda; }

  // nu(0) = 0; the shaping filter starts at the measured state (no initial error), the
  // differentiator at z0 = e(0), z1 = 0.
  void InitialState(const SideSignals<double>& in, double* state) const {
    for (int j = 0; j < num_joints(); ++j) {
      double* x = state + states_per_joint() * j;
      int k = 0;
      x[k++] = 0.0;
      if (shaping_) {
        x[k++] = in.position[j];
        x[k++] = in.velocity[j];
      }
      if (differentiator_) {
        x[k++] = in.ref[j] - in.position[j];
        x[k++] = 0.0;
      }
    }
  }

  template <typename Signals, typename T>
  void Evaluate(const Signals& in, const T* state, SideResult<T>* out, T* state_dot) const {
    const int n = num_joints();
    ResizeSideResult(n, out);
    const double eps = options_.boundary_layer;
    for (int j = 0; j < n; ++j) {
      const FtSmcGains<double>& g = gains_[j];
      const T* x = state + states_per_joint() * j;
      T* dx = state_dot == nullptr ? nullptr : state_dot + states_per_joint() * j;
      int k = 1;
      T r = in.ref[j], r_dot = in.ref_dot[j];
      if (shaping_) {
        const double R = options_.reference_shaping;
        const T x1 = x[k], x2 = x[k + 1];
        const T x2_dot = in.ref_ddot[j] - T(2 * R) * (x2 - in.ref_dot[j]) - T(R * R) * (x1 - in.ref[j]);
        if (dx != nullptr) {
          dx[k] = x2;
          dx[k + 1] = x2_dot;
        }
        r = x1;
        r_dot = x2;
        k += 2;
      }
      const T e = r - in.position[j];
      T e_dot = r_dot - in.velocity[j];
      if (differentiator_) {
        using std::sqrt;
        const double L = options_.differentiator_lipschitz;
        const T z0 = x[k], z1 = x[k + 1];
        if (dx != nullptr) {
          dx[k] = T(-1.5 * std::sqrt(L)) * SmoothedSqrtSig(T(z0 - e), eps) + z1;
          dx[k + 1] = T(-1.1 * L) * SmoothedSign(T(z0 - e), eps);
        }
        e_dot = z1;
      }
      T s = T(g.Lambda) * e + e_dot;
      if (g.terminal_lambda > 0.0) {
        using std::pow;
        const T magnitude = core::Abs(e) + T(1e-9);
        s += T(g.terminal_lambda) * e * T(pow(magnitude, g.terminal_gamma - 1.0));
      }
      const T nu = x[0];
      const T raw = T(g.K) * s + T(g.k1) * SmoothedSqrtSig(s, eps) + nu;
      SetJointResult(j,
                     {.error = in.ref[j] - in.position[j], .xi = s, .raw_torque = raw, .f_hat = nu,
                      .fs_hat = nu},
                     torque_limit_, out);
      if (dx != nullptr) {
        T nu_dot = T(g.k2) * SmoothedSign(s, eps);
        // Conditional integration (DESIGN.md section 3) as for NINA.
        if (conditional_integration_ && out->saturation[j] != 0 &&
            T(out->saturation[j]) * nu_dot > T(0)) {
          nu_dot = T(0);
        }
        dx[0] = nu_dot;
      }
    }
  }

 private:
  std::vector<FtSmcGains<double>> gains_;
  FtSmcOptions options_;
  bool shaping_;
  bool differentiator_;
  std::vector<double> torque_limit_;
  bool conditional_integration_;
};

}  // namespace ninatune::controllers
