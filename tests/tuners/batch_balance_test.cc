// Longest-first scheduling of a batch (tuners/batch_evaluator.h): the cost model's order and
// the longest-processing-time split between workers (what the MPI executor deals to its
// ranks). Where a job runs never changes its outcome; the determinism of the results at any
// thread or rank count is tested in tune_test.cc and the MPI tests.
#include <gtest/gtest.h>

#include <vector>

#include "tuners/batch_evaluator.h"

namespace ninatune::tuners {
namespace {

struct Batch {
  std::vector<TuningScenario> scenarios = std::vector<TuningScenario>(6);
  std::vector<EvaluationJob> jobs;
  Batch() {
    for (const TuningScenario& s : scenarios) jobs.push_back({nullptr, &s});
  }
  // Outcomes that took `seconds[i]` for job i.
  std::vector<ScenarioOutcome> Took(const std::vector<double>& seconds) const {
    std::vector<ScenarioOutcome> outcomes(seconds.size());
    for (std::size_t i = 0; i < seconds.size(); ++i) outcomes[i].wall_seconds = seconds[i];
    return outcomes;
  }
};

TEST(JobCostModelTest, WithoutHistoryKeepsTheJobOrderAndDealsRoundRobin) {
  const Batch b;
  const JobCostModel model;
  EXPECT_EQ(model.LongestFirst(b.jobs), (std::vector<long>{0, 1, 2, 3, 4, 5}));
  const auto assigned = AssignLongestFirst(model, b.jobs, 2);
  EXPECT_EQ(assigned[0], (std::vector<long>{0, 2, 4}));
  EXPECT_EQ(assigned[1], (std::vector<long>{1, 3, 5}));
}

TEST(JobCostModelTest, OrdersByTheLastWallTimesAndBalancesTheSplit) {
  const Batch b;
  JobCostModel model;
  // One expensive scenario (5 s) and five cheap ones (1 s): i mod 2 would give rank 0
  // 7 s and rank 1 3 s; longest first gives 5 s each.
  model.Record(b.jobs, b.Took({1, 1, 5, 1, 1, 1}));
  EXPECT_EQ(model.LongestFirst(b.jobs), (std::vector<long>{2, 0, 1, 3, 4, 5}));
  const auto assigned = AssignLongestFirst(model, b.jobs, 2);
  EXPECT_EQ(assigned[0], (std::vector<long>{2}));
  EXPECT_EQ(assigned[1], (std::vector<long>{0, 1, 3, 4, 5}));
  // Every job is assigned exactly once, also with more workers than jobs.
  const auto many = AssignLongestFirst(model, b.jobs, 8);
  std::vector<int> seen(b.jobs.size(), 0);
  for (const auto& list : many) {
    for (long i : list) ++seen[static_cast<std::size_t>(i)];
  }
  EXPECT_EQ(seen, std::vector<int>(b.jobs.size(), 1));
}

TEST(JobCostModelTest, CancelledJobsTeachNothingAndUnknownScenariosCountAsTheLongest) {
  Batch b;
  JobCostModel model;
  std::vector<ScenarioOutcome> outcomes = b.Took({1, 2, 3, 4, 9, 6});
  outcomes[4].cancelled = true;  // not run: its 9 s is no measurement
  model.Record(b.jobs, outcomes);
  const std::vector<double> estimates = model.Estimates(b.jobs);
  EXPECT_EQ(estimates, (std::vector<double>{1, 2, 3, 4, 6, 6}));
  EXPECT_EQ(model.LongestFirst(b.jobs), (std::vector<long>{4, 5, 3, 2, 1, 0}));
}

}  // namespace
}  // namespace ninatune::tuners
