// The output error's residual RMS in the data's noise levels (OutputErrorResult::
// residual_rms_sigma), recorded in the plant file and gated by the spec's max_residual_rms:
// a fit that does not explain its log is rejected as a fit below min_fit_percent is.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "identification/identify.h"
#include "identification/synthetic_log.h"
#include "src/io/yaml_reader.h"
#include "tests/identification/one_way_axis_log.h"
#include "tests/io/io_test_util.h"

namespace ninatune::identification {
namespace {

// The output error on the one-way rigid-axis log (1e-5 rad encoder noise) under a rigid-axis
// spec with `spec_lines` (F_c must be fixed or have a prior: it is collinear with the offset).
IdentifyResult IdentifyOneWayAxis(const io::testing::ScratchDir& dir, const std::string& spec_lines) {
  IdentifyOptions options;
  options.model = ModelKind::kRigidAxis;
  options.logs = {dir.Write("oneway.csv", testing::OneWayRigidAxisLog(1e-5))};
  options.spec_path =
      dir.Write("spec.yaml", "identification:\n  model: rigid_axis\n" + spec_lines);
  return Identify(options);
}

// One segment over the whole 3 s log (no join residuals), one output channel (the noise
// levels keep their ratio, so no re-solve: the last solve is weighted by the data's noise
// levels), no prior, no robust loss: every residual of Ceres's cost is an output residual
// in data noise sigmas, so the RMS is sqrt(2 cost / N) of Ceres's own summary.
TEST(ResidualRmsTest, IsTheRootOfTwiceTheCostPerResidualWithoutJoinsOrPriors) {
  const io::testing::ScratchDir dir;
  const IdentifyResult r = IdentifyOneWayAxis(dir, "  segment_duration: 5\n"
                                                   "  parameters: {F_c: {initial: 1.5, fixed: true}}\n");
  ASSERT_TRUE(r.faults.empty()) << FormatFaults(r.faults);
  const OutputErrorResult& oe = r.output_error;
  ASSERT_EQ(oe.num_segments, 1);
  ASSERT_EQ(oe.solves.size(), 2u);  // short segments, full segments: no re-solve
  EXPECT_EQ(oe.measurement_residuals, oe.num_residuals);
  EXPECT_EQ(oe.num_residuals, 3000u);
  const double expected = std::sqrt(2.0 * oe.final_cost / static_cast<double>(oe.num_residuals));
  EXPECT_NEAR(oe.residual_rms_sigma, expected, 1e-9 * expected);
  // Encoder noise alone: the fit explains the log down to its noise.
  EXPECT_GT(oe.residual_rms_sigma, 0.5);
  EXPECT_LT(oe.residual_rms_sigma, 2.0);
  // The plant file records it (four decimals), its unit and the limit.
  const io::YamlNode y = io::YamlNode::Parse(r.plant.identification_yaml, "plant");
  EXPECT_NEAR(y.Get("output_error").Get("residual_rms_sigma").AsDouble(), expected, 1e-4);
  EXPECT_EQ(y.Get("output_error").Get("measurement_residuals").AsDouble(), 3000.0);
  EXPECT_EQ(y.Get("data_noise_sigma").Get("q").AsDouble(), oe.data_noise_sigma[0]);
  EXPECT_EQ(y.Get("max_residual_rms").AsDouble(), 300.0);
}

// The 2 kg example rig's first 2 s (the CLI tests' case) with k_s held at 300 N m/rad (the
// truth is 850) and `spec_lines`; `tau_load` kTorqueDropped removes the torque-sensor column.
enum class TorqueColumn { kKept, kDropped };
IdentifyResult IdentifyWrongStiffness(const io::testing::ScratchDir& dir, const std::string& spec_lines,
                                      TorqueColumn tau_load = TorqueColumn::kKept) {
  std::ifstream in(io::testing::SourcePath("configs/examples/rig_2kg_estimation.csv"));
  std::string csv, line;
  for (int n = 0; n < 2001 && std::getline(in, line); ++n) {
    if (tau_load == TorqueColumn::kDropped && !line.empty() && line[0] != '#') {
      line = line.substr(0, line.rfind(','));  // tau_load is the last column
    }
    csv += line + "\n";
  }
  IdentifyOptions options;
  options.model = ModelKind::kRig;
  options.logs = {dir.Write("log.csv", csv)};
  // With the torque sensor the wrong model needs more than the default 50 iterations a solve
  // (131 in all at 100); without it, 50 end in the rejection the last test looks at.
  const std::string iterations = tau_load == TorqueColumn::kKept ? "  max_iterations: 100\n" : "";
  options.spec_path = dir.Write("spec.yaml", "identification:\n  min_fit_percent: 0\n" + iterations +
                                                 "  parameters: {k_s: {initial: 300, fixed: true}}\n" +
                                                 spec_lines);
  return Identify(options);
}

// sqrt(sum_c n_c (rms_c / sigma_c)^2 / N) from the per-channel raw RMS: the residual RMS in
// the levels `sigma` (n_c = N / the logged channels: every logged channel has every sample).
double RmsIn(const OutputErrorResult& oe, const std::vector<double>& sigma) {
  double sum = 0.0;
  int logged = 0;
  for (std::size_t c = 0; c < oe.channels.size(); ++c) {
    if (!oe.channel_logged[c]) continue;
    sum += std::pow(oe.residual_rms_channel[c] / sigma[c], 2);
    ++logged;
  }
  return std::sqrt(sum / logged);
}

bool HasReSolve(const OutputErrorResult& oe) {
  for (const SolveRecord& s : oe.solves) {
    if (s.stage.rfind("re-solve", 0) == 0) return true;
  }
  return false;
}

// With joins, several channels and a re-solve (its weights are the re-estimated levels, far
// from the data's here: the fit does not explain its log) the RMS counts the output
// residuals only, against the data's noise levels.
TEST(ResidualRmsTest, CountsTheOutputResidualsOnlyAgainstTheDataNoiseLevels) {
  const io::testing::ScratchDir dir;
  const IdentifyResult r = IdentifyWrongStiffness(dir, "  max_residual_rms: 1000\n");
  ASSERT_TRUE(r.faults.empty()) << FormatFaults(r.faults);
  const OutputErrorResult& oe = r.output_error;
  ASSERT_GT(oe.num_segments, 1);
  ASSERT_TRUE(HasReSolve(oe));
  EXPECT_EQ(oe.solves.size(), 3u);
  // Every residual but the joins (four states per segment boundary; no prior here).
  EXPECT_EQ(oe.measurement_residuals,
            oe.num_residuals - 4u * static_cast<std::size_t>(oe.num_segments - 1));
  EXPECT_EQ(oe.measurement_residuals % 3, 0u);  // three channels, every sample
  const double in_data_levels = RmsIn(oe, oe.data_noise_sigma);
  EXPECT_NEAR(oe.residual_rms_sigma, in_data_levels, 1e-9 * in_data_levels);
  EXPECT_GT(oe.residual_rms_sigma, 100.0);
  // The case tells the two yardsticks apart: in the re-estimated levels it is near 1.
  EXPECT_LT(RmsIn(oe, oe.channel_sigma), 0.05 * in_data_levels);
  // Each solve's costs are under its own weights: the first two under the data's levels, the
  // re-solve under the re-estimated ones, whose cost sqrt(2 cost / N) is near 1 (1.41 here)
  // however far the fit is from its log, so it does not compare with the others'.
  for (const SolveRecord& s : oe.solves) {
    EXPECT_TRUE(std::isfinite(s.initial_cost) && s.initial_cost > 0.0) << s.stage;
    EXPECT_TRUE(std::isfinite(s.final_cost) && s.final_cost > 0.0) << s.stage;
    EXPECT_LE(s.final_cost, s.initial_cost) << s.stage;
  }
  EXPECT_EQ(oe.solves[0].initial_cost, oe.initial_cost);
  EXPECT_EQ(oe.solves.back().final_cost, oe.final_cost);
  EXPECT_FALSE(oe.solves[0].reweighted);
  EXPECT_FALSE(oe.solves[1].reweighted);
  EXPECT_TRUE(oe.solves[2].reweighted);
  const double n = static_cast<double>(oe.num_residuals);
  EXPECT_LT(std::sqrt(2.0 * oe.solves[2].final_cost / n), 2.0);
  EXPECT_GT(std::sqrt(2.0 * oe.solves[1].final_cost / n), 50.0);
}

// The measuring evaluation after the last solve is not a trial of the solver: the counts are
// the solver's own (7100 evaluations, none not finite, on this case), not 7119 (measured with
// the measurement counted: one more per segment and per join).
TEST(ResidualRmsTest, TheMeasuringEvaluationIsNotCounted) {
  const io::testing::ScratchDir dir;
  const IdentifyResult r = IdentifyWrongStiffness(dir, "  max_residual_rms: 1000\n");
  ASSERT_TRUE(r.faults.empty()) << FormatFaults(r.faults);
  ASSERT_EQ(r.output_error.num_segments, 10);
  EXPECT_EQ(r.output_error.residual_evaluations, 7100);
  EXPECT_EQ(r.output_error.non_finite_evaluations, 0);
}

// A robust loss's IRLS weights do not enter it either: raw residuals, the data's levels.
TEST(ResidualRmsTest, IgnoresTheRobustLossWeights) {
  const io::testing::ScratchDir dir;
  const IdentifyResult r = IdentifyWrongStiffness(dir, "  max_residual_rms: 1000\n  loss: {type: huber}\n");
  ASSERT_TRUE(r.faults.empty()) << FormatFaults(r.faults);
  const OutputErrorResult& oe = r.output_error;
  ASSERT_EQ(oe.solves.size(), 5u);  // short, full, three IRLS re-solves
  const double in_data_levels = RmsIn(oe, oe.data_noise_sigma);
  EXPECT_NEAR(oe.residual_rms_sigma, in_data_levels, 1e-9 * in_data_levels);
  EXPECT_GT(oe.residual_rms_sigma, 100.0);
}

// The gate compares the value the plant file records (four decimals), as its message prints
// it: a limit between the unrounded and the recorded value decides by the recorded one.
TEST(ResidualRmsTest, TheGateDecidesOnTheRecordedValue) {
  const io::testing::ScratchDir dir;
  const IdentifyResult first = IdentifyWrongStiffness(dir, "  max_residual_rms: 1000\n");
  ASSERT_TRUE(first.faults.empty()) << FormatFaults(first.faults);
  const double exact = first.output_error.residual_rms_sigma;
  const double recorded = first.output_error.RecordedResidualRms();
  ASSERT_NE(exact, recorded);
  const io::YamlNode y = io::YamlNode::Parse(first.plant.identification_yaml, "plant");
  EXPECT_EQ(y.Get("output_error").Get("residual_rms_sigma").AsDouble(), recorded);
  // Above the recorded value when that is below the exact one (passes), else between them
  // (rejected).
  const double limit = recorded < exact ? recorded : 0.5 * (exact + recorded);
  const IdentifyResult r =
      IdentifyWrongStiffness(dir, fmt::format("  max_residual_rms: {:.17g}\n", limit));
  ASSERT_EQ(r.output_error.residual_rms_sigma, exact);
  if (recorded <= limit) {
    EXPECT_TRUE(r.faults.empty()) << FormatFaults(r.faults);
  } else {
    ASSERT_EQ(r.faults.size(), 1u);
    EXPECT_NE(r.faults[0].message.find(fmt::format("residual RMS is {} noise sigmas",
                                                   io::FormatDouble(recorded))),
              std::string::npos)
        << r.faults[0].message;
  }
}

// A log without the torque sensor: its placeholder level is neither in the message nor in
// data_noise_sigma, and the message names the fixed parameters (k_s; tau_sensor_offset and
// tau_load_bias, which an unlogged sensor fixes) among the likely causes.
TEST(ResidualRmsTest, TheRejectionNamesOnlyLoggedChannelsAndTheFixedParameters) {
  const io::testing::ScratchDir dir;
  const IdentifyResult r = IdentifyWrongStiffness(dir, "", TorqueColumn::kDropped);
  ASSERT_EQ(r.faults.size(), 1u) << FormatFaults(r.faults);
  EXPECT_EQ(r.faults[0].kind, FaultKind::kValidationRejected);
  const std::string& m = r.faults[0].message;
  const std::size_t levels = m.find("high-frequency content: ");
  ASSERT_NE(levels, std::string::npos) << m;
  const std::string listed = m.substr(levels, m.find(')', levels) - levels);
  EXPECT_NE(listed.find("q_load "), std::string::npos) << listed;
  EXPECT_NE(listed.find("q_motor "), std::string::npos) << listed;
  EXPECT_EQ(listed.find("tau_load"), std::string::npos) << listed;
  EXPECT_NE(m.find("a fixed parameter held at a value the log contradicts (fixed: k_s, "
                   "tau_sensor_offset, tau_load_bias)"),
            std::string::npos)
      << m;
  ASSERT_TRUE(r.rejected_plant.has_value());
  ASSERT_EQ(r.rejected_plant->rejected.size(), r.faults.size());  // marked with its faults
  EXPECT_EQ(r.rejected_plant->rejected.front().rfind("validation_rejected: ", 0), 0u);
  const io::YamlNode y = io::YamlNode::Parse(r.rejected_plant->identification_yaml, "plant");
  EXPECT_TRUE(y.Get("data_noise_sigma").Find("q_motor").has_value());
  EXPECT_FALSE(y.Get("data_noise_sigma").Find("tau_load").has_value());
}

}  // namespace
}  // namespace ninatune::identification
