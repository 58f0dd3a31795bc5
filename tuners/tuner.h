// The tuner (DESIGN.md section 7): a seeded, deterministic multi-stage search over the log10
// decision vector of a TuningProblem, with Theorem 2 as a hard constraint per subsystem.
//
// Stages, in order, all counted against one evaluation budget (search.max_evals):
//   1. the start gains (the "before" of the report);
//   2. search.lhs_points Latin-hypercube points (seeded; evaluated as one batch, so all
//      (point, scenario) pairs run in parallel);
//   3. global, search.global_evals evaluations: CMA-ES (cma_es.h) from the best point so
//      far, one generation per batch, ranked by PenalisedCost, a run that stalls restarted
//      from its best point (search_cmaes.h; history stage "cmaes_restart"); or NLopt ISRES
//      (stochastic ranking handles the inequality constraints); or NLopt CRS2-LM / ESCH on
//      the penalised cost. The stochastic ones are seeded from the seed (nlopt::srand for NLopt's);
//   4. local, from the search.local_starts best distinct points so far (feasible first, then
//      least violation, then cost): COBYLA with the constraints, or BOBYQA / SBPLX /
//      Nelder-Mead under NLopt's AUGLAG (augmented Lagrangian for the constraints), or any of
//      them on the penalised cost (`constraints: penalty`), search.local_evals each, the
//      initial step search.local_step of each log10 range (`step_of: cmaes`: the CMA-ES
//      stage's final standard deviation of each variable, at most that: a trust region of
//      the size the global stage last searched at); then search.local_restarts more runs
//      from the best point so far, the step halved each time.
// The result is the best FEASIBLE point evaluated (lowest cost, earliest on ties), whatever
// NLopt returns. It is then simulated again and Theorem 2 re-checked; a result that fails the
// re-check, or a run without any feasible point, has status kInfeasible, never kSuccess.
//
// Determinism: NLopt runs on the calling thread; parallelism is only inside the
// BatchEvaluator. No decision depends on time, except the optional wall-time budget
// (search.wall_time): it stops the search between evaluations, so when the evaluation budget
// binds first the result is the same bytes at any speed and thread count; a run stopped by
// wall time says so (StopReason::kWallTime) and is not reproducible. (The per-simulation
// wall-clock budget of the problem's `simulation.budget` is a safety net of the same kind; it
// is set far above any simulation's normal run time.)
//
// Checkpoint and resume: every evaluation is appended to the history (tuning_history.h) and
// flushed. With `resume`, the recorded evaluations are replayed in order (the search asks for
// the same x, and the answer comes from the file, bit for bit), then the run continues live,
// so a killed run ends with the same result as an uninterrupted one.
//
// Progress: a line on `progress_stream` at most every `progress_period` seconds (and at the
// end): evaluations, best cost, smallest Theorem-2 relative margin, simulations/s, failures
// by kind, ETA. Printing depends on time; results never do.
//
// Thread safety: run one Tune at a time per process. NLopt's ISRES draws from NLopt's
// process-wide random generator (seeded here with nlopt::srand), so two concurrent tunes
// would interleave draws and lose determinism; everything else is per call.
#pragma once

#include <atomic>
#include <cstdint>
#include <cstdio>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tuners/batch_evaluator.h"
#include "tuners/objective.h"
#include "tuners/tuning_problem.h"

