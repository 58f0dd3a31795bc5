// CVODE vs RK4 vs an analytic solution (DESIGN.md section 4, STYLE.md habit 14): the
// undamped two-mass spring of tests/simulation/two_mass_spring.h.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "src/models/flexible_joint_rig.h"
#include "src/simulation/cvode_integrator.h"
#include "src/simulation/integrator.h"
#include "src/simulation/open_loop_plant.h"
#include "src/simulation/rk4_integrator.h"
#include "tests/simulation/failing_system.h"
#include "tests/simulation/two_mass_spring.h"

namespace ninatune::simulation {
namespace {

constexpr double kDeflection = 0.01;  // rad, d0
using testing::TwoMassSolution;
using testing::TwoMassSpring;

std::vector<double> InitialDeflection(double eta) { return {0.0, eta * kDeflection, 0.0, 0.0}; }

IntegratorOptions CvodeOptions() {
  IntegratorOptions o;
  o.kind = IntegratorKind::kCvode;
  o.relative_tolerance = 1e-10;
  o.absolute_tolerance = 1e-12;
  return o;
}

IntegratorOptions Rk4Options(double step) {
  IntegratorOptions o;
  o.kind = IntegratorKind::kRk4;
  o.rk4_step = step;
  return o;
}

// Largest error in the link angle and the motor angle on the link side, relative to d0, at
// 100 outputs over `duration`.
double MaxRelativeError(Integrator& integrator, const TwoMassSolution& exact, double t0,
                        double duration, std::vector<double>* x) {
  const double eta = 50.0;
  double worst = 0.0;
  for (int k = 1; k <= 100; ++k) {
    const double t = t0 + duration * k / 100.0;
    EXPECT_EQ(integrator.AdvanceTo(t, t, x->data()), IntegratorStatus::kOk) << "t = " << t;
    const std::vector<double> e = exact.At(t, kDeflection, eta);
    worst = std::max(worst, std::abs((*x)[0] - e[0]) / kDeflection);
    worst = std::max(worst, std::abs((*x)[1] - e[1]) / (eta * kDeflection));
  }
  return worst;
}

TEST(TwoMassSpringSolutionTest, FrequencyMatchesTableFive) {
  // omega^2 = 927 (1/1.09 + 1/(2500 (4.65e-4))) = 927 (0.917431 + 0.860215) = 1647.9 1/s^2.
  const TwoMassSolution exact(TwoMassSpring(), kDeflection);
  EXPECT_NEAR(exact.omega * exact.omega, 927.0 * (1.0 / 1.09 + 1.0 / 1.1625), 1e-9);
  EXPECT_NEAR(exact.omega, 40.594, 1e-3);
  // The analytic solution starts at the initial state and satisfies the ODE.
  const std::vector<double> x0 = exact.At(0.0, kDeflection, 50.0);
  const std::vector<double> expected = InitialDeflection(50.0);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(x0[i], expected[i], 1e-15) << i;
  OpenLoopPlant plant(TwoMassSpring());
  const double t = 0.123, h = 1e-6;
  const std::vector<double> x = exact.At(t, kDeflection, 50.0);
  std::vector<double> x_dot(4);
  ASSERT_EQ(plant.Derivative(t, x.data(), x_dot.data()), 0);
  const std::vector<double> plus = exact.At(t + h, kDeflection, 50.0);
  const std::vector<double> minus = exact.At(t - h, kDeflection, 50.0);
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(x_dot[i], (plus[i] - minus[i]) / (2.0 * h), 1e-6 * (1.0 + std::abs(x_dot[i]))) << i;
  }
}

TEST(CvodeIntegratorTest, MatchesTheAnalyticTwoMassSpring) {
  const auto rig = TwoMassSpring();
  const TwoMassSolution exact(rig, kDeflection);
  OpenLoopPlant plant(rig);
  std::vector<double> x = InitialDeflection(50.0);
  CvodeIntegrator cvode(&plant, CvodeOptions(), 0.0, x.data());
  // 1 s is 6.5 periods of the 155 ms oscillation.
  EXPECT_LT(MaxRelativeError(cvode, exact, 0.0, 1.0, &x), 1e-6);
  const SolverCounters c = cvode.counters();
  EXPECT_GT(c.steps, 0);
  EXPECT_GT(c.rhs_evaluations, c.steps);  // at least one RHS call per Newton iteration
  EXPECT_GT(c.linear_setups, 0);
  EXPECT_EQ(c.restarts, 0);
  EXPECT_TRUE(cvode.last_message().empty()) << cvode.last_message();
}

TEST(Rk4IntegratorTest, MatchesTheAnalyticTwoMassSpring) {
  const auto rig = TwoMassSpring();
  const TwoMassSolution exact(rig, kDeflection);
  OpenLoopPlant plant(rig);
  std::vector<double> x = InitialDeflection(50.0);
  // omega h = 8e-4: RK4's global error ~ omega t (omega h)^4 / 120 ~ 1e-12.
  constexpr double kStep = 2e-5;
  Rk4Integrator rk4(&plant, kStep, 0.0, x.data());
  EXPECT_LT(MaxRelativeError(rk4, exact, 0.0, 1.0, &x), 1e-8);
  const SolverCounters c = rk4.counters();
  EXPECT_EQ(c.steps, 50000);  // 100 outputs of 10 ms, 500 steps each
  EXPECT_EQ(c.rhs_evaluations, 4 * c.steps);
  EXPECT_EQ(c.restarts, 0);
}

TEST(Rk4IntegratorTest, IsFourthOrder) {
  // Halving the step divides the error by ~16.
  const auto rig = TwoMassSpring();
  const TwoMassSolution exact(rig, kDeflection);
  OpenLoopPlant plant(rig);
  auto error = [&](double step) {
    std::vector<double> x = InitialDeflection(50.0);
    Rk4Integrator rk4(&plant, step, 0.0, x.data());
    return MaxRelativeError(rk4, exact, 0.0, 1.0, &x);
  };
  const double coarse = error(1e-3), fine = error(5e-4);
  EXPECT_GT(coarse / fine, 12.0);
  EXPECT_LT(coarse / fine, 20.0);
}

TEST(Rk4IntegratorTest, LandsExactlyOnOutputTimesThatAreNotMultiplesOfTheStep) {
  // Outputs every 10 ms with a 30 us step: the last step before each output is shortened.
  const auto rig = TwoMassSpring();
  const TwoMassSolution exact(rig, kDeflection);
  OpenLoopPlant plant(rig);
  std::vector<double> x = InitialDeflection(50.0);
  Rk4Integrator fine(&plant, 3e-5, 0.0, x.data());
  EXPECT_LT(MaxRelativeError(fine, exact, 0.0, 1.0, &x), 1e-7);
}

TEST(MakeIntegratorTest, BuildsTheRequestedKind) {
  const auto rig = TwoMassSpring();
  const TwoMassSolution exact(rig, kDeflection);
  OpenLoopPlant plant(rig);
  std::vector<double> x0 = InitialDeflection(50.0);
  for (const IntegratorOptions& options : {CvodeOptions(), Rk4Options(2e-5)}) {
    std::vector<double> x = x0;
    std::unique_ptr<Integrator> integrator = MakeIntegrator(&plant, options, 0.0, x.data());
    EXPECT_LT(MaxRelativeError(*integrator, exact, 0.0, 0.5, &x), 1e-6);
    const bool is_rk4 = dynamic_cast<Rk4Integrator*>(integrator.get()) != nullptr;
    EXPECT_EQ(is_rk4, options.kind == IntegratorKind::kRk4);
    EXPECT_GT(integrator->counters().steps, 0);
  }
}

TEST(CvodeIntegratorTest, AgreesWithRk4) {
  const auto rig = TwoMassSpring();
  OpenLoopPlant plant(rig);
  std::vector<double> x_cvode = InitialDeflection(50.0), x_rk4 = x_cvode;
  CvodeIntegrator cvode(&plant, CvodeOptions(), 0.0, x_cvode.data());
  Rk4Integrator rk4(&plant, 2e-5, 0.0, x_rk4.data());
  for (int k = 1; k <= 50; ++k) {
    const double t = 0.02 * k;
    ASSERT_EQ(cvode.AdvanceTo(t, t, x_cvode.data()), IntegratorStatus::kOk);
    ASSERT_EQ(rk4.AdvanceTo(t, t, x_rk4.data()), IntegratorStatus::kOk);
    EXPECT_NEAR(x_cvode[0], x_rk4[0], 1e-6 * kDeflection) << "t = " << t;
    EXPECT_NEAR(x_cvode[1], x_rk4[1], 1e-6 * 50.0 * kDeflection) << "t = " << t;
  }
}

// Restart at (t, x) and carry on: the accuracy is kept, the restart is counted, and the new
// state is really used (restarting onto a different analytic solution follows that one).
template <typename MakeFn>
void CheckRestart(MakeFn make, double tolerance) {
  const auto rig = TwoMassSpring();
  const TwoMassSolution exact(rig, kDeflection);
  OpenLoopPlant plant(rig);
  std::vector<double> x = InitialDeflection(50.0);
  std::unique_ptr<Integrator> integrator = make(&plant, x.data());
  EXPECT_LT(MaxRelativeError(*integrator, exact, 0.0, 0.5, &x), tolerance);
  integrator->Restart(0.5, x.data());
  EXPECT_LT(MaxRelativeError(*integrator, exact, 0.5, 0.5, &x), tolerance);
  EXPECT_EQ(integrator->counters().restarts, 1);
  const long steps_before = integrator->counters().steps;
  EXPECT_GT(steps_before, 0);

  // Jump onto the solution shifted by a quarter period: x(t) = exact(t + T/4).
  const double shift = 0.25 * 2.0 * std::acos(-1.0) / exact.omega;
  std::vector<double> jumped = exact.At(1.0 + shift, kDeflection, 50.0);
  integrator->Restart(1.0, jumped.data());
  double worst = 0.0;
  for (int k = 1; k <= 50; ++k) {
    const double t = 1.0 + 0.01 * k;
    ASSERT_EQ(integrator->AdvanceTo(t, t, jumped.data()), IntegratorStatus::kOk);
    const std::vector<double> e = exact.At(t + shift, kDeflection, 50.0);
    worst = std::max(worst, std::abs(jumped[0] - e[0]) / kDeflection);
    worst = std::max(worst, std::abs(jumped[1] - e[1]) / (50.0 * kDeflection));
  }
  EXPECT_LT(worst, tolerance);
  EXPECT_EQ(integrator->counters().restarts, 2);
  // Counters accumulate over restarts.
  EXPECT_GT(integrator->counters().steps, steps_before);
}

TEST(CvodeIntegratorTest, RestartKeepsAccuracy) {
  CheckRestart(
      [](OdeSystem* system, const double* x0) {
        return std::make_unique<CvodeIntegrator>(system, CvodeOptions(), 0.0, x0);
      },
      1e-6);
}

TEST(Rk4IntegratorTest, RestartKeepsAccuracy) {
  CheckRestart(
      [](OdeSystem* system, const double* x0) {
        return std::make_unique<Rk4Integrator>(system, 2e-5, 0.0, x0);
      },
      1e-8);
}

TEST(CvodeIntegratorTest, DoesNotStepPastTheStopTime) {
  // A right-hand side that is only valid up to t = 0.3 (it fails after): with the stop time
  // at 0.3 the solver never evaluates beyond it.
  class GuardedDecay : public OdeSystem {
   public:
    int size() const override { return 1; }
    int Derivative(double t, const double* x, double* x_dot) override {
      max_time = std::max(max_time, t);
      x_dot[0] = -x[0];
      return t > 0.3 + 1e-12 ? -1 : 0;
    }
    double max_time = 0.0;
  } decay;
  const double x0 = 1.0;
  CvodeIntegrator cvode(&decay, CvodeOptions(), 0.0, &x0);
  double x = 0.0;
  ASSERT_EQ(cvode.AdvanceTo(0.3, 0.3, &x), IntegratorStatus::kOk) << cvode.last_message();
  EXPECT_NEAR(x, std::exp(-0.3), 1e-9);
  EXPECT_LE(decay.max_time, 0.3 + 1e-12);
}

TEST(CvodeIntegratorTest, FatalRightHandSideIsReportedNotThrown) {
  class Failing : public OdeSystem {
   public:
    int size() const override { return 1; }
    int Derivative(double t, const double* x, double* x_dot) override {
      x_dot[0] = -x[0];
      return t > 0.1 ? -1 : 0;
    }
  } failing;
  const double x0 = 1.0;
  CvodeIntegrator cvode(&failing, CvodeOptions(), 0.0, &x0);
  double x = 0.0;
  EXPECT_EQ(cvode.AdvanceTo(1.0, 1.0, &x), IntegratorStatus::kRhsFatal);
  EXPECT_FALSE(cvode.last_message().empty());
  EXPECT_GT(x, std::exp(-0.11) - 1e-6);  // the state where it stopped, about t = 0.1
}

TEST(CvodeIntegratorTest, PersistentlyRecoverableRightHandSideFailureIsReported) {
  // After its first few calls the right-hand side only ever reports a recoverable failure
  // (what a non-finite derivative gives): CVODE retries smaller steps, then gives up.
  class NonFinite : public OdeSystem {
   public:
    int size() const override { return 1; }
    int Derivative(double, const double* x, double* x_dot) override {
      x_dot[0] = -x[0];
      return ++calls > 5 ? 1 : 0;
    }
    int calls = 0;
  } non_finite;
  const double x0 = 1.0;
  CvodeIntegrator cvode(&non_finite, CvodeOptions(), 0.0, &x0);
  double x = 0.0;
  EXPECT_EQ(cvode.AdvanceTo(1.0, 1.0, &x), IntegratorStatus::kRhsFailed) << cvode.last_message();
  EXPECT_FALSE(cvode.last_message().empty());
}

TEST(CvodeIntegratorTest, StepLimitGivesTooMuchWork) {
  const auto rig = TwoMassSpring();
  OpenLoopPlant plant(rig);
  std::vector<double> x = InitialDeflection(50.0);
  IntegratorOptions options = CvodeOptions();
  options.max_steps = 50;  // 6.5 periods at rtol 1e-10 take thousands of steps
  CvodeIntegrator cvode(&plant, options, 0.0, x.data());
  EXPECT_EQ(cvode.AdvanceTo(1.0, 1.0, x.data()), IntegratorStatus::kTooMuchWork);
  EXPECT_FALSE(cvode.last_message().empty());
}

TEST(Rk4IntegratorTest, RightHandSideFailuresAreReported) {
  using Failing = testing::FailingAfterTenthSecond;
  const double x0 = 1.0;
  double x = 0.0;
  Failing fatal(-1), recoverable(1);
  Rk4Integrator rk4_fatal(&fatal, 1e-3, 0.0, &x0);
  EXPECT_EQ(rk4_fatal.AdvanceTo(1.0, 1.0, &x), IntegratorStatus::kRhsFatal);
  EXPECT_FALSE(rk4_fatal.last_message().empty());
  Rk4Integrator rk4_recoverable(&recoverable, 1e-3, 0.0, &x0);
  EXPECT_EQ(rk4_recoverable.AdvanceTo(1.0, 1.0, &x), IntegratorStatus::kRhsFailed);
}

}  // namespace
}  // namespace ninatune::simulation
