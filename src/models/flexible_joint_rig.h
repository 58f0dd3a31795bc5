// The single-joint flexible rig of the paper's Section 7 (Table 5): servo motor, harmonic
// drive of ratio eta, elastic element, torque sensor, link with an end load hanging down at
// q = 0. The motor encoder reads the motor shaft (qm = eta * theta).
//
//   link         J_load q_ddot + b_load q_dot + g_load sin(q) = tau_e (+ tau_dist)
//   motor shaft  J_motor qm_ddot + b_motor qm_dot + tau_c_motor tanh(qm_dot/v_c) + tau_e/eta
//                = tau_motor
//   spring       tau_e = k_s (qm/eta - q) + k_d (qm_dot/eta - q_dot)
//
// The gear ratio and v_c are known hardware constants, not identified parameters.
// Table 5: J_load 1.090 (2 kg) / 1.840 (4 kg) kg m^2; g_load 15.12 / 24.08 N m;
// J_motor 4.65e-4 kg m^2; k_s 927 N m/rad; k_d 1.54 N m s/rad; eta 50; no friction given.
#pragma once

#include <array>
#include <cmath>

#include "src/models/flexible_joint_dynamics.h"
#include "src/models/parameter_set.h"

namespace ninatune::models {

template <typename T>
struct RigParameters : ParameterSet<RigParameters, T> {
  T J_load = T(1.090);       // kg m^2, link and end load about the joint
  T b_load = T(0.0);         // N m s/rad, link-side viscous friction
  T g_load = T(15.12);       // N m, gravity torque amplitude (m g r; < 0: q = 0 above the pivot's horizontal)
  T k_s = T(927.0);          // N m/rad, joint stiffness (link side)
  T k_d = T(1.54);           // N m s/rad, joint damping (link side)
  T J_motor = T(4.65e-4);    // kg m^2, motor-shaft inertia
  T b_motor = T(0.0);        // N m s/rad, motor-shaft viscous friction
  T tau_c_motor = T(0.0);    // N m, motor-shaft Coulomb friction

  static constexpr auto Fields() {
    using P = RigParameters;
    return std::array<ParameterField<P, T>, 8>{{
        {"J_load", "kg m^2", &P::J_load},
        {"b_load", "N m s/rad", &P::b_load},
        {"g_load", "N m", &P::g_load},
        {"k_s", "N m/rad", &P::k_s},
        {"k_d", "N m s/rad", &P::k_d},
        {"J_motor", "kg m^2", &P::J_motor},
        {"b_motor", "N m s/rad", &P::b_motor},
        {"tau_c_motor", "N m", &P::tau_c_motor},
    }};
  }
};

// Known constants of a rig.
struct RigConstants {
  double gear_ratio = 50.0;         // eta
  double coulomb_velocity = 0.05;   // v_c, rad/s on the motor shaft
};

template <typename T>
class FlexibleJointRig {
 public:
  FlexibleJointRig() = default;
  FlexibleJointRig(const RigParameters<T>& parameters, const RigConstants& constants)
      : parameters_(parameters), constants_(constants) {}

  static constexpr int num_joints() { return 1; }
  const RigParameters<T>& parameters() const { return parameters_; }
  const RigConstants& constants() const { return constants_; }

  template <typename U>
  FlexibleJointRig<U> cast() const {
    return FlexibleJointRig<U>(parameters_.template cast<U>(), constants_);
  }

  void LinkTerms(const JointVector<T>& q, const JointVector<T>& q_dot, JointMatrix<T>* mass,
                 JointMatrix<T>* mass_dot, JointVector<T>* bias) const {
    mass->resize(1, 1);
    (*mass)(0, 0) = LinkInertia();
    mass_dot->resize(1, 1);
    (*mass_dot)(0, 0) = T(0);
    bias->resize(1);
    (*bias)[0] = LinkBias(q[0], q_dot[0]);
  }
  // The link side as scalars (models::ScalarJointModel): M = J_load, bias = b_load q_dot +
  // g_load sin q.
  const T& LinkInertia() const { return parameters_.J_load; }
  T LinkBias(const T& q, const T& q_dot) const {
    using std::sin;
    return parameters_.b_load * q_dot + parameters_.g_load * sin(q);
  }

  T PotentialEnergy(const JointVector<T>& q) const {
    using std::cos;
    return parameters_.g_load * (T(1) - cos(q[0]));
  }

  MotorSide<T> Motor(int /*joint*/) const {
    return {parameters_.J_motor, parameters_.b_motor,  parameters_.tau_c_motor,
            constants_.coulomb_velocity, constants_.gear_ratio, parameters_.k_s,
            parameters_.k_d};
  }

 private:
  RigParameters<T> parameters_;
  RigConstants constants_;
};

}  // namespace ninatune::models
