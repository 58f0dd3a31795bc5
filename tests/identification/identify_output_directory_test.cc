// `identify --out a/b/plant.yaml` where a/b does not exist: the location is checked before
// the identification (the nearest existing directory must be writable), the directories are
// created only when a file is written. A failed identification created them up front and
// left them behind, empty.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "identification/synthetic_log.h"
#include "tests/app/cli_runner.h"
#include "tests/identification/truth_rig.h"

namespace ninatune::identification {
namespace {

namespace fs = std::filesystem;
using testing::FreshDirectory;
using testing::RunNinatune;

std::string WriteLog(const fs::path& path, double amplitude) {
  ExcitationSpec e;
  e.duration = 3.0;
  e.ramp_time = 0.5;
  e.substeps = 4;
  e.amplitude = amplitude;
  if (amplitude == 0.0) e.set_point = 0.0;
  std::ofstream(path) << SynthesizeRigLog(TruthRig(), e, 7);
  return path.string();
}

TEST(IdentifyOutputDirectoryTest, AFailedIdentificationLeavesNoDirectoriesBehind) {
  const fs::path dir = FreshDirectory("identify_out_dirs");
  const std::string still = WriteLog(dir / "still.csv", 0.0);
  const fs::path out = dir / "a" / "b" / "plant.yaml";
  const testing::CliResult r = RunNinatune("identify --model rig --log " + still + " --out " +
                                           out.string() + " --report " + (dir / "r" / "s").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("no_excitation"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "a")) << "the failed identification left " << (dir / "a");
  EXPECT_FALSE(fs::exists(dir / "r")) << "the failed identification left " << (dir / "r");

  // A location that cannot be created is still refused before the work, naming --out.
  std::ofstream(dir / "file") << "x\n";
  const std::string under_file = (dir / "file" / "b" / "plant.yaml").string();
  const testing::CliResult bad =
      RunNinatune("identify --model rig --log " + still + " --out " + under_file);
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find(under_file + ": '--out': cannot create the directory: '" +
                            (dir / "file").string() + "' is a file, not a directory"),
            std::string::npos) << bad.output;
  EXPECT_EQ(bad.output.find("no_excitation"), std::string::npos) << "identified before checking --out";
  fs::remove_all(dir);
}

TEST(IdentifyOutputDirectoryTest, TheDirectoriesAreCreatedWhenThePlantIsWritten) {
  const fs::path dir = FreshDirectory("identify_out_dirs_ok");
  const std::string log = WriteLog(dir / "log.csv", 0.5);
  const fs::path out = dir / "a" / "b" / "plant.yaml";
  const testing::CliResult r = RunNinatune("identify --model rig --method equation_error --log " +
                                           log + " --out " + out.string() + " --report " +
                                           (dir / "r" / "s").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::is_regular_file(out)) << r.output;
  EXPECT_TRUE(fs::is_regular_file(dir / "r" / "s" / "log_validation.csv")) << r.output;
  fs::remove_all(dir);
}

// A --report trace path (or <out>.rejected.yaml) that is a directory used to fail only after
// the fit and the plant were written: the plant was removed again, but the directories made
// for --out stayed behind, empty. Now the path is refused before the fit, naming the option.
TEST(IdentifyOutputDirectoryTest, AnOutputPathTakenByADirectoryIsRefusedBeforeTheFit) {
  const fs::path dir = FreshDirectory("identify_out_taken");
  const std::string log = WriteLog(dir / "log.csv", 0.5);
  fs::create_directories(dir / "r" / "log_validation.csv");
  const fs::path out = dir / "a" / "b" / "plant.yaml";
  const testing::CliResult r =
      RunNinatune("identify --model rig --method equation_error --log " + log + " --out " +
                  out.string() + " --report " + (dir / "r").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find((dir / "r" / "log_validation.csv").string() +
                          ": '--report': expected a regular file to write, found a directory"),
            std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("parameter "), std::string::npos) << "identified before the check";
  EXPECT_FALSE(fs::exists(dir / "a")) << "the failed run left " << (dir / "a");

  fs::create_directories(dir / "plant.rejected.yaml");
  const testing::CliResult rejected = RunNinatune(
      "identify --model rig --method equation_error --log " + log + " --out " +
      (dir / "plant.yaml").string());
  EXPECT_EQ(rejected.exit_code, 2) << rejected.output;
  EXPECT_NE(rejected.output.find("plant.rejected.yaml: '--out': expected a regular file to "
                                 "write, found a directory"),
            std::string::npos) << rejected.output;
  EXPECT_FALSE(fs::exists(dir / "plant.yaml"));
  fs::remove_all(dir);
}

std::string ReadBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::vector<std::string> EntriesOf(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// The report traces and the plant are replaced together or not at all. A later run whose
// plant cannot be written after the fit (its name, 253 bytes, is legal, but its temporary
// `.<name>.tmp.XXXXXX` is longer than a file name may be) replaced the earlier run's trace
// and then removed it; now the earlier trace and plant stay byte for byte (the second run's
// log differs, so would its trace), and no temporary is left in either directory.
TEST(IdentifyOutputDirectoryTest, AFailedLaterWriteLeavesTheEarlierTraceAndPlantAsTheyWere) {
  const fs::path dir = FreshDirectory("identify_out_all_or_none");
  const std::string log = WriteLog(dir / "log.csv", 0.5);
  const fs::path out = dir / "d" / "plant.yaml";
  const fs::path trace = dir / "r" / "log_validation.csv";
  const std::string command =
      "identify --model rig --method equation_error --log " + log + " --report " +
      (dir / "r").string() + " --out ";
  const testing::CliResult first = RunNinatune(command + out.string());
  ASSERT_EQ(first.exit_code, 0) << first.output;
  const std::string trace_bytes = ReadBytes(trace), plant_bytes = ReadBytes(out);
  ASSERT_FALSE(trace_bytes.empty());
  ASSERT_FALSE(plant_bytes.empty());

  // Another recording under the same name: a trace replaced early would differ.
  WriteLog(dir / "log.csv", 0.4);
  const fs::path unwritable = dir / "d" / (std::string(248, 'p') + ".yaml");
  const testing::CliResult second = RunNinatune(command + unwritable.string());
  EXPECT_NE(second.exit_code, 0) << second.output;
  EXPECT_NE(second.output.find("cannot write the file"), std::string::npos) << second.output;
  EXPECT_EQ(ReadBytes(trace), trace_bytes) << "the earlier trace was replaced or removed";
  EXPECT_EQ(ReadBytes(out), plant_bytes);
  EXPECT_EQ(EntriesOf(dir / "r"), std::vector<std::string>{"log_validation.csv"});
  EXPECT_EQ(EntriesOf(dir / "d"), std::vector<std::string>{"plant.yaml"});
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ninatune::identification
