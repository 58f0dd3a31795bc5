// The `ninatune compare` contract: every file of the comparison with the three controllers,
// sweeps, and bad configs rejected with exit code 2.
#include <gtest/gtest.h>

#include <fstream>

#include "tests/app/cli_runner.h"
#include "tests/file_text.h"

namespace ninatune::testing {
namespace {

namespace fs = std::filesystem;

using ninatune::testing::ReadAll;

// A 0.3 s copy of the Section 6 scenario (metric windows from 0.15 s) in `dir`.
void WriteShortScenario(const fs::path& dir) {
  std::string text = ReadAll(SourcePath("configs/scenarios/section6_sinusoid.yaml"));
  for (const auto& [key, value] : std::vector<std::pair<std::string, std::string>>{
           {"duration", "0.3"}, {"steady_state_start", "0.15"}, {"estimation_steady_start", "0.15"}}) {
    const std::size_t at = text.find(key + ":");
    text.replace(at, text.find_first_of("#\n", at) - at, key + ": " + value + " ");
  }
  std::ofstream(dir / "short.yaml") << text;
}

std::string CompareConfig(const fs::path& dir, const std::string& extra) {
  WriteShortScenario(dir);
  const std::string gains = SourcePath("configs/gains/");
  const fs::path path = dir / "compare.yaml";
  std::ofstream(path) << "compare:\n  name: short\n  plant: " << SourcePath("configs/plants/two_link_table1.yaml")
                      << "\n  scenario: short.yaml\n  integrator: {kind: rk4, rk4_step: 4.0e-6}\n"
                      << "  controllers:\n"
                      << "    - {name: nina, gains: " << gains << "two_link_table2.yaml}\n"
                      << "    - {name: ftsmc, gains: " << gains << "two_link_ftsmc.yaml}\n"
                      << "    - {name: rbfn, gains: " << gains << "two_link_rbfn.yaml}\n"
                      << extra;
  return path.string();
}

TEST(CompareCliTest, WritesEveryTableMetricsAndFigureForTheThreeControllers) {
  const fs::path dir = FreshDirectory("compare");
  const fs::path out = dir / "out";
  const CliResult r = RunNinatune("compare --config " + CompareConfig(dir, "") + " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* controller : {"nina", "ftsmc", "rbfn"}) {
    const std::string metrics = ReadAll(out / controller / "metrics.json");
    EXPECT_NE(metrics.find(std::string("\"controller\": \"") + controller + "\""), std::string::npos) << metrics;
    EXPECT_NE(metrics.find("\"status\": \"ok\""), std::string::npos) << metrics;
    EXPECT_TRUE(fs::exists(out / controller / "trace.csv")) << controller;
  }
  for (const char* table : {"table3.md", "table4.md", "effort.md"}) {
    const std::string text = ReadAll(out / table);
    for (const char* controller : {"nina", "ftsmc", "rbfn"}) {
      EXPECT_NE(text.find(std::string("| ") + controller + " |"), std::string::npos) << table << "\n" << text;
    }
  }
  EXPECT_NE(ReadAll(out / "table3.md").find("SSP (deg) joint 2"), std::string::npos);
  EXPECT_NE(ReadAll(out / "table4.md").find("SSE (N m) joint 1"), std::string::npos);
  EXPECT_FALSE(fs::exists(out / "step.md"));  // not a step scenario
  for (const char* figure : {"fig4_link_errors.png", "fig5_motor_errors.png", "fig6_estimation_errors.png",
                             "fig7_torques.png"}) {
    ASSERT_TRUE(fs::exists(out / figure)) << figure << "\n" << r.output;
    EXPECT_GT(fs::file_size(out / figure), 10000u) << figure;
  }
}

TEST(CompareCliTest, SweepRunsEveryValueAndTabulatesThem) {
  const fs::path dir = FreshDirectory("compare_sweep");
  const fs::path out = dir / "out";
  const CliResult r = RunNinatune(
      "compare --no-figures --config " +
      CompareConfig(dir, "  sweep: {parameter: stiffness_scale, values: [0.8, 1.2]}\n") + " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(out / "nina" / "stiffness_scale_0.8" / "metrics.json"));
  EXPECT_TRUE(fs::exists(out / "rbfn" / "stiffness_scale_1.2" / "metrics.json"));
  const std::string sweep = ReadAll(out / "sweep.md");
  EXPECT_NE(sweep.find("| 0.8 | ftsmc | ok |"), std::string::npos) << sweep;
  EXPECT_NE(sweep.find("| 1.2 | nina | ok |"), std::string::npos) << sweep;
  EXPECT_FALSE(fs::exists(out / "table3.md"));
}

TEST(CompareCliTest, ShippedSweepConfigsWithABadKeyFailWithExitCodeTwo) {
  for (const char* name : {"section6_link_length.yaml", "section6_stiffness.yaml", "section6_step_impulse.yaml"}) {
    const fs::path dir = FreshDirectory(std::string("compare_bad_") + name);
    std::string text = ReadAll(SourcePath(std::string("configs/paper/") + name));
    const std::size_t at = text.find("  controllers:");
    ASSERT_NE(at, std::string::npos) << name;
    text.insert(at, "  sweeps: {parameter: stiffness_scale, values: [1.0]}\n");
    // Keep the relative paths of the shipped file valid.
    const fs::path copy = fs::path(SourcePath("configs/paper")) / (std::string(".bad_") + name);
    std::ofstream(copy) << text;
    const CliResult r = RunNinatune("compare --config " + copy.string() + " --out " + (dir / "out").string());
    fs::remove(copy);
    EXPECT_EQ(r.exit_code, 2) << name << "\n" << r.output;
    EXPECT_NE(r.output.find("'compare.sweeps'"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("unknown key"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir / "out" / "compare.json"));
  }
}

TEST(CompareCliTest, BadSweepParameterAndDuplicateControllerAreRejected) {
  const fs::path dir = FreshDirectory("compare_bad");
  CliResult r = RunNinatune("compare --config " +
                            CompareConfig(dir, "  sweep: {parameter: gravity, values: [1.0]}\n") + " --out " +
                            (dir / "out").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("compare.sweep.parameter"), std::string::npos) << r.output;
  r = RunNinatune("compare --config " +
                  CompareConfig(dir, "    - {name: nina, gains: " + SourcePath("configs/gains/two_link_table2.yaml") + "}\n") +
                  " --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("duplicate controller name 'nina'"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace ninatune::testing