namespace ninatune::tuners {

struct TuneOptions {
  std::optional<std::uint64_t> seed;  // overrides search.seed
  std::optional<int> max_evals;       // overrides search.max_evals
  std::string history_path;           // "" = no history (and no resume)
  bool write_history = true;          // false: read it for resume, never write (MPI ranks > 0)
  bool resume = false;                // replay history_path first
  std::FILE* progress_stream = nullptr;  // nullptr = silent
  double progress_period = 2.0;       // s
  // Set (from a signal handler) to stop: simulations already running finish, every
  // evaluation completed so far is in the history, nothing else is evaluated (the result
  // has status kInterrupted and no re-check). May be null.
  const std::atomic<bool>* stop = nullptr;
};

// kInterrupted: stopped through TuneOptions::stop; best_* are not set, the history is the
// result (resume it).
enum class TuneStatus { kSuccess, kInfeasible, kInterrupted };

// Why the search ended: every stage ran (kStagesDone), the evaluation budget (kMaxEvals) or
// the wall-time budget (kWallTime) was spent, or TuneOptions::stop was set (kInterrupted).
enum class StopReason { kStagesDone, kMaxEvals, kWallTime, kInterrupted };
// "stages_done", "max_evals", "wall_time", "interrupted" (the provenance's stop_reason).
std::string_view StopReasonName(StopReason reason);
// "success", "infeasible", "interrupted": the one spelling of a tune's status in its files.
std::string_view TuneStatusName(TuneStatus status);

// How one optimiser run ended, as NLopt's nlopt::result says. CMA-ES (ours) ends at its
// evaluation limit (kMaxevalReached) or, with restarts, stalled and replaced by a restart
// (kStalled, search_cmaes.h; not an NLopt result). kForcedStop: our budget or an interrupt
// ended it; kFailure: NLopt's generic failure.
enum class OptimizerOutcome {
  kSuccess, kStopvalReached, kFtolReached, kXtolReached, kMaxevalReached, kMaxtimeReached,
  kRoundoffLimited, kForcedStop, kFailure, kStalled
};
// "success", "stopval_reached", ..., "forced_stop", "failure" (NLopt's names, lower case),
// "stalled".
std::string_view OptimizerOutcomeName(OptimizerOutcome outcome);

// One optimiser run: its stage, as the history names it ("isres", "cmaes", "cmaes_restart",
// "cobyla", "cobyla_penalty", "auglag_bobyqa"), and how it ended.
struct OptimizerStop {
  std::string stage;
  OptimizerOutcome outcome = OptimizerOutcome::kFailure;
  bool operator==(const OptimizerStop&) const = default;
};
// "isres: maxeval_reached" (the provenance's stage list).
std::string OptimizerStopText(const OptimizerStop& stop);

struct TuneResult {
  TuneStatus status = TuneStatus::kInfeasible;
  std::string message;
  StopReason stop_reason = StopReason::kMaxEvals;
  std::uint64_t seed = 0;
  std::vector<double> start_x;
  std::vector<double> best_x;
  controllers::ControllerConfig start_controller;
  controllers::ControllerConfig best_controller;
  CandidateEvaluation start_evaluation;  // fresh
  CandidateEvaluation best_evaluation;   // the re-check (fresh simulations)
  int evaluations = 0;                   // including replayed ones
  int replayed = 0;
  int best_index = -1;
  long simulations = 0;
  FailureCounts failures{};
  // How each optimiser run ended, in stage order (isres: maxeval_reached, cobyla:
  // roundoff_limited, cobyla: forced_stop (our budget), auglag_bobyqa: failure). A roundoff
  // or failure stop loses nothing (the recorded points are the result) but is reported, with
  // counts, in the summary and the provenance.
  std::vector<OptimizerStop> optimizer_stops;
  double search_seconds = 0.0;  // the search itself (without the final re-check)
  double wall_seconds = 0.0;
  std::string problem_hash;
};

// The single number the bound-only NLopt stages (CRS2-LM, ESCH, a local stage with
// `constraints: penalty`) minimise: the cost when feasible, else cost + failure_penalty
// (1 + max(0, worst constraint)), so every infeasible point ranks below every feasible one
// and a smaller violation ranks better.
double PenalisedCost(double cost, bool feasible, double violation, double failure_penalty);

// "load_1.K", or "load_1+load_2.B" for tied gains.
std::vector<std::string> DecisionLabels(const DecisionSpace& decision);

// Hash of everything that determines the run (problem text, plant text, start gains).
std::string ProblemHash(const TuningProblem& problem);

// Throws core::InputError for bad options (e.g. resume without history).
TuneResult Tune(const TuningProblem& problem, const TuneOptions& options,
                BatchEvaluator& evaluator);

// Evaluates one controller over the problem's scenario set (fresh simulations).
CandidateEvaluation EvaluateController(const TuningProblem& problem,
                                       const controllers::ControllerConfig& controller,
                                       BatchEvaluator& evaluator);

// The gains file's `stability` block (per subsystem K, K_min, margin, W_s, F_s, bound) and
// `provenance` block as YAML maps.
std::string StabilityYaml(const controllers::ControllerConfig& controller,
                          const CandidateEvaluation& evaluation, double required_margin);
// Counts of the optimizer stops by outcome, keyed (and so ordered) by the outcome's name
// ("maxeval_reached": 2, "roundoff_limited": 1).
std::map<std::string, int> CountOptimizerStops(const std::vector<OptimizerStop>& stops);
// OptimizerStopText of each stop, in order.
std::vector<std::string> OptimizerStopTexts(const std::vector<OptimizerStop>& stops);

std::string ProvenanceYaml(const TuningProblem& problem, const TuneResult& result,
                           const std::string& toolkit_version);

// The gains file `tune` writes (DESIGN.md section 9), also the `run` pipeline's tune stage:
// the tuned controller, the stability block (StabilityYaml of the re-check, then
// `sample_rate_yaml`, TunedSampleRateYaml's line) and the provenance block.
io::GainsFile TunedGainsFile(const TuningProblem& problem, const TuneResult& result,
                             const std::string& sample_rate_yaml,
                             const std::string& toolkit_version);

}  // namespace ninatune::tuners
