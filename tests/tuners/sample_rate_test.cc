// The slowest safe sample rate (tuners/sample_rate.h): the bisection brackets the period at
// which verify's own sampled check flips, to the stated resolution, deterministically; a
// loop unsafe at every period tried has none; without a Theorem-2 bound nothing is claimed.
#include "tuners/sample_rate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include "src/core/input_error.h"
#include "tests/file_text.h"
#include "tests/tuners/tuner_test_util.h"
#include "tuners/batch_evaluator.h"
#include "tuners/result_json.h"
#include "tuners/verification.h"

namespace ninatune::tuners {
namespace {

using testing::Source;

TuningProblem RigFromTunedGains() {
  const std::string path = Source("configs/tune/rig.yaml");
  std::string text = ninatune::testing::ReadAll(path);
  const std::size_t at = text.find("start_gains: ");
  text.replace(at, text.find('\n', at) - at, "start_gains: ../gains/rig_tuned.yaml");
  return ParseTuningProblem(text, path);
}

// The Table 2 gains on the tiny two-link problem (continuous, no sample_time of their own),
// verified continuous: the bounds every search of these gains checks against.
struct Table2Verified {
  TuningProblem problem = ParseTuningProblem(
      testing::TinyProblemText(Source("configs/gains/two_link_table2.yaml"), 2), "problem.yaml");
  VerificationSet set = VerificationSetOf(problem);
  std::unique_ptr<BatchEvaluator> evaluator = MakeOpenMpEvaluator(2);
  VerificationReport report = VerifyGains(set, gains(), std::nullopt, *evaluator);

