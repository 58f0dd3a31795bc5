#include "identification/identify.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>

#include "identification/alignment.h"
#include "identification/identifiability.h"
#include "identification/identification_yaml.h"
#include "src/core/input_error.h"
#include "src/io/yaml_reader.h"
#include "src/models/plant.h"

namespace ninatune::identification {
namespace {

std::string Num(double v) { return io::FormatDouble(v); }

std::string JoinNames(const std::vector<std::string>& names) {
  return fmt::format("{}", fmt::join(names, ", "));
}

// The fit's own faults: a failed (or non-finite), unconverged fit, rank deficiency, covariance.
void AddOutputErrorFaults(const OutputErrorResult& oe, std::size_t num_logs,
                          std::vector<IdentificationFault>* faults) {
  if (oe.status == FitStatus::kFailed) {
    if (oe.non_finite_evaluations > 0) {
      faults->push_back(
          {FaultKind::kNonFiniteModel, {},
           fmt::format("the output-error fit failed: {} of {} residual evaluations were not "
                       "finite (the RK4 shooting of the model diverged); check the spec's "
                       "initial values and output_error_decimation (Ceres: {})",
                       oe.non_finite_evaluations, oe.residual_evaluations, oe.message)});
    } else {
      faults->push_back({FaultKind::kFitFailed, {},
                         fmt::format("the output-error fit failed (Ceres: {})", oe.message)});
    }
    return;
  }
  if (oe.status == FitStatus::kNoConvergence) {
    faults->push_back(
        {FaultKind::kNoConvergence, {},
         fmt::format("the output-error fit did not converge: its last solve stopped after {} "
                     "iterations (Ceres: {})",
                     oe.solves.empty() ? 0 : oe.solves.back().iterations, oe.message)});
  }
  for (const RankDeficiency& d : oe.rank_deficiencies) {
    faults->push_back(NotIdentifiableFault(d, num_logs));
  }
  if (oe.covariance_failed) {
    faults->push_back({FaultKind::kCovarianceFailed, {},
                       "the covariance of the estimates could not be computed: " +
                           oe.covariance_message});
  }
}

void ApplyOverrides(const IdentifyOptions& o, ExperimentSpec* spec) {
  if (o.output_error_max_iterations) spec->max_iterations = *o.output_error_max_iterations;
  if (o.segment_duration) spec->segment_duration = *o.segment_duration;
  if (o.cutoff_hz) spec->preprocessing.cutoff_hz = *o.cutoff_hz;
  if (o.decimation) spec->preprocessing.decimation = *o.decimation;
  if (o.output_error_decimation) spec->output_error_decimation = *o.output_error_decimation;
  if (o.min_fit_percent) spec->min_fit_percent = *o.min_fit_percent;
}

// The free-run fit of every position channel of the validation logs (the estimation logs
// when there are none) against min_fit_percent: one validation_rejected fault for the lot.
void CheckValidationFit(IdentifyResult* r) {
  const bool held_out = !r->validation.empty();
  const std::vector<ValidationResult>& set = held_out ? r->validation : r->estimation_fit;
  std::vector<std::string> low;
  for (const ValidationResult& v : set) {
    for (const ChannelValidation& c : v.channels) {
      if (c.name == "tau_load") continue;  // a torque channel: its noise may dominate
      if (c.fit_percent >= r->spec.min_fit_percent) continue;
      low.push_back(fmt::format("{} {:.4g} %", c.name, c.fit_percent));
      low.back() += " on " + v.source;
    }
  }
  if (low.empty()) return;
  r->faults.push_back(
      {FaultKind::kValidationRejected, {},
       fmt::format("the identified plant's free-run fit{} on the {} log(s) is below "
                   "min_fit_percent {} % (identification.min_fit_percent in the spec, or "
                   "--min-fit-percent): {}; the model does not reproduce the log (check the "
                   "channel delays, units and the fit's warnings)",
                   r->spec.validation_horizon > 0.0
                       ? fmt::format(" over {} s windows (validation_horizon)", Num(r->spec.validation_horizon))
                       : "",
                   held_out ? "validation" : "estimation", Num(r->spec.min_fit_percent),
                   JoinNames(low))});
}

// Channel delays (alignment.h): resolved from the spec (estimated by default), then undone
// in every log; the equation-error logs are preprocessed again when a delay is not 0.
void AlignChannels(ModelKind kind, const PreprocessingSpec& pre, std::vector<ExperimentLog>* logs,
                   std::vector<ExperimentLog>* validation_logs, IdentifyResult* r) {
  const ExperimentSpec& spec = r->spec;
  const std::vector<std::string> channels = AlignedChannels(kind, *logs);
  if (channels.empty()) return;
  std::map<std::string, double> fixed;
  for (const auto& [name, p] : spec.parameters) {
    if (p.fixed) fixed[name] = *p.initial;
  }
  if (spec.alignment == AlignmentMode::kAuto) {
    r->delays = EstimateDelays(kind, *logs, r->constants, pre, fixed);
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
  for (ExperimentLog& log : *logs) log = AdvanceChannels(log, r->delays);
  for (ExperimentLog& log : *validation_logs) log = AdvanceChannels(log, r->delays);
  const double joint_mode = r->preprocessed.front().joint_mode_hz;
  r->preprocessed.clear();
  for (const ExperimentLog& log : *logs) {
    r->preprocessed.push_back(Preprocess(log, kind, pre, r->constants));
  }
  r->preprocessed.front().cutoff_from_data = !spec.preprocessing.cutoff_hz.has_value();
  r->preprocessed.front().joint_mode_hz = joint_mode;
}

}  // namespace

std::string FormatPriors(const IdentifyResult& result) {
  std::string out;
  for (const ParameterEstimate& e : result.parameters) {
    const auto it = result.spec.parameters.find(e.name);
    if (it == result.spec.parameters.end() || !it->second.prior || !std::isfinite(e.sigma)) continue;
    out += fmt::format("prior {}: mean {:.6g}, sigma {:.4g}; posterior {:.6g}, sigma {:.4g} ({:.3g} of the prior's)\n",
                       e.name, it->second.prior->mean, it->second.prior->sigma, e.value, e.sigma,
                       e.sigma / it->second.prior->sigma);
  }
  return out;
}

std::string FormatFaults(const std::vector<IdentificationFault>& faults) {
  std::string out;
  for (const IdentificationFault& f : faults) {
    out += fmt::format("{}: {}\n", FaultKindName(f.kind), f.message);
  }
  return out;
}

std::string FormatParameterTable(const std::vector<ParameterEstimate>& parameters) {
  std::string out = fmt::format("{:<18} {:>13} {:>12} {:>29}\n", "parameter", "value", "1-sigma",
                                "95 % interval");
  for (const ParameterEstimate& p : parameters) {
    std::string sigma, interval;
    if (p.fixed) {
      sigma = "fixed";
    } else if (p.at_zero) {
      sigma = "n/a";
      interval = "at zero (its lower limit)";
    } else if (!p.identifiable) {
      sigma = "n/a";
      interval = "not identifiable";
    } else {
      sigma = fmt::format("{:.4g}", p.sigma);
      interval = fmt::format("[{:.6g}, {:.6g}]", p.lower95, p.upper95);
    }
    out += fmt::format("{:<18} {:>13.6g} {:>12} {:>29}\n", p.name, p.value, sigma, interval);
  }
  return out;
}

IdentifyResult Identify(const IdentifyOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  IdentifyResult result;
  if (options.logs.empty()) throw core::InputError("--log", 0, "", "give at least one --log");
  if (options.spec_path) result.spec = LoadExperimentSpec(*options.spec_path);
  ApplyOverrides(options, &result.spec);
  HoldSwitchedOffParameters(options.model, &result.spec);
  const ExperimentSpec& spec = result.spec;
  const ModelKind kind = options.model;
  if (spec.model && *spec.model != kind) {
    throw core::InputError(spec.source, 0, "identification.model",
                           fmt::format("the spec is for the {} model, --model says {}",
                                       ModelKindName(*spec.model), ModelKindName(kind)));
  }
  std::vector<ExperimentLog> logs, validation_logs;
  for (const std::string& path : options.logs) logs.push_back(LoadExperimentLog(path, kind, spec));
  for (const std::string& path : options.validation_logs) {
    validation_logs.push_back(LoadExperimentLog(path, kind, spec));
  }
  std::vector<ExperimentLog> all = logs;
  all.insert(all.end(), validation_logs.begin(), validation_logs.end());
  result.constants = ResolveConstants(kind, all, spec, options.gear_ratio);
  for (const ExperimentLog& log : all) CheckUnitsAndFrame(kind, log, result.constants, spec);
  for (const ExperimentLog& log : all) {
    // The free-run windows are whole samples, at least two.
    if (spec.validation_horizon > 0.0 && spec.validation_horizon < 2.0 * log.sample_time) {
      throw core::InputError(spec.source, spec.validation_horizon_line, "identification.validation_horizon",
                             fmt::format("expected at least two sample periods of {} ({:.6g} s), found {} s",
                                         log.source, 2.0 * log.sample_time, Num(spec.validation_horizon)));
    }
  }

  // Preprocessing: one cut-off for all logs (the first log's, unless the spec gives one), so
  // that every log is filtered alike.
  PreprocessingSpec pre = spec.preprocessing;
  std::vector<PreprocessedLog> filtered;  // no decimation: shooting starts, validation
  for (const ExperimentLog& log : logs) {
    result.preprocessed.push_back(Preprocess(log, kind, pre, result.constants));
    if (!pre.cutoff_hz) pre.cutoff_hz = result.preprocessed.front().cutoff_hz;
    for (const std::string& w : ExcitationWarnings(kind, result.preprocessed.back(), result.constants)) {
      result.warnings.push_back(w);
    }
  }
  result.preprocessed.front().cutoff_from_data = !spec.preprocessing.cutoff_hz.has_value();
  result.output_error_used = options.output_error.value_or(spec.output_error);
  if (!result.output_error_used) {
    for (const auto& [name, p] : spec.parameters) {
      if (!p.prior) continue;
      throw core::InputError(spec.source, 0, "identification.parameters." + name + ".prior",
                             "a prior acts in the output error only; --method equation_error "
                             "has no prior residual (drop the prior or use the output error)");
    }
  }
  std::vector<std::string> still;
  for (const PreprocessedLog& p : result.preprocessed) {
    if (std::string why = MotionProblem(kind, p); !why.empty()) still.push_back(std::move(why));
  }
  if (still.size() == result.preprocessed.size()) {
    result.faults.push_back(
        {FaultKind::kNoExcitation, {},
         fmt::format("no parameter can be identified: no estimation log moves ({}); record a "
                     "log with excitation (a multisine or chirp torque on top of the drive's "
                     "set point, as `ninatune synth-log` simulates)",
                     fmt::join(still, "; "))});
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    return result;
  }
  AlignChannels(kind, pre, &logs, &validation_logs, &result);
  PreprocessingSpec undecimated = pre;
  undecimated.decimation = 1;
  for (const ExperimentLog& log : logs) filtered.push_back(Preprocess(log, kind, undecimated, result.constants));
  if (kind == ModelKind::kRig) CheckSpringVisible(logs, filtered, &result);
  if (!result.faults.empty()) {
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    return result;
  }

  // Equation error.
  const std::vector<std::string> names = ParameterNames(kind);
  std::map<std::string, double> fixed;
  for (const auto& [name, p] : spec.parameters) {
    if (p.fixed) fixed[name] = *p.initial;
  }
  bool have_sensor = kind == ModelKind::kRig;
  for (const ExperimentLog& log : logs) have_sensor = have_sensor && log.has("tau_load");
  result.equation_error = FitEquationError(result.preprocessed, kind, result.constants, TorqueSensorRows::kUse, fixed);
  if (have_sensor) {
    result.equation_error_without_sensor =
        FitEquationError(result.preprocessed, kind, result.constants, TorqueSensorRows::kIgnore, fixed);
  }

  std::vector<double> final_values = result.equation_error.values;
  if (result.output_error_used) {
    for (const RankDeficiency& d : result.equation_error.rank_deficiencies) {
      result.warnings.push_back(fmt::format(
          "the equation-error start cannot separate {}: {}; the output error decides",
          JoinNames(d.parameters), d.reason));
    }
  } else {
    for (const RankDeficiency& d : result.equation_error.rank_deficiencies) {
      result.faults.push_back(NotIdentifiableFault(d, logs.size()));
    }
    for (const std::string& name : result.equation_error.at_bound) {
      result.warnings.push_back(fmt::format(
          "the equation error put {} below 0: held at 0, its lower limit (no interval)", name));
    }
    // A rank-deficient fit's values are meaningless: its not_identifiable faults say why.
    if (result.equation_error.rank_deficiencies.empty() &&
        !result.equation_error.not_positive.empty()) {
      result.faults.push_back(
          {FaultKind::kNotPhysical, result.equation_error.not_positive,
           fmt::format("the equation error gives {} <= 0, which no rig has (the log does not "
                       "show {}: too short, too little excitation, or a unit or delay problem); "
                       "use --method output_error (positive by construction), record a longer "
                       "log with excitation, or fix the parameter in the spec",
                       JoinNames(result.equation_error.not_positive),
                       result.equation_error.not_positive.size() == 1 ? "it" : "them")});
    }
  }
  if (result.output_error_used) {
    std::vector<ParameterStart> start(names.size());
    const std::vector<ParameterInfo>& table = ParameterTable(kind);
    for (std::size_t j = 0; j < names.size(); ++j) {
      // The offsets (either sign) have no floor; the positive parameters start at least at
      // their table floor.
      const bool offset = table[j].sign == ParameterSign::kAny;
      const double floor = table[j].start_floor;
      double v = result.equation_error.values[j];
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
        // A start the equation error cannot give (deficient, not positive) is the prior's mean.
        const bool deficient = std::any_of(
            result.equation_error.rank_deficiencies.begin(), result.equation_error.rank_deficiencies.end(),
            [&](const RankDeficiency& d) {
              return std::find(d.parameters.begin(), d.parameters.end(), names[j]) != d.parameters.end();
            });
        if (!it->second.initial && (deficient || !std::isfinite(v) ||
                                    (!offset && !(v > floor)))) {
          v = it->second.prior->mean;
        }
      }
      if (!offset && !(v > floor)) v = floor;
      if (!std::isfinite(v)) v = offset ? 0.0 : floor;
      if (start[j].lower && v < *start[j].lower) v = *start[j].lower;
      if (start[j].upper && v > *start[j].upper) v = *start[j].upper;
      start[j].value = v;
    }
    OutputErrorOptions oe;
    oe.segment_duration = spec.segment_duration;
    oe.decimation = spec.output_error_decimation;
    oe.loss = spec.loss;
    oe.loss_scale = spec.loss_scale;
    oe.num_threads = options.num_threads;
    oe.max_iterations = spec.max_iterations;
    oe.uncertainty = spec.uncertainty;
    result.output_error = FitOutputError(kind, logs, filtered, result.constants, start, oe);
    if (kind == ModelKind::kRig) {
      AddDeflectionNotes(logs, filtered, result.constants.gear_ratio, &result.output_error.rank_deficiencies);
      AddDeflectionNotes(logs, filtered, result.constants.gear_ratio, &result.output_error.decided_by_prior);
    }
    if (result.spring_decided_by_prior) {
      // The spring is below the encoder's resolution: its priors decide it whatever the
      // (numerical) rank says; listed once.
      std::vector<RankDeficiency>& decided = result.output_error.decided_by_prior;
      for (RankDeficiency& d : decided) {
        std::erase_if(d.parameters, [&](const std::string& n) {
          const auto& listed = result.spring_decided_by_prior->parameters;
          return std::find(listed.begin(), listed.end(), n) != listed.end();
        });
      }
      std::erase_if(decided, [](const RankDeficiency& d) { return d.parameters.empty(); });
      decided.insert(decided.begin(), *result.spring_decided_by_prior);
    }
    result.parameters = result.output_error.parameters;
    for (std::size_t j = 0; j < names.size(); ++j) final_values[j] = result.parameters[j].value;
    AddOutputErrorFaults(result.output_error, logs.size(), &result.faults);
    for (const RankDeficiency& d : result.output_error.decided_by_prior) {
      result.warnings.push_back(fmt::format("{} {} not identifiable from {}: {}",
                                            JoinNames(d.parameters), d.parameters.size() == 1 ? "is" : "are",
                                            logs.size() == 1 ? "this log" : "these logs", d.reason));
    }
    for (const std::string& name : result.output_error.at_zero) {
      result.warnings.push_back(fmt::format(
          "the fit drove {} to zero, its lower limit: the data put it at 0 (no interval)", name));
    }
  } else {
    const EquationErrorResult& ee = result.equation_error;
    for (std::size_t j = 0; j < names.size(); ++j) {
      ParameterEstimate e;
      e.name = names[j];
      e.value = ee.values[j];
      e.fixed = !ee.estimated[j];
      e.sigma = ee.sigma[j];
      e.lower95 = e.value - 1.96 * e.sigma;
      e.upper95 = e.value + 1.96 * e.sigma;
      e.identifiable = std::isfinite(e.sigma);
      if (!e.identifiable) e.lower95 = -INFINITY, e.upper95 = INFINITY;
      if (std::find(ee.at_bound.begin(), ee.at_bound.end(), e.name) != ee.at_bound.end()) {
        e.fixed = false;
        e.at_zero = true;
        e.identifiable = false;
        e.sigma = std::nan("");
        e.lower95 = 0.0;
        e.upper95 = INFINITY;
      }
      result.parameters.push_back(e);
    }
  }
  if (!result.faults.empty()) {
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    return result;
  }

