// The two-link flexible-joint arm of the paper's Section 6 (Table 1), planar in the vertical
// plane, angles measured from the horizontal, gravity g = 9.81 m/s^2.
//
// Link i has mass m_i at distance d_i from its joint and length l_i. The paper (ref. [52])
// gives no link inertias: by default the masses are points (I_i = 0); the uniform-rod switch
// adds I_i = m_i l_i^2 / 12 about each centre of mass. With c2 = cos q2, s2 = sin q2:
//
//   M11 = m1 d1^2 + I1 + m2 (l1^2 + d2^2 + 2 l1 d2 c2) + I2
//   M12 = M21 = m2 (d2^2 + l1 d2 c2) + I2,      M22 = m2 d2^2 + I2
//   h1 = -m2 l1 d2 s2 (2 q1_dot q2_dot + q2_dot^2),   h2 = m2 l1 d2 s2 q1_dot^2
//   G1 = (m1 d1 + m2 l1) g cos q1 + m2 d2 g cos(q1 + q2),   G2 = m2 d2 g cos(q1 + q2)
//
// The motors (Eq. (49), with the consistent spring sign of flexible_joint_dynamics.h) are
// direct drives (gear ratio 1): J_i beta_ddot + f_di beta_dot + tau_e = tau.
#pragma once

#include <array>
#include <cmath>

#include "src/models/flexible_joint_dynamics.h"
#include "src/models/parameter_set.h"

namespace ninatune::models {

inline constexpr double kGravity = 9.81;  // m/s^2

template <typename T>
struct TwoLinkParameters : ParameterSet<TwoLinkParameters, T> {
  T m_1 = T(6.0);        // kg, mass of link 1
  T m_2 = T(4.0);        // kg, mass of link 2
  T l_1 = T(0.6);        // m, length of link 1
  T l_2 = T(0.4);        // m, length of link 2 (enters only the rod inertia)
  T d_1 = T(0.3);        // m, joint 1 to centre of mass of link 1
  T d_2 = T(0.2);        // m, joint 2 to centre of mass of link 2
  T J_1 = T(2.2e-3);     // kg m^2, motor 1 inertia
  T J_2 = T(6.4e-4);     // kg m^2, motor 2 inertia
  T f_d1 = T(0.088);     // N m s/rad, motor 1 damping
  T f_d2 = T(0.057);     // N m s/rad, motor 2 damping
  T k_s1 = T(120.0);     // N m/rad, joint 1 stiffness
  T k_s2 = T(100.0);     // N m/rad, joint 2 stiffness
  T k_d1 = T(6.79e-2);   // N m s/rad, joint 1 elasticity damping
  T k_d2 = T(3.69e-2);   // N m s/rad, joint 2 elasticity damping

  static constexpr auto Fields() {
    using P = TwoLinkParameters;
    return std::array<ParameterField<P, T>, 14>{{
        {"m_1", "kg", &P::m_1},          {"m_2", "kg", &P::m_2},
        {"l_1", "m", &P::l_1},           {"l_2", "m", &P::l_2},
        {"d_1", "m", &P::d_1},           {"d_2", "m", &P::d_2},
        {"J_1", "kg m^2", &P::J_1},      {"J_2", "kg m^2", &P::J_2},
        {"f_d1", "N m s/rad", &P::f_d1}, {"f_d2", "N m s/rad", &P::f_d2},
        {"k_s1", "N m/rad", &P::k_s1},   {"k_s2", "N m/rad", &P::k_s2},
        {"k_d1", "N m s/rad", &P::k_d1}, {"k_d2", "N m s/rad", &P::k_d2},
    }};
  }
};

enum class LinkInertia { kPointMass, kUniformRod };

template <typename T>
class TwoLinkFlexibleArm {
 public:
  TwoLinkFlexibleArm() = default;
  TwoLinkFlexibleArm(const TwoLinkParameters<T>& parameters, LinkInertia inertia)
      : parameters_(parameters), inertia_(inertia) {}

  static constexpr int num_joints() { return 2; }
  const TwoLinkParameters<T>& parameters() const { return parameters_; }
  LinkInertia link_inertia() const { return inertia_; }

  template <typename U>
  TwoLinkFlexibleArm<U> cast() const {
    return TwoLinkFlexibleArm<U>(parameters_.template cast<U>(), inertia_);
  }

  // Rod inertias about the centres of mass (zero for point masses).
  T RodInertia1() const { return rod() ? parameters_.m_1 * parameters_.l_1 * parameters_.l_1 / T(12) : T(0); }
  T RodInertia2() const { return rod() ? parameters_.m_2 * parameters_.l_2 * parameters_.l_2 / T(12) : T(0); }

  void LinkTerms(const JointVector<T>& q, const JointVector<T>& q_dot, JointMatrix<T>* mass,
                 JointMatrix<T>* mass_dot, JointVector<T>* bias) const {
    using std::cos;
    using std::sin;
    const TwoLinkParameters<T>& p = parameters_;
    const T i1 = RodInertia1();
    const T i2 = RodInertia2();
    const T c2 = cos(q[1]);
    const T s2 = sin(q[1]);
    const T coupling = p.m_2 * p.l_1 * p.d_2;  // m2 l1 d2
    mass->resize(2, 2);
    (*mass)(0, 0) = p.m_1 * p.d_1 * p.d_1 + i1 +
                    p.m_2 * (p.l_1 * p.l_1 + p.d_2 * p.d_2) + T(2) * coupling * c2 + i2;
    (*mass)(0, 1) = p.m_2 * p.d_2 * p.d_2 + coupling * c2 + i2;
    (*mass)(1, 0) = (*mass)(0, 1);
    (*mass)(1, 1) = p.m_2 * p.d_2 * p.d_2 + i2;
    mass_dot->resize(2, 2);
    (*mass_dot)(0, 0) = T(-2) * coupling * s2 * q_dot[1];
    (*mass_dot)(0, 1) = -coupling * s2 * q_dot[1];
    (*mass_dot)(1, 0) = (*mass_dot)(0, 1);
    (*mass_dot)(1, 1) = T(0);
    const T g = T(kGravity);
    const T c1 = cos(q[0]);
    const T c12 = cos(q[0] + q[1]);
    bias->resize(2);
    (*bias)[0] = -coupling * s2 * (T(2) * q_dot[0] * q_dot[1] + q_dot[1] * q_dot[1]) +
                 (p.m_1 * p.d_1 + p.m_2 * p.l_1) * g * c1 + p.m_2 * p.d_2 * g * c12;
    (*bias)[1] = coupling * s2 * q_dot[0] * q_dot[0] + p.m_2 * p.d_2 * g * c12;
  }

  T PotentialEnergy(const JointVector<T>& q) const {
    using std::sin;
    const TwoLinkParameters<T>& p = parameters_;
    const T g = T(kGravity);
    return (p.m_1 * p.d_1 + p.m_2 * p.l_1) * g * sin(q[0]) + p.m_2 * p.d_2 * g * sin(q[0] + q[1]);
  }

  MotorSide<T> Motor(int joint) const {
    const TwoLinkParameters<T>& p = parameters_;
    if (joint == 0) return {p.J_1, p.f_d1, T(0), 1.0, 1.0, p.k_s1, p.k_d1};
    return {p.J_2, p.f_d2, T(0), 1.0, 1.0, p.k_s2, p.k_d2};
  }

 private:
  bool rod() const { return inertia_ == LinkInertia::kUniformRod; }

  TwoLinkParameters<T> parameters_;
  LinkInertia inertia_ = LinkInertia::kPointMass;
};

}  // namespace ninatune::models
