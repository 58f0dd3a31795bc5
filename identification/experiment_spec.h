// The experiment spec (YAML): how the logs of one rig map onto the model's signals, which
// hardware constants are known, how to preprocess, and how to fit. Every field is optional;
// a rig log in the DESIGN.md section 9 format needs no spec at all.
//
//   identification:
//     model: rig                      # or rigid_axis (the --model flag must agree)
//     constants: {gear_ratio: 50, coulomb_velocity: 0.05}
//     columns:                        # model signal -> log column, with a scale factor
//       q: {column: qm_m}             # signal = scale * column (scale defaults to 1)
//       tau: {column: vir_V, scale: 35.15065188248547}
//     ranges: {q_load: [-10, 10]}     # plausible range of a signal, model units
//     max_jitter: 0.1                 # allowed |dt - median dt| / median dt
//     preprocessing: {cutoff_hz: 100, order: 4, decimation: 10, trim_start: 0, trim_end: 0,
//                     decimation_filter: chebyshev}   # or none (default): see preprocessing.h
//     method: output_error            # or equation_error (the output-error start is always EE)
//     segment_duration: 0.2           # s, multiple-shooting segment length
//     output_error_decimation: 1      # RK4 step of the output error, in log samples
//     loss: {type: huber, scale: 3}   # none, huber, cauchy; scale in units of the noise sigma
//     uncertainty: hac_and_logs       # or hac, white: how the output error's intervals are
//                                     # made (see UncertaintyMethod)
//     parameters: {k_s: {initial: 900, fixed: false, lower: 100, upper: 5000}}
//     parameters: {k_s: {prior: {mean: 4.6e6, sigma: 2.3e6}}}   # a datasheet value (MAP)
//     parameters: {k_d: {prior: {median: 2000, factor: 3}}}     # a scale: log-normal, within a
//                                     # factor 3 at one sigma (positive parameters only)
//     min_fit_percent: 50             # reject a plant whose validation free-run fit is below
//     max_residual_rms: 300           # reject an output-error fit whose residual RMS is above
//                                     # this many of the data's noise sigmas (see below)
//     validation_horizon: 0.5         # s: free runs restarted every 0.5 s (default: one run
//                                     # over the whole log), identification/validation.h
//     max_iterations: 50              # per output-error Ceres solve
//     load_bias: off                  # or estimate: the constant link torque tau_load_bias
//     gravity_sign: non_negative      # or any: g_load of either sign (GravitySign)
//     alignment: auto                 # channel delays: auto, off, or {q_load: 0.0027, ...} (s,
//                                     # positive = the channel lags q_motor)
//     max_samples: 200000             # a longer log is refused up front (--max-samples)
//     shooting_substeps: auto         # or N: RK4 sub-steps of the output error's step
//     starts: {count: 8, factor: 10, seed: 1}   # output error from several starts (StartsSpec)
//     jackknife: {blocks: 5}          # intervals from the fit without each fifth of the logs
//                                     # (JackknifeSpec; off by default)
//
// Model signals: rig t, q_load, q_motor, tau_motor, tau_load (optional); rigid_axis t, q, tau.
// Parameters: rig J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor,
// tau_sensor_offset, q_load_offset (the load encoder's zero against q_motor/eta: measured
// q_load = q_load + q_load_offset), tau_load_bias (a constant link-side torque, N m:
// J_load q_ddot + b_load q_dot + g_load sin q + tau_load_bias = tau_e; the gravity torque at
// q = 0 of a link that does not hang at its encoder's zero, and a direction-independent
// friction torque; `load_bias: off`, the default, holds it at 0: the rig of DESIGN.md hangs
// at q = 0); rigid_axis M, F_v, F_c, offset.
#pragma once

#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace ninatune::identification {

enum class ModelKind { kRig, kRigidAxis };

// "rig" or "rigid_axis".
const char* ModelKindName(ModelKind kind);

struct ColumnMapping {
  std::string column;  // name in the log's header
  double scale = 1.0;  // signal = scale * column value
};

