// The motor's Coulomb term (flexible_joint_dynamics.h): with a coefficient of exactly zero the
// double model skips its tanh, which must leave every derivative bit for bit as the full
// formula gives it. The full formula is what a derivative type evaluates (it never skips):
// the values of Eigen's forward-mode scalar (whose value arithmetic is the double
// operations themselves; ceres::Jet divides by multiplying with an inverse, so it is not)
// are compared with the double model's, bits and signs of zero included, at motor
// velocities of either sign and at both zeros, with and without viscous friction.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include "src/models/flexible_joint_dynamics.h"
#include "src/models/flexible_joint_rig.h"

namespace ninatune::models {
namespace {

using Dual = Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>;

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void ExpectSkippedTermKeepsTheBits(double b_motor, double tau_c_motor, double motor_torque) {
  RigParameters<double> p;
  p.b_motor = b_motor;
  p.tau_c_motor = tau_c_motor;
  const FlexibleJointRig<double> rig(p, RigConstants{});
  const auto rig_dual = rig.cast<Dual>();
  JointVector<double> torque(1), disturbance(1);
  torque[0] = motor_torque;
  disturbance[0] = 0.0;
  JointVector<Dual> torque_dual(1), disturbance_dual(1);
  torque_dual[0] = Dual(motor_torque);
  torque_dual[0].derivatives().setZero();
  disturbance_dual[0] = Dual(0.0);
  disturbance_dual[0].derivatives().setZero();
  for (const double motor_dot : {-3.0, -1e-12, -0.0, 0.0, 1e-12, 2.5}) {
    const std::array<double, 4> x = {0.3, 50.0 * 0.3, 0.0, motor_dot};
    std::array<double, 4> x_dot{};
    FlexibleJointDerivative(rig, x.data(), torque, disturbance, x_dot.data());
    std::array<Dual, 4> xd, xd_dot;
    for (int i = 0; i < 4; ++i) {
      xd[i] = Dual(x[i]);
      xd[i].derivatives().setZero();
    }
    FlexibleJointDerivative(rig_dual, xd.data(), torque_dual, disturbance_dual, xd_dot.data());
    for (int i = 0; i < 4; ++i) {
      EXPECT_TRUE(SameBits(x_dot[i], xd_dot[i].value()))
          << "x_dot[" << i << "] at qm_dot = " << motor_dot << ", b_motor = " << b_motor << ", tau_c_motor = " << tau_c_motor
          << ", torque = " << motor_torque << ": " << x_dot[i] << " against " << xd_dot[i].value();
    }
  }
}

TEST(CoulombTermTest, AZeroCoefficientSkipsItsTanhWithTheSameBits) {
  // Zeros of either sign in both coefficients: a -0.0 that a plant file may hold must not
  // turn the friction's +0 into -0 (the skip is taken only when the two zeros agree in sign).
  for (const double b_motor : {0.0, -0.0, 1.2e-3}) {
    for (const double tau_c_motor : {0.0, -0.0}) {
      for (const double torque : {0.0, -0.0, 0.7}) ExpectSkippedTermKeepsTheBits(b_motor, tau_c_motor, torque);
    }
  }
}

TEST(CoulombTermTest, ANonZeroCoefficientStillActs) {
  RigParameters<double> p;
  p.tau_c_motor = 0.05;
  const FlexibleJointRig<double> rig(p, RigConstants{});
  JointVector<double> torque(1), disturbance(1);
  torque[0] = 0.0;
  disturbance[0] = 0.0;
  // The motor turning, the link with it through the gear: the spring and its damper carry
  // nothing, so the motor accelerates by the friction alone.
  const std::array<double, 4> x = {0.0, 0.0, 2.0 / 50.0, 2.0};
  std::array<double, 4> x_dot{};
  FlexibleJointDerivative(rig, x.data(), torque, disturbance, x_dot.data());
  const RigConstants constants;
  EXPECT_DOUBLE_EQ(x_dot[3], -0.05 * std::tanh(2.0 / constants.coulomb_velocity) / p.J_motor);
}

}  // namespace
}  // namespace ninatune::models
