// Verification of a gains file against a plant (DESIGN.md section 7, `ninatune verify`).
//
//  1. The scenario set (a tuning problem's, or the default set of the plant: the Section 6.2
//     sinusoid for the two-link arm, the Section 7.2 ramp-and-swing at the plant's load for
//     the rig) is simulated in the set's mode (continuous by default: Theorem 2 is a
//     continuous-time result). W_s, F_s come from those runs (theorem2_bound.h), giving per
//     subsystem K_min, the margin G and the ultimate bound on |xi|; the largest |xi| seen
//     after t_M1 must stay inside that bound.
//  2. When a deployment period T_c is known (given, else the gains' sample_time), the gains
//     run again as a sampled controller at T_c over the same set: the loop must finish every
//     scenario (no divergence) and keep |xi| after t_M1 inside the bound. Without T_c this
//     check is skipped and the report says so.
// `holds` is true only when every check passed; `reasons` says what failed.
//
// Monte Carlo verification (VerifyMonteCarlo, `verify --samples M`): the same checks, once
// per plant drawn from the plant file's covariance (tuners/plant_sampling.h). Sample i runs
// the problem's base scenario set (the scenarios that are not themselves covariance samples
// of the problem), with its plant replaced by sample i on every scenario, as the problem's
// `covariance_samples` does; K_min, the margin and the |xi| bound come from that sample's own
// W_s, F_s. A sample holds when every run finished, Theorem 2 holds with the required margin
// on every subsystem and |xi| after t_M1 stayed inside the bound (sampled at T_c too, when
// T_c is known). The Monte Carlo verdict holds only when every sample holds.
//
// Determinism: the report is a pure function of the problem, the plant file, the gains, M
// and the seed. Samples are simulated in batches of whole samples (every (sample, scenario)
// pair of a batch in one BatchEvaluator::Evaluate call per mode); the batch size depends on M
// only and no decision depends on time, so any executor (threads, MPI ranks) gives the same
// bytes. The one exception is the simulator's own wall-clock budget per run (a safety stop,
// reported as `budget_exceeded`).
//
// Thread safety: VerifyGains and VerifyMonteCarlo run their simulations through the given
// evaluator; one call at a time per evaluator.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tuners/batch_evaluator.h"
#include "tuners/plant_sampling.h"
#include "tuners/sample_rate.h"
#include "tuners/tuning_problem.h"

