// The `ninatune simulate` contract: files written, exit codes of DESIGN.md section 9 and
// messages that name the file and key.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <fstream>
#include <nlohmann/json.hpp>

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

std::string Arm() { return "--plant " + SourcePath("configs/plants/two_link_table1.yaml"); }
std::string Table2() { return "--gains " + SourcePath("configs/gains/two_link_table2.yaml"); }

// Replaces the value of the first `key:` line in a YAML text.
void SetValue(std::string* text, const std::string& key, const std::string& value) {
  const std::size_t at = text->find(key + ":");
  ASSERT_NE(at, std::string::npos) << key;
  const std::size_t end = text->find_first_of("#\n", at);
  text->replace(at, end - at, key + ": " + value + " ");
}

// A copy of the Section 6 scenario shortened to `duration` seconds.
std::string ShortScenario(const fs::path& dir, double duration) {
  std::ifstream in(SourcePath("configs/scenarios/section6_sinusoid.yaml"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  SetValue(&text, "duration", std::to_string(duration));
  SetValue(&text, "steady_state_start", std::to_string(duration / 2));
  SetValue(&text, "estimation_steady_start", std::to_string(duration / 2));
  const fs::path path = dir / "short.yaml";
  std::ofstream(path) << text;
  return "--scenario " + path.string();
}

std::string WriteFile(const fs::path& path, const std::string& text) {
  std::ofstream(path) << text;
  return path.string();
}

TEST(SimulateCliTest, WritesTraceAndMetricsAndPrintsTable) {
  const fs::path dir = FreshDirectory("ok");
  const CliResult r = RunNinatune("simulate " + Arm() + " " + Table2() + " " +
                                  ShortScenario(dir, 0.5) + " --out " + (dir / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir / "out" / "trace.csv"));
  EXPECT_TRUE(fs::exists(dir / "out" / "metrics.json"));
  EXPECT_NE(r.output.find("SSP (deg)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("motor_2"), std::string::npos) << r.output;
  std::ifstream metrics(dir / "out" / "metrics.json");
  std::string json((std::istreambuf_iterator<char>(metrics)), std::istreambuf_iterator<char>());
  EXPECT_NE(json.find("\"status\": \"ok\""), std::string::npos) << json;
}

// What `simulate` writes is what the library computes: the same plant, gains, scenario and
// integrator through simulation::Simulate and metrics::ComputeTraceMetrics give the same
// bytes of trace.csv and metrics.json; and metrics.json has every key of DESIGN.md section 9
// for every subsystem, with the values the metrics reader reads back.
TEST(SimulateCliTest, TraceAndMetricsAreTheLibrarySimulationsBytes) {
  const fs::path dir = FreshDirectory("library");
  const std::string scenario_arg = ShortScenario(dir, 0.2);
  const CliResult r =
      RunNinatune("simulate " + Arm() + " " + Table2() + " " + scenario_arg +
                  " --integrator rk4 --rk4-step 1e-5 --out " + (dir / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;

  const models::FlexiblePlant plant = io::FlexiblePlantOrThrow(
      io::LoadPlantFile(SourcePath("configs/plants/two_link_table1.yaml")), "plant");
  const io::GainsFile gains = io::LoadGainsFile(SourcePath("configs/gains/two_link_table2.yaml"));
  const simulation::Scenario scenario = io::LoadScenarioFile((dir / "short.yaml").string());
  simulation::SimulationOptions options;
  options.integrator.kind = simulation::IntegratorKind::kRk4;
  options.integrator.rk4_step = 1e-5;
  const simulation::SimulationResult result =
      simulation::Simulate(plant, gains.controller, scenario, options);
  ASSERT_EQ(result.status, simulation::SimulationStatus::kOk) << result.message;
  metrics::MetricsOptions metric_options;
  metric_options.steady_state_start = scenario.steady_state_start;
  metric_options.estimation_steady_start = scenario.estimation_steady_start;
  const metrics::TraceMetrics expected =
      metrics::ComputeTraceMetrics(result.trace, metric_options, "nina", scenario.name, "ok");

  EXPECT_EQ(ReadAll(dir / "out" / "trace.csv"), io::FormatTraceCsv(result.trace));
  const std::string json = ReadAll(dir / "out" / "metrics.json");
  EXPECT_EQ(json, io::FormatMetricsJson(expected));

  const nlohmann::json j = nlohmann::json::parse(json);
  EXPECT_EQ(j["controller"], "nina");
  EXPECT_EQ(j["scenario"], scenario.name);
  EXPECT_EQ(j["status"], "ok");
  ASSERT_EQ(j["subsystems"].size(), 4u) << json;
  for (const char* name : {"load_1", "motor_1", "load_2", "motor_2"}) {
    const nlohmann::json& m = j["subsystems"][name];
    for (const char* key : {"ssp_deg", "ctp_s", "sse", "cte_s", "rms_deg", "max_abs_deg", "iae",
                            "ise", "itae", "peak_tau", "tau_tv_per_s", "saturated_s"}) {
      EXPECT_TRUE(m.contains(key)) << name << "." << key;
    }
    const metrics::SubsystemMetrics& e = expected.subsystems.at(name);
    EXPECT_EQ(m["max_abs_deg"].get<double>(), e.max_abs_deg) << name;
    EXPECT_EQ(m["peak_tau"].get<double>(), e.peak_tau) << name;
    EXPECT_GT(m["peak_tau"].get<double>(), 0.0) << name;  // the controller acts
  }
  // The trace: one row per output time over the whole scenario, every subsystem's columns.
  const io::NumericCsv trace = io::ReadTraceCsv((dir / "out" / "trace.csv").string());
  EXPECT_EQ(trace.Column("t").size(), result.trace.time.size());
  EXPECT_DOUBLE_EQ(trace.Column("t").back(), scenario.duration);
  for (const char* column : {"load_1.e", "motor_2.tau", "load_2.F_hat"}) {
    EXPECT_EQ(trace.Column(column).size(), result.trace.time.size()) << column;
  }
  // The printed table carries the file's numbers.
  EXPECT_NE(r.output.find("status ok"), std::string::npos) << r.output;
}

// --newton-coefficient and --motor-velocity-atol-scale reach the integrator: CVODE's own
// coefficient (0.1) with one scalar tolerance is the run before those settings, with the
// integrator's counts of the library run with the same options; a value that is not a
// positive finite number is a usage error naming the flag.
TEST(SimulateCliTest, CvodeSettingsFlagsReachTheIntegrator) {
  const fs::path dir = FreshDirectory("cvode_settings");
  const std::string scenario_arg = ShortScenario(dir, 1.0);
  const CliResult r = RunNinatune("simulate " + Arm() + " " + Table2() + " " + scenario_arg +
                                  " --newton-coefficient 0.1 --motor-velocity-atol-scale 1 --out " +
                                  (dir / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const models::FlexiblePlant plant = io::FlexiblePlantOrThrow(
      io::LoadPlantFile(SourcePath("configs/plants/two_link_table1.yaml")), "plant");
  const io::GainsFile gains = io::LoadGainsFile(SourcePath("configs/gains/two_link_table2.yaml"));
  const simulation::Scenario scenario = io::LoadScenarioFile((dir / "short.yaml").string());
  simulation::SimulationOptions before;
  before.integrator.nonlinear_convergence_coefficient = 0.1;
  before.integrator.motor_velocity_tolerance_scale = 1.0;
  const simulation::SimulationResult old_settings = simulation::Simulate(plant, gains.controller, scenario, before);
  const simulation::SimulationResult defaults =
      simulation::Simulate(plant, gains.controller, scenario, simulation::SimulationOptions{});
  ASSERT_NE(old_settings.counters.steps, defaults.counters.steps);
  EXPECT_NE(r.output.find(fmt::format("integrator: {} steps", old_settings.counters.steps)), std::string::npos)
      << r.output;
  EXPECT_EQ(ReadAll(dir / "out" / "trace.csv"), io::FormatTraceCsv(old_settings.trace));
  for (const std::string bad : {"--newton-coefficient 0", "--newton-coefficient -0.1", "--newton-coefficient nan",
                                "--motor-velocity-atol-scale 0", "--motor-velocity-atol-scale inf"}) {
    const CliResult refused = RunNinatune("simulate " + Arm() + " " + Table2() + " " + scenario_arg + " " + bad +
                                          " --out " + (dir / "bad").string());
    EXPECT_EQ(refused.exit_code, 2) << bad << "\n" << refused.output;
    EXPECT_NE(refused.output.find(bad.substr(0, bad.find(' '))), std::string::npos) << bad << "\n" << refused.output;
    EXPECT_FALSE(fs::exists(dir / "bad" / "trace.csv")) << bad;
  }
}

TEST(SimulateCliTest, DivergingSampledRunWritesBothFilesAndExitsOne) {
  const fs::path dir = FreshDirectory("diverged");
  const CliResult r = RunNinatune("simulate " + Arm() + " " + Table2() + " " + ShortScenario(dir, 0.5) +
                                  " --mode sampled --sample-time 0.001 --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("diverged"), std::string::npos) << r.output;
  ASSERT_TRUE(fs::exists(dir / "out" / "trace.csv"));
  std::ifstream metrics(dir / "out" / "metrics.json");
  std::string json((std::istreambuf_iterator<char>(metrics)), std::istreambuf_iterator<char>());
  EXPECT_NE(json.find("\"status\": \"diverged\""), std::string::npos) << json;
}

TEST(SimulateCliTest, MissingRequiredOptionIsUsageError) {
  const CliResult r = RunNinatune("simulate " + Arm() + " " + Table2());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--scenario"), std::string::npos) << r.output;
}

TEST(SimulateCliTest, UnknownModeIsUsageError) {
  const fs::path dir = FreshDirectory("mode");
  const CliResult r = RunNinatune("simulate " + Arm() + " " + Table2() + " " + ShortScenario(dir, 0.1) +
                                  " --mode hybrid --out " + dir.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--mode"), std::string::npos) << r.output;
}

// --sample-time and --sampled-integrator mean nothing to a continuous run: refused (exit 2,
// naming the flag, nothing written) rather than silently ignored.
TEST(SimulateCliTest, SampledModeFlagsOnAContinuousRunAreRefused) {
  const fs::path dir = FreshDirectory("sampled_flags");
  for (const std::string flag : {"--sample-time 0.002", "--sampled-integrator cvode"}) {
    const CliResult r = RunNinatune("simulate " + Arm() + " " + Table2() + " " +
                                    ShortScenario(dir, 0.1) + " " + flag + " --out " +
                                    (dir / "out").string());
    EXPECT_EQ(r.exit_code, 2) << flag << "\n" << r.output;
    EXPECT_NE(r.output.find("'" + flag.substr(0, flag.find(' ')) +
                            "': applies to --mode sampled only; this run is --mode continuous"),
              std::string::npos)
        << r.output;
    EXPECT_FALSE(fs::exists(dir / "out" / "trace.csv"));
  }
  // With --mode sampled both are accepted.
  const CliResult ok = RunNinatune("simulate " + Arm() + " " + Table2() + " " +
                                   ShortScenario(dir, 0.1) +
                                   " --mode sampled --sample-time 0.0001 --sampled-integrator cvode"
                                   " --out " + (dir / "out").string());
  EXPECT_NE(ok.exit_code, 2) << ok.output;
}

// A named plant integrator of the sampled loop under --integrator rk4 would be ignored (the
// fixed step integrates the plant): refused, naming the flag; `auto` is accepted.
TEST(SimulateCliTest, ANamedSampledIntegratorWithTheFixedRk4IsRefused) {
  const fs::path dir = FreshDirectory("sampled_rk4");
  const std::string base = "simulate " + Arm() + " " + Table2() + " " + ShortScenario(dir, 0.01) +
                           " --mode sampled --sample-time 0.0001 --integrator rk4 --rk4-step 0.0001";
  for (const std::string name : {"rk43", "dormand-prince", "cvode"}) {
    const CliResult r = RunNinatune(base + " --sampled-integrator " + name + " --out " + (dir / "out").string());
    EXPECT_EQ(r.exit_code, 2) << name << "\n" << r.output;
    EXPECT_NE(r.output.find("'--sampled-integrator': '" + name + "' applies to --integrator cvode only"),
              std::string::npos)
        << r.output;
    EXPECT_FALSE(fs::exists(dir / "out" / "trace.csv"));
  }
  const CliResult ok = RunNinatune(base + " --sampled-integrator auto --out " + (dir / "out").string());
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
}

TEST(SimulateCliTest, MissingPlantFileNamesTheFile) {
  const fs::path dir = FreshDirectory("missing");
  const CliResult r = RunNinatune("simulate --plant " + (dir / "nope.yaml").string() + " " + Table2() +
                                  " " + ShortScenario(dir, 0.1) + " --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("nope.yaml"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out" / "trace.csv"));
}

TEST(SimulateCliTest, NegativeInertiaNamesFileLineAndKey) {
  const fs::path dir = FreshDirectory("negative");
  std::ifstream in(SourcePath("configs/plants/two_link_table1.yaml"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  SetValue(&text, "J_1", "-2.2e-3");
  const std::string plant = WriteFile(dir / "plant.yaml", text);
  const CliResult r = RunNinatune("simulate --plant " + plant + " " + Table2() + " " +
                                  ShortScenario(dir, 0.1) + " --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("plant.yaml:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("J_1"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out" / "trace.csv"));
}

TEST(SimulateCliTest, GainsForAnotherPlantAreRejected) {
  const fs::path dir = FreshDirectory("mismatch");
  const CliResult r = RunNinatune("simulate " + Arm() + " --gains " +
                                  SourcePath("configs/gains/rig_table5.yaml") + " " +
                                  ShortScenario(dir, 0.1) + " --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("rig_table5.yaml"), std::string::npos) << r.output;
}

TEST(SimulateCliTest, SampledModeWithoutPeriodIsRejected) {
  const fs::path dir = FreshDirectory("period");
  const CliResult r = RunNinatune("simulate " + Arm() + " " + Table2() + " " + ShortScenario(dir, 0.1) +
                                  " --mode sampled --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("sample_time"), std::string::npos) << r.output;
}

TEST(SimulateCliTest, OutputPathThatIsAFileIsRejectedBeforeSimulating) {
  const fs::path dir = FreshDirectory("outfile");
  const std::string file = WriteFile(dir / "taken", "x");
  const CliResult r = RunNinatune("simulate " + Arm() + " " + Table2() + " " + ShortScenario(dir, 0.1) +
                                  " --out " + file);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("expected a directory"), std::string::npos) << r.output;
}

TEST(SimulateCliTest, NoSubcommandIsUsageError) {
  EXPECT_EQ(RunNinatune("").exit_code, 2);
  EXPECT_EQ(RunNinatune("frobnicate").exit_code, 2);
}

TEST(SimulateCliTest, HelpExitsZero) {
  const CliResult r = RunNinatune("simulate --help");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("--integrator"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace ninatune::testing
