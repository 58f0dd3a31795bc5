// Stopping the tuner through TuneOptions::stop (what SIGINT / SIGTERM set): finished
// evaluations stay in the history in order, nothing after the stop is evaluated, and a resume
// ends with the same bytes as a run that was never stopped. Also the typed numerical outcomes
// (simulation failures by kind, NLopt stops by kind) in the provenance.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <fstream>
#include <sstream>

#include "src/io/gains_file.h"
#include "tests/tuners/tuner_test_util.h"
#include "tuners/batch_evaluator.h"
#include "tuners/tuner.h"
#include "tuners/tuning_problem.h"
#include "tests/file_text.h"

namespace ninatune::tuners {
namespace {

using testing::Source;
using testing::TempDir;
using testing::TinyProblemText;

using ninatune::testing::ReadAll;
using ninatune::testing::WithoutWallTimes;

long Lines(const std::string& text) { return std::count(text.begin(), text.end(), '\n'); }

using testing::GainsText;

// Runs the first `budget` jobs it is given (over all batches), then raises the stop flag the
// way a signal would, in the middle of a batch, and passes it on.
class StopAfterJobs final : public BatchEvaluator {
 public:
  StopAfterJobs(long budget, std::atomic<bool>* stop)
      : inner_(MakeOpenMpEvaluator(2)), budget_(budget), stop_(stop) {}

  std::vector<ScenarioOutcome> Evaluate(const EvaluationSettings& settings,
                                        const std::vector<EvaluationJob>& jobs,
                                        const std::function<void(long)>& on_job_done,
                                        const std::atomic<bool>* cancel) override {
    EXPECT_EQ(cancel, stop_);
    const long allowed = std::clamp(budget_ - started_, 0L, static_cast<long>(jobs.size()));
    std::vector<EvaluationJob> head(jobs.begin(), jobs.begin() + allowed);
    std::vector<ScenarioOutcome> out = inner_->Evaluate(settings, head, on_job_done, nullptr);
    started_ += allowed;
    if (allowed < static_cast<long>(jobs.size())) {
      stop_->store(true);
      // The rest of the batch was never started: the real evaluator marks it so.
      std::vector<ScenarioOutcome> rest = inner_->Evaluate(
          settings, std::vector<EvaluationJob>(jobs.begin() + allowed, jobs.end()), {}, cancel);
      for (const ScenarioOutcome& o : rest) EXPECT_TRUE(o.cancelled);
      out.insert(out.end(), rest.begin(), rest.end());
    }
    return out;
  }
  int threads() const override { return 2; }

