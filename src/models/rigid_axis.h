// A rigid axis (a rig whose joint stiffness tends to infinity), as in the EMPS benchmark:
//
//   M q_ddot + F_v q_dot + F_c sign(q_dot) + offset = tau
//
// sign() is smoothed as tanh(q_dot / v_c). State x = [q, q_dot].
#pragma once

#include <array>

#include "src/core/smooth.h"
#include "src/models/parameter_set.h"

namespace ninatune::models {

template <typename T>
struct RigidAxisParameters : ParameterSet<RigidAxisParameters, T> {
  T M = T(1.0);        // kg (or kg m^2 for a rotary axis), moving inertia
  T F_v = T(0.0);      // N s/m, viscous friction
  T F_c = T(0.0);      // N, Coulomb friction
  T offset = T(0.0);   // N, constant force offset

  static constexpr auto Fields() {
    using P = RigidAxisParameters;
    return std::array<ParameterField<P, T>, 4>{{
        {"M", "kg", &P::M}, {"F_v", "N s/m", &P::F_v}, {"F_c", "N", &P::F_c},
        {"offset", "N", &P::offset},
    }};
  }
};

template <typename T>
class RigidAxis {
 public:
  RigidAxis() = default;
  RigidAxis(const RigidAxisParameters<T>& parameters, double coulomb_velocity)
      : parameters_(parameters), coulomb_velocity_(coulomb_velocity) {}

  static constexpr int kStateSize = 2;
  const RigidAxisParameters<T>& parameters() const { return parameters_; }
  double coulomb_velocity() const { return coulomb_velocity_; }

  template <typename U>
  RigidAxis<U> cast() const {
    return RigidAxis<U>(parameters_.template cast<U>(), coulomb_velocity_);
  }

  // Force the friction and offset take from the drive at velocity q_dot.
  T FrictionForce(const T& q_dot) const {
    return parameters_.F_v * q_dot +
           parameters_.F_c * core::SmoothSign(q_dot, coulomb_velocity_) + parameters_.offset;
  }

  // x_dot = f(x, tau) with x = [q, q_dot].
  void Derivative(const T* x, const T& force, T* x_dot) const {
    x_dot[0] = x[1];
    x_dot[1] = (force - FrictionForce(x[1])) / parameters_.M;
  }

 private:
  RigidAxisParameters<T> parameters_;
  double coulomb_velocity_ = 1e-3;  // m/s
};

}  // namespace ninatune::models
