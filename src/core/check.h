// Broken-invariant checks (STYLE.md, error tier 1). A failed check is a bug in ninatune,
// not bad input: it throws InvariantError naming the source file and line, which the CLI
// reports with exit code 1. Bad user input uses InputError (input_error.h) instead, and
// expected numerical outcomes are statuses, never exceptions.
#pragma once

#include <stdexcept>
#include <string>

namespace ninatune::core {

class InvariantError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

[[noreturn]] void ThrowInvariantError(const char* file, int line, const char* condition,
                                      const std::string& message);

}  // namespace ninatune::core

#define NINATUNE_CHECK(condition, message)                                             \
  do {                                                                                 \
    if (!(condition)) {                                                                \
      ::ninatune::core::ThrowInvariantError(__FILE__, __LINE__, #condition, (message)); \
    }                                                                                  \
  } while (false)
