// The whole identification pipeline behind `ninatune identify` (DESIGN.md section 6):
// load and check every log, resolve the known constants, preprocess, check the excitation,
// equation error (with and without the torque sensor), output error from the equation-
// error start, uncertainty, validation on the estimation and the held-out logs, and the
// plant file (DESIGN.md section 9) with an `identification` block that records every step.
//
// Bad input throws core::InputError (file, line, column or key). Deterministic: the same
// logs, spec and options give the same plant file, byte for byte (single-threaded Ceres).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "identification/equation_error.h"
#include "identification/experiment_log.h"
#include "identification/experiment_spec.h"
#include "identification/output_error.h"
#include "identification/validation.h"
#include "src/io/plant_file.h"

namespace ninatune::identification {

struct IdentifyOptions {
  ModelKind model = ModelKind::kRig;
  std::vector<std::string> logs;
  std::vector<std::string> validation_logs;
  std::optional<std::string> spec_path;
  std::optional<double> gear_ratio;
  std::optional<bool> output_error;  // overrides the spec's method
  int num_threads = 1;
};

struct IdentifyResult {
  ExperimentSpec spec;
  KnownConstants constants;
  std::vector<PreprocessedLog> preprocessed;  // as configured (decimated): equation error
  std::vector<std::string> warnings;
  EquationErrorResult equation_error;               // with the sensor when logged
  std::optional<EquationErrorResult> equation_error_without_sensor;
  bool output_error_used = false;
  OutputErrorResult output_error;
  std::vector<ParameterEstimate> parameters;  // the final estimates (OE or EE)
  std::vector<ValidationResult> estimation_fit, validation;
  io::PlantFile plant;
  double seconds = 0.0;
};

IdentifyResult Identify(const IdentifyOptions& options);

// The printed table: parameter, value, 1-sigma, 95 % interval.
std::string FormatParameterTable(const std::vector<ParameterEstimate>& parameters);

}  // namespace ninatune::identification
