// `ninatune identify` and `ninatune synth-log` as a user runs them: exit codes (DESIGN.md
// section 9) and messages, the numerical faults (exit 2 for the data's, 1 for the fit's), the
// output location checked before the work, and the plant file accepted by `ninatune simulate`.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <regex>
#include <utility>
#include <vector>

#include "tests/app/cli_runner.h"

namespace ninatune::testing {
namespace {

namespace fs = std::filesystem;

std::string Example(const std::string& name) { return SourcePath("configs/examples/" + name); }

TEST(IdentifyCliTest, BrokenLogExitsTwoWithFileRowAndColumn) {
  const fs::path dir = FreshDirectory("identify_broken");
  std::ifstream in(Example("rig_2kg_validation.csv"));
  std::string line, text;
  int row = 0;
  while (std::getline(in, line) && row < 200) {
    ++row;
    if (row == 120) line = line.substr(0, line.find(',')) + ",nan" + line.substr(line.find(',', line.find(',') + 1));
    text += line + "\n";
  }
  std::ofstream(dir / "broken.csv") << text;
  const CliResult r = RunNinatune("identify --model rig --log " + (dir / "broken.csv").string() +
                                  " --out " + (dir / "p.yaml").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("broken.csv:120"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("q_load"), std::string::npos) << r.output;
}

TEST(IdentifyCliTest, MissingGearRatioSaysWhereToGiveIt) {
  const fs::path dir = FreshDirectory("identify_gear");
  std::ifstream in(Example("rig_2kg_validation.csv"));
  std::string line, text;
  int row = 0;
  while (std::getline(in, line) && row < 400) {
    if (line.rfind("# gear_ratio", 0) == 0) continue;
    ++row;
    text += line + "\n";
  }
  std::ofstream(dir / "nogear.csv") << text;
  const CliResult r = RunNinatune("identify --model rig --log " + (dir / "nogear.csv").string() +
                                  " --out " + (dir / "p.yaml").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--gear-ratio"), std::string::npos) << r.output;
}

TEST(IdentifyCliTest, PlantFileIsAcceptedBySimulate) {
  const fs::path dir = FreshDirectory("identify_simulate");
  const fs::path log = dir / "log.csv";
  const fs::path excitation = dir / "e.yaml";
  std::ofstream(excitation)
      << "excitation:\n  duration: 4.0\n  ramp_time: 1.0\n  substeps: 4\n"
         "  sensors: {load_encoder_counts: 65536, motor_encoder_counts: 4096, torque_sensor: true,\n"
         "            torque_sensor_std: 0.05, torque_sensor_offset: 0.15}\n";
  // The Table 5 rig, so that the shipped rig gains stabilise the identified plant.
  CliResult r = RunNinatune("synth-log --plant " + SourcePath("configs/plants/rig_2kg.yaml") +
                            " --excitation " + excitation.string() + " --out " + log.string() + " --seed 3");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = RunNinatune("identify --model rig --log " + log.string() + " --out " + (dir / "plant.yaml").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("95 % interval"), std::string::npos) << r.output;
  // Table 5 has no friction: the fit puts it at zero, which is reported but not a fault.
  EXPECT_NE(r.output.find("numerical outcomes: 0 fault(s)"), std::string::npos) << r.output;
  {
    std::ifstream in(dir / "plant.yaml");
    const std::string plant((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(plant.find("numerical_outcomes:"), std::string::npos) << plant;
    EXPECT_NE(plant.find("non_finite_evaluations:"), std::string::npos) << plant;
  }
  r = RunNinatune("simulate --plant " + (dir / "plant.yaml").string() + " --gains " +
                  SourcePath("configs/gains/rig_tuned.yaml") + " --scenario " +
                  SourcePath("configs/scenarios/section7_ramp_swing.yaml") +
                  " --out " + (dir / "sim").string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

// The numerical faults as a user meets them: the data's faults exit 2, the fit's exit 1, each
// with a message naming the fault, and no plant file either way.
TEST(IdentifyCliTest, LogWithoutMotionExitsTwoAndWritesNothing) {
  const fs::path dir = FreshDirectory("identify_still");
  std::ofstream(dir / "still.yaml")
      << "excitation:\n  duration: 2.0\n  ramp_time: 0.5\n  substeps: 4\n  set_point: 0.0\n"
         "  signal: {type: multisine, amplitude: 0.0, f_min: 0.2, f_max: 15, num_tones: 30}\n"
         "  sensors: {load_encoder_counts: 65536, motor_encoder_counts: 4096}\n";
  CliResult r = RunNinatune("synth-log --plant " + SourcePath("configs/plants/rig_2kg.yaml") +
                            " --excitation " + (dir / "still.yaml").string() + " --out " +
                            (dir / "still.csv").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = RunNinatune("identify --model rig --log " + (dir / "still.csv").string() + " --out " +
                  (dir / "p.yaml").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("ninatune identify: no_excitation: no parameter can be identified"),
            std::string::npos) << r.output;
  EXPECT_NE(r.output.find("no motion"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "p.yaml"));
}

// A rigid axis that only moves one way: F_c and the offset are the same column.
void WriteOneWayLog(const fs::path& path) {
  std::ofstream out(path);
  out << "# coulomb_velocity: 0.001\nt,q,tau\n";
  const double w = 2.0 * M_PI * 1.5;
  for (int i = 0; i < 2000; ++i) {
    const double t = i * 1e-3;
    const double qd = 0.2 + 0.01 * w * std::cos(w * t);
    const double qdd = -0.01 * w * w * std::sin(w * t);
    out << fmt::format("{:.6f},{:.9f},{:.9f}\n", t, 0.2 * t + 0.01 * std::sin(w * t),
                       2.0 * qdd + 5.0 * qd + 1.5 + 0.3);
  }
}

TEST(IdentifyCliTest, UnidentifiableParameterExitsTwoNamingItAndTheRemedyWorks) {
  const fs::path dir = FreshDirectory("identify_collinear");
  WriteOneWayLog(dir / "oneway.csv");
  CliResult r = RunNinatune("identify --model rigid_axis --method equation_error --log " +
                            (dir / "oneway.csv").string() + " --out " + (dir / "p.yaml").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("ninatune identify: not_identifiable: F_c, offset are not identifiable "
                          "from this log: their equation-error regressors are collinear"),
            std::string::npos) << r.output;
  EXPECT_NE(r.output.find("or fix it (parameters: {F_c: {initial: <value>, fixed: true}})"),
            std::string::npos) << r.output;
  EXPECT_NE(r.output.find("not identifiable"), std::string::npos) << r.output;  // the table
  EXPECT_FALSE(fs::exists(dir / "p.yaml"));
  // The remedy the message gives: fix one of the two in the spec.
  std::ofstream(dir / "spec.yaml") << "identification:\n  model: rigid_axis\n"
                                      "  parameters:\n    F_c: {initial: 1.5, fixed: true}\n";
  r = RunNinatune("identify --model rigid_axis --method equation_error --log " +
                  (dir / "oneway.csv").string() + " --spec " + (dir / "spec.yaml").string() +
                  " --out " + (dir / "p.yaml").string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir / "p.yaml"));
}

TEST(IdentifyCliTest, DivergingModelExitsOneWithTheNonFiniteCount) {
  const fs::path dir = FreshDirectory("identify_diverging");
  std::ofstream(dir / "e.yaml") << "excitation:\n  duration: 2.0\n  ramp_time: 0.5\n  substeps: 4\n";
  CliResult r = RunNinatune("synth-log --plant " + SourcePath("configs/plants/rig_2kg.yaml") +
                            " --excitation " + (dir / "e.yaml").string() + " --out " +
                            (dir / "log.csv").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ofstream(dir / "stiff.yaml") << "identification:\n  parameters:\n    k_s: {initial: 1.0e9}\n";
  r = RunNinatune("identify --model rig --log " + (dir / "log.csv").string() + " --spec " +
                  (dir / "stiff.yaml").string() + " --out " + (dir / "p.yaml").string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  const std::regex count(R"(non_finite_model: the output-error fit failed: ([1-9][0-9]*) of [0-9]+ residual evaluations were not finite)");
  EXPECT_TRUE(std::regex_search(r.output, count)) << r.output;
  EXPECT_EQ(r.output.find("WARNING: Logging"), std::string::npos) << r.output;  // no glog on stderr
  EXPECT_FALSE(fs::exists(dir / "p.yaml"));
}

// The output location is checked before the identification starts: exit 2, a message naming
// --out, and nothing written (the log would take the fit seconds to identify).
TEST(IdentifyCliTest, UnusableOutputLocationExitsTwoBeforeTheWork) {
  const fs::path dir = FreshDirectory("identify_out");
  const std::string log = " --log " + Example("rig_2kg_estimation.csv");
  std::ofstream(dir / "file") << "not a directory\n";
  fs::create_directories(dir / "folder.yaml");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--out /proc/ninatune_identify/p.yaml", "/proc"},
      {"--out /proc/p.yaml", "/proc"},
      {"--out " + (dir / "folder.yaml").string(), "directory"},
      {"--out " + (dir / "file" / "p.yaml").string(), "file"},
      {"--out " + (dir / "p.yaml").string() + " --report /proc/ninatune_report", "/proc"},
  };
  for (const auto& [where, what] : cases) {
    const CliResult r = RunNinatune("identify --model rig" + log + " " + where);
    EXPECT_EQ(r.exit_code, 2) << where << "\n" << r.output;
    EXPECT_NE(r.output.find(what), std::string::npos) << where << "\n" << r.output;
    EXPECT_NE(r.output.find(where.find("--report") == std::string::npos ? "--out" : "--report"),
              std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("model rig"), std::string::npos) << "identified first:\n" << r.output;
  }
  EXPECT_FALSE(fs::exists(dir / "p.yaml"));
  EXPECT_TRUE(fs::is_directory(dir / "folder.yaml"));
  EXPECT_TRUE(fs::is_regular_file(dir / "file"));
}

TEST(IdentifyCliTest, SynthLogMissingExcitationFileExitsTwo) {
  const fs::path dir = FreshDirectory("synth_missing");
  const CliResult r = RunNinatune("synth-log --plant " + SourcePath("configs/identification/rig_2kg_truth.yaml") +
                                  " --excitation " + (dir / "absent.yaml").string() + " --out " +
                                  (dir / "log.csv").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("absent.yaml"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace ninatune::testing
