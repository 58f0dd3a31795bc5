#include "src/core/input_error.h"

#include <fmt/format.h>

#include "src/core/check.h"

namespace ninatune::core {
namespace {

// what() is a C string: a NUL byte from the input (a UTF-16 log, a NUL in a cell) would cut
// the message there. NUL and the other control bytes (but line feed and tab) are written as
// \0 or \xNN instead.
std::string EscapeControlBytes(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte == 0) {
      out += "\\0";
    } else if ((byte < 0x20 && c != '\n' && c != '\t') || byte == 0x7f) {
      out += fmt::format("\\x{:02x}", byte);
    } else {
      out += c;
    }
  }
  return out;
}

std::string Compose(const std::string& file, int line, const std::string& key,
                    const std::string& message) {
  std::string where;
  if (!file.empty()) where = line > 0 ? fmt::format("{}:{}: ", file, line) : file + ": ";
  // A flag stands for both (file "--cutoff-hz", key "--cutoff-hz"): named once.
  if (!key.empty() && key != file) where += fmt::format("'{}': ", key);
  return EscapeControlBytes(where + message);
}

}  // namespace

InputError::InputError(std::string file, int line, std::string key, const std::string& message)
    : std::runtime_error(Compose(file, line, key, message)),
      file_(std::move(file)),
      line_(line),
      key_(std::move(key)) {}

void ThrowInvariantError(const char* file, int line, const char* condition,
                         const std::string& message) {
  throw InvariantError(fmt::format("internal error at {}:{}: check '{}' failed: {}", file, line,
                                   condition, message));
}

}  // namespace ninatune::core
