// What a per-side control law (all joints of the load side, or of the motor side) sees and
// returns. The cascade (cascade_controller.h) runs one law on each side.
#pragma once

#include <array>
#include <vector>

#include "src/core/smooth.h"
#include "src/models/joint_types.h"

namespace ninatune::controllers {

template <typename T>
struct SideSignals {
  models::JointVector<T> ref, ref_dot, ref_ddot;  // reference and derivatives
  models::JointVector<T> position, velocity;      // measured
};

// The same signals held by reference, which the cascade passes at every evaluation instead
// of copying its vectors; a side law's Evaluate reads either.
template <typename T>
struct SideSignalsView {
  const models::JointVector<T>& ref;
  const models::JointVector<T>& ref_dot;
  const models::JointVector<T>& ref_ddot;
  const models::JointVector<T>& position;
  const models::JointVector<T>& velocity;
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

// What one joint's law computed, before saturation.
template <typename T>
struct JointLawValues {
  T error, xi, raw_torque, f_hat;
  T w_hat = T(0), fs_hat = T(0);  // NINA's two estimates; FT-SMC records its nu as fs_hat
};

// Records joint j of `out`: the law's values, and its torque saturated at the joint's limit
// (torque_limits[j]; no entry, or a limit core::Saturate takes as none: 0, negative, NaN, infinite) with the direction it was clipped in.
template <typename T>
void SetJointResult(int j, const JointLawValues<T>& law, const std::vector<double>& torque_limits,
                    SideResult<T>* out) {
  const double limit = j < static_cast<int>(torque_limits.size()) ? torque_limits[j] : 0.0;
  out->error[j] = law.error;
  out->xi[j] = law.xi;
  out->raw_torque[j] = law.raw_torque;
  out->torque[j] = core::Saturate(law.raw_torque, limit);
  out->saturation[j] = core::SaturationDirection(law.raw_torque, limit);
  out->f_hat[j] = law.f_hat;
  out->w_hat[j] = law.w_hat;
  out->fs_hat[j] = law.fs_hat;
}

}  // namespace ninatune::controllers
