// A fit whose solution does not simulate its log is a failed fit, and so is one whose solve
// Ceres ends without a usable solution: neither may go on to a re-solve weighted by noise
// levels re-estimated from there (levels of inf give weights of 0, which make every residual
// vanish: a cost of ~0, a residual RMS of 0 and a plant file with noise levels of inf; finite
// but huge levels let a re-solve "converge" at a cost near 0), nor reach a plant file. On real
// recordings (they need the KUKA dataset) and on a synthetic log that reaches the noise-level
// guard without it.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "identification/identify.h"
#include "src/io/text_file.h"
#include "tests/identification/one_way_axis_log.h"
#include "tests/io/io_test_util.h"

namespace ninatune::identification {
namespace {

std::string SharedDir() {
  const char* env = std::getenv("NINATUNE_SHARED_DIR");
  return env != nullptr ? env : "/work/shared";
}

// A failed output-error fit: `kind` first among the faults, its message with `reason`, no
// plant file (nor a rejected one), no re-solve, and noise levels that stayed finite.
void ExpectFailedFitWithoutPlant(const IdentifyResult& r, FaultKind kind,
                                 const std::string& reason) {
  const OutputErrorResult& oe = r.output_error;
  ASSERT_TRUE(r.output_error_used);
  EXPECT_EQ(oe.status, FitStatus::kFailed) << oe.message;
  ASSERT_FALSE(r.faults.empty());
  EXPECT_EQ(r.faults.front().kind, kind) << FormatFaults(r.faults);
  EXPECT_NE(r.faults.front().message.find(reason), std::string::npos) << r.faults.front().message;
  EXPECT_TRUE(r.plant.identification_yaml.empty());
  EXPECT_FALSE(r.rejected_plant.has_value());
  // No re-solve ran from the overflowed levels: they stayed the last finite ones.
  for (const SolveRecord& s : oe.solves) EXPECT_EQ(s.stage.find("re-solve"), std::string::npos);
  for (double sigma : oe.channel_sigma) EXPECT_TRUE(std::isfinite(sigma)) << sigma;
}

// KUKA KR300 axis 2, recording B, with a stiffness and a joint-damping prior: the full-segment
// solve cannot evaluate the short segments' solution (a segment's cost overflows, counted as a
// non-finite evaluation), and the fit stops there. Before, the solve ran on from a cost of inf,
// and the residuals of where it ended overflowed the re-estimated noise levels (which then
// gave weights of 0 and, before that guard, a plant file). Runs in under a second.
TEST(OutputErrorFailureTest, AFullSegmentStartThatCannotBeEvaluatedFailsTheFitWithoutAPlant) {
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
  const IdentifyResult r = Identify(options);
  ExpectFailedFitWithoutPlant(r, FaultKind::kNonFiniteModel,
                              "solve 'full segments' ended without a usable solution");
  EXPECT_GT(r.output_error.non_finite_evaluations, 0);
  ASSERT_FALSE(r.output_error.solves.empty());
  EXPECT_EQ(r.output_error.solves.back().stage, "full segments");
}

// `path` with every row's `columns` (by header name) shifted by `shift`, written with 17
// significant digits as reports/kuka/run_gravity_zero.sh's awk does (printf "%.17g"); comment
// lines as they are.
std::string ShiftedColumns(const std::string& path, const std::vector<std::string>& columns,
                           double shift) {
  std::istringstream in(io::ReadTextFile(path));
  std::string line, out;
  std::vector<bool> shifted;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') {
      out += line + "\n";
      continue;
    }
    std::vector<std::string> fields;
    std::stringstream row(line);
    for (std::string f; std::getline(row, f, ',');) fields.push_back(f);
    if (shifted.empty()) {  // the header
      for (const std::string& f : fields) {
        shifted.push_back(std::find(columns.begin(), columns.end(), f) != columns.end());
      }
    } else {
      for (std::size_t i = 0; i < fields.size() && i < shifted.size(); ++i) {
        if (!shifted[i]) continue;
        char buffer[64];
        std::snprintf(buffer, sizeof buffer, "%.17g",
                      std::strtod(fields[i].c_str(), nullptr) + shift);
        fields[i] = buffer;
      }
    }
    for (std::size_t i = 0; i < fields.size(); ++i) out += (i > 0 ? "," : "") + fields[i];
    out += "\n";
  }
  return out;
}

// KUKA KR300 axis 3, recording A, its angles shifted by -79 degrees (run_gravity_zero.sh): the
// short segments converge, and the full-segment solve ends without a usable solution (Ceres:
// its Jacobian cannot be evaluated, at a cost near 1e203). The continuation went on to a
// re-solve weighted by that point's residual RMS (9.7e48 noise levels), which "converged" at a
// cost of 1.8e-14, and identify printed "output error: converged". A failed solve now ends the
// fit: status failed, no later stage, the fault naming the solve (non_finite_model: the
// Jacobian's derivatives there are not finite, which ceres::isfinite of a Jet does not see and
// the residual now counts). Runs in about a second.
TEST(OutputErrorFailureTest, ASolveWithoutAUsableSolutionEndsTheFitAsFailed) {
  const std::string log = SharedDir() + "/datasets/kuka_kr300/kuka_A_axes23.csv";
  if (!std::filesystem::exists(log)) GTEST_SKIP() << log << " absent";
  const io::testing::ScratchDir dir;
  IdentifyOptions options;
  options.model = ModelKind::kRig;
  options.logs = {dir.Write("kuka_A_axes23.csv",
                            ShiftedColumns(log, {"act_pos_se_deg_3", "act_pos_mot_deg_3"}, -79.0))};
  options.spec_path =
      io::testing::SourcePath("configs/identification/kuka_axis3_scale_priors_signed_gravity.yaml");
  const IdentifyResult r = Identify(options);
  const OutputErrorResult& oe = r.output_error;
  ASSERT_TRUE(r.output_error_used);
  // The premise: a solve that Ceres ended without a usable solution.
  const auto failed = std::find_if(oe.solves.begin(), oe.solves.end(), [](const SolveRecord& s) {
    return s.termination == FitStatus::kFailed;
  });
  ASSERT_NE(failed, oe.solves.end()) << "no solve failed: the log no longer tests this";
  EXPECT_EQ(failed->stage, "full segments");
  EXPECT_EQ(failed + 1, oe.solves.end()) << (failed + 1)->stage << " ran after the failed solve";
  EXPECT_EQ(oe.status, FitStatus::kFailed);
  ExpectFailedFitWithoutPlant(r, FaultKind::kNonFiniteModel,
                              "solve 'full segments' ended without a usable solution");
  EXPECT_GT(oe.non_finite_evaluations, 0);
  for (const SolveRecord& s : oe.solves) EXPECT_FALSE(s.reweighted) << s.stage;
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
  ExpectFailedFitWithoutPlant(r, FaultKind::kFitFailed, "does not simulate the log");
  EXPECT_NE(r.output_error.message.find("noise levels of q re-estimated from its residuals are "
                                        "not finite"),
            std::string::npos)
      << r.output_error.message;
  ASSERT_EQ(r.output_error.data_noise_sigma.size(), 1u);
  EXPECT_TRUE(std::isfinite(r.output_error.data_noise_sigma[0]));  // the first guess held
}

}  // namespace
}  // namespace ninatune::identification
