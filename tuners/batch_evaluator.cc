#include "tuners/batch_evaluator.h"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <exception>
#include <numeric>

namespace ninatune::tuners {

std::vector<double> JobCostModel::Estimates(const std::vector<EvaluationJob>& jobs) const {
  double largest = 0.0;
  for (const auto& [scenario, seconds] : seconds_) largest = std::max(largest, seconds);
  // Without any estimate all jobs weigh the same (the assignment deals them round robin).
  std::vector<double> estimates(jobs.size(), largest > 0.0 ? largest : 1.0);
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    if (const auto it = seconds_.find(jobs[i].scenario); it != seconds_.end()) estimates[i] = it->second;
  }
  return estimates;
}

std::vector<long> JobCostModel::LongestFirst(const std::vector<EvaluationJob>& jobs) const {
  const std::vector<double> estimates = Estimates(jobs);
  std::vector<long> order(jobs.size());
  std::iota(order.begin(), order.end(), 0L);
  std::stable_sort(order.begin(), order.end(),
                   [&](long a, long b) { return estimates[a] > estimates[b]; });
  return order;
}

void JobCostModel::Record(const std::vector<EvaluationJob>& jobs,
                          const std::vector<ScenarioOutcome>& outcomes) {
  for (std::size_t i = 0; i < jobs.size() && i < outcomes.size(); ++i) {
    if (!outcomes[i].cancelled) seconds_[jobs[i].scenario] = std::max(outcomes[i].wall_seconds, 1e-9);
  }
}

std::vector<std::vector<long>> AssignLongestFirst(const JobCostModel& model,
                                                  const std::vector<EvaluationJob>& jobs,
                                                  int workers) {
  const std::vector<double> estimates = model.Estimates(jobs);
  std::vector<std::vector<long>> assigned(static_cast<std::size_t>(std::max(1, workers)));
  std::vector<double> load(assigned.size(), 0.0);
  for (long i : model.LongestFirst(jobs)) {
    const std::size_t w = static_cast<std::size_t>(
        std::min_element(load.begin(), load.end()) - load.begin());
    assigned[w].push_back(i);
    load[w] += estimates[i];
  }
  return assigned;
}

namespace {

class OpenMpEvaluator final : public BatchEvaluator {
 public:
  explicit OpenMpEvaluator(int threads) : threads_(threads > 0 ? threads : omp_get_max_threads()) {}

  std::vector<ScenarioOutcome> Evaluate(const TuningProblem& problem,
                                        const std::vector<EvaluationJob>& jobs,
                                        const std::function<void(long)>& on_job_done,
                                        const std::atomic<bool>* cancel) override {
    std::atomic<long> done{0};
    std::vector<ScenarioOutcome> outcomes(jobs.size());
    std::vector<std::exception_ptr> errors(jobs.size());
    const long n = static_cast<long>(jobs.size());
    const std::vector<long> order = costs_.LongestFirst(jobs);
#pragma omp parallel for num_threads(threads_) schedule(dynamic, 1)
    for (long k = 0; k < n; ++k) {
      const long i = order[k];
      if (cancel != nullptr && cancel->load(std::memory_order_relaxed)) {
        outcomes[i].cancelled = true;
        continue;
      }
      try {
        outcomes[i] = EvaluateScenario(problem, *jobs[i].controller, *jobs[i].scenario,
                                       problem.simulation);
      } catch (...) {
        errors[i] = std::current_exception();
      }
      const long finished = ++done;
      // Progress only from the calling (master) thread; never affects the outcomes.
      if (on_job_done && omp_get_thread_num() == 0) {
        try {
          on_job_done(finished);
        } catch (...) {
        }
      }
    }
    for (const std::exception_ptr& e : errors) {
      if (e) std::rethrow_exception(e);
    }
    costs_.Record(jobs, outcomes);
    return outcomes;
  }

  int threads() const override { return threads_; }

 private:
  int threads_;
  JobCostModel costs_;
};

}  // namespace

std::unique_ptr<BatchEvaluator> MakeOpenMpEvaluator(int threads) {
  return std::make_unique<OpenMpEvaluator>(threads);
}

}  // namespace ninatune::tuners
