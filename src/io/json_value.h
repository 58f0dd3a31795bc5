// The one JSON writer of ninatune's result files (DESIGN.md section 9): every result type that
// leaves a layer has one field table, a `ToJson` in the layer that owns the type, which builds
// a JsonValue; FormatJson writes it (nlohmann-json, which stays in src/io). The stage outputs
// of `ninatune run` (identify.json, tune.json, numerical_outcomes.json, verification.json,
// export.json), `verify --json` and the report's inputs all go through it.
//
//   io::JsonValue::Object fields = {{"name", name}, {"K", check.k}, {"holds", check.holds}};
//   io::FormatJson(io::JsonValue(std::move(fields)));  // {"name":"load_1","K":2.5,"holds":true}
//
// Objects keep their keys in the order they are added (the files' key order is part of their
// format). Numbers: integers as integers; a double as the shortest decimal that reads back as
// the same double (nlohmann-json's; a whole number keeps a ".0": 6.0, -0.0), a non-finite one
// as null. Strings: UTF-8, control characters escaped, invalid UTF-8 bytes replaced by U+FFFD.
//
// JsonString and JsonNumber are the same spellings for the few writers that build one line by
// hand for speed or bit-exact replay (the tuning history's JSON lines, tuners/tuning_history.h),
// where a double is the shortest decimal of io::FormatDouble (-0 as -0.0, non-finite as null).
// The same value is the document of the YAML writer (src/io/yaml_writer.h), which reads three
// presentation marks that JSON ignores: Flow() (a map or list written on one line, `{a: 1}`),
// Quoted() (a string always single-quoted), Real() (a number always spelled as a real, 6.0),
// and Comment() (a `# ...` after the value, or after the key of a block map or list).
// CarriedYaml(text) holds a YAML map carried through as text (a block read from a file and
// written back unchanged, e.g. a gains file's provenance): the YAML writer nests it as a block
// map; it has no JSON form (FormatJson throws core::InvariantError).
// Thread safety: values, no shared state.
#pragma once

#include <concepts>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace ninatune::io {

class JsonValue {
 public:
  using Array = std::vector<JsonValue>;
  using Object = std::vector<std::pair<std::string, JsonValue>>;

  JsonValue() = default;  // null
  JsonValue(std::nullptr_t) {}
  JsonValue(bool value) : value_(value) {}
  template <std::integral I>
  requires(!std::same_as<I, bool>) JsonValue(I value) {
    if constexpr (std::is_signed_v<I>) {
      value_ = static_cast<std::int64_t>(value);
    } else {
      value_ = static_cast<std::uint64_t>(value);
    }
  }
  JsonValue(double value) : value_(value) {}
  JsonValue(const char* text) : value_(std::string(text)) {}
  JsonValue(std::string text) : value_(std::move(text)) {}
  JsonValue(std::string_view text) : value_(std::string(text)) {}
  JsonValue(Array elements) : value_(std::move(elements)) {}
  JsonValue(Object fields) : value_(std::move(fields)) {}
  // The value, or null when absent.
  template <typename T>
  JsonValue(const std::optional<T>& value) {
    if (value) *this = JsonValue(*value);
  }
  // A list of numbers or strings as a JSON array.
  JsonValue(const std::vector<double>& values);
  JsonValue(const std::vector<std::string>& values);

  static JsonValue EmptyObject() { return JsonValue(Object{}); }
  static JsonValue CarriedYaml(std::string map_text) {
    JsonValue value(std::move(map_text));
    value.style_ = Style::kCarriedYaml;
    return value;
  }
  static JsonValue EmptyArray() { return JsonValue(Array{}); }

  bool IsNull() const { return std::holds_alternative<std::monostate>(value_); }
  bool IsObject() const { return std::holds_alternative<Object>(value_); }
  bool IsArray() const { return std::holds_alternative<Array>(value_); }

  // Object: appends the key (an object of this writer has each key once; core::InvariantError
  // for a repeated key or a value that is not an object).
  JsonValue& Set(std::string key, JsonValue value);
  // Array: appends (core::InvariantError for a value that is not an array).
  JsonValue& Append(JsonValue value);

  // YAML presentation (see the file comment); each returns *this for chaining.
  enum class Style : std::uint8_t { kDefault, kFlow, kQuoted, kReal, kCarriedYaml };
  JsonValue& Flow() & { style_ = Style::kFlow; return *this; }
  JsonValue&& Flow() && { style_ = Style::kFlow; return std::move(*this); }
  JsonValue&& Quoted() && { style_ = Style::kQuoted; return std::move(*this); }
  JsonValue&& Real() && { style_ = Style::kReal; return std::move(*this); }
  JsonValue&& Comment(std::string text) && { comment_ = std::move(text); return std::move(*this); }
  Style style() const { return style_; }
  const std::string& comment() const { return comment_; }

  using Storage = std::variant<std::monostate, bool, std::int64_t, std::uint64_t, double,
                               std::string, Array, Object>;
  const Storage& storage() const { return value_; }

 private:
  Storage value_;
  Style style_ = Style::kDefault;
  std::string comment_;
};

// One JSON array of `items`, each through `to_json` (a field table's ToJson).
template <typename T, typename F>
JsonValue JsonArrayOf(const std::vector<T>& items, F&& to_json) {
  JsonValue::Array out;
  out.reserve(items.size());
  for (const T& item : items) out.push_back(to_json(item));
  return JsonValue(std::move(out));
}

// The JSON text, compact (no spaces) when indent < 0, else indented by `indent` spaces.
// No trailing newline.
std::string FormatJson(const JsonValue& value, int indent = -1);

// The hand-built spellings (see above).
std::string JsonNumber(double value);
std::string JsonString(const std::string& text);

}  // namespace ninatune::io
