#include "tuners/result_json.h"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <tuple>

#include "src/simulation/trace.h"
#include "tuners/search_space.h"

namespace ninatune::tuners {
namespace {

using io::JsonValue;
using Object = io::JsonValue::Object;

// A number that is written only when `known` (null otherwise).
JsonValue KnownOrNull(bool known, double value) { return known ? JsonValue(value) : JsonValue(); }

// The objective's terms with a weight, in the problem file's order.
JsonValue ObjectiveTermsJson(const ObjectiveSpec& o) {
  JsonValue terms = JsonValue::EmptyArray();
  for (const ObjectiveTermField& field : kObjectiveTermFields) {
    const ObjectiveTerm& term = o.*field.member;
    if (term.weight == 0.0) continue;
    terms.Append(Object{{"name", std::string(field.key)},
                        {"weight", term.weight},
                        {"scale", term.scale}});
  }
  return terms;
}

// The free gains: bounds, start and tuned values (the search runs on log10 of each).
JsonValue FreeGainsJson(const TuningProblem& problem, const TuneResult& r) {
  const std::vector<std::string> labels = DecisionLabels(problem.decision);
  const std::vector<double> lower = LowerBounds(problem.decision),
                            upper = UpperBounds(problem.decision);
  JsonValue free = JsonValue::EmptyArray();
  for (std::size_t i = 0; i < labels.size(); ++i) {
    free.Append(Object{{"label", labels[i]},
                       {"lower", std::pow(10.0, lower[i])},
                       {"upper", std::pow(10.0, upper[i])},
                       {"start", std::pow(10.0, r.start_x[i])},
                       {"tuned", std::pow(10.0, r.best_x[i])}});
  }
  return free;
}

JsonValue ScenariosJson(const TuningProblem& problem, const TuneResult& r) {
  const auto outcome = [](const CandidateEvaluation& e, std::size_t k) {
    return k < e.outcomes.size() ? ScenarioOutcomeJson(e.outcomes[k]) : JsonValue();
  };
  JsonValue scenarios = JsonValue::EmptyArray();
  const std::vector<TuningScenario>& set = problem.set.scenarios;
  for (std::size_t k = 0; k < set.size(); ++k) {
    scenarios.Append(Object{{"name", set[k].name},
                            {"duration", set[k].scenario.duration},
                            {"start", outcome(r.start_evaluation, k)},
                            {"tuned", outcome(r.best_evaluation, k)}});
  }
  return scenarios;
}

}  // namespace

JsonValue SearchJson(const SearchSpec& search) {
  JsonValue out = JsonValue::EmptyObject();
  for (const SearchField& field : kSearchFields) out.Set(field.key, field.value(search));
  return out;
}

JsonValue Theorem2Json(const std::string& name, const Theorem2Check& check, Object extra) {
  JsonValue out(Object{{"name", name}});
  for (const Theorem2Field& field : kTheorem2Fields) out.Set(field.key, field.value(check));
  for (auto& [key, value] : extra) out.Set(std::move(key), std::move(value));
  out.Set("holds", check.holds);
  return out;
}

JsonValue Theorem2ListJson(const std::vector<std::string>& names,
                           const std::vector<Theorem2Check>& checks) {
  JsonValue out = JsonValue::EmptyArray();
  for (std::size_t k = 0; k < checks.size() && k < names.size(); ++k) {
    out.Append(Theorem2Json(names[k], checks[k]));
  }
  return out;
}

std::vector<std::pair<std::string, long>> FailuresByKind(const FailureCounts& failures) {
  std::vector<std::pair<std::string, long>> out;
  for (std::size_t k = 1; k < failures.size(); ++k) {
    out.emplace_back(simulation::StatusName(static_cast<simulation::SimulationStatus>(k)),
                     failures[k]);
  }
  return out;
}

long FailedSimulations(const FailureCounts& failures) {
  long total = 0;
  for (const auto& [kind, count] : FailuresByKind(failures)) total += count;
  return total;
}

std::string FailuresText(const FailureCounts& failures) {
  std::string text;
  for (const auto& [kind, count] : FailuresByKind(failures)) {
    if (count > 0) text += fmt::format("{}{} {}", text.empty() ? "" : ", ", kind, count);
  }
  return text;
}

JsonValue FailuresJson(const FailureCounts& failures) {
  JsonValue out = JsonValue::EmptyObject();
  for (const auto& [kind, count] : FailuresByKind(failures)) out.Set(kind, count);
  return out;
}

JsonValue ScenarioOutcomeJson(const ScenarioOutcome& o) {
  return Object{{"status", simulation::StatusName(o.status)},
                {"cost", o.cost},
                {"end_time", o.end_time},
                {"max_abs_error_deg", o.max_abs_error_deg}};
}

JsonValue GainsValuesJson(const controllers::ControllerConfig& config) {
  JsonValue out = JsonValue::EmptyObject();
  for (const std::string& name : SubsystemNames(config)) {
    const controllers::NinaGains<double>* g = FindGains(config, name);
    JsonValue fields = JsonValue::EmptyObject();
    for (const auto& f : controllers::NinaGains<double>::Fields()) {
      fields.Set(std::string(f.name), g->*(f.member));
    }
    out.Set(name, std::move(fields));
  }
  return out;
}

JsonValue TuneOutcomesJson(const TuneResult& r) {
  const long failed = FailedSimulations(r.failures);
  JsonValue stops = JsonValue::EmptyObject();
  std::string stop_text;
  for (const auto& [name, count] : CountOptimizerStops(r.optimizer_stops)) {
    stops.Set(name, count);
    stop_text += fmt::format("{}{} {}", stop_text.empty() ? "" : ", ", name, count);
  }
  const std::string failure_text = FailuresText(r.failures);
  const std::string summary =
      fmt::format("{} of {} simulations failed{}; NLopt stops: {}; search stop: {}", failed,
                  r.simulations, failure_text.empty() ? "" : " (" + failure_text + ")",
                  stop_text.empty() ? "none" : stop_text, StopReasonName(r.stop_reason));
  return Object{{"stage", "tune"},
                {"summary", summary},
                {"simulations", r.simulations},
                {"failed_simulations", failed},
                {"simulation_failures", FailuresJson(r.failures)},
                {"optimizer_stops", std::move(stops)},
                {"optimizer_stop_list", OptimizerStopTexts(r.optimizer_stops)},
                {"stop_reason", StopReasonName(r.stop_reason)}};
}

JsonValue TuneRecordJson(const TuningProblem& problem, const TuneResult& r, int max_evals,
                         int threads) {
  const ObjectiveSpec& o = problem.objective;
  SearchSpec search = problem.search;  // with the seed and budget of the run
  search.seed = r.seed;
  search.max_evals = max_evals;
  const std::vector<std::string> names = SubsystemNames(r.best_controller);
  const JsonValue::Array failures(r.failures.begin(),
                                  r.failures.end());  // counts, SimulationStatus order
  return Object{{"problem", problem.files.source},
                {"problem_hash", r.problem_hash},
                {"plant", problem.files.plant_path},
                {"start_gains", problem.files.start_gains_path},
                {"mode", ControlModeName(problem.runs.mode)},
                {"sample_time", problem.runs.sample_time},
                {"aggregation", AggregationName(o.aggregation)},
                {"terms", ObjectiveTermsJson(o)},
                {"failure_penalty", o.failure_penalty},
                {"theorem2", Object{{"margin", o.theorem2_margin},
                                    {"window", o.theorem2.window},
                                    {"safety_factor", o.theorem2.safety_factor}}},
                {"search", SearchJson(search)},
                {"status", TuneStatusName(r.status)},
                {"message", r.message},
                {"stop_reason", StopReasonName(r.stop_reason)},
                {"evaluations", r.evaluations},
                {"best_index", r.best_index},
                {"simulations", r.simulations},
                {"failures", failures},
                {"search_seconds", r.search_seconds},
                {"wall_seconds", r.wall_seconds},
                {"threads", threads},
                {"free", FreeGainsJson(problem, r)},
                {"scenarios", ScenariosJson(problem, r)},
                {"start_cost", r.start_evaluation.cost},
                {"tuned_cost", r.best_evaluation.cost},
                {"start_feasible", r.start_evaluation.feasible},
                {"start_gains_values", GainsValuesJson(r.start_controller)},
                {"tuned_gains_values", GainsValuesJson(r.best_controller)},
                {"theorem2_start", Theorem2ListJson(names, r.start_evaluation.theorem2)},
                {"theorem2_tuned", Theorem2ListJson(names, r.best_evaluation.theorem2)},
                {"trace_scenario", problem.set.scenarios.front().name}};
}

JsonValue SampleRateJsonValue(const SampleRateResult& r) {
  return Object{{"known", r.known},
                {"max_safe_sample_time", r.max_safe_sample_time},
                {"first_unsafe_sample_time", r.first_unsafe_sample_time},
                {"relative_resolution", r.relative_resolution},
                {"own_sample_time", r.own_sample_time},
                {"own_margin", r.own_margin},
                {"note", r.note},
                {"simulations", r.simulations},
                {"trials", io::JsonArrayOf(r.trials, [](const SampleRateTrial& t) {
                   return JsonValue(Object{
                       {"sample_time", t.sample_time}, {"safe", t.safe}, {"reason", t.reason}});
                 })}};
}

std::string SampleRateJson(const SampleRateResult& r) {
  return io::FormatJson(SampleRateJsonValue(r));
}

JsonValue VerificationJsonValue(const VerificationReport& r) {
  JsonValue out(Object{{"holds", r.holds}, {"required_relative_margin", r.required_margin}});
  if (r.sample_rate) {
    out.Set("max_safe_sample_time",
            KnownOrNull(r.sample_rate->known, r.sample_rate->max_safe_sample_time));
    out.Set("max_safe_sample_time_search", SampleRateJsonValue(*r.sample_rate));
  }
  out.Set("sampled_checked", r.sampled_checked);
  out.Set("sample_time", KnownOrNull(r.sampled_checked, r.sample_time));
  out.Set("sampled_note", r.sampled_note);
  out.Set("subsystems", io::JsonArrayOf(r.subsystems, [](const SubsystemVerification& v) {
            return Theorem2Json(
                v.name, v.theorem2,
                {{"max_abs_xi", v.max_abs_xi}, {"max_abs_xi_sampled", v.max_abs_xi_sampled}});
          }));
  out.Set("scenarios", io::JsonArrayOf(r.scenarios, [](const ScenarioVerification& v) {
            return JsonValue(Object{{"scenario", v.scenario},
                                    {"mode", v.mode},
                                    {"status", simulation::StatusName(v.status)},
                                    {"max_abs_load_error_deg", v.max_abs_load_error_deg}});
          }));
  out.Set("reasons", r.reasons);
  return out;
}

std::string VerificationJson(const VerificationReport& r) {
  return io::FormatJson(VerificationJsonValue(r)) + "\n";
}

std::string MonteCarloJson(const VerificationReport& nominal, const MonteCarloReport& r) {
  std::vector<std::string> reasons;
  for (const std::string& reason : nominal.reasons) reasons.push_back("nominal: " + reason);
  for (const SampleVerdict& v : r.verdicts) {
    for (const std::string& reason : v.reasons) {
      reasons.push_back(fmt::format("sample {}: {}", v.index, reason));
    }
  }
  const bool worst_known = r.worst_sample >= 0;
  JsonValue::Array failing(r.failing.begin(), r.failing.end());
  const JsonValue monte_carlo =
      Object{{"holds", r.holds},
             {"samples", r.samples},
             {"seed", r.seed},
             {"holding", r.holding},
             {"failing", std::move(failing)},
             {"required_relative_margin", r.required_margin},
             {"worst_relative_margin", r.worst_relative_margin},
             {"worst_sample", worst_known ? JsonValue(r.worst_sample) : JsonValue()},
             {"worst_subsystem", worst_known ? JsonValue(r.worst_subsystem) : JsonValue()},
             {"sampled_checked", r.sampled_checked},
             {"sample_time", KnownOrNull(r.sampled_checked, r.sample_time)},
             {"sampled_note", r.sampled_note},
             {"base_scenarios", r.base_scenarios},
             {"parameter_names", r.parameter_names},
             {"subsystems", r.subsystem_names},
             {"k_over_k_min", io::JsonArrayOf(r.k_over_k_min,
                                              [](const KRatioSpread& s) {
                                                const bool any = s.count > 0;
                                                return JsonValue(
                                                    Object{{"name", s.name},
                                                           {"count", s.count},
                                                           {"min", KnownOrNull(any, s.min)},
                                                           {"p05", KnownOrNull(any, s.p05)},
                                                           {"median", KnownOrNull(any, s.median)},
                                                           {"p95", KnownOrNull(any, s.p95)},
                                                           {"max", KnownOrNull(any, s.max)}});
                                              })},
             {"verdicts", io::JsonArrayOf(r.verdicts, [&r](const SampleVerdict& v) {
                return JsonValue(
                    Object{{"index", v.index},
                           {"holds", v.holds},
                           {"bounds_known", v.bounds_known},
                           {"parameters", v.parameters},
                           {"k_over_k_min", v.k_over_k_min},
                           {"xi_over_bound", v.xi_over_bound},
                           {"xi_over_bound_sampled",
                            r.sampled_checked ? JsonValue(v.xi_over_bound_sampled) : JsonValue()},
                           {"reasons", v.reasons}});
              })}};
  return io::FormatJson(Object{{"holds", nominal.holds && r.holds},
                               {"reasons", reasons},
                               {"nominal", VerificationJsonValue(nominal)},
                               {"monte_carlo", monte_carlo}}) +
         "\n";
}

JsonValue VerifyOutcomesJson(const VerificationReport& r) {
  // Counted by kind in SimulationStatus order, as the tune stage's counts.
  FailureCounts counts{};
  JsonValue failed = JsonValue::EmptyArray();
  std::string text;
  std::size_t failed_count = 0;
  for (const ScenarioVerification& v : r.scenarios) {
    if (v.status == simulation::SimulationStatus::kOk) continue;
    ++counts[static_cast<std::size_t>(v.status)];
    const char* status = simulation::StatusName(v.status);
    failed.Append(Object{{"scenario", v.scenario}, {"mode", v.mode}, {"status", status}});
    ++failed_count;
    text += fmt::format("{}{} ({}): {}", text.empty() ? "" : ", ", v.scenario, v.mode, status);
  }
  const std::string summary = fmt::format("{} of {} scenario simulations failed{}", failed_count,
                                          r.scenarios.size(), text.empty() ? "" : ": " + text);
  return Object{{"stage", "verify"},
                {"summary", summary},
                {"scenario_simulations", r.scenarios.size()},
                {"failed", failed_count},
                {"failures", FailuresJson(counts)},
                {"failed_scenarios", std::move(failed)}};
}

}  // namespace ninatune::tuners
