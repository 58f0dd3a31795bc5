// Closed forms of the flexible-joint plants (DESIGN.md section 2), checked by hand: the arm's
// mass matrix, mass_dot, Coriolis and gravity terms; the spring's sign; the rig's gear ratio at
// rest and in a gravity equilibrium; the rig's and the rigid axis's derivatives.
#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "src/models/flexible_joint_dynamics.h"
#include "src/models/plant.h"
#include "src/models/rigid_axis.h"
#include "tests/models/flexible_joint_fixtures.h"

namespace ninatune::models {
namespace {

using namespace testing;

// --- Arm: mass matrix, mass_dot, gravity ------------------------------------------------------

void LinkTermsAt(const Arm& arm, double q1, double q2, double q1_dot, double q2_dot,
                 JointMatrix<double>* mass, JointMatrix<double>* mass_dot,
                 JointVector<double>* bias) {
  arm.LinkTerms(Vec({q1, q2}), Vec({q1_dot, q2_dot}), mass, mass_dot, bias);
}

TEST(TwoLinkFlexibleArmTest, MassMatrixMatchesHandComputationAtStraightArm) {
  // q2 = 0 (c2 = 1), Table 1, point masses:
  //   M11 = m1 d1^2 + m2 (l1^2 + d2^2 + 2 l1 d2) = 6 (0.09) + 4 (0.36 + 0.04 + 0.24) = 3.1
  //   M12 = m2 (d2^2 + l1 d2) = 4 (0.04 + 0.12) = 0.64,   M22 = m2 d2^2 = 0.16
  JointMatrix<double> m, m_dot;
  JointVector<double> bias;
  LinkTermsAt(Arm(TableOne(), LinkInertia::kPointMass), 0.3, 0.0, 0.0, 0.0, &m, &m_dot, &bias);
  EXPECT_NEAR(m(0, 0), 3.1, 1e-14);
  EXPECT_NEAR(m(0, 1), 0.64, 1e-14);
  EXPECT_NEAR(m(1, 0), 0.64, 1e-14);
  EXPECT_NEAR(m(1, 1), 0.16, 1e-14);
}

TEST(TwoLinkFlexibleArmTest, MassMatrixIsSymmetricPositiveDefinite) {
  const TwoLinkParameters<double> p = TableOne();
  for (LinkInertia inertia : {LinkInertia::kPointMass, LinkInertia::kUniformRod}) {
    const Arm arm(p, inertia);
    for (double q2 = -std::numbers::pi; q2 <= std::numbers::pi; q2 += 0.25) {
      JointMatrix<double> m, m_dot;
      JointVector<double> bias;
      LinkTermsAt(arm, 0.4, q2, 0.0, 0.0, &m, &m_dot, &bias);
      EXPECT_EQ(m(0, 1), m(1, 0)) << "q2 = " << q2;
      EXPECT_GT(m(0, 0), 0.0);
      EXPECT_GT(m(1, 1), 0.0);
      const double det = m(0, 0) * m(1, 1) - m(0, 1) * m(1, 0);
      EXPECT_GT(det, 0.0) << "q2 = " << q2;
      if (inertia == LinkInertia::kPointMass) {
        // det = m1 m2 d1^2 d2^2 + m2^2 l1^2 d2^2 sin^2 q2 (expand M11 M22 - M12^2).
        const double s2 = std::sin(q2);
        const double expected = p.m_1 * p.m_2 * p.d_1 * p.d_1 * p.d_2 * p.d_2 +
                                p.m_2 * p.m_2 * p.l_1 * p.l_1 * p.d_2 * p.d_2 * s2 * s2;
        EXPECT_NEAR(det, expected, 1e-12) << "q2 = " << q2;
      }
    }
  }
}

TEST(TwoLinkFlexibleArmTest, UniformRodSwitchAddsRodInertias) {
  const TwoLinkParameters<double> p = TableOne();
  // I1 = m1 l1^2 / 12 = 6 (0.36) / 12 = 0.18,  I2 = m2 l2^2 / 12 = 4 (0.16) / 12 = 0.05333...
  const double i1 = 0.18, i2 = 4.0 * 0.16 / 12.0;
  const Arm point(p, LinkInertia::kPointMass), rod(p, LinkInertia::kUniformRod);
  EXPECT_EQ(point.RodInertia1(), 0.0);
  EXPECT_EQ(point.RodInertia2(), 0.0);
  EXPECT_NEAR(rod.RodInertia1(), i1, 1e-15);
  EXPECT_NEAR(rod.RodInertia2(), i2, 1e-15);
  for (double q2 : {-2.0, -0.4, 0.0, 1.1, 2.9}) {
    JointMatrix<double> m_point, m_rod, m_dot_point, m_dot_rod;
    JointVector<double> bias_point, bias_rod;
    LinkTermsAt(point, 0.2, q2, 0.8, -1.3, &m_point, &m_dot_point, &bias_point);
    LinkTermsAt(rod, 0.2, q2, 0.8, -1.3, &m_rod, &m_dot_rod, &bias_rod);
    EXPECT_NEAR(m_rod(0, 0) - m_point(0, 0), i1 + i2, 1e-14) << "q2 = " << q2;
    EXPECT_NEAR(m_rod(0, 1) - m_point(0, 1), i2, 1e-14);
    EXPECT_NEAR(m_rod(1, 0) - m_point(1, 0), i2, 1e-14);
    EXPECT_NEAR(m_rod(1, 1) - m_point(1, 1), i2, 1e-14);
    // Constant inertias change neither M_dot nor the Coriolis and gravity terms.
    EXPECT_NEAR((m_dot_rod - m_dot_point).norm(), 0.0, 1e-14);
    EXPECT_NEAR((bias_rod - bias_point).norm(), 0.0, 1e-13);
  }
}

TEST(TwoLinkFlexibleArmTest, MassDotIsTimeDerivativeOfMassAlongQDot) {
  for (LinkInertia inertia : {LinkInertia::kPointMass, LinkInertia::kUniformRod}) {
    const Arm arm(TableOne(), inertia);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> angle(-3.0, 3.0), rate(-4.0, 4.0);
    for (int trial = 0; trial < 10; ++trial) {
      const JointVector<double> q = Vec({angle(rng), angle(rng)});
      const JointVector<double> q_dot = Vec({rate(rng), rate(rng)});
      constexpr double h = 1e-6;
      JointMatrix<double> m, m_dot, m_plus, m_minus, unused;
      JointVector<double> bias;
      arm.LinkTerms(q, q_dot, &m, &m_dot, &bias);
      arm.LinkTerms(q + h * q_dot, q_dot, &m_plus, &unused, &bias);
      arm.LinkTerms(q - h * q_dot, q_dot, &m_minus, &unused, &bias);
      const JointMatrix<double> fd = (m_plus - m_minus) / (2.0 * h);
      for (int r = 0; r < 2; ++r) {
        for (int c = 0; c < 2; ++c) {
          EXPECT_NEAR(m_dot(r, c), fd(r, c), 1e-7 * (1.0 + std::abs(fd(r, c))))
              << "entry (" << r << ", " << c << ") trial " << trial;
        }
      }
    }
  }
}

TEST(TwoLinkFlexibleArmTest, GravityAtTheHorizontalMatchesHandComputation) {
  // At rest and horizontal (q = 0, angles from the horizontal):
  //   G1 = (m1 d1 + m2 l1) g + m2 d2 g = (6 (0.3) + 4 (0.6)) 9.81 + 4 (0.2) 9.81 = 5 g = 49.05
  //   G2 = m2 d2 g = 0.8 g = 7.848
  const TwoLinkParameters<double> p = TableOne();
  JointMatrix<double> m, m_dot;
  JointVector<double> bias;
  LinkTermsAt(Arm(p, LinkInertia::kPointMass), 0.0, 0.0, 0.0, 0.0, &m, &m_dot, &bias);
  EXPECT_NEAR(bias[0], (p.m_1 * p.d_1 + p.m_2 * p.l_1) * kGravity + p.m_2 * p.d_2 * kGravity, 1e-12);
  EXPECT_NEAR(bias[0], 5.0 * 9.81, 1e-12);
  EXPECT_NEAR(bias[1], 0.8 * 9.81, 1e-12);
  // Pointing straight up (q1 = pi/2, q2 = 0) gravity has no moment arm.
  LinkTermsAt(Arm(p, LinkInertia::kPointMass), std::numbers::pi / 2, 0.0, 0.0, 0.0, &m, &m_dot,
              &bias);
  EXPECT_NEAR(bias[0], 0.0, 1e-12);
  EXPECT_NEAR(bias[1], 0.0, 1e-12);
}

TEST(TwoLinkFlexibleArmTest, CoriolisTermsMatchHandComputation) {
  // q = (0, pi/2): gravity G1 = (m1 d1 + m2 l1) g = 4.2 g, G2 = 0 (link 2 vertical).
  // h1 = -m2 l1 d2 s2 (2 q1_dot q2_dot + q2_dot^2) = -0.48 (2 (1)(2) + 4) = -3.84
  // h2 =  m2 l1 d2 s2 q1_dot^2 = 0.48
  JointMatrix<double> m, m_dot;
  JointVector<double> bias;
  LinkTermsAt(Arm(TableOne(), LinkInertia::kPointMass), 0.0, std::numbers::pi / 2, 1.0, 2.0, &m,
              &m_dot, &bias);
  EXPECT_NEAR(bias[0], -3.84 + 4.2 * 9.81, 1e-12);
  EXPECT_NEAR(bias[1], 0.48, 1e-12);
  // M_dot11 = -2 m2 l1 d2 s2 q2_dot = -1.92, M_dot12 = -0.96, M_dot22 = 0.
  EXPECT_NEAR(m_dot(0, 0), -1.92, 1e-14);
  EXPECT_NEAR(m_dot(0, 1), -0.96, 1e-14);
  EXPECT_NEAR(m_dot(1, 0), -0.96, 1e-14);
  EXPECT_EQ(m_dot(1, 1), 0.0);
}

TEST(TwoLinkFlexibleArmTest, GravityIsTheGradientOfThePotential) {
  using Jet = ceres::Jet<double, 2>;
  const Arm arm(TableOne(), LinkInertia::kPointMass);
  const auto arm_jet = arm.cast<Jet>();
  for (const auto& [q1, q2] : {std::pair{0.0, 0.0}, std::pair{0.7, -1.2}, std::pair{-2.0, 2.5}}) {
    JointVector<Jet> q(2);
    q[0] = Jet(q1, 0);
    q[1] = Jet(q2, 1);
    const Jet potential = arm_jet.PotentialEnergy(q);
    JointMatrix<double> m, m_dot;
    JointVector<double> bias;
    LinkTermsAt(arm, q1, q2, 0.0, 0.0, &m, &m_dot, &bias);  // at rest: bias = G
    EXPECT_NEAR(potential.v[0], bias[0], 1e-12);
    EXPECT_NEAR(potential.v[1], bias[1], 1e-12);
  }
}

// --- Spring sign (DESIGN.md section 2) --------------------------------------------------------

TEST(TwoLinkFlexibleArmTest, SpringPullsLinkTowardsMotor) {
  // Horizontal arm would fall; hold it with zero gravity by using the vertical pose
  // (q1 = pi/2, q2 = 0) and motor 1 ahead of link 1 by 0.01 rad.
  const Arm arm(TableOne(), LinkInertia::kPointMass);
  const double q1 = std::numbers::pi / 2;
  const std::vector<double> x = {q1, 0.0, q1 + 0.01, 0.0, 0.0, 0.0, 0.0, 0.0};
  FlexibleJointTerms<double> terms;
  std::vector<double> x_dot(8);
  FlexibleJointDerivative(arm, x.data(), Vec({0.0, 0.0}), Vec({0.0, 0.0}), x_dot.data(), &terms);
  EXPECT_NEAR(terms.elastic_torque[0], 120.0 * 0.01, 1e-12);  // k_s1 (theta - q) = 1.2 N m
  EXPECT_EQ(terms.elastic_torque[1], 0.0);
  // Link side: M q_ddot = tau_e, so q_ddot = M^-1 (1.2, 0): link 1 accelerates forward.
  EXPECT_GT(x_dot[4], 0.0);
  // Motor side: J_1 theta_ddot = -tau_e: the motor is pulled back, -1.2 / 2.2e-3 rad/s^2.
  EXPECT_NEAR(x_dot[6], -1.2 / 2.2e-3, 1e-9);
}

// --- Rig: gear ratio --------------------------------------------------------------------------

TEST(FlexibleJointRigTest, GearedSpringAtRestWithoutGravityStaysAtRest) {
  RigParameters<double> p;  // Table 5
  p.g_load = 0.0;
  const Rig rig(p, RigConstants{});
  const double eta = rig.constants().gear_ratio;
  ASSERT_EQ(eta, 50.0);
  for (double q : {-1.0, 0.3, 2.0}) {
    const std::vector<double> x = {q, eta * q, 0.0, 0.0};
    const std::vector<double> x_dot = Derivative(rig, x, Vec({0.0}), Vec({0.0}));
    for (int i = 0; i < 4; ++i) EXPECT_EQ(x_dot[i], 0.0) << "q = " << q << ", x_dot[" << i << "]";
  }
  // Without the gear mapping (qm = q) the spring is deflected by q (1 - 1/eta) and moves both.
  const std::vector<double> wrong = {0.3, 0.3, 0.0, 0.0};
  const std::vector<double> x_dot = Derivative(rig, wrong, Vec({0.0}), Vec({0.0}));
  EXPECT_NEAR(x_dot[2], p.k_s * (0.3 / eta - 0.3) / p.J_load, 1e-9);
}

TEST(FlexibleJointRigTest, GravityEquilibriumHoldsThroughTheGear) {
  // With gravity, the link is held at q when the spring carries g_load sin q and the motor
  // supplies that torque divided by eta at the shaft:
  //   k_s (qm/eta - q) = g_load sin q,   tau_motor = g_load sin(q) / eta.
  const Rig rig(RigParameters<double>{}, RigConstants{});
  const RigParameters<double>& p = rig.parameters();
  const double eta = 50.0;
  for (double q : {0.2, 1.0, 1.5707963267948966}) {
    const double gravity = p.g_load * std::sin(q);
    const std::vector<double> x = {q, eta * (q + gravity / p.k_s), 0.0, 0.0};
    const std::vector<double> x_dot = Derivative(rig, x, Vec({gravity / eta}), Vec({0.0}));
    EXPECT_NEAR(x_dot[2], 0.0, 1e-12) << "q = " << q;
    EXPECT_NEAR(x_dot[3], 0.0, 1e-9) << "q = " << q;
  }
}

TEST(FlexibleJointRigTest, DerivativeMatchesHandComputation) {
  // Table 5, 2 kg, with b_load = 0.3, b_motor = 1.2e-3, tau_c = 0.05, v_c = 0.05, eta = 50.
  // x = (q, qm, q_dot, qm_dot) = (0.5, 26, 0.1, 4), tau_motor = 0.2:
  //   theta = qm/eta = 0.52, theta_dot = 0.08
  //   tau_e = 927 (0.52 - 0.5) + 1.54 (0.08 - 0.1) = 18.54 - 0.0308 = 18.5092
  //   q_ddot = (18.5092 - 0.3 (0.1) - 15.12 sin 0.5) / 1.09
  //   qm_ddot = (0.2 - 1.2e-3 (4) - 0.05 tanh(80) - 18.5092/50) / 4.65e-4
  const Rig rig(RigWithFriction(), RigConstants{});
  const std::vector<double> x = {0.5, 26.0, 0.1, 4.0};
  FlexibleJointTerms<double> terms;
  std::vector<double> x_dot(4);
  FlexibleJointDerivative(rig, x.data(), Vec({0.2}), Vec({0.0}), x_dot.data(), &terms);
  EXPECT_NEAR(terms.elastic_torque[0], 18.5092, 1e-12);
  EXPECT_EQ(x_dot[0], 0.1);
  EXPECT_EQ(x_dot[1], 4.0);
  EXPECT_NEAR(x_dot[2], (18.5092 - 0.03 - 15.12 * std::sin(0.5)) / 1.09, 1e-11);
  EXPECT_NEAR(x_dot[3], (0.2 - 4.8e-3 - 0.05 * std::tanh(80.0) - 18.5092 / 50.0) / 4.65e-4, 1e-8);
  // A link-side disturbance enters q_ddot only, divided by J_load.
  std::vector<double> x_dot_d(4);
  FlexibleJointDerivative(rig, x.data(), Vec({0.2}), Vec({2.18}), x_dot_d.data());
  EXPECT_NEAR(x_dot_d[2] - x_dot[2], 2.0, 1e-12);
  EXPECT_EQ(x_dot_d[3], x_dot[3]);
}

// --- Rigid axis -------------------------------------------------------------------------------

TEST(RigidAxisTest, DerivativeMatchesHandComputation) {
  RigidAxisParameters<double> p;
  p.M = 2.0;
  p.F_v = 0.5;
  p.F_c = 0.3;
  p.offset = 0.1;
  const RigidAxis<double> axis(p, 0.01);
  // x = (1, 0.02), force 3: friction = 0.5 (0.02) + 0.3 tanh(0.02 / 0.01) + 0.1
  //   = 0.01 + 0.3 tanh(2) + 0.1;   q_ddot = (3 - friction) / 2
  const double x[2] = {1.0, 0.02};
  double x_dot[2];
  axis.Derivative(x, 3.0, x_dot);
  const double friction = 0.01 + 0.3 * std::tanh(2.0) + 0.1;
  EXPECT_EQ(x_dot[0], 0.02);
  EXPECT_NEAR(x_dot[1], (3.0 - friction) / 2.0, 1e-15);
  EXPECT_NEAR(axis.FrictionForce(0.02), friction, 1e-15);
  // Far from zero velocity the smoothed sign is the sign: friction(-5) = -2.5 - 0.3 + 0.1.
  EXPECT_NEAR(axis.FrictionForce(-5.0), -2.7, 1e-12);
  // Jet gives the same values and d q_ddot / d q_dot = -(F_v + F_c / v_c sech^2(2)) / M.
  using Jet = ceres::Jet<double, 2>;
  const Jet xj[2] = {Jet(1.0, 0), Jet(0.02, 1)};
  Jet xj_dot[2];
  axis.cast<Jet>().Derivative(xj, Jet(3.0), xj_dot);
  EXPECT_DOUBLE_EQ(xj_dot[1].a, x_dot[1]);
  const double sech2 = 1.0 / (std::cosh(2.0) * std::cosh(2.0));
  EXPECT_NEAR(xj_dot[1].v[1], -(0.5 + 0.3 / 0.01 * sech2) / 2.0, 1e-12);
  EXPECT_EQ(xj_dot[1].v[0], 0.0);
}

}  // namespace
}  // namespace ninatune::models
