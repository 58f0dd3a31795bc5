#include "tuners/export_formats.h"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <cstdint>

#include "src/core/check.h"
#include "src/core/input_error.h"
#include "src/io/json_value.h"
#include "src/io/yaml_reader.h"
#include "src/io/yaml_writer.h"
#include "tuners/objective.h"
#include "tuners/tuning_history.h"

namespace ninatune::tuners {
namespace {


// A YAML value (carried-through block) as a JSON document value: maps, lists, numbers,
// booleans, strings.
io::JsonValue YamlToJsonValue(const io::YamlNode& node) {
  switch (node.kind()) {
    case io::YamlNode::Kind::kNull:
      return io::JsonValue();
    case io::YamlNode::Kind::kMap: {
      io::JsonValue out = io::JsonValue::EmptyObject();
      for (const auto& [key, value] : node.Entries()) out.Set(key, YamlToJsonValue(value));
      return out;
    }
    case io::YamlNode::Kind::kList: {
      io::JsonValue out = io::JsonValue::EmptyArray();
      for (const io::YamlNode& e : node.Elements()) out.Append(YamlToJsonValue(e));
      return out;
    }
    case io::YamlNode::Kind::kScalar:
      break;
  }
  const std::string text = node.AsString();
  if (text == "true" || text == "false") return text == "true";
  // Whole numbers as written (a seed, a count); any other number as a double.
  std::int64_t whole = 0;
  const char* end = text.data() + text.size();
  if (const auto [at, error] = std::from_chars(text.data(), end, whole);
      error == std::errc() && at == end) {
    return whole;
  }
  try {
    return node.AsDouble();
  } catch (const core::InputError&) {
    return text;
  }
}

}  // namespace

namespace {

// A carried-through number spelled as a real (io::FormatReal; ROS 2 types by spelling), any
// other scalar as written.
io::JsonValue RealValue(const io::YamlNode& node) {
  try {
    return io::JsonValue(node.AsDouble()).Real();
  } catch (const core::InputError&) {
    return node.AsString();
  }
}

}  // namespace

io::JsonValue ExportProvenance(const io::GainsFile& gains, const ExportInfo& info,
                               std::string_view format) {
  const auto quoted = [](std::string text) { return io::JsonValue(std::move(text)).Quoted(); };
  io::JsonValue out(io::JsonValue::Object{{"exported_by", quoted("ninatune " + info.toolkit_version)},
                                          {"export_format", format},
                                          {"source_gains", quoted(info.source_path)},
                                          {"source_hash", quoted(info.source_hash)},
                                          {"verification", quoted(info.verification)}});
  // The slowest safe sample rate, from the stability block (`tune` writes it).
  if (!gains.stability_yaml.empty()) {
    const io::YamlNode stability = io::YamlNode::Parse(gains.stability_yaml, "stability");
    if (stability.Has("max_safe_sample_time")) {
      const io::YamlNode t = stability.Get("max_safe_sample_time");
      out.Set("max_safe_sample_time", t.IsNull() ? io::JsonValue() : RealValue(t));
    }
  }
  if (!gains.provenance_yaml.empty()) {
    out.Set("tuning", io::JsonValue::CarriedYaml(gains.provenance_yaml));
  }
  return out;
}

std::string ExportProvenanceYaml(const io::GainsFile& gains, const ExportInfo& info,
                                 std::string_view format) {
  return io::FormatYaml(ExportProvenance(gains, info, format));
}

namespace {

// 17 significant digits read back to the same double; -0 is written as the double literal
// -0.0 (the integer `-0` is 0, and would initialise the double as +0).
std::string C17(double v) {
  return v == 0.0 && std::signbit(v) ? std::string("-0.0") : fmt::format("{:.17g}", v);
}

std::vector<double> Limits(const std::vector<double>& limits, int joints) {
  std::vector<double> out(joints, 0.0);
  for (int j = 0; j < joints && j < static_cast<int>(limits.size()); ++j) out[j] = limits[j];
  return out;
}

const controllers::NinaSubsystem& Subsystem(const controllers::ControllerConfig& c,
                                            const std::string& name) {
  for (int j = 0; j < c.num_joints(); ++j) {
    if (controllers::SubsystemName(controllers::SubsystemSide::kLoad, j) == name) return c.load[j];
    if (controllers::SubsystemName(controllers::SubsystemSide::kMotor, j) == name) {
      return c.motor[j];
    }
  }
  throw core::InvariantError("export: unknown subsystem " + name);
}

std::string FormatJson(const io::GainsFile& g, const ExportInfo& info) {
  using Object = io::JsonValue::Object;
  const controllers::ControllerConfig& c = g.controller;
  const int n = c.num_joints();
  std::vector<double> ks, kd;
  for (const auto& m : c.inverse_map) {
    ks.push_back(m.k_s);
    kd.push_back(m.k_d);
  }
  io::JsonValue subsystems = io::JsonValue::EmptyArray();
  for (const std::string& name : SubsystemNames(c)) {
    const controllers::NinaSubsystem& s = Subsystem(c, name);
    subsystems.Append(Object{{"name", name},
                             {"theta_s", s.gains.theta_s},
                             {"K", s.gains.K},
                             {"A", s.gains.A},
                             {"B", s.gains.B},
                             {"Lambda", s.gains.Lambda},
                             {"W_hat0", s.w_hat0},
                             {"F_hat0", s.fs_hat0}});
  }
  const io::JsonValue document(Object{
      {"provenance",
       YamlToJsonValue(io::YamlNode::Parse(ExportProvenanceYaml(g, info, ExportFormatName(ExportFormat::kJson)), "provenance"))},
      {"stability", g.stability_yaml.empty()
                        ? io::JsonValue()
                        : YamlToJsonValue(io::YamlNode::Parse(g.stability_yaml, "stability"))},
      {"controller",
       Object{{"type", "nina"},
              {"sample_time", c.sample_time},
              {"inverse_map", Object{{"k_s", ks}, {"k_d", kd}}},
              {"torque_limit", Object{{"load", Limits(c.load_torque_limit, n)},
                                      {"motor", Limits(c.motor_torque_limit, n)}}},
              {"conditional_integration", c.conditional_integration},
              {"subsystems", std::move(subsystems)}}}});
  return io::FormatJson(document, 2) + "\n";
}

}  // namespace

std::string CComment(const std::string& yaml) {
  std::string out;
  std::size_t begin = 0;
  while (begin < yaml.size()) {
    std::size_t end = yaml.find('\n', begin);
    if (end == std::string::npos) end = yaml.size();
    std::string line = yaml.substr(begin, end - begin);
    for (std::size_t p = line.find("*/"); p != std::string::npos; p = line.find("*/")) {
      line.replace(p, 2, "* /");
    }
    // "/*" inside a comment is a -Wcomment error under -Wall -Werror (a path like 'runs/*/').
    for (std::size_t p = line.find("/*"); p != std::string::npos; p = line.find("/*")) {
      line.replace(p, 2, "/ *");
    }
    out += " *   " + line + "\n";
    begin = end + 1;
  }
  return out;
}

namespace {

std::string FormatCHeader(const io::GainsFile& g, const ExportInfo& info) {
  const controllers::ControllerConfig& c = g.controller;
  const int n = c.num_joints();
  std::string out = "/* NINA adaptive-controller gains, exported by ninatune (do not edit).\n *\n";
  out += " * Per subsystem: tau = K xi + F_hat_s + W_hat sigma(xi), xi = Lambda e + e_dot,\n";
  out += " * sigma = xi / (theta_s + |xi|); W_hat' = -A xi^2 W_hat + B sigma xi;\n";
  out += " * F_hat_s' = -A xi^2 F_hat_s + B xi (paper Eq. (7), (18), (29), (30), (36)).\n";
  out += " * Subsystems in the order load_1, motor_1, load_2, motor_2, ...; SI units, the\n";
  out += " * motor side in motor-shaft units. Torque limit 0 = none.\n *\n * provenance:\n";
  out += CComment(ExportProvenanceYaml(g, info, ExportFormatName(ExportFormat::kCHeader)));
  if (!g.stability_yaml.empty()) out += " * stability:\n" + CComment(g.stability_yaml);
  out += " */\n#ifndef NINATUNE_NINA_GAINS_H_\n#define NINATUNE_NINA_GAINS_H_\n\n";
  out += fmt::format("#define NINA_GAINS_NUM_JOINTS {}\n#define NINA_GAINS_NUM_SUBSYSTEMS {}\n\n", n, 2 * n);
  out += "typedef struct {\n  const char* name;\n  double theta_s; /* rad/s */\n  double K;\n"
         "  double A;\n  double B;\n  double Lambda; /* 1/s */\n  double W_hat0; /* N m */\n"
         "  double F_hat0; /* N m */\n} NinaSubsystemGains;\n\n";
  out += "typedef struct {\n  int has_sample_time; /* 0: continuous-only gains */\n"
         "  double sample_time; /* s */\n  int conditional_integration;\n"
         "  double k_s[NINA_GAINS_NUM_JOINTS]; /* N m/rad, Eq. (51) */\n"
         "  double k_d[NINA_GAINS_NUM_JOINTS]; /* N m s/rad */\n"
         "  double load_torque_limit[NINA_GAINS_NUM_JOINTS]; /* N m, link side */\n"
         "  double motor_torque_limit[NINA_GAINS_NUM_JOINTS]; /* N m, motor shaft */\n"
         "  NinaSubsystemGains subsystems[NINA_GAINS_NUM_SUBSYSTEMS];\n} NinaGainsConfig;\n\n";
  const auto list = [](const std::vector<double>& v) {
    std::string s = "{";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + C17(v[i]);
    return s + "}";
  };
  std::vector<double> ks, kd;
  for (const auto& m : c.inverse_map) {
    ks.push_back(m.k_s);
    kd.push_back(m.k_d);
  }
  out += "static const NinaGainsConfig kNinaGains = {\n";
  out += fmt::format("  {}, {}, {},\n", c.sample_time ? 1 : 0, C17(c.sample_time.value_or(0.0)),
                     c.conditional_integration ? 1 : 0);
  out += fmt::format("  {},\n  {},\n  {},\n  {},\n  {{\n", list(ks), list(kd),
                     list(Limits(c.load_torque_limit, n)), list(Limits(c.motor_torque_limit, n)));
  const std::vector<std::string> names = SubsystemNames(c);
  for (std::size_t k = 0; k < names.size(); ++k) {
    const controllers::NinaSubsystem& s = Subsystem(c, names[k]);
    out += fmt::format("    {{\"{}\", {}, {}, {}, {}, {}, {}, {}}}{}\n", names[k], C17(s.gains.theta_s),
                       C17(s.gains.K), C17(s.gains.A), C17(s.gains.B), C17(s.gains.Lambda),
                       C17(s.w_hat0), C17(s.fs_hat0), k + 1 < names.size() ? "," : "");
  }
  out += "  }\n};\n\n/* The gains (keeps kNinaGains referenced in every translation unit). */\n";
  out += "static inline const NinaGainsConfig* NinaGains(void) { return &kNinaGains; }\n\n";
  out += "#endif /* NINATUNE_NINA_GAINS_H_ */\n";
  return out;
}

io::JsonValue Reals(const std::vector<double>& values) {
  return io::JsonArrayOf(values, [](double v) { return io::JsonValue(v).Real(); }).Flow();
}

std::string FormatRos2(const io::GainsFile& g, const ExportInfo& info) {
  const controllers::ControllerConfig& c = g.controller;
  const int n = c.num_joints();
  using Object = io::JsonValue::Object;
  std::vector<std::string> joints;
  for (int j = 0; j < n; ++j) joints.push_back(fmt::format("joint_{}", j + 1));
  std::vector<double> ks, kd;
  for (const auto& m : c.inverse_map) {
    ks.push_back(m.k_s);
    kd.push_back(m.k_d);
  }
  const std::vector<std::string> names = SubsystemNames(c);
  io::JsonValue parameters(Object{
      {"provenance", ExportProvenance(g, info, ExportFormatName(ExportFormat::kRos2))},
      {"joints", io::JsonValue(joints).Flow()},
      {"sample_time", io::JsonValue(c.sample_time.value_or(0.0)).Real()},
      {"conditional_integration", c.conditional_integration},
      {"inverse_map", Object{{"k_s", Reals(ks)}, {"k_d", Reals(kd)}}},
      {"torque_limit", Object{{"load", Reals(Limits(c.load_torque_limit, n))},
                              {"motor", Reals(Limits(c.motor_torque_limit, n))}}},
      {"subsystems", io::JsonValue(names).Flow()}});
  for (const std::string& name : names) {
    const controllers::NinaSubsystem& s = Subsystem(c, name);
    io::JsonValue fields = io::JsonValue::EmptyObject();
    for (const auto& field : controllers::NinaGains<double>::Fields()) {
      fields.Set(std::string(field.name), io::JsonValue(s.gains.*(field.member)).Real());
    }
    fields.Set("W_hat0", io::JsonValue(s.w_hat0).Real());
    fields.Set("F_hat0", io::JsonValue(s.fs_hat0).Real());
    parameters.Set(name, std::move(fields));
  }
  return "# ros2_control-style parameters of a NINA controller, exported by ninatune.\n" +
         io::FormatYaml(io::JsonValue(
             Object{{"nina_controller", Object{{"ros__parameters", std::move(parameters)}}}}));
}

}  // namespace

std::string_view ExportFormatName(ExportFormat format) {
  const auto index = static_cast<std::size_t>(format);
  NINATUNE_CHECK(index < kExportFormatNames.size(), "an export format has a name");
  return kExportFormatNames[index];
}

std::string ChoiceList(std::span<const std::string_view> names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += i + 1 == names.size() ? " or " : ", ";
    out += names[i];
  }
  return out;
}