namespace ninatune::tuners {

struct SubsystemVerification {
  std::string name;
  Theorem2Check theorem2;
  double max_abs_xi = 0.0;          // after t_M1, over the set (primary mode)
  double max_abs_xi_sampled = 0.0;  // after t_M1, sampled at T_c (0 when not run)
};

struct ScenarioVerification {
  std::string scenario;
  std::string mode;      // "continuous" or "sampled T_c = ..."
  simulation::SimulationStatus status = simulation::SimulationStatus::kOk;  // files: StatusName
  double max_abs_load_error_deg = 0.0;  // after t_M1, largest over the joints
};

struct VerificationReport {
  std::vector<SubsystemVerification> subsystems;
  std::vector<ScenarioVerification> scenarios;
  bool sampled_checked = false;
  double sample_time = 0.0;
  std::string sampled_note;  // why the sampled check was skipped
  double required_margin = 0.0;
  bool holds = false;
  std::vector<std::string> reasons;
  bool bounds_known = false;  // every primary run finished: W_s, F_s and the |xi| bounds hold
  // The slowest safe sample rate (sample_rate.h), when searched (`verify` does; not part of
  // `holds`). VerificationJson writes it as "max_safe_sample_time" (s, null when unknown) and
  // "max_safe_sample_time_search" (the trials).
  std::optional<SampleRateResult> sample_rate;
};

// The report's ultimate |xi| bounds per subsystem, +inf where there is none (G <= 0) and
// everywhere when a primary run did not finish: the input of FindMaxSafeSampleTime.
std::vector<double> UltimateXiBounds(const VerificationReport& report);

// Theorem 2 bounds NINA's gains (theta_s, K, A, B, Lambda): other controllers cannot be
// verified or tuned. Throws core::InputError at `source`, key controller.type, otherwise.
void RequireNinaGains(const controllers::ControllerConfig& controller, const std::string& source);

// What verification runs: a scenario set, how its runs are simulated and scored (mode,
// tolerances, budget, the Theorem-2 margin and estimation), the nominal plant, and where the
// set came from. Either a tuning problem's (VerificationSetOf) or the plant's default set.
struct VerificationSet {
  std::string source;       // the problem file, or "(default verification set)"
  std::string source_text;  // its contents, for hashes (empty for the default set)
  models::FlexiblePlant plant;  // the nominal plant
  std::vector<TuningScenario> scenarios;
  EvaluationSettings settings;
};

// The default set of the plant file `plant_path` (above): its one scenario, continuous,
// traces recorded, 120 s per run, the default Theorem-2 margin and estimation.
VerificationSet DefaultVerificationSet(const std::string& plant_path);
// A tuning problem's scenario set and settings (moved out of `problem`).
VerificationSet VerificationSetOf(TuningProblem problem);

// `set` supplies the scenario set, mode and Theorem-2 settings; `controller` the gains.
VerificationReport VerifyGains(const VerificationSet& set,
                               const controllers::ControllerConfig& controller,
                               std::optional<double> sample_time, BatchEvaluator& evaluator);

// Whether to search the slowest safe sample rate (`verify --sample-rate`): kAuto when a
// deployment T_c is known (given, else the gains'), kOn always (a continuous-only search may
// run down to 1 us periods: slow), kOff never. kSampleRateSearchNames in enum order.
enum class SampleRateSearch { kAuto, kOn, kOff };
inline constexpr std::array<std::string_view, 3> kSampleRateSearchNames = {"auto", "on", "off"};

// The slowest safe sample rate of `controller` deployed at `sample_time` (else its own), on
// `set`, against the |xi| bounds of its verification `report` (FindMaxSafeSampleTime; an
// kAuto search with AutoSampleRateOptions); nullopt when `search` says not to search. What
// `verify` and the verify stage of `run` both report as `max_safe_sample_time`.
std::optional<SampleRateResult> SearchSampleRate(const VerificationSet& set,
                                                 const controllers::ControllerConfig& controller,
                                                 std::optional<double> sample_time,
                                                 const VerificationReport& report,
                                                 SampleRateSearch search,
                                                 BatchEvaluator& evaluator);

// The report as JSON: VerificationJson (tuners/result_json.h).

// What a Monte Carlo run has done so far (for progress lines; never feeds back).
struct MonteCarloProgress {
  long simulations_done = 0;
  long simulations_total = 0;
  int samples_judged = 0;   // samples of completed batches
  int samples_failing = 0;  // among them
  int samples = 0;
};

struct MonteCarloOptions {
  int samples = 0;          // M >= 1
  std::uint64_t seed = 1;   // of the plant draws (PlantSampler)
  std::optional<double> sample_time;  // T_c, as in VerifyGains
  // Samples per batch; 0: max(64, ceil(M / 16)), so a long run reports failures as it goes
  // while a batch stays large enough to keep every worker busy. The verdicts do not depend on
  // it (a test checks this).
  int samples_per_batch = 0;
  // Called on the calling thread after each batch and now and then while one runs.
  std::function<void(const MonteCarloProgress&)> on_progress;
};

// The verdict on one sampled plant.
struct SampleVerdict {
  int index = 0;                  // sample index (0-based; PlantSampler::Plant(index))
  bool holds = false;
  bool bounds_known = false;      // every primary run finished: W_s, F_s established
  std::vector<double> parameters; // the sample's plant parameters, in packing order
  // Per subsystem (SubsystemNames order):
  std::vector<double> k_over_k_min;           // +inf when K_min = 0; NaN when !bounds_known
  std::vector<double> xi_over_bound;          // max |xi| after t_M1 / ultimate bound
  std::vector<double> xi_over_bound_sampled;  // the same sampled at T_c (empty: not run)
  std::vector<std::string> reasons;           // as VerificationReport::reasons
};

// Nearest-rank percentiles of K / K_min over the samples whose bounds are known.
struct KRatioSpread {
  std::string name;  // subsystem
  int count = 0;
  double min = 0.0, p05 = 0.0, median = 0.0, p95 = 0.0, max = 0.0;
};

struct MonteCarloReport {
  int samples = 0;
  std::uint64_t seed = 0;
  std::vector<std::string> parameter_names;
  std::vector<std::string> subsystem_names;
  std::vector<std::string> base_scenarios;
  double required_margin = 0.0;
  bool sampled_checked = false;
  double sample_time = 0.0;
  std::string sampled_note;
  int batches = 0;                 // BatchEvaluator::Evaluate calls
  int holding = 0;
  std::vector<int> failing;        // sample indices, ascending
  // min over samples (bounds known) and subsystems of the relative margin G / K_min =
  // K / K_min - 1 (Theorem 2 holds with margin m when it is >= m); NaN when no sample has
  // known bounds, then worst_sample = -1.
  double worst_relative_margin = 0.0;
  int worst_sample = -1;
  std::string worst_subsystem;
  std::vector<KRatioSpread> k_over_k_min;
  std::vector<SampleVerdict> verdicts;  // one per sample, by index
  bool holds = false;
};

// `set` supplies the base scenario set, mode and Theorem-2 settings; `sampler` the plants.
// Throws core::InputError for options.samples < 1 or a sample the sampler cannot draw.
MonteCarloReport VerifyMonteCarlo(const VerificationSet& set, const PlantSampler& sampler,
                                  const controllers::ControllerConfig& controller,
                                  const MonteCarloOptions& options, BatchEvaluator& evaluator);

// `verify --samples` as JSON: MonteCarloJson (tuners/result_json.h): {"holds": nominal and
// every sample, "reasons": [...], "nominal": VerificationJson(nominal), "monte_carlo": {...,
// "verdicts": [one per sample]}}. Non-finite numbers are null: a null k_over_k_min is
// K_min = 0 (any K > 0 holds) when bounds_known, else unknown W_s, F_s.

}  // namespace ninatune::tuners
