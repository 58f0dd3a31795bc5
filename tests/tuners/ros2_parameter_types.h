// The types a ROS 2 node sees for the parameters of an `export --format ros2` file.
//
// ROS 2 parameters are strictly typed: a controller that declares `sample_time` a double
// rejects the integer 0, and one that declares a double_array rejects [6]. The parameter
// parser (rcl_yaml_param_parser, `get_value`) types a plain scalar by its spelling: a bool
// word; else an integer when strtoll(text, base 0) reads all of it; else a double when strtod
// does (or a .inf/.nan spelling); else a string. YAML 1.1 readers (PyYAML) want a decimal
// point in a float besides. Ros2Type below follows the parser; IsRealSpelling both rules.
#pragma once

#include <cerrno>
#include <cstdlib>
#include <regex>
#include <string>
#include <vector>

#include "src/io/yaml_reader.h"

namespace ninatune::testing {

enum class Ros2Type { kBool, kInteger, kDouble, kString };

inline Ros2Type Ros2ScalarType(const std::string& text) {
  for (const char* word :
       {"true", "false", "True", "False", "TRUE", "FALSE", "yes", "no", "Yes", "No", "YES",
        "NO",   "on",    "off",  "On",    "Off",  "ON",    "OFF", "y",  "n",   "Y",  "N"}) {
    if (text == word) return Ros2Type::kBool;
  }
  if (text.empty()) return Ros2Type::kString;
  char* end = nullptr;
  errno = 0;
  (void)std::strtoll(text.c_str(), &end, 0);
  if (errno == 0 && end != text.c_str() && *end == '\0') return Ros2Type::kInteger;
  static const std::regex special(R"([-+]?\.(inf|Inf|INF|nan|NaN|NAN))");
  if (std::regex_match(text, special)) return Ros2Type::kDouble;
  errno = 0;
  (void)std::strtod(text.c_str(), &end);
  if (end != text.c_str() && *end == '\0') return Ros2Type::kDouble;
  return Ros2Type::kString;
}

// A real as both ROS 2 and a YAML 1.1 reader type it: a double with a decimal point (or a
// .inf/.nan spelling).
inline bool IsRealSpelling(const std::string& text) {
  static const std::regex yaml11_float(
      R"([-+]?([0-9][0-9_]*)?\.[0-9_]*([eE][-+]?[0-9]+)?|[-+]?\.(inf|Inf|INF)|\.(nan|NaN|NAN))");
  return Ros2ScalarType(text) == Ros2Type::kDouble && std::regex_match(text, yaml11_float);
}

// "<path>: <text>" for every real-valued controller parameter under `ros__parameters` that is
// not spelled as a real (empty when all are): sample_time, inverse_map.{k_s,k_d},
// torque_limit.{load,motor} (double arrays), every subsystem's theta_s, K, A, B, Lambda,
// W_hat0, F_hat0 and provenance.max_safe_sample_time (when a number).
inline std::vector<std::string> RealsNotSpelledAsReals(const io::YamlNode& params) {
  std::vector<std::string> bad;
  const auto check = [&bad](const std::string& path, const io::YamlNode& node) {
    if (!IsRealSpelling(node.AsString())) bad.push_back(path + ": " + node.AsString());
  };
  const auto check_list = [&check](const std::string& path, const io::YamlNode& node) {
    const std::vector<io::YamlNode> elements = node.Elements();
    for (std::size_t i = 0; i < elements.size(); ++i) {
      check(path + "[" + std::to_string(i) + "]", elements[i]);
    }
  };
  check("sample_time", params.Get("sample_time"));
  for (const char* key : {"k_s", "k_d"}) {
    check_list(std::string("inverse_map.") + key, params.Get("inverse_map").Get(key));
  }
  for (const char* key : {"load", "motor"}) {
    check_list(std::string("torque_limit.") + key, params.Get("torque_limit").Get(key));
  }
  for (const io::YamlNode& name : params.Get("subsystems").Elements()) {
    const io::YamlNode s = params.Get(name.AsString());
    for (const char* key : {"theta_s", "K", "A", "B", "Lambda", "W_hat0", "F_hat0"}) {
      check(name.AsString() + "." + key, s.Get(key));
    }
  }
  const io::YamlNode provenance = params.Get("provenance");
  if (provenance.Has("max_safe_sample_time") && !provenance.Get("max_safe_sample_time").IsNull()) {
    check("provenance.max_safe_sample_time", provenance.Get("max_safe_sample_time"));
  }
  return bad;
}

}  // namespace ninatune::testing
