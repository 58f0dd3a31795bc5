// A fit whose solution does not simulate its log is a failed fit: noise levels re-estimated
// from such a solution are not finite, and they must never become the weights of a re-solve
// (weights of 0 make every residual vanish: a cost of ~0, a residual RMS of 0 and a plant
// file with noise levels of inf) nor reach a plant file. Once on a real recording (it needs
// the KUKA dataset), once on a synthetic log that reaches the same guard without it.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>

#include "identification/identify.h"
#include "tests/identification/one_way_axis_log.h"
#include "tests/io/io_test_util.h"

namespace ninatune::identification {
namespace {

std::string SharedDir() {
  const char* env = std::getenv("NINATUNE_SHARED_DIR");
  return env != nullptr ? env : "/work/shared";
}

// A failed output-error fit: fit_failed first among the faults, no plant file (nor a
// rejected one), no re-solve from the overflowed levels, which stayed the last finite ones.
void ExpectFailedFitWithoutPlant(const IdentifyResult& r) {
  const OutputErrorResult& oe = r.output_error;
  ASSERT_TRUE(r.output_error_used);
  EXPECT_EQ(oe.status, FitStatus::kFailed) << oe.message;
  ASSERT_FALSE(r.faults.empty());
  EXPECT_EQ(r.faults.front().kind, FaultKind::kFitFailed) << FormatFaults(r.faults);
  EXPECT_NE(r.faults.front().message.find("does not simulate the log"), std::string::npos)
      << r.faults.front().message;
  EXPECT_TRUE(r.plant.identification_yaml.empty());
  EXPECT_FALSE(r.rejected_plant.has_value());
  // No re-solve ran from the overflowed levels: they stayed the last finite ones.
  for (const SolveRecord& s : oe.solves) EXPECT_EQ(s.stage.find("re-solve"), std::string::npos);
  for (double sigma : oe.channel_sigma) EXPECT_TRUE(std::isfinite(sigma)) << sigma;
}

// KUKA KR300 axis 2, recording B, with a stiffness and a joint-damping prior: the full-segment
// solve fails from the short segments' solution (its cost overflows), and the residuals there
// overflow the noise levels. Runs in under a second.
TEST(OutputErrorFailureTest, NoiseLevelsThatOverflowFailTheFitWithoutAPlant) {
  const std::string log = SharedDir() + "/datasets/kuka_kr300/kuka_B_axes23.csv";
  if (!std::filesystem::exists(log)) GTEST_SKIP() << log << " absent";
  const io::testing::ScratchDir dir;
  IdentifyOptions options;
  options.model = ModelKind::kRig;
  options.logs = {log};
  options.spec_path = dir.Write(
      "spec.yaml",
      "identification:\n"
      "  parameters: {k_s: {prior: {mean: 3.4e5, sigma: 2e5}}, k_d: {prior: {mean: 2000, "
      "sigma: 2000}}, J_load: {prior: {mean: 24, sigma: 10}}, J_motor: {prior: {mean: 0.03, "
      "sigma: 0.01}}, tau_c_motor: {prior: {mean: 1.7, sigma: 1}}, q_load_offset: {prior: "
      "{mean: 0, sigma: 0.01}}, tau_load_bias: {prior: {mean: -1900, sigma: 500}}}\n"
      "  min_fit_percent: 0\n"
      "  model: rig\n"
      "  max_iterations: 1000\n"
      "  shooting_substeps: 1\n"
      "  load_bias: estimate\n"
      "  validation_horizon: 0.5\n"
      "  constants: {gear_ratio: 267.42857142857144, coulomb_velocity: 0.005654}\n"
      "  columns:\n"
      "    t: {column: t_s}\n"
      "    q_load: {column: act_pos_se_deg_2, scale: 0.017453292519943295}\n"
      "    q_motor: {column: act_pos_mot_deg_2, scale: 4.667509085333407}\n"
      "    tau_motor: {column: act_torque_abs_nm_2}\n");
  ExpectFailedFitWithoutPlant(Identify(options));
}

// The one-way rigid-axis log (1e-5 rad encoder noise) with q raised by 1e153 rad from 1.5 s
// to 2.5 s (the spec's range admits it): the low-pass filter follows the plateau, so the
// first-guess noise level (raw minus filtered: the plateau's edges) stays finite, 1.7e151;
// the one segment over the whole log simulates the plant from rest, which never gets there,
// so each of the plateau's 1000 residuals is 1e153 and their sum of squares overflows. The
// re-estimated noise level of q is inf: the fit fails there, with no re-solve.
TEST(OutputErrorFailureTest, NoiseLevelsThatOverflowOnASyntheticLogFailTheFitWithoutAPlant) {
  const io::testing::ScratchDir dir;
  std::istringstream in(testing::OneWayRigidAxisLog(1e-5));
  std::string line, text;
  for (int row = -2; std::getline(in, line); ++row) {  // a comment and the header first
    double t = 0.0, q = 0.0, tau = 0.0;
    if (row >= 1500 && row < 2500 && std::sscanf(line.c_str(), "%lf,%lf,%lf", &t, &q, &tau) == 3) {
      line = fmt::format("{:.6f},{:.17g},{:.9f}", t, q + 1e153, tau);
    }
    text += line + "\n";
  }
  IdentifyOptions options;
  options.model = ModelKind::kRigidAxis;
  options.logs = {dir.Write("plateau.csv", text)};
  options.spec_path = dir.Write("spec.yaml",
                                "identification:\n  model: rigid_axis\n  segment_duration: 5\n"
                                "  shooting_substeps: 1\n  min_fit_percent: 0\n"
                                "  ranges: {q: [-1e200, 1e200]}\n"
                                "  parameters: {F_c: {initial: 1.5, fixed: true}}\n");
  const IdentifyResult r = Identify(options);
  ExpectFailedFitWithoutPlant(r);
  EXPECT_NE(r.output_error.message.find("noise levels of q re-estimated from its residuals are "
                                        "not finite"),
            std::string::npos)
      << r.output_error.message;
  ASSERT_EQ(r.output_error.data_noise_sigma.size(), 1u);
  EXPECT_TRUE(std::isfinite(r.output_error.data_noise_sigma[0]));  // the first guess held
}

}  // namespace
}  // namespace ninatune::identification
