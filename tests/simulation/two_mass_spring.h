// The reference of the integrator tests: the rig with g_load = 0, b_load = b_motor = 0,
// k_d = 0 and tau_c = 0 is a linear, undamped two-mass spring with an exact solution. With theta = qm / eta (motor angle on the link side), J_L = J_load and
// J_M = eta^2 J_motor (the motor inertia referred to the link side):
//
//   J_L q_ddot = k_s (theta - q),   J_M theta_ddot = -k_s (theta - q).
//
// The deflection d = theta - q obeys d_ddot = -omega^2 d with
// omega^2 = k_s (1/J_L + 1/J_M) = k_s (1/J_load + 1/(eta^2 J_motor)), and the
// momentum-weighted centre c = (J_L q + J_M theta) / (J_L + J_M) moves uniformly; from rest
// it stays put. From q(0) = 0, theta(0) = d0 at rest:
//
//   d(t) = d0 cos(omega t),   q = c - J_M/(J_L + J_M) d,   theta = c + J_L/(J_L + J_M) d.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "src/models/flexible_joint_rig.h"
#include "src/simulation/integrator.h"

namespace ninatune::simulation::testing {

inline models::FlexibleJointRig<double> TwoMassSpring() {
  models::RigParameters<double> p;  // Table 5: J_load 1.09, k_s 927, J_motor 4.65e-4
  p.g_load = 0.0;
  p.b_load = 0.0;
  p.b_motor = 0.0;
  p.k_d = 0.0;
  p.tau_c_motor = 0.0;
  return models::FlexibleJointRig<double>(p, models::RigConstants{});
}

struct TwoMassSolution {
  double omega, j_link, j_motor, centre;

  explicit TwoMassSolution(const models::FlexibleJointRig<double>& rig, double d0) {
    const auto& p = rig.parameters();
    const double eta = rig.constants().gear_ratio;
    j_link = p.J_load;
    j_motor = eta * eta * p.J_motor;
    omega = std::sqrt(p.k_s * (1.0 / p.J_load + 1.0 / (eta * eta * p.J_motor)));
    centre = j_motor * d0 / (j_link + j_motor);
  }
  // [q, qm, q_dot, qm_dot] at t for d(t) = d0 cos(omega t), eta = 50.
  std::vector<double> At(double t, double d0, double eta) const {
    const double d = d0 * std::cos(omega * t), d_dot = -d0 * omega * std::sin(omega * t);
    const double total = j_link + j_motor;
    const double q = centre - j_motor / total * d, theta = centre + j_link / total * d;
    const double q_dot = -j_motor / total * d_dot, theta_dot = j_link / total * d_dot;
    return {q, eta * theta, q_dot, eta * theta_dot};
  }
};

// The integrator tests' case: d0 = 0.01 rad (link side), eta = 50.
constexpr double kTestDeflection = 0.01;
constexpr double kTestGearRatio = 50.0;

// [q, qm, q_dot, qm_dot] at t of the test case.
inline std::vector<double> TwoMassExact(double t) {
  static const TwoMassSolution solution(TwoMassSpring(), kTestDeflection);
  return solution.At(t, kTestDeflection, kTestGearRatio);
}

// Error of q and of qm / eta relative to d0 at t.
inline double TwoMassRelativeError(const std::vector<double>& x, double t) {
  const std::vector<double> e = TwoMassExact(t);
  return std::max(std::abs(x[0] - e[0]) / kTestDeflection,
                  std::abs(x[1] - e[1]) / (kTestGearRatio * kTestDeflection));
}

inline IntegratorOptions WithTolerances(double rtol, double atol) {
  IntegratorOptions o;
  o.relative_tolerance = rtol;
  o.absolute_tolerance = atol;
  return o;
}

}  // namespace ninatune::simulation::testing
