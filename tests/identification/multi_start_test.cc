// Several starts of the output error (identification/multi_start.h): the draws, the cost at
// given noise levels, Satterthwaite's scale and degrees of freedom, the test against the
// best and the widening to the hull of the set.
#include "identification/multi_start.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <stdexcept>
#include <string>
#include <utility>

#include "identification/chi_square.h"
#include "identification/identify.h"
#include "tests/io/io_test_util.h"

namespace ninatune::identification {
namespace {

std::vector<ParameterStart> RigStart() {
  std::vector<ParameterStart> start(ParameterNames(ModelKind::kRig).size());
  for (std::size_t j = 0; j < start.size(); ++j) start[j].value = 1.0 + static_cast<double>(j);
  return start;
}

TEST(MultiStartTest, StartZeroIsTheBaseAndTheOthersStayWithinTheFactor) {
  const std::vector<ParameterInfo>& table = ParameterTable(ModelKind::kRig, GravitySign::kNonNegative);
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

// Under gravity_sign: any, g_load (of either sign) is drawn linearly within (factor - 1)
// |start| of its start, so both signs for factor 10; the offsets stay; the default's draws of
// the other parameters are unchanged where g_load's draw comes after them in the stream.
TEST(MultiStartTest, ASignedGravityIsDrawnOfEitherSign) {
  const std::vector<ParameterInfo>& table = ParameterTable(ModelKind::kRig, GravitySign::kAny);
  ASSERT_EQ(table[2].name, "g_load");
  EXPECT_TRUE(table[2].drawn_signed);
  for (const ParameterInfo& row : table) EXPECT_EQ(row.drawn_signed, row.name == "g_load") << row.name;
  std::vector<ParameterStart> base = RigStart();
  base[2].value = 781.0;
  const StartsSpec spec{40, 10.0, 1};
  const auto starts = DrawStarts(base, table, spec);
  int negative = 0;
  for (std::size_t i = 1; i < starts.size(); ++i) {
    const double g = starts[i][2].value;
    EXPECT_GE(g, 781.0 - 9.0 * 781.0);
    EXPECT_LE(g, 781.0 + 9.0 * 781.0);
    negative += g < 0.0;
    for (std::size_t j = 0; j < base.size(); ++j) {
      if (table[j].sign == ParameterSign::kAny && !table[j].drawn_signed) {
        EXPECT_EQ(starts[i][j].value, base[j].value) << table[j].name;
      }
    }
  }
  EXPECT_GT(negative, 5);   // 39 x 0.4 = 15.6 expected
  EXPECT_LT(negative, 30);
  // J_load and b_load, drawn before g_load in each start's stream, are the default's draws in
  // start 1.
  const auto by_default = DrawStarts(base, ParameterTable(ModelKind::kRig, GravitySign::kNonNegative), spec);
  EXPECT_EQ(starts[1][0].value, by_default[1][0].value);
  EXPECT_EQ(starts[1][1].value, by_default[1][1].value);
}

TEST(MultiStartTest, CostAtNoiseLevelsCountsTheJoins) {
  StartOutcome s;
  s.residual_rms_channel = {0.0, 0.0};
  s.residual_count_channel = {0.0, 0.0};
  s.parameters.resize(1);
  // State 0's joins at channel 1's level x 0.1, state 1's at channel 0's x 10.
  s.join_defect_squares = {4.0, 9.0};
  s.join_sigma_channel = {1, 0};
  s.join_sigma_factor = {0.1, 10.0};
  EXPECT_DOUBLE_EQ(CostAtNoiseLevels(s, {3.0, 2.0}, std::vector<ParameterStart>(1)),
                   0.5 * (4.0 / (0.2 * 0.2) + 9.0 / (30.0 * 30.0)));
}

// The first `rows` lines of the example's estimation log (1 kHz), identified with one start.
IdentifyResult IdentifyExampleHead(const io::testing::ScratchDir& dir, int rows) {
  std::ifstream in(std::string(NINATUNE_SOURCE_DIR) + "/configs/examples/rig_2kg_estimation.csv");
  std::string line, text;
  for (int n = 0; n < rows && std::getline(in, line); ++n) text += line + "\n";
  IdentifyOptions options;
  options.logs = {dir.Write("head.csv", text)};
  return Identify(options);
}

// The cost the starts are ranked and tested on is the solver's: outputs, joins and priors at
// the final solution equal Ceres's final cost at the weights of the last solve (the data's
// levels when the re-solve was skipped, the re-estimated ones after a re-solve).
TEST(MultiStartTest, CostAtNoiseLevelsIsTheSolversFinalCost) {
  const io::testing::ScratchDir dir;
  for (const auto& [rows, resolved] : std::vector<std::pair<int, bool>>{{8000, false}, {2000, true}}) {
    const IdentifyResult r = IdentifyExampleHead(dir, rows);
    ASSERT_TRUE(r.faults.empty()) << FormatFaults(r.faults);
    const OutputErrorResult& fit = r.output_error;
    ASSERT_EQ(fit.solves.size(), resolved ? 3u : 2u) << rows;
    const StartOutcome o = OutcomeOf(r.faults, r.parameters, fit);
    // A re-solve's weights are channel_sigma, the levels re-estimated before it (once: no
    // robust loss).
    const std::vector<double>& levels = resolved ? fit.channel_sigma : fit.data_noise_sigma;
    const double cost = CostAtNoiseLevels(o, levels, std::vector<ParameterStart>(r.parameters.size()));
    EXPECT_NEAR(cost, fit.final_cost, 1e-9 * fit.final_cost) << rows;
    double joins = 0.0;
    for (const double d : fit.join_defect_squares) joins += d;
    EXPECT_GT(joins, 0.0) << rows;
  }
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

// One parameter, not log-scaled (its widening factor in p).
const std::vector<ParameterInfo> kLinear = {{"k_s", ParameterSign::kAny, 0.0, false}};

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

// The priors are part of the cost the starts are ranked and tested on.
TEST(MultiStartTest, ThePriorsEnterTheTest) {
  const std::vector<double> white = {1.0, 1.0};
  // Equal data costs; start 1's k_s sits 3 prior sigmas from the mean, start 0's on it.
  const std::vector<StartOutcome> outcomes = {Outcome(true, 100.0, 2.0, white), Outcome(true, 100.0, 5.0, white)};
  std::vector<ParameterStart> start(1);
  PriorSpec prior;
  prior.mean = 2.0;
  prior.sigma = 1.0;
  start[0].prior = prior;
  const StartsDecision d = DecideStarts(outcomes, start);
  EXPECT_EQ(d.best, 0);
  EXPECT_NEAR(d.records[1].statistic, 9.0, 1e-9);  // 2 x 9 / 2
  EXPECT_FALSE(d.records[1].in_set);               // > 5.99
}

// The best is chosen at the data's noise levels, then again at its own final weights until it
// stays: the test's cost is the one it is the lowest at. Three starts, a chain of two re-picks.
TEST(MultiStartTest, TheBestIsTheLowestAtItsOwnWeights) {
  const std::vector<double> white = {1.0};
  // Two channels, two residuals each: the cost at sigma is a / sigma_0^2 + b / sigma_1^2.
  auto two = [&](double a, double b, std::vector<double> sigma, double value) {
    StartOutcome o = Outcome(true, 0.0, value, white);
    o.residual_rms_channel = {std::sqrt(a), std::sqrt(b)};
    o.residual_count_channel = {2.0, 2.0};
    o.data_noise_sigma = {1.0, 1.0};
    o.channel_sigma = std::move(sigma);
    return o;
  };
  // At the data's levels (1, 1): 250, 260, 1040 (start 0). At start 0's (10, 1): 200.5, 62,
  // 1000.4 (start 1). At start 1's (1, 10): 52, 200.6, 50 (start 2), which stays at its own.
  const std::vector<StartOutcome> outcomes = {two(50.0, 200.0, {10.0, 1.0}, 0.0),
                                              two(200.0, 60.0, {1.0, 10.0}, 5.0),
                                              two(40.0, 1000.0, {1.0, 10.0}, 10.0)};
  const StartsDecision d = DecideStarts(outcomes, std::vector<ParameterStart>(1));
  EXPECT_LT(d.records[0].objective, d.records[1].objective);
  EXPECT_EQ(d.best, 2);
  EXPECT_EQ(d.records[2].statistic, 0.0);
  EXPECT_NEAR(d.records[0].statistic, 2.0 * (52.0 - 50.0), 1e-9);
  EXPECT_NEAR(d.records[1].statistic, 2.0 * (200.6 - 50.0), 1e-9);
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
  WidenToStartSet(outcomes, kLinear, &d, &best, &covariance);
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
  WidenToStartSet(outcomes, kLinear, &d, &best, &covariance);
  EXPECT_EQ(best[0].upper95, 4.0);
  EXPECT_EQ(best[0].lower95, 1.0);
}

// A log-scaled parameter's interval is exp(z +- 1.96 sigma_z): its sigma is scaled by the
// widening in log p, not in p.
TEST(MultiStartTest, ALogScaledIntervalIsWidenedInLogUnits) {
  const std::vector<double> white = {1.0, 1.0};
  std::vector<StartOutcome> outcomes = {Outcome(true, 100.0, 100.0, white), Outcome(true, 101.0, 1000.0, white)};
  for (StartOutcome& o : outcomes) {  // [v / 2, 2 v]
    o.parameters[0].lower95 = o.parameters[0].value / 2.0;
    o.parameters[0].upper95 = o.parameters[0].value * 2.0;
  }
  StartsDecision d = DecideStarts(outcomes, std::vector<ParameterStart>(1));
  ASSERT_TRUE(d.records[1].in_set);
  std::vector<ParameterEstimate> best = outcomes[0].parameters;
  std::vector<std::vector<double>> covariance;
  const std::vector<ParameterInfo> log_scaled = {{"k_s", ParameterSign::kPositive, 1e-9, true}};
  WidenToStartSet(outcomes, log_scaled, &d, &best, &covariance);
  EXPECT_EQ(best[0].lower95, 50.0);
  EXPECT_EQ(best[0].upper95, 2000.0);
  // log(2000 / 100) / log(200 / 100); in p it would have been (2000 - 100) / (200 - 100) = 19.
  EXPECT_NEAR(d.widening[0], std::log(20.0) / std::log(2.0), 1e-12);
  EXPECT_NEAR(best[0].sigma, 0.5 * std::log(20.0) / std::log(2.0), 1e-12);
}

// A side of zero width: the factor is the wider side's, after over before (no inf or NaN in
// the covariance).
TEST(MultiStartTest, AZeroHalfWidthSideIsMeasuredByTheWiderSide) {
  const std::vector<double> white = {1.0, 1.0};
  std::vector<StartOutcome> outcomes = {Outcome(true, 100.0, 2.0, white), Outcome(true, 101.0, 4.0, white)};
  outcomes[0].parameters[0].upper95 = 2.0;  // [1, 2]: no room above the value
  StartsDecision d = DecideStarts(outcomes, std::vector<ParameterStart>(1));
  std::vector<ParameterEstimate> best = outcomes[0].parameters;
  std::vector<std::vector<double>> covariance = {{0.25}};
  WidenToStartSet(outcomes, kLinear, &d, &best, &covariance);
  EXPECT_EQ(best[0].upper95, 5.0);
  EXPECT_DOUBLE_EQ(d.widening[0], 3.0);  // the wider side: (5 - 2) / (2 - 1)
  EXPECT_TRUE(std::isfinite(covariance[0][0]));
}

// Two parameters of sigmas 0.5 and 5 correlated at 0.999: a start 0.3 sigma away along the
// long axis is the best's minimum (the solver's tolerance), one 0.3 sigma across it another
// minimum. With the correlation 1 (a direction the data do not see) the move across it does
// not count.
TEST(MultiStartTest, TheSameMinimumIsJudgedInTheCovariancesMetric) {
  const std::vector<double> white = {1.0, 1.0};
  auto pair = [&](double a, double b, double correlation) {
    StartOutcome o = Outcome(true, 100.0, a, white);
    ParameterEstimate second = o.parameters[0];
    second.name = "J_load";
    second.value = b;
    second.sigma = 5.0;
    o.parameters.push_back(second);
    o.covariance = {{0.25, 2.5 * correlation}, {2.5 * correlation, 25.0}};
    return o;
  };
  const StartOutcome best = pair(2.0, 20.0, 0.999);
  const std::vector<StartOutcome> along = {best, pair(2.15, 21.5, 0.999)};
  const std::vector<StartOutcome> across = {best, pair(2.15, 18.5, 0.999)};
  EXPECT_TRUE(DecideStarts(along, std::vector<ParameterStart>(1)).records[1].same_as_best);
  EXPECT_FALSE(DecideStarts(across, std::vector<ParameterStart>(1)).records[1].same_as_best);
  const std::vector<StartOutcome> unseen = {pair(2.0, 20.0, 1.0), pair(2.15, 18.5, 1.0)};
  EXPECT_TRUE(DecideStarts(unseen, std::vector<ParameterStart>(1)).records[1].same_as_best);
  // Further along the long axis than one sigma: another minimum.
  const std::vector<StartOutcome> far = {best, pair(3.0, 30.0, 0.999)};
  EXPECT_FALSE(DecideStarts(far, std::vector<ParameterStart>(1)).records[1].same_as_best);
}

// Every start runs, at any thread count, and the first exception (by start) is rethrown.
TEST(MultiStartTest, ForEachStartRunsEveryStartAndRethrowsTheFirstError) {
  for (const int threads : {1, 3}) {
    std::vector<int> ran(5, 0);
    try {
      ForEachStart(ran.size(), threads, [&](std::size_t i) {
        ran[i] = 1;
        if (i == 1 || i == 3) throw std::runtime_error("start " + std::to_string(i));
        return "plant";
      });
      ADD_FAILURE() << "no exception";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "start 1");
    }
    EXPECT_EQ(ran, std::vector<int>(5, 1)) << threads;
  }
}

TEST(MultiStartTest, TheSameMinimumWidensNothing) {
  const std::vector<double> white = {1.0};
  std::vector<StartOutcome> outcomes = {Outcome(true, 100.0, 2.0, white),
                                        Outcome(true, 100.0 + 1e-9, 2.0 + 1e-6, white)};
  StartsDecision d = DecideStarts(outcomes, std::vector<ParameterStart>(1));
  EXPECT_EQ(d.best, 0);
  // Reached first by start 0 but a little lower from start 1: start 0's, the plant of one start.
  std::swap(outcomes[0].residual_rms_channel, outcomes[1].residual_rms_channel);
  EXPECT_EQ(DecideStarts(outcomes, std::vector<ParameterStart>(1)).best, 0);
  // Another minimum a little lower stays the best.
  outcomes[1].parameters[0].value = 3.0;
  EXPECT_EQ(DecideStarts(outcomes, std::vector<ParameterStart>(1)).best, 1);
  std::swap(outcomes[0].residual_rms_channel, outcomes[1].residual_rms_channel);
  outcomes[1].parameters[0].value = 2.0 + 1e-6;
  EXPECT_TRUE(d.records[1].same_as_best);
  std::vector<ParameterEstimate> best = outcomes[0].parameters;
  std::vector<std::vector<double>> covariance;
  WidenToStartSet(outcomes, kLinear, &d, &best, &covariance);
  // Its interval [1 + 1e-6, 3 + 1e-6] is the best's, moved by the solver's tolerance.
  EXPECT_TRUE(d.widened.empty());
  EXPECT_EQ(best[0].upper95, 3.0);
}

}  // namespace
}  // namespace ninatune::identification
