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

namespace ninatune::io {
namespace {

using controllers::ControllerConfig;
using controllers::InverseMap;
using controllers::NinaGains;
using controllers::NinaSubsystem;

constexpr std::string_view kWHat0 = "W_hat0";
constexpr std::string_view kFHat0 = "F_hat0";

// Positivity per gain (Fields() names): the filter corner, the feedback gain and the shaping
// factor must be > 0 (sigma divides by theta_s); the adaptation gains may be 0 (no adaptation).
NumberRule GainRule(std::string_view name) {
  return name == "A" || name == "B" ? NumberRule::NonNegative() : NumberRule::Positive();
}

// "load_3" -> {false, 2}; nullopt for anything else.
std::optional<std::pair<bool, int>> ParseSubsystemName(const std::string& name) {
  std::string_view rest;
  bool motor = false;
  if (name.rfind("load_", 0) == 0) {
    rest = std::string_view(name).substr(5);
  } else if (name.rfind("motor_", 0) == 0) {
    rest = std::string_view(name).substr(6);
    motor = true;
  } else {
    return std::nullopt;
  }
  int joint = 0;
  const auto [end, error] = std::from_chars(rest.data(), rest.data() + rest.size(), joint);
  if (error != std::errc() || end != rest.data() + rest.size() || joint < 1 || rest[0] == '0') {
    return std::nullopt;
  }
  return std::make_pair(motor, joint - 1);
}

std::vector<std::string> SubsystemKeys() {
  std::vector<std::string> keys = {"name"};
  for (const auto& field : NinaGains<double>::Fields()) keys.emplace_back(field.name);
  keys.emplace_back(kFHat0);
  keys.emplace_back(kWHat0);
  return keys;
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
                   "subsystems"});
  ControllerConfig& config = result.controller;
  node.Get("type").AsChoice({"nina"});
  config.type = controllers::ControllerType::kNina;
  if (const auto sample_time = node.FindDouble("sample_time", NumberRule::Positive())) {
    config.sample_time = *sample_time;
  }
  config.conditional_integration = node.GetBoolOr("conditional_integration", true);

  // Subsystems first: they fix the number of joints.
  const YamlNode list = node.Get("subsystems");
  const std::vector<YamlNode> entries = list.Elements();
  if (entries.empty()) list.Fail("expected at least the subsystems load_1 and motor_1, found none");
  const std::vector<std::string> keys = SubsystemKeys();
  std::map<std::pair<bool, int>, std::pair<NinaSubsystem, int>> by_name;  // -> (gains, line)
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
                                 it->second.second));
    }
    by_name.emplace(*parsed, std::make_pair(ReadSubsystem(entry), entry.line()));
    num_joints = std::max(num_joints, parsed->second + 1);
  }
  for (int j = 0; j < num_joints; ++j) {
    for (const bool motor : {false, true}) {
      if (by_name.count({motor, j}) == 0) {
        list.Fail(
            fmt::format("missing subsystem '{}': every joint 1..{} needs both load_j and "
                        "motor_j",
                        controllers::SubsystemName(motor, j), num_joints));
      }
    }
    config.load.push_back(by_name.at({false, j}).first);
    config.motor.push_back(by_name.at({true, j}).first);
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

std::string FormatLimit(const std::vector<double>& limits) {
  if (std::adjacent_find(limits.begin(), limits.end(), std::not_equal_to<>()) == limits.end()) {
    return FormatDouble(limits.front());
  }
  std::string cells;
  for (const double value : limits) cells += (cells.empty() ? "" : ", ") + FormatDouble(value);
  return "[" + cells + "]";
}

std::string FormatSubsystem(const std::string& name, const NinaSubsystem& subsystem) {
  std::string out = fmt::format("    - {{name: {}", name);
  for (const auto& field : NinaGains<double>::Fields()) {
    out += fmt::format(", {}: {}", field.name, FormatDouble(subsystem.gains.*(field.member)));
  }
  if (!IsPositiveZero(subsystem.fs_hat0)) {
    out += fmt::format(", {}: {}", kFHat0, FormatDouble(subsystem.fs_hat0));
  }
  if (!IsPositiveZero(subsystem.w_hat0)) {
    out += fmt::format(", {}: {}", kWHat0, FormatDouble(subsystem.w_hat0));
  }
  return out + "}\n";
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
  NINATUNE_CHECK(config.motor.size() == joints && config.inverse_map.size() == joints,
                 "load, motor and inverse_map must have one entry per joint");
  NINATUNE_CHECK(
      (config.load_torque_limit.empty() || config.load_torque_limit.size() == joints) &&
          (config.motor_torque_limit.empty() || config.motor_torque_limit.size() == joints),
      "torque limits must be empty or have one entry per joint");

  std::string out = "# NINA controller gains (ninatune gains file, DESIGN.md section 9).\n";
  out += "controller:\n  type: nina\n";
  if (config.sample_time) {
    out += fmt::format("  sample_time: {}  # s\n", FormatDouble(*config.sample_time));
  }
  auto inverse_map = [](const InverseMap& m) {
    return fmt::format("{{k_s: {}, k_d: {}}}", FormatDouble(m.k_s), FormatDouble(m.k_d));
  };
  if (n == 1) {
    out += fmt::format("  inverse_map: {}\n", inverse_map(config.inverse_map[0]));
  } else {
    out += "  inverse_map:  # per joint\n";
    for (const InverseMap& m : config.inverse_map) out += fmt::format("    - {}\n", inverse_map(m));
  }
  auto limited = [](const std::vector<double>& limits) {
    return std::any_of(limits.begin(), limits.end(), [](double v) { return !IsPositiveZero(v); });
  };
  const bool load_limited = limited(config.load_torque_limit);
  const bool motor_limited = limited(config.motor_torque_limit);
  if (load_limited || motor_limited) {
    std::string parts;
    if (load_limited) parts = "load: " + FormatLimit(config.load_torque_limit);
    if (motor_limited) {
      parts += (parts.empty() ? "" : ", ") + ("motor: " + FormatLimit(config.motor_torque_limit));
    }
    out += fmt::format("  torque_limit: {{{}}}  # N m; 0 or absent = no limit\n", parts);
  }
  out += fmt::format("  conditional_integration: {}\n",
                     config.conditional_integration ? "true" : "false");
  out += "  subsystems:\n";
  for (int j = 0; j < n; ++j) {
    out += FormatSubsystem(controllers::SubsystemName(false, j),
                           config.load[static_cast<std::size_t>(j)]);
    out += FormatSubsystem(controllers::SubsystemName(true, j),
                           config.motor[static_cast<std::size_t>(j)]);
  }
  if (!gains.stability_yaml.empty()) {
    CheckYamlMapText(gains.stability_yaml, "GainsFile::stability_yaml");
    out += "stability:\n" + IndentYaml(gains.stability_yaml, 2);
  }
  if (!gains.provenance_yaml.empty()) {
    CheckYamlMapText(gains.provenance_yaml, "GainsFile::provenance_yaml");
    out += "provenance:\n" + IndentYaml(gains.provenance_yaml, 2);
  }
  return out;
}

void WriteGainsFile(const std::string& path, const GainsFile& gains) {
  WriteFileAtomically(path, FormatGainsFile(gains));
}

}  // namespace ninatune::io
