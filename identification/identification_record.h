// The field tables of an identification's JSON records: identify/identify.json and
// identify/numerical_outcomes.json of `ninatune run` (src/app/pipeline_stages.h), as
// io::JsonValue documents for the one JSON writer (src/io/json_value.h). The plant file's
// YAML block is identification_yaml.h. The keys are a file format (DESIGN.md section 9,
// read by reports/render_report.py).
// Thread safety: pure functions (IdentifyLogJson reads its log file).
#pragma once

#include <string>
#include <vector>

#include "identification/identify.h"
#include "src/io/json_value.h"

namespace ninatune::identification {

// The field tables both records and the plant file's block use (io::JsonValue marks are
// YAML presentation; JSON ignores them): the fault count per kind {<FaultKindName>: n, ...}
// (flow), one Ceres solve {"stage" (quoted), "termination", "iterations", "initial_cost",
// "final_cost", "weights": "data_noise" | "residuals" (a re-solve's: its costs do not compare
// with the others')} (flow), and a channel's "white" and "lags_outside" (null when the
// whiteness was not measured: a diverged or constant residual, validation.h).
io::JsonValue FaultCountsJson(const std::vector<IdentificationFault>& faults);
io::JsonValue SolveRecordJson(const SolveRecord& solve);
io::JsonValue WhiteJson(const ChannelValidation& channel);
io::JsonValue LagsOutsideJson(const ChannelValidation& channel);

// identify/numerical_outcomes.json: {"stage": "identify", "summary", "faults" (by kind),
// "fault_list": [{"kind", "parameters", "message"}], "not_identifiable", "method",
// "residual_evaluations", "non_finite_evaluations", "solves": [SolveRecordJson],
// "covariance", "at_zero", "equation_error_condition_number"}.
io::JsonValue IdentifyOutcomesJson(const IdentifyResult& result);

// One log of the identification: {"role", "path", "hash", "rows", "duration", "sample_time",
// "max_jitter", "channels", "metadata", "checks"}. Reads the log once (its text is hashed and
// parsed); throws core::InputError as LoadExperimentLog does.
io::JsonValue IdentifyLogJson(const std::string& role, const std::string& path,
                              ModelKind kind,
                              const ExperimentSpec& spec);

// identify/identify.json: {"model", "method", "seconds", "output_error" ({"status", "message",
// "iterations", "segments", "initial_cost" (the first solve's), "final_cost" (the last's,
// under its own weights), "residual_rms_sigma"}; null for the equation error), "logs"
// (IdentifyLogJson), "warnings", "faults", "parameters": [{"name", "value", "sigma", "lower95",
// "upper95", "fixed", "identifiable", "at_zero"}], "correlation"
// ({"names", "matrix"} or null), "not_separable", "fits": [{"role", "source", "channels":
// [{"name", "fit_percent", "rmse", "white", "lags_outside"}]}], "validation_csv"}.
io::JsonValue IdentifyRecordJson(const std::string& model, const IdentifyResult& r,
                                 io::JsonValue logs,
                                 const std::vector<std::string>& validation_csvs);

}  // namespace ninatune::identification
