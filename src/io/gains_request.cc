#include "src/io/gains_request.h"

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <set>

#include "src/core/input_error.h"

namespace ninatune::io {

std::vector<std::pair<std::string, double>> ParseGainsRequest(const std::string& line,
                                                              const std::string& source,
                                                              int line_number) {
  const auto fail = [&](const std::string& key, const std::string& what) {
    throw core::InputError(source, line_number, key, what);
  };
  // Duplicate keys would be merged silently by the DOM parser: collect them with a callback.
  std::set<std::string> seen_gain_names;
  std::string duplicate;
  const nlohmann::json::parser_callback_t callback =
      [&](int level, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
        // Keys of the object inside the top-level object (only "gains" is allowed there).
        if (event == nlohmann::json::parse_event_t::key && level == 2 &&
            !seen_gain_names.insert(parsed.get<std::string>()).second && duplicate.empty()) {
          duplicate = parsed.get<std::string>();
        }
        return true;
      };
  nlohmann::json request;
  try {
    request = nlohmann::json::parse(line, callback);
  } catch (const nlohmann::json::parse_error& e) {
    fail("", fmt::format("not a JSON object ({})", e.what()));
  } catch (const nlohmann::json::exception& e) {
    // A number beyond a double (1e999) is out_of_range, not a parse_error: it ended the
    // whole stream (exit 1) instead of this line.
    fail("", fmt::format("expected finite numbers; a number is outside the range of a double ({})",
                         e.what()));
  }
  if (!request.is_object()) fail("", "expected a JSON object {\"gains\": {...}}");
  for (const auto& [key, value] : request.items()) {
    (void)value;
    if (key != "gains") fail(key, "unknown key: expected only \"gains\"");
  }
  if (!request.contains("gains")) fail("gains", "missing: expected {\"gains\": {\"<name>\": value, ...}}");
  const nlohmann::json& gains = request["gains"];
  if (!gains.is_object()) fail("gains", "expected an object of name: value pairs");
  if (!duplicate.empty()) fail("gains." + duplicate, "given twice");
  std::vector<std::pair<std::string, double>> out;
  for (const auto& [name, value] : gains.items()) {
    if (!value.is_number()) fail("gains." + name, "expected a number, found " + value.dump());
    const double v = value.get<double>();
    if (!std::isfinite(v)) fail("gains." + name, "expected a finite number");
    out.emplace_back(name, v);
  }
  return out;
}

}  // namespace ninatune::io
