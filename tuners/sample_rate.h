// The slowest safe sample rate of a set of gains: the largest controller period T_c at which
// the sampled loop (zero-order hold, DESIGN.md section 4) still runs every scenario of the
// set to its end and keeps |xi_j| after t_M1 inside the Theorem-2 bound of every subsystem
// (`verify`, `tune`; DESIGN.md section 7).
//
// Theorem 2 is a continuous-time result; a digital controller is safe only fast enough.
// The bound |xi_j| <= sqrt(W_sj theta_sj / G_j) comes from the verification's own runs
// (`xi_bounds`, one per subsystem); each trial simulates the whole scenario set sampled at
// one T_c (one BatchEvaluator batch) and passes when every run finished and every largest
// |xi_j| after t_M1 is within its bound.
//
// Search, in log T_c: from T_0 (the gains' sample_time, else 1 ms) by factors of
// `bracket_factor` up while it passes (at most to `longest`) or down while it fails (at
// least to `shortest`), then bisection at the geometric midpoint until first_unsafe /
// max_safe <= 1 + relative_resolution. The answer is the largest T_c tried that passed, with
// the smallest larger one that failed beside it: the result holds to that resolution. The
// bisection assumes one transition from safe to unsafe, which is what a loop that diverges
// once its sampling is too slow shows; the trials are listed so a user can see it.
//
// Each trial lets the integrator take 20 steps per sample on top of the problem's step cap
// (the cap counts the whole run, and a short period restarts the solver at every sample),
// and scales the per-run wall-clock budget by the rate beyond 1 kHz (1e-3 s / T_c).
// A run stopped by the simulator's wall-clock budget says nothing about stability: the
// search stops there and the result is undetermined (`known` false, with a note). So is a
// set whose Theorem-2 bound does not exist (G_j <= 0 or W_s, F_s unknown).
//
// Determinism: the trials depend on the inputs only (no time), so any executor gives the
// same result. Thread safety: runs its simulations through `evaluator`; one call at a time.
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "tuners/batch_evaluator.h"
#include "tuners/tuner.h"
#include "tuners/tuning_problem.h"

namespace ninatune::tuners {

// How far below the deployment period `auto` searches (verify's default, tune, the run
// pipeline): 16x the deployment rate, two bracketing steps; a loop unsafe there needs a much
// faster controller anyway, and a search down to microseconds costs minutes per trial.
inline constexpr double kAutoSearchDepth = 16.0;

struct SampleRateOptions {
  double relative_resolution = 0.05;  // stop at first_unsafe / max_safe <= 1 + this
  double shortest = 1e-6;             // s, the fastest rate tried (1 MHz)
  double longest = 1.0;               // s
  double bracket_factor = 4.0;        // > 1
  double first_guess = 1e-3;          // s, T_0 when the gains have no sample_time
};

struct SampleRateTrial {
  double sample_time = 0.0;  // s
  bool safe = false;
  std::string reason;        // why it failed ("" when safe)
};

struct SampleRateResult {
  bool known = false;  // false: no bound to check against, or a run hit its wall budget
  std::string note;
  // NaN when no T_c down to `shortest` passed (then first_unsafe = the smallest tried).
  double max_safe_sample_time = std::numeric_limits<double>::quiet_NaN();
  // NaN when every T_c up to `longest` passed.
  double first_unsafe_sample_time = std::numeric_limits<double>::quiet_NaN();
  double relative_resolution = 0.0;
  std::optional<double> own_sample_time;  // the gains' sample_time
  // max_safe / own: how much slower than its own rate the controller could run (< 1: its
  // own rate is already too slow). NaN without own_sample_time or max_safe.
  double own_margin = std::numeric_limits<double>::quiet_NaN();
  std::vector<SampleRateTrial> trials;  // in the order run
  long simulations = 0;
};

// Each trial runs `scenarios` under `settings` made sampled at the trial's T_c (the step cap
// and wall-clock budget grown as above); `xi_bounds[k]` is the Theorem-2 ultimate bound of
// subsystem k (SubsystemNames order). Throws core::InputError for bad options.
SampleRateResult FindMaxSafeSampleTime(const std::vector<TuningScenario>& scenarios,
                                       const EvaluationSettings& settings,
                                       const controllers::ControllerConfig& controller,
                                       const std::vector<double>& xi_bounds,
                                       BatchEvaluator& evaluator,
                                       const SampleRateOptions& options = {});

// The search for `tune`'s result, against the bounds of its re-check (none when a run of the
// re-check failed), down to sample_time / kAutoSearchDepth: what `tune` writes into the
// gains file's stability block.
SampleRateResult TunedSampleRate(const TuningProblem& problem, const TuneResult& result,
                                 BatchEvaluator& evaluator);
// Options of an `auto` search for gains deployed at `sample_time`: shortest = sample_time /
// kAutoSearchDepth (at least the default 1 us).
SampleRateOptions AutoSampleRateOptions(double sample_time);
// The stability-block line `tune` writes: SampleRateYaml(TunedSampleRate(...)) for a sampled
// problem (the deployment T_c is known); for a continuous-only problem, whose search may run
// down to microsecond periods, `max_safe_sample_time: null` with the reason (`verify
// --sample-rate on` searches it).
std::string TunedSampleRateYaml(const TuningProblem& problem, const TuneResult& result,
                                BatchEvaluator& evaluator);

// One line for people: "max safe T_c = 0.00213 s (>= 470 Hz; next tried 0.00224 s fails),
// 2.1x the gains' own 0.001 s" or why it is unknown.
std::string SampleRateSummary(const SampleRateResult& result);
// The JSON object of `verify --json`'s "max_safe_sample_time_search" (trials included):
// SampleRateJson (tuners/result_json.h).
// The gains file's stability-block line: `max_safe_sample_time: <s>  # <first unsafe T_c and
// the resolution>`, or `null` with the reason as the comment when there is none.
std::string SampleRateYaml(const SampleRateResult& result);

}  // namespace ninatune::tuners
