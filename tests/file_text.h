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

// A tuning history with the value of every "wall_seconds" key emptied: the one field whose
// bytes differ between two runs of the same search (tuners/tuning_history.h).
inline std::string WithoutWallTimes(std::string text) {
  const std::string key = "\"wall_seconds\":[";
  for (std::size_t at = text.find(key); at != std::string::npos; at = text.find(key, at)) {
    at += key.size();
    const std::size_t end = text.find(']', at);
    if (end == std::string::npos) break;
    text.erase(at, end - at);
  }
  return text;
}

}  // namespace ninatune::testing