 private:
  std::unique_ptr<BatchEvaluator> inner_;
  long budget_;
  long started_ = 0;
  std::atomic<bool>* stop_;
};

TEST(TuneInterruptTest, StopInsideABatchKeepsTheFinishedPrefixAndResumesToTheSameBytes) {
  const auto dir = TempDir("interrupt");
  const TuningProblem p = ParseTuningProblem(
      TinyProblemText(Source("configs/gains/two_link_table2.yaml"), 12), "problem.yaml");
  ASSERT_EQ(p.set.scenarios.size(), 2u);
  auto evaluator = MakeOpenMpEvaluator(2);
  TuneOptions full;
  full.history_path = (dir / "full.jsonl").string();
  const TuneResult uninterrupted = Tune(p, full, *evaluator);
  ASSERT_EQ(uninterrupted.status, TuneStatus::kSuccess) << uninterrupted.message;

  // 2 jobs for the start point, then the 3-point LHS batch (6 jobs) is stopped after 3 of
  // its jobs: the first LHS point is complete, the second is half done.
  std::atomic<bool> stop{false};
  StopAfterJobs stopping(5, &stop);
  TuneOptions part;
  part.history_path = (dir / "part.jsonl").string();
  part.stop = &stop;
  const TuneResult stopped = Tune(p, part, stopping);
  EXPECT_EQ(stopped.status, TuneStatus::kInterrupted);
  EXPECT_EQ(stopped.stop_reason, StopReason::kInterrupted);
  EXPECT_EQ(stopped.evaluations, 2);  // start + the complete LHS point
  const std::string head = WithoutWallTimes(ReadAll(part.history_path));
  EXPECT_EQ(Lines(head), 1 + 2);
  // The history of the stopped run is the uninterrupted history's prefix, byte for byte.
  const std::string all = WithoutWallTimes(ReadAll(full.history_path));
  EXPECT_EQ(all.substr(0, head.size()), head);

  TuneOptions resume;
  resume.history_path = part.history_path;
  resume.resume = true;
  const TuneResult resumed = Tune(p, resume, *evaluator);
  EXPECT_EQ(resumed.replayed, 2);
  EXPECT_EQ(resumed.status, TuneStatus::kSuccess);
  EXPECT_EQ(GainsText(p, resumed), GainsText(p, uninterrupted));
  EXPECT_EQ(WithoutWallTimes(ReadAll(part.history_path)), all);
}

TEST(TuneInterruptTest, StopBeforeTheFirstEvaluationEvaluatesNothing) {
  const auto dir = TempDir("interrupt_first");
  const TuningProblem p = ParseTuningProblem(
      TinyProblemText(Source("configs/gains/two_link_table2.yaml"), 12), "problem.yaml");
  std::atomic<bool> stop{true};
  auto evaluator = MakeOpenMpEvaluator(1);
  TuneOptions o;
  o.history_path = (dir / "h.jsonl").string();
  o.stop = &stop;
  const TuneResult r = Tune(p, o, *evaluator);
  EXPECT_EQ(r.status, TuneStatus::kInterrupted);
  EXPECT_EQ(r.evaluations, 0);
  EXPECT_EQ(r.simulations, 0);
  EXPECT_EQ(Lines(ReadAll(o.history_path)), 1);  // the header only
}

TEST(TuneOutcomeCountsTest, ProvenanceCountsFailuresAndOptimizerStopsByKind) {
  const TuningProblem p = ParseTuningProblem(
      TinyProblemText(Source("configs/gains/two_link_table2.yaml"), 40), "problem.yaml");
  auto evaluator = MakeOpenMpEvaluator(2);
  const TuneResult r = Tune(p, TuneOptions{}, *evaluator);
  // Tiny problem: ISRES and one COBYLA start both run, each to its own evaluation limit.
  ASSERT_EQ(r.optimizer_stops.size(), 2u);
  EXPECT_EQ(r.optimizer_stops[0].stage, "isres") << OptimizerStopText(r.optimizer_stops[0]);
  EXPECT_EQ(r.optimizer_stops[1].stage, "cobyla") << OptimizerStopText(r.optimizer_stops[1]);
  const std::map<std::string, int> counts = CountOptimizerStops(r.optimizer_stops);
  int total = 0;
  std::string expected = "optimizer_stops: {";
  for (const auto& [name, n] : counts) {
    expected += (total == 0 ? "" : ", ") + name + ": " + std::to_string(n);
    total += n;
  }
  EXPECT_EQ(total, 2);
  const std::string provenance = ProvenanceYaml(p, r, "test");
  EXPECT_NE(provenance.find(expected + "}\n"), std::string::npos) << provenance;
  EXPECT_NE(provenance.find("simulations: " + std::to_string(r.simulations) + "\n"),
            std::string::npos);
  EXPECT_NE(provenance.find(
                "simulation_failures: {diverged: " + std::to_string(r.failures[1]) +
                ", solver_failed: " + std::to_string(r.failures[2]) +
                ", non_finite: " + std::to_string(r.failures[3]) +
                ", budget_exceeded: " + std::to_string(r.failures[4]) + "}\n"),
            std::string::npos)
      << provenance;
  const std::vector<OptimizerStop> stops = {{"isres", OptimizerOutcome::kMaxevalReached},
                                             {"cobyla", OptimizerOutcome::kRoundoffLimited},
                                             {"cobyla", OptimizerOutcome::kRoundoffLimited}};
  EXPECT_EQ(CountOptimizerStops(stops),
            (std::map<std::string, int>{{"maxeval_reached", 1}, {"roundoff_limited", 2}}));
  // The stage list of the provenance and tune.json, written as before the outcomes were typed.
  EXPECT_EQ(OptimizerStopTexts(stops),
            (std::vector<std::string>{"isres: maxeval_reached", "cobyla: roundoff_limited",
                                      "cobyla: roundoff_limited"}));
}

// The words the provenance, tune.json and the summaries write for the typed stop reasons
// and optimiser outcomes (NLopt's own names for its results).
TEST(TuneOutcomeCountsTest, StopReasonsAndOptimizerOutcomesKeepTheirFileWords) {
  EXPECT_EQ(StopReasonName(StopReason::kStagesDone), "stages_done");
  EXPECT_EQ(StopReasonName(StopReason::kMaxEvals), "max_evals");
  EXPECT_EQ(StopReasonName(StopReason::kWallTime), "wall_time");
  EXPECT_EQ(StopReasonName(StopReason::kInterrupted), "interrupted");
  const std::vector<std::pair<OptimizerOutcome, std::string_view>> outcomes = {
      {OptimizerOutcome::kSuccess, "success"},
      {OptimizerOutcome::kStopvalReached, "stopval_reached"},
      {OptimizerOutcome::kFtolReached, "ftol_reached"},
      {OptimizerOutcome::kXtolReached, "xtol_reached"},
      {OptimizerOutcome::kMaxevalReached, "maxeval_reached"},
      {OptimizerOutcome::kMaxtimeReached, "maxtime_reached"},
      {OptimizerOutcome::kRoundoffLimited, "roundoff_limited"},
      {OptimizerOutcome::kForcedStop, "forced_stop"},
      {OptimizerOutcome::kFailure, "failure"},
      {OptimizerOutcome::kStalled, "stalled"}};
  for (const auto& [outcome, name] : outcomes) EXPECT_EQ(OptimizerOutcomeName(outcome), name);
  EXPECT_EQ(OptimizerStopText({"auglag_bobyqa", OptimizerOutcome::kFailure}),
            "auglag_bobyqa: failure");
}

}  // namespace
}  // namespace ninatune::tuners
