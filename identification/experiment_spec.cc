#include "identification/experiment_spec.h"

#include <fmt/format.h>

#include "src/io/yaml_reader.h"

namespace ninatune::identification {

const char* ModelKindName(ModelKind kind) {
  return kind == ModelKind::kRig ? "rig" : "rigid_axis";
}

std::vector<std::string> RequiredSignals(ModelKind kind) {
  if (kind == ModelKind::kRig) return {"t", "q_load", "q_motor", "tau_motor"};
  return {"t", "q", "tau"};
}

std::vector<std::string> OptionalSignals(ModelKind kind) {
  if (kind == ModelKind::kRig) return {"tau_load"};
  return {};
}

std::vector<std::string> ParameterNames(ModelKind kind) {
  if (kind == ModelKind::kRig) {
    return {"J_load", "b_load",  "g_load",      "k_s",
            "k_d",    "J_motor", "b_motor", "tau_c_motor", "tau_sensor_offset"};
  }
  return {"M", "F_v", "F_c", "offset"};
}

namespace {

ExperimentSpec FromRoot(const io::YamlNode& root, const std::string& source) {
  ExperimentSpec spec;
  spec.source = source;
  root.ExpectKeys({"identification"});
  const io::YamlNode id = root.Get("identification");
  id.ExpectKeys({"model", "constants", "columns", "ranges", "max_jitter", "preprocessing",
                 "method", "segment_duration", "output_error_decimation", "loss", "parameters"});
  if (const auto node = id.Find("model")) {
    spec.model = node->AsChoice({"rig", "rigid_axis"}) == "rig" ? ModelKind::kRig
                                                               : ModelKind::kRigidAxis;
  }
  const ModelKind kind = spec.model.value_or(ModelKind::kRig);
  std::vector<std::string> signals = RequiredSignals(kind);
  for (const std::string& s : OptionalSignals(kind)) signals.push_back(s);
  if (const auto node = id.Find("constants")) {
    node->ExpectKeys({"gear_ratio", "coulomb_velocity"});
    for (const auto& [key, value] : node->Entries()) {
      spec.constants[key] = value.AsDouble(io::NumberRule::Positive());
    }
  }
  if (const auto node = id.Find("columns")) {
    node->ExpectKeys(signals);
    for (const auto& [key, value] : node->Entries()) {
      value.ExpectKeys({"column", "scale"});
      ColumnMapping mapping;
      mapping.column = value.GetString("column");
      mapping.scale = value.GetDoubleOr("scale", 1.0);
      if (mapping.scale == 0.0) value.Get("scale").Fail("expected a non-zero scale, found 0");
      spec.columns[key] = mapping;
    }
  }
  if (const auto node = id.Find("ranges")) {
    node->ExpectKeys(signals);
    for (const auto& [key, value] : node->Entries()) {
      const std::vector<double> range = value.AsDoubleList({}, 2);
      if (!(range[0] < range[1])) value.Fail("expected [lower, upper] with lower < upper");
      spec.ranges[key] = {range[0], range[1]};
    }
  }
  spec.max_jitter = id.GetDoubleOr("max_jitter", spec.max_jitter, io::NumberRule::Positive());
  if (const auto node = id.Find("preprocessing")) {
    node->ExpectKeys({"cutoff_hz", "order", "decimation", "trim_start", "trim_end"});
    spec.preprocessing.cutoff_hz = node->FindDouble("cutoff_hz", io::NumberRule::Positive());
    if (const auto order = node->Find("order")) {
      spec.preprocessing.order = order->AsInt(2, 8);
      if (spec.preprocessing.order % 2 != 0) order->Fail("expected an even order (2, 4, 6, 8)");
    }
    if (const auto d = node->Find("decimation")) spec.preprocessing.decimation = d->AsInt(1, 1000);
    spec.preprocessing.trim_start =
        node->GetDoubleOr("trim_start", 0.0, io::NumberRule::NonNegative());
    spec.preprocessing.trim_end = node->GetDoubleOr("trim_end", 0.0, io::NumberRule::NonNegative());
  }
  if (const auto node = id.Find("method")) {
    spec.output_error = node->AsChoice({"output_error", "equation_error"}) == "output_error";
  }
  spec.segment_duration =
      id.GetDoubleOr("segment_duration", spec.segment_duration, io::NumberRule::Positive());
  if (const auto node = id.Find("output_error_decimation")) {
    spec.output_error_decimation = node->AsInt(1, 100);
  }
  if (const auto node = id.Find("loss")) {
    node->ExpectKeys({"type", "scale"});
    const std::string type = node->Get("type").AsChoice({"none", "huber", "cauchy"});
    spec.loss = type == "none" ? LossKind::kNone
                : type == "huber" ? LossKind::kHuber
                                  : LossKind::kCauchy;
    spec.loss_scale = node->GetDoubleOr("scale", spec.loss_scale, io::NumberRule::Positive());
  }
  if (const auto node = id.Find("parameters")) {
    const std::vector<std::string> names = ParameterNames(kind);
    node->ExpectKeys(names);
    for (const auto& [key, value] : node->Entries()) {
      value.ExpectKeys({"initial", "fixed", "lower", "upper"});
      ParameterSpec p;
      p.initial = value.FindDouble("initial");
      p.fixed = value.GetBoolOr("fixed", false);
      p.lower = value.FindDouble("lower");
      p.upper = value.FindDouble("upper");
      if (p.fixed && !p.initial) value.Fail("a fixed parameter needs an 'initial' value");
      if (p.lower && p.upper && !(*p.lower < *p.upper)) {
        value.Fail(fmt::format("expected lower < upper, found {} and {}", *p.lower, *p.upper));
      }
      if (p.initial && ((p.lower && *p.initial < *p.lower) || (p.upper && *p.initial > *p.upper))) {
        value.Fail("'initial' lies outside [lower, upper]");
      }
      spec.parameters[key] = p;
    }
  }
  return spec;
}

}  // namespace

ExperimentSpec LoadExperimentSpec(const std::string& path) {
  return FromRoot(io::YamlNode::LoadFile(path), path);
}

ExperimentSpec ParseExperimentSpec(const std::string& text, const std::string& source_name) {
  return FromRoot(io::YamlNode::Parse(text, source_name), source_name);
}

}  // namespace ninatune::identification
