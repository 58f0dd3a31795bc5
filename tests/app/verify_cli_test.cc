// `ninatune verify --samples` through the executable: bad input, exit codes, the JSON report
// and its independence of the thread count.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>
#include <string>

#include "src/io/plant_file.h"
#include "tests/app/cli_runner.h"
#include "tests/app/monte_carlo_files.h"
#include "tests/file_text.h"

namespace ninatune::app {
namespace {

using testing::FreshDirectory;
using testing::RunNinatune;
using testing::SourcePath;

using ninatune::testing::ReadAll;

using testing::RigWithCovariance;
using testing::ShortProblem;

const std::string kGains = SourcePath("configs/gains/rig_tuned.yaml");
// Fixed gains for the divergence cases (the earlier shipped rig gains, measured velocities):
// at T_c = 20 ms their loop diverges on every plant, whatever the shipped file now holds.
const std::string kDivergingAt20ms = SourcePath("tests/tuners/rig_gains_measured_velocities.yaml");

TEST(VerifyCliTest, SamplesWithoutCovarianceIsBadInputNamingThePlantFileAndKey) {
  const std::string plant = SourcePath("configs/plants/rig_2kg.yaml");
  const testing::CliResult r =
      RunNinatune("verify --plant " + plant + " --gains " + kGains + " --samples 3");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(plant), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("plant.covariance"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("verify "), std::string::npos) << "nothing ran: " << r.output;
}

TEST(VerifyCliTest, ZeroNegativeOrMissingSampleCountsAreRejected) {
  const auto dir = FreshDirectory("verify_samples_count");
  const std::string plant = RigWithCovariance(dir, 0.05);
  for (const std::string bad : {"0", "-2", "two"}) {
    const testing::CliResult r =
        RunNinatune("verify --plant " + plant + " --gains " + kGains + " --samples " + bad);
    EXPECT_EQ(r.exit_code, 2) << bad << ": " << r.output;
    EXPECT_NE(r.output.find("--samples"), std::string::npos) << r.output;
    // A word is refused by the decimal check every integer flag has, before the count's own.
    EXPECT_NE(r.output.find(bad == "two" ? "--samples: expected a whole number in decimal digits"
                                         : "expected a number of samples >= 1"),
              std::string::npos)
        << r.output;
  }
  const testing::CliResult seed_alone =
      RunNinatune("verify --plant " + plant + " --gains " + kGains + " --seed 3");
  EXPECT_EQ(seed_alone.exit_code, 2) << seed_alone.output;
  EXPECT_NE(seed_alone.output.find("--seed requires --samples"), std::string::npos)
      << seed_alone.output;
}

TEST(VerifyCliTest, MonteCarloJsonIsTheSameAtOneAndTwoThreads) {
  const auto dir = FreshDirectory("verify_mc_threads");
  const std::string plant = RigWithCovariance(dir, 0.05);
  const std::string problem = ShortProblem(dir, plant);
  std::string json[2];
  for (int threads = 1; threads <= 2; ++threads) {
    const std::string out = (dir / ("r" + std::to_string(threads) + ".json")).string();
    const testing::CliResult r =
        RunNinatune("verify --plant " + plant + " --gains " + kGains + " --problem " + problem +
                    " --samples 3 --seed 5 --json " + out + " --threads " + std::to_string(threads));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("samples holding: 3 of 3"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("nominal and 3 sampled plant(s)"), std::string::npos) << r.output;
    json[threads - 1] = ReadAll(out);
  }
  EXPECT_EQ(json[0], json[1]);
  const nlohmann::json j = nlohmann::json::parse(json[0]);
  EXPECT_TRUE(j["holds"].get<bool>());
  EXPECT_TRUE(j["nominal"]["holds"].get<bool>());
  const auto& mc = j["monte_carlo"];
  EXPECT_EQ(mc["samples"].get<int>(), 3);
  EXPECT_EQ(mc["seed"].get<int>(), 5);
  EXPECT_TRUE(mc["sampled_checked"].get<bool>());  // the gains' sample_time
  ASSERT_EQ(mc["verdicts"].size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(mc["verdicts"][i]["index"].get<int>(), i);
    EXPECT_TRUE(mc["verdicts"][i]["holds"].get<bool>());
    EXPECT_EQ(mc["verdicts"][i]["parameters"].size(), 8u);
  }
}

// Gains whose nominal verdict holds but whose sampled plants fail: exit 3, the failing samples
// listed with their reasons, the JSON verdicts saying which.
TEST(VerifyCliTest, FailingSamplesExitWith3AndAreListed) {
  const auto dir = FreshDirectory("verify_mc_fail");
  const std::string plant = RigWithCovariance(dir, 0.05);
  const std::string problem = ShortProblem(dir, plant);
  // At T_c = 20 ms the rig's loop diverges, on the nominal plant and on every sample.
  const std::string out = (dir / "r.json").string();
  const testing::CliResult r =
      RunNinatune("verify --plant " + plant + " --gains " + kDivergingAt20ms + " --problem " + problem +
                  " --samples 2 --sample-time 0.02 --json " + out);
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("failing samples (2): 0, 1"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("sample 1: scenario"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("Monte Carlo: 2 of 2 sample(s) fail"), std::string::npos) << r.output;
  const nlohmann::json j = nlohmann::json::parse(ReadAll(out));
  EXPECT_FALSE(j["holds"].get<bool>());
  EXPECT_EQ(j["monte_carlo"]["failing"], nlohmann::json::parse("[0, 1]"));
  EXPECT_FALSE(j["monte_carlo"]["verdicts"][1]["holds"].get<bool>());
}

}  // namespace
}  // namespace ninatune::app
