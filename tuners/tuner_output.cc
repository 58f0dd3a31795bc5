// The gains file's stability and provenance blocks of a tune (tuner.h).
#include <fmt/format.h>

#include <cmath>
#include <map>
#include <string>

#include "src/core/hash.h"
#include "src/io/gains_file.h"
#include "src/io/yaml_reader.h"
#include "tuners/result_json.h"
#include "tuners/stability_block.h"
#include "tuners/tuner.h"

namespace ninatune::tuners {

std::string StabilityYaml(const controllers::ControllerConfig& controller,
                          const CandidateEvaluation& evaluation, double required_margin) {
  std::string out = fmt::format("theorem: 2\nrequired_relative_margin: {}\nholds: {}\nsubsystems:\n",
                                io::FormatDouble(required_margin),
                                evaluation.feasible ? "true" : "false");
  out.insert(out.find("subsystems:\n"), StabilityBindingYaml(controller));
  const std::vector<std::string> names = SubsystemNames(controller);
  const auto num = [](double v) {
    return std::isfinite(v) ? io::FormatDouble(v) : std::string(v > 0 ? ".inf" : "-.inf");
  };
  for (std::size_t k = 0; k < names.size() && k < evaluation.theorem2.size(); ++k) {
    const Theorem2Check& c = evaluation.theorem2[k];
    out += "  - {name: " + names[k];
    for (const Theorem2Field& field : kTheorem2Fields) {
      out += fmt::format(", {}: {}", field.key, num(field.value(c)));
    }
    out += fmt::format(", holds: {}}}\n", c.holds ? "true" : "false");
  }
  return out;
}

std::string ProvenanceYaml(const TuningProblem& problem, const TuneResult& result,
                           const std::string& toolkit_version) {
  // Typed numerical outcomes with counts: failed simulations by kind, NLopt stops by kind.
  std::string failures = "{";
  for (const auto& [kind, count] : FailuresByKind(result.failures)) {
    failures += fmt::format("{}{}: {}", failures.size() == 1 ? "" : ", ", kind, count);
  }
  failures += "}";
  std::string stops = "{";
  for (const auto& [name, count] : CountOptimizerStops(result.optimizer_stops)) {
    stops += fmt::format("{}{}: {}", stops.size() == 1 ? "" : ", ", name, count);
  }
  stops += "}";
  return fmt::format(
      "tool: ninatune tune\n"
      "toolkit_version: {}\n"
      "problem: {}\n"
      "problem_hash: {}\n"
      "plant: {}\n"
      "plant_hash: {}\n"
      "start_gains: {}\n"
      "seed: {}\n"
      "evaluations: {}\n"
      "best_evaluation: {}\n"
      "stop_reason: {}\n"
      "objective: {}\n"
      "start_objective: {}\n"
      "status: {}\n"
      "simulations: {}\n"
      "simulation_failures: {}\n"
      "optimizer_stops: {}\n",
      io::QuoteYamlString(toolkit_version), io::QuoteYamlString(problem.source),
      io::QuoteYamlString(result.problem_hash), io::QuoteYamlString(problem.plant_path),
      io::QuoteYamlString(core::HashText(problem.plant_text)),
      io::QuoteYamlString(problem.start_gains_path), result.seed, result.evaluations,
      result.best_index, StopReasonName(result.stop_reason),
      io::FormatReal(result.best_evaluation.cost),
      io::FormatReal(result.start_evaluation.cost),
      result.status == TuneStatus::kSuccess ? "success" : "infeasible", result.simulations,
      failures, stops);
}

io::GainsFile TunedGainsFile(const TuningProblem& problem, const TuneResult& result,
                             const std::string& sample_rate_yaml,
                             const std::string& toolkit_version) {
  io::GainsFile gains;
  gains.controller = result.best_controller;
  gains.stability_yaml =
      StabilityYaml(result.best_controller, result.best_evaluation, problem.theorem2_margin) +
      sample_rate_yaml;
  gains.provenance_yaml = ProvenanceYaml(problem, result, toolkit_version);
  return gains;
}

std::string_view StopReasonName(StopReason reason) {
  switch (reason) {
    case StopReason::kStagesDone: return "stages_done";
    case StopReason::kMaxEvals: return "max_evals";
    case StopReason::kWallTime: return "wall_time";
    case StopReason::kInterrupted: return "interrupted";
  }
  return "unknown";
}

std::string_view OptimizerOutcomeName(OptimizerOutcome outcome) {
  switch (outcome) {
    case OptimizerOutcome::kSuccess: return "success";
    case OptimizerOutcome::kStopvalReached: return "stopval_reached";
    case OptimizerOutcome::kFtolReached: return "ftol_reached";
    case OptimizerOutcome::kXtolReached: return "xtol_reached";
    case OptimizerOutcome::kMaxevalReached: return "maxeval_reached";
    case OptimizerOutcome::kMaxtimeReached: return "maxtime_reached";
    case OptimizerOutcome::kRoundoffLimited: return "roundoff_limited";
    case OptimizerOutcome::kForcedStop: return "forced_stop";
    case OptimizerOutcome::kFailure: return "failure";
  }
  return "unknown";
}

std::string OptimizerStopText(const OptimizerStop& stop) {
  return fmt::format("{}: {}", stop.stage, OptimizerOutcomeName(stop.outcome));
}

std::vector<std::string> OptimizerStopTexts(const std::vector<OptimizerStop>& stops) {
  std::vector<std::string> texts;
  for (const OptimizerStop& s : stops) texts.push_back(OptimizerStopText(s));
  return texts;
}

std::map<std::string, int> CountOptimizerStops(const std::vector<OptimizerStop>& stops) {
  std::map<std::string, int> counts;
  for (const OptimizerStop& s : stops) ++counts[std::string(OptimizerOutcomeName(s.outcome))];
  return counts;
}

}  // namespace ninatune::tuners
