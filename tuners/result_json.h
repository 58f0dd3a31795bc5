// The field tables of the result types that leave tuners/: Theorem 2 checks,
// failed-simulation counts, scenario outcomes, the search settings, the tune's record and
// numerical outcomes, the sample-rate search, the verification and Monte Carlo reports. Each
// type has one field list, turned into an io::JsonValue here and written by the one JSON
// writer (src/io/json_value.h);
// the gains file's YAML stability block reads the same Theorem 2 table (kTheorem2Fields).
//
// The files they make (keys as listed per function; DESIGN.md section 9):
//   tune/tune.json, tune/numerical_outcomes.json   TuneRecordJson, TuneOutcomesJson
//   verify/verification.json, `verify --json`       VerificationJson, MonteCarloJson
//   verify/numerical_outcomes.json                  VerifyOutcomesJson
// Thread safety: pure functions.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "src/io/json_value.h"
#include "tuners/objective.h"
#include "tuners/sample_rate.h"
#include "tuners/theorem2_bound.h"
#include "tuners/tuner.h"
#include "tuners/verification.h"

namespace ninatune::tuners {

// Theorem 2 for one subsystem (theorem2_bound.h): the files' key and the value.
struct Theorem2Field {
  const char* key;
  double (*value)(const Theorem2Check&);
};
inline constexpr Theorem2Field kTheorem2Fields[] = {
    {"K", [](const Theorem2Check& c) { return c.k; }},
    {"K_min", [](const Theorem2Check& c) { return c.k_min; }},
    {"margin", [](const Theorem2Check& c) { return c.margin; }},
    {"W_s", [](const Theorem2Check& c) { return c.bounds.alternating; }},
    {"F_s", [](const Theorem2Check& c) { return c.bounds.steady; }},
    {"xi_bound", [](const Theorem2Check& c) { return c.ultimate_xi_bound; }},
};

// The search settings a tune records (SearchSpec, tuning_problem.h): tune.json's "search"
// object, in this order. The seed and budget are the ones the run used (the command line's
// --seed and --max-evals override the problem file's).
struct SearchField {
  const char* key;
  io::JsonValue (*value)(const SearchSpec&);
};
inline constexpr SearchField kSearchFields[] = {
    {"seed", [](const SearchSpec& s) { return io::JsonValue(s.seed); }},
    {"max_evals", [](const SearchSpec& s) { return io::JsonValue(s.max_evals); }},
    {"lhs_points", [](const SearchSpec& s) { return io::JsonValue(s.lhs_points); }},
    {"global", [](const SearchSpec& s) { return io::JsonValue(GlobalAlgorithmName(s.global_algorithm)); }},
    {"global_evals", [](const SearchSpec& s) { return io::JsonValue(s.global_evals); }},
    {"local", [](const SearchSpec& s) { return io::JsonValue(LocalAlgorithmName(s.local_algorithm)); }},
    {"local_evals", [](const SearchSpec& s) { return io::JsonValue(s.local_evals); }},
    {"local_starts", [](const SearchSpec& s) { return io::JsonValue(s.local_starts); }},
};
// {kSearchFields...}.
io::JsonValue SearchJson(const SearchSpec& search);

// {"name", "K", "K_min", "margin", "W_s", "F_s", "xi_bound", <extra...>, "holds"}.
io::JsonValue Theorem2Json(const std::string& name, const Theorem2Check& check,
                           io::JsonValue::Object extra = {});
// One object per subsystem of `names` (SubsystemNames order).
io::JsonValue Theorem2ListJson(const std::vector<std::string>& names,
                               const std::vector<Theorem2Check>& checks);

// The failed simulations by kind, in SimulationStatus order without `ok`.
std::vector<std::pair<std::string, long>> FailuresByKind(const FailureCounts& failures);
long FailedSimulations(const FailureCounts& failures);
// "diverged 2, non_finite 1": the kinds that occurred, "" when none did.
std::string FailuresText(const FailureCounts& failures);
// {"diverged": n, "solver_failed": n, "non_finite": n, "budget_exceeded": n}.
io::JsonValue FailuresJson(const FailureCounts& failures);

// {"status", "cost", "end_time", "max_abs_error_deg"}.
io::JsonValue ScenarioOutcomeJson(const ScenarioOutcome& outcome);
// {"<subsystem>": {"theta_s", "K", "A", "B", "Lambda"}, ...} (NinaGains::Fields order).
io::JsonValue GainsValuesJson(const controllers::ControllerConfig& config);

// tune/numerical_outcomes.json: {"stage": "tune", "summary", "simulations",
// "failed_simulations", "simulation_failures" (FailuresJson), "optimizer_stops" (counted by
// outcome), "optimizer_stop_list" (in stage order), "stop_reason"}.
io::JsonValue TuneOutcomesJson(const TuneResult& result);

// tune/tune.json: the problem (source, hash, plant, start gains, mode, sample_time,
// aggregation, objective terms, failure penalty, Theorem 2 settings, search settings with the
// budget `max_evals` used), the result (status, message, stop reason, counts, times,
// `threads`), the free gains with their bounds, start and tuned values, per-scenario outcomes
// of the start and tuned gains, both gain sets and both Theorem 2 checks, and the scenario
// of the traces.
io::JsonValue TuneRecordJson(const TuningProblem& problem, const TuneResult& result, int max_evals,
                             int threads);

// {"known", "max_safe_sample_time", "first_unsafe_sample_time", "relative_resolution",
//  "own_sample_time", "own_margin", "note", "simulations", "trials": [{"sample_time",
//  "safe", "reason"}]}.
io::JsonValue SampleRateJsonValue(const SampleRateResult& result);
std::string SampleRateJson(const SampleRateResult& result);

// verification.json: {"holds", "required_relative_margin", ["max_safe_sample_time",
// "max_safe_sample_time_search" when searched], "sampled_checked", "sample_time",
// "sampled_note", "subsystems": [Theorem2Json + "max_abs_xi", "max_abs_xi_sampled"],
// "scenarios": [{"scenario", "mode", "status", "max_abs_load_error_deg"}], "reasons"}.
io::JsonValue VerificationJsonValue(const VerificationReport& report);
std::string VerificationJson(const VerificationReport& report);  // with a final newline
// `verify --samples N --json`: {"holds", "reasons", "nominal" (VerificationJsonValue),
// "monte_carlo": {...}} (verification.h, MonteCarloReport).
std::string MonteCarloJson(const VerificationReport& nominal, const MonteCarloReport& report);

// verify/numerical_outcomes.json: {"stage": "verify", "summary", "scenario_simulations",
// "failed", "failures" (by kind, SimulationStatus order), "failed_scenarios": [{"scenario",
// "mode", "status"}]}.
io::JsonValue VerifyOutcomesJson(const VerificationReport& report);

}  // namespace ninatune::tuners
