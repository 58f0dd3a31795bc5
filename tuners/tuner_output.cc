// The gains file's stability and provenance blocks of a tune (tuner.h).
#include <fmt/format.h>

#include <cmath>
#include <map>
#include <string>

#include "src/core/hash.h"
#include "src/io/gains_file.h"
#include "src/io/yaml_reader.h"
#include "src/io/yaml_writer.h"
#include "tuners/result_json.h"
#include "tuners/stability_block.h"
#include "tuners/tuner.h"

namespace ninatune::tuners {

std::string StabilityYaml(const controllers::ControllerConfig& controller,
                          const CandidateEvaluation& evaluation, double required_margin) {
  io::JsonValue block(io::JsonValue::Object{{"theorem", 2},
                                            {"required_relative_margin", required_margin},
                                            {"holds", evaluation.feasible}});
  AddStabilityBinding(controller, &block);
  const std::vector<std::string> names = SubsystemNames(controller);
  io::JsonValue subsystems = io::JsonValue::EmptyArray();
  for (std::size_t k = 0; k < names.size() && k < evaluation.theorem2.size(); ++k) {
    subsystems.Append(Theorem2Json(names[k], evaluation.theorem2[k]).Flow());
  }
  block.Set("subsystems", std::move(subsystems));
  return io::FormatYaml(block);
}

namespace {

// {name: count, ...} on one line, in the order given.
template <typename Counts>
io::JsonValue CountsValue(const Counts& counts) {
  io::JsonValue out = io::JsonValue::EmptyObject();
  for (const auto& [name, count] : counts) out.Set(std::string(name), count);
  return std::move(out).Flow();
}

io::JsonValue Quoted(const std::string& text) { return io::JsonValue(text).Quoted(); }

}  // namespace

std::string ProvenanceYaml(const TuningProblem& problem, const TuneResult& result,
                           const std::string& toolkit_version) {
  // Typed numerical outcomes with counts: failed simulations by kind, NLopt stops by kind.
  const io::JsonValue provenance(io::JsonValue::Object{
      {"tool", "ninatune tune"},
      {"toolkit_version", Quoted(toolkit_version)},
      {"problem", Quoted(problem.files.source)},
      {"problem_hash", Quoted(result.problem_hash)},
      {"plant", Quoted(problem.files.plant_path)},
      {"plant_hash", Quoted(core::HashText(problem.files.plant_text))},
      {"start_gains", Quoted(problem.files.start_gains_path)},
      {"seed", result.seed},
      {"evaluations", result.evaluations},
      {"best_evaluation", result.best_index},
      {"stop_reason", StopReasonName(result.stop_reason)},
      {"objective", io::JsonValue(result.best_evaluation.cost).Real()},
      {"start_objective", io::JsonValue(result.start_evaluation.cost).Real()},
      {"status", TuneStatusName(result.status)},
      {"simulations", result.simulations},
      {"simulation_failures", CountsValue(FailuresByKind(result.failures))},
      {"optimizer_stops", CountsValue(CountOptimizerStops(result.optimizer_stops))}});
  return io::FormatYaml(provenance);
}

io::GainsFile TunedGainsFile(const TuningProblem& problem, const TuneResult& result,
                             const std::string& sample_rate_yaml,
                             const std::string& toolkit_version) {
  io::GainsFile gains;
  gains.controller = result.best_controller;
  gains.stability_yaml = StabilityYaml(result.best_controller, result.best_evaluation,
                                       problem.objective.theorem2_margin) +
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

std::string_view TuneStatusName(TuneStatus status) {
  switch (status) {
    case TuneStatus::kSuccess: return "success";
    case TuneStatus::kInfeasible: return "infeasible";
    case TuneStatus::kInterrupted: return "interrupted";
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
    case OptimizerOutcome::kStalled: return "stalled";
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
