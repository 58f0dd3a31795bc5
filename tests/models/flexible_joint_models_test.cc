// Contract tests of the flexible-joint plants (DESIGN.md section 2): the two-link arm of the
// paper's Section 6 and the geared rig of Section 7, plus the rigid axis.
//
//  - double and ceres::Jet give the same values, and the Jet derivatives with respect to the
//    state and to the parameters match central differences of the double model;
//  - with every damping, friction and input torque zero the total energy is conserved along an
//    accurate integration, and in general dE/dt equals the input power minus the dissipation;
//
// The closed forms (mass matrix, gravity, the spring's sign, the gear ratio) are checked in
// flexible_joint_closed_forms_test.cc.
#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <initializer_list>
#include <numbers>
#include <random>
#include <vector>

#include "tests/models/flexible_joint_fixtures.h"
#include "src/models/flexible_joint_dynamics.h"
#include "src/models/flexible_joint_rig.h"
#include "src/models/plant.h"
#include "src/models/rigid_axis.h"
#include "src/models/two_link_flexible_arm.h"
#include "src/simulation/integrator.h"
#include "src/simulation/open_loop_plant.h"

namespace ninatune::models {
namespace {

using namespace testing;

// --- Fixtures -------------------------------------------------------------------------------

Arm ConservativeArm(LinkInertia inertia) {
  TwoLinkParameters<double> p = TableOne();
  p.f_d1 = p.f_d2 = 0.0;
  p.k_d1 = p.k_d2 = 0.0;
  return Arm(p, inertia);
}

Rig ConservativeRig() {
  RigParameters<double> p;  // Table 5, 2 kg: no friction, gravity kept (it is conservative)
  p.b_load = 0.0;
  p.b_motor = 0.0;
  p.tau_c_motor = 0.0;
  p.k_d = 0.0;
  return Rig(p, RigConstants{});
}

template <typename S>
JointVector<S> Promote(const JointVector<double>& v) {
  JointVector<S> out(v.size());
  for (int i = 0; i < v.size(); ++i) out[i] = S(v[i]);
  return out;
}

// A random state of a plant with n joints: angles in [-1, 1] rad (the rig's motor angle is
// eta times a link-side angle near q), velocities in [-2, 2] rad/s.
std::vector<double> RandomState(int n, double gear_ratio, std::mt19937* rng) {
  std::uniform_real_distribution<double> angle(-1.0, 1.0), rate(-2.0, 2.0), small(-0.05, 0.05);
  std::vector<double> x(4 * n);
  for (int j = 0; j < n; ++j) {
    x[j] = angle(*rng);
    x[n + j] = gear_ratio * (x[j] + small(*rng));
    x[2 * n + j] = rate(*rng);
    x[3 * n + j] = gear_ratio * (x[2 * n + j] + rate(*rng));
  }
  return x;
}

// |a - b| <= rel |b| + abs_scale, with a message naming the entry.
void ExpectClose(double actual, double expected, double rel, double abs_scale, const char* what,
                 int row, int col) {
  EXPECT_LE(std::abs(actual - expected), rel * std::abs(expected) + abs_scale)
      << what << " d x_dot[" << row << "] / d [" << col << "]: jet " << actual << ", finite "
      << "difference " << expected;
}

// --- double vs Jet ----------------------------------------------------------------------------

template <typename Model>
void CheckDoubleJetEquality(const Model& model, const JointVector<double>& torque,
                            const JointVector<double>& disturbance, double gear_ratio) {
  using Jet = ceres::Jet<double, 4>;
  const int n = model.num_joints();
  std::mt19937 rng(7);
  const auto model_jet = model.template cast<Jet>();
  for (int trial = 0; trial < 5; ++trial) {
    const std::vector<double> x = RandomState(n, gear_ratio, &rng);
    const std::vector<double> x_dot = Derivative(model, x, torque, disturbance);
    std::vector<Jet> xj(x.size()), xj_dot(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) xj[i] = Jet(x[i], static_cast<int>(i % 4));
    FlexibleJointTerms<Jet> terms;
    FlexibleJointDerivative(model_jet, xj.data(), Promote<Jet>(torque), Promote<Jet>(disturbance),
                            xj_dot.data(), &terms);
    for (std::size_t i = 0; i < x.size(); ++i) {
      EXPECT_DOUBLE_EQ(xj_dot[i].a, x_dot[i]) << "x_dot[" << i << "] trial " << trial;
    }
    EXPECT_DOUBLE_EQ(FlexibleJointEnergy(model_jet, xj.data()).a,
                     FlexibleJointEnergy(model, x.data()));
  }
}

TEST(TwoLinkFlexibleArmTest, JetValuesEqualDoubleValues) {
  CheckDoubleJetEquality(Arm(TableOne(), LinkInertia::kPointMass), Vec({0.7, -0.3}),
                         Vec({1.5, -2.0}), 1.0);
  CheckDoubleJetEquality(Arm(TableOne(), LinkInertia::kUniformRod), Vec({0.7, -0.3}),
                         Vec({1.5, -2.0}), 1.0);
}

TEST(FlexibleJointRigTest, JetValuesEqualDoubleValues) {
  CheckDoubleJetEquality(Rig(RigWithFriction(), RigConstants{}), Vec({0.4}), Vec({-3.0}), 50.0);
}

// --- Jet derivatives vs central differences ---------------------------------------------------

// d x_dot / d x: the Jet seeded with the identity against central differences.
template <int N, typename Model>
void CheckStateDerivatives(const Model& model, const JointVector<double>& torque,
                           const JointVector<double>& disturbance, double gear_ratio) {
  using Jet = ceres::Jet<double, N>;
  const int n = model.num_joints();
  ASSERT_EQ(4 * n, N);
  std::mt19937 rng(11);
  const auto model_jet = model.template cast<Jet>();
  for (int trial = 0; trial < 5; ++trial) {
    const std::vector<double> x = RandomState(n, gear_ratio, &rng);
    std::array<Jet, N> xj, xj_dot;
    for (int i = 0; i < N; ++i) xj[i] = Jet(x[i], i);
    FlexibleJointDerivative(model_jet, xj.data(), Promote<Jet>(torque), Promote<Jet>(disturbance),
                            xj_dot.data());
    for (int col = 0; col < N; ++col) {
      const double h = 1e-6 * std::max(1.0, std::abs(x[col]));
      std::vector<double> plus = x, minus = x;
      plus[col] += h;
      minus[col] -= h;
      const std::vector<double> f_plus = Derivative(model, plus, torque, disturbance);
      const std::vector<double> f_minus = Derivative(model, minus, torque, disturbance);
      for (int row = 0; row < N; ++row) {
        const double fd = (f_plus[row] - f_minus[row]) / (2.0 * h);
        ExpectClose(xj_dot[row].v[col], fd, 1e-6, 1e-6, "state", row, col);
      }
    }
  }
}

TEST(TwoLinkFlexibleArmTest, StateJacobianMatchesCentralDifferences) {
  CheckStateDerivatives<8>(Arm(TableOne(), LinkInertia::kPointMass), Vec({0.7, -0.3}),
                           Vec({1.5, -2.0}), 1.0);
  CheckStateDerivatives<8>(Arm(TableOne(), LinkInertia::kUniformRod), Vec({0.7, -0.3}),
                           Vec({1.5, -2.0}), 1.0);
}

TEST(FlexibleJointRigTest, StateJacobianMatchesCentralDifferences) {
  // The Coulomb term tanh(qm_dot / v_c) is steep (v_c = 0.05 rad/s); the random motor speeds
  // are tens of rad/s, where it is smooth, so central differences resolve it.
  CheckStateDerivatives<4>(Rig(RigWithFriction(), RigConstants{}), Vec({0.4}), Vec({-3.0}), 50.0);
}

template <typename S>
TwoLinkFlexibleArm<S> MakeModel(const TwoLinkParameters<S>& p, LinkInertia inertia) {
  return TwoLinkFlexibleArm<S>(p, inertia);
}
template <typename S>
FlexibleJointRig<S> MakeModel(const RigParameters<S>& p, const RigConstants& constants) {
  return FlexibleJointRig<S>(p, constants);
}

// d x_dot / d p: the model built from Jet parameters against central differences of the
// double model built from perturbed parameters. Every parameter must influence x_dot somewhere.
template <int P, template <typename> class Params, typename Extra>
void CheckParameterDerivatives(const Params<double>& params, const Extra& extra,
                               const JointVector<double>& torque,
                               const JointVector<double>& disturbance, double gear_ratio) {
  using Jet = ceres::Jet<double, P>;
  ASSERT_EQ(Params<double>::Size(), static_cast<std::size_t>(P));
  std::array<double, P> p{};
  params.ToArray(p.data());
  std::array<Jet, P> pj;
  for (int i = 0; i < P; ++i) pj[i] = Jet(p[i], i);
  const auto model_jet = MakeModel(Params<Jet>::FromArray(pj.data()), extra);
  const int n = model_jet.num_joints();
  std::mt19937 rng(13);
  std::array<double, P> influence{};
  for (int trial = 0; trial < 3; ++trial) {
    const std::vector<double> x = RandomState(n, gear_ratio, &rng);
    std::vector<Jet> xj(x.size()), xj_dot(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) xj[i] = Jet(x[i]);
    FlexibleJointDerivative(model_jet, xj.data(), Promote<Jet>(torque), Promote<Jet>(disturbance),
                            xj_dot.data());
    for (int col = 0; col < P; ++col) {
      const double h = 1e-6 * std::max(std::abs(p[col]), 1e-3);
      std::array<double, P> plus = p, minus = p;
      plus[col] += h;
      minus[col] -= h;
      const auto f_plus = Derivative(MakeModel(Params<double>::FromArray(plus.data()), extra), x,
                                     torque, disturbance);
      const auto f_minus = Derivative(MakeModel(Params<double>::FromArray(minus.data()), extra), x,
                                      torque, disturbance);
      for (int row = 0; row < 4 * n; ++row) {
        const double fd = (f_plus[row] - f_minus[row]) / (2.0 * h);
        ExpectClose(xj_dot[row].v[col], fd, 1e-6, 1e-6, Params<double>::Names()[col].data(), row,
                    col);
        influence[col] = std::max(influence[col], std::abs(fd));
      }
    }
  }
  for (int col = 0; col < P; ++col) {
    EXPECT_GT(influence[col], 1e-6) << Params<double>::Names()[col] << " has no effect on x_dot";
  }
}

TEST(TwoLinkFlexibleArmTest, ParameterJacobianMatchesCentralDifferences) {
  // Uniform rods, so that l_2 (which enters only the rod inertia) matters too.
  CheckParameterDerivatives<14>(TableOne(), LinkInertia::kUniformRod, Vec({0.7, -0.3}),
                                Vec({1.5, -2.0}), 1.0);
}

TEST(FlexibleJointRigTest, ParameterJacobianMatchesCentralDifferences) {
  CheckParameterDerivatives<8>(RigWithFriction(), RigConstants{}, Vec({0.4}), Vec({-3.0}), 50.0);
}

// --- Energy -----------------------------------------------------------------------------------

// Integrates the unforced plant and returns max |E(t) - E(0)| / |E(0)| over 200 checkpoints;
// also checks that the plant really moved.
double RelativeEnergyDrift(const FlexiblePlant& plant, const std::vector<double>& x0,
                           const simulation::IntegratorOptions& options, double duration) {
  simulation::OpenLoopPlant system(plant);
  auto integrator = simulation::MakeIntegrator(&system, options, 0.0, x0.data());
  auto energy = [&](const std::vector<double>& x) {
    return std::visit([&](const auto& model) { return FlexibleJointEnergy(model, x.data()); },
                      plant);
  };
  const double e0 = energy(x0);
  EXPECT_GT(std::abs(e0), 1.0) << "pick an initial state with a clear energy scale";
  std::vector<double> x = x0;
  double drift = 0.0, travelled = 0.0;
  constexpr int kCheckpoints = 200;
  for (int k = 1; k <= kCheckpoints; ++k) {
    const double t = duration * k / kCheckpoints;
    const auto status = integrator->AdvanceTo(t, t, x.data());
    EXPECT_EQ(status, simulation::IntegratorStatus::kOk) << "t = " << t;
    if (status != simulation::IntegratorStatus::kOk) return 1.0;
    drift = std::max(drift, std::abs(energy(x) - e0) / std::abs(e0));
    travelled = std::max(travelled, std::abs(x[0] - x0[0]));
  }
  EXPECT_GT(travelled, 0.1) << "the plant did not move: the test would be vacuous";
  return drift;
}

simulation::IntegratorOptions Rk4(double step) {
  simulation::IntegratorOptions o;
  o.kind = simulation::IntegratorKind::kRk4;
  o.rk4_step = step;
  return o;
}

simulation::IntegratorOptions TightCvode() {
  simulation::IntegratorOptions o;
  o.kind = simulation::IntegratorKind::kCvode;
  o.relative_tolerance = 1e-12;
  o.absolute_tolerance = 1e-14;
  return o;
}

// q = (0.2, 0.5), motors deflected by a few centiradians, everything moving.
const std::vector<double> kArmStart = {0.2, 0.5, 0.23, 0.47, 0.5, -1.0, 0.3, 0.0};

TEST(TwoLinkFlexibleArmTest, EnergyIsConservedWithoutDamping) {
  // The arm falls and swings under gravity for 2 s; the joint springs ring at ~230 and
  // ~400 rad/s, which RK4 at 10 us resolves to far below 1e-8.
  EXPECT_LT(RelativeEnergyDrift(ConservativeArm(LinkInertia::kPointMass), kArmStart, Rk4(1e-5), 2.0),
            1e-8);
}

TEST(TwoLinkFlexibleArmTest, EnergyIsConservedWithoutDampingForUniformRods) {
  EXPECT_LT(RelativeEnergyDrift(ConservativeArm(LinkInertia::kUniformRod), kArmStart,
                                TightCvode(), 2.0),
            1e-8);
}

TEST(FlexibleJointRigTest, EnergyIsConservedWithoutDamping) {
  // Link at 1 rad (gravity acting), motor deflected, both moving; qm = eta * theta.
  const double eta = RigConstants{}.gear_ratio;
  const std::vector<double> x0 = {1.0, eta * 1.02, 0.5, eta * 0.2};
  EXPECT_LT(RelativeEnergyDrift(ConservativeRig(), x0, Rk4(1e-4), 3.0), 1e-8);
  EXPECT_LT(RelativeEnergyDrift(ConservativeRig(), x0, TightCvode(), 3.0), 1e-8);
}

// dE/dt along x_dot (forward-mode Jet in the direction x_dot) equals the input power minus
// the dissipation: sum_j [tau_m qm_dot - b_m qm_dot^2 - tau_c tanh(qm_dot/v_c) qm_dot
// - k_d (qm_dot/eta - q_dot)^2] + tau_dist . q_dot - (link friction) . q_dot.
template <typename Model>
void CheckPowerBalance(const Model& model, const JointVector<double>& torque,
                       const JointVector<double>& disturbance, double gear_ratio,
                       const std::function<double(const std::vector<double>&)>& link_friction_power) {
  using Jet = ceres::Jet<double, 1>;
  const int n = model.num_joints();
  std::mt19937 rng(17);
  for (int trial = 0; trial < 5; ++trial) {
    const std::vector<double> x = RandomState(n, gear_ratio, &rng);
    const std::vector<double> x_dot = Derivative(model, x, torque, disturbance);
    std::vector<Jet> xj(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
      xj[i] = Jet(x[i]);
      xj[i].v[0] = x_dot[i];
    }
    const double energy_rate = FlexibleJointEnergy(model.template cast<Jet>(), xj.data()).v[0];
    double power = -link_friction_power(x);
    for (int j = 0; j < n; ++j) {
      const MotorSide<double> m = model.Motor(j);
      const double q_dot = x[2 * n + j], qm_dot = x[3 * n + j];
      const double deflection_rate = qm_dot / m.gear_ratio - q_dot;
      power += torque[j] * qm_dot + disturbance[j] * q_dot - m.viscous_friction * qm_dot * qm_dot -
               m.coulomb_friction * std::tanh(qm_dot / m.coulomb_velocity) * qm_dot -
               m.damping * deflection_rate * deflection_rate;
    }
    EXPECT_NEAR(energy_rate, power, 1e-9 * (std::abs(power) + 1.0)) << "trial " << trial;
  }
}

TEST(TwoLinkFlexibleArmTest, EnergyRateEqualsInputPowerMinusDissipation) {
  for (LinkInertia inertia : {LinkInertia::kPointMass, LinkInertia::kUniformRod}) {
    CheckPowerBalance(Arm(TableOne(), inertia), Vec({0.7, -0.3}), Vec({1.5, -2.0}), 1.0,
                      [](const std::vector<double>&) { return 0.0; });
  }
}

TEST(FlexibleJointRigTest, EnergyRateEqualsInputPowerMinusDissipation) {
  const RigParameters<double> p = RigWithFriction();
  CheckPowerBalance(Rig(p, RigConstants{}), Vec({0.4}), Vec({-3.0}), 50.0,
                    [&](const std::vector<double>& x) { return p.b_load * x[2] * x[2]; });
}

}  // namespace
}  // namespace ninatune::models
