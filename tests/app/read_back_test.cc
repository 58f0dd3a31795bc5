// What ninatune writes, ninatune reads (class 6 of tests/BAD_INPUTS.md): every export format, written by the
// real executable under a directory whose name has spaces and non-ASCII letters, from gains
// with extreme but valid values (5e-324, DBL_MAX, 1e300, 1e-300, -0) and many joints (12),
// is read back by the project's own readers (io::LoadGainsFile for yaml, nlohmann-json — the
// JSON library of src/io — for json, io::YamlNode for ros2, the C compiler for the headers and
// the controller) to the same doubles. One parametrised test over the formats.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include "src/io/gains_file.h"
#include "src/io/yaml_reader.h"
#include "tests/app/cli_runner.h"
#include "tests/file_text.h"
#include "tests/tuners/ros2_parameter_types.h"

namespace ninatune {
namespace {

namespace fs = std::filesystem;
using testing::ReadAll;
using testing::RunCommand;
using testing::RunNinatune;
using testing::SourcePath;

constexpr int kJoints = 12;

// The path quoted for the shell (a ' inside written as '\'').
std::string Q(const fs::path& p) {
  std::string out = "'";
  for (const char c : p.string()) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// Table 2's gains over 12 joints, with extreme but valid numbers in some subsystems.
io::GainsFile ExtremeGains() {
  const io::GainsFile table2 = io::LoadGainsFile(SourcePath("configs/gains/two_link_table2.yaml"));
  io::GainsFile g;
  controllers::ControllerConfig& c = g.controller;
  c = table2.controller;
  c.inverse_map.assign(kJoints, table2.controller.inverse_map[0]);
  c.load.assign(kJoints, table2.controller.load[0]);
  c.motor.assign(kJoints, table2.controller.motor[0]);
  c.load_torque_limit.assign(kJoints, 0.0);
  c.motor_torque_limit.assign(kJoints, 6.0);
  c.sample_time = 1e-3;
  c.load[0].gains.A = 5e-324;                            // the smallest subnormal
  c.load[0].gains.B = std::numeric_limits<double>::max();
  c.load[1].gains.K = 1e300;
  c.motor[2].gains.theta_s = 1e-300;
  c.load[3].fs_hat0 = -0.0;
  c.motor[4].w_hat0 = -1e-300;
  c.motor[11].gains.Lambda = 1.0 / 3.0;
  c.inverse_map[5].k_s = 1e300;
  c.inverse_map[5].k_d = 1e-300;
  c.motor_torque_limit[7] = std::numeric_limits<double>::max();
  return g;
}

// Every double of the NINA subsystems, in the order of the file.
std::vector<double> Numbers(const controllers::ControllerConfig& c) {
  std::vector<double> out;
  for (int j = 0; j < c.num_joints(); ++j) {
    for (const controllers::NinaSubsystem* s : {&c.load[j], &c.motor[j]}) {
      out.insert(out.end(), {s->gains.theta_s, s->gains.K, s->gains.A, s->gains.B, s->gains.Lambda,
                             s->w_hat0, s->fs_hat0});
    }
  }
  return out;
}

// Bitwise equality (so -0 is not 0).
void ExpectSameBits(const std::vector<double>& a, const std::vector<double>& b, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_TRUE(a[i] == b[i] && std::signbit(a[i]) == std::signbit(b[i]))
        << what << " value " << i << ": " << a[i] << " vs " << b[i];
  }
}

class ExportReadBackTest : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    dir_ = testing::FreshDirectory("read_back_" + GetParam()) / "r\u00e9sultats d'\u00e9t\u00e9 \u2014 \u6e2c\u8a66";
    fs::create_directories(dir_);
    gains_ = ExtremeGains();
    io::WriteGainsFile((dir_ / "g\u00e4ins with spaces.yaml").string(), gains_);
  }
  // Exports the gains (forced: they carry no stability block) to `out`.
  testing::CliResult Export(const fs::path& out, const std::string& extra = "") const {
    return RunNinatune("export --gains " + Q(dir_ / "g\u00e4ins with spaces.yaml") + " --format " +
                       GetParam() + " --out " + Q(out) + " --force" + extra);
  }
  // Compiles `program` against the header(s) in `include` (strict C99) and returns its output.
  std::string CompileAndRun(const std::string& program, const fs::path& include,
                            const std::string& sources = "") const {
    std::ofstream(dir_ / "main.c") << program;
    const auto cc = RunCommand("cc -std=c99 -Wall -Wextra -Werror -pedantic -I " + Q(include) + " -o " +
                               Q(dir_ / "main") + " " + Q(dir_ / "main.c") + " " + sources + " -lm");
    EXPECT_EQ(cc.exit_code, 0) << cc.output;
    const auto run = RunCommand(Q(dir_ / "main"));
    EXPECT_EQ(run.exit_code, 0) << run.output;
    return run.output;
  }

  fs::path dir_;
  io::GainsFile gains_;
};

