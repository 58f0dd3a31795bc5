// Helpers of the fail-closed CLI tests (fail_closed_test.cc, fail_closed_weak_test.cc).
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/app/cli_runner.h"
#include "tests/file_text.h"

namespace ninatune::testing::fail_closed {

// What the tests use of the CLI runner, so that `using namespace testing::fail_closed` is all
// a test file needs.
using testing::FreshDirectory;
using testing::ReadAll;
using testing::RunCommand;
using testing::RunNinatune;
using testing::SourcePath;

inline std::string Q(const std::filesystem::path& p) { return "'" + p.string() + "'"; }

inline void Write(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// `text` with the first `from` replaced by `to` (which must be there).
inline std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

inline const std::string kRigTuned = SourcePath("configs/gains/rig_tuned.yaml");
inline const std::string kRigPlant = SourcePath("configs/plants/rig_2kg.yaml");
inline const std::string kArm = SourcePath("configs/plants/two_link_table1.yaml");
inline const std::string kTable2 = SourcePath("configs/gains/two_link_table2.yaml");
inline const std::string kSinusoid = SourcePath("configs/scenarios/section6_sinusoid.yaml");

// A tiny continuous tuning problem on the two-link arm (a few evaluations, 1 s runs).
inline std::string TinyProblem(const std::string& extra = "", double duration = 1.0) {
  return "tuning:\n  plant: " + kArm + "\n  start_gains: " + kTable2 +
         "\n  mode: continuous\n" + extra +
         "  free:\n    - {gain: K, subsystems: [load_1, load_2], bounds: [1, 50]}\n"
         "  scenarios:\n    - {file: " + kSinusoid + ", duration: " + std::to_string(duration) +
         "}\n  objective:\n    terms: {itae: {weight: 1, scale: 0.01}}\n"
         "  search: {seed: 3, max_evals: 3, lhs_points: 1, global: {evals: 1, population: 4}, "
         "local: {evals: 1, starts: 1}}\n";
}

}  // namespace ninatune::testing::fail_closed
