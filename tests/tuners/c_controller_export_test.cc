// The c-controller export (tuners/c_controller_export.h): its interface text, its numbers,
// its refusals, and `ninatune export --format c-controller` through the executable (exit
// codes, nothing written on a refusal). That the generated code is the simulator's controller
// is c_controller_replay_test.cc; that it compiles strictly, c_controller_compile_test.sh.
#include "tuners/c_controller_export.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "src/core/input_error.h"
#include "tests/app/cli_runner.h"
#include "tests/file_text.h"

namespace ninatune::tuners {
namespace {

namespace fs = std::filesystem;
using testing::FreshDirectory;
using testing::RunNinatune;
using testing::SourcePath;

ExportInfo Info() {
  ExportInfo info;
  info.source_path = "configs/gains/rig_tuned.yaml";
  info.source_hash = "0123456789abcdef";
  info.toolkit_version = "0.1.0";
  info.verification = "stability block: holds";
  return info;
}

io::GainsFile RigGains() { return io::LoadGainsFile(SourcePath("configs/gains/rig_tuned.yaml")); }

CControllerFiles RigFiles(const std::string& prefix = "nina") {
  CControllerOptions o;
  o.gear_ratio = {50.0};
  o.symbol_prefix = prefix;
  return FormatCController(RigGains(), o, Info());
}

bool Contains(const std::string& text, const std::string& what) {
  return text.find(what) != std::string::npos;
}

TEST(CControllerExportTest, HeaderHasTheDocumentedStepInterface) {
  const CControllerFiles f = RigFiles();
  EXPECT_TRUE(Contains(f.header, "#define NINA_NUM_JOINTS 1\n"));
  EXPECT_TRUE(Contains(f.header, "#define NINA_SAMPLE_TIME 0.001 "));
  EXPECT_TRUE(Contains(f.header, "size_t nina_state_size(void);"));
  EXPECT_TRUE(Contains(f.header, "void   nina_reset(void *state);"));
  // The declaration of nina_step without its comments, whitespace collapsed. It returns a
  // status (NINA_STEP_OK or why the step was refused); a call that ignores it reads as before.
  const std::size_t begin = f.header.find("int    nina_step(");
  ASSERT_NE(begin, std::string::npos);
  std::string declaration = f.header.substr(begin, f.header.find(';', begin) + 1 - begin);
  declaration = std::regex_replace(declaration, std::regex(R"(/\*[^*]*\*/)"), " ");
  declaration = std::regex_replace(declaration, std::regex(R"(\s+)"), " ");
  EXPECT_EQ(declaration,
            "int nina_step(void *state, const double *q_load, const double *q_motor, "
            "const double *ref, const double *ref_dot, const double *ref_ddot, "
            "double *tau_motor);");
  EXPECT_TRUE(Contains(f.header, "extern \"C\""));
  // The system headers: libm's, and string.h for memcpy (which GCC and clang require even
  // freestanding); nothing else.
  std::string includes;
  const std::regex include(R"(#include <[^>]+>)");
  for (std::sregex_iterator i(f.source.begin(), f.source.end(), include), end; i != end; ++i) {
    includes += i->str() + " ";
  }
  EXPECT_EQ(includes, "#include <math.h> #include <string.h> ");
  // No allocation, no mutable file-scope data, nothing but libm.
  for (const char* banned : {"malloc", "calloc", "free(", "#include <stdlib.h>", "#include <stdio.h>"}) {
    EXPECT_FALSE(Contains(f.source, banned)) << banned;
  }
  EXPECT_FALSE(std::regex_search(f.source, std::regex(R"(\n(static )?(double|int) [a-zA-Z_]+(\[.*\])? *(=|;))")))
      << "a mutable global";
}

TEST(CControllerExportTest, HeaderCarriesProvenanceStabilityAndGearRatio) {
  const CControllerFiles f = RigFiles();
  EXPECT_TRUE(Contains(f.header, " * provenance:\n *   exported_by: 'ninatune 0.1.0'"));
  EXPECT_TRUE(Contains(f.header, "export_format: c-controller"));
  EXPECT_TRUE(Contains(f.header, "source_hash: '0123456789abcdef'"));
  EXPECT_TRUE(Contains(f.header, "verification: 'stability block: holds'"));
  EXPECT_TRUE(Contains(f.header, " * stability:\n *   theorem: 2"));
  EXPECT_TRUE(Contains(f.header, "gear ratio per joint: 50.0\n"));
  EXPECT_TRUE(Contains(f.header, "motor-shaft angle before the gear"));
  // A verification with measured velocities does not vouch for the differencing nina_step.
  EXPECT_TRUE(Contains(f.header, "holds for the velocity source its scenarios used"));
}

TEST(CControllerExportTest, EveryGainIsWrittenToReadBackToTheSameDouble) {
  const io::GainsFile g = RigGains();
  const CControllerFiles f = RigFiles();
  const controllers::NinaSubsystem& load = g.controller.load[0];
  const controllers::NinaSubsystem& motor = g.controller.motor[0];
  for (double v : {load.gains.theta_s, load.gains.K, load.gains.A, load.gains.B, load.gains.Lambda,
                   motor.gains.theta_s, motor.gains.K, motor.gains.A, motor.gains.B,
                   motor.gains.Lambda, g.controller.motor_torque_limit[0]}) {
    const std::string text = fmt::format("{:.17g}", v);
    ASSERT_TRUE(Contains(f.source, text)) << text;
    EXPECT_EQ(std::strtod(text.c_str(), nullptr), v);
  }
  EXPECT_TRUE(Contains(f.source, "static const int kConditionalIntegration = 1;"));
}

TEST(CControllerExportTest, PrefixRenamesEveryPublicSymbolAndTheDefaultKeepsNina) {
  const CControllerFiles rig = RigFiles("rig");
  for (const char* name : {"RIG_NUM_JOINTS", "RIG_SAMPLE_TIME", "RIG_STATE_DOUBLES", "rig_state_size",
                           "rig_reset", "rig_step(", "rig_step_with_velocity(",
                           "RIG_NINATUNE_CONTROLLER_H_"}) {
    EXPECT_TRUE(Contains(rig.header, name)) << name;
  }
  EXPECT_FALSE(std::regex_search(rig.header + rig.source, std::regex(R"(\bnina_|\bNINA_)")));
  EXPECT_TRUE(Contains(RigFiles().source, "int nina_step_with_velocity("));
}

TEST(CControllerExportTest, RefusesWhatHasNoVerifiedDiscretisation) {
  CControllerOptions o;
  o.gear_ratio = {1.0, 1.0};
  const io::GainsFile table2 = io::LoadGainsFile(SourcePath("configs/gains/two_link_table2.yaml"));
  try {
    FormatCController(table2, o, Info());
    ADD_FAILURE() << "continuous-only gains exported";
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.key(), "controller.sample_time");
  }
  const io::GainsFile ftsmc = io::LoadGainsFile(SourcePath("configs/gains/two_link_ftsmc.yaml"));
  EXPECT_THROW(FormatCController(ftsmc, o, Info()), core::InputError);
  o.gear_ratio = {50.0, 1.0};
  EXPECT_THROW(FormatCController(RigGains(), o, Info()), core::InputError);  // joint count
  o.gear_ratio = {0.0};
  EXPECT_THROW(FormatCController(RigGains(), o, Info()), core::InputError);
  o.gear_ratio = {50.0};
  for (const char* prefix : {"", "Nina", "1x", "a-b", "x y"}) {
    o.symbol_prefix = prefix;
    EXPECT_THROW(FormatCController(RigGains(), o, Info()), core::InputError) << prefix;
  }
}

// A whole-number period (sample_time: 1 or 2) must still be a double in the public macro:
// `1 / NINA_SAMPLE_TIME` in the caller's code is integer division otherwise.
TEST(CControllerExportTest, EveryNumberIsADoubleLiteralEvenWhenWhole) {
  io::GainsFile g = RigGains();
  g.controller.sample_time = 2.0;
  g.controller.inverse_map[0].k_s = 927.0;
  CControllerOptions o;
  o.gear_ratio = {50.0};
  const CControllerFiles f = FormatCController(g, o, Info());
  EXPECT_TRUE(Contains(f.header, "#define NINA_SAMPLE_TIME 2.0 ")) << f.header;
  EXPECT_TRUE(Contains(f.header, "gear ratio per joint: 50.0\n"));
  EXPECT_TRUE(Contains(f.source, "927.0, 1.54, 50.0}")) << f.source;
  const std::size_t table = f.source.find("kJoints[");
  ASSERT_NE(table, std::string::npos);
  const std::string joints = f.source.substr(table, f.source.find("};", table) - table);
  EXPECT_FALSE(std::regex_search(joints, std::regex(R"([{ ]-?[0-9]+[,}])"))) << joints;
}

// The generator is a library function too: numbers the generated code divides by, or that
// would print as `inf`/`nan` (not C), are refused by key even if the loader was bypassed.
TEST(CControllerExportTest, RefusesNumbersThatAreNotFiniteOrThatTheStepDividesBy) {
  CControllerOptions o;
  o.gear_ratio = {50.0};
  struct Bad {
    const char* key;
    void (*spoil)(io::GainsFile*);
  };
  const Bad bad[] = {
      {"controller.subsystems[load_1].theta_s", [](io::GainsFile* g) { g->controller.load[0].gains.theta_s = 0.0; }},
      {"controller.subsystems[motor_1].K", [](io::GainsFile* g) { g->controller.motor[0].gains.K = NAN; }},
      {"controller.subsystems[load_1].B", [](io::GainsFile* g) { g->controller.load[0].gains.B = INFINITY; }},
      {"controller.subsystems[motor_1].W_hat0", [](io::GainsFile* g) { g->controller.motor[0].w_hat0 = NAN; }},
      {"controller.inverse_map.k_s", [](io::GainsFile* g) { g->controller.inverse_map[0].k_s = 0.0; }},
      {"controller.inverse_map.k_d", [](io::GainsFile* g) { g->controller.inverse_map[0].k_d = -1.0; }},
      {"controller.sample_time", [](io::GainsFile* g) { g->controller.sample_time = INFINITY; }},
  };
  for (const Bad& b : bad) {
    io::GainsFile g = RigGains();
    b.spoil(&g);
    try {
      FormatCController(g, o, Info());
      ADD_FAILURE() << b.key << " accepted";
    } catch (const core::InputError& e) {
      EXPECT_EQ(e.key(), b.key);
    }
  }
}

// Prefixes that are C identifiers but give reserved names (`a__step`; C++ reserves every
// identifier with a double underscore, and the header is for C++ too).
TEST(CControllerExportTest, RefusesPrefixesThatGiveReservedNames) {
  CControllerOptions o;
  o.gear_ratio = {50.0};
  for (const char* prefix : {"a_", "a__b", "rig_"}) {
    o.symbol_prefix = prefix;
    EXPECT_THROW(FormatCController(RigGains(), o, Info()), core::InputError) << prefix;
  }
  o.symbol_prefix = "rig_2";
  EXPECT_NO_THROW(FormatCController(RigGains(), o, Info()));
}

// A gains path with "*/" would end the header comment early, and one with "/*" is an error
// under -Wall -Werror ("/*" within comment): neither may reach the comment as it is.
TEST(CControllerExportTest, PathsWithCommentMarkersStayInsideOneComment) {
  ExportInfo info = Info();
  info.source_path = "/data/run/*/x*/gains.yaml";
  CControllerOptions o;
  o.gear_ratio = {50.0};
  const CControllerFiles f = FormatCController(RigGains(), o, info);
  const std::size_t end = f.header.find("*/");
  ASSERT_NE(end, std::string::npos);
  const std::string comment = f.header.substr(0, end);
  EXPECT_EQ(comment.find("/*", 1), std::string::npos) << comment;
  EXPECT_TRUE(Contains(comment, "source_gains: '/data/run/ * /x* /gains.yaml'")) << comment;
}

// --- through the executable -----------------------------------------------------------

class CControllerExportCliTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = FreshDirectory("c_controller_export"); }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Out() const { return (dir_ / "controller").string(); }
  fs::path dir_;
};

