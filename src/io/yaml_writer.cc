#include "src/io/yaml_writer.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <string>

#include "src/core/check.h"
#include "src/io/yaml_reader.h"

namespace ninatune::io {

std::string QuoteYamlString(std::string_view text) {
  // Single quotes fold a line break to a space and cannot hold other control characters:
  // such text goes double-quoted, with escapes.
  const auto is_control = [](char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; };
  if (std::any_of(text.begin(), text.end(), is_control)) {
    std::string out = "\"";
    for (const char c : text) {
      if (c == '"' || c == '\\') {
        out += '\\';
        out += c;
      } else if (c == '\n') {
        out += "\\n";
      } else if (c == '\t') {
        out += "\\t";
      } else if (is_control(c)) {
        out += fmt::format("\\x{:02x}", static_cast<unsigned char>(c));
      } else {
        out += c;
      }
    }
    return out + "\"";
  }
  std::string out = "'";
  for (const char c : text) {
    out += c;
    if (c == '\'') out += '\'';
  }
  return out + "'";
}

namespace {

using Style = JsonValue::Style;

bool EqualsIgnoringCase(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) ==
                  std::tolower(static_cast<unsigned char>(y));
         });
}

// A plain scalar that a YAML reader would take for a null, a boolean or a number.
bool ReadsAsNonString(std::string_view text) {
  static constexpr std::array<std::string_view, 16> kWords = {
      "null", "~", "true", "false", "yes", "no", "on", "off", "y", "n",
      ".inf", "+.inf", "-.inf", ".nan", "0x", "0o"};
  for (const std::string_view word : kWords) {
    if (EqualsIgnoringCase(text, word)) return true;
  }
  if (text.size() > 2 && text[0] == '0' && (text[1] == 'x' || text[1] == 'o')) return true;
  std::string_view number = text;
  if (!number.empty() && number.front() == '+') number.remove_prefix(1);
  double value = 0.0;
  const auto [end, error] = std::from_chars(number.data(), number.data() + number.size(), value);
  return error == std::errc() && end == number.data() + number.size();
}

// The length of the UTF-8 sequence at `text[i]`, 0 if it is not one (RFC 3629: no overlong
// forms, no surrogates, nothing above U+10FFFF).
std::size_t Utf8SequenceLength(std::string_view text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char lead = byte(i);
  if (lead < 0x80) return 1;
  std::size_t length = 0;
  unsigned char low = 0x80, high = 0xBF;  // the range of the second byte
  if (lead >= 0xC2 && lead <= 0xDF) {
    length = 2;
  } else if (lead >= 0xE0 && lead <= 0xEF) {
    length = 3;
    if (lead == 0xE0) low = 0xA0;
    if (lead == 0xED) high = 0x9F;
  } else if (lead >= 0xF0 && lead <= 0xF4) {
    length = 4;
    if (lead == 0xF0) low = 0x90;
    if (lead == 0xF4) high = 0x8F;
  } else {
    return 0;
  }
  if (i + length > text.size() || byte(i + 1) < low || byte(i + 1) > high) return 0;
  for (std::size_t k = 2; k < length; ++k) {
    if (byte(i + k) < 0x80 || byte(i + k) > 0xBF) return 0;
  }
  return length;
}

// YAML is Unicode: a byte that is not UTF-8 (a Latin-1 file name) becomes U+FFFD, as in
// FormatJson.
std::string ValidUtf8(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t length = Utf8SequenceLength(text, i);
    if (length == 0) {
      out += "\xEF\xBF\xBD";
      ++i;
    } else {
      out.append(text.substr(i, length));
      i += length;
    }
  }
  return out;
}

std::string Scalar(const JsonValue& value, YamlContext context) {
  return std::visit(
      [&](const auto& v) -> std::string {
        using V = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<V, std::monostate>) {
          return "null";
        } else if constexpr (std::is_same_v<V, bool>) {
          return v ? "true" : "false";
        } else if constexpr (std::is_same_v<V, double>) {
          return value.style() == Style::kReal ? FormatReal(v) : FormatDouble(v);
        } else if constexpr (std::is_same_v<V, std::string>) {
          const std::string text = ValidUtf8(v);
          return value.style() != Style::kQuoted && IsPlainYamlScalar(text, context)
                     ? text
                     : QuoteYamlString(text);
        } else if constexpr (std::is_same_v<V, JsonValue::Array> ||
                             std::is_same_v<V, JsonValue::Object>) {
          NINATUNE_CHECK(false, "Scalar of a map or list");
          return {};
        } else {
          return fmt::format("{}", v);
        }
      },
      value.storage());
}

