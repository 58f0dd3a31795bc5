#include "tuners/sample_rate.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "src/core/input_error.h"
#include "src/io/json_value.h"
#include "src/io/yaml_reader.h"
#include "src/io/yaml_writer.h"
#include "tuners/objective.h"
#include "tuners/tuning_history.h"

namespace ninatune::tuners {
namespace {

enum class TrialVerdict { kSafe, kUnsafe, kUndetermined };

struct Trial {
  TrialVerdict verdict;
  std::string reason;
};

Trial RunTrial(const std::vector<TuningScenario>& scenarios, const EvaluationSettings& settings,
               const controllers::ControllerConfig& controller,
               const std::vector<double>& xi_bounds, double sample_time,
               BatchEvaluator& evaluator, long* simulations) {
  EvaluationSettings sampled = settings;
  sampled.simulation.mode = simulation::ControlMode::kSampled;
  sampled.simulation.sample_time = sample_time;
  // The integrator's step cap is for the whole run; a short period restarts the solver at
  // every sample, so the cap grows with the number of samples (room for 20 steps each):
  // hitting it would read as a solver failure of the loop. The wall-clock budget still
  // bounds every run (and ends the search as undetermined).
  double longest_run = 0.0;
  for (const TuningScenario& s : scenarios) {
    longest_run = std::max(longest_run, s.scenario.duration);
  }
  long& max_steps = sampled.simulation.integrator.max_steps;
  max_steps = std::max(max_steps, max_steps + static_cast<long>(20.0 * longest_run / sample_time));
  // The per-run wall-clock budget is sized for the problem's own runs; a run at a short
  // period does proportionally more work (samples), so its budget grows with the rate
  // beyond 1 kHz. The step cap above bounds the work either way.
  sampled.simulation.wall_clock_budget *= std::max(1.0, 1e-3 / sample_time);
  controllers::ControllerConfig c = controller;
  c.sample_time = sample_time;
  std::vector<EvaluationJob> jobs;
  for (const TuningScenario& s : scenarios) jobs.push_back({&c, &s});
  const std::vector<ScenarioOutcome> outcomes = evaluator.Evaluate(sampled, jobs);
  *simulations += static_cast<long>(outcomes.size());
  for (std::size_t s = 0; s < outcomes.size(); ++s) {
    const ScenarioOutcome& o = outcomes[s];
    if (o.status == simulation::SimulationStatus::kBudgetExceeded) {
      // Too slow to tell: not a verdict on the loop.
      return {TrialVerdict::kUndetermined,
              fmt::format("scenario {}: budget_exceeded at t = {:.4g} s", scenarios[s].name,
                          o.end_time)};
    }
    if (o.status != simulation::SimulationStatus::kOk) {
      return {TrialVerdict::kUnsafe,
              fmt::format("scenario {}: {} at t = {:.4g} s", scenarios[s].name,
                          simulation::StatusName(o.status), o.end_time)};
    }
  }
  const std::vector<std::string> names = SubsystemNames(controller);
  for (std::size_t k = 0; k < names.size() && k < xi_bounds.size(); ++k) {
    for (std::size_t s = 0; s < outcomes.size(); ++s) {
      const double xi = outcomes[s].max_abs_xi_steady[k];
      if (!(xi <= xi_bounds[k])) {
        return {TrialVerdict::kUnsafe,
                fmt::format("{}: |xi| after t_M1 {:.4g} exceeds the bound {:.4g} (scenario {})",
                            names[k], xi, xi_bounds[k], scenarios[s].name)};
      }
    }
  }
  return {TrialVerdict::kSafe, ""};
}

}  // namespace

SampleRateResult FindMaxSafeSampleTime(const std::vector<TuningScenario>& scenarios,
                                       const EvaluationSettings& settings,
                                       const controllers::ControllerConfig& controller,
                                       const std::vector<double>& xi_bounds,
                                       BatchEvaluator& evaluator,
                                       const SampleRateOptions& options) {
  if (!(options.relative_resolution > 0.0) || !(options.shortest > 0.0) ||
      !(options.longest > options.shortest) || !(options.bracket_factor > 1.0) ||
      !(options.first_guess > 0.0)) {
    throw core::InputError("", 0, "sample rate search",
                           "expected resolution > 0, 0 < shortest < longest, factor > 1");
  }
  SampleRateResult r;
  r.relative_resolution = options.relative_resolution;
  r.own_sample_time = controller.sample_time;
  const std::vector<std::string> names = SubsystemNames(controller);
  for (std::size_t k = 0; k < names.size(); ++k) {
    if (k >= xi_bounds.size() || !std::isfinite(xi_bounds[k])) {
      r.note = fmt::format("no Theorem-2 bound on {} (margin G <= 0 or W_s, F_s unknown): the "
                           "slowest safe rate is undetermined",
                           names[k]);
      return r;
    }
  }
  // Returns false when the trial was undetermined (the search ends there).
  const auto trial = [&](double t, bool* safe) {
    const Trial v =
        RunTrial(scenarios, settings, controller, xi_bounds, t, evaluator, &r.simulations);
    r.trials.push_back({t, v.verdict == TrialVerdict::kSafe, v.reason});
    if (v.verdict == TrialVerdict::kUndetermined) {
      r.note = fmt::format("sampled at T_c = {:g} s, {} (too slow to tell)", t, v.reason);
      return false;
    }
    *safe = v.verdict == TrialVerdict::kSafe;
    return true;
  };
  double t = std::clamp(controller.sample_time.value_or(options.first_guess), options.shortest,
                        options.longest);
  bool safe = false;
  if (!trial(t, &safe)) return r;
  double lo = std::numeric_limits<double>::quiet_NaN();  // largest safe
  double hi = std::numeric_limits<double>::quiet_NaN();  // smallest unsafe
  if (safe) {
    lo = t;
    while (std::isnan(hi) && lo < options.longest) {
      const double next = std::min(lo * options.bracket_factor, options.longest);
      if (!trial(next, &safe)) return r;
      (safe ? lo : hi) = next;
    }
  } else {
    hi = t;
    while (std::isnan(lo) && hi > options.shortest) {
      const double next = std::max(hi / options.bracket_factor, options.shortest);
      if (!trial(next, &safe)) return r;
      (safe ? lo : hi) = next;
    }
  }
  while (!std::isnan(lo) && !std::isnan(hi) && hi / lo > 1.0 + options.relative_resolution) {
    const double mid = std::sqrt(lo * hi);
    if (!trial(mid, &safe)) {
      // The bracket found so far still holds, at a coarser resolution.
      r.relative_resolution = hi / lo - 1.0;
      r.note += fmt::format("; the bisection stopped there, at {:.3g} % resolution",
                            100.0 * r.relative_resolution);
      break;
    }
    (safe ? lo : hi) = mid;
  }
  r.known = true;
  r.max_safe_sample_time = lo;
  r.first_unsafe_sample_time = hi;
  if (r.own_sample_time && !std::isnan(lo)) r.own_margin = lo / *r.own_sample_time;
  if (std::isnan(lo)) {
    r.note = fmt::format("unsafe at every T_c tried, down to {:g} s", options.shortest);
  } else if (std::isnan(hi)) {
    r.note = fmt::format("safe at every T_c tried, up to {:g} s", options.longest);
  }

  return r;
}

SampleRateOptions AutoSampleRateOptions(double sample_time) {
  SampleRateOptions options;
  options.shortest = std::max(options.shortest, sample_time / kAutoSearchDepth);
  return options;
}

SampleRateResult TunedSampleRate(const TuningProblem& problem, const TuneResult& result,
                                 BatchEvaluator& evaluator) {
  const SampleRateOptions options =
      AutoSampleRateOptions(problem.runs.sample_time.value_or(SampleRateOptions().first_guess));
  const CandidateEvaluation& e = result.best_evaluation;
  long failed = 0;
  for (const long f : e.failures) failed += f;
  std::vector<double> bounds;
  for (const Theorem2Check& c : e.theorem2) {
    bounds.push_back(failed == 0 ? c.ultimate_xi_bound : std::numeric_limits<double>::infinity());
  }
  return FindMaxSafeSampleTime(problem.set.scenarios, EvaluationSettingsOf(problem),
                               result.best_controller, bounds, evaluator, options);
}

std::string TunedSampleRateYaml(const TuningProblem& problem, const TuneResult& result,
                                BatchEvaluator& evaluator) {
  if (!problem.runs.sample_time) {
    return io::FormatYaml(io::JsonValue(io::JsonValue::Object{
        {"max_safe_sample_time",
         io::JsonValue().Comment(
             "continuous-only problem: not searched (`verify --sample-rate on` searches it)")}}));
  }
  return SampleRateYaml(TunedSampleRate(problem, result, evaluator));
}

std::string SampleRateSummary(const SampleRateResult& r) {
  if (!r.known) return "slowest safe sample rate: unknown (" + r.note + ")";
  if (std::isnan(r.max_safe_sample_time)) return "slowest safe sample rate: none (" + r.note + ")";
  std::string out = fmt::format("max safe T_c = {:.4g} s (>= {:.4g} Hz", r.max_safe_sample_time,
                                1.0 / r.max_safe_sample_time);
  out += std::isnan(r.first_unsafe_sample_time)
             ? fmt::format("; {})", r.note)
             : fmt::format("; {:.4g} s fails: resolution {:g} %)", r.first_unsafe_sample_time,
                           100.0 * r.relative_resolution);
  if (r.own_sample_time) {
    out += fmt::format(", {:.3g}x the gains' own sample_time {:g} s{}", r.own_margin,
                       *r.own_sample_time, r.own_margin < 1.0 ? " (TOO SLOW)" : "");
  } else {
    out += ", the gains have no sample_time (continuous-only)";
  }
  return out + fmt::format("; {} trial(s), {} simulation(s)", r.trials.size(), r.simulations);
}

std::string SampleRateYaml(const SampleRateResult& r) {
  const bool found = r.known && std::isfinite(r.max_safe_sample_time);
  io::JsonValue value = found ? io::JsonValue(r.max_safe_sample_time) : io::JsonValue();
  std::string comment;
  if (!found) {
    comment = r.known ? r.note : "unknown: " + r.note;
  } else if (std::isnan(r.first_unsafe_sample_time)) {
    comment = "s; " + r.note;
  } else {
    comment = fmt::format("s; {:.4g} s fails ({:g} % resolution)", r.first_unsafe_sample_time,
                          100.0 * r.relative_resolution);
  }
  for (char& c : comment) {
    if (c == '\n') c = ' ';
  }
  return io::FormatYaml(io::JsonValue(io::JsonValue::Object{
      {"max_safe_sample_time", std::move(value).Comment(std::move(comment))}}));
}

}  // namespace ninatune::tuners
