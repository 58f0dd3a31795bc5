// Reading files back in tests: the whole file as bytes, and its count of complete lines.
#pragma once

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace ninatune::testing {

// The file's bytes ("" when it cannot be read).
inline std::string ReadAll(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Newline-terminated lines (a torn last line does not count).
inline long CompleteLines(const std::filesystem::path& path) {
  const std::string text = ReadAll(path);
  return static_cast<long>(std::count(text.begin(), text.end(), '\n'));
}

}  // namespace ninatune::testing
