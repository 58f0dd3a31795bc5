#include "identification/identification_yaml.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>

#include "identification/identifiability.h"
#include "src/io/yaml_reader.h"

namespace ninatune::identification {
namespace {

std::string Num(double v) { return io::FormatDouble(v); }

std::string ParameterMap(const std::vector<std::string>& names, const std::vector<double>& values) {
  std::string out = "{";
  for (std::size_t i = 0; i < names.size(); ++i) {
    out += fmt::format("{}{}: {}", i ? ", " : "", names[i], Num(values[i]));
  }
  return out + "}";
}

std::string ChannelFits(const ValidationResult& v) {
  std::string out;
  for (const ChannelValidation& c : v.channels) {
    out += fmt::format("{}{}: {{fit_percent: {}, rmse: {}, white: {}, lags_outside: {}}}",
                       out.empty() ? "" : ", ", c.name, Num(std::round(c.fit_percent * 1e4) / 1e4),
                       Num(c.rmse), c.white ? "true" : "false", c.lags_outside);
  }
  return "{" + out + "}";
}

std::string NumericalOutcomesYaml(const IdentifyResult& r) {
  const std::array<int, kNumFaultKinds> counts = CountFaults(r.faults);
  std::string y = "numerical_outcomes:\n  faults: {";
  for (int k = 0; k < kNumFaultKinds; ++k) {
    y += fmt::format("{}{}: {}", k ? ", " : "", FaultKindName(static_cast<FaultKind>(k)), counts[k]);
  }
  y += "}\n";
  if (r.output_error_used) {
    const OutputErrorResult& oe = r.output_error;
    y += fmt::format("  residual_evaluations: {}\n  non_finite_evaluations: {}\n",
                     oe.residual_evaluations, oe.non_finite_evaluations);
    y += fmt::format("  covariance: {}\n", oe.covariance_method);
    y += fmt::format("  at_zero: [{}]\n", fmt::join(oe.at_zero, ", "));
    y += "  solves:\n";
    for (const SolveRecord& s : oe.solves) {
      y += fmt::format("    - {{stage: {}, termination: {}, iterations: {}}}\n",
                       io::QuoteYamlString(s.stage), FitStatusName(s.termination), s.iterations);
    }
  }
  y += fmt::format("  equation_error_condition_number: {}\n",
                   Num(r.equation_error.condition_number));
  return y;
}

// How the output error's intervals were made (identification/output_error.h): the method
// and, for hac, the Bartlett bandwidth and how much wider than the white intervals they are.
std::string UncertaintyYaml(const OutputErrorResult& oe, double step) {
  if (oe.uncertainty == UncertaintyMethod::kWhite) return "uncertainty: {method: white}\n";
  std::vector<std::string> ratios;
  for (const ParameterEstimate& e : oe.parameters) {
    if (e.fixed || !std::isfinite(e.sigma) || !(e.white_sigma > 0.0)) continue;
    ratios.push_back(fmt::format("{}: {}", e.name, Num(std::round(e.sigma / e.white_sigma * 1e3) / 1e3)));
  }
  return fmt::format(
      "uncertainty: {{method: hac, kernel: bartlett, bandwidth_samples: {}, bandwidth_s: {}, "
      "score_rho: {}, sigma_over_white: {{{}}}}}\n",
      oe.hac_bandwidth, Num(std::round(oe.hac_bandwidth * step * 1e9) / 1e9), Num(std::round(oe.hac_score_rho * 1e4) / 1e4),
      fmt::join(ratios, ", "));
}

std::string DelaysYaml(const std::vector<ChannelDelay>& delays) {
  if (delays.empty()) return "";
  std::string values, sigmas, estimates;
  for (const ChannelDelay& d : delays) {
    values += fmt::format("{}{}: {}", values.empty() ? "" : ", ", d.channel, Num(d.seconds));
    estimates += fmt::format("{}{}: {{estimate: {}, applied: {}, at_limit: {}, method: {}}}",
                             estimates.empty() ? "" : ", ", d.channel, Num(d.estimated),
                             d.applied ? "true" : "false", d.at_limit ? "true" : "false",
                             io::QuoteYamlString(d.method));
    sigmas += fmt::format("{}{}: {}", sigmas.empty() ? "" : ", ", d.channel,
                          std::isfinite(d.sigma) ? Num(d.sigma) : ".inf");
  }
  std::string y = fmt::format("alignment: {}\nchannel_delays: {{{}}}\nchannel_delays_sigma: {{{}}}\n",
                              delays.front().origin, values, sigmas);
  if (delays.front().origin == "estimated") {
    y += "channel_delay_rule: 'an estimate below half a sample period is not applied'\n";
    y += fmt::format("channel_delay_estimates: {{{}}}\n", estimates);
  }
  return y;
}

}  // namespace

std::string IdentificationYaml(const IdentifyOptions& options, const IdentifyResult& result,
                               double log_sample_time) {
  const ExperimentSpec& spec = result.spec;
  const ModelKind kind = options.model;
  const std::vector<std::string> names = ParameterNames(kind);
  std::string y;
  y += fmt::format("method: {}\n", result.output_error_used
                                       ? "output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)"
                                       : "equation_error (IDIM-LS)");
  y += "logs: [";
  for (std::size_t i = 0; i < options.logs.size(); ++i) {
    y += (i ? ", " : "") + io::QuoteYamlString(options.logs[i]);
  }
  y += "]\n";
  if (!options.validation_logs.empty()) {
    y += "validation_logs: [";
    for (std::size_t i = 0; i < options.validation_logs.size(); ++i) {
      y += (i ? ", " : "") + io::QuoteYamlString(options.validation_logs[i]);
    }
    y += "]\n";
  }
  if (options.spec_path) y += "spec: " + io::QuoteYamlString(*options.spec_path) + "\n";
  y += "constants:\n";
  if (kind == ModelKind::kRig) {
    y += fmt::format("  gear_ratio: {{value: {}, from: {}}}\n", Num(result.constants.gear_ratio),
                     io::QuoteYamlString(result.constants.origin.at("gear_ratio")));
  }
  y += fmt::format("  coulomb_velocity: {{value: {}, from: {}}}\n",
                   Num(result.constants.coulomb_velocity),
                   io::QuoteYamlString(result.constants.origin.at("coulomb_velocity")));
  const PreprocessedLog& p0 = result.preprocessed.front();
  y += fmt::format(
      "preprocessing: {{low_pass: zero-phase Butterworth (forward-backward), order: {}, "
      "cutoff_hz: {}, cutoff_from: {}, derivatives: central differences, decimation: {}{}, "
      "trim_start_s: {}, trim_end_s: {}}}\n",
      p0.order, Num(p0.cutoff_hz),
      spec.preprocessing.cutoff_hz
          ? std::string("spec")
          : io::QuoteYamlString(fmt::format(
                "data: 2 x the 95 % energy frequency of the position increments, at least 2 x "
                "the joint mode seen in the deflection ({} Hz)",
                Num(p0.joint_mode_hz))),
      p0.decimation,
      spec.preprocessing.decimation_filter == DecimationFilter::kChebyshev
          ? ", decimation_filter: 'chebyshev (MATLAB decimate: 8th-order Chebyshev I, 0.05 dB, zero phase)'"
          : "",
      Num(spec.preprocessing.trim_start), Num(spec.preprocessing.trim_end));
  y += DelaysYaml(result.delays);
  y += "equation_error:\n";
  y += fmt::format("  {}: {{values: {}, sigma: {}}}\n",
                   result.equation_error.used_torque_sensor ? "with_torque_sensor" : "values",
                   ParameterMap(names, result.equation_error.values),
                   ParameterMap(names, result.equation_error.sigma));
  if (result.equation_error_without_sensor) {
    y += fmt::format("  without_torque_sensor: {{values: {}, sigma: {}}}\n",
                     ParameterMap(names, result.equation_error_without_sensor->values),
                     ParameterMap(names, result.equation_error_without_sensor->sigma));
  }
  if (result.output_error_used) {
    const OutputErrorResult& oe = result.output_error;
    y += fmt::format(
        "output_error: {{status: {}, segments: {}, segment_duration_s: {}, decimation: {}, residuals: {}, "
        "iterations: {}, initial_cost: {}, final_cost: {}, loss: {}}}\n",
        FitStatusName(oe.status), oe.num_segments, Num(spec.segment_duration),
        spec.output_error_decimation, oe.num_residuals,
        oe.iterations, Num(oe.initial_cost), Num(oe.final_cost),
        spec.loss == LossKind::kNone ? "none" : (spec.loss == LossKind::kHuber ? "huber" : "cauchy"));
    if (oe.covariance_method != "not_computed") {
      y += UncertaintyYaml(oe, spec.output_error_decimation * log_sample_time);
    }
    y += "noise_sigma: {";
    for (std::size_t c = 0; c < oe.channels.size(); ++c) {
      y += fmt::format("{}{}: {}", c ? ", " : "", oe.channels[c], Num(oe.channel_sigma[c]));
    }
    y += "}\n";
    y += fmt::format("parameter_order: [{}]\n", fmt::join(names, ", "));
    if (!oe.correlation.empty()) {
      y += "correlation:\n";
      for (const auto& row : oe.correlation) {
        std::vector<std::string> cells;
        for (const double v : row) cells.push_back(Num(std::round(v * 1e4) / 1e4));
        y += fmt::format("  - [{}]\n", fmt::join(cells, ", "));
      }
    }
  }
  if (kind == ModelKind::kRig) {
    const ParameterEstimate& off = result.parameters[8];
    y += fmt::format("torque_sensor_offset: {{value: {}, sigma: {}, estimated: {}}}\n",
                     Num(off.value), std::isfinite(off.sigma) ? Num(off.sigma) : ".nan",
                     off.fixed ? "false" : "true");
    y += SensorOffsetsYaml(result.parameters);
    const ParameterEstimate& bias = result.parameters[10];  // tau_load_bias, link side
    y += fmt::format("load_bias: {{value: {}, sigma: {}, estimated: {}}}\n", Num(bias.value),
                     std::isfinite(bias.sigma) ? Num(bias.sigma) : ".nan", bias.fixed ? "false" : "true");
  }
  y += PriorsYaml(spec, result);
  // Lists, not maps keyed by the log: the same log may be given twice.
  y += fmt::format("min_fit_percent: {}\n", Num(spec.min_fit_percent));
  if (spec.validation_horizon > 0.0) y += fmt::format("validation_horizon_s: {}\n", Num(spec.validation_horizon));
  y += "fit:\n  estimation:\n";
  for (const ValidationResult& v : result.estimation_fit) {
    y += fmt::format("    - {{log: {}, channels: {}}}\n", io::QuoteYamlString(v.source), ChannelFits(v));
  }
  if (!result.validation.empty()) {
    y += "  validation:\n";
    for (const ValidationResult& v : result.validation) {
      y += fmt::format("    - {{log: {}, channels: {}}}\n", io::QuoteYamlString(v.source),
                       ChannelFits(v));
    }
  }
  y += NumericalOutcomesYaml(result);
  if (!result.warnings.empty()) {
    y += "warnings:\n";
    for (const std::string& w : result.warnings) y += "  - " + io::QuoteYamlString(w) + "\n";
  }
  return y;
}

}  // namespace ninatune::identification
