// What a per-side control law (all joints of the load side, or of the motor side) sees and
// returns. The cascade (cascade_controller.h) runs one law on each side.
#pragma once

#include <array>

#include "src/models/joint_types.h"

namespace ninatune::controllers {

template <typename T>
struct SideSignals {
  models::JointVector<T> ref, ref_dot, ref_ddot;  // reference and derivatives
  models::JointVector<T> position, velocity;      // measured
};

template <typename T>
struct SideResult {
  models::JointVector<T> error;         // e = r - y
  models::JointVector<T> xi;            // synthetic error Lambda e + e_dot
  models::JointVector<T> raw_torque;    // law output before saturation
  models::JointVector<T> torque;        // after saturation
  models::JointVector<T> f_hat;         // estimate of the lumped nonlinearity F
  models::JointVector<T> w_hat, fs_hat; // NINA's two estimates (zero for other laws)
  std::array<int, models::kMaxJoints> saturation{};  // +1 / -1 when clipped, else 0
};

template <typename T>
void ResizeSideResult(int n, SideResult<T>* out) {
  out->error.resize(n);
  out->xi.resize(n);
  out->raw_torque.resize(n);
  out->torque.resize(n);
  out->f_hat.resize(n);
  out->w_hat.resize(n);
  out->fs_hat.resize(n);
}

}  // namespace ninatune::controllers
