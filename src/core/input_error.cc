#include "src/core/input_error.h"

#include <fmt/format.h>

#include "src/core/check.h"

namespace ninatune::core {
namespace {

std::string Compose(const std::string& file, int line, const std::string& key,
                    const std::string& message) {
  std::string where;
  if (!file.empty()) where = line > 0 ? fmt::format("{}:{}: ", file, line) : file + ": ";
  if (!key.empty()) where += fmt::format("'{}': ", key);
  return where + message;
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
