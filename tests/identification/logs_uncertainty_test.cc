// The output error's intervals over several logs (`uncertainty: hac_and_logs`, the default;
// identification/output_error.h "Scatter between recordings"): end to end through Identify on
// synthetic logs whose cogging torque has a phase of its own in every log.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "identification/identify.h"
#include "identification/student_t.h"
#include "identification/synthetic_log.h"
#include "src/io/plant_file.h"
#include "tests/identification/truth_rig.h"
#include "tests/io/io_test_util.h"

namespace ninatune::identification {
namespace {

// 3 s at 1 kHz of the truth rig under the estimation multisine with the real sensors and a
// 1 mN m cogging torque (48 periods per motor revolution, its phase drawn from the seed).
std::string CoggingLog(std::uint64_t seed) {
  ExcitationSpec e = RealSensorExcitation();
  e.torque_sensor_offset = 0.15;
  e.cogging_amplitude = 1e-3;
  e.cogging_periods = 48;
  return SynthesizeRigLog(TruthRig(), e, seed);
}

// The HAC 95 % interval of a parameter (as the fit makes it: exp(z +- 1.96 sigma_z) for the
// positive ones, p +- 1.96 sigma for the offsets).
std::pair<double, double> HacInterval(const ParameterEstimate& e) {
  if (e.name == "tau_sensor_offset" || e.name == "q_load_offset") {
    return {e.value - 1.96 * e.hac_sigma, e.value + 1.96 * e.hac_sigma};
  }
  const double sz = e.hac_sigma / e.value;
  return {e.value * std::exp(-1.96 * sz), e.value * std::exp(1.96 * sz)};
}

// Three logs: the fit records hac_and_logs with C = 3 and t_{0.975, 2}; every interval is the
// wider of the HAC one and t sigma_logs (so at least as wide as the HAC one, and wider for
// some parameter: the cogging's scatter between the logs), and sigma is its half-width / 1.96.
TEST(LogsUncertaintyTest, ThreeLogsWidenTheHacIntervalsByTheScatterBetweenThem) {
  const io::testing::ScratchDir dir;
  IdentifyOptions options;
  for (const std::uint64_t seed : {1000, 1001, 1002}) {
    options.logs.push_back(dir.Write("cogging_" + std::to_string(seed) + ".csv", CoggingLog(seed)));
  }
  const IdentifyResult r = Identify(options);
  ASSERT_TRUE(r.faults.empty()) << FormatFaults(r.faults);
  ASSERT_TRUE(r.output_error_used);
  const OutputErrorResult& oe = r.output_error;
  EXPECT_EQ(oe.uncertainty, UncertaintyMethod::kHacAndLogs);
  EXPECT_EQ(oe.logs, 3);
  EXPECT_NEAR(oe.logs_t_quantile, 4.303, 5e-4);
  int widened = 0;
  for (const ParameterEstimate& e : oe.parameters) {
    if (e.fixed) continue;
    ASSERT_TRUE(e.identifiable) << e.name;
    ASSERT_TRUE(std::isfinite(e.hac_sigma) && std::isfinite(e.logs_sigma)) << e.name;
    // Each parameter's t at its Bell-McCaffrey degrees of freedom: at most C - 1, and for
    // three logs of one length and excitation close to it.
    std::printf("[ logs ] %s: degrees of freedom %.4f, t %.4f\n", e.name.c_str(), e.logs_dof,
                e.logs_t_quantile);
    EXPECT_LE(e.logs_dof, 2.0) << e.name;
    EXPECT_GT(e.logs_dof, 1.9) << e.name;
    EXPECT_NEAR(e.logs_t_quantile, StudentTQuantileFractional(0.975, e.logs_dof), 1e-9) << e.name;
    const double expected = std::max(e.hac_sigma, e.logs_t_quantile * e.logs_sigma / 1.96);
    EXPECT_NEAR(e.sigma / expected, 1.0, 1e-9) << e.name;
    const auto [lo, hi] = HacInterval(e);
    EXPECT_LE(e.lower95, lo * (1.0 + 1e-12) + 1e-15) << e.name;
    EXPECT_GE(e.upper95, hi * (1.0 - 1e-12) - 1e-15) << e.name;
    widened += e.sigma > 1.01 * e.hac_sigma ? 1 : 0;
  }
  EXPECT_GE(widened, 1);
  const std::string& yaml = r.plant.identification_yaml;
  EXPECT_NE(yaml.find("uncertainty: {method: hac_and_logs, kernel: bartlett, "), std::string::npos)
      << yaml;
  EXPECT_NE(yaml.find("logs: 3, logs_t_quantile: 4.3027, "), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("sigma_logs_over_hac: {J_load: "), std::string::npos) << yaml;
  // Three logs of one length and excitation: about a third of the information each.
  ASSERT_EQ(oe.logs_information_share.size(), 3u);
  double share_sum = 0.0;
  for (const double w : oe.logs_information_share) {
    EXPECT_NEAR(w, 1.0 / 3.0, 0.05);
    share_sum += w;
  }
  EXPECT_NEAR(share_sum, 1.0, 1e-12);
  EXPECT_NE(yaml.find("logs_information_share: [0.3"), std::string::npos) << yaml;
  // The plant's 1-sigma is the widened one.
  EXPECT_DOUBLE_EQ(r.plant.uncertainty.at("J_load"), oe.parameters[0].sigma);
}

// Two copies of one log: no scatter between them, so the cluster term adds nothing (each
// log's total score is its output residuals' and its joins': they are equal and sum to zero
// without priors). With the output residuals' totals alone, the joins' pull, the same in
// both copies, looked like scatter (sigma_logs up to 2.1 sigma_hac, J_motor).
TEST(LogsUncertaintyTest, TwoCopiesOfOneLogShowNoScatter) {
  const io::testing::ScratchDir dir;
  IdentifyOptions options;
  const std::string path = dir.Write("copy.csv", CoggingLog(1004));
  options.logs = {path, path};
  const IdentifyResult r = Identify(options);
  ASSERT_TRUE(r.faults.empty()) << FormatFaults(r.faults);
  EXPECT_EQ(r.output_error.logs, 2);
  for (const ParameterEstimate& e : r.output_error.parameters) {
    if (e.fixed) continue;
    EXPECT_LT(e.logs_sigma, 1e-3 * e.hac_sigma) << e.name;
    EXPECT_DOUBLE_EQ(e.sigma, e.hac_sigma) << e.name;
  }
}

// The same with a tight prior on k_s: the logs' totals then sum to minus the prior's
// gradient, not to zero, and the cluster meat centres each total on its information's
// share of the sum, so the prior's pull is no scatter either; the prior's own variance
// enters at the normal quantile, not at t_{0.975, 1} = 12.7. (Uncentred, k_s's sigma was
// 1.08 N m/rad against a HAC 0.037; centred but with the prior's part at t, 0.134.)
TEST(LogsUncertaintyTest, TwoCopiesOfOneLogWithAPriorShowNoScatter) {
  const io::testing::ScratchDir dir;
  IdentifyOptions options;
  const std::string path = dir.Write("copy.csv", CoggingLog(1004));
  options.logs = {path, path};
  options.spec_path = dir.Write(
      "spec.yaml", "identification: {parameters: {k_s: {prior: {mean: 850.6, sigma: 0.05}}}}\n");
  const IdentifyResult r = Identify(options);
  ASSERT_TRUE(r.faults.empty()) << FormatFaults(r.faults);
  EXPECT_EQ(r.output_error.logs, 2);
  const double t = r.output_error.logs_t_quantile;
  for (const ParameterEstimate& e : r.output_error.parameters) {
    if (e.fixed) continue;
    // sigma_logs holds the priors' part alone (at 1.96 / t): inside the HAC half-width.
    EXPECT_LT(t * e.logs_sigma, 1.96 * e.hac_sigma) << e.name;
    EXPECT_DOUBLE_EQ(e.sigma, e.hac_sigma) << e.name;
    if (e.name == "k_s") {
      // The prior's part is there: t sigma_logs = 1.96 sqrt(B P B), measured 0.564 of
      // 1.96 sigma_hac for k_s; without the 1.96^2 / t^2 term it is about zero (copies).
      std::printf("[ logs ] k_s: t sigma_logs / (1.96 sigma_hac) = %.4f\n",
                  t * e.logs_sigma / (1.96 * e.hac_sigma));
      EXPECT_GT(t * e.logs_sigma, 0.5 * 1.96 * e.hac_sigma) << e.name;
    }
  }
}

// One log: the default (hac_and_logs) is the HAC fit, byte for byte: the same plant file as
// `uncertainty: hac`, which records method hac and no logs term.
TEST(LogsUncertaintyTest, OneLogIsTheHacFitByteForByte) {
  const io::testing::ScratchDir dir;
  IdentifyOptions options;
  options.logs = {dir.Write("one.csv", CoggingLog(1003))};
  // One spec path for both (the plant file records it).
  options.spec_path = dir.Write("spec.yaml", "identification: {}\n");
  const IdentifyResult a = Identify(options);
  dir.Write("spec.yaml", "identification:\n  uncertainty: hac\n");
  const IdentifyResult b = Identify(options);
  ASSERT_EQ(b.spec.uncertainty, UncertaintyMethod::kHac);
  ASSERT_TRUE(a.faults.empty()) << FormatFaults(a.faults);
  ASSERT_TRUE(b.faults.empty()) << FormatFaults(b.faults);
  EXPECT_EQ(a.output_error.uncertainty, UncertaintyMethod::kHac);
  EXPECT_EQ(a.output_error.logs, 0);
  const std::string text = io::FormatPlantFile(a.plant);
  EXPECT_EQ(text, io::FormatPlantFile(b.plant));
  EXPECT_NE(text.find("uncertainty: {method: hac, kernel: bartlett, "), std::string::npos) << text;
  EXPECT_EQ(text.find("logs_t_quantile"), std::string::npos) << text;
}

}  // namespace
}  // namespace ninatune::identification
