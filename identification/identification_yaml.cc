#include "identification/identification_yaml.h"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <limits>
#include <utility>

#include "identification/identification_record.h"
#include "identification/shooting_model.h"
#include "src/io/yaml_reader.h"
#include "src/io/yaml_writer.h"

namespace ninatune::identification {
namespace {

using io::JsonValue;
using Object = JsonValue::Object;

// The rig's sensor offsets, ParameterNames(kRig) index -> sensor (channel) name.
constexpr std::array<std::pair<std::size_t, const char*>, 2> kSensorOffsets = {
    {{9, "q_load"}, {8, "tau_load"}}};

// `value` rounded to `scale` (1e4: four decimals), as the block writes ratios and fits.
double Rounded(double value, double scale) { return std::round(value * scale) / scale; }

// A sigma of the block: a non-finite one is written as `fallback` (.nan or .inf).
double SigmaOr(double sigma, double fallback) { return std::isfinite(sigma) ? sigma : fallback; }

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

JsonValue Quoted(const std::string& text) { return JsonValue(text).Quoted(); }

JsonValue QuotedList(const std::vector<std::string>& texts) {
  return io::JsonArrayOf(texts, Quoted).Flow();
}

JsonValue ParameterMap(const std::vector<std::string>& names, const std::vector<double>& values) {
  JsonValue out = JsonValue::EmptyObject();
  for (std::size_t i = 0; i < names.size(); ++i) out.Set(names[i], values[i]);
  return std::move(out).Flow();
}

JsonValue FitsList(const std::vector<ValidationResult>& results) {
  return io::JsonArrayOf(results, [](const ValidationResult& v) {
    JsonValue channels = JsonValue::EmptyObject();
    for (const ChannelValidation& c : v.channels) {
      channels.Set(c.name, Object{{"fit_percent", Rounded(c.fit_percent, 1e4)},
                                  {"rmse", c.rmse},
                                  {"white", WhiteJson(c)},
                                  {"lags_outside", LagsOutsideJson(c)}});
    }
    return JsonValue(Object{{"log", Quoted(v.source)}, {"channels", std::move(channels)}}).Flow();
  });
}

JsonValue NumericalOutcomes(const IdentifyResult& r) {
  JsonValue out(Object{{"faults", FaultCountsJson(r.faults)}});
  if (r.output_error_used) {
    const OutputErrorResult& oe = r.output_error;
    out.Set("residual_evaluations", oe.residual_evaluations);
    out.Set("non_finite_evaluations", oe.non_finite_evaluations);
    out.Set("covariance", oe.covariance_method);
    out.Set("at_zero", JsonValue(oe.at_zero).Flow());
    out.Set("solves", io::JsonArrayOf(oe.solves, SolveRecordJson));
  }
  out.Set("equation_error_condition_number", r.equation_error.condition_number);
  return out;
}

}  // namespace

// How the output error's intervals were made (identification/output_error.h): the method
// and, for hac, the Bartlett bandwidth and how much wider than the white intervals they are;
// for hac_and_logs (two or more logs) also the number of logs, the Student-t quantile at
// logs - 1 degrees of freedom, the cluster meat's leverage correction (cr2), per parameter the
// cluster sigma over the HAC one, its Bell-McCaffrey degrees of freedom and the t quantile at
// them (sigma_over_white stays the HAC sigma's; the interval is the wider of 1.96 sigma_hac
// and t sigma_logs), and the parameters whose scatter over the logs one log alone decides
// (logs_scatter_not_estimable: with more than 1 % of their variance in directions one log
// alone informs, that share, and those logs numbered from 1).
io::JsonValue UncertaintyBlock(const OutputErrorResult& oe, double step) {
  if (oe.uncertainty == UncertaintyMethod::kWhite) {
    return JsonValue(Object{{"method", "white"}}).Flow();
  }
  const bool over_logs = oe.uncertainty == UncertaintyMethod::kHacAndLogs;
  JsonValue ratios = JsonValue::EmptyObject();
  JsonValue logs_ratios = JsonValue::EmptyObject();
  JsonValue logs_dof = JsonValue::EmptyObject();
  JsonValue logs_t = JsonValue::EmptyObject();
  for (const ParameterEstimate& e : oe.parameters) {
    if (e.fixed || !std::isfinite(e.sigma) || !(e.white_sigma > 0.0)) continue;
    const double hac = over_logs ? e.hac_sigma : e.sigma;
    ratios.Set(e.name, Rounded(hac / e.white_sigma, 1e3));
    if (over_logs && hac > 0.0 && std::isfinite(e.logs_sigma)) {
      logs_ratios.Set(e.name, Rounded(e.logs_sigma / hac, 1e3));
      logs_dof.Set(e.name, Rounded(e.logs_dof, 1e3));
      logs_t.Set(e.name, Rounded(e.logs_t_quantile, 1e4));
    }
  }
  JsonValue out(Object{{"method", UncertaintyMethodName(oe.uncertainty)},
                       {"kernel", "bartlett"},
                       {"bandwidth_samples", oe.hac_bandwidth},
                       {"bandwidth_s", Rounded(oe.hac_bandwidth * step, 1e9)},
                       {"score_rho", Rounded(oe.hac_score_rho, 1e4)},
                       {"sigma_over_white", std::move(ratios)}});
  if (over_logs) {
    out.Set("logs", oe.logs);
    out.Set("logs_t_quantile", Rounded(oe.logs_t_quantile, 1e4));
    out.Set("cluster_correction", oe.logs_correction);
    out.Set("interval",
            Quoted("the wider of 1.96 sigma_hac and logs_t_quantiles sigma_logs; sigma and the "
                   "covariance: the HAC ones scaled to that half-width / 1.96 (normal tails, "
                   "not Student-t ones; the between-log scatter has rank <= logs - 1)"));
    out.Set("sigma_logs_over_hac", std::move(logs_ratios));
    out.Set("logs_degrees_of_freedom", std::move(logs_dof));
    out.Set("logs_t_quantiles", std::move(logs_t));
    JsonValue shares = JsonValue::EmptyArray();
    for (const double w : oe.logs_information_share) shares.Append(Rounded(w, 1e3));
    out.Set("logs_information_share", std::move(shares).Flow());
    if (!oe.logs_not_estimable.empty()) {
      JsonValue held = JsonValue::EmptyArray();
      for (const int log : oe.logs_holding_all) held.Append(log + 1);
      JsonValue share = JsonValue::EmptyObject();
      for (std::size_t i = 0; i < oe.logs_not_estimable.size(); ++i) {
        share.Set(oe.logs_not_estimable[i], Rounded(oe.logs_not_estimable_share[i], 1e3));
      }
      out.Set("logs_scatter_not_estimable",
              JsonValue(Object{{"parameters", JsonValue(oe.logs_not_estimable).Flow()},
                               {"variance_share", std::move(share).Flow()},
                               {"held_by_logs", std::move(held).Flow()},
                               {"interval", Quoted("the same rule; sigma_logs leaves out the "
                                                   "share one log alone informs")}})
                  .Flow());
    }
  }
  return std::move(out).Flow();
}

namespace {

// alignment, channel_delays (s), their sigma and, for estimated delays, the rule and the
// estimates; nothing without delays.
void AddDelays(const std::vector<ChannelDelay>& delays, JsonValue* out) {
  if (delays.empty()) return;
  JsonValue values = JsonValue::EmptyObject();
  JsonValue sigmas = JsonValue::EmptyObject();
  JsonValue estimates = JsonValue::EmptyObject();
  for (const ChannelDelay& d : delays) {
    values.Set(d.channel, d.seconds);
    estimates.Set(d.channel, Object{{"estimate", d.estimated},
                                    {"applied", d.applied},
                                    {"at_limit", d.at_limit},
                                    {"method", Quoted(d.method)}});
    sigmas.Set(d.channel, SigmaOr(d.sigma, kInf));
  }
  out->Set("alignment", delays.front().origin);
  out->Set("channel_delays", std::move(values).Flow());
  out->Set("channel_delays_sigma", std::move(sigmas).Flow());
  if (delays.front().origin == "estimated") {
    out->Set("channel_delay_rule", Quoted("an estimate below half a sample period is not applied"));
    out->Set("channel_delay_estimates", std::move(estimates).Flow());
  }
}

JsonValue Preprocessing(const ExperimentSpec& spec, const PreprocessedLog& p0) {
  JsonValue out(Object{{"low_pass", "zero-phase Butterworth (forward-backward)"},
                       {"order", p0.order},
                       {"cutoff_hz", p0.cutoff_hz}});
  out.Set("cutoff_from",
          spec.preprocessing.cutoff_hz
              ? JsonValue("spec")
              : Quoted(fmt::format("data: 2 x the 95 % energy frequency of the position "
                                   "increments, at least 2 x the joint mode seen in the "
                                   "deflection ({} Hz)",
                                   io::FormatDouble(p0.joint_mode_hz))));
  out.Set("derivatives", "central differences");
  out.Set("decimation", p0.decimation);
  if (spec.preprocessing.decimation_filter == DecimationFilter::kChebyshev) {
    out.Set("decimation_filter",
            Quoted("chebyshev (MATLAB decimate: 8th-order Chebyshev I, 0.05 dB, zero phase)"));
  }
  out.Set("trim_start_s", spec.preprocessing.trim_start);
  out.Set("trim_end_s", spec.preprocessing.trim_end);
  return std::move(out).Flow();
}

JsonValue EquationError(const std::vector<std::string>& names, const IdentifyResult& result) {
  const auto fit = [&](const EquationErrorResult& e) {
    return JsonValue(
               Object{{"values", ParameterMap(names, e.values)}, {"sigma", ParameterMap(names, e.sigma)}})
        .Flow();
  };
  JsonValue out(Object{
      {result.equation_error.used_torque_sensor ? "with_torque_sensor" : "values",
       fit(result.equation_error)}});
  if (result.equation_error_without_sensor) {
    out.Set("without_torque_sensor", fit(*result.equation_error_without_sensor));
  }
  return out;
}

const char* LossName(LossKind loss) {
  return loss == LossKind::kNone ? "none" : (loss == LossKind::kHuber ? "huber" : "cauchy");
}

// output_error (with its residual_rms_sigma), uncertainty, noise_sigma, data_noise_sigma,
// parameter_order, correlation.
void AddOutputError(const ExperimentSpec& spec, const std::vector<std::string>& names,
                    const OutputErrorResult& oe, double log_sample_time, JsonValue* out) {
  JsonValue fit(Object{{"status", FitStatusName(oe.status)},
                       {"segments", oe.num_segments},
                       {"segment_duration_s", spec.segment_duration},
                       {"decimation", spec.output_error_decimation},
                       {"residuals", oe.num_residuals},
                       {"iterations", oe.iterations},
                       {"initial_cost", oe.initial_cost},
                       {"final_cost", oe.final_cost},
                       {"measurement_residuals", oe.measurement_residuals},
                       {"residual_rms_sigma", oe.RecordedResidualRms()},
                       {"loss", LossName(spec.loss)}});
  // Only where one RK4 step was unstable at the start (or the spec set it): every plant of
  // one step per sample reads as before.
  if (oe.substeps > 1 || spec.shooting_substeps > 0) {
    fit.Set("rk4_substeps", oe.substeps);
    fit.Set("step_stiffness", oe.step_stiffness);
  }
  out->Set("output_error", std::move(fit).Flow());
  if (oe.covariance_method != "not_computed") {
    out->Set("uncertainty", UncertaintyBlock(oe, spec.output_error_decimation * log_sample_time));
  }
  JsonValue noise = JsonValue::EmptyObject();
  for (std::size_t c = 0; c < oe.channels.size(); ++c) noise.Set(oe.channels[c], oe.channel_sigma[c]);
  out->Set("noise_sigma", std::move(noise).Flow());
  JsonValue data_noise = JsonValue::EmptyObject();
  for (std::size_t c = 0; c < oe.channels.size() && c < oe.data_noise_sigma.size(); ++c) {
    if (c < oe.channel_logged.size() && !oe.channel_logged[c]) continue;  // a placeholder 1
    data_noise.Set(oe.channels[c], oe.data_noise_sigma[c]);
  }
  out->Set("data_noise_sigma", std::move(data_noise).Flow());
  out->Set("parameter_order", JsonValue(names).Flow());
  if (!oe.correlation.empty()) {
    out->Set("correlation", io::JsonArrayOf(oe.correlation, [](const std::vector<double>& row) {
               JsonValue cells = JsonValue::EmptyArray();
               for (const double v : row) cells.Append(Rounded(v, 1e4));
               return std::move(cells).Flow();
             }));
  }
}

// torque_sensor_offset and sensor_offsets {q_load (rad), tau_load (N m)},
// sensor_offsets_sigma and sensor_offsets_estimated (a fixed or unseen offset: false,
// sigma 0). Rig parameters.
void AddSensorOffsets(const std::vector<ParameterEstimate>& parameters, JsonValue* out) {
  const ParameterEstimate& off = parameters[8];
  out->Set("torque_sensor_offset", JsonValue(Object{{"value", off.value},
                                                    {"sigma", SigmaOr(off.sigma, kNan)},
                                                    {"estimated", !off.fixed}})
                                       .Flow());
  JsonValue values = JsonValue::EmptyObject();
  JsonValue sigmas = JsonValue::EmptyObject();
  JsonValue estimated = JsonValue::EmptyObject();
  for (const auto& [index, channel] : kSensorOffsets) {
    const ParameterEstimate& e = parameters[index];
    values.Set(channel, e.value);
    sigmas.Set(channel, SigmaOr(e.sigma, kNan));
    estimated.Set(channel, !e.fixed);
  }
  out->Set("sensor_offsets", std::move(values).Flow());
  out->Set("sensor_offsets_sigma", std::move(sigmas).Flow());
  out->Set("sensor_offsets_estimated", std::move(estimated).Flow());
}

// priors (per parameter with a prior: mean, sigma, the posterior sigma and posterior / prior
// sigma, how much the data narrowed it; a log-normal prior: kind log_normal, median, factor,
// the posterior sigma, that of log p and its ratio to log factor) and not_identifiable (the
// parameters the data alone do not see, which their prior decides; [] when none).
void AddPriors(const ExperimentSpec& spec, const IdentifyResult& r, JsonValue* out) {
  JsonValue priors = JsonValue::EmptyObject();
  for (const ParameterEstimate& e : r.parameters) {
    const auto it = spec.parameters.find(e.name);
    if (it == spec.parameters.end() || !it->second.prior) continue;
    const PriorSpec& prior = *it->second.prior;
    const double sigma = SigmaOr(e.sigma, kNan);
    if (prior.kind == PriorKind::kGaussian) {
      priors.Set(e.name, JsonValue(Object{{"mean", prior.mean},
                                          {"sigma", prior.sigma},
                                          {"posterior_sigma", sigma},
                                          {"posterior_over_prior_sigma", sigma / prior.sigma}})
                             .Flow());
      continue;
    }
    // Log-normal: the posterior sigma of log p (sigma / value) over the prior's, log factor.
    priors.Set(
        e.name,
        JsonValue(Object{{"kind", "log_normal"},
                         {"median", prior.median},
                         {"factor", prior.factor},
                         {"posterior_sigma", sigma},
                         {"posterior_sigma_log", sigma / e.value},
                         {"posterior_over_prior_sigma", prior.PosteriorRatio(e.value, sigma)}})
            .Flow());
  }
  JsonValue listed = JsonValue::EmptyArray();
  for (const RankDeficiency& d : r.output_error.decided_by_prior) {
    for (const std::string& name : d.parameters) {
      listed.Append(JsonValue(Object{{"parameter", name},
                                     {"decided_by", "prior"},
                                     {"reason", Quoted(d.reason)}})
                        .Flow());
    }
  }
  if (!std::get<Object>(priors.storage()).empty()) out->Set("priors", std::move(priors));
  out->Set("not_identifiable", std::move(listed));
}

}  // namespace

namespace {

// The intervals a widening changed (the starts', the jackknife's): per parameter its new
// interval and the sigma's factor.
JsonValue WidenedIntervals(const std::vector<std::string>& names, const std::vector<double>& lower,
                           const std::vector<double>& upper, const std::vector<double>& factor) {
  JsonValue widened = JsonValue::EmptyObject();
  for (std::size_t i = 0; i < names.size(); ++i) {
    JsonValue interval = JsonValue::EmptyArray();
    interval.Append(lower[i]);
    interval.Append(upper[i]);
    widened.Set(names[i], JsonValue(Object{{"interval", std::move(interval).Flow()},
                                           {"sigma_factor", factor[i]}})
                              .Flow());
  }
  return widened;
}

// Several starts (multi_start.h): the spec's draw, the test, every start's outcome and the
// intervals the set widened (start numbers from 1, as printed).
JsonValue StartsBlock(const StartsSpec& spec, const StartsDecision& d) {
  JsonValue records = io::JsonArrayOf(d.records, [](const StartRecord& r) {
    return JsonValue(Object{{"start", r.start + 1},
                            {"outcome", r.outcome},
                            {"objective", r.objective},
                            {"statistic", r.statistic},
                            {"in_set", r.in_set},
                            {"same_as_best", r.same_as_best}})
        .Flow();
  });
  JsonValue widened = WidenedIntervals(d.widened, d.widened_lower, d.widened_upper, d.widening);
  JsonValue out(Object{{"count", spec.count}, {"factor", spec.factor}, {"seed", spec.seed},
                       {"best", d.best + 1}});
  if (d.dof > 0.0) {
    out.Set("test", JsonValue(Object{{"statistic", "QLR / c, QLR = 2 (cost - best cost)"},
                                     {"probability", 0.95},
                                     {"scale_c", d.scale},
                                     {"degrees_of_freedom", d.dof},
                                     {"threshold", d.threshold}})
                        .Flow());
  }
  out.Set("records", std::move(records));
  out.Set("widened", std::move(widened));
  return out;
}

// The jackknife (jackknife.h): its blocks, t, each fit's outcome, each parameter's values
// over the fits and its jackknife interval (in log p, or in p for those listed in in_p),
// and the intervals it widened.
JsonValue JackknifeBlock(const std::vector<std::string>& names, const JackknifeResult& j) {
  JsonValue fits = io::JsonArrayOf(j.outcomes, Quoted);
  JsonValue estimates = JsonValue::EmptyObject(), intervals = JsonValue::EmptyObject();
  for (std::size_t k = 0; k < names.size(); ++k) {
    if (j.lower95.size() <= k || !std::isfinite(j.lower95[k])) continue;
    JsonValue values = JsonValue::EmptyArray();
    for (const std::vector<double>& fit : j.values) values.Append(fit[k]);
    estimates.Set(names[k], std::move(values).Flow());
    JsonValue interval = JsonValue::EmptyArray();
    interval.Append(j.lower95[k]);
    interval.Append(j.upper95[k]);
    intervals.Set(names[k], std::move(interval).Flow());
  }
  JsonValue widened = WidenedIntervals(j.widened, j.widened_lower, j.widened_upper, j.widening);
  return JsonValue(Object{{"blocks", j.blocks},
                          {"t_quantile", j.t_quantile},
                          {"fits", std::move(fits)},
                          {"estimates", std::move(estimates)},
                          {"intervals_95", std::move(intervals)},
                          {"in_p", io::JsonArrayOf(j.in_p, Quoted).Flow()},
                          {"widened", std::move(widened)}});
}

}  // namespace

io::JsonValue IdentificationBlock(const IdentifyOptions& options, const IdentifyResult& result,
                                  double log_sample_time) {
  const ExperimentSpec& spec = result.spec;
  const ModelKind kind = options.model;
  const std::vector<std::string> names = ParameterNames(kind);
  JsonValue y(Object{
      {"method", result.output_error_used
                     ? "output_error (multiple shooting in two stages, segment_duration / 4 then "
                       "segment_duration; RK4 at decimation x the log period, ZOH torque)"
                     : "equation_error (IDIM-LS)"},
      {"logs", QuotedList(options.logs)}});
  if (!options.validation_logs.empty()) y.Set("validation_logs", QuotedList(options.validation_logs));
  if (options.spec_path) y.Set("spec", Quoted(*options.spec_path));
  const auto constant = [&](const char* name, double value) {
    return JsonValue(Object{{"value", value}, {"from", Quoted(result.constants.origin.at(name))}})
        .Flow();
  };
  JsonValue constants = JsonValue::EmptyObject();
  if (kind == ModelKind::kRig) {
    constants.Set("gear_ratio", constant("gear_ratio", result.constants.gear_ratio));
  }
  constants.Set("coulomb_velocity", constant("coulomb_velocity", result.constants.coulomb_velocity));
  y.Set("constants", std::move(constants));
  y.Set("preprocessing", Preprocessing(spec, result.preprocessed.front()));
  AddDelays(result.delays, &y);
  y.Set("equation_error", EquationError(names, result));
  if (result.output_error_used) {
    AddOutputError(spec, names, result.output_error, log_sample_time, &y);
  }
  if (kind == ModelKind::kRig) {
    AddSensorOffsets(result.parameters, &y);
    const ParameterEstimate& bias = result.parameters[RigShootingModel::kLoadBias];  // link side
    y.Set("load_bias", JsonValue(Object{{"value", bias.value},
                                        {"sigma", SigmaOr(bias.sigma, kNan)},
                                        {"estimated", !bias.fixed}})
                           .Flow());
    // Written only when not the default, so that the default's plant files stay as they were.
    if (spec.gravity_sign == GravitySign::kAny) y.Set("gravity_sign", "any");
  }
  AddPriors(spec, result, &y);
  if (result.starts) y.Set("starts", StartsBlock(spec.starts, *result.starts));
  if (result.jackknife) y.Set("jackknife", JackknifeBlock(names, *result.jackknife));
  // Lists, not maps keyed by the log: the same log may be given twice.
  y.Set("min_fit_percent", spec.min_fit_percent);
  if (result.output_error_used) y.Set("max_residual_rms", spec.max_residual_rms);
  if (spec.validation_horizon > 0.0) y.Set("validation_horizon_s", spec.validation_horizon);
  JsonValue fit(Object{{"estimation", FitsList(result.estimation_fit)}});
  if (!result.validation.empty()) fit.Set("validation", FitsList(result.validation));
  y.Set("fit", std::move(fit));
  y.Set("numerical_outcomes", NumericalOutcomes(result));
  if (!result.warnings.empty()) y.Set("warnings", io::JsonArrayOf(result.warnings, Quoted));
  return y;
}

std::string IdentificationYaml(const IdentifyOptions& options, const IdentifyResult& result,
                               double log_sample_time) {
  return io::FormatYaml(IdentificationBlock(options, result, log_sample_time));
}

}  // namespace ninatune::identification