TEST_F(CControllerExportCliTest, WritesBothFilesFromTheShippedRigGains) {
  const testing::CliResult r =
      RunNinatune("export --gains " + SourcePath("configs/gains/rig_tuned.yaml") +
                  " --format c-controller --gear-ratio 50 --out " + Out());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::is_regular_file(dir_ / "controller/ninatune_controller.h"));
  EXPECT_TRUE(fs::is_regular_file(dir_ / "controller/ninatune_controller.c"));
  // The source carries no provenance, so it is exactly the generator's.
  EXPECT_EQ(testing::ReadAll(dir_ / "controller/ninatune_controller.c"), RigFiles().source);
  EXPECT_NE(testing::ReadAll(dir_ / "controller/ninatune_controller.h").find("stability block: holds"),
            std::string::npos);
}

TEST_F(CControllerExportCliTest, GearRatioComesFromThePlantWhenGiven) {
  // --plant also verifies (as `ninatune verify`); its gear ratio must be the plant's.
  const testing::CliResult r = RunNinatune(
      "export --gains " + SourcePath("configs/gains/rig_tuned.yaml") +
      " --format c-controller --gear-ratio 40 --plant " + SourcePath("configs/plants/rig_2kg.yaml") +
      " --out " + Out());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--gear-ratio"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(Out()));
  const testing::CliResult ok = RunNinatune(
      "export --gains " + SourcePath("configs/gains/rig_tuned.yaml") + " --format c-controller --plant " +
      SourcePath("configs/plants/rig_4kg.yaml") + " --out " + Out());
  ASSERT_EQ(ok.exit_code, 0) << ok.output;
  const std::string header = testing::ReadAll(dir_ / "controller/ninatune_controller.h");
  EXPECT_NE(header.find("gear ratio per joint: 50.0\n"), std::string::npos);
  EXPECT_NE(header.find("rig_4kg.yaml: holds'"), std::string::npos);
  EXPECT_EQ(testing::ReadAll(dir_ / "controller/ninatune_controller.c"), RigFiles().source);
}

