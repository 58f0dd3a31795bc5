// The gains file's stability and provenance blocks of a tune (tuner.h).
#include <fmt/format.h>

#include <cmath>
#include <map>
#include <string>

#include "src/io/gains_file.h"
#include "src/io/yaml_reader.h"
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
    out += fmt::format(
        "  - {{name: {}, K: {}, K_min: {}, margin: {}, W_s: {}, F_s: {}, xi_bound: {}, holds: {}}}\n",
        names[k], num(c.k), num(c.k_min), num(c.margin), num(c.bounds.alternating),
        num(c.bounds.steady), num(c.ultimate_xi_bound), c.holds ? "true" : "false");
  }
  return out;
}

std::string ProvenanceYaml(const TuningProblem& problem, const TuneResult& result,
                           const std::string& toolkit_version) {
  // Typed numerical outcomes with counts: failed simulations by kind, NLopt stops by kind.
  std::string failures = "{";
  for (std::size_t k = 1; k < result.failures.size(); ++k) {
    failures += fmt::format("{}{}: {}", k == 1 ? "" : ", ",
                            simulation::StatusName(static_cast<simulation::SimulationStatus>(k)),
                            result.failures[k]);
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
      io::QuoteYamlString(HashText(problem.plant_text)),
      io::QuoteYamlString(problem.start_gains_path), result.seed, result.evaluations,
      result.best_index, result.stop_reason, io::FormatDouble(result.best_evaluation.cost),
      io::FormatDouble(result.start_evaluation.cost),
      result.status == TuneStatus::kSuccess ? "success" : "infeasible", result.simulations,
      failures, stops);
}

std::map<std::string, int> CountOptimizerStops(const std::vector<std::string>& stops) {
  std::map<std::string, int> counts;
  for (const std::string& s : stops) {
    const std::size_t colon = s.find(": ");
    ++counts[colon == std::string::npos ? s : s.substr(colon + 2)];
  }
  return counts;
}

}  // namespace ninatune::tuners
