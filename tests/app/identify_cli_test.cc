// `ninatune identify` and `ninatune synth-log` as a user runs them: exit codes (DESIGN.md
// section 9) and messages, and the plant file accepted by `ninatune simulate`.
#include <gtest/gtest.h>

#include <fstream>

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
  r = RunNinatune("simulate --plant " + (dir / "plant.yaml").string() + " --gains " +
                  SourcePath("configs/gains/rig_tuned.yaml") + " --scenario " +
                  SourcePath("configs/scenarios/section7_ramp_swing.yaml") +
                  " --out " + (dir / "sim").string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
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