TEST_P(ExportReadBackTest, ExtremeValuesAndManyJointsReadBackBitForBit) {
  const std::string format = GetParam();
  // The gains file itself, through ninatune's reader.
  const io::GainsFile file = io::LoadGainsFile((dir_ / "g\u00e4ins with spaces.yaml").string());
  ExpectSameBits(Numbers(file.controller), Numbers(gains_.controller), "gains file");
  std::vector<double> back;
  if (format == "json") {
    const fs::path out = dir_ / "\u00e9xport.json";
    const auto r = Export(out);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const nlohmann::json j = nlohmann::json::parse(ReadAll(out));
    for (const auto& s : j["controller"]["subsystems"]) {
      for (const char* key : {"theta_s", "K", "A", "B", "Lambda", "W_hat0", "F_hat0"}) {
        back.push_back(s[key].get<double>());
      }
    }
    EXPECT_EQ(j["controller"]["inverse_map"]["k_s"][5].get<double>(), 1e300);
    EXPECT_EQ(j["controller"]["inverse_map"]["k_d"][5].get<double>(), 1e-300);
    EXPECT_EQ(j["controller"]["torque_limit"]["motor"][7].get<double>(),
              std::numeric_limits<double>::max());
  } else if (format == "yaml") {
    const fs::path out = dir_ / "\u00e9xport.yaml";
    const auto r = Export(out);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const io::GainsFile exported = io::LoadGainsFile(out.string());
    back = Numbers(exported.controller);
    EXPECT_EQ(exported.controller.num_joints(), kJoints);
    EXPECT_EQ(exported.controller.inverse_map[5].k_s, 1e300);
    EXPECT_EQ(exported.controller.inverse_map[5].k_d, 1e-300);
    EXPECT_EQ(exported.controller.motor_torque_limit[7], std::numeric_limits<double>::max());
  } else if (format == "ros2") {
    const fs::path out = dir_ / "ros2 params.yaml";
    const auto r = Export(out);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const io::YamlNode p = io::YamlNode::LoadFile(out.string()).Get("nina_controller").Get("ros__parameters");
    // ROS 2 types parameters by their spelling: the zero load limits, the 6 N m motor limits
    // and 5e-324 must read as doubles (0.0, 6.0, 5.0e-324), not as integers.
    EXPECT_EQ(testing::RealsNotSpelledAsReals(p), std::vector<std::string>{});
    EXPECT_EQ(p.Get("torque_limit").Get("load").Elements()[0].AsString(), "0.0");
    for (const io::YamlNode& name : p.Get("subsystems").Elements()) {
      const io::YamlNode s = p.Get(name.AsString());
      back.insert(back.end(), {s.GetDouble("theta_s"), s.GetDouble("K"), s.GetDouble("A"),
                               s.GetDouble("B"), s.GetDouble("Lambda"), s.GetDouble("W_hat0"),
                               s.GetDouble("F_hat0")});
    }
  } else if (format == "c-header") {
    const fs::path out = dir_ / "nina_gains.h";
    const auto r = Export(out);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    // Every double printed as a C99 hex float (exact), read back with strtod.
    const std::string printed = CompileAndRun(
        "#include <stdio.h>\n#include \"nina_gains.h\"\n"
        "int main(void) {\n  const NinaGainsConfig* c = NinaGains();\n  int i;\n"
        "  for (i = 0; i < NINA_GAINS_NUM_SUBSYSTEMS; ++i) {\n"
        "    const NinaSubsystemGains* s = &c->subsystems[i];\n"
        "    printf(\"%a %a %a %a %a %a %a\\n\", s->theta_s, s->K, s->A, s->B, s->Lambda,\n"
        "           s->W_hat0, s->F_hat0);\n  }\n  return 0;\n}\n",
        dir_);
    std::istringstream in(printed);
    for (std::string token; in >> token;) back.push_back(std::strtod(token.c_str(), nullptr));
  } else {  // c-controller: compiles strictly with 12 joints and steps (or refuses) without NaN
    const fs::path out = dir_ / "c ontr\u00f4ller";
    std::string ratios = " --gear-ratio 50";
    for (int j = 1; j < kJoints; ++j) ratios += ",50";
    const auto r = Export(out, ratios);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(ReadAll(out / "ninatune_controller.h").find("#define NINA_NUM_JOINTS 12"),
              std::string::npos);
    const std::string printed = CompileAndRun(
        "#include <math.h>\n#include <stdio.h>\n#include \"ninatune_controller.h\"\n"
        "static double state[NINA_STATE_DOUBLES];\n"
        "int main(void) {\n  double z[NINA_NUM_JOINTS] = {0}, tau[NINA_NUM_JOINTS];\n  int i, k, bad = 0;\n"
        "  nina_reset(state);\n"
        "  for (k = 0; k < 3; ++k) {\n"
        "    int s = nina_step(state, z, z, z, z, z, tau);\n"
        "    for (i = 0; i < NINA_NUM_JOINTS; ++i) bad += !isfinite(tau[i]);\n"
        "    printf(\"%d \", s);\n  }\n  printf(\"bad=%d\\n\", bad);\n  return 0;\n}\n",
        out, Q(out / "ninatune_controller.c"));
    EXPECT_NE(printed.find("bad=0"), std::string::npos) << printed;
    return;  // the controller's gains are compiled in; their bits are checked by the replay tests
  }
  ExpectSameBits(back, Numbers(gains_.controller), format);
}

INSTANTIATE_TEST_SUITE_P(EveryFormat, ExportReadBackTest,
                         ::testing::Values("yaml", "json", "ros2", "c-header", "c-controller"),
                         [](const ::testing::TestParamInfo<std::string>& param) {
                           std::string name = param.param;
                           for (char& c : name) {
                             if (c == '-') c = '_';
                           }
                           return name;
                         });

}  // namespace
}  // namespace ninatune