// A prior on a parameter (MAP: one residual in the output error). Gaussian (`prior: {mean,
// sigma}`, parameter units): (p - mean) / sigma. Log-normal (`prior: {median, factor}`, only
// for a parameter that must be positive): log p ~ N(log median, (log factor)^2), "within a
// factor `factor` of `median` at one sigma", the prior for a scale whose order of magnitude is
// all one knows: (log p - log median) / log factor, which, unlike a Gaussian, grows without
// bound as p -> 0.
enum class PriorKind { kGaussian, kLogNormal };

struct PriorSpec {
  double mean = 0.0;   // Gaussian
  double sigma = 1.0;  // Gaussian, > 0
  PriorKind kind = PriorKind::kGaussian;
  double median = 1.0;  // log-normal, > 0
  double factor = 2.0;  // log-normal, > 1

  // The prior's centre: the mean or the median (a start, or what "driven to zero" is
  // measured against).
  double Centre() const { return kind == PriorKind::kGaussian ? mean : median; }
  // The prior's sigma in its own units: parameter units (Gaussian) or log units (log-normal).
  double Sigma() const { return kind == PriorKind::kGaussian ? sigma : std::log(factor); }
  // The prior residual's slope d r / d z at p, z = log p for a log parameter, else z = p.
  double Slope(double p, bool log_parameter) const {
    if (kind == PriorKind::kGaussian) return (log_parameter ? p : 1.0) / sigma;
    return (log_parameter ? 1.0 : 1.0 / p) / std::log(factor);
  }
  // The prior's residual at p (the fit's prior residual block): (p - mean) / sigma or
  // (log p - log median) / log factor; NaN for a log-normal prior at p <= 0.
  double Residual(double p) const {
    if (kind == PriorKind::kGaussian) return (p - mean) / sigma;
    return p > 0.0 ? (std::log(p) - std::log(median)) / std::log(factor) : std::nan("");
  }
  // How much the data narrowed the prior: the posterior sigma over the prior's, in the
  // prior's units (for a log-normal one: sigma / value, the posterior's sigma of log p).
  double PosteriorRatio(double value, double posterior_sigma) const {
    return kind == PriorKind::kGaussian ? posterior_sigma / sigma
                                        : posterior_sigma / value / std::log(factor);
  }
};

struct ParameterSpec {
  std::optional<double> initial;  // overrides the equation-error start
  std::optional<PriorSpec> prior;  // output error only; not with fixed
  bool fixed = false;             // held at `initial` (required when fixed)
  std::optional<double> lower;    // bounds, parameter units
  std::optional<double> upper;
};

// How the equation error's signals are decimated (identification/preprocessing.h): every
// d-th sample of the low-passed signals, or MATLAB's `decimate` (an 8th-order Chebyshev type
// I anti-alias filter, zero phase, then every d-th sample): the IDIM-LS benchmarks' own
// "parallel decimation" of the regressor columns and torques.
enum class DecimationFilter { kNone, kChebyshev };

struct PreprocessingSpec {
  std::optional<double> cutoff_hz;  // zero-phase low-pass cut-off; absent: chosen from data
  int order = 4;                    // Butterworth order (even: cascaded biquads)
  int decimation = 1;               // keep one sample in `decimation` (equation error)
  DecimationFilter decimation_filter = DecimationFilter::kNone;
  double trim_start = 0.0;          // s dropped at the start of every log
  double trim_end = 0.0;            // s dropped at the end
};

enum class LossKind { kNone, kHuber, kCauchy };

// How the output error's intervals are made (identification/output_error.h): the sandwich
// with a HAC (Newey-West, Bartlett) estimate of the scores' long-run covariance, honest when
// the residuals are not white (kHac, `hac`); that and, when the fit has two or more
// estimation logs, the cluster-robust sandwich over the logs, the wider of the two per
// parameter (kHacAndLogs, `hac_and_logs`, the default: with one log it is kHac, byte for
// byte); or the inverse information matrix, which assumes white residuals (kWhite, `white`).
enum class UncertaintyMethod { kHac, kWhite, kHacAndLogs };
const char* UncertaintyMethodName(UncertaintyMethod method);

