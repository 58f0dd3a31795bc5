// The models as the output-error fit sees them: a flat parameter array in ParameterNames()
// order, a state, one input (motor torque or force, held constant over a sample: the
// zero-order hold of a digital drive) and the measured outputs; plus a fixed-step RK4 that
// is templated on the scalar so that Ceres differentiates through it (ceres::Jet). No Ceres
// header here: the same code runs the validation simulations in double.
//
// Rig (models::FlexibleJointRig through models::FlexibleJointDerivative), x = [q_load,
// q_motor, q_load_dot, q_motor_dot], the link driven also by the constant link torque
// tau_load_bias (parameter 10: J_load q_ddot + b_load q_dot + g_load sin q + tau_load_bias =
// tau_e, i.e. a link-side disturbance -tau_load_bias; 0 and fixed unless the spec says
// `load_bias: estimate`, see experiment_spec.h), outputs [q_load + q_load_offset, q_motor, tau_load] with
// tau_load = k_s (q_motor/eta - q_load) + k_d (q_motor_dot/eta - q_load_dot) + tau_sensor_offset:
// the load encoder's zero offset is a property of the sensor, so the spring and gravity see
// the true q_load (the state) and only the measurement carries it.
// Rigid axis (models::RigidAxis), x = [q, q_dot], output [q].
#pragma once

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "src/models/flexible_joint_dynamics.h"
#include "src/models/flexible_joint_rig.h"
#include "src/models/rigid_axis.h"

namespace ninatune::identification {

struct ShootingConstants {
  double gear_ratio = 1.0;
  double coulomb_velocity = 0.05;
};

struct RigShootingModel {
  static constexpr int kStateSize = 4;
  static constexpr int kNumParameters = 11;
  static constexpr int kNumOutputs = 3;
  static constexpr int kLoadEncoderOffset = 9;  // index of q_load_offset
  static constexpr int kLoadBias = 10;          // index of tau_load_bias
  // Positions among the states (index into the outputs for their noise level).
  static constexpr int kPositionStates = 2;

  // The rig and the constant link torque it carries.
  template <typename T>
  struct Plant {
    models::FlexibleJointRig<T> rig;
    T load_bias;  // tau_load_bias, N m (link side)
  };

  template <typename T>
  static Plant<T> Rig(const T* p, const ShootingConstants& c) {
    const models::RigParameters<T> parameters = models::RigParameters<T>::FromArray(p);
    return {models::FlexibleJointRig<T>(parameters, {c.gear_ratio, c.coulomb_velocity}),
            p[kLoadBias]};
  }

  template <typename T>
  static void Derivative(const Plant<T>& plant, const T* x, double input, T* x_dot) {
    models::JointVector<T> torque(1), disturbance(1);
    torque[0] = T(input);
    disturbance[0] = -plant.load_bias;
    models::FlexibleJointDerivative(plant.rig, x, torque, disturbance, x_dot);
  }

  // The stiffest slope of a velocity's own derivative, 1/s: the motor's
  // (b_motor + tau_c_motor / v_c + k_d / eta^2) / J_motor (tau_c tanh(v / v_c) has the slope
  // tau_c / v_c inside the Coulomb band) or the link's (b_load + k_d) / J_load.
  static double StiffestSlope(const double* p, const ShootingConstants& c) {
    const double eta2 = c.gear_ratio * c.gear_ratio;
    const double motor = (p[6] + p[7] / c.coulomb_velocity + p[4] / eta2) / p[5];
    const double load = (p[1] + p[4]) / p[0];
    return std::max(motor, load);
  }

  template <typename T>
  static void Outputs(const T* p, const ShootingConstants& c, const T* x, T* y) {
    y[0] = x[0] + p[kLoadEncoderOffset];
    y[1] = x[1];
    y[2] = p[3] * (x[1] / T(c.gear_ratio) - x[0]) + p[4] * (x[3] / T(c.gear_ratio) - x[2]) + p[8];
  }
};

struct RigidAxisShootingModel {
  static constexpr int kStateSize = 2;
  static constexpr int kNumParameters = 4;
  static constexpr int kNumOutputs = 1;
  static constexpr int kPositionStates = 1;

  template <typename T>
  static models::RigidAxis<T> Rig(const T* p, const ShootingConstants& c) {
    return models::RigidAxis<T>(models::RigidAxisParameters<T>::FromArray(p), c.coulomb_velocity);
  }

  template <typename T>
  static void Derivative(const models::RigidAxis<T>& axis, const T* x, double input, T* x_dot) {
    axis.Derivative(x, T(input), x_dot);
  }

  // (F_v + F_c / v_c) / M, 1/s (see RigShootingModel::StiffestSlope).
  static double StiffestSlope(const double* p, const ShootingConstants& c) {
    return (p[1] + p[2] / c.coulomb_velocity) / p[0];
  }

  template <typename T>
  static void Outputs(const T* /*p*/, const ShootingConstants& /*c*/, const T* x, T* y) {
    y[0] = x[0];
  }
};

// One classical RK4 step of length h under a held input.
template <typename Model, typename Plant, typename T>
void Rk4Step(const Plant& plant, double input, double h, T* x) {
  constexpr int n = Model::kStateSize;
  T k1[n], k2[n], k3[n], k4[n], tmp[n];
  Model::Derivative(plant, x, input, k1);
  for (int i = 0; i < n; ++i) tmp[i] = x[i] + T(0.5 * h) * k1[i];
  Model::Derivative(plant, tmp, input, k2);
  for (int i = 0; i < n; ++i) tmp[i] = x[i] + T(0.5 * h) * k2[i];
  Model::Derivative(plant, tmp, input, k3);
  for (int i = 0; i < n; ++i) tmp[i] = x[i] + T(h) * k3[i];
  Model::Derivative(plant, tmp, input, k4);
  for (int i = 0; i < n; ++i) {
    x[i] += T(h / 6.0) * (k1[i] + T(2) * k2[i] + T(2) * k3[i] + k4[i]);
  }
}

// RK4 sub-steps of a step h: 1 while h lambda (lambda = Model::StiffestSlope) is inside
// RK4's stability interval on the negative real axis (2.785), else enough that each
// sub-step has h lambda / n <= 2 (a margin for the parameters moving during a fit); at most
// kMaxSubsteps. A slope that is not finite (a zero inertia) gives 1: the fit's own checks
// name that start.
inline constexpr double kRk4RealStabilityLimit = 2.785;
inline constexpr double kSubstepTarget = 2.0;
inline constexpr int kMaxSubsteps = 1000;
template <typename Model>
int StableSubsteps(const double* p, const ShootingConstants& c, double h) {
  const double h_lambda = h * Model::StiffestSlope(p, c);
  if (!(h_lambda > kRk4RealStabilityLimit) || !std::isfinite(h_lambda)) return 1;
  return static_cast<int>(std::min<double>(kMaxSubsteps, std::ceil(h_lambda / kSubstepTarget)));
}

// `substeps` RK4 steps of h / substeps under the held input (one step of h for 1); a count
// below 1 is a programming error (std::logic_error), not a zero-length step.
template <typename Model, typename Plant, typename T>
void Rk4Substeps(const Plant& plant, double input, double h, int substeps, T* x) {
  if (substeps <= 0) throw std::logic_error("Rk4Substeps: substeps must be at least 1");
  const double sub = h / substeps;
  for (int s = 0; s < substeps; ++s) Rk4Step<Model>(plant, input, sub, x);
}

}  // namespace ninatune::identification
