// Evaluation of a batch of (gains, scenario) pairs: the one seam between the search and the
// hardware it runs on (DESIGN.md section 7). The tuner hands over a whole batch and gets the
// outcomes back in the same order, so an MPI executor can replace the OpenMP one without the
// search noticing.
//
// Threading model (STYLE.md habit 9): the ONE parallel level of ninatune's tuning is here,
// over the jobs of a batch, i.e. over the scenarios of one candidate. The search (NLopt) runs
// on the calling thread only, so NLopt's global random state (ISRES) is touched by one thread.
// Each job simulates with its own CVODE memory (Simulate shares nothing). Outcomes are stored
// by job index and reduced by the caller in job order, so the results are the same bytes for
// any thread count.
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <vector>

#include "tuners/objective.h"

namespace ninatune::tuners {

struct EvaluationJob {
  const controllers::ControllerConfig* controller = nullptr;
  const TuningScenario* scenario = nullptr;
};

// One job per scenario of `scenarios`, in order, all with `controller` (which, like the
// scenarios, must outlive the jobs).
std::vector<EvaluationJob> JobsFor(const std::vector<TuningScenario>& scenarios,
                                   const controllers::ControllerConfig& controller);

class BatchEvaluator {
 public:
  virtual ~BatchEvaluator() = default;
  // One outcome per job, in job order, each run and scored under `settings` (the scenarios
  // come with the jobs). Never throws for a failed simulation (that is an
  // outcome); an exception (bad input, out of memory) is rethrown on the calling thread.
  // `on_job_done(jobs finished so far)` is called now and then from the calling thread while
  // the batch runs (for progress lines; it must not influence results).
  // `cancel` (may be null; set from a signal handler): once it reads true, jobs not yet
  // started are not run and come back with `cancelled` set; running jobs finish.
  virtual std::vector<ScenarioOutcome> Evaluate(
      const EvaluationSettings& settings, const std::vector<EvaluationJob>& jobs,
      const std::function<void(long)>& on_job_done = {},
      const std::atomic<bool>* cancel = nullptr) = 0;
  // Every process of the run gets the value of the output process (rank 0): the way a
  // decision that depends on local state (wall time, a signal) stays the same everywhere.
  // Without MPI: `value`.
  virtual bool Agree(bool value) { return value; }
  // OpenMP threads per process, and processes (MPI ranks; 1 without MPI).
  virtual int threads() const = 0;
  virtual int processes() const { return 1; }
};

// OpenMP over the jobs (dynamic schedule, one job at a time). `threads` <= 0: OpenMP's
// default. Thread safety: one Evaluate at a time per object.
std::unique_ptr<BatchEvaluator> MakeOpenMpEvaluator(int threads);

}  // namespace ninatune::tuners
