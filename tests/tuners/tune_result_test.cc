// The result of `tune` on the shipped problems (configs/tune/*.yaml) with a small budget:
// it is the best feasible point the search evaluated (lowest recorded cost), the re-check on
// fresh simulations gives that very cost, and it is never worse than the start gains. Two
// starts: the problem's own (the rig's diverges, so any feasible point beats it), and the
// shipped tuned gains (feasible and good, so the search must not hand back anything worse).
#include <gtest/gtest.h>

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
      ReadHistory(options.history_path, {r.problem_hash, r.seed, Dimension(problem), max_evals});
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