  const controllers::ControllerConfig& gains() const { return problem.decision.start_gains.controller; }
};

TEST(SampleRateTest, BisectionBracketsWhereVerifysSampledCheckFlips) {
  const TuningProblem problem = RigFromTunedGains();
  const controllers::ControllerConfig& gains = problem.decision.start_gains.controller;
  const VerificationSet set = VerificationSetOf(problem);
  auto evaluator = MakeOpenMpEvaluator(2);
  const VerificationReport report = VerifyGains(set, gains, std::nullopt, *evaluator);
  ASSERT_TRUE(report.holds);
  const SampleRateResult r =
      FindMaxSafeSampleTime(set.scenarios, set.settings, gains, UltimateXiBounds(report),
                            *evaluator);
  ASSERT_TRUE(r.known) << r.note;
  ASSERT_TRUE(std::isfinite(r.max_safe_sample_time));
  ASSERT_TRUE(std::isfinite(r.first_unsafe_sample_time));
  EXPECT_LT(r.max_safe_sample_time, r.first_unsafe_sample_time);
  EXPECT_LE(r.first_unsafe_sample_time / r.max_safe_sample_time, 1.0 + r.relative_resolution);
  EXPECT_EQ(r.relative_resolution, 0.05);
  // The gains run at 1 ms: verify's sampled check holds there, so the answer is at least it.
  EXPECT_GE(r.max_safe_sample_time, 1e-3);
  EXPECT_EQ(r.own_margin, r.max_safe_sample_time / 1e-3);
  EXPECT_EQ(r.simulations, static_cast<long>(r.trials.size() * problem.set.scenarios.size()));
  // Verify's own sampled check agrees at both ends of the bracket.
  const VerificationReport at_safe =
      VerifyGains(set, gains, r.max_safe_sample_time, *evaluator);
  EXPECT_TRUE(at_safe.holds) << (at_safe.reasons.empty() ? "" : at_safe.reasons.front());
  const VerificationReport at_unsafe =
      VerifyGains(set, gains, r.first_unsafe_sample_time, *evaluator);
  EXPECT_FALSE(at_unsafe.holds);
  // The same trials at one thread.
  auto one = MakeOpenMpEvaluator(1);
  EXPECT_EQ(SampleRateJson(FindMaxSafeSampleTime(set.scenarios, set.settings, gains,
                                                 UltimateXiBounds(report), *one)),
            SampleRateJson(r));
}

TEST(SampleRateTest, UnsafeAtEveryPeriodTriedHasNoSafeRate) {
  // Table 2 diverges within milliseconds when sampled slower than ~0.1 ms (DESIGN.md section
  // 3): with the search floored at 0.1 ms, every trial fails.
  const Table2Verified t2;
  const controllers::ControllerConfig& gains = t2.gains();
  const VerificationSet& set = t2.set;
  const VerificationReport& report = t2.report;
  BatchEvaluator* evaluator = t2.evaluator.get();
  SampleRateOptions options;
  options.shortest = 1e-4;
  const SampleRateResult r =
      FindMaxSafeSampleTime(set.scenarios, set.settings, gains, UltimateXiBounds(report),
                            *evaluator, options);
  EXPECT_TRUE(r.known);
  EXPECT_TRUE(std::isnan(r.max_safe_sample_time));
  EXPECT_EQ(r.first_unsafe_sample_time, 1e-4);
  ASSERT_EQ(r.trials.size(), 3u);  // 1 ms (no own sample_time), 0.25 ms, the floor
  EXPECT_EQ(r.trials[0].sample_time, 1e-3);
  EXPECT_EQ(r.trials[1].sample_time, 2.5e-4);
  for (const SampleRateTrial& t : r.trials) {
    EXPECT_FALSE(t.safe);
    EXPECT_FALSE(t.reason.empty());
  }
  EXPECT_FALSE(r.own_sample_time.has_value());
  EXPECT_TRUE(std::isnan(r.own_margin));
  EXPECT_NE(SampleRateYaml(r).find("max_safe_sample_time: null  # unsafe at every T_c tried"),
            std::string::npos)
      << SampleRateYaml(r);
}

// verify and the verify stage of `run` search through SearchSampleRate: off and auto without
// a known T_c search nothing; auto with a T_c is the AutoSampleRateOptions search of the gains
// deployed at that T_c.
TEST(SampleRateTest, SearchSampleRateIsTheAutoSearchAtTheDeploymentPeriod) {
  const Table2Verified t2;
  const controllers::ControllerConfig& gains = t2.gains();
  const VerificationSet& set = t2.set;
  const VerificationReport& report = t2.report;
  BatchEvaluator* evaluator = t2.evaluator.get();
  ASSERT_FALSE(gains.sample_time.has_value());
  EXPECT_FALSE(SearchSampleRate(set, gains, 1e-3, report, SampleRateSearch::kOff, *evaluator));
  EXPECT_FALSE(
      SearchSampleRate(set, gains, std::nullopt, report, SampleRateSearch::kAuto, *evaluator));
  // The auto search's floor: kAutoSearchDepth (16) times faster than the deployment rate,
  // never below the default 1 us.
  EXPECT_EQ(kAutoSearchDepth, 16.0);
  EXPECT_EQ(AutoSampleRateOptions(1e-3).shortest, 6.25e-5);
  EXPECT_EQ(AutoSampleRateOptions(1e-5).shortest, SampleRateOptions().shortest);
  EXPECT_EQ(AutoSampleRateOptions(1e-3).relative_resolution, SampleRateOptions().relative_resolution);
  const std::optional<SampleRateResult> searched =
      SearchSampleRate(set, gains, 1e-3, report, SampleRateSearch::kAuto, *evaluator);
  ASSERT_TRUE(searched.has_value());
  EXPECT_EQ(searched->own_sample_time, 1e-3);
  // Started at the deployment period, and no trial faster than the floor.
  ASSERT_FALSE(searched->trials.empty());
  EXPECT_EQ(searched->trials.front().sample_time, 1e-3);
  for (const SampleRateTrial& t : searched->trials) EXPECT_GE(t.sample_time, 6.25e-5);
  controllers::ControllerConfig deployed = gains;
  deployed.sample_time = 1e-3;
  EXPECT_EQ(SampleRateJson(*searched),
            SampleRateJson(FindMaxSafeSampleTime(set.scenarios, set.settings, deployed,
                                                 UltimateXiBounds(report), *evaluator,
                                                 AutoSampleRateOptions(1e-3))));
}

// A run stopped by its wall-clock budget says nothing about the loop: the search ends at that
// trial, undetermined, and claims no rate (not "unsafe at every period").
TEST(SampleRateTest, AWallClockBudgetStopLeavesTheRateUnknown) {
  const Table2Verified t2;
  const controllers::ControllerConfig& gains = t2.gains();
  const VerificationSet& set = t2.set;
  const VerificationReport& report = t2.report;
  BatchEvaluator* evaluator = t2.evaluator.get();
  EvaluationSettings starved = set.settings;
  starved.simulation.wall_clock_budget = 1e-9;  // s: every run exceeds it at once
  const SampleRateResult r = FindMaxSafeSampleTime(set.scenarios, starved, gains,
                                                   UltimateXiBounds(report), *evaluator);
  EXPECT_FALSE(r.known);
  ASSERT_EQ(r.trials.size(), 1u);
  EXPECT_EQ(r.trials[0].sample_time, 1e-3);
  EXPECT_FALSE(r.trials[0].safe);
  EXPECT_NE(r.trials[0].reason.find("budget_exceeded"), std::string::npos) << r.trials[0].reason;
  EXPECT_NE(r.note.find("too slow to tell"), std::string::npos) << r.note;
  EXPECT_TRUE(std::isnan(r.max_safe_sample_time));
  EXPECT_TRUE(std::isnan(r.first_unsafe_sample_time));
  EXPECT_EQ(SampleRateYaml(r).rfind("max_safe_sample_time: null  # unknown: ", 0), 0u)
      << SampleRateYaml(r);
}

TEST(SampleRateTest, NoTheorem2BoundClaimsNothing) {
  const TuningProblem problem = ParseTuningProblem(
      testing::TinyProblemText(Source("configs/gains/two_link_table2.yaml"), 2), "problem.yaml");
  auto evaluator = MakeOpenMpEvaluator(1);
  const std::vector<double> none(4, std::numeric_limits<double>::infinity());
  const SampleRateResult r =
      FindMaxSafeSampleTime(problem.set.scenarios, EvaluationSettingsOf(problem),
                            problem.decision.start_gains.controller, none, *evaluator);
  EXPECT_FALSE(r.known);
  EXPECT_TRUE(r.trials.empty());
  EXPECT_NE(r.note.find("no Theorem-2 bound on load_1"), std::string::npos) << r.note;
  EXPECT_EQ(SampleRateYaml(r).rfind("max_safe_sample_time: null  # unknown: ", 0), 0u);
  SampleRateOptions bad;
  bad.relative_resolution = 0.0;
  EXPECT_THROW(FindMaxSafeSampleTime(problem.set.scenarios, EvaluationSettingsOf(problem),
                                     problem.decision.start_gains.controller, none, *evaluator, bad),
               core::InputError);
}

}  // namespace
}  // namespace ninatune::tuners
