#include "tuners/batch_evaluator.h"

#include <omp.h>

#include <atomic>
#include <exception>

namespace ninatune::tuners {
namespace {

class OpenMpEvaluator final : public BatchEvaluator {
 public:
  explicit OpenMpEvaluator(int threads) : threads_(threads > 0 ? threads : omp_get_max_threads()) {}

  std::vector<ScenarioOutcome> Evaluate(const EvaluationSettings& settings,
                                        const std::vector<EvaluationJob>& jobs,
                                        const std::function<void(long)>& on_job_done,
                                        const std::atomic<bool>* cancel) override {
    std::atomic<long> done{0};
    std::vector<ScenarioOutcome> outcomes(jobs.size());
    std::vector<std::exception_ptr> errors(jobs.size());
    const long n = static_cast<long>(jobs.size());
#pragma omp parallel for num_threads(threads_) schedule(dynamic, 1)
    for (long i = 0; i < n; ++i) {
      if (cancel != nullptr && cancel->load(std::memory_order_relaxed)) {
        outcomes[i].cancelled = true;
        continue;
      }
      try {
        outcomes[i] = EvaluateScenario(settings, *jobs[i].controller, *jobs[i].scenario);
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
    return outcomes;
  }

  int threads() const override { return threads_; }

 private:
  int threads_;
};

}  // namespace

std::vector<EvaluationJob> JobsFor(const std::vector<TuningScenario>& scenarios,
                                   const controllers::ControllerConfig& controller) {
  std::vector<EvaluationJob> jobs;
  jobs.reserve(scenarios.size());
  for (const TuningScenario& s : scenarios) jobs.push_back({&controller, &s});
  return jobs;
}

std::unique_ptr<BatchEvaluator> MakeOpenMpEvaluator(int threads) {
  return std::make_unique<OpenMpEvaluator>(threads);
}

}  // namespace ninatune::tuners
