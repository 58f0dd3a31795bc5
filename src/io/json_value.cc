#include "src/io/json_value.h"

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "src/core/check.h"
#include "src/io/yaml_reader.h"

namespace ninatune::io {
namespace {

using Json = nlohmann::ordered_json;

Json ToNlohmann(const JsonValue& value) {
  NINATUNE_CHECK(value.style() != JsonValue::Style::kCarriedYaml,
                 "a carried-through YAML block has no JSON form");
  return std::visit(
      [](const auto& v) -> Json {
        using V = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<V, std::monostate>) {
          return Json(nullptr);
        } else if constexpr (std::is_same_v<V, double>) {
          return std::isfinite(v) ? Json(v) : Json(nullptr);
        } else if constexpr (std::is_same_v<V, JsonValue::Array>) {
          Json out = Json::array();
          for (const JsonValue& e : v) out.push_back(ToNlohmann(e));
          return out;
        } else if constexpr (std::is_same_v<V, JsonValue::Object>) {
          Json out = Json::object();
          for (const auto& [key, e] : v) out[key] = ToNlohmann(e);
          return out;
        } else {
          return Json(v);
        }
      },
      value.storage());
}

}  // namespace

JsonValue::JsonValue(const std::vector<double>& values) {
  Array out;
  out.reserve(values.size());
  for (const double v : values) out.emplace_back(v);
  value_ = std::move(out);
}

JsonValue::JsonValue(const std::vector<std::string>& values) {
  Array out;
  out.reserve(values.size());
  for (const std::string& v : values) out.emplace_back(v);
  value_ = std::move(out);
}

JsonValue& JsonValue::Set(std::string key, JsonValue value) {
  Object* fields = std::get_if<Object>(&value_);
  NINATUNE_CHECK(fields != nullptr, "JsonValue::Set on a value that is not an object");
  for (const auto& entry : *fields) {
    NINATUNE_CHECK(entry.first != key, "JsonValue::Set: the key '" + key + "' is set twice");
  }
  fields->emplace_back(std::move(key), std::move(value));
  return *this;
}

JsonValue& JsonValue::Append(JsonValue value) {
  Array* elements = std::get_if<Array>(&value_);
  NINATUNE_CHECK(elements != nullptr, "JsonValue::Append on a value that is not an array");
  elements->push_back(std::move(value));
  return *this;
}

std::string FormatJson(const JsonValue& value, int indent) {
  return ToNlohmann(value).dump(indent, ' ', false, Json::error_handler_t::replace);
}

std::string JsonNumber(double value) {
  if (!std::isfinite(value)) return "null";
  // JSON readers take `-0` for the integer 0 (nlohmann-json does): -0.0 keeps the sign.
  return value == 0.0 && std::signbit(value) ? "-0.0" : FormatDouble(value);
}

std::string JsonString(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      out += fmt::format("\\u{:04x}", static_cast<int>(c));
    } else {
      out += c;
    }
  }
  return out + "\"";
}

}  // namespace ninatune::io
