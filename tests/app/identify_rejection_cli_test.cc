// A plant that fails its free-run validation fit (identification.min_fit_percent), or whose
// output-error fit is far above its noise (identification.max_residual_rms), is not a
// result: `identify` exits 1 without --out and writes the plant beside it, named as
// rejected; `run` stops at identify, before tune.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>

#include "tests/app/cli_runner.h"

namespace ninatune::testing {
namespace {

namespace fs = std::filesystem;

TEST(IdentifyRejectionCliTest, BelowMinFitExitsOneAndWritesOnlyTheRejectedPlant) {
  const fs::path dir = FreshDirectory("identify_rejected");
  CopyHead("configs/examples/rig_2kg_validation.csv", dir / "log.csv", 2000);
  const std::string base = "identify --model rig --method equation_error --log " +
                           (dir / "log.csv").string() + " --out " + (dir / "plant.yaml").string();
  CliResult r = RunNinatune(base + " --min-fit-percent 99.999");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("validation_rejected: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("identification.min_fit_percent"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "plant.yaml"));
  EXPECT_TRUE(fs::exists(dir / "plant.rejected.yaml"));
  EXPECT_NE(r.output.find("plant.rejected.yaml (for inspection; not a result)"), std::string::npos)
      << r.output;
  // No command takes the rejected plant for a result (tune tuned gains on it, exit 0).
  const std::string rejected = (dir / "plant.rejected.yaml").string();
  for (const std::string& command :
       {"tune --problem " + SourcePath("configs/pipeline/rig_tune.yaml") + " --plant " + rejected +
            " --out " + (dir / "gains.yaml").string() + " --quiet",
        "simulate --plant " + rejected + " --gains " + SourcePath("configs/gains/rig_table5.yaml") +
            " --scenario " + SourcePath("configs/scenarios/section7_ramp_swing.yaml") + " --out " +
            (dir / "sim").string(),
        "verify --plant " + rejected + " --gains " + SourcePath("configs/gains/rig_table5.yaml")}) {
    const CliResult refused = RunNinatune(command);
    EXPECT_EQ(refused.exit_code, 2) << command << refused.output;
    EXPECT_NE(refused.output.find("plant.rejected.yaml:5: 'plant.rejected': this plant was "
                                  "rejected by identify (1 fault(s))"),
              std::string::npos)
        << refused.output;
  }
  EXPECT_FALSE(fs::exists(dir / "gains.yaml"));
  EXPECT_FALSE(fs::exists(dir / "sim"));
  // The same log at the default threshold is a result.
  fs::remove(dir / "plant.rejected.yaml");
  r = RunNinatune(base);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir / "plant.yaml"));
  EXPECT_FALSE(fs::exists(dir / "plant.rejected.yaml"));
}

// The windows are whole samples: a validation_horizon under two sample periods (1e-300 s,
// 0.0005 s on a 1 ms log) was run as 2-sample windows and a correct plant rejected (exit 1,
// "over 1e-300 s windows"); now exit 2 naming the key and the log's period. A horizon longer
// than the log (1e300 s) is the one window over the whole log.
TEST(IdentifyRejectionCliTest, AValidationHorizonUnderTwoSamplesIsBadInput) {
  const fs::path dir = FreshDirectory("identify_horizon");
  CopyHead("configs/examples/rig_2kg_validation.csv", dir / "log.csv", 2000);
  for (const std::string horizon : {"1e-300", "0.0005", "1e300"}) {
    const fs::path spec = dir / "spec.yaml";
    std::ofstream(spec) << "identification:\n  validation_horizon: " << horizon << "\n";
    fs::remove(dir / "plant.yaml");
    const CliResult r = RunNinatune("identify --model rig --method equation_error --log " +
                                    (dir / "log.csv").string() + " --spec " + spec.string() +
                                    " --out " + (dir / "plant.yaml").string());
    if (horizon == "1e300") {
      EXPECT_EQ(r.exit_code, 0) << r.output;
      continue;
    }
    EXPECT_EQ(r.exit_code, 2) << horizon << r.output;
    EXPECT_NE(r.output.find("spec.yaml:2: 'identification.validation_horizon'"), std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find("0.002 s"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir / "plant.yaml"));
  }
}

// The 2 kg example rig's first 2 s with k_s held at 300 N m/rad (the truth is 850): the fit
// cannot explain the log (residual RMS 622 of the data's noise sigmas); min_fit_percent 0
// keeps the free-run gate out of the way, so the residual gate alone decides. The wrong model
// needs more than the default 50 iterations a solve (131 in all at a limit of 100).
void WriteWrongStiffnessCase(const fs::path& dir, const std::string& extra_spec_line) {
  CopyHead("configs/examples/rig_2kg_estimation.csv", dir / "log.csv", 2001);
  std::ofstream(dir / "spec.yaml") << "identification:\n  min_fit_percent: 0\n  max_iterations: 100\n"
                                   << "  parameters: {k_s: {initial: 300, fixed: true}}\n"
                                   << extra_spec_line;
}

TEST(IdentifyRejectionCliTest, AResidualRmsAboveTheLimitExitsOneAndWritesOnlyTheRejectedPlant) {
  const fs::path dir = FreshDirectory("identify_residual_rejected");
  WriteWrongStiffnessCase(dir, "");
  const std::string base = "identify --model rig --log " + (dir / "log.csv").string() +
                           " --spec " + (dir / "spec.yaml").string() + " --out " +
                           (dir / "plant.yaml").string();
  CliResult r = RunNinatune(base);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("validation_rejected: the output-error fit's residual RMS is 621.5"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("above max_residual_rms 300 (identification.max_residual_rms in the "
                          "spec, or --max-residual-rms)"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("Likely causes: a local minimum"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "plant.yaml"));
  ASSERT_TRUE(fs::exists(dir / "plant.rejected.yaml"));
  std::ifstream rejected(dir / "plant.rejected.yaml");
  const std::string text((std::istreambuf_iterator<char>(rejected)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("residual_rms_sigma: 621.5"), std::string::npos) << text;
  // The same fit with the key raised above its RMS is a result.
  fs::remove(dir / "plant.rejected.yaml");
  WriteWrongStiffnessCase(dir, "  max_residual_rms: 1000\n");
  r = RunNinatune(base);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("residual RMS 621.5"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(dir / "plant.yaml"));
  EXPECT_FALSE(fs::exists(dir / "plant.rejected.yaml"));
}

// --max-residual-rms overrides the spec's key, with the key's range: exit 2 naming the flag.
TEST(IdentifyRejectionCliTest, MaxResidualRmsOnTheCommandLineOverridesTheSpec) {
  const fs::path dir = FreshDirectory("identify_residual_flag");
  WriteWrongStiffnessCase(dir, "");
  const std::string base = "identify --model rig --log " + (dir / "log.csv").string() +
                           " --spec " + (dir / "spec.yaml").string() + " --out " +
                           (dir / "plant.yaml").string();
  CliResult r = RunNinatune(base + " --max-residual-rms 1000");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("max_residual_rms 1000)"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(dir / "plant.yaml"));
  fs::remove(dir / "plant.yaml");
  for (const std::string bad : {"nan", "0.5", "-3", "1e300", "twenty"}) {
    r = RunNinatune(base + " --max-residual-rms " + bad);
    EXPECT_EQ(r.exit_code, 2) << bad << r.output;
    EXPECT_NE(r.output.find("--max-residual-rms"), std::string::npos) << bad << r.output;
    EXPECT_FALSE(fs::exists(dir / "plant.yaml"));
    EXPECT_FALSE(fs::exists(dir / "plant.rejected.yaml"));
  }
}

// Not a number of noise sigmas of at least 1: exit 2 at the key, before any fit, no file.
TEST(IdentifyRejectionCliTest, ABadMaxResidualRmsIsBadInputAtItsKey) {
  const fs::path dir = FreshDirectory("identify_residual_key");
  CopyHead("configs/examples/rig_2kg_estimation.csv", dir / "log.csv", 2001);
  for (const std::string bad : {".nan", "0", "-3", "0.99", "1e300", "twenty"}) {
    std::ofstream(dir / "spec.yaml") << "identification:\n  max_residual_rms: " << bad << "\n";
    const CliResult r = RunNinatune("identify --model rig --log " + (dir / "log.csv").string() +
                                    " --spec " + (dir / "spec.yaml").string() + " --out " +
                                    (dir / "plant.yaml").string());
    EXPECT_EQ(r.exit_code, 2) << bad << r.output;
    EXPECT_NE(r.output.find("spec.yaml:2: 'identification.max_residual_rms'"), std::string::npos)
        << r.output;
    EXPECT_FALSE(fs::exists(dir / "plant.yaml"));
    EXPECT_FALSE(fs::exists(dir / "plant.rejected.yaml"));
  }
}

// `run` on dir/pipeline.yaml (identify `method_line` on dir/<log> with dir/spec.yaml, then a
// quick tune): identify fails with exit 1 and the run stops there, with only the rejected
// plant on disk. Returns the run's output.
std::string ExpectRunStopsBeforeTune(const fs::path& dir, const std::string& log,
                                     const std::string& method_line) {
  std::ofstream(dir / "pipeline.yaml")
      << "pipeline:\n  identify:\n    model: rig\n" << method_line
      << "    logs: [" << log << "]\n    spec: spec.yaml\n"
      << "  tune:\n    problem: " << SourcePath("configs/pipeline/rig_tune_quick.yaml") << "\n"
      << "    max_evals: 2\n  verify: {}\n";
  const fs::path out = dir / "out";
  const CliResult r = RunNinatune("run " + (dir / "pipeline.yaml").string() + " --out " +
                                  out.string() + " --quiet");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("stage 'identify' failed (exit 1)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("  tune: not run"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out / "identify" / "plant.yaml"));
  EXPECT_TRUE(fs::exists(out / "identify" / "plant.rejected.yaml"));
  EXPECT_NE(ReadText(out / "identify" / "plant.rejected.yaml")
                .find("\n  rejected:\n    - 'validation_rejected: "),
            std::string::npos);  // marked, so that no later command reads it
  EXPECT_FALSE(fs::exists(out / "tune"));
  return r.output;
}

TEST(IdentifyRejectionCliTest, RunStopsBeforeTuneOnAResidualRmsAboveTheLimit) {
  const fs::path dir = FreshDirectory("run_residual_rejected");
  WriteWrongStiffnessCase(dir, "");
  const std::string output = ExpectRunStopsBeforeTune(dir, "log.csv", "");
  EXPECT_NE(output.find("identification.max_residual_rms"), std::string::npos) << output;
}

TEST(IdentifyRejectionCliTest, RunStopsBeforeTune) {
  const fs::path dir = FreshDirectory("run_rejected");
  CopyHead("configs/examples/rig_2kg_estimation.csv", dir / "estimation.csv", 2000);
  std::ofstream(dir / "spec.yaml") << "identification:\n  min_fit_percent: 99.999\n";
  const std::string output =
      ExpectRunStopsBeforeTune(dir, "estimation.csv", "    method: equation_error\n");
  EXPECT_NE(output.find("identification.min_fit_percent"), std::string::npos) << output;
}

}  // namespace
}  // namespace ninatune::testing
