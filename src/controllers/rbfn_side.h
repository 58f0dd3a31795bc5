// "Classical RBFN-based adaptive control" baseline (the paper's ref. [51]) on one side of the
// cascade. A RECONSTRUCTION: the cited paper could not be identified; this is the
// filtered-error radial-basis-function controller of Lewis et al. and J. Liu that
// ../shared/baselines.md section 3 derives from the paper's description (Section 7.2: the
// inputs Lambda e + r_dot, Lambda e_dot + r_ddot, q, q_dot; five hidden neurons per side).
//
// For the n joints of one side, with zeta = Lambda e + e_dot (per joint):
//   x     = [r_dot + Lambda e (n), r_ddot + Lambda e_dot (n), q (n), q_dot (n)]
//   x_bar = clip(x / s, -2, 2)              (normalisation per input group; not in the paper,
//                                            but without it the Gaussians vanish)
//   h_i   = exp(-|x_bar - c_i|^2 / (2 b^2)),  i = 1..m, centres on the diagonal of the box,
//           every component of c_i = -1 + 2 (i - 1)/(m - 1)   (-1, -0.5, 0, 0.5, 1 for m = 5)
//   tau   = K zeta + W_hat^T h,    F_hat = W_hat^T h,    W_hat in R^{m x n}, W_hat(0) = 0
//   W_hat_dot = Gamma (h zeta^T - kappa |zeta| W_hat)     (Lewis e-modification)
// r_ddot is not available to a model-free motor side: it is estimated by a dirty derivative
// of r_dot, d = (r_dot - y) / tau_f with y_dot = d (one state per joint), when
// `ref_ddot_filter` = tau_f > 0. State: [W_hat (m x n, row-major by unit), y (n, if filtered)].
#pragma once

#include <array>
#include <cmath>
#include <vector>

#include "src/controllers/side_law.h"
#include "src/core/smooth.h"

namespace ninatune::controllers {

struct RbfnJointGains {
  double Lambda = 5.0;  // 1/s
  double K = 5.0;       // N m s/rad
};

struct RbfnOptions {
  int units = 5;                 // m, Gaussian hidden units
  double width = 3.0;            // b, in normalised units
  double gamma = 1000.0;         // Gamma, adaptation gain
  double kappa = 1e-3;           // e-modification gain
  // Normalisation scales of the four input groups (rad/s, rad/s^2, rad, rad/s).
  std::array<double, 4> input_scale = {1.5, 3.0, 1.5, 1.5};
  double ref_ddot_filter = 0.0;  // tau_f, s; 0 = use the given r_ddot
};

class RbfnSide {
 public:
  RbfnSide(std::vector<RbfnJointGains> gains, RbfnOptions options, std::vector<double> torque_limit,
           bool conditional_integration)
      : gains_(std::move(gains)),
        options_(options),
        torque_limit_(std::move(torque_limit)),
        conditional_integration_(conditional_integration) {}

  int num_joints() const { return static_cast<int>(gains_.size()); }
  int num_weights() const { return options_.units * num_joints(); }
  bool filtered() const { return options_.ref_ddot_filter > 0.0; }
  int num_states() const { return num_weights() + (filtered() ? num_joints() : 0); }
  double lambda(int joint) const { return gains_[joint].Lambda; }
  const RbfnOptions& options() const { return options_; }

  // W_hat(0) = 0; the derivative filter starts at r_dot(0) (no initial spike).
  void InitialState(const SideSignals<double>& in, double* state) const {
    for (int i = 0; i < num_weights(); ++i) state[i] = 0.0;
    if (filtered()) {
      for (int j = 0; j < num_joints(); ++j) state[num_weights() + j] = in.ref_dot[j];
    }
  }

  // Hidden-layer outputs h (size m) at the normalised inputs of `in`.
  template <typename Signals, typename T>
  void Hidden(const Signals& in, const models::JointVector<T>& r_ddot, T* h) const {
    using std::exp;
    const int n = num_joints();
    const int m = options_.units;
    T dist2[16];
    for (int i = 0; i < m; ++i) dist2[i] = T(0);
    for (int j = 0; j < n; ++j) {
      const double lambda_j = gains_[j].Lambda;
      const T e = in.ref[j] - in.position[j];
      const T e_dot = in.ref_dot[j] - in.velocity[j];
      const std::array<T, 4> x = {in.ref_dot[j] + T(lambda_j) * e, r_ddot[j] + T(lambda_j) * e_dot,
                                  in.position[j], in.velocity[j]};
      for (int g = 0; g < 4; ++g) {
        T x_bar = x[g] / T(options_.input_scale[g]);
        if (x_bar > T(2)) x_bar = T(2);
        if (x_bar < T(-2)) x_bar = T(-2);
        for (int i = 0; i < m; ++i) {
          const T d = x_bar - T(Centre(i));
          dist2[i] += d * d;
        }
      }
    }
    const double two_b2 = 2.0 * options_.width * options_.width;
    for (int i = 0; i < m; ++i) h[i] = exp(-dist2[i] / T(two_b2));
  }

  template <typename Signals, typename T>
  void Evaluate(const Signals& in, const T* state, SideResult<T>* out, T* state_dot) const {
    const int n = num_joints();
    const int m = options_.units;
    ResizeSideResult(n, out);
    models::JointVector<T> r_ddot = in.ref_ddot;
    if (filtered()) {
      for (int j = 0; j < n; ++j) {
        r_ddot[j] = (in.ref_dot[j] - state[num_weights() + j]) / T(options_.ref_ddot_filter);
        if (state_dot != nullptr) state_dot[num_weights() + j] = r_ddot[j];
      }
    }
    T h[16];
    Hidden(in, r_ddot, h);
    T zeta_norm2 = T(0);
    for (int j = 0; j < n; ++j) {
      const T e = in.ref[j] - in.position[j];
      const T e_dot = in.ref_dot[j] - in.velocity[j];
      const T zeta = T(gains_[j].Lambda) * e + e_dot;
      T f_hat = T(0);
      for (int i = 0; i < m; ++i) f_hat += state[i * n + j] * h[i];
      const T raw = T(gains_[j].K) * zeta + f_hat;
      SetJointResult(j, {.error = e, .xi = zeta, .raw_torque = raw, .f_hat = f_hat}, torque_limit_,
                     out);
      zeta_norm2 += zeta * zeta;
    }
    if (state_dot == nullptr) return;
    using std::sqrt;
    const T zeta_norm = zeta_norm2 > T(0) ? T(sqrt(zeta_norm2)) : T(0);
    for (int j = 0; j < n; ++j) {
      const T zeta = out->xi[j];
      for (int i = 0; i < m; ++i) {
        T w_dot = T(options_.gamma) *
                  (h[i] * zeta - T(options_.kappa) * zeta_norm * state[i * n + j]);
        // Conditional integration (DESIGN.md section 3): W_hat_ij moves F_hat_j by w_dot h_i.
        const int dir = out->saturation[j];
        if (conditional_integration_ && dir != 0 && T(dir) * w_dot * h[i] > T(0)) w_dot = T(0);
        state_dot[i * n + j] = w_dot;
      }
    }
  }

  double Centre(int unit) const {
    const int m = options_.units;
    return m == 1 ? 0.0 : -1.0 + 2.0 * unit / (m - 1);
  }

 private:
  std::vector<RbfnJointGains> gains_;
  RbfnOptions options_;
  std::vector<double> torque_limit_;
  bool conditional_integration_;
};

}  // namespace ninatune::controllers
