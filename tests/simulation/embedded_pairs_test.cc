// What every embedded Runge-Kutta pair of the sampled plant (embedded_runge_kutta.h) must do,
// run on Dormand-Prince 5(4) and on RK4(3) alike: land on every output time, carry its last
// stage into the next step and take the sample's derivative in place of its first one to
// the bit, count its work, and report a failing right-hand side and the step limit, or
// shrink the step past a non-finite stage.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "src/simulation/dormand_prince_integrator.h"
#include "src/simulation/open_loop_plant.h"
#include "src/simulation/rk43_integrator.h"
#include "tests/simulation/failing_system.h"
#include "tests/simulation/two_mass_spring.h"

namespace ninatune::simulation {
namespace {

using testing::TwoMassExact;
using testing::TwoMassRelativeError;
using testing::TwoMassSpring;
using testing::WithTolerances;

template <typename Pair>
class EmbeddedPairTest : public ::testing::Test {};

using Pairs = ::testing::Types<DormandPrinceIntegrator, Rk43Integrator>;
TYPED_TEST_SUITE(EmbeddedPairTest, Pairs);

// The largest error at the outputs of LandsExactlyOnEveryOutputTime (rtol 1e-9): Dormand-Prince
// 5(4) within 1e-8 of the deflection, as its test had it before the pairs shared it; RK4(3),
// a fourth-order solution controlled by a third-order estimate, within 1e-7.
template <typename Pair>
constexpr double kLandingError = std::is_same_v<Pair, DormandPrinceIntegrator> ? 1e-8 : 1e-7;

TYPED_TEST(EmbeddedPairTest, LandsExactlyOnEveryOutputTime) {
  OpenLoopPlant plant(TwoMassSpring());
  const std::vector<double> x0 = TwoMassExact(0.0);
  TypeParam pair(&plant, WithTolerances(1e-9, 1e-11), 0.0, x0.data());
  // Output times that no step grid would hit: the state at each is the exact one there.
  std::vector<double> x(4);
  for (double t : {1e-4, 0.0370001, 0.1, 0.3333333, 0.5}) {
    ASSERT_EQ(pair.AdvanceTo(t, t, x.data()), IntegratorStatus::kOk);
    EXPECT_LT(TwoMassRelativeError(x, t), kLandingError<TypeParam>) << "t = " << t;
  }
}

// How the second of two runs restarts after each 1 ms output: evaluating its first stage
// itself (the first run carries its last stage over), or taking it from outside (both runs
// restart; the first evaluates it).
enum class SecondRun { kRestartsAndEvaluates, kRestartsAndIsProvided };

// Expects the two runs' states equal to the bit at every output.
template <typename Pair>
void ExpectSameRuns(Pair& first, Pair& second, OdeSystem& plant, int outputs, SecondRun mode) {
  std::vector<double> x(4), y(4), y_dot(4);
  for (int k = 1; k <= outputs; ++k) {
    const double t = 1e-3 * k;
    ASSERT_EQ(first.AdvanceTo(t, t, x.data()), IntegratorStatus::kOk);
    ASSERT_EQ(second.AdvanceTo(t, t, y.data()), IntegratorStatus::kOk);
    for (int i = 0; i < 4; ++i) ASSERT_EQ(x[i], y[i]) << "t = " << t << ", state " << i;
    second.Restart(t, y.data());
    if (mode == SecondRun::kRestartsAndIsProvided) {
      first.Restart(t, x.data());
      ASSERT_EQ(plant.Derivative(t, y.data(), y_dot.data()), 0);
      second.ProvideDerivative(y_dot.data());
    }
  }
}

// The two runs of ExpectSameRuns on the two-mass spring at rtol 1e-6, atol 1e-8; their
// counters.
template <typename Pair>
std::pair<SolverCounters, SolverCounters> SameRunsCounters(int outputs, SecondRun mode) {
  OpenLoopPlant plant(TwoMassSpring());
  const std::vector<double> x0 = TwoMassExact(0.0);
  Pair first(&plant, WithTolerances(1e-6, 1e-8), 0.0, x0.data());
  Pair second(&plant, WithTolerances(1e-6, 1e-8), 0.0, x0.data());
  ExpectSameRuns(first, second, plant, outputs, mode);
  return {first.counters(), second.counters()};
}

TYPED_TEST(EmbeddedPairTest, TheLastStageIsTheNextFirstStageBitForBit) {
  // First same as last: the run that carries f(t + h, x_new) into the next step is, to the
  // bit, the run that evaluates the first stage afresh after a restart at every output (a
  // restart keeps the step size).
  constexpr int kOutputs = 100;
  const auto [c, r] = SameRunsCounters<TypeParam>(kOutputs, SecondRun::kRestartsAndEvaluates);
  // Without restarts: one first stage, then stages - 1 new evaluations per attempted step.
  EXPECT_EQ(c.rhs_evaluations, 1 + (TypeParam::kStages - 1) * (c.steps + c.error_test_failures));
  EXPECT_EQ(c.restarts, 0);
  EXPECT_EQ(c.jacobian_evaluations, 0);
  EXPECT_EQ(c.linear_setups, 0);
  EXPECT_EQ(r.restarts, kOutputs);
  EXPECT_EQ(r.steps, c.steps);
  EXPECT_EQ(r.rhs_evaluations, c.rhs_evaluations + kOutputs - 1);  // the last restart evaluates nothing
}

TYPED_TEST(EmbeddedPairTest, AProvidedDerivativeReplacesTheFirstStageBitForBit) {
  // The sampled loop hands the trace record's plant derivative to the integrator after each
  // restart: the run must be the same to the bit as one that evaluates it itself, at one
  // evaluation less a restart.
  constexpr int kPeriods = 200;
  const auto [evaluating, provided] = SameRunsCounters<TypeParam>(kPeriods, SecondRun::kRestartsAndIsProvided);
  EXPECT_EQ(provided.steps, evaluating.steps);
  EXPECT_EQ(provided.rhs_evaluations, evaluating.rhs_evaluations - (kPeriods - 1));
  // One step a period after the first (h lambda = 0.04).
  EXPECT_LE(provided.steps, kPeriods + 3);
  EXPECT_EQ(provided.restarts, kPeriods);
}

TYPED_TEST(EmbeddedPairTest, RightHandSideFailuresAndTheStepLimitAreReported) {
  using Failing = testing::FailingAfterTenthSecond;
  const double x0 = 1.0;
  double x = 0.0;
  Failing fatal(-1), recoverable(1);
  TypeParam pair_fatal(&fatal, WithTolerances(1e-6, 1e-8), 0.0, &x0);
  EXPECT_EQ(pair_fatal.AdvanceTo(1.0, 1.0, &x), IntegratorStatus::kRhsFatal);
  EXPECT_FALSE(pair_fatal.last_message().empty());
  TypeParam pair_recoverable(&recoverable, WithTolerances(1e-6, 1e-8), 0.0, &x0);
  EXPECT_EQ(pair_recoverable.AdvanceTo(1.0, 1.0, &x), IntegratorStatus::kRhsFailed);
  EXPECT_NE(pair_recoverable.last_message().find("not finite"), std::string::npos)
      << pair_recoverable.last_message();
  EXPECT_NEAR(x, std::exp(-0.1), 1e-3);  // the state where it stopped, just past t = 0.1
  EXPECT_GT(pair_recoverable.counters().error_test_failures, 20);  // each failure a rejection

  OpenLoopPlant plant(TwoMassSpring());
  const std::vector<double> start = TwoMassExact(0.0);
  IntegratorOptions limited = WithTolerances(1e-10, 1e-12);
  limited.max_steps = 20;
  TypeParam pair_limited(&plant, limited, 0.0, start.data());
  std::vector<double> y(4);
  EXPECT_EQ(pair_limited.AdvanceTo(1.0, 1.0, y.data()), IntegratorStatus::kTooMuchWork);
  EXPECT_EQ(pair_limited.counters().steps, 20);
  EXPECT_FALSE(pair_limited.last_message().empty());
}

// A right-hand side that is not finite at stage points whose load angle q exceeds a bound
// the exact trajectory stays below: an overshooting trial step fails, a smaller one passes.
class NonFiniteAboveBound : public OdeSystem {
 public:
  explicit NonFiniteAboveBound(double bound) : plant_(TwoMassSpring()), bound_(bound) {}
  int size() const override { return 4; }
  int Derivative(double t, const double* x, double* x_dot) override {
    plant_.Derivative(t, x, x_dot);
    if (x[0] > bound_) {
      x_dot[2] = std::numeric_limits<double>::quiet_NaN();
      return 1;
    }
    return 0;
  }

 private:
  OpenLoopPlant plant_;
  double bound_;
};

TYPED_TEST(EmbeddedPairTest, ANonFiniteStageShrinksTheStepAndTheRunGoesOn) {
  // q(t) = c (1 - cos(omega t)) rises to 2 c = 0.0103 rad at t = 0.077 s (c the centre of
  // mass); the whole-interval first step's stages overshoot far above it.
  const double centre = testing::TwoMassSolution(TwoMassSpring(), testing::kTestDeflection).centre;
  NonFiniteAboveBound system(1.05 * 2.0 * centre);
  const std::vector<double> x0 = TwoMassExact(0.0);
  TypeParam pair(&system, WithTolerances(1e-8, 1e-10), 0.0, x0.data());
  std::vector<double> x(4);
  ASSERT_EQ(pair.AdvanceTo(0.2, 0.2, x.data()), IntegratorStatus::kOk) << pair.last_message();
  EXPECT_GE(pair.counters().error_test_failures, 1);
  EXPECT_LT(TwoMassRelativeError(x, 0.2), 1e-6);
}

}  // namespace
}  // namespace ninatune::simulation