// Channel delays against q_motor (identification/alignment.h): estimated (auto, the
// default), none (off), or given in s (the channels not given: 0).
enum class AlignmentMode { kAuto, kOff, kGiven };

// The rig's constant link torque tau_load_bias: held at 0 (kOff, the default: the rig of
// DESIGN.md hangs at its encoder's zero) or estimated (kEstimate: an arm axis whose encoder
// zero is not where it hangs, e.g. reports/kuka/). HoldSwitchedOffParameters puts
// {initial: 0, fixed: true} into `parameters` for kOff.
enum class LoadBias { kOff, kEstimate };

// The sign of the rig's g_load. kNonNegative (the default): the rig of DESIGN.md, which hangs
// at its encoder's zero, g_load = m g r >= 0, fitted as log g_load. kAny: an arm axis whose
// gravity zero is not the encoder's: g sin(q - q_h) = g cos(q_h) sin q - g sin(q_h) cos q,
// whose second term tau_load_bias takes to first order (cos q near 1: `load_bias:
// estimate`), so g_load = g cos(q_h), negative when the link at q = 0 is above its pivot's
// horizontal (reports/kuka/README.md: the rigid torque balance puts it below 0 on four of
// the six KUKA recordings, and its interval holds 0 on all six); fitted linearly, with no
// floor and no at-zero hold, as an offset, but drawn by several starts (multi_start.h).
enum class GravitySign { kNonNegative, kAny };

// Several starts of the output error (identification/multi_start.h): the usual start
// (OutputErrorStart) and count - 1 more, each free positive parameter's drawn log-uniformly
// within `factor` of its usual start, and g_load under gravity_sign: any (drawn_signed)
// uniformly within (factor - 1) |start| of it (the offsets keep theirs), from `seed`. count 1,
// the default: the one fit, as without the key.
struct StartsSpec {
  int count = 1;
  double factor = 10.0;  // > 1
  int seed = 1;
};

// The delete-one-block jackknife of the output error (identification/jackknife.h): the
// estimation logs, end to end, cut into `blocks` blocks of equal sample count, the fit
// repeated `blocks` times with one block left out, the intervals widened to the jackknife's. 0, the default: off (a given
// count is 2 to 50).
struct JackknifeSpec {
  int blocks = 0;
};

struct ExperimentSpec {
  std::string source;                      // spec file, "" when none was given
  std::optional<ModelKind> model;
  std::map<std::string, double> constants;  // gear_ratio, coulomb_velocity
  std::map<std::string, ColumnMapping> columns;
  std::map<std::string, std::pair<double, double>> ranges;
  double max_jitter = 0.1;
  PreprocessingSpec preprocessing;
  bool output_error = true;
  double segment_duration = 0.2;  // s
  int output_error_decimation = 1;  // RK4 step and residual spacing, in log samples
  LossKind loss = LossKind::kNone;
  double loss_scale = 3.0;
  UncertaintyMethod uncertainty = UncertaintyMethod::kHacAndLogs;
  std::map<std::string, ParameterSpec> parameters;
  // A plant whose free-run fit of a position channel is below this is rejected.
  double min_fit_percent = 50.0;
  // An output-error fit whose residual RMS (in the data's noise levels, OutputErrorResult::
  // residual_rms_sigma) is above this is rejected: it does not explain its log. At least 1.
  // The default from the measured fits (reports/kuka/README.md, "Residual RMS"): synthetic
  // logs, with and without unmodelled effects and sensor defects, 0.57-1.3; every converged
  // fit of the KUKA recordings but axis 3 C, 143-262 (the plants of axis 2 A 178-192); axis
  // 3 C 369-456 with every spec; a synthetic rig fit with k_s fixed at 0.35x its truth 540.
  // 300 keeps every plant the KUKA report trusts (1.56x margin) and rejects axis 3 C.
  double max_residual_rms = 300.0;
  // s; 0 (the default when the key is absent; a given value must be positive): the validation
  // free run goes over the whole log; > 0: restarted every horizon from the filtered state
  // (closed-loop logs of an axis without restoring force).
  double validation_horizon = 0.0;
  int validation_horizon_line = 0;  // its line in the spec, for the check against the logs' period
  int max_iterations = 50;  // per Ceres solve of the output error
  AlignmentMode alignment = AlignmentMode::kAuto;
  LoadBias load_bias = LoadBias::kOff;
  GravitySign gravity_sign = GravitySign::kNonNegative;
  std::map<std::string, double> given_delays;  // s, for kGiven
  // A log with more rows than this is refused before any fitting (a 60 s, 1 kHz log has
  // 60,000; identification needs no more): decimate the log or raise the limit.
  int max_samples = 200000;
  // RK4 sub-steps per output-error step (output_error.h): 0 = auto (chosen from the start
  // values so that the step is stable in the Coulomb band; 1 wherever one step is stable).
  int shooting_substeps = 0;
  StartsSpec starts;
  JackknifeSpec jackknife;
  // The line of a key checked against the logs ("preprocessing.cutoff_hz",
  // "alignment.q_load", "max_samples", "columns.tau_motor.scale"), and the command-line flag
  // that overrode a key.
  std::map<std::string, int> key_lines;
  std::map<std::string, std::string> key_flags;
};

