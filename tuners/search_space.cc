#include "tuners/search_space.h"

#include <fmt/format.h>

#include <cmath>
#include <map>

#include "src/core/input_error.h"
#include "src/io/json_value.h"
#include "src/io/yaml_reader.h"
#include "tuners/tuner.h"
#include "tuners/tuning_history.h"

namespace ninatune::tuners {
namespace {

double GainValue(const controllers::NinaGains<double>& g, const std::string& field) {
  for (const auto& f : controllers::NinaGains<double>::Fields()) {
    if (f.name == field) return g.*(f.member);
  }
  return 0.0;
}

bool IsGainField(const std::string& field) {
  for (const auto& f : controllers::NinaGains<double>::Fields()) {
    if (f.name == field) return true;
  }
  return false;
}

std::string NumberList(const std::vector<double>& values) {
  std::string out = "[";
  for (std::size_t i = 0; i < values.size(); ++i) out += (i ? "," : "") + io::JsonNumber(values[i]);
  return out + "]";
}

// The free variable, if any, that sets gain `field` of subsystem `subsystem`.
int FreeIndexOf(const TuningProblem& problem, const std::string& subsystem,
                const std::string& field) {
  for (std::size_t i = 0; i < problem.decision.free.size(); ++i) {
    if (problem.decision.free[i].gain != field) continue;
    for (const std::string& s : problem.decision.free[i].subsystems) {
      if (s == subsystem) return static_cast<int>(i);
    }
  }
  return -1;
}

}  // namespace

std::vector<FreeVariable> SearchSpace(const TuningProblem& problem) {
  const std::vector<std::string> labels = DecisionLabels(problem.decision);
  std::vector<FreeVariable> out;
  for (std::size_t i = 0; i < problem.decision.free.size(); ++i) {
    out.push_back({labels[i], problem.decision.free[i].lower, problem.decision.free[i].upper, true});
  }
  return out;
}

std::string SearchSpaceJson(const TuningProblem& problem) {
  std::string out = "[";
  const std::vector<FreeVariable> space = SearchSpace(problem);
  for (std::size_t i = 0; i < space.size(); ++i) {
    out += fmt::format("{}\n  {{\"name\": {}, \"lower\": {}, \"upper\": {}, \"log\": {}}}",
                       i ? "," : "", io::JsonString(space[i].name), io::JsonNumber(space[i].lower),
                       io::JsonNumber(space[i].upper), space[i].log ? "true" : "false");
  }
  return out + "\n]\n";
}

std::vector<double> FreeValuesFromNames(const TuningProblem& problem,
                                        const std::vector<std::pair<std::string, double>>& named,
                                        const std::string& source, int line) {
  const std::vector<std::string> labels = DecisionLabels(problem.decision);
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < labels.size(); ++i) index[labels[i]] = i;
  std::vector<double> values(labels.size(), 0.0);
  std::vector<bool> given(labels.size(), false);
  for (const auto& [name, value] : named) {
    const auto it = index.find(name);
    if (it == index.end()) {
      const std::size_t dot = name.rfind('.');
      std::string hint = "not a free variable of the problem (`tune --print-space` lists them)";
      if (dot != std::string::npos) {
        const std::string subsystem = name.substr(0, dot), field = name.substr(dot + 1);
        const int k = FreeIndexOf(problem, subsystem, field);
        const controllers::NinaGains<double>* g =
            FindGains(problem.decision.start_gains.controller, subsystem);
        if (k >= 0) {
          hint = fmt::format("tied with other subsystems: name it '{}'", labels[k]);
        } else if (g != nullptr && IsGainField(field)) {
          hint = fmt::format("fixed by the problem at the start gains' value {}",
                             io::FormatDouble(GainValue(*g, field)));
        }
      }
      throw core::InputError(source, line, "gains." + name, "unknown name: " + hint);
    }
    if (!(value > 0.0)) {
      throw core::InputError(source, line, "gains." + name,
                             fmt::format("expected a gain > 0, found {}", io::FormatDouble(value)));
    }
    values[it->second] = value;
    given[it->second] = true;
  }
  std::string missing;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (!given[i]) missing += (missing.empty() ? "" : ", ") + labels[i];
  }
  if (!missing.empty()) {
    throw core::InputError(source, line, "gains", "missing free variable(s): " + missing);
  }
  return values;
}

std::vector<double> FreeValuesFromGainsFile(const TuningProblem& problem,
                                            const io::GainsFile& gains, const std::string& path) {
  const controllers::ControllerConfig& c = gains.controller;
  const controllers::ControllerConfig& start = problem.decision.start_gains.controller;
  if (c.num_joints() != start.num_joints()) {
    throw core::InputError(path, 0, "controller.subsystems",
                           fmt::format("the problem's gains have {} joint(s), the file {}",
                                       start.num_joints(), c.num_joints()));
  }
  std::vector<double> values(problem.decision.free.size(), 0.0);
  for (std::size_t i = 0; i < problem.decision.free.size(); ++i) {
    const FreeGain& f = problem.decision.free[i];
    values[i] = GainValue(*FindGains(c, f.subsystems.front()), f.gain);
    for (const std::string& s : f.subsystems) {
      const double v = GainValue(*FindGains(c, s), f.gain);
      if (v != values[i]) {
        throw core::InputError(
            path, 0, s + "." + f.gain,
            fmt::format("the problem ties this gain over {}, but the file gives {} and {}",
                        DecisionLabels(problem.decision)[i].substr(0, DecisionLabels(problem.decision)[i].rfind('.')),
                        io::FormatDouble(values[i]), io::FormatDouble(v)));
      }
    }
  }
  for (const std::string& name : SubsystemNames(start)) {
    for (const auto& f : controllers::NinaGains<double>::Fields()) {
      if (FreeIndexOf(problem, name, std::string(f.name)) >= 0) continue;
      const double fixed = FindGains(start, name)->*(f.member);
      const double given = FindGains(c, name)->*(f.member);
      if (fixed != given) {
        throw core::InputError(
            path, 0, fmt::format("{}.{}", name, f.name),
            fmt::format("the problem keeps this gain fixed at {} (its start gains), the file "
                        "gives {}",
                        io::FormatDouble(fixed), io::FormatDouble(given)));
      }
    }
  }
  return values;
}

bool InBounds(const TuningProblem& problem, const std::vector<double>& values) {
  for (std::size_t i = 0; i < problem.decision.free.size() && i < values.size(); ++i) {
    if (!(values[i] >= problem.decision.free[i].lower && values[i] <= problem.decision.free[i].upper)) return false;
  }
  return true;
}

std::string EvaluationJson(const CandidateEvaluation& e, bool in_bounds) {
  std::string failures = "{";
  for (std::size_t k = 1; k < e.failures.size(); ++k) {
    failures += fmt::format("{}\"{}\":{}", k == 1 ? "" : ",",
                            simulation::StatusName(static_cast<simulation::SimulationStatus>(k)),
                            e.failures[k]);
  }
  failures += "}";
  return fmt::format(
      "{{\"cost\":{},\"feasible\":{},\"in_bounds\":{},\"constraints\":{},\"scenario_costs\":{},"
      "\"simulations\":{},\"failures\":{}}}\n",
      io::JsonNumber(e.cost), e.feasible ? "true" : "false", in_bounds ? "true" : "false",
      NumberList(e.constraints), NumberList(e.scenario_costs), e.outcomes.size(), failures);
}

std::string EvaluationErrorJson(const std::string& message) {
  return "{\"error\":" + io::JsonString(message) + "}\n";
}

}  // namespace ninatune::tuners
