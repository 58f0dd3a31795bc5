// Tests of the continuous-mode closed loop (closed_loop.h): the analytic (autodiff) Jacobian
// against central differences of Derivative() for the two-link arm (Table 1 plant, Table 2
// gains) and the rig (Table 5), and the documented true lumped nonlinearity of Eq. (11),
//
//   F = tau + M xi_dot + (1/2) M_dot xi,
//
// against the same formula with xi_dot obtained independently, by central differences of
// the recorded xi in a trace with a 10 us output period.
#include "src/simulation/closed_loop.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "src/io/gains_file.h"
#include "src/io/plant_file.h"
#include "src/io/scenario_file.h"
#include "src/simulation/simulator.h"

#ifndef NINATUNE_SOURCE_DIR
#error "NINATUNE_SOURCE_DIR (the repository root, a string literal) must be defined"
#endif

namespace ninatune::simulation {
namespace {

std::string Config(const std::string& relative) {
  return std::string(NINATUNE_SOURCE_DIR) + "/configs/" + relative;
}

models::FlexiblePlant LoadPlant(const std::string& name) {
  const std::string path = Config("plants/" + name);
  return io::FlexiblePlantOrThrow(io::LoadPlantFile(path), path);
}

struct LoopSetup {
  models::FlexiblePlant plant;
  controllers::ControllerConfig controller;
  Scenario scenario;
};

// Section 6: Table 1 arm, Table 2 gains, the sinusoid of Section 6.2.
LoopSetup Section6() {
  return {LoadPlant("two_link_table1.yaml"),
          io::LoadGainsFile(Config("gains/two_link_table2.yaml")).controller,
          io::LoadScenarioFile(Config("scenarios/section6_sinusoid.yaml"))};
}

// Section 7: Table 5 rig (2 kg) and Table 5 gains with a moving reference (a sinusoid from
// the hanging position) so that every term is exercised. With the shipped 6 N m motor limit
// (kept for the Jacobian test, where clipping must give a zero derivative) the loop winds up
// and diverges within tens of milliseconds of any sizeable error, so the trace test removes
// the limit.
LoopSetup Section7Sinusoid(bool keep_torque_limit) {
  LoopSetup s{LoadPlant("rig_2kg.yaml"), io::LoadGainsFile(Config("gains/rig_table5.yaml")).controller,
          io::LoadScenarioFile(Config("scenarios/section7_ramp_swing.yaml"))};
  controllers::ReferenceSpec spec;
  spec.shape = controllers::SinusoidReference{0.0, 0.3, 2.0, 0.0};
  s.scenario.reference = {spec};
  if (!keep_torque_limit) s.controller.motor_torque_limit = {0.0};
  return s;
}

// A state near the reference: plant angles within 0.1 rad of it (motor angles eta times a
// link-side angle), velocities within 1 rad/s, adaptive estimates in [-1, 1], beta_r near q.
std::vector<double> RandomState(const ClosedLoop& loop, double t, std::mt19937* rng) {
  std::uniform_real_distribution<double> small(-0.1, 0.1), unit(-1.0, 1.0);
  const int n = loop.num_joints();
  const controllers::LoadReference<double> r = loop.ReferenceAt(t);
  std::vector<double> x = loop.InitialState();
  for (int j = 0; j < n; ++j) {
    const double eta = loop.controller().gear_ratio(j);
    x[j] = r.ref[j] + small(*rng);
    x[n + j] = eta * (x[j] + 0.1 * small(*rng));
    x[2 * n + j] = r.ref_dot[j] + unit(*rng);
    x[3 * n + j] = eta * (x[2 * n + j] + unit(*rng));
  }
  const int beta = loop.plant_state_size() + loop.controller().beta_offset();
  for (int i = loop.plant_state_size(); i < beta; ++i) x[i] = unit(*rng);
  for (int j = 0; j < n; ++j) x[beta + j] = x[j] + 0.01 * small(*rng);
  return x;
}

// Every entry of the analytic Jacobian within 1e-5 of the central difference, relative to the
// largest entry of its row (rows mix rad/s and rad/s^2 of very different sizes).
void CheckJacobian(const LoopSetup& setup, int seed) {
  const ClosedLoop loop(setup.plant, setup.controller, setup.scenario);
  const int size = loop.state_size();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> time(0.1, 9.0);
  for (int trial = 0; trial < 4; ++trial) {
    const double t = time(rng);
    const std::vector<double> x = RandomState(loop, t, &rng);
    std::vector<double> jacobian(size * size);
    loop.Jacobian(t, x.data(), jacobian.data());
    std::vector<double> fd(size * size);
    for (int col = 0; col < size; ++col) {
      const double h = 1e-6 * std::max(1.0, std::abs(x[col]));
      std::vector<double> plus = x, minus = x, f_plus(size), f_minus(size);
      plus[col] += h;
      minus[col] -= h;
      loop.Derivative(t, plus.data(), f_plus.data());
      loop.Derivative(t, minus.data(), f_minus.data());
      for (int row = 0; row < size; ++row) {
        fd[col * size + row] = (f_plus[row] - f_minus[row]) / (2.0 * h);
      }
    }
    double largest = 0.0;
    for (int row = 0; row < size; ++row) {
      double scale = 0.0;
      for (int col = 0; col < size; ++col) {
        scale = std::max({scale, std::abs(jacobian[col * size + row]), std::abs(fd[col * size + row])});
      }
      for (int col = 0; col < size; ++col) {
        const double a = jacobian[col * size + row], b = fd[col * size + row];
        EXPECT_LE(std::abs(a - b), 1e-5 * scale + 1e-12)
            << "d x_dot[" << row << "] / d x[" << col << "] at t = " << t << ": analytic " << a
            << ", central difference " << b << ", row scale " << scale;
      }
      largest = std::max(largest, scale);
    }
    EXPECT_GT(largest, 1.0) << "a vacuous Jacobian";
  }
}

TEST(ClosedLoopTest, ArmJacobianMatchesCentralDifferences) {
  const LoopSetup s = Section6();
  ASSERT_EQ(ClosedLoop(s.plant, s.controller, s.scenario).state_size(), 8 + 4 + 4 + 2);
  CheckJacobian(s, 1);
}

TEST(ClosedLoopTest, RigJacobianMatchesCentralDifferences) {
  const LoopSetup s = Section7Sinusoid(true);
  ASSERT_EQ(ClosedLoop(s.plant, s.controller, s.scenario).state_size(), 4 + 2 + 2 + 1);
  CheckJacobian(s, 2);
}

TEST(ClosedLoopTest, InitialStateStartsAtTheScenarioAndBetaRDotAtAlphaDot) {
  const LoopSetup s = Section6();
  const ClosedLoop loop(s.plant, s.controller, s.scenario);
  const std::vector<double> x = loop.InitialState();
  // The arm starts at rest at alpha = beta = 0.
  for (int i = 0; i < loop.plant_state_size(); ++i) EXPECT_EQ(x[i], 0.0) << i;
  std::vector<double> x_dot(x.size());
  loop.Derivative(0.0, x.data(), x_dot.data());
  const int beta = loop.plant_state_size() + loop.controller().beta_offset();
  for (int j = 0; j < 2; ++j) {
    EXPECT_NEAR(x_dot[beta + j], 0.0, 1e-9) << "beta_r_dot(0) = alpha_dot(0) = 0, joint " << j;
  }
}

// Central difference of a recorded signal at index k.
double CentralDifference(const std::vector<double>& v, const std::vector<double>& time,
                         std::size_t k) {
  return (v[k + 1] - v[k - 1]) / (time[k + 1] - time[k - 1]);
}

// F - F_hat from the trace against tau + (M xi_dot + M_dot xi / 2, from differenced xi) -
// F_hat. The tolerance is relative to the dynamic part M xi_dot + M_dot xi / 2 (which is
// small on the motor side, where F is almost tau): an error in xi_dot would show there.
void ExpectEquationEleven(double f, double f_hat, double tau, double dynamic, const std::string& what,
                          double relative_tolerance = 1e-3) {
  EXPECT_NEAR(f - f_hat, tau + dynamic - f_hat, relative_tolerance * std::abs(dynamic) + 1e-8)
      << what << ": F = " << f << ", tau = " << tau << ", M xi_dot + M_dot xi / 2 = " << dynamic;
}

SimulationResult FineTrace(const LoopSetup& setup, double duration, double relative_tolerance) {
  Scenario scenario = setup.scenario;
  scenario.duration = duration;
  scenario.output_period = 1e-5;
  SimulationOptions options;
  options.integrator.relative_tolerance = relative_tolerance;
  options.integrator.absolute_tolerance = 1e-2 * relative_tolerance;
  return Simulate(setup.plant, setup.controller, scenario, options);
}

TEST(ClosedLoopTest, TrueNonlinearityOfTheArmMatchesEquationElevenWithDifferencedXi) {
  const LoopSetup s = Section6();
  const SimulationResult result = FineTrace(s, 0.25, 1e-11);
  ASSERT_EQ(result.status, SimulationStatus::kOk) << result.message;
  const Trace& trace = result.trace;
  const auto& arm = std::get<models::TwoLinkFlexibleArm<double>>(s.plant);
  const SubsystemTrace* load[2] = {trace.Find("load_1"), trace.Find("load_2")};
  const SubsystemTrace* motor[2] = {trace.Find("motor_1"), trace.Find("motor_2")};
  for (const SubsystemTrace* sub : {load[0], load[1], motor[0], motor[1]}) ASSERT_NE(sub, nullptr);

  for (double t_check : {0.1, 0.2}) {
    const std::size_t k = static_cast<std::size_t>(std::lround(t_check / 1e-5));
    ASSERT_LT(k + 1, trace.time.size());
    ASSERT_NEAR(trace.time[k], t_check, 1e-12);
    // Link side: M(q) and M_dot(q, q_dot) at the recorded state.
    models::JointVector<double> q(2), q_dot(2), xi(2), xi_dot(2), tau(2);
    for (int j = 0; j < 2; ++j) {
      q[j] = load[j]->q[k];
      q_dot[j] = load[j]->q_dot[k];
      xi[j] = load[j]->xi[k];
      xi_dot[j] = CentralDifference(load[j]->xi, trace.time, k);
      tau[j] = load[j]->tau[k];
    }
    models::JointMatrix<double> mass, mass_dot;
    models::JointVector<double> bias;
    arm.LinkTerms(q, q_dot, &mass, &mass_dot, &bias);
    const models::JointVector<double> dynamic = mass * xi_dot + 0.5 * mass_dot * xi;
    for (int j = 0; j < 2; ++j) {
      const std::string at = std::to_string(j + 1) + " at t = " + std::to_string(t_check);
      ExpectEquationEleven(load[j]->F[k], load[j]->F_hat[k], tau[j], dynamic[j], "load_" + at);
      // Motor side: M = J_motor (direct drive), M_dot = 0.
      const double motor_dynamic =
          arm.Motor(j).inertia * CentralDifference(motor[j]->xi, trace.time, k);
      ExpectEquationEleven(motor[j]->F[k], motor[j]->F_hat[k], motor[j]->tau[k], motor_dynamic,
                           "motor_" + at);
    }
  }
}

TEST(ClosedLoopTest, TrueNonlinearityOfTheRigMatchesEquationElevenWithDifferencedXi) {
  // On the rig the motor reference is eta beta_r, so the motor-side xi_dot contains
  // eta beta_r_ddot (the time derivative of Eq. (51) along the trajectory).
  // The rig's motor-side F is tau plus J_motor xi_dot, where xi_dot is the small difference
  // of large terms (eta beta_r_ddot and qm_ddot, both stiff): an integration at rtol 1e-11
  // leaves a 20 % error in that small part (0.03 % of F), so this test integrates at 1e-13
  // and allows 1 % of it.
  const LoopSetup s = Section7Sinusoid(false);
  const SimulationResult result = FineTrace(s, 0.25, 1e-13);
  ASSERT_EQ(result.status, SimulationStatus::kOk) << result.message;
  const Trace& trace = result.trace;
  const auto& rig = std::get<models::FlexibleJointRig<double>>(s.plant);
  const SubsystemTrace* load = trace.Find("load_1");
  const SubsystemTrace* motor = trace.Find("motor_1");
  ASSERT_NE(load, nullptr);
  ASSERT_NE(motor, nullptr);
  for (double t_check : {0.1, 0.2}) {
    const std::size_t k = static_cast<std::size_t>(std::lround(t_check / 1e-5));
    ASSERT_LT(k + 1, trace.time.size());
    const std::string at = " at t = " + std::to_string(t_check);
    ExpectEquationEleven(load->F[k], load->F_hat[k], load->tau[k],
                         rig.parameters().J_load * CentralDifference(load->xi, trace.time, k),
                         "load_1" + at);
    ExpectEquationEleven(motor->F[k], motor->F_hat[k], motor->tau[k],
                         rig.parameters().J_motor * CentralDifference(motor->xi, trace.time, k),
                         "motor_1" + at, 1e-2);
  }
}

// The record's F of one joint is taken from a scalar expression instead of Eigen's products:
// it must be Eigen's result bit for bit, signed zeros and subnormals included.
TEST(LoadSideNonlinearityTest, OneJointGivesEigensBits) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> mantissa(-10.0, 10.0);
  std::uniform_int_distribution<int> exponent(-12, 12);
  const std::vector<double> special = {0.0, -0.0, 1e-310, -1e-310, 4.9e-324, 1e300, -1e300, 1.0, -1.0, 0.5};
  auto draw = [&] {
    if (rng() % 3 == 0) return special[rng() % special.size()];
    return mantissa(rng) * std::pow(10.0, exponent(rng));
  };
  int compared = 0, zeros = 0;
  for (int i = 0; i < 200000; ++i) {
    models::JointVector<double> tau(1), xi_dot(1), xi(1);
    models::JointMatrix<double> mass(1, 1), mass_dot(1, 1);
    tau[0] = draw();
    mass(0, 0) = draw();
    xi_dot[0] = draw();
    mass_dot(0, 0) = draw();
    xi[0] = draw();
    const models::JointVector<double> eigen = tau + mass * xi_dot + 0.5 * mass_dot * xi;
    const models::JointVector<double> f = LoadSideNonlinearity(tau, mass, mass_dot, xi_dot, xi);
    ASSERT_EQ(f.size(), 1);
    if (std::isnan(eigen[0])) {
      EXPECT_TRUE(std::isnan(f[0]));
      continue;
    }
    ASSERT_EQ(std::memcmp(&f[0], &eigen[0], sizeof(double)), 0)
        << tau[0] << " " << mass(0, 0) << " " << xi_dot[0] << " " << mass_dot(0, 0) << " " << xi[0] << ": "
        << f[0] << " vs " << eigen[0];
    ++compared;
    if (eigen[0] == 0.0) ++zeros;
  }
  EXPECT_GT(compared, 150000);
  EXPECT_GT(zeros, 200);  // signed zeros were among the cases
}

TEST(LoadSideNonlinearityTest, TwoJointsAreEigensProducts) {
  models::JointVector<double> tau(2), xi_dot(2), xi(2);
  models::JointMatrix<double> mass(2, 2), mass_dot(2, 2);
  tau << 0.3, -1.2;
  mass << 2.0, 0.4, 0.4, 0.7;
  mass_dot << 0.1, -0.05, -0.05, 0.0;
  xi_dot << 1.5, -0.25;
  xi << -0.02, 0.3;
  const models::JointVector<double> eigen = tau + mass * xi_dot + 0.5 * mass_dot * xi;
  const models::JointVector<double> f = LoadSideNonlinearity(tau, mass, mass_dot, xi_dot, xi);
  ASSERT_EQ(f.size(), 2);
  EXPECT_EQ(std::memcmp(f.data(), eigen.data(), 2 * sizeof(double)), 0);
}

}  // namespace
}  // namespace ninatune::simulation
