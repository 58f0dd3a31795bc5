// The `ninatune compare` contract: every file of the comparison with the three controllers,
// sweeps, and bad configs rejected with exit code 2.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "src/io/compare_file.h"
#include "src/io/gains_file.h"
#include "src/io/metrics_json.h"
#include "src/io/plant_file.h"
#include "src/io/scenario_file.h"
#include "src/io/trace_csv.h"
#include "src/simulation/simulator.h"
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
  // Every controller's files are the library's simulation of the config, byte for byte.
  const io::CompareConfig config = io::LoadCompareFile((dir / "compare.yaml").string());
  const models::FlexiblePlant plant =
      io::FlexiblePlantOrThrow(io::LoadPlantFile(config.plant_path), config.plant_path);
  const simulation::Scenario scenario = io::LoadScenarioFile(config.scenario_path);
  metrics::MetricsOptions metric_options;
  metric_options.steady_state_start = scenario.steady_state_start;
  metric_options.estimation_steady_start = scenario.estimation_steady_start;
  std::map<std::string, metrics::TraceMetrics> computed;
  ASSERT_EQ(config.controllers.size(), 3u);
  for (const io::CompareRun& run : config.controllers) {
    const io::GainsFile gains = io::LoadGainsFile(run.gains_path);
    const simulation::SimulationResult result =
        simulation::Simulate(plant, gains.controller, scenario, config.options);
    const metrics::TraceMetrics m = metrics::ComputeTraceMetrics(
        result.trace, metric_options, controllers::ControllerTypeName(gains.controller.type),
        scenario.name, simulation::StatusName(result.status));
    EXPECT_EQ(ReadAll(out / run.name / "metrics.json"), io::FormatMetricsJson(m)) << run.name;
    EXPECT_EQ(ReadAll(out / run.name / "trace.csv"), io::FormatTraceCsv(result.trace)) << run.name;
    const metrics::TraceMetrics back =
        io::ReadMetricsJson((out / run.name / "metrics.json").string());
    EXPECT_EQ(back.controller, run.name);
    EXPECT_EQ(back.status, "ok");
    EXPECT_EQ(back.subsystems.size(), 4u);
    computed[run.name] = m;
  }
  // The tables carry the metrics' numbers: Table 3's link row of each controller has joint
  // 1's SSP band and CTP, Table 4 its SSE band, the effort table the peak torque.
  for (const auto& [name, m] : computed) {
    const metrics::SubsystemMetrics& link1 = m.subsystems.at("load_1");
    const metrics::SubsystemMetrics& link2 = m.subsystems.at("load_2");
    const std::string row3 = fmt::format(
        "| link | {} | {:.3f} ~ {:.3f} | {:.3f} ~ {:.3f} | {:.2f} | {:.2f} | {:.2f} |", name,
        link1.ssp_deg.first, link1.ssp_deg.second, link2.ssp_deg.first, link2.ssp_deg.second,
        link1.ctp_s, link2.ctp_s, (link1.ctp_s + link2.ctp_s) / 2);
    EXPECT_NE(ReadAll(out / "table3.md").find(row3), std::string::npos) << row3;
    const std::string row4 =
        fmt::format("| link | {} | {:.3f} ~ {:.3f} |", name, link1.sse.first, link1.sse.second);
    EXPECT_NE(ReadAll(out / "table4.md").find(row4), std::string::npos) << row4;
    const metrics::SubsystemMetrics& motor2 = m.subsystems.at("motor_2");
    const std::string effort =
        fmt::format("| {} | motor_2 | {:.4g} | {:.4g} | {:.3f} |", name, motor2.peak_tau,
                    motor2.tau_tv_per_s, motor2.saturated_s);
    EXPECT_NE(ReadAll(out / "effort.md").find(effort), std::string::npos) << effort;
  }
  // The manifest the figures are drawn from: one run per controller, in config order.
  const nlohmann::json manifest = nlohmann::json::parse(ReadAll(out / "compare.json"));
  EXPECT_EQ(manifest["name"], "short");
  EXPECT_EQ(manifest["joints"], 2);
  EXPECT_TRUE(manifest["sweep"].is_null());
  ASSERT_EQ(manifest["runs"].size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(manifest["runs"][i]["controller"], config.controllers[i].name);
    EXPECT_EQ(manifest["runs"][i]["directory"], config.controllers[i].name);
    EXPECT_EQ(manifest["runs"][i]["status"], "ok");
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
  const std::string sweep = ReadAll(out / "sweep.md");
  const nlohmann::json manifest = nlohmann::json::parse(ReadAll(out / "compare.json"));
  EXPECT_EQ(manifest["sweep"], "stiffness_scale");
  ASSERT_EQ(manifest["runs"].size(), 6u) << manifest.dump();
  std::map<std::string, metrics::TraceMetrics> by_directory;
  for (const nlohmann::json& run : manifest["runs"]) {
    const std::string controller = run["controller"];
    const double value = run["value"];
    const std::string directory = controller + fmt::format("/stiffness_scale_{:g}", value);
    EXPECT_EQ(run["directory"], directory);
    EXPECT_EQ(run["status"], "ok");
    // Every value ran for every controller, and its row in sweep.md carries the run's
    // metrics: status, and joint 1's link SSP band and CTP.
    const metrics::TraceMetrics m =
        io::ReadMetricsJson((out / directory / "metrics.json").string());
    EXPECT_EQ(m.controller, controller);
    EXPECT_EQ(m.status, "ok");
    const metrics::SubsystemMetrics& link1 = m.subsystems.at("load_1");
    const std::string row =
        fmt::format("| {:g} | {} | ok | {:.3f} ~ {:.3f} | {:.2f} |", value, controller,
                    link1.ssp_deg.first, link1.ssp_deg.second, link1.ctp_s);
    EXPECT_NE(sweep.find(row), std::string::npos) << row << "\n" << sweep;
    by_directory[directory] = m;
  }
  for (const char* controller : {"nina", "ftsmc", "rbfn"}) {
    for (const char* value : {"0.8", "1.2"}) {
      EXPECT_EQ(by_directory.count(std::string(controller) + "/stiffness_scale_" + value), 1u)
          << controller << " " << value;
    }
    // The swept stiffness changes the closed loop.
    EXPECT_NE(by_directory[std::string(controller) + "/stiffness_scale_0.8"]
                  .subsystems.at("motor_1")
                  .max_abs_deg,
              by_directory[std::string(controller) + "/stiffness_scale_1.2"]
                  .subsystems.at("motor_1")
                  .max_abs_deg)
        << controller;
  }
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
