#include "identification/identify.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <utility>

#include "identification/alignment.h"
#include "identification/fit_gates.h"
#include "identification/identifiability.h"
#include "identification/message_text.h"
#include "identification/multi_start.h"
#include "identification/identification_yaml.h"
#include "identification/shooting_substeps.h"
#include "identification/spec_log_checks.h"
#include "src/core/input_error.h"
#include "src/io/yaml_reader.h"
#include "src/models/plant.h"

namespace ninatune::identification {
namespace {

void ApplyOverrides(const IdentifyOptions& o, ExperimentSpec* spec) {
  if (o.output_error_max_iterations) spec->max_iterations = *o.output_error_max_iterations;
  if (o.segment_duration) spec->segment_duration = *o.segment_duration;
  if (o.cutoff_hz) {
    spec->preprocessing.cutoff_hz = *o.cutoff_hz;
    spec->key_flags["preprocessing.cutoff_hz"] = "--cutoff-hz";
  }
  if (o.max_samples) {
    spec->max_samples = *o.max_samples;
    spec->key_flags["max_samples"] = "--max-samples";
  }
  if (o.decimation) spec->preprocessing.decimation = *o.decimation;
  if (o.output_error_decimation) spec->output_error_decimation = *o.output_error_decimation;
  if (o.min_fit_percent) spec->min_fit_percent = *o.min_fit_percent;
  if (o.max_residual_rms) spec->max_residual_rms = *o.max_residual_rms;
  if (o.starts) {
    spec->starts.count = *o.starts;
    spec->key_flags["starts"] = "--starts";
  }
  if (o.start_seed) spec->starts.seed = *o.start_seed;
  if (o.jackknife_blocks) {
    spec->jackknife.blocks = *o.jackknife_blocks;
    spec->key_flags["jackknife"] = "--jackknife";
  }
}

// The logs of one identification as its steps hand them on.
struct IdentifyLogs {
  std::vector<ExperimentLog> estimation, validation;  // channel delays undone once aligned
  PreprocessingSpec pre;  // the spec's, with the first estimation log's cut-off
  PreprocessingSpec undecimated;  // `pre` without decimation: shooting starts, validation
  std::vector<PreprocessedLog> filtered;  // the estimation logs under `undecimated`
  // The validation logs under `pre`, for the torque checks and, while no channel delay has
  // changed the logs, for the validation (empty once one has).
  std::vector<PreprocessedLog> validation_filtered;
};

std::map<std::string, double> FixedValues(const ExperimentSpec& spec) {
  std::map<std::string, double> fixed;
  for (const auto& [name, p] : spec.parameters) {
    if (p.fixed) fixed[name] = *p.initial;
  }
  return fixed;
}

// Loading and checking: the spec (with the command line's overrides), every log, the known
// constants, the unit and frame checks, and the validation horizon against every log's period.
IdentifyLogs LoadAndCheckLogs(const IdentifyOptions& options, IdentifyResult* result) {
  if (options.logs.empty()) throw core::InputError("--log", 0, "", "give at least one --log");
  if (options.spec_path) result->spec = LoadExperimentSpec(*options.spec_path);
  ApplyOverrides(options, &result->spec);
  HoldSwitchedOffParameters(options.model, &result->spec);
  const ExperimentSpec& spec = result->spec;
  const ModelKind kind = options.model;
  if (spec.model && *spec.model != kind) {
    const SpecKeyLocation at = LocateSpecKey(spec, "model");
    throw core::InputError(at.file, at.line, at.key,
                           fmt::format("the spec is for the {} model, --model says {}",
                                       ModelKindName(*spec.model), ModelKindName(kind)));
  }
  // A spec without `model:` read its rig-only keys as the rig's (experiment_spec.cc).
  if (kind != ModelKind::kRig && (spec.load_bias != LoadBias::kOff || spec.gravity_sign != GravitySign::kNonNegative)) {
    const std::string key = spec.load_bias != LoadBias::kOff ? "load_bias" : "gravity_sign";
    const SpecKeyLocation at = LocateSpecKey(spec, key);
    throw core::InputError(
        at.file, at.line, at.key,
        fmt::format("{} is for the rig model only; --model says {}", key, ModelKindName(kind)));
  }
  IdentifyLogs logs;
  for (const std::string& path : options.logs) {
    logs.estimation.push_back(LoadExperimentLog(path, kind, spec));
  }
  for (const std::string& path : options.validation_logs) {
    logs.validation.push_back(LoadExperimentLog(path, kind, spec));
  }
  std::vector<ExperimentLog> all = logs.estimation;
  all.insert(all.end(), logs.validation.begin(), logs.validation.end());
  result->constants = ResolveConstants(kind, all, spec, options.gear_ratio);
  CheckSpecAgainstLogs(spec, all);
  for (const ExperimentLog& log : all) CheckUnitsAndFrame(kind, log, result->constants, spec);
  for (const ExperimentLog& log : all) {
    // The free-run windows are whole samples, at least two.
    if (spec.validation_horizon > 0.0 && spec.validation_horizon < 2.0 * log.sample_time) {
      throw core::InputError(
          spec.source, spec.validation_horizon_line, "identification.validation_horizon",
          fmt::format("expected at least two sample periods of {} ({:.6g} s), found {} s",
                      log.source, 2.0 * log.sample_time, Num(spec.validation_horizon)));
    }
  }
  return logs;
}

// Preprocessing: one cut-off for all logs (the first log's, unless the spec gives one), so
// that every log is filtered alike; the excitation warnings of every estimation log.
void PreprocessEstimationLogs(ModelKind kind, IdentifyLogs* logs, IdentifyResult* result) {
  logs->pre = result->spec.preprocessing;
  for (const ExperimentLog& log : logs->estimation) {
    result->preprocessed.push_back(Preprocess(log, kind, logs->pre, result->constants));
    if (!logs->pre.cutoff_hz) logs->pre.cutoff_hz = result->preprocessed.front().cutoff_hz;
    for (const std::string& w :
         ExcitationWarnings(kind, result->preprocessed.back(), result->constants)) {
      result->warnings.push_back(w);
    }
  }
  result->preprocessed.front().cutoff_from_data = !result->spec.preprocessing.cutoff_hz.has_value();
  for (const ExperimentLog& log : logs->validation) {
    logs->validation_filtered.push_back(Preprocess(log, kind, logs->pre, result->constants));
  }
  CheckTorqueChannels(kind, result->spec, result->constants, logs->estimation, result->preprocessed,
                      logs->validation, logs->validation_filtered, &result->warnings);
}

// The method: the command line's, else the spec's. A prior acts in the output error only.
// The output error needs a free parameter: besides the spec's fixed ones, it holds the rig's
// tau_sensor_offset when a log has no tau_load column (output_error.cc).
void ChooseMethod(const IdentifyOptions& options, const IdentifyLogs& logs,
                  IdentifyResult* result) {
  const ExperimentSpec& spec = result->spec;
  result->output_error_used = options.output_error.value_or(spec.output_error);
  if (result->output_error_used) {
    CheckMethodSettings(spec, options.model, true);
    std::map<std::string, double> fixed = FixedValues(spec);
    const bool sensor_logged = std::all_of(logs.estimation.begin(), logs.estimation.end(),
                                           [](const ExperimentLog& l) { return l.has("tau_load"); });
    const bool offset_held = options.model == ModelKind::kRig && !sensor_logged;
    if (offset_held) fixed.emplace("tau_sensor_offset", 0.0);
    if (fixed.size() < ParameterNames(options.model).size()) return;
    const SpecKeyLocation at = LocateSpecKey(spec, "parameters");
    throw core::InputError(at.file, at.line, at.key,
                           fmt::format("every parameter is fixed{}, so the output error has "
                                       "nothing to fit; free one, or check the fixed plant "
                                       "against the logs with --method equation_error",
                                       offset_held ? " (tau_sensor_offset is held: the logs "
                                                     "have no tau_load column)"
                                                   : ""));
  }
  CheckMethodSettings(spec, options.model, false);
}


// A no_excitation fault when no estimation log moves: nothing can be fitted then.
void CheckExcitation(ModelKind kind, IdentifyResult* result) {
  std::vector<std::string> still;
  for (const PreprocessedLog& p : result->preprocessed) {
    if (std::string why = MotionProblem(kind, p); !why.empty()) still.push_back(std::move(why));
  }
  if (still.size() < result->preprocessed.size()) return;
  result->faults.push_back(
      {FaultKind::kNoExcitation, {},
       fmt::format("no parameter can be identified: no estimation log moves ({}); record a "
                   "log with excitation (a multisine or chirp torque on top of the drive's "
                   "set point, as `ninatune synth-log` simulates)",
                   fmt::join(still, "; "))});
}

// Channel delays (alignment.h): resolved from the spec (estimated by default), then undone
// in every log; the equation-error logs are preprocessed again when a delay is not 0.
void AlignChannels(ModelKind kind, IdentifyLogs* logs, IdentifyResult* r) {
  const ExperimentSpec& spec = r->spec;
  const std::vector<std::string> channels = AlignedChannels(kind, logs->estimation);
  if (channels.empty()) return;
  if (spec.alignment == AlignmentMode::kAuto) {
    r->delays = EstimateDelays(kind, logs->estimation, r->constants, logs->pre, FixedValues(spec),
                               spec.gravity_sign);
  } else {
    for (const std::string& c : channels) {
      const auto it = spec.given_delays.find(c);
      ChannelDelay d;
      d.channel = c;
      d.seconds = it == spec.given_delays.end() ? 0.0 : it->second;
      d.origin = spec.alignment == AlignmentMode::kOff ? "off" : "spec";
      r->delays.push_back(d);
    }
  }
  for (const ChannelDelay& d : r->delays) {
    if (!d.at_limit) continue;
    r->warnings.push_back(fmt::format(
        "the delay of {} is not resolved: its estimate ({:.3g} ms, {}) is at the end of the "
        "search range of +-8 samples, so model error rather than timing decides it; not "
        "applied (give it in the spec: identification.alignment: {{{}: <s>}})",
        d.channel, 1e3 * d.estimated, d.method, d.channel));
  }
  const bool any = std::any_of(r->delays.begin(), r->delays.end(),
                               [](const ChannelDelay& d) { return d.seconds != 0.0; });
  if (!any) return;
  for (ExperimentLog& log : logs->estimation) log = AdvanceChannels(log, r->delays);
  for (ExperimentLog& log : logs->validation) log = AdvanceChannels(log, r->delays);
  logs->validation_filtered.clear();  // of the logs before the delays were undone
  const double joint_mode = r->preprocessed.front().joint_mode_hz;
  r->preprocessed.clear();
  for (const ExperimentLog& log : logs->estimation) {
    r->preprocessed.push_back(Preprocess(log, kind, logs->pre, r->constants));
  }
  r->preprocessed.front().cutoff_from_data = !spec.preprocessing.cutoff_hz.has_value();
  r->preprocessed.front().joint_mode_hz = joint_mode;
}

// The estimation logs filtered without decimation (the shooting starts, the validation) and,
// for the rig, the spring deflection against the load encoder's resolution.
void FilterForShooting(ModelKind kind, IdentifyLogs* logs, IdentifyResult* result) {
  logs->undecimated = logs->pre;
  logs->undecimated.decimation = 1;
  for (const ExperimentLog& log : logs->estimation) {
    logs->filtered.push_back(Preprocess(log, kind, logs->undecimated, result->constants));
  }
  if (kind == ModelKind::kRig) CheckSpringVisible(logs->estimation, logs->filtered, result);
}

// The equation error's outcomes when it is the method: a not_identifiable fault per
// deficiency, a warning per parameter held at 0, and a not_physical fault for a positive
// parameter at or below 0 (unless a deficiency already explains the values).
void AddEquationErrorFaults(std::size_t num_logs, IdentifyResult* result) {
  const EquationErrorResult& ee = result->equation_error;
  for (const RankDeficiency& d : ee.rank_deficiencies) {
    result->faults.push_back(NotIdentifiableFault(d, num_logs));
  }
  for (const std::string& name : ee.at_bound) {
    result->warnings.push_back(fmt::format(
        "the equation error put {} below 0: held at 0, its lower limit (no interval)", name));
  }
  // A rank-deficient fit's values are meaningless: its not_identifiable faults say why.
  if (!ee.rank_deficiencies.empty() || ee.not_positive.empty()) return;
  result->faults.push_back(
      {FaultKind::kNotPhysical, ee.not_positive,
       fmt::format("the equation error gives {} <= 0, which no rig has (the log does not "
                   "show {}: too short, too little excitation, or a unit or delay problem); "
                   "use --method output_error (positive by construction), record a longer "
                   "log with excitation, or fix the parameter in the spec",
                   JoinNames(ee.not_positive), ee.not_positive.size() == 1 ? "it" : "them")});
}

// The equation error, with the torque sensor when every log has it (and then without it, for
// comparison). Under the output error its deficiencies are warnings (the output error
// decides); as the method, its outcomes are faults (AddEquationErrorFaults).
void RunEquationError(ModelKind kind, const IdentifyLogs& logs, IdentifyResult* result) {
  const std::map<std::string, double> fixed = FixedValues(result->spec);
  bool have_sensor = kind == ModelKind::kRig;
  for (const ExperimentLog& log : logs.estimation) have_sensor = have_sensor && log.has("tau_load");
  result->equation_error = FitEquationError(result->preprocessed, kind, result->constants,
                                            TorqueSensorRows::kUse, fixed, result->spec.gravity_sign);
  if (have_sensor) {
    result->equation_error_without_sensor =
        FitEquationError(result->preprocessed, kind, result->constants, TorqueSensorRows::kIgnore, fixed,
                         result->spec.gravity_sign);
  }
  if (!result->output_error_used) {
    AddEquationErrorFaults(logs.estimation.size(), result);
    return;
  }
  for (const RankDeficiency& d : result->equation_error.rank_deficiencies) {
    result->warnings.push_back(
        fmt::format("the equation-error start cannot separate {}: {}; the output error decides",
                    JoinNames(d.parameters), d.reason));
  }
}

// The output error's start of every parameter: the spec's `initial`, else the equation
// error's value (the prior's mean where the equation error cannot give one: deficient, not
// finite or not positive), at least the table's floor for a positive parameter, within the
// spec's bounds; a fixed parameter exactly at its given value.
std::vector<ParameterStart> OutputErrorStart(ModelKind kind, const ExperimentSpec& spec,
                                             const EquationErrorResult& ee) {
  const std::vector<std::string> names = ParameterNames(kind);
  const std::vector<ParameterInfo>& table = ParameterTable(kind, spec.gravity_sign);
  std::vector<ParameterStart> start(names.size());
  for (std::size_t j = 0; j < names.size(); ++j) {
    // The offsets (either sign) have no floor; the positive parameters start at least at
    // their table floor.
    const bool offset = table[j].sign == ParameterSign::kAny;
    const double floor = table[j].start_floor;
    double v = ee.values[j];
    const auto it = spec.parameters.find(names[j]);
    if (it != spec.parameters.end()) {
      if (it->second.initial) v = *it->second.initial;
      start[j].fixed = it->second.fixed;
      start[j].lower = it->second.lower;
      start[j].upper = it->second.upper;
    }
    if (start[j].fixed) {  // exactly the spec's value, no floor
      start[j].value = v;
      continue;
    }
    if (it != spec.parameters.end() && it->second.prior) {
      start[j].prior = it->second.prior;
      // A start the equation error cannot give (deficient, not positive) is the prior's mean
      // (or median).
      const bool deficient = std::any_of(
          ee.rank_deficiencies.begin(), ee.rank_deficiencies.end(), [&](const RankDeficiency& d) {
            return std::find(d.parameters.begin(), d.parameters.end(), names[j]) !=
                   d.parameters.end();
          });
      if (!it->second.initial && (deficient || !std::isfinite(v) || (!offset && !(v > floor)))) {
        v = it->second.prior->Centre();
      }
    }
    if (!offset && !(v > floor)) start[j].below_floor = std::exchange(v, floor);
    if (!std::isfinite(v)) v = offset ? 0.0 : floor;
    if (start[j].lower && v < *start[j].lower) v = *start[j].lower;
    if (start[j].upper && v > *start[j].upper) v = *start[j].upper;
    start[j].value = v;
  }
  return start;
}

// The spring below the encoder's resolution: its priors decide k_s and/or k_d whatever the
// (numerical) rank says; listed once, first among the output error's decided_by_prior.
void ListSpringDecidedByPrior(IdentifyResult* result) {
  if (!result->spring_decided_by_prior) return;
  const std::vector<std::string>& listed = result->spring_decided_by_prior->parameters;
  std::vector<RankDeficiency>& decided = result->output_error.decided_by_prior;
  for (RankDeficiency& d : decided) {
    std::erase_if(d.parameters, [&](const std::string& n) {
      return std::find(listed.begin(), listed.end(), n) != listed.end();
    });
  }
  std::erase_if(decided, [](const RankDeficiency& d) { return d.parameters.empty(); });
  // A spring parameter the fit drove to zero is a fault (output_error_covariance.cc), whatever
  // its prior: not listed as decided by it.
  RankDeficiency spring = *result->spring_decided_by_prior;
  const std::vector<std::string>& at_zero = result->output_error.at_zero;
  std::erase_if(spring.parameters, [&](const std::string& n) {
    return std::find(at_zero.begin(), at_zero.end(), n) != at_zero.end();
  });
  if (!spring.parameters.empty()) decided.insert(decided.begin(), std::move(spring));
}

// The output error's options from the spec (substeps: the spec's, 0 for auto).
OutputErrorOptions OutputErrorOptionsOf(const ExperimentSpec& spec, int num_threads) {
  OutputErrorOptions oe;
  oe.segment_duration = spec.segment_duration;
  oe.decimation = spec.output_error_decimation;
  oe.loss = spec.loss;
  oe.loss_scale = spec.loss_scale;
  oe.num_threads = num_threads;
  oe.max_iterations = spec.max_iterations;
  oe.uncertainty = spec.uncertainty;
  oe.substeps = spec.shooting_substeps;
  oe.gravity_sign = spec.gravity_sign;
  return oe;
}

// The RK4 sub-steps of the output error, decided from `start` when the spec says auto.
int ShootingSubstepsFor(ModelKind kind, const IdentifyLogs& logs, const IdentifyResult& result,
                        const std::vector<ParameterStart>& start) {
  const ExperimentSpec& spec = result.spec;
  return DecideShootingSubsteps(kind, spec, logs.estimation, result.constants, start,
                                OutputErrorOptionsOf(spec, 1));
}

// The output error from `start` with `substeps`, its faults (AddOutputErrorFaults) and its
// warnings (what a prior decides, what the fit drove to zero); its estimates are the result's.
void RunOutputError(const IdentifyOptions& options, const IdentifyLogs& logs,
                    const std::vector<ParameterStart>& start, int substeps,
                    IdentifyResult* result) {
  const ModelKind kind = options.model;
  OutputErrorOptions oe = OutputErrorOptionsOf(result->spec, options.num_threads);
  oe.substeps = substeps;
  result->output_error = FitOutputError(kind, logs.estimation, logs.filtered, result->constants, start, oe);
  OutputErrorResult& fit = result->output_error;
  if (kind == ModelKind::kRig) {
    const double eta = result->constants.gear_ratio;
    AddDeflectionNotes(logs.estimation, logs.filtered, eta, &fit.rank_deficiencies);
    AddDeflectionNotes(logs.estimation, logs.filtered, eta, &fit.decided_by_prior);
  }
  ListSpringDecidedByPrior(result);
  result->parameters = fit.parameters;
  const std::size_t num_logs = logs.estimation.size();
  AddOutputErrorFaults(fit, num_logs, &result->faults);
  for (const RankDeficiency& d : fit.decided_by_prior) {
    result->warnings.push_back(fmt::format("{} {} not identifiable from {}: {}",
                                           JoinNames(d.parameters),
                                           d.parameters.size() == 1 ? "is" : "are",
                                           num_logs == 1 ? "this log" : "these logs", d.reason));
  }
  for (const std::string& name : fit.at_zero) {
    result->warnings.push_back(fmt::format(
        "the fit drove {} to zero, its lower limit: the data put it at 0 (no interval)", name));
  }
}

// The final values in ParameterNames(kind) order.
std::vector<double> FinalValues(ModelKind kind, const IdentifyResult& result) {
  std::vector<double> values(ParameterNames(kind).size());
  for (std::size_t j = 0; j < values.size(); ++j) values[j] = result.parameters[j].value;
  return values;
}

// A non_finite_model fault for every validation channel (estimation and held-out logs) whose
// simulation leaves the finite numbers, at its first such sample; one per log.
void AddNonFiniteSimulationFaults(IdentifyResult* result) {
  for (const auto* set : {&result->estimation_fit, &result->validation}) {
    for (const ValidationResult& v : *set) {
      for (const ChannelValidation& c : v.channels) {
        const auto bad = std::find_if(c.simulated.begin(), c.simulated.end(),
                                      [](double x) { return !std::isfinite(x); });
        if (bad == c.simulated.end()) continue;
        const std::size_t at = static_cast<std::size_t>(bad - c.simulated.begin());
        result->faults.push_back(
            {FaultKind::kNonFiniteModel, {},
             fmt::format("the identified model's simulation of {} is not finite from t = {:.4g} s "
                         "on ({}): the estimates do not describe a stable plant{}",
                         v.source, at < v.time.size() ? v.time[at] : 0.0, c.name,
                         UnstableFreeRunHint(*result))});
        break;
      }
    }
  }
}

// Validation and the acceptance gate: the free-run fit of the identified model on every
// estimation and held-out log (the rig from the undecimated filtered state), the model's own
// faults (non-finite simulation, not a physical rig), then, when there are none, the fit
// against min_fit_percent (CheckValidationFit) and the residual RMS against
// max_residual_rms (CheckResidualRms).
void ValidateEstimates(ModelKind kind, const IdentifyLogs& logs, const std::vector<double>& values,
                       IdentifyResult* result) {
  const ExperimentSpec& spec = result->spec;
  auto substeps = [&](const ExperimentLog& log) {  // the fit's, so the fit % is the fitted model's
    return result->output_error_used ? result->output_error.substeps
                                     : ValidationSubsteps(kind, spec.shooting_substeps,
                                                          result->constants, values, log.sample_time);
  };
  for (std::size_t l = 0; l < logs.estimation.size(); ++l) {
    result->estimation_fit.push_back(
        Validate(kind, logs.estimation[l],
                 kind == ModelKind::kRig ? logs.filtered[l] : result->preprocessed[l],
                 result->constants, values, spec.validation_horizon,
                 substeps(logs.estimation[l])));
  }
  const PreprocessingSpec& validation_pre = kind == ModelKind::kRig ? logs.undecimated : logs.pre;
  // The torque checks' preprocessing is this one when no delay changed the logs and
  // `undecimated` is `pre` (decimation 1, the default): reused, the same bytes.
  const bool reuse = !logs.validation_filtered.empty() &&
                     (kind != ModelKind::kRig || logs.pre.decimation == 1);
  for (std::size_t l = 0; l < logs.validation.size(); ++l) {
    const ExperimentLog& log = logs.validation[l];
    const PreprocessedLog filtered_now =
        reuse ? PreprocessedLog{} : Preprocess(log, kind, validation_pre, result->constants);
    result->validation.push_back(Validate(kind, log, reuse ? logs.validation_filtered[l] : filtered_now,
                                          result->constants, values, spec.validation_horizon,
                                          substeps(log)));
  }
  AddNonFiniteSimulationFaults(result);
  if (kind == ModelKind::kRig) {
    const auto problems =
        models::ValidityProblems(models::RigParameters<double>::FromArray(values.data()));
    if (!problems.empty()) {
      result->faults.push_back(
          {FaultKind::kNotPhysical, {},
           fmt::format("the estimates are not a physical rig ({}); check the spec's fixed "
                       "values and bounds",
                       fmt::join(problems, "; "))});
    }
  }
  if (!result->faults.empty()) return;
  CheckValidationFit(result);
  CheckResidualRms(result);
}

// The plant file: the model of the final values, the 1-sigma of every identified plant
// parameter, their covariance (symmetrised) when every plant parameter has one, and the
// identification block (identification_yaml.h) written through the one YAML writer.
io::PlantFile PlantFromEstimates(const IdentifyOptions& options, const IdentifyResult& result,
                                 const std::vector<double>& values, double log_sample_time) {
  const ModelKind kind = options.model;
  io::PlantFile plant;
  if (kind == ModelKind::kRig) {
    const models::RigParameters<double> p = models::RigParameters<double>::FromArray(values.data());
    plant.model = models::FlexibleJointRig<double>(
        p, models::RigConstants{result.constants.gear_ratio, result.constants.coulomb_velocity});
  } else {
    plant.model =
        models::RigidAxis<double>(models::RigidAxisParameters<double>::FromArray(values.data()),
                                  result.constants.coulomb_velocity);
  }
  const std::size_t plant_size = kind == ModelKind::kRig ? 8 : 4;
  for (std::size_t j = 0; j < plant_size; ++j) {
    const ParameterEstimate& e = result.parameters[j];
    if (!e.fixed && e.identifiable && std::isfinite(e.sigma)) plant.uncertainty[e.name] = e.sigma;
  }
  bool covariance_ok = result.output_error_used && !result.output_error.covariance.empty();
  for (std::size_t j = 0; covariance_ok && j < plant_size; ++j) {
    covariance_ok = result.parameters[j].identifiable;
  }
  if (covariance_ok) {
    const std::vector<std::vector<double>>& c = result.output_error.covariance;
    plant.covariance.assign(plant_size, std::vector<double>(plant_size));
    for (std::size_t a = 0; a < plant_size; ++a) {
      for (std::size_t b = 0; b < plant_size; ++b)
        plant.covariance[a][b] = 0.5 * (c[a][b] + c[b][a]);
    }
  }
  plant.identification_yaml = IdentificationYaml(options, result, log_sample_time);
  return plant;
}

// The output error from `start` and, without a fault, the validation and its gates.
void FitAndValidate(const IdentifyOptions& options, const IdentifyLogs& logs,
                    const std::vector<ParameterStart>& start, int substeps, IdentifyResult* result) {
  RunOutputError(options, logs, start, substeps, result);
  if (!result->faults.empty()) return;
  ValidateEstimates(options.model, logs, FinalValues(options.model, *result), result);
}

// The output error from several starts (multi_start.h), each fitted and validated on its
// own copy of the result, `options.start_threads` at a time (one Ceres thread each: the same
// bytes at any count); the best passing start is the result (start 0 when none passes), its
// intervals widened to the hull over the starts the data do not reject.
void RunStarts(const IdentifyOptions& options, const IdentifyLogs& logs,
               const std::vector<ParameterStart>& base, int substeps, IdentifyResult* result) {
  const std::vector<std::vector<ParameterStart>> starts =
      DrawStarts(base, ParameterTable(options.model, result->spec.gravity_sign), result->spec.starts);
  std::vector<IdentifyResult> fits(starts.size());  // without the (common) preprocessed logs
  IdentifyOptions one = options;
  one.num_threads = 1;
  ForEachStart(starts.size(), options.start_threads, [&](std::size_t i) {
    IdentifyResult fit = *result;
    FitAndValidate(one, logs, starts[i], substeps, &fit);
    fit.preprocessed = {};
    fits[i] = std::move(fit);
    return fits[i].faults.empty() ? "plant" : FaultKindName(fits[i].faults.front().kind);
  });
  std::vector<StartOutcome> outcomes;
  for (const IdentifyResult& f : fits) outcomes.push_back(OutcomeOf(f.faults, f.parameters, f.output_error));
  StartsDecision decision = DecideStarts(outcomes, base);
  std::vector<PreprocessedLog> preprocessed = std::move(result->preprocessed);
  *result = std::move(fits[decision.best >= 0 ? decision.best : 0]);
  result->preprocessed = std::move(preprocessed);
  if (decision.best >= 0) {
    WidenToStartSet(outcomes, ParameterTable(options.model, result->spec.gravity_sign), &decision, &result->parameters,
                    &result->output_error.covariance);
    result->output_error.parameters = result->parameters;
  }
  result->starts = std::move(decision);
}

// The jackknife (jackknife.h) from the estimates: its K fits, the intervals widened to its
// own, and a fault when a fit did not converge or an interval is not finite.
void RunJackknifeFits(const IdentifyOptions& options, const IdentifyLogs& logs,
                      std::vector<ParameterStart> start, IdentifyResult* result) {
  const std::vector<ParameterInfo>& table = ParameterTable(options.model, result->spec.gravity_sign);
  for (std::size_t k = 0; k < start.size(); ++k) {
    start[k].fixed = start[k].fixed || result->parameters[k].fixed;  // as the fit held it
    if (start[k].fixed) continue;
    // A parameter the fit drove to zero starts at its floor (z = log p must be finite).
    const ParameterEstimate& e = result->parameters[k];
    const bool zero = table[k].log_scaled && (e.at_zero || !(e.value > 0.0));
    start[k].value = zero ? std::max(e.value, table[k].start_floor) : e.value;
    start[k].below_floor.reset();
  }
  OutputErrorOptions oe = OutputErrorOptionsOf(result->spec, 1);
  oe.substeps = result->output_error.substeps;
  oe.first_noise_sigma = result->output_error.data_noise_sigma;
  const int blocks = result->spec.jackknife.blocks;
  // The fit's channels: a channel it did not use (tau_load, absent from some log) stays out
  // of every part, even of those whose logs all have it.
  std::vector<ExperimentLog> estimation = logs.estimation;
  const OutputErrorResult& fit = result->output_error;
  for (std::size_t c = 0; c < fit.channels.size() && c < fit.channel_logged.size(); ++c) {
    if (fit.channel_logged[c]) continue;
    for (ExperimentLog& log : estimation) log.signals.erase(fit.channels[c]);
  }
  JackknifeResult& jack = result->jackknife.emplace(RunJackknife(
      options.model, estimation, logs.filtered, result->constants, start, oe, blocks,
      options.start_threads));
  for (std::size_t j = 0; j < jack.outcomes.size(); ++j) {
    if (jack.status[j] == FitStatus::kConverged) continue;
    const bool failed = jack.status[j] == FitStatus::kFailed;
    result->faults.push_back({failed ? FaultKind::kFitFailed : FaultKind::kNoConvergence, {},
                              fmt::format("the jackknife has no interval: its fit without block "
                                          "{} of {} {} ({}); the fit without the jackknife stands "
                                          "alone (drop identification.jackknife), or raise "
                                          "identification.max_iterations (--max-iterations) or "
                                          "use fewer blocks",
                                          j + 1, blocks, failed ? "failed" : "did not converge",
                                          jack.outcomes[j])});
  }
  WidenToJackknife(table, &jack, &result->parameters,
                   &result->output_error.covariance);
  result->output_error.parameters = result->parameters;
  for (std::string& w : UndeterminedWarnings(table, jack, result->parameters)) {
    result->warnings.push_back(std::move(w));
  }
  if (jack.unbounded.empty()) return;
  result->faults.push_back({FaultKind::kNotIdentifiable, jack.unbounded,
                            fmt::format("the jackknife's interval of {} is not finite: the fits "
                                        "without one block each do not bound it",
                                        JoinNames(jack.unbounded))});
}

// The final method's estimates (output error from one start or several, or equation error), validated.
void EstimateAndValidate(const IdentifyOptions& options, const IdentifyLogs& logs,
                         IdentifyResult* result) {
  const ModelKind kind = options.model;
  if (!result->output_error_used) {
    result->parameters = EquationErrorEstimates(result->equation_error);
    if (result->faults.empty()) ValidateEstimates(kind, logs, FinalValues(kind, *result), result);
    return;
  }
  const std::vector<ParameterStart> start = OutputErrorStart(kind, result->spec, result->equation_error);
  const int substeps = ShootingSubstepsFor(kind, logs, *result, start);
  CheckJackknifeBlocks(result->spec, logs.estimation, OutputErrorOptionsOf(result->spec, 1));
  if (result->spec.starts.count > 1) {
    RunStarts(options, logs, start, substeps, result);
  } else {
    FitAndValidate(options, logs, start, substeps, result);
  }
  if (result->spec.jackknife.blocks == 0) return;
  if (result->faults.empty()) return RunJackknifeFits(options, logs, start, result);
  result->warnings.push_back("the jackknife was not run: the fit itself has a fault");
}

// The steps of Identify (identify.h); each returns early, without a plant, on a fault.
void RunIdentification(const IdentifyOptions& options, IdentifyResult* result) {
  const ModelKind kind = options.model;
  IdentifyLogs logs = LoadAndCheckLogs(options, result);
  PreprocessEstimationLogs(kind, &logs, result);
  ChooseMethod(options, logs, result);
  CheckExcitation(kind, result);
  if (!result->faults.empty()) return;
  auto still = CheckEncoders(kind, result->spec, result->constants, logs.estimation, logs.validation);
  if (still && result->output_error_used) return result->faults.push_back(std::move(*still));
  AlignChannels(kind, &logs, result);
  FilterForShooting(kind, &logs, result);
  if (!result->faults.empty()) return;
  RunEquationError(kind, logs, result);
  EstimateAndValidate(options, logs, result);
  const bool rejected =
      !result->faults.empty() &&
      std::all_of(result->faults.begin(), result->faults.end(), [](const IdentificationFault& f) {
        return f.kind == FaultKind::kValidationRejected;
      });
  if (!result->faults.empty() && !rejected) return;
  io::PlantFile plant = PlantFromEstimates(options, *result, FinalValues(kind, *result),
                                           logs.estimation.front().sample_time);
  if (rejected) {
    for (const IdentificationFault& f : result->faults) {
      plant.rejected.push_back(fmt::format("{}: {}", FaultKindName(f.kind), f.message));
    }
    result->rejected_plant = std::move(plant);
  } else {
    result->plant = std::move(plant);
  }
}
}  // namespace

IdentifyResult Identify(const IdentifyOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  IdentifyResult result;
  RunIdentification(options, &result);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace ninatune::identification
