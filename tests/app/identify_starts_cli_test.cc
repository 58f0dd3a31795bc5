// `ninatune identify --starts N` (identification/multi_start.h) as a user runs it: the same
// plant file at any --threads, one start the same file as no --starts, and the decision in
// the plant file and on the console.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>

#include "tests/app/cli_runner.h"

namespace ninatune::testing {
namespace {

namespace fs = std::filesystem;

TEST(IdentifyStartsCliTest, TheSamePlantFileAtAnyThreadCount) {
  const fs::path dir = FreshDirectory("identify_starts_threads");
  const std::string base = "identify --model rig --log " + ShortExampleLog(dir).string() + " --starts 3";
  const CliResult one = RunNinatune(base + " --threads 1 --out " + (dir / "one.yaml").string());
  ASSERT_EQ(one.exit_code, 0) << one.output;
  const CliResult two = RunNinatune(base + " --threads 2 --out " + (dir / "two.yaml").string());
  ASSERT_EQ(two.exit_code, 0) << two.output;
  const std::string plant = ReadText(dir / "one.yaml");
  EXPECT_EQ(plant, ReadText(dir / "two.yaml"));
  EXPECT_NE(plant.find("starts:"), std::string::npos) << plant;
  EXPECT_NE(plant.find("records:"), std::string::npos) << plant;
  EXPECT_NE(plant.find("degrees_of_freedom:"), std::string::npos) << plant;
  EXPECT_NE(one.output.find("starts: 3 fitted"), std::string::npos) << one.output;
  EXPECT_NE(one.output.find("(best)"), std::string::npos) << one.output;
}

TEST(IdentifyStartsCliTest, OneStartIsTheFitWithoutTheKey) {
  const fs::path dir = FreshDirectory("identify_starts_one");
  const std::string base = "identify --model rig --log " + ShortExampleLog(dir).string();
  const CliResult plain = RunNinatune(base + " --out " + (dir / "plain.yaml").string());
  ASSERT_EQ(plain.exit_code, 0) << plain.output;
  const CliResult one = RunNinatune(base + " --starts 1 --out " + (dir / "one.yaml").string());
  ASSERT_EQ(one.exit_code, 0) << one.output;
  const std::string plant = ReadText(dir / "plain.yaml");
  EXPECT_EQ(plant, ReadText(dir / "one.yaml"));
  EXPECT_EQ(plant.find("starts:"), std::string::npos) << plant;
  EXPECT_EQ(one.output.find("starts:"), std::string::npos) << one.output;
}

TEST(IdentifyStartsCliTest, BadStartCountsAreUsageErrors) {
  const fs::path dir = FreshDirectory("identify_starts_bad");
  for (const char* flag : {"--starts", "--start-seed", "--threads"}) {
    for (const char* bad : {"-3", "two", "1e20"}) {
      const CliResult r = RunNinatune("identify --model rig --log " +
                                      SourcePath("configs/examples/rig_2kg_estimation.csv") + " " +
                                      flag + " " + bad + " --out " + (dir / "p.yaml").string());
      EXPECT_EQ(r.exit_code, 2) << flag << " " << bad << ": " << r.output;
      EXPECT_NE(r.output.find(flag), std::string::npos) << r.output;
      EXPECT_FALSE(fs::exists(dir / "p.yaml"));
    }
  }
  for (const char* bad : {"0", "1001"}) {
    const CliResult r = RunNinatune("identify --model rig --log " +
                                    SourcePath("configs/examples/rig_2kg_estimation.csv") +
                                    " --starts " + bad + " --out " + (dir / "p.yaml").string());
    EXPECT_EQ(r.exit_code, 2) << bad << ": " << r.output;
    EXPECT_NE(r.output.find("--starts"), std::string::npos) << r.output;
  }
}

// The equation error has one solution: several starts with it are an input error naming the
// flag, and nothing is written.
TEST(IdentifyStartsCliTest, StartsWithTheEquationErrorAreAnInputError) {
  const fs::path dir = FreshDirectory("identify_starts_ee");
  const CliResult r = RunNinatune("identify --model rig --log " + ShortExampleLog(dir).string() +
                                  " --method equation_error --starts 3 --out " +
                                  (dir / "p.yaml").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--starts"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("equation error"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "p.yaml"));
}

// The starts' test is of the least-squares cost: with a robust loss they are an input error
// naming the flag (or the spec's key), and nothing is written.
TEST(IdentifyStartsCliTest, StartsWithARobustLossAreAnInputError) {
  const fs::path dir = FreshDirectory("identify_starts_loss");
  std::ofstream(dir / "huber.yaml") << "identification:\n  loss: {type: huber}\n";
  std::ofstream(dir / "both.yaml") << "identification:\n  loss: {type: cauchy}\n  starts: {count: 3}\n";
  const std::string base = "identify --model rig --log " + ShortExampleLog(dir).string() + " --out " +
                           (dir / "p.yaml").string() + " --spec ";
  CliResult r = RunNinatune(base + (dir / "huber.yaml").string() + " --starts 3");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--starts: several starts are tested on the least-squares cost"),
            std::string::npos) << r.output;
  r = RunNinatune(base + (dir / "both.yaml").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("both.yaml:3: 'identification.starts'"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "p.yaml"));
}

}  // namespace
}  // namespace ninatune::testing
