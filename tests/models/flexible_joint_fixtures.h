// Plants and helpers shared by the flexible-joint model tests (flexible_joint_models_test.cc,
// flexible_joint_closed_forms_test.cc).
#pragma once

#include <initializer_list>
#include <vector>

#include "src/models/flexible_joint_dynamics.h"
#include "src/models/flexible_joint_rig.h"
#include "src/models/two_link_flexible_arm.h"

namespace ninatune::models::testing {

using Arm = TwoLinkFlexibleArm<double>;
using Rig = FlexibleJointRig<double>;

inline TwoLinkParameters<double> TableOne() { return TwoLinkParameters<double>{}; }

// Table 5 (2 kg load) with friction switched on so that every parameter matters.
inline RigParameters<double> RigWithFriction() {
  RigParameters<double> p;
  p.b_load = 0.3;
  p.b_motor = 1.2e-3;
  p.tau_c_motor = 0.05;
  return p;
}

inline JointVector<double> Vec(std::initializer_list<double> values) {
  JointVector<double> v(static_cast<int>(values.size()));
  int i = 0;
  for (double x : values) v[i++] = x;
  return v;
}

template <typename Model>
std::vector<double> Derivative(const Model& model, const std::vector<double>& x,
                               const JointVector<double>& torque,
                               const JointVector<double>& disturbance) {
  std::vector<double> x_dot(x.size());
  FlexibleJointDerivative(model, x.data(), torque, disturbance, x_dot.data());
  return x_dot;
}

}  // namespace ninatune::models::testing