TEST_F(CControllerExportCliTest, RefusalsExitWithTheirCodeAndWriteNothing) {
  struct Refusal {
    std::string arguments;
    int exit_code;
    std::string message;
  };
  const std::string rig = SourcePath("configs/gains/rig_tuned.yaml");
  std::ofstream(dir_ / "a_file") << "x";
  const Refusal refusals[] = {
      // Continuous-only gains: no verified discretisation.
      {"--gains " + SourcePath("configs/gains/two_link_table2.yaml") + " --gear-ratio 1,1", 2,
       "controller.sample_time"},
      // Gains nothing vouches for (no stability block, no --plant): exit 3 like every format.
      {"--gains " + SourcePath("configs/gains/rig_table5.yaml") + " --gear-ratio 50", 3,
       "export refused"},
      {"--gains " + rig, 2, "--gear-ratio"},
      {"--gains " + rig + " --gear-ratio 50,1", 2, "one gear ratio per joint"},
      {"--gains " + rig + " --gear-ratio 50 --symbol-prefix 9lives", 2, "--symbol-prefix"},
      {"--gains " + SourcePath("configs/gains/two_link_ftsmc.yaml") + " --gear-ratio 1,1", 2,
       "controller.type"},
      // Verifying at another period than the one compiled in would not verify the export.
      {"--gains " + rig + " --plant " + SourcePath("configs/plants/rig_2kg.yaml") +
           " --sample-time 0.0005", 2, "'--sample-time': the exported step runs at the gains' sample_time (0.001 s)"},
      {"--gains " + rig + " --gear-ratio 50 --sample-time 0.002", 2, "'--sample-time'"},
      // A plant with another joint count names the plant, not a --gear-ratio never given.
      {"--gains " + rig + " --plant " + SourcePath("configs/plants/two_link_table1.yaml"), 2,
       "two_link_table1.yaml: 'joints': the plant has 2 joint(s), the gains 1"},
      {"--gains " + rig + " --gear-ratio 50 --symbol-prefix rig_", 2, "--symbol-prefix"},
  };
  for (const Refusal& f : refusals) {
    const testing::CliResult r = RunNinatune("export --format c-controller --out " + Out() + " " + f.arguments);
    EXPECT_EQ(r.exit_code, f.exit_code) << f.arguments << "\n" << r.output;
    EXPECT_NE(r.output.find(f.message), std::string::npos) << f.arguments << "\n" << r.output;
    EXPECT_FALSE(fs::exists(Out())) << f.arguments;
  }
  const testing::CliResult file = RunNinatune("export --format c-controller --gear-ratio 50 --gains " +
                                              rig + " --out " + (dir_ / "a_file").string());
  EXPECT_EQ(file.exit_code, 2) << file.output;
  EXPECT_EQ(testing::ReadAll(dir_ / "a_file"), "x");
  // --force exports the unverified gains, and the header says so.
  const testing::CliResult forced = RunNinatune(
      "export --format c-controller --gear-ratio 50 --force --out " + Out() + " --gains " +
      SourcePath("configs/gains/rig_table5.yaml"));
  ASSERT_EQ(forced.exit_code, 0) << forced.output;
  EXPECT_NE(testing::ReadAll(dir_ / "controller/ninatune_controller.h").find("(forced)"),
            std::string::npos);
}

TEST_F(CControllerExportCliTest, AGainsFileInTheOutputDirectoryUnderAnOutputNameIsNotOverwritten) {
  // The outputs are DIR/ninatune_controller.{h,c}: an input at one of those paths (here the
  // gains file itself) is a collision, exit 2 before any work, and the input is untouched.
  fs::create_directories(Out());
  const fs::path gains = fs::path(Out()) / "ninatune_controller.h";
  fs::copy_file(SourcePath("configs/gains/rig_tuned.yaml"), gains);
  const std::string before = testing::ReadAll(gains);
  const testing::CliResult r = RunNinatune("export --format c-controller --gear-ratio 50 --gains " +
                                           gains.string() + " --out " + Out());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--gains"), std::string::npos) << r.output;
  EXPECT_EQ(testing::ReadAll(gains), before);
  EXPECT_FALSE(fs::exists(fs::path(Out()) / "ninatune_controller.c"));
}

}  // namespace
}  // namespace ninatune::tuners
