// The command line refuses, before any work, an output set that cannot be written whole
// (one path given as a file and as a directory, a dangling link on the way to a directory),
// reads every integer flag in decimal digits only, and names a flag that caused an error once.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <set>
#include <string>

#include "tests/app/cli_runner.h"

namespace ninatune::testing {
namespace {

namespace fs = std::filesystem;

std::string IdentifyBase(const fs::path& dir) {
  return "identify --model rig --method equation_error --log " + (dir / "log.csv").string() +
         " --validate " + (dir / "val.csv").string();
}

// `--out a/b/c.yaml --report a/b/c.yaml` wrote the plant, then failed on the report
// directory (exit 2 with a plant on disk). Now refused before the fit; nothing is created.
TEST(OutputSetCliTest, OneIdentifyPathAsPlantAndReportIsRefusedBeforeAnyWrite) {
  const fs::path dir = FreshDirectory("output_set_same");
  CopyHead("configs/examples/rig_2kg_validation.csv", dir / "log.csv", 2000);
  CopyHead("configs/examples/rig_2kg_validation.csv", dir / "val.csv", 1500);
  const std::string target = (dir / "a" / "b" / "c.yaml").string();
  CliResult r = RunNinatune(IdentifyBase(dir) + " --out " + target + " --report " + target);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("lies inside the output file --out"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "a")) << r.output;
  // The report directory above the plant: the plant would have to be a directory.
  r = RunNinatune(IdentifyBase(dir) + " --out " + target + " --report " + target + "/traces");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("lies inside the output file --out"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "a")) << r.output;
}

// fs::exists follows a symbolic link: a dangling one on the way to --report was walked past,
// the plant written and then creating the directory failed. Now refused up front.
TEST(OutputSetCliTest, ADanglingLinkOnTheWayToTheReportIsRefusedBeforeAnyWrite) {
  const fs::path dir = FreshDirectory("output_set_link");
  CopyHead("configs/examples/rig_2kg_validation.csv", dir / "log.csv", 2000);
  CopyHead("configs/examples/rig_2kg_validation.csv", dir / "val.csv", 1500);
  fs::create_symlink(dir / "missing", dir / "link");
  const CliResult r = RunNinatune(IdentifyBase(dir) + " --out " + (dir / "plant.yaml").string() +
                                  " --report " + (dir / "link" / "traces").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("is a symbolic link to a missing target"), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir / "plant.yaml")) << r.output;
  EXPECT_FALSE(fs::exists(dir / "missing")) << r.output;
}

// CLI11 read integers with strtoll(..., 0): `--max-samples 0100` was 64 (octal).
TEST(OutputSetCliTest, LeadingZerosAreDecimal) {
  const fs::path dir = FreshDirectory("integer_octal");
  CopyHead("configs/examples/rig_2kg_validation.csv", dir / "log.csv", 140);
  const CliResult r = RunNinatune("identify --model rig --log " + (dir / "log.csv").string() +
                                  " --out " + (dir / "p.yaml").string() + " --max-samples 0100");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("more than the limit of 100 "), std::string::npos) << r.output;
}

// Every integer flag of every command (found in the help, typed INT or UINT) refuses hex
// (`0x7d0` was 2000), an exponent and a fraction, naming the flag.
TEST(OutputSetCliTest, EveryIntegerFlagTakesDecimalDigitsOnly) {
  const CliResult top = RunNinatune("--help");
  ASSERT_EQ(top.exit_code, 0) << top.output;
  const std::regex option_line(R"((--[a-z][a-z-]*)[ =]+(INT|UINT)\b)");
  int checked = 0;
  std::set<std::string> commands;
  const std::regex command_line(R"(\n  ([a-z][a-z-]+) )");
  for (std::sregex_iterator it(top.output.begin(), top.output.end(), command_line), end;
       it != end; ++it) {
    commands.insert((*it)[1]);
  }
  ASSERT_GE(commands.size(), 5u) << top.output;
  for (const std::string& command : commands) {
    const CliResult help = RunNinatune(command + " --help");
    for (std::sregex_iterator it(help.output.begin(), help.output.end(), option_line), end;
         it != end; ++it) {
      const std::string flag = (*it)[1];
      for (const std::string value : {"0x10", "1e3", "2.0", "12abc"}) {
        const CliResult r = RunNinatune(command + " " + flag + " " + value);
        EXPECT_EQ(r.exit_code, 2) << command << " " << flag << " " << value << "\n" << r.output;
        EXPECT_NE(r.output.find(flag + ": expected a whole number in decimal digits"),
                  std::string::npos)
            << command << " " << flag << " " << value << "\n" << r.output;
      }
      ++checked;
    }
  }
  EXPECT_GE(checked, 8) << "integer flags found in the help";
}

// An error a flag causes names the flag once: "--cutoff-hz: '--cutoff-hz': ..." before.
TEST(OutputSetCliTest, AFlagCausedErrorNamesTheFlagOnce) {
  const fs::path dir = FreshDirectory("flag_named_once");
  CopyHead("configs/examples/rig_2kg_validation.csv", dir / "log.csv", 2000);
  const CliResult r = RunNinatune("identify --model rig --log " + (dir / "log.csv").string() +
                                  " --out " + (dir / "p.yaml").string() + " --cutoff-hz 1e6");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("error: --cutoff-hz: a low-pass cut-off"), std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("'--cutoff-hz'"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "p.yaml"));
}

}  // namespace
}  // namespace ninatune::testing