// `value` on one line; its own comment is the caller's, a nested one is an error.
std::string FlowText(const JsonValue& value) {
  NINATUNE_CHECK(value.style() != Style::kCarriedYaml, "a carried YAML block inside a flow value");
  if (const auto* elements = std::get_if<JsonValue::Array>(&value.storage())) {
    std::string out = "[";
    for (std::size_t i = 0; i < elements->size(); ++i) {
      NINATUNE_CHECK((*elements)[i].comment().empty(), "a comment inside a flow value");
      out += (i ? ", " : "") + FlowText((*elements)[i]);
    }
    return out + "]";
  }
  if (const auto* fields = std::get_if<JsonValue::Object>(&value.storage())) {
    std::string out = "{";
    for (std::size_t i = 0; i < fields->size(); ++i) {
      const auto& [key, field] = (*fields)[i];
      NINATUNE_CHECK(field.comment().empty(), "a comment inside a flow value");
      out += (i ? ", " : "") + Scalar(JsonValue(key), YamlContext::kFlow) + ": " + FlowText(field);
    }
    return out + "}";
  }
  return Scalar(value, YamlContext::kFlow);
}

// A map or list with entries written one a line (not Flow(), not empty).
bool IsBlock(const JsonValue& value) {
  if (value.style() == Style::kCarriedYaml) return true;
  if (value.style() == Style::kFlow) return false;
  if (const auto* elements = std::get_if<JsonValue::Array>(&value.storage())) {
    return !elements->empty();
  }
  if (const auto* fields = std::get_if<JsonValue::Object>(&value.storage())) return !fields->empty();
  return false;
}

// A comment stays on its line: line breaks in it become spaces.
std::string CommentText(const JsonValue& value) {
  if (value.comment().empty()) return "";
  std::string text = ValidUtf8(value.comment());
  std::replace_if(text.begin(), text.end(), [](char c) { return c == '\n' || c == '\r'; }, ' ');
  return "  # " + text;
}

void WriteBlock(const JsonValue& value, int indent, std::string* out);

// `value` after `prefix` ("key:" or "-"): on the same line, or nested below it.
void WriteEntry(const std::string& prefix, const JsonValue& value, int indent, std::string* out) {
  const std::string pad(static_cast<std::size_t>(indent), ' ');
  if (!IsBlock(value)) {
    const bool scalar = !value.IsObject() && !value.IsArray();
    *out += pad + prefix + " " + (scalar ? Scalar(value, YamlContext::kBlock) : FlowText(value)) +
            CommentText(value) + "\n";
    return;
  }
  if (prefix == "-" && value.IsObject() && value.comment().empty()) {
    // A map in a list: its first key on the dash's line.
    std::string nested;
    WriteBlock(value, indent + 2, &nested);
    *out += pad + "- " + nested.substr(static_cast<std::size_t>(indent) + 2);
    return;
  }
  *out += pad + prefix + CommentText(value) + "\n";
  WriteBlock(value, indent + 2, out);
}

void WriteBlock(const JsonValue& value, int indent, std::string* out) {
  if (value.style() == Style::kCarriedYaml) {
    const std::string& text = std::get<std::string>(value.storage());
    CheckYamlMapText(text, "a carried YAML block");
    *out += IndentYaml(text, indent);
  } else if (const auto* elements = std::get_if<JsonValue::Array>(&value.storage())) {
    for (const JsonValue& element : *elements) WriteEntry("-", element, indent, out);
  } else {
    for (const auto& [key, field] : std::get<JsonValue::Object>(value.storage())) {
      WriteEntry(Scalar(JsonValue(key), YamlContext::kBlock) + ":", field, indent, out);
    }
  }
}

}  // namespace

bool IsPlainYamlScalar(std::string_view text, YamlContext context) {
  if (text.empty() || text.front() == ' ' || text.back() == ' ' || text.back() == ':') {
    return false;
  }
  if (std::string_view("-?:,[]{}#&*!|>'\"%@`").find(text.front()) != std::string_view::npos) {
    return false;
  }
  for (const char c : text) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) return false;
    if (context == YamlContext::kFlow && std::string_view(",[]{}").find(c) != std::string_view::npos) return false;
  }
  if (text.find(": ") != std::string_view::npos || text.find(" #") != std::string_view::npos) {
    return false;
  }
  return !ReadsAsNonString(text);
}

std::string FormatYaml(const JsonValue& document) {
  NINATUNE_CHECK(document.IsObject() || document.style() == Style::kCarriedYaml,
                 "a YAML document is a map");
  std::string out;
  WriteBlock(document, 0, &out);
  return out;
}

}  // namespace ninatune::io
