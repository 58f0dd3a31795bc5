// The whole identification pipeline behind `ninatune identify` (DESIGN.md section 6):
// load and check every log, resolve the known constants, preprocess, check the excitation,
// equation error (with and without the torque sensor), output error from the equation-
// error start, uncertainty, validation on the estimation and the held-out logs, and the
// plant file (DESIGN.md section 9) with an `identification` block that records every step.
// identify.cc runs them as named steps, in this order: LoadAndCheckLogs,
// PreprocessEstimationLogs, ChooseMethod, CheckExcitation, AlignChannels, FilterForShooting,
// RunEquationError, RunOutputError (or EquationErrorEstimates; RunStarts for several starts,
// multi_start.h), ValidateEstimates (with the min_fit_percent and max_residual_rms gates,
// fit_gates.h), RunJackknifeFits (jackknife.h; only for a fit without a fault: it widens the
// intervals, the estimates and so the validation stay) and PlantFromEstimates (the block
// is a document of the one YAML writer, identification_yaml.h). The printed texts below are
// in identify_text.cc.
//
// Bad input throws core::InputError (file, line, column or key). Deterministic: the same
// logs, spec and options give the same plant file, byte for byte (single-threaded Ceres).
//
// Numerical outcomes (identification/numerical_outcome.h) are not thrown: they are the
// result's `faults`. No estimation log with motion: no_excitation, and nothing is fitted. A
// rank-deficient final method (the equation error when it is the method, else the output
// error): one not_identifiable fault per direction the data do not see (an equation-error
// deficiency under an output-error fit is only a warning: the output error decides). A
// failed, unconverged or non-finite Ceres fit and a covariance that cannot be computed are
// faults of their own kind, and so is an identified model whose free-run validation goes
// non-finite (non_finite_model). A positive parameter the fit drives to zero is not a fault
// (OutputErrorResult::at_zero, a warning); neither are estimates that break the model's
// validity rules (a warning: a plant loader refuses them). With any fault the result has no
// plant (and no validation when the fit itself faulted; its parameters are what the fit
// reached, for the printed table); callers must not write a plant file then. The plant
// file's identification block records the counts (numerical_outcomes).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "identification/alignment.h"
#include "identification/equation_error.h"
#include "identification/experiment_log.h"
#include "identification/experiment_spec.h"
#include "identification/jackknife.h"
#include "identification/multi_start.h"
#include "identification/numerical_outcome.h"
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
  int num_threads = 1;   // Ceres's, for one start
  // Several starts (spec starts.count > 1) are fitted this many at a time, each with one
  // Ceres thread (the same bytes at any count); 0: one per core.
  int start_threads = 0;
  // Command-line overrides of the spec (absent: the spec's value or its default).
  std::optional<int> output_error_max_iterations;  // per Ceres solve
  std::optional<double> segment_duration;          // s
  std::optional<double> cutoff_hz;
  std::optional<int> decimation;                   // equation error
  std::optional<int> output_error_decimation;
  std::optional<double> min_fit_percent;
  std::optional<double> max_residual_rms;          // noise sigmas
  std::optional<int> max_samples;                  // rows per log (spec max_samples)
  std::optional<int> starts;                       // the output error's (spec starts.count)
  std::optional<int> start_seed;                   // spec starts.seed
  std::optional<int> jackknife_blocks;             // spec jackknife.blocks
};

struct IdentifyResult {
  ExperimentSpec spec;
  KnownConstants constants;
  std::vector<PreprocessedLog> preprocessed;  // as configured (decimated): equation error
  std::vector<std::string> warnings;
  std::vector<ChannelDelay> delays;  // against q_motor, undone before the fits (rig)
  EquationErrorResult equation_error;               // with the sensor when logged
  std::optional<EquationErrorResult> equation_error_without_sensor;
  bool output_error_used = false;
  OutputErrorResult output_error;
  std::vector<ParameterEstimate> parameters;  // the final estimates (OE or EE)
  std::vector<ValidationResult> estimation_fit, validation;
  io::PlantFile plant;  // only when faults is empty
  // The plant the validation_rejected faults (of min_fit_percent, max_residual_rms or both;
  // no fault of another kind) kept from being the result, for inspection (the CLI writes it
  // as <out>.rejected.yaml).
  std::optional<io::PlantFile> rejected_plant;
  std::vector<IdentificationFault> faults;
  // k_s and/or k_d when the spring deflection is below the load encoder's step and their
  // priors decide them (the output error's decided_by_prior then starts with it).
  std::optional<RankDeficiency> spring_decided_by_prior;
  // With several starts (spec starts.count > 1, multi_start.h): every start's outcome, the
  // test against the best and the intervals it widened. The rest of the result is the
  // chosen start's (the best passing one, else start 0).
  std::optional<StartsDecision> starts;
  // With the jackknife (spec jackknife.blocks, jackknife.h): its fits, its intervals and
  // those it widened (after the starts').
  std::optional<JackknifeResult> jackknife;
  double seconds = 0.0;
};

// The faults of `result` as lines "<kind>: <message>".
std::string FormatFaults(const std::vector<IdentificationFault>& faults);

IdentifyResult Identify(const IdentifyOptions& options);

// One line per parameter with a prior: its mean and sigma, the posterior value and sigma and
// their ratio (how much the data narrowed it); "" without priors.
std::string FormatPriors(const IdentifyResult& result);
// One line per parameter whose scatter over the logs one log alone informs in part
// (OutputErrorResult::logs_not_estimable); empty otherwise.
std::string FormatLogsNotEstimable(const IdentifyResult& result);

// With several starts: one line of the decision, one per start (outcome, objective, its
// statistic against the best, in the set or not) and one per widened interval; "" otherwise.
std::string FormatStarts(const IdentifyResult& result);

// The jackknife's fits and the intervals it widened; "" without it.
std::string FormatJackknife(const IdentifyResult& result);

// The printed table: parameter, value, 1-sigma, 95 % interval.
std::string FormatParameterTable(const std::vector<ParameterEstimate>& parameters);

}  // namespace ninatune::identification
