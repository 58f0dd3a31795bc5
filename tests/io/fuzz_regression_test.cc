// Replays the fuzzers' inputs under plain GoogleTest (no libFuzzer, no clang needed): every
// crasher kept in tests/fuzz/crashers/<target>/ and every seed in tests/fuzz/corpus/<target>/
// goes through the same entry point as the fuzz target (tests/fuzz/fuzz_entry_points.h).
// The entry points swallow core::InputError; any other exception fails the test, and a
// memory error would crash it (and is caught by the ASan+UBSan build of the suite).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "src/io/yaml_reader.h"
#include "tests/fuzz/fuzz_entry_points.h"

namespace ninatune::fuzz {
namespace {

namespace fs = std::filesystem;

const std::vector<std::pair<std::string, std::function<void(std::string_view)>>>& Targets() {
  static const std::vector<std::pair<std::string, std::function<void(std::string_view)>>> targets =
      {{"rig_log", RunRigLog},
       {"yaml_loaders", RunYamlLoaders},
       {"experiment_spec", RunExperimentSpec},
       {"scenario", RunScenario},
       {"tuning_problem", RunTuningProblem},
       {"export_input", RunExportInput}};
  return targets;
}

// Runs every regular file (except .keep) under tests/fuzz/<folder>/<target>/; returns how many.
int ReplayAll(const std::string& folder) {
  int count = 0;
  for (const auto& [target, run] : Targets()) {
    const fs::path dir = fs::path(NINATUNE_SOURCE_DIR) / "tests" / "fuzz" / folder / target;
    if (!fs::is_directory(dir)) continue;
    for (const fs::directory_entry& entry : fs::directory_iterator(dir)) {
      if (!entry.is_regular_file() || entry.path().filename() == ".keep") continue;
      std::ifstream in(entry.path(), std::ios::binary);
      std::ostringstream bytes;
      bytes << in.rdbuf();
      SCOPED_TRACE(entry.path().string());
      EXPECT_NO_THROW(run(bytes.str()));
      ++count;
    }
  }
  return count;
}

TEST(FuzzRegressionTest, EveryKeptCrasherLoadsOrGivesAnInputError) {
  ReplayAll("crashers");
}

TEST(FuzzRegressionTest, EverySeedLoadsOrGivesAnInputError) {
  EXPECT_GT(ReplayAll("corpus"), 0);
}

TEST(FuzzRegressionTest, EntryPointsAcceptEmptyAndOddBytes) {
  for (const auto& [target, run] : Targets()) {
    SCOPED_TRACE(target);
    EXPECT_NO_THROW(run(""));
    EXPECT_NO_THROW(run(std::string_view("\0", 1)));
    EXPECT_NO_THROW(run("\x04\xEF\xBB\xBF\r\n:\n- [\n"));
  }
}

// The two timeouts the fuzzers found (crashers/yaml_loaders/timeout-9c94..., crashers/
// experiment_spec/timeout-ed85...) reduce to a stray ',' at document level, on which
// yaml-cpp 0.7's LoadAll loops forever; the reader now rejects it at its line.
TEST(FuzzRegressionTest, StrayFlowEntryIsASyntaxErrorNotAHang) {
  for (const char* text : {",", " ,", ", e: 2", "{a: 1}, b", "a: 1\n---\n,\n"}) {
    SCOPED_TRACE(text);
    try {
      io::YamlNode::Parse(text, "stray.yaml");
      ADD_FAILURE() << "no InputError";
    } catch (const core::InputError& e) {
      EXPECT_EQ(e.file(), "stray.yaml");
      EXPECT_NE(std::string(e.what()).find("YAML syntax error"), std::string::npos) << e.what();
    }
  }
  // Several real documents still parse as such (and are rejected as several documents).
  EXPECT_THROW(io::YamlNode::Parse("a: 1\n---\nb: 2\n", "two.yaml"), core::InputError);
  EXPECT_EQ(io::YamlNode::Parse("a: [1, 2]\n", "one.yaml").Get("a").Elements().size(), 2u);
}

}  // namespace
}  // namespace ninatune::fuzz
