#include "src/io/gains_file.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <optional>
#include <vector>

#include "src/core/check.h"
#include "src/core/input_error.h"
#include "src/io/atomic_file.h"
#include "src/io/yaml_reader.h"
#include "src/io/yaml_writer.h"

namespace ninatune::io {
namespace {

using controllers::ControllerConfig;
using controllers::InverseMap;
using controllers::NinaGains;
using controllers::NinaSubsystem;
using controllers::FtSmcGains;
using controllers::FtSmcOptions;
using controllers::RbfnOptions;
using Object = JsonValue::Object;

constexpr std::string_view kWHat0 = "W_hat0";
constexpr std::string_view kFHat0 = "F_hat0";

// Positivity per gain (Fields() names): the filter corner, the feedback gain and the shaping
// factor must be > 0 (sigma divides by theta_s); the adaptation gains may be 0 (no adaptation).
NumberRule GainRule(std::string_view name) {
  return name == "A" || name == "B" ? NumberRule::NonNegative() : NumberRule::Positive();
}

using controllers::SubsystemSide;

// "load_3" -> {kLoad, 2}; nullopt for anything else.
std::optional<std::pair<SubsystemSide, int>> ParseSubsystemName(const std::string& name) {
  std::string_view rest;
  SubsystemSide side = SubsystemSide::kLoad;
  if (name.rfind("load_", 0) == 0) {
    rest = std::string_view(name).substr(5);
  } else if (name.rfind("motor_", 0) == 0) {
    rest = std::string_view(name).substr(6);
    side = SubsystemSide::kMotor;
  } else {
    return std::nullopt;
  }
  int joint = 0;
  const auto [end, error] = std::from_chars(rest.data(), rest.data() + rest.size(), joint);
  if (error != std::errc() || end != rest.data() + rest.size() || joint < 1 || rest[0] == '0') {
    return std::nullopt;
  }
  return std::make_pair(side, joint - 1);
}

std::vector<std::string> SubsystemKeys(controllers::ControllerType type) {
  std::vector<std::string> keys = {"name"};
  switch (type) {
    case controllers::ControllerType::kNina:
      for (const auto& field : NinaGains<double>::Fields()) keys.emplace_back(field.name);
      keys.emplace_back(kFHat0);
      keys.emplace_back(kWHat0);
      break;
    case controllers::ControllerType::kFtSmc:
      for (const auto& field : FtSmcGains<double>::Fields()) keys.emplace_back(field.name);
      break;
    case controllers::ControllerType::kRbfn:
      keys.insert(keys.end(), {"Lambda", "K"});
      break;
  }
  return keys;
}

// FT-SMC channel: Lambda, K > 0; k1, k2 >= 0; the fast-terminal term is optional (off).
FtSmcGains<double> ReadFtSmcSubsystem(const YamlNode& node) {
  FtSmcGains<double> g;
  g.Lambda = node.GetDouble("Lambda", NumberRule::Positive());
  g.K = node.GetDouble("K", NumberRule::Positive());
  g.k1 = node.GetDouble("k1", NumberRule::NonNegative());
  g.k2 = node.GetDouble("k2", NumberRule::NonNegative());
  if (const auto v = node.FindDouble("terminal_lambda", NumberRule::NonNegative())) g.terminal_lambda = *v;
  if (const auto v = node.FindDouble("terminal_gamma", NumberRule::Between(0.5, 1.0))) {
    if (*v >= 1.0) node.Get("terminal_gamma").Fail(fmt::format("expected 1/2 <= gamma < 1, found {}", *v));
    g.terminal_gamma = *v;
  }
  return g;
}

controllers::RbfnJointGains ReadRbfnSubsystem(const YamlNode& node) {
  controllers::RbfnJointGains g;
  g.Lambda = node.GetDouble("Lambda", NumberRule::Positive());
  g.K = node.GetDouble("K", NumberRule::Positive());
  return g;
}

FtSmcOptions ReadFtSmcOptions(const YamlNode& node, FtSmcOptions o) {
  node.ExpectKeys({"boundary_layer", "reference_shaping", "differentiator_lipschitz"});
  if (const auto v = node.FindDouble("boundary_layer", NumberRule::NonNegative())) o.boundary_layer = *v;
  if (const auto v = node.FindDouble("reference_shaping", NumberRule::NonNegative())) o.reference_shaping = *v;
  if (const auto v = node.FindDouble("differentiator_lipschitz", NumberRule::NonNegative())) {
    o.differentiator_lipschitz = *v;
  }
  return o;
}

RbfnOptions ReadRbfnOptions(const YamlNode& node, RbfnOptions o) {
  node.ExpectKeys({"units", "width", "gamma", "kappa", "input_scale", "ref_ddot_filter"});
  if (const auto units = node.Find("units")) o.units = units->AsInt(1, 16);
  if (const auto v = node.FindDouble("width", NumberRule::Positive())) o.width = *v;
  if (const auto v = node.FindDouble("gamma", NumberRule::NonNegative())) o.gamma = *v;
  if (const auto v = node.FindDouble("kappa", NumberRule::NonNegative())) o.kappa = *v;
  if (const auto scale = node.Find("input_scale")) {
    const std::vector<double> values = scale->AsDoubleList(NumberRule::Positive(), 4);
    std::copy(values.begin(), values.end(), o.input_scale.begin());
  }
  if (const auto v = node.FindDouble("ref_ddot_filter", NumberRule::NonNegative())) o.ref_ddot_filter = *v;
  return o;
}

// `ftsmc: {load: {...}, motor: {...}}` or `rbfn: {...}`: per-side options of a baseline.
template <typename Options, typename Reader>
void ReadSideOptions(const YamlNode& controller, std::string_view key, Reader read, Options* load,
                     Options* motor) {
  const std::optional<YamlNode> node = controller.Find(key);
  if (!node) return;
  node->ExpectKeys({"load", "motor"});
  if (const auto l = node->Find("load")) *load = read(*l, *load);
  if (const auto m = node->Find("motor")) *motor = read(*m, *motor);
}

NinaSubsystem ReadSubsystem(const YamlNode& node) {
  NinaSubsystem subsystem;
  for (const auto& field : NinaGains<double>::Fields()) {
    subsystem.gains.*(field.member) = node.GetDouble(field.name, GainRule(field.name));
  }
  subsystem.fs_hat0 = node.GetDoubleOr(kFHat0, 0.0);
  subsystem.w_hat0 = node.GetDoubleOr(kWHat0, 0.0);
  return subsystem;
}

InverseMap ReadInverseMap(const YamlNode& node) {
  node.ExpectKeys({"k_s", "k_d"});
  InverseMap map;
  map.k_s = node.GetDouble("k_s", NumberRule::Positive());
  map.k_d = node.GetDouble("k_d", NumberRule::Positive());
  return map;
}

std::vector<InverseMap> ReadInverseMaps(const YamlNode& node, int num_joints) {
  if (node.IsMap()) {
    if (num_joints != 1) {
      node.Fail(
          fmt::format("expected a list of {} maps {{k_s, k_d}} (one per joint), found one "
                      "map",
                      num_joints));
    }
    return {ReadInverseMap(node)};
  }
  if (!node.IsList()) {
    node.Fail(fmt::format("expected a map {{k_s, k_d}} or a list of them (one per joint), found {}",
                          node.Describe()));
  }
  const std::vector<YamlNode> elements = node.Elements();
  if (static_cast<int>(elements.size()) != num_joints) {
    node.Fail(fmt::format("expected {} inverse map{} (one per joint), found {}", num_joints,
                          num_joints == 1 ? "" : "s", node.Describe()));
  }
  std::vector<InverseMap> maps;
  for (const YamlNode& element : elements) maps.push_back(ReadInverseMap(element));
  return maps;
}

// A number (every joint) or a list with one entry per joint; N m, >= 0.
std::vector<double> ReadLimit(const YamlNode& node, int num_joints) {
  const std::size_t n = static_cast<std::size_t>(num_joints);
  if (node.IsList()) return node.AsDoubleList(NumberRule::NonNegative(), n);
  if (!node.IsScalar()) {
    node.Fail(fmt::format("expected a torque limit in N m (a number, or a list of {}), found {}", n,
                          node.Describe()));
  }
  return std::vector<double>(n, node.AsDouble(NumberRule::NonNegative()));
}

std::string CarriedMap(const YamlNode& root, std::string_view key) {
  const std::optional<YamlNode> node = root.Find(key);
  if (!node) return {};
  node->ExpectMap();
  return node->ToYamlText();
}

GainsFile ReadGains(const YamlNode& root) {
  root.ExpectKeys({"controller", "provenance", "stability"});
  GainsFile result;
  result.provenance_yaml = CarriedMap(root, "provenance");
  result.stability_yaml = CarriedMap(root, "stability");

  const YamlNode node = root.Get("controller");
  node.ExpectKeys({"type", "sample_time", "inverse_map", "torque_limit", "conditional_integration",
                   "subsystems", "ftsmc", "rbfn"});
  ControllerConfig& config = result.controller;
  const std::string type = node.Get("type").AsChoice({"nina", "ftsmc", "rbfn"});
  config.type = type == "ftsmc"  ? controllers::ControllerType::kFtSmc
                : type == "rbfn" ? controllers::ControllerType::kRbfn
                                 : controllers::ControllerType::kNina;
  for (const char* block : {"ftsmc", "rbfn"}) {
    if (block != type) {
      if (const auto other = node.Find(block)) {
        other->Fail(fmt::format("the '{}' block belongs to type {}, but this controller is {}",
                                block, block, type));
      }
    }
  }
  ReadSideOptions(node, "ftsmc", ReadFtSmcOptions, &config.ftsmc_load_options,
                  &config.ftsmc_motor_options);
  ReadSideOptions(node, "rbfn", ReadRbfnOptions, &config.rbfn_load_options,
                  &config.rbfn_motor_options);
  if (const auto sample_time = node.FindDouble("sample_time", NumberRule::Positive())) {
    config.sample_time = *sample_time;
  }
  config.conditional_integration = node.GetBoolOr("conditional_integration", true);

  // Subsystems first: they fix the number of joints.
  const YamlNode list = node.Get("subsystems");
  const std::vector<YamlNode> entries = list.Elements();
  if (entries.empty()) list.Fail("expected at least the subsystems load_1 and motor_1, found none");
  const std::vector<std::string> keys = SubsystemKeys(config.type);
  std::map<std::pair<SubsystemSide, int>, YamlNode> by_name;
  int num_joints = 0;
  for (const YamlNode& entry : entries) {
    entry.ExpectKeys(keys);
    const YamlNode name_node = entry.Get("name");
    const std::string name = name_node.AsString();
    const auto parsed = ParseSubsystemName(name);
    if (!parsed) {
      name_node.Fail(
          fmt::format("expected a subsystem name load_<j> or motor_<j> (joint j from 1, "
                      "e.g. load_1, motor_1), found '{}'",
                      name));
    }
    if (const auto it = by_name.find(*parsed); it != by_name.end()) {
      name_node.Fail(fmt::format("duplicate subsystem '{}' (first given on line {})", name,
                                 it->second.line()));
    }
    by_name.emplace(*parsed, entry);
    num_joints = std::max(num_joints, parsed->second + 1);
  }
  for (int j = 0; j < num_joints; ++j) {
    for (const SubsystemSide side : controllers::kSubsystemSides) {
      if (by_name.count({side, j}) == 0) {
        list.Fail(
            fmt::format("missing subsystem '{}': every joint 1..{} needs both load_j and "
                        "motor_j",
                        controllers::SubsystemName(side, j), num_joints));
      }
    }
    const YamlNode& load = by_name.at({SubsystemSide::kLoad, j});
    const YamlNode& motor = by_name.at({SubsystemSide::kMotor, j});
    switch (config.type) {
      case controllers::ControllerType::kNina:
        config.load.push_back(ReadSubsystem(load));
        config.motor.push_back(ReadSubsystem(motor));
        break;
      case controllers::ControllerType::kFtSmc:
        config.ftsmc_load.push_back(ReadFtSmcSubsystem(load));
        config.ftsmc_motor.push_back(ReadFtSmcSubsystem(motor));
        break;
      case controllers::ControllerType::kRbfn:
        config.rbfn_load.push_back(ReadRbfnSubsystem(load));
        config.rbfn_motor.push_back(ReadRbfnSubsystem(motor));
        break;
    }
  }

  config.inverse_map = ReadInverseMaps(node.Get("inverse_map"), num_joints);
  config.load_torque_limit.assign(static_cast<std::size_t>(num_joints), 0.0);
  config.motor_torque_limit.assign(static_cast<std::size_t>(num_joints), 0.0);
  if (const auto limits = node.Find("torque_limit")) {
    limits->ExpectKeys({"load", "motor"});
    if (const auto load = limits->Find("load")) {
      config.load_torque_limit = ReadLimit(*load, num_joints);
    }
    if (const auto motor = limits->Find("motor")) {
      config.motor_torque_limit = ReadLimit(*motor, num_joints);
    }
  }
  return result;
}

bool IsPositiveZero(double value) { return value == 0.0 && !std::signbit(value); }

// One number when equal for all joints, else a flow list of one per joint.
JsonValue LimitValue(const std::vector<double>& limits) {
  if (std::adjacent_find(limits.begin(), limits.end(), std::not_equal_to<>()) == limits.end()) {
    return limits.front();
  }
  return JsonValue(limits).Flow();
}

// One subsystem's flow map: its name, then `fields` of `gains` in table order.
template <typename Gains>
JsonValue SubsystemValue(const std::string& name, const Gains& gains) {
  JsonValue out(Object{{"name", name}});
  for (const auto& field : Gains::Fields()) out.Set(std::string(field.name), gains.*(field.member));
  return std::move(out).Flow();
}

JsonValue NinaSubsystemValue(const std::string& name, const NinaSubsystem& subsystem) {
  JsonValue out = SubsystemValue(name, subsystem.gains);
  if (!IsPositiveZero(subsystem.fs_hat0)) out.Set(std::string(kFHat0), subsystem.fs_hat0);
  if (!IsPositiveZero(subsystem.w_hat0)) out.Set(std::string(kWHat0), subsystem.w_hat0);
  return out;
}

JsonValue RbfnSubsystemValue(const std::string& name, const controllers::RbfnJointGains& g) {
  return JsonValue(Object{{"name", name}, {"Lambda", g.Lambda}, {"K", g.K}}).Flow();
}

JsonValue FtSmcOptionsValue(const FtSmcOptions& o) {
  return JsonValue(Object{{"boundary_layer", o.boundary_layer},
                          {"reference_shaping", o.reference_shaping},
                          {"differentiator_lipschitz", o.differentiator_lipschitz}})
      .Flow();
}

JsonValue RbfnOptionsValue(const RbfnOptions& o) {
  const std::vector<double> input_scale(o.input_scale.begin(), o.input_scale.end());
  return JsonValue(Object{{"units", o.units},
                          {"width", o.width},
                          {"gamma", o.gamma},
                          {"kappa", o.kappa},
                          {"input_scale", JsonValue(input_scale).Flow()},
                          {"ref_ddot_filter", o.ref_ddot_filter}})
      .Flow();
}

JsonValue SidesValue(JsonValue load, JsonValue motor) {
  return Object{{"load", std::move(load)}, {"motor", std::move(motor)}};
}

JsonValue SubsystemsValue(const ControllerConfig& config) {
  JsonValue list = JsonValue::EmptyArray();
  for (std::size_t j = 0; j < static_cast<std::size_t>(config.num_joints()); ++j) {
    const int joint = static_cast<int>(j);
    const std::string load = controllers::SubsystemName(SubsystemSide::kLoad, joint);
    const std::string motor = controllers::SubsystemName(SubsystemSide::kMotor, joint);
    switch (config.type) {
      case controllers::ControllerType::kNina:
        list.Append(NinaSubsystemValue(load, config.load[j]));
        list.Append(NinaSubsystemValue(motor, config.motor[j]));
        break;
      case controllers::ControllerType::kFtSmc:
        list.Append(SubsystemValue(load, config.ftsmc_load[j]));
        list.Append(SubsystemValue(motor, config.ftsmc_motor[j]));
        break;
      case controllers::ControllerType::kRbfn:
        list.Append(RbfnSubsystemValue(load, config.rbfn_load[j]));
        list.Append(RbfnSubsystemValue(motor, config.rbfn_motor[j]));
        break;
    }
  }
  return list;
}

// The `controller` map (the field order is the file's).
JsonValue ControllerValue(const ControllerConfig& config) {
  const auto inverse_map = [](const InverseMap& m) {
    return JsonValue(Object{{"k_s", m.k_s}, {"k_d", m.k_d}}).Flow();
  };
  JsonValue out(Object{{"type", controllers::ControllerTypeName(config.type)}});
  if (config.sample_time) out.Set("sample_time", JsonValue(*config.sample_time).Comment("s"));
  if (config.num_joints() == 1) {
    out.Set("inverse_map", inverse_map(config.inverse_map[0]));
  } else {
    out.Set("inverse_map", JsonArrayOf(config.inverse_map, inverse_map).Comment("per joint"));
  }
  auto limited = [](const std::vector<double>& limits) {
    return std::any_of(limits.begin(), limits.end(), [](double v) { return !IsPositiveZero(v); });
  };
  JsonValue limits = JsonValue::EmptyObject();
  if (limited(config.load_torque_limit)) limits.Set("load", LimitValue(config.load_torque_limit));
  if (limited(config.motor_torque_limit)) {
    limits.Set("motor", LimitValue(config.motor_torque_limit));
  }
  if (!std::get<Object>(limits.storage()).empty()) {
    out.Set("torque_limit", std::move(limits).Flow().Comment("N m; 0 or absent = no limit"));
  }
  out.Set("conditional_integration", config.conditional_integration);
  if (config.type == controllers::ControllerType::kFtSmc) {
    out.Set("ftsmc", SidesValue(FtSmcOptionsValue(config.ftsmc_load_options),
                                FtSmcOptionsValue(config.ftsmc_motor_options)));
  } else if (config.type == controllers::ControllerType::kRbfn) {
    out.Set("rbfn", SidesValue(RbfnOptionsValue(config.rbfn_load_options),
                               RbfnOptionsValue(config.rbfn_motor_options)));
  }
  out.Set("subsystems", SubsystemsValue(config));
  return out;
}

}  // namespace

GainsFile LoadGainsFile(const std::string& path) { return ReadGains(YamlNode::LoadFile(path)); }

GainsFile ParseGainsFile(const std::string& text, const std::string& source_name) {
  return ReadGains(YamlNode::Parse(text, source_name));
}

std::string FormatGainsFile(const GainsFile& gains) {
  const ControllerConfig& config = gains.controller;
  const int n = config.num_joints();
  const std::size_t joints = static_cast<std::size_t>(n);
  NINATUNE_CHECK(n >= 1, "a gains file needs at least one joint");
  const std::size_t gains_per_side =
      config.type == controllers::ControllerType::kFtSmc  ? config.ftsmc_load.size()
      : config.type == controllers::ControllerType::kRbfn ? config.rbfn_load.size()
                                                          : config.load.size();
  NINATUNE_CHECK(gains_per_side == joints && config.inverse_map.size() == joints,
                 "the gains and inverse_map must have one entry per joint");
  NINATUNE_CHECK(
      (config.load_torque_limit.empty() || config.load_torque_limit.size() == joints) &&
          (config.motor_torque_limit.empty() || config.motor_torque_limit.size() == joints),
      "torque limits must be empty or have one entry per joint");
  JsonValue document(Object{{"controller", ControllerValue(config)}});
  if (!gains.stability_yaml.empty()) {
    document.Set("stability", JsonValue::CarriedYaml(gains.stability_yaml));
  }
  if (!gains.provenance_yaml.empty()) {
    document.Set("provenance", JsonValue::CarriedYaml(gains.provenance_yaml));
  }
  return "# Controller gains (ninatune gains file, DESIGN.md section 9).\n" + FormatYaml(document);
}

void WriteGainsFile(const std::string& path, const GainsFile& gains) {
  WriteFileAtomically(path, FormatGainsFile(gains));
}

}  // namespace ninatune::io