// "<file>:<line>: 'identification.<key>'" parts of a message about `key` (or the flag that
// set it): the file, the line and the key to name in a core::InputError.
struct SpecKeyLocation {
  std::string file;
  int line = 0;
  std::string key;
};
SpecKeyLocation LocateSpecKey(const ExperimentSpec& spec, const std::string& key);

// Reads and validates a spec. Throws core::InputError (file, line, key).
ExperimentSpec LoadExperimentSpec(const std::string& path);
ExperimentSpec ParseExperimentSpec(const std::string& text, const std::string& source_name);

// Holds the parameters of model terms the spec switches off (`load_bias: off`: tau_load_bias
// fixed at 0) in spec->parameters; the fits then see them as any fixed parameter.
void HoldSwitchedOffParameters(ModelKind kind, ExperimentSpec* spec);

// The sign a model parameter must have (and so its `initial`, `lower` and `upper` in a spec;
// an `upper` must be > 0 also for kNonNegative), under the spec's `gravity_sign` (g_load's:
// kNonNegative or kAny; the other parameters' do not depend on it). Agrees with
// models::ValidityProblems, which takes g_load of either sign.
enum class ParameterSign { kAny, kPositive, kNonNegative };
ParameterSign RequiredSign(ModelKind kind, GravitySign gravity, const std::string& name);

// One row of a model's parameter table (ParameterNames order): the sign the parameter must
// have, the smallest output-error start, and whether the output error fits its logarithm
// (p = exp(z): the positive parameters, which stay positive in every step; the offsets
// of either sign are fitted linearly).
struct ParameterInfo {
  std::string name;
  ParameterSign sign = ParameterSign::kAny;
  double start_floor = 0.0;  // parameter units; 0 for the offsets (no floor)
  bool log_scaled = false;
  // A parameter of either sign that several starts draw (multi_start.h: linearly, within
  // (factor - 1) |start| of its start): g_load under gravity_sign: any, whose sign is the
  // question. The offsets are not drawn.
  bool drawn_signed = false;
};
// `gravity`: the spec's gravity_sign (g_load's row; the rigid axis has no gravity term).
const std::vector<ParameterInfo>& ParameterTable(ModelKind kind, GravitySign gravity);

// The model's signal names (required first, then optional) and parameter names.
std::vector<std::string> RequiredSignals(ModelKind kind);
std::vector<std::string> OptionalSignals(ModelKind kind);
std::vector<std::string> ParameterNames(ModelKind kind);

}  // namespace ninatune::identification
