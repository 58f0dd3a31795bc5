// `ninatune identify --jackknife K` (identification/jackknife.h) as a user runs it: the same
// plant file at any --threads, the fits on the console and in the plant file, and bad counts,
// keys and combinations refused before anything is fitted or written.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>

#include "tests/app/cli_runner.h"

namespace ninatune::testing {
namespace {

namespace fs = std::filesystem;

TEST(IdentifyJackknifeCliTest, TheSamePlantFileAtAnyThreadCount) {
  const fs::path dir = FreshDirectory("identify_jackknife_threads");
  const std::string base = "identify --model rig --log " + ShortExampleLog(dir).string() + " --jackknife 3";
  const CliResult one = RunNinatune(base + " --threads 1 --out " + (dir / "one.yaml").string());
  ASSERT_EQ(one.exit_code, 0) << one.output;
  const CliResult two = RunNinatune(base + " --threads 2 --out " + (dir / "two.yaml").string());
  ASSERT_EQ(two.exit_code, 0) << two.output;
  const std::string plant = ReadText(dir / "one.yaml");
  EXPECT_EQ(plant, ReadText(dir / "two.yaml"));
  EXPECT_NE(plant.find("jackknife:\n      blocks: 3\n"), std::string::npos) << plant;
  EXPECT_NE(plant.find("intervals_95:"), std::string::npos) << plant;
  EXPECT_NE(one.output.find("jackknife: 3 fits, each without one of 3 blocks of the logs; 3 converged"),
            std::string::npos) << one.output;
  EXPECT_NE(one.output.find("identify: jackknife fit 3 of 3: converged"), std::string::npos) << one.output;
}

TEST(IdentifyJackknifeCliTest, BadCountsAreUsageErrors) {
  const fs::path dir = FreshDirectory("identify_jackknife_bad");
  const fs::path log = ShortExampleLog(dir);
  for (const char* bad : {"1", "51", "-2", "five", "1e3"}) {
    const CliResult r = RunNinatune("identify --model rig --log " + log.string() + " --jackknife " + bad +
                                    " --out " + (dir / "p.yaml").string());
    EXPECT_EQ(r.exit_code, 2) << bad << ": " << r.output;
    EXPECT_NE(r.output.find("--jackknife"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir / "p.yaml"));
  }
}

// The spec's key: a count outside 2-50, not a count, an unknown key or not a map name the
// file, the line and the key.
TEST(IdentifyJackknifeCliTest, BadSpecKeysNameTheFileTheLineAndTheKey) {
  const fs::path dir = FreshDirectory("identify_jackknife_spec");
  const fs::path log = ShortExampleLog(dir);
  const std::string bad[] = {"{blocks: 1}", "{blocks: 51}", "{blocks: 2.5}", "{blocks: many}",
                             "{count: 3}", "5", "{}"};
  for (const std::string& value : bad) {
    std::ofstream(dir / "spec.yaml") << "identification:\n  model: rig\n  jackknife: " << value << "\n";
    const CliResult r = RunNinatune("identify --model rig --log " + log.string() + " --spec " +
                                    (dir / "spec.yaml").string() + " --out " + (dir / "p.yaml").string());
    EXPECT_EQ(r.exit_code, 2) << value << ": " << r.output;
    EXPECT_NE(r.output.find("spec.yaml:3"), std::string::npos) << value << ": " << r.output;
    EXPECT_NE(r.output.find("jackknife"), std::string::npos) << value << ": " << r.output;
    EXPECT_FALSE(fs::exists(dir / "p.yaml"));
  }
}

TEST(IdentifyJackknifeCliTest, TheJackknifeWithTheEquationErrorIsAnInputError) {
  const fs::path dir = FreshDirectory("identify_jackknife_ee");
  const CliResult r = RunNinatune("identify --model rig --log " + ShortExampleLog(dir).string() +
                                  " --method equation_error --jackknife 4 --out " + (dir / "p.yaml").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--jackknife: the jackknife repeats the output error"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "p.yaml"));
}

// Blocks shorter than one shooting segment are refused before the fit, with the count that fits.
TEST(IdentifyJackknifeCliTest, BlocksShorterThanASegmentAreAnInputError) {
  const fs::path dir = FreshDirectory("identify_jackknife_short");
  const CliResult r = RunNinatune("identify --model rig --log " + ShortExampleLog(dir).string() +
                                  " --jackknife 50 --out " + (dir / "p.yaml").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--jackknife: 50 blocks of the 7995 estimation samples are 159 samples each, "
                          "fewer than one shooting segment (201 samples"),
            std::string::npos) << r.output;
  EXPECT_NE(r.output.find("use at most 39 blocks"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("jackknife fit"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "p.yaml"));
}

}  // namespace
}  // namespace ninatune::testing