ExportFormat ParseExportFormat(const std::string& name) {
  for (std::size_t i = 0; i < kExportFormatNames.size(); ++i) {
    if (kExportFormatNames[i] == name) return static_cast<ExportFormat>(i);
  }
  throw core::InputError("", 0, "--format",
                         "expected " + ChoiceList(kExportFormatNames) + ", found '" + name + "'");
}

void RequireExportable(const io::GainsFile& gains, ExportFormat format, const std::string& source) {
  // The json, c-header and ros2 layouts hold NINA's gains (theta_s, K, A, B, Lambda per
  // subsystem); the yaml export is the gains file itself and carries any controller.
  if (format != ExportFormat::kYaml && gains.controller.type != controllers::ControllerType::kNina) {
    throw core::InputError(source, 0, "controller.type",
                           fmt::format("the {} export is for NINA gains, found '{}' (export "
                                       "--format yaml carries any controller)",
                                       ExportFormatName(format),
                                       controllers::ControllerTypeName(gains.controller.type)));
  }
}

std::string FormatExport(const io::GainsFile& gains, ExportFormat format, const ExportInfo& info) {
  RequireExportable(gains, format, info.source_path);
  switch (format) {
    case ExportFormat::kYaml: {
      io::GainsFile copy = gains;
      copy.provenance_yaml = ExportProvenanceYaml(gains, info, ExportFormatName(ExportFormat::kYaml));
      return "# NINA gains exported by ninatune (DESIGN.md section 9 format).\n" +
             io::FormatGainsFile(copy);
    }
    case ExportFormat::kJson:
      return FormatJson(gains, info);
    case ExportFormat::kCHeader:
      return FormatCHeader(gains, info);
    case ExportFormat::kRos2:
      return FormatRos2(gains, info);
  }
  return "";
}

}  // namespace ninatune::tuners
