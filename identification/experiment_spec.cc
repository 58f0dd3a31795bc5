#include "identification/experiment_spec.h"

#include <fmt/format.h>

#include <cmath>

#include "src/io/plant_file.h"
#include "src/io/yaml_reader.h"

namespace ninatune::identification {

const char* ModelKindName(ModelKind kind) {
  return kind == ModelKind::kRig ? "rig" : "rigid_axis";
}

const char* UncertaintyMethodName(UncertaintyMethod method) {
  switch (method) {
    case UncertaintyMethod::kHac: return "hac";
    case UncertaintyMethod::kWhite: return "white";
    case UncertaintyMethod::kHacAndLogs: return "hac_and_logs";
  }
  return "hac";
}

std::vector<std::string> RequiredSignals(ModelKind kind) {
  if (kind == ModelKind::kRig) return {"t", "q_load", "q_motor", "tau_motor"};
  return {"t", "q", "tau"};
}

std::vector<std::string> OptionalSignals(ModelKind kind) {
  if (kind == ModelKind::kRig) return {"tau_load"};
  return {};
}

const std::vector<ParameterInfo>& ParameterTable(ModelKind kind, GravitySign gravity) {
  // The rig's signs are models::ValidityProblems(RigParameters): inertias, stiffness and the
  // joint damping k_d (Eq. (51) divides by it) > 0; frictions >= 0; the gravity torque >= 0
  // (gravity_sign: non_negative) or of either sign (any: an offset's row); the sensor offsets
  // (torque sensor, load-encoder zero) and the constant link torque have either sign. The
  // rigid axis: inertia M > 0, frictions >= 0, force offset either sign.
  // Start floors: the smallest output-error start (an equation-error value below it, or not
  // finite, starts there), about 1e-3 of the example rig's values.
  using S = ParameterSign;
  auto row = [](const char* name, S sign, double floor, bool log_scaled, bool drawn_signed = false) {
    ParameterInfo p;
    p.name = name;
    p.sign = sign;
    p.start_floor = floor;
    p.log_scaled = log_scaled;
    p.drawn_signed = drawn_signed;
    return p;
  };
  auto rig = [&](const ParameterInfo& gravity_row) {
    return std::vector<ParameterInfo>{
        row("J_load", S::kPositive, 1e-3, true),       row("b_load", S::kNonNegative, 1e-4, true),
        gravity_row,                                   row("k_s", S::kPositive, 1.0, true),
        row("k_d", S::kPositive, 1e-3, true),          row("J_motor", S::kPositive, 1e-6, true),
        row("b_motor", S::kNonNegative, 1e-7, true),   row("tau_c_motor", S::kNonNegative, 1e-5, true),
        row("tau_sensor_offset", S::kAny, 0.0, false), row("q_load_offset", S::kAny, 0.0, false),
        row("tau_load_bias", S::kAny, 0.0, false)};
  };
  static const std::vector<ParameterInfo> kRig = rig(row("g_load", S::kNonNegative, 1e-2, true));
  static const std::vector<ParameterInfo> kRigSignedGravity = rig(row("g_load", S::kAny, 0.0, false, true));
  static const std::vector<ParameterInfo> kRigidAxis = {
      row("M", S::kPositive, 1e-3, true), row("F_v", S::kNonNegative, 1e-3, true),
      row("F_c", S::kNonNegative, 1e-3, true), row("offset", S::kAny, 0.0, false)};
  if (kind != ModelKind::kRig) return kRigidAxis;
  return gravity == GravitySign::kAny ? kRigSignedGravity : kRig;
}

std::vector<std::string> ParameterNames(ModelKind kind) {
  std::vector<std::string> names;
  for (const ParameterInfo& p : ParameterTable(kind, GravitySign::kNonNegative)) names.push_back(p.name);
  return names;
}

ParameterSign RequiredSign(ModelKind kind, GravitySign gravity, const std::string& name) {
  for (const ParameterInfo& p : ParameterTable(kind, gravity)) {
    if (p.name == name) return p.sign;
  }
  return ParameterSign::kAny;
}

namespace {

// `initial`, `lower` or `upper` of parameter `name` against the sign the model requires.
// An upper bound must be > 0 even for a parameter that may be 0: [.., 0] leaves only 0,
// which is `fixed: true` with `initial: 0`.
void CheckParameterSign(const io::YamlNode& value, const std::string& name, ParameterSign sign,
                        const std::string& field) {
  const std::optional<io::YamlNode> node = value.Find(field);
  if (!node || sign == ParameterSign::kAny) return;
  const double v = node->AsDouble();
  const bool strict = sign == ParameterSign::kPositive || field == "upper";
  if (strict ? v > 0.0 : v >= 0.0) return;
  const std::string why =
      sign == ParameterSign::kPositive
          ? fmt::format("{} must be positive for the model", name)
          : fmt::format("{} may be 0 but not negative{}{}", name,
                        field == "upper" ? "; an upper bound of 0 leaves only 0, write "
                                           "{initial: 0, fixed: true} for that"
                                         : "",
                        name == "g_load" ? "; a gravity whose zero is not the encoder's takes "
                                           "either sign with `gravity_sign: any`"
                                         : "");
  node->Fail(fmt::format("expected a number {} 0 ({}), found {}", strict ? ">" : ">=", why,
                         io::FormatDouble(v)));
}

// A column's scale: a unit factor, so its magnitude within [1e-9, 1e9] (rad per encoder
// count of a 32-bit encoder is 1.5e-9; a gear ratio, counts per revolution or mN m per N m
// stay far inside); negative only for an angle or torque counted the other way round (the
// frame check's remedy), never for the time.
void CheckScale(const io::YamlNode& node, const std::string& signal, double scale) {
  constexpr double kSmallest = 1e-9, kLargest = 1e9;
  if (signal == "t" && !(scale > 0.0)) {
    node.Fail(fmt::format("expected a positive time scale (s per unit of the time column), "
                          "found {}", io::FormatDouble(scale)));
  }
  if (scale == 0.0) {
    node.Fail("expected a non-zero scale (a unit factor: signal = scale x column), found 0");
  }
  const double magnitude = std::abs(scale);
  if (magnitude >= kSmallest && magnitude <= kLargest) return;
  node.Fail(fmt::format("expected a unit factor of magnitude within [{:g}, {:g}] (signal = "
                        "scale x column), found {}",
                        kSmallest, kLargest, io::FormatDouble(scale)));
}

// validation_horizon (and its line), uncertainty, min_fit_percent, max_residual_rms,
// max_iterations.
void ReadValidationAndLimits(const io::YamlNode& id, ExperimentSpec* spec) {
  spec->validation_horizon =
      id.GetDoubleOr("validation_horizon", spec->validation_horizon, io::NumberRule::Positive());
  if (const auto node = id.Find("validation_horizon")) spec->validation_horizon_line = node->line();
  if (const auto node = id.Find("uncertainty")) {
    const std::string choice = node->AsChoice({"hac_and_logs", "hac", "white"});
    spec->uncertainty = choice == "hac"     ? UncertaintyMethod::kHac
                        : choice == "white" ? UncertaintyMethod::kWhite
                                            : UncertaintyMethod::kHacAndLogs;
  }
  spec->min_fit_percent = id.GetDoubleOr("min_fit_percent", spec->min_fit_percent,
                                         io::NumberRule::Between(-1e9, 100.0));
  // At least 1, the data's own noise level: a limit below it would ask a fit to be closer to
  // its log than the log's noise, which only the bias of the noise estimate can grant (fits
  // that explain their logs measure 0.57-1.3: the high-frequency estimate is not the noise).
  spec->max_residual_rms = id.GetDoubleOr("max_residual_rms", spec->max_residual_rms,
                                          io::NumberRule::Between(1.0, 1e6));
  if (const auto node = id.Find("max_iterations")) spec->max_iterations = node->AsInt(1, 100000);
  if (const auto node = id.Find("max_samples")) {
    spec->max_samples = node->AsInt(50, 1000000000);
    spec->key_lines["max_samples"] = node->line();
  }
  if (const auto node = id.Find("shooting_substeps")) {
    spec->shooting_substeps = node->IsScalar() && node->AsString() == "auto" ? 0 : node->AsInt(1, 1000);
    spec->key_lines["shooting_substeps"] = node->line();
  }
}

// alignment: auto, off, or the given delays {q_load, tau_motor, tau_load} (s, rig only).
void ReadAlignment(const io::YamlNode& id, ModelKind kind, ExperimentSpec* spec) {
  const auto node = id.Find("alignment");
  if (!node) return;
  if (node->IsScalar()) {
    spec->alignment =
        node->AsChoice({"auto", "off"}) == "auto" ? AlignmentMode::kAuto : AlignmentMode::kOff;
    return;
  }
  if (kind != ModelKind::kRig) node->Fail("channel delays are for the rig model only");
  node->ExpectKeys({"q_load", "tau_motor", "tau_load"});
  spec->alignment = AlignmentMode::kGiven;
  for (const auto& [key, value] : node->Entries()) {
    spec->given_delays[key] = value.AsDouble(io::NumberRule::Between(-1.0, 1.0));
    spec->key_lines["alignment." + key] = value.line();
  }
}

// constants, columns and ranges: how the logs map onto the model's `signals`.
void ReadSignals(const io::YamlNode& id, const std::vector<std::string>& signals,
                 ExperimentSpec* spec) {
  if (const auto node = id.Find("constants")) {
    node->ExpectKeys({"gear_ratio", "coulomb_velocity"});
    for (const auto& [key, value] : node->Entries()) {
      spec->constants[key] = key == "coulomb_velocity" ? io::ReadCoulombVelocity(value)
                                                       : value.AsDouble(io::NumberRule::Positive());
    }
  }
  if (const auto node = id.Find("columns")) {
    node->ExpectKeys(signals);
    for (const auto& [key, value] : node->Entries()) {
      value.ExpectKeys({"column", "scale"});
      ColumnMapping mapping;
      mapping.column = value.GetString("column");
      mapping.scale = value.GetDoubleOr("scale", 1.0);
      if (const auto scale = value.Find("scale")) {
        CheckScale(*scale, key, mapping.scale);
        spec->key_lines["columns." + key + ".scale"] = scale->line();
      }
      spec->columns[key] = mapping;
    }
  }
  if (const auto node = id.Find("ranges")) {
    node->ExpectKeys(signals);
    for (const auto& [key, value] : node->Entries()) {
      const std::vector<double> range = value.AsDoubleList({}, 2);
      if (!(range[0] < range[1])) value.Fail("expected [lower, upper] with lower < upper");
      spec->ranges[key] = {range[0], range[1]};
    }
  }
}

PreprocessingSpec ReadPreprocessing(const io::YamlNode& node, ExperimentSpec* spec) {
  PreprocessingSpec pre;
  node.ExpectKeys(
      {"cutoff_hz", "order", "decimation", "decimation_filter", "trim_start", "trim_end"});
  if (const auto f = node.Find("decimation_filter")) {
    pre.decimation_filter = f->AsChoice({"none", "chebyshev"}) == "chebyshev"
                                ? DecimationFilter::kChebyshev
                                : DecimationFilter::kNone;
  }
  pre.cutoff_hz = node.FindDouble("cutoff_hz", io::NumberRule::Positive());
  if (const auto c = node.Find("cutoff_hz")) spec->key_lines["preprocessing.cutoff_hz"] = c->line();
  if (const auto order = node.Find("order")) {
    pre.order = order->AsInt(2, 8);
    if (pre.order % 2 != 0) order->Fail("expected an even order (2, 4, 6, 8)");
  }
  if (const auto d = node.Find("decimation")) pre.decimation = d->AsInt(1, 1000);
  pre.trim_start = node.GetDoubleOr("trim_start", 0.0, io::NumberRule::NonNegative());
  pre.trim_end = node.GetDoubleOr("trim_end", 0.0, io::NumberRule::NonNegative());
  return pre;
}

// method, segment_duration, output_error_decimation, loss.
void ReadMethod(const io::YamlNode& id, ExperimentSpec* spec) {
  if (const auto node = id.Find("method")) {
    spec->output_error = node->AsChoice({"output_error", "equation_error"}) == "output_error";
  }
  spec->segment_duration =
      id.GetDoubleOr("segment_duration", spec->segment_duration, io::NumberRule::Positive());
  if (const auto node = id.Find("output_error_decimation")) {
    spec->output_error_decimation = node->AsInt(1, 100);
  }
  if (const auto node = id.Find("loss")) {
    node->ExpectKeys({"type", "scale"});
    const std::string type = node->Get("type").AsChoice({"none", "huber", "cauchy"});
    spec->loss = type == "none"    ? LossKind::kNone
                 : type == "huber" ? LossKind::kHuber
                                   : LossKind::kCauchy;
    spec->loss_scale = node->GetDoubleOr("scale", spec->loss_scale, io::NumberRule::Positive());
  }
  if (const auto node = id.Find("starts")) {
    node->ExpectKeys({"count", "factor", "seed"});
    spec->key_lines["starts"] = node->line();
    if (const auto count = node->Find("count")) spec->starts.count = count->AsInt(1, 1000);
    if (const auto factor = node->Find("factor")) {
      spec->starts.factor = factor->AsDouble(io::NumberRule::Between(1.0, 1e6));
      if (!(spec->starts.factor > 1.0)) factor->Fail("expected a factor above 1, found 1");
    }
    if (const auto seed = node->Find("seed")) spec->starts.seed = seed->AsInt(0, 2147483647);
  }
  if (const auto node = id.Find("jackknife")) {
    node->ExpectKeys({"blocks"});
    spec->key_lines["jackknife"] = node->line();
    spec->jackknife.blocks = node->Get("blocks").AsInt(2, 50);
  }
}

// A prior: {mean, sigma} (Gaussian, parameter units; the mean against the parameter's sign
// rule) or {median, factor} (log-normal; only for a parameter that must be positive).
PriorSpec ReadPrior(const io::YamlNode& prior, const std::string& name, ParameterSign sign) {
  prior.ExpectKeys({"mean", "sigma", "median", "factor"});
  const bool log_normal = prior.Find("median") || prior.Find("factor");
  PriorSpec spec;
  if (!log_normal) {
    if (!prior.Find("mean") || !prior.Find("sigma")) {
      prior.Fail("a prior needs both 'mean' and 'sigma' (parameter units)");
    }
    CheckParameterSign(prior, name, sign, "mean");
    spec.mean = prior.Get("mean").AsDouble();
    spec.sigma = prior.Get("sigma").AsDouble(io::NumberRule::Positive());
    return spec;
  }
  for (const char* gaussian : {"mean", "sigma"}) {
    if (const auto key = prior.Find(gaussian)) {
      key->Fail(fmt::format(
          "a prior is either Gaussian {{mean, sigma}} or log-normal {{median, factor}}; '{}' "
          "does not go with 'median' or 'factor'",
          gaussian));
    }
  }
  if (!prior.Find("median") || !prior.Find("factor")) {
    prior.Fail("a log-normal prior needs both 'median' (parameter units) and 'factor' (> 1)");
  }
  if (sign != ParameterSign::kPositive) {
    prior.Get("median").Fail(fmt::format(
        "a log-normal prior {{median, factor}} is for a parameter that must be positive; {} may "
        "be {}, give it a Gaussian prior {{mean, sigma}}",
        name, sign == ParameterSign::kAny ? "0 or negative" : "0"));
  }
  spec.kind = PriorKind::kLogNormal;
  spec.median = prior.Get("median").AsDouble(io::NumberRule::Positive());
  const double factor = prior.Get("factor").AsDouble();
  if (!(factor > 1.0) || !std::isfinite(factor)) {
    prior.Get("factor").Fail(fmt::format(
        "expected a number > 1 (the factor within which the parameter lies at one sigma), found {}",
        io::FormatDouble(factor)));
  }
  spec.factor = factor;
  return spec;
}

// One entry of `parameters`: initial, fixed, lower, upper and prior of parameter `name`,
// each against the parameter's sign rule, the bounds ordered and holding `initial`.
ParameterSpec ReadParameter(const io::YamlNode& value, const std::string& name, ModelKind kind,
                            GravitySign gravity) {
  value.ExpectKeys({"initial", "fixed", "lower", "upper", "prior"});
  const ParameterSign sign = RequiredSign(kind, gravity, name);
  for (const char* field : {"initial", "lower", "upper"})
    CheckParameterSign(value, name, sign, field);
  ParameterSpec p;
  p.initial = value.FindDouble("initial");
  p.fixed = value.GetBoolOr("fixed", false);
  p.lower = value.FindDouble("lower");
  p.upper = value.FindDouble("upper");
  if (p.fixed && !p.initial) value.Fail("a fixed parameter needs an 'initial' value");
  if (const auto prior = value.Find("prior")) {
    if (p.fixed) {
      prior->Fail(
          "a fixed parameter has no prior: drop 'fixed: true' to let the data and "
          "the prior decide it, or drop the prior");
    }
    p.prior = ReadPrior(*prior, name, sign);
  }
  if (p.lower && p.upper && !(*p.lower < *p.upper)) {
    value.Fail(fmt::format("expected lower < upper, found {} and {}", *p.lower, *p.upper));
  }
  if (p.initial && ((p.lower && *p.initial < *p.lower) || (p.upper && *p.initial > *p.upper))) {
    value.Get("initial").Fail(
        fmt::format("expected 'initial' within [lower, upper] = [{}, {}], found {}",
                    p.lower ? io::FormatDouble(*p.lower) : "-inf",
                    p.upper ? io::FormatDouble(*p.upper) : "inf", io::FormatDouble(*p.initial)));
  }
  return p;
}

// parameters: every entry (ReadParameter), then the rules across the spec: tau_load_bias
// only with `load_bias: estimate`, a prior only with the output error.
void ReadParameters(const io::YamlNode& node, ModelKind kind, ExperimentSpec* spec) {
  node.ExpectKeys(ParameterNames(kind));
  for (const auto& [key, value] : node.Entries()) {
    spec->parameters[key] = ReadParameter(value, key, kind, spec->gravity_sign);
    for (const char* field : {"lower", "upper", "prior"}) {
      if (const auto entry = value.Find(field)) {
        spec->key_lines["parameters." + key + "." + field] = entry->line();
      }
    }
  }
  if (const auto bias = node.Find("tau_load_bias"); bias && spec->load_bias == LoadBias::kOff) {
    bias->Fail(
        "tau_load_bias is held at 0 unless the spec says `load_bias: estimate` "
        "(identification.load_bias)");
  }
  if (spec->output_error) return;
  for (const auto& [key, value] : node.Entries()) {
    if (const auto prior = value.Find("prior")) {
      prior->Fail(
          "a prior acts in the output error only (method: output_error, the "
          "default); the equation error has no prior residual");
    }
  }
}

// The keys are read in this order, so that of two bad values the first named here is the one
// reported.
ExperimentSpec FromRoot(const io::YamlNode& root, const std::string& source) {
  ExperimentSpec spec;
  spec.source = source;
  root.ExpectKeys({"identification"});
  const io::YamlNode id = root.Get("identification");
  id.ExpectKeys({"model", "constants", "columns", "ranges", "max_jitter", "preprocessing", "method",
                 "segment_duration", "output_error_decimation", "loss", "parameters",
                 "min_fit_percent", "max_residual_rms", "max_iterations", "alignment",
                 "uncertainty", "load_bias", "gravity_sign", "validation_horizon", "max_samples",
                 "shooting_substeps", "starts", "jackknife"});
  ReadValidationAndLimits(id, &spec);
  if (const auto node = id.Find("model")) {
    spec.key_lines["model"] = node->line();
    spec.model =
        node->AsChoice({"rig", "rigid_axis"}) == "rig" ? ModelKind::kRig : ModelKind::kRigidAxis;
  }
  const ModelKind kind = spec.model.value_or(ModelKind::kRig);
  ReadAlignment(id, kind, &spec);
  if (const auto node = id.Find("load_bias")) {
    if (kind != ModelKind::kRig) node->Fail("the constant link torque is for the rig model only");
    spec.key_lines["load_bias"] = node->line();
    spec.load_bias =
        node->AsChoice({"off", "estimate"}) == "estimate" ? LoadBias::kEstimate : LoadBias::kOff;
  }
  if (const auto node = id.Find("gravity_sign")) {
    if (kind != ModelKind::kRig) node->Fail("g_load, the gravity torque, is the rig model's only");
    spec.key_lines["gravity_sign"] = node->line();
    spec.gravity_sign = node->AsChoice({"non_negative", "any"}) == "any" ? GravitySign::kAny
                                                                          : GravitySign::kNonNegative;
  }
  std::vector<std::string> signals = RequiredSignals(kind);
  for (const std::string& s : OptionalSignals(kind)) signals.push_back(s);
  ReadSignals(id, signals, &spec);
  spec.max_jitter = id.GetDoubleOr("max_jitter", spec.max_jitter, io::NumberRule::Positive());
  if (const auto node = id.Find("preprocessing")) spec.preprocessing = ReadPreprocessing(*node, &spec);
  ReadMethod(id, &spec);
  if (const auto node = id.Find("parameters")) {
    spec.key_lines["parameters"] = node->line();
    ReadParameters(*node, kind, &spec);
  }
  return spec;
}

}  // namespace

void HoldSwitchedOffParameters(ModelKind kind, ExperimentSpec* spec) {
  if (kind != ModelKind::kRig || spec->load_bias != LoadBias::kOff) return;
  ParameterSpec held;
  held.initial = 0.0;
  held.fixed = true;
  spec->parameters["tau_load_bias"] = held;
}

SpecKeyLocation LocateSpecKey(const ExperimentSpec& spec, const std::string& key) {
  if (const auto flag = spec.key_flags.find(key); flag != spec.key_flags.end()) {
    return {flag->second, 0, flag->second};
  }
  const auto line = spec.key_lines.find(key);
  return {spec.source, line == spec.key_lines.end() ? 0 : line->second, "identification." + key};
}

ExperimentSpec LoadExperimentSpec(const std::string& path) {
  return FromRoot(io::YamlNode::LoadFile(path), path);
}

ExperimentSpec ParseExperimentSpec(const std::string& text, const std::string& source_name) {
  return FromRoot(io::YamlNode::Parse(text, source_name), source_name);
}

}  // namespace ninatune::identification
