// Runs the ninatune executable as a user would (a shell command), capturing its exit code
// and its combined output.
#pragma once

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace ninatune::testing {

struct CliResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

// Runs a shell command line (stderr joined to stdout).
inline CliResult RunCommand(const std::string& command_line) {
  CliResult result;
  FILE* pipe = popen((command_line + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return result;
  std::array<char, 4096> buffer{};
  while (fgets(buffer.data(), static_cast<int>(buffer.size()), pipe) != nullptr) {
    result.output += buffer.data();
  }
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

inline CliResult RunNinatune(const std::string& arguments) {
  return RunCommand(std::string(NINATUNE_BINARY) + " " + arguments);
}

inline std::string SourcePath(const std::string& relative) {
  return std::string(NINATUNE_SOURCE_DIR) + "/" + relative;
}

// A fresh, empty directory for one test. The process id keeps tests that ctest runs in
// parallel (one process per test) out of each other's way.
inline std::filesystem::path FreshDirectory(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("ninatune_cli_" + name + "_" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// The first `lines` lines of a shipped file (SourcePath(from)) written to `to`.
inline void CopyHead(const std::string& from, const std::filesystem::path& to, int lines) {
  std::ifstream in(SourcePath(from));
  std::ofstream out(to);
  std::string line;
  for (int n = 0; n < lines && std::getline(in, line); ++n) out << line << "\n";
}

// The whole text of a file ("" when it cannot be read).
inline std::string ReadText(const std::filesystem::path& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// The first 8 s of the example's estimation log (1 kHz) as dir/short.csv: a few fits take
// a few seconds.
inline std::filesystem::path ShortExampleLog(const std::filesystem::path& dir) {
  const std::filesystem::path log = dir / "short.csv";
  CopyHead("configs/examples/rig_2kg_estimation.csv", log, 8000);
  return log;
}

}  // namespace ninatune::testing
