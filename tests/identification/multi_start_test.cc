// Several starts of the output error (identification/multi_start.h): the draws, the cost at
// given noise levels, Satterthwaite's scale and degrees of freedom, the test against the
// best and the widening to the hull of the set.
#include "identification/multi_start.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "identification/chi_square.h"

namespace ninatune::identification {
namespace {

std::vector<ParameterStart> RigStart() {
  std::vector<ParameterStart> start(ParameterNames(ModelKind::kRig).size());
  for (std::size_t j = 0; j < start.size(); ++j) start[j].value = 1.0 + static_cast<double>(j);
  return start;
}

TEST(MultiStartTest, StartZeroIsTheBaseAndTheOthersStayWithinTheFactor) {
  const std::vector<ParameterInfo>& table = ParameterTable(ModelKind::kRig);
  std::vector<ParameterStart> base = RigStart();
  base[3].fixed = true;        // k_s held
  base[0].upper = 1.5;         // J_load bounded above
  const StartsSpec spec{6, 4.0, 7};
  const auto starts = DrawStarts(base, table, spec);
  ASSERT_EQ(starts.size(), 6u);
  for (std::size_t j = 0; j < base.size(); ++j) EXPECT_EQ(starts[0][j].value, base[j].value);
  bool moved = false;
  for (std::size_t i = 1; i < starts.size(); ++i) {
    for (std::size_t j = 0; j < base.size(); ++j) {
      const double v = starts[i][j].value;
      if (base[j].fixed || table[j].sign == ParameterSign::kAny) {
        EXPECT_EQ(v, base[j].value) << table[j].name;
        continue;
      }
      EXPECT_GE(v, std::max(base[j].value / 4.0, table[j].start_floor)) << table[j].name;
      EXPECT_LE(v, base[j].value * 4.0) << table[j].name;
      if (base[j].upper) {
        EXPECT_LE(v, *base[j].upper);
      }
      moved = moved || v != base[j].value;
    }
  }
  EXPECT_TRUE(moved);
  // The same seed, the same draws; another seed, others.
  const auto again = DrawStarts(base, table, spec);
  const auto other = DrawStarts(base, table, StartsSpec{6, 4.0, 8});
  EXPECT_EQ(again[3][4].value, starts[3][4].value);
  EXPECT_NE(other[3][4].value, starts[3][4].value);
  EXPECT_EQ(DrawStarts(base, table, StartsSpec{1, 4.0, 7}).size(), 1u);
}

TEST(MultiStartTest, CostAtNoiseLevelsCountsEveryChannelAndThePriors) {
  StartOutcome s;
  s.residual_rms_channel = {2.0, 3.0, 0.0};
  s.residual_count_channel = {10.0, 20.0, 0.0};  // the third channel is not logged
  s.parameters.resize(2);
  s.parameters[1].value = 2.0;
  std::vector<ParameterStart> start(2);
  EXPECT_DOUBLE_EQ(CostAtNoiseLevels(s, {1.0, 3.0, 1.0}, start), 0.5 * (10 * 4.0 + 20 * 1.0));
  PriorSpec prior;
  prior.mean = 1.0;
  prior.sigma = 0.5;  // residual (2 - 1) / 0.5 = 2
  start[1].prior = prior;
  EXPECT_DOUBLE_EQ(CostAtNoiseLevels(s, {1.0, 3.0, 1.0}, start), 30.0 + 2.0);
}

TEST(MultiStartTest, SatterthwaiteMatchesTheFirstTwoMoments) {
  const Satterthwaite ones = SatterthwaiteOf({1.0, 1.0, 1.0, 1.0});
  EXPECT_DOUBLE_EQ(ones.scale, 1.0);
  EXPECT_DOUBLE_EQ(ones.dof, 4.0);
  // sum lambda chi^2_1 has mean sum lambda and variance 2 sum lambda^2; c chi^2_nu has c nu
  // and 2 c^2 nu.
  const Satterthwaite s = SatterthwaiteOf({1.0, 3.0});
  EXPECT_DOUBLE_EQ(s.scale * s.dof, 4.0);
  EXPECT_DOUBLE_EQ(s.scale * s.scale * s.dof, 10.0);
  EXPECT_THROW(SatterthwaiteOf({}), std::invalid_argument);
  EXPECT_THROW(SatterthwaiteOf({1.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(SatterthwaiteOf({1.0, std::nan("")}), std::invalid_argument);
}

// Outcomes of one channel (sigma 1 everywhere), 2 n rms^2 / 2 = the cost.
StartOutcome Outcome(bool passed, double cost, double value, std::vector<double> lambda) {
  StartOutcome o;
  o.passed = passed;
  o.outcome = passed ? "plant" : "validation_rejected";
  o.residual_rms_channel = {std::sqrt(cost / 50.0)};
  o.residual_count_channel = {100.0};
  o.channel_sigma = o.data_noise_sigma = {1.0};
  o.variance_inflation = std::move(lambda);
  ParameterEstimate e;
  e.name = "k_s";
  e.value = value;
  e.sigma = 0.5;
  e.lower95 = value - 1.0;
  e.upper95 = value + 1.0;
  o.parameters = {e};
  return o;
}

TEST(MultiStartTest, TheSetHoldsTheStartsTheTestDoesNotReject) {
  // Two directions with lambda 1: chi^2_{0.95, 2} = 5.99. Start 2 is the best (cost 100),
  // start 1 is 2.5 above (QLR 5: in the set), start 3 3.5 above (QLR 7: out), start 4 failed.
  const std::vector<double> white = {1.0, 1.0};
  std::vector<StartOutcome> outcomes = {Outcome(true, 102.5, 4.0, white), Outcome(true, 100.0, 2.0, white),
                                        Outcome(true, 103.5, 9.0, white), Outcome(false, 50.0, 0.0, {})};
  StartsDecision d = DecideStarts(outcomes, std::vector<ParameterStart>(1));
  EXPECT_EQ(d.best, 1);
  EXPECT_DOUBLE_EQ(d.scale, 1.0);
  EXPECT_DOUBLE_EQ(d.dof, 2.0);
  EXPECT_NEAR(d.threshold, 5.991464547107979, 1e-9);
  EXPECT_NEAR(d.records[0].statistic, 5.0, 1e-9);
  EXPECT_TRUE(d.records[0].in_set);
  EXPECT_EQ(d.records[1].statistic, 0.0);
  EXPECT_TRUE(d.records[1].in_set);
  EXPECT_NEAR(d.records[2].statistic, 7.0, 1e-9);
  EXPECT_FALSE(d.records[2].in_set);
  EXPECT_FALSE(d.records[3].in_set);
  EXPECT_TRUE(std::isnan(d.records[3].statistic));
  EXPECT_FALSE(d.records[0].same_as_best);  // 2 away, sigma 0.5
  // Correlated residuals (lambda 10): the same costs are all within the set.
  for (StartOutcome& o : outcomes) o.variance_inflation = {10.0, 10.0};
  d = DecideStarts(outcomes, std::vector<ParameterStart>(1));
  EXPECT_DOUBLE_EQ(d.scale, 10.0);
  EXPECT_TRUE(d.records[2].in_set);
}

TEST(MultiStartTest, NoPassingStartHasNoBest) {
  const std::vector<StartOutcome> outcomes = {Outcome(false, 1.0, 1.0, {}), Outcome(false, 2.0, 1.0, {})};
  EXPECT_EQ(DecideStarts(outcomes, std::vector<ParameterStart>(1)).best, -1);
}

TEST(MultiStartTest, WidensTheBestToTheHullOfTheSet) {
  const std::vector<double> white = {1.0, 1.0};
  // The best at 2 [1, 3]; start 1 in the set at 4 [3, 5]; start 3 out of it at 9 [8, 10].
  std::vector<StartOutcome> outcomes = {Outcome(true, 102.5, 4.0, white), Outcome(true, 100.0, 2.0, white),
                                        Outcome(true, 103.5, 9.0, white)};
  StartsDecision d = DecideStarts(outcomes, std::vector<ParameterStart>(1));
  std::vector<ParameterEstimate> best = outcomes[1].parameters;
  std::vector<std::vector<double>> covariance = {{0.25}};
  WidenToStartSet(outcomes, &d, &best, &covariance);
  ASSERT_EQ(d.widened.size(), 1u);
  EXPECT_EQ(best[0].lower95, 1.0);
  EXPECT_EQ(best[0].upper95, 5.0);
  EXPECT_DOUBLE_EQ(d.widening[0], 3.0);  // (5 - 2) / (3 - 2)
  EXPECT_DOUBLE_EQ(best[0].sigma, 1.5);
  EXPECT_DOUBLE_EQ(covariance[0][0], 0.25 * 9.0);
  // A start of the set without an interval adds its value only.
  outcomes[0].parameters[0].lower95 = -INFINITY;
  outcomes[0].parameters[0].upper95 = INFINITY;
  d = DecideStarts(outcomes, std::vector<ParameterStart>(1));
  best = outcomes[1].parameters;
  covariance.clear();
  WidenToStartSet(outcomes, &d, &best, &covariance);
  EXPECT_EQ(best[0].upper95, 4.0);
  EXPECT_EQ(best[0].lower95, 1.0);
}

TEST(MultiStartTest, TheSameMinimumWidensNothing) {
  const std::vector<double> white = {1.0};
  std::vector<StartOutcome> outcomes = {Outcome(true, 100.0, 2.0, white),
                                        Outcome(true, 100.0 + 1e-9, 2.0 + 1e-6, white)};
  StartsDecision d = DecideStarts(outcomes, std::vector<ParameterStart>(1));
  EXPECT_EQ(d.best, 0);
  EXPECT_TRUE(d.records[1].same_as_best);
  std::vector<ParameterEstimate> best = outcomes[0].parameters;
  std::vector<std::vector<double>> covariance;
  WidenToStartSet(outcomes, &d, &best, &covariance);
  // Its interval [1 + 1e-6, 3 + 1e-6] is the best's, moved by the solver's tolerance.
  EXPECT_TRUE(d.widened.empty());
  EXPECT_EQ(best[0].upper95, 3.0);
}

}  // namespace
}  // namespace ninatune::identification
