#include "src/io/metrics_json.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <tuple>
#include <vector>

#include "src/core/input_error.h"
#include "src/io/atomic_file.h"
#include "src/io/text_file.h"

namespace ninatune::io {
namespace {

using Json = nlohmann::ordered_json;
using metrics::SubsystemMetrics;
using metrics::TraceMetrics;

// The one field list of a subsystem's metrics, for writing and reading (STYLE.md habit 13):
// either a scalar or a [lo, hi] band.
struct MetricField {
  std::string_view name;
  double SubsystemMetrics::*scalar;
  std::pair<double, double> SubsystemMetrics::*band;
};

constexpr MetricField kMetricFields[] = {
    {"ssp_deg", nullptr, &SubsystemMetrics::ssp_deg},
    {"ctp_s", &SubsystemMetrics::ctp_s, nullptr},
    {"sse", nullptr, &SubsystemMetrics::sse},
    {"cte_s", &SubsystemMetrics::cte_s, nullptr},
    {"rms_deg", &SubsystemMetrics::rms_deg, nullptr},
    {"max_abs_deg", &SubsystemMetrics::max_abs_deg, nullptr},
    {"iae", &SubsystemMetrics::iae, nullptr},
    {"ise", &SubsystemMetrics::ise, nullptr},
    {"itae", &SubsystemMetrics::itae, nullptr},
    {"peak_tau", &SubsystemMetrics::peak_tau, nullptr},
    {"tau_tv_per_s", &SubsystemMetrics::tau_tv_per_s, nullptr},
    {"saturated_s", &SubsystemMetrics::saturated_s, nullptr},
};

constexpr std::string_view kTopKeys[] = {"controller", "scenario", "status", "subsystems"};

Json Number(double value) { return std::isfinite(value) ? Json(value) : Json(nullptr); }

// load_1 < motor_1 < load_2 < ... < any other name (alphabetical).
std::tuple<int, int, std::string> SubsystemOrder(const std::string& name) {
  for (const auto& [prefix, side] : {std::pair<std::string_view, int>{"load_", 0}, {"motor_", 1}}) {
    if (name.rfind(prefix, 0) != 0) continue;
    const std::string_view rest = std::string_view(name).substr(prefix.size());
    int joint = 0;
    const auto [end, error] = std::from_chars(rest.data(), rest.data() + rest.size(), joint);
    if (error == std::errc() && end == rest.data() + rest.size() && !rest.empty()) {
      return {joint, side, name};
    }
  }
  return {std::numeric_limits<int>::max(), 0, name};
}

class Reader {
 public:
  Reader(std::string source, const std::string& text) : source_(std::move(source)) {
    try {
      root_ = Json::parse(text);
    } catch (const Json::parse_error& e) {
      const std::size_t end = std::min<std::size_t>(e.byte, text.size());
      const int line =
          1 + static_cast<int>(
                  std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(end), '\n'));
      throw core::InputError(source_, line, "", fmt::format("JSON syntax error: {}", e.what()));
    }
  }

  TraceMetrics Read() const {
    ExpectKeys(root_, "", std::vector<std::string_view>(std::begin(kTopKeys), std::end(kTopKeys)));
    TraceMetrics metrics;
    metrics.controller = String(root_, "controller");
    metrics.scenario = String(root_, "scenario");
    metrics.status = String(root_, "status");
    const Json& subsystems = Get(root_, "", "subsystems");
    if (!subsystems.is_object()) Fail("subsystems", "expected an object keyed by subsystem name");
    std::vector<std::string_view> keys;
    for (const MetricField& field : kMetricFields) keys.push_back(field.name);
    for (const auto& [name, entry] : subsystems.items()) {
      const std::string path = "subsystems." + name;
      ExpectKeys(entry, path, keys);
      SubsystemMetrics m;
      for (const MetricField& field : kMetricFields) {
        const std::string key = fmt::format("{}.{}", path, field.name);
        const Json& value = Get(entry, path, field.name);
        if (field.scalar != nullptr) {
          m.*(field.scalar) = Double(value, key);
        } else {
          if (!value.is_array() || value.size() != 2) Fail(key, "expected [min, max]");
          m.*(field.band) = {Double(value[0], key + "[0]"), Double(value[1], key + "[1]")};
        }
      }
      metrics.subsystems[name] = m;
    }
    return metrics;
  }

 private:
  [[noreturn]] void Fail(const std::string& key, const std::string& message) const {
    throw core::InputError(source_, 0, key, message);
  }

  void ExpectKeys(const Json& object, const std::string& path,
                  const std::vector<std::string_view>& allowed) const {
    if (!object.is_object()) {
      Fail(path, fmt::format("expected a JSON object, found {}", object.type_name()));
    }
    for (const auto& [key, value] : object.items()) {
      if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
        std::string list;
        for (const std::string_view a : allowed) {
          list += fmt::format("{}{}", list.empty() ? "" : ", ", a);
        }
        Fail(path.empty() ? key : path + "." + key,
             fmt::format("unknown key '{}'; allowed keys here: {}", key, list));
      }
    }
  }

  const Json& Get(const Json& object, const std::string& path, std::string_view key) const {
    const auto it = object.find(std::string(key));
    const std::string full = path.empty() ? std::string(key) : fmt::format("{}.{}", path, key);
    if (it == object.end()) Fail(full, fmt::format("missing required key '{}'", key));
    return *it;
  }

  std::string String(const Json& object, std::string_view key) const {
    const Json& value = Get(object, "", key);
    if (!value.is_string()) {
      Fail(std::string(key), fmt::format("expected a string, found {}", value.type_name()));
    }
    return value.get<std::string>();
  }

  double Double(const Json& value, const std::string& key) const {
    if (value.is_null()) return std::numeric_limits<double>::quiet_NaN();
    if (!value.is_number()) {
      Fail(key, fmt::format("expected a number or null, found {}", value.type_name()));
    }
    return value.get<double>();
  }

  std::string source_;
  Json root_;
};

}  // namespace

std::string FormatMetricsJson(const TraceMetrics& metrics) {
  Json root;
  root["controller"] = metrics.controller;
  root["scenario"] = metrics.scenario;
  root["status"] = metrics.status;
  std::vector<std::string> names;
  for (const auto& entry : metrics.subsystems) names.push_back(entry.first);
  std::sort(names.begin(), names.end(), [](const std::string& a, const std::string& b) {
    return SubsystemOrder(a) < SubsystemOrder(b);
  });
  Json subsystems = Json::object();
  for (const std::string& name : names) {
    const SubsystemMetrics& m = metrics.subsystems.at(name);
    Json entry = Json::object();
    for (const MetricField& field : kMetricFields) {
      const std::string key(field.name);
      if (field.scalar != nullptr) {
        entry[key] = Number(m.*(field.scalar));
      } else {
        entry[key] =
            Json::array({Number((m.*(field.band)).first), Number((m.*(field.band)).second)});
      }
    }
    subsystems[name] = std::move(entry);
  }
  root["subsystems"] = std::move(subsystems);
  return root.dump(2) + "\n";
}

void WriteMetricsJson(const std::string& path, const TraceMetrics& metrics) {
  WriteFileAtomically(path, FormatMetricsJson(metrics));
}

TraceMetrics ParseMetricsJson(const std::string& text, const std::string& source_name) {
  return Reader(source_name, text).Read();
}

TraceMetrics ReadMetricsJson(const std::string& path) {
  return ParseMetricsJson(ReadTextFile(path), path);
}

}  // namespace ninatune::io
