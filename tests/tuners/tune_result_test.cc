// The result of `tune` on the shipped problems (configs/tune/*.yaml) with a small budget:
// it is the best feasible point the search evaluated (lowest recorded cost), the re-check on
// fresh simulations gives that very cost, and it is never worse than the start gains. Two
// starts: the problem's own (the rig's diverges, so any feasible point beats it), and the
// shipped tuned gains (feasible and good, so the search must not hand back anything worse).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "tests/file_text.h"
#include "tests/tuners/tuner_test_util.h"
#include "tuners/batch_evaluator.h"
#include "tuners/tuner.h"
#include "tuners/tuning_history.h"
#include "tuners/tuning_problem.h"

namespace ninatune::tuners {
namespace {

using testing::Source;
using testing::TempDir;

// The shipped problem, optionally starting from another gains file (a path relative to the
// problem file, as the file's own `start_gains`).
TuningProblem Shipped(const std::string& problem, const std::string& start_gains = "") {
  const std::string path = Source(problem);
  std::string text = ninatune::testing::ReadAll(path);
  if (!start_gains.empty()) {
    const std::size_t at = text.find("start_gains: ");
    const std::size_t end = text.find('\n', at);
    text.replace(at, end - at, "start_gains: " + start_gains);
  }
  return ParseTuningProblem(text, path);
}

void ExpectBestOfHistory(const TuningProblem& problem, int max_evals, const std::string& name) {
  const auto dir = TempDir("result_" + name);
  TuneOptions options;
  options.max_evals = max_evals;
  options.history_path = (dir / "h.jsonl").string();
  auto evaluator = MakeOpenMpEvaluator(2);
  const TuneResult r = Tune(problem, options, *evaluator);
  const std::vector<RecordedEvaluation> history =
      ReadHistory(options.history_path, {r.problem_hash, r.seed, Dimension(problem.decision), max_evals});
  ASSERT_EQ(static_cast<int>(history.size()), r.evaluations);
  double best = std::numeric_limits<double>::infinity();
  int best_index = -1;
  for (const RecordedEvaluation& e : history) {
    if (e.feasible && e.cost < best) {
      best = e.cost;
      best_index = e.index;
    }
  }
  ASSERT_GE(best_index, 0) << name << ": no feasible point in " << r.evaluations << " evaluations";
  EXPECT_EQ(r.status, TuneStatus::kSuccess) << r.message;
  EXPECT_EQ(r.best_index, best_index);
  // The re-check on fresh simulations is the recorded cost, bit for bit.
  EXPECT_EQ(r.best_evaluation.cost, best);
  EXPECT_TRUE(r.best_evaluation.feasible);
  // Never worse than the start (evaluated first, so a feasible start bounds the result).
  EXPECT_LE(r.best_evaluation.cost, r.start_evaluation.cost);
  EXPECT_EQ(r.start_evaluation.cost, history.front().cost);
}

// The shipped search with every stage shrunk to a few evaluations, so that each of them
// (Latin hypercube, the global stage, every local start and restart) runs and the result
// must still be the best feasible point of the whole history, never worse than the start
// (the shipped tuned gains) nor than the best point before the local stage.
TuningProblem ShrunkSearch(TuningProblem p, int* max_evals) {
  p.search.lhs_points = 3;
  // CMA-ES evaluates whole generations: two of four points.
  if (p.search.global_algorithm == GlobalAlgorithm::kCmaes) p.search.global_population = 4;
  p.search.global_evals = p.search.global_algorithm == GlobalAlgorithm::kNone ? 0 : 8;
  p.search.local_evals = 5;
  p.search.local_starts = std::min(p.search.local_starts, 2);
  p.search.local_restarts = std::min(p.search.local_restarts, 1);
  *max_evals = 1 + p.search.lhs_points + p.search.global_evals +
               p.search.local_evals * (p.search.local_starts + p.search.local_restarts);
  return p;
}

void ExpectEveryStageRan(const TuningProblem& problem, const std::string& history_path,
                         const TuneResult& r) {
  const std::string h = ninatune::testing::ReadAll(history_path);
  std::vector<std::string> stages = {"\"stage\":\"start\"", "\"stage\":\"lhs\""};
  if (problem.search.global_algorithm != GlobalAlgorithm::kNone) {
    stages.push_back("\"stage\":\"" +
                     std::string(GlobalAlgorithmName(problem.search.global_algorithm)) + "\"");
  }
  for (const std::string& s : stages) EXPECT_NE(h.find(s), std::string::npos) << s;
  // One optimizer stop per NLopt run: the global stage, each local start and restart.
  EXPECT_EQ(static_cast<int>(r.optimizer_stops.size()),
            (problem.search.global_algorithm != GlobalAlgorithm::kNone ? 1 : 0) +
                problem.search.local_starts + problem.search.local_restarts);
}

TEST(TuneResultTest, RigEveryStageOfTheShippedSearchKeepsTheBest) {
  int max_evals = 0;
  // From the shipped tuned gains (feasible), so that the bound is the start itself.
  const TuningProblem p =
      ShrunkSearch(Shipped("configs/tune/rig.yaml", "../gains/rig_tuned.yaml"), &max_evals);
  const auto dir = TempDir("result_rig_stages");
  TuneOptions options;
  options.max_evals = max_evals;
  options.history_path = (dir / "h.jsonl").string();
  auto evaluator = MakeOpenMpEvaluator(2);
  const TuneResult r = Tune(p, options, *evaluator);
  ExpectEveryStageRan(p, options.history_path, r);
  const std::vector<RecordedEvaluation> history =
      ReadHistory(options.history_path, {r.problem_hash, r.seed, Dimension(p.decision), max_evals});
  double best = std::numeric_limits<double>::infinity();
  for (const RecordedEvaluation& e : history) {
    if (e.feasible) best = std::min(best, e.cost);
  }
  ASSERT_TRUE(std::isfinite(best));
  EXPECT_EQ(r.status, TuneStatus::kSuccess) << r.message;
  EXPECT_EQ(r.best_evaluation.cost, best);
  EXPECT_LE(r.best_evaluation.cost, r.start_evaluation.cost);
  // The local stage, started from the best point so far, never ends above it: the best
  // after the local runs is at most the best before them.
  double before_local = std::numeric_limits<double>::infinity();
  const int local_from = 1 + p.search.lhs_points + p.search.global_evals;
  for (const RecordedEvaluation& e : history) {
    if (e.feasible && e.index < local_from) before_local = std::min(before_local, e.cost);
  }
  EXPECT_LE(best, before_local);
}

TEST(TuneResultTest, RigFromItsOwnStartIsTheBestFeasiblePoint) {
  const TuningProblem p = Shipped("configs/tune/rig.yaml");
  ExpectBestOfHistory(p, 8, "rig");
}

TEST(TuneResultTest, RigFromTheTunedGainsIsNoWorseThanThem) {
  const TuningProblem p = Shipped("configs/tune/rig.yaml", "../gains/rig_tuned.yaml");
  ExpectBestOfHistory(p, 6, "rig_tuned");
}

TEST(TuneResultTest, TwoLinkFromTheTunedGainsIsNoWorseThanThem) {
  const TuningProblem p = Shipped("configs/tune/two_link.yaml", "../gains/two_link_tuned.yaml");
  ExpectBestOfHistory(p, 2, "two_link_tuned");  // 6 scenarios of 6 s each: costly
}

}  // namespace
}  // namespace ninatune::tuners
