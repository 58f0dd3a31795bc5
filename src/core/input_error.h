// Bad user input (STYLE.md, error tier 2): thrown while loading a file or parsing the
// command line, caught by the CLI and reported as exit code 2 with one message that names
// the file, the line (1-based, 0 when unknown), the key or column, and what was expected.
#pragma once

#include <stdexcept>
#include <string>

namespace ninatune::core {

class InputError : public std::runtime_error {
 public:
  // `what()` reads "<file>:<line>: <key>: <message>"; empty parts are left out.
  InputError(std::string file, int line, std::string key, const std::string& message);

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& key() const { return key_; }

 private:
  std::string file_;
  int line_;
  std::string key_;
};

}  // namespace ninatune::core
