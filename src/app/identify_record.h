// The files the identify stage of `ninatune run` writes about an identification
// (pipeline_stages.h): identify/identify.json and identify/numerical_outcomes.json, as
// io::JsonValue field tables for the one JSON writer (src/io/json_value.h).
//
// They describe identification::IdentifyResult and would sit beside it in identification/;
// they are here until that layer's own results issue moves them (the keys are a file format:
// DESIGN.md section 9, read by reports/render_report.py).
#pragma once

#include <string>
#include <vector>

#include "identification/identify.h"
#include "src/io/json_value.h"

namespace ninatune::app {

// identify/numerical_outcomes.json: {"stage": "identify", "summary", "faults" (by kind),
// "fault_list": [{"kind", "parameters", "message"}], "not_identifiable", "method",
// "residual_evaluations", "non_finite_evaluations", "solves": [{"stage", "termination",
// "iterations"}], "covariance", "at_zero", "equation_error_condition_number"}.
io::JsonValue IdentifyOutcomesJson(const identification::IdentifyResult& result);

// One log of the identification: {"role", "path", "hash", "rows", "duration", "sample_time",
// "max_jitter", "channels", "metadata", "checks"}. Reads the log once (its text is hashed and
// parsed); throws core::InputError as identification::LoadExperimentLog does.
io::JsonValue IdentifyLogJson(const std::string& role, const std::string& path,
                              identification::ModelKind kind,
                              const identification::ExperimentSpec& spec);

// identify/identify.json: {"model", "method", "seconds", "output_error" (null for the
// equation error), "logs" (IdentifyLogJson), "warnings", "faults", "parameters": [{"name",
// "value", "sigma", "lower95", "upper95", "fixed", "identifiable", "at_zero"}], "correlation"
// ({"names", "matrix"} or null), "not_separable", "fits": [{"role", "source", "channels":
// [{"name", "fit_percent", "rmse", "white", "lags_outside"}]}], "validation_csv"}.
io::JsonValue IdentifyRecordJson(const std::string& model, const identification::IdentifyResult& r,
                                 io::JsonValue logs,
                                 const std::vector<std::string>& validation_csvs);

}  // namespace ninatune::app