  for (std::size_t l = 0; l < logs.size(); ++l) {
    result.estimation_fit.push_back(Validate(
        kind, logs[l], kind == ModelKind::kRig ? filtered[l] : result.preprocessed[l],
        result.constants, final_values, spec.validation_horizon));
  }
  for (const ExperimentLog& log : validation_logs) {
    result.validation.push_back(Validate(
        kind, log, Preprocess(log, kind, kind == ModelKind::kRig ? undecimated : pre, result.constants),
        result.constants, final_values, spec.validation_horizon));
  }
  for (const auto* set : {&result.estimation_fit, &result.validation}) {
    for (const ValidationResult& v : *set) {
      for (const ChannelValidation& c : v.channels) {
        const auto bad = std::find_if(c.simulated.begin(), c.simulated.end(),
                                      [](double x) { return !std::isfinite(x); });
        if (bad == c.simulated.end()) continue;
        const std::size_t at = static_cast<std::size_t>(bad - c.simulated.begin());
        result.faults.push_back(
            {FaultKind::kNonFiniteModel, {},
             fmt::format("the identified model's simulation of {} is not finite from t = {:.4g} s "
                         "on ({}): the estimates do not describe a stable plant",
                         v.source, at < v.time.size() ? v.time[at] : 0.0, c.name)});
        break;
      }
    }
  }
  if (kind == ModelKind::kRig) {
    const auto problems =
        models::ValidityProblems(models::RigParameters<double>::FromArray(final_values.data()));
    if (!problems.empty()) {
      result.faults.push_back(
          {FaultKind::kNotPhysical, {},
           fmt::format("the estimates are not a physical rig ({}); check the spec's fixed "
                       "values and bounds",
                       fmt::join(problems, "; "))});
    }
  }
  if (result.faults.empty()) CheckValidationFit(&result);
  const bool rejected = result.faults.size() == 1 &&
                        result.faults.front().kind == FaultKind::kValidationRejected;
  if (!result.faults.empty() && !rejected) {
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    return result;
  }

  // The plant file.
  io::PlantFile& plant = result.plant;
  if (kind == ModelKind::kRig) {
    const models::RigParameters<double> p = models::RigParameters<double>::FromArray(final_values.data());
    plant.model = models::FlexibleJointRig<double>(
        p, models::RigConstants{result.constants.gear_ratio, result.constants.coulomb_velocity});
  } else {
    plant.model = models::RigidAxis<double>(
        models::RigidAxisParameters<double>::FromArray(final_values.data()),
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
    plant.covariance.assign(plant_size, std::vector<double>(plant_size));
    for (std::size_t a = 0; a < plant_size; ++a) {
      for (std::size_t b = 0; b < plant_size; ++b) {
        plant.covariance[a][b] = 0.5 * (result.output_error.covariance[a][b] +
                                        result.output_error.covariance[b][a]);
      }
    }
  }

  plant.identification_yaml = IdentificationYaml(options, result, logs.front().sample_time);
  if (rejected) {
    result.rejected_plant = std::move(result.plant);
    result.plant = io::PlantFile{};
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace ninatune::identification
