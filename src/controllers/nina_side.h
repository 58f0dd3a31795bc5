// NINA on one side of the cascade: one independent law (nina_law.h) per joint, states
// [W_hat_1, F_hat_s_1, W_hat_2, F_hat_s_2, ...]. Immutable; thread-safe to share.
#pragma once

#include <vector>

#include "src/controllers/controller_config.h"
#include "src/controllers/side_law.h"
#include "src/core/smooth.h"

namespace ninatune::controllers {

class NinaSide {
 public:
  NinaSide(std::vector<NinaSubsystem> subsystems, std::vector<double> torque_limit,
           bool conditional_integration)
      : subsystems_(std::move(subsystems)),
        torque_limit_(std::move(torque_limit)),
        conditional_integration_(conditional_integration) {}

  int num_joints() const { return static_cast<int>(subsystems_.size()); }
  int num_states() const { return kNinaStateCount * num_joints(); }
  const NinaSubsystem& subsystem(int joint) const { return subsystems_[joint]; }
  double lambda(int joint) const { return subsystems_[joint].gains.Lambda; }

  void InitialState(const SideSignals<double>& /*measured*/, double* state) const {
    for (int j = 0; j < num_joints(); ++j) {
      state[kNinaStateCount * j + kWHat] = subsystems_[j].w_hat0;
      state[kNinaStateCount * j + kFsHat] = subsystems_[j].fs_hat0;
    }
  }

  // Evaluates every joint's law; writes the adaptive-state derivatives to `state_dot`
  // (may be null when only the outputs are wanted).
  template <typename Signals, typename T>
  void Evaluate(const Signals& in, const T* state, SideResult<T>* out, T* state_dot) const {
    const int n = num_joints();
    ResizeSideResult(n, out);
    for (int j = 0; j < n; ++j) {
      const T e = in.ref[j] - in.position[j];
      const T e_dot = in.ref_dot[j] - in.velocity[j];
      const T w_hat = state[kNinaStateCount * j + kWHat];
      const T fs_hat = state[kNinaStateCount * j + kFsHat];
      NinaOutput<T> law = EvaluateNina(subsystems_[j].gains, e, e_dot, w_hat, fs_hat);
      SetJointResult(j,
                     {.error = e, .xi = law.xi, .raw_torque = law.torque, .f_hat = law.f_hat,
                      .w_hat = w_hat, .fs_hat = fs_hat},
                     torque_limit_, out);
      if (conditional_integration_) HoldNinaIntegration(out->saturation[j], &law);
      if (state_dot != nullptr) {
        state_dot[kNinaStateCount * j + kWHat] = law.w_hat_dot;
        state_dot[kNinaStateCount * j + kFsHat] = law.fs_hat_dot;
      }
    }
  }

 private:
  std::vector<NinaSubsystem> subsystems_;
  std::vector<double> torque_limit_;
  bool conditional_integration_;
};

}  // namespace ninatune::controllers
