// Whether the output error has a bias of its own on logs of the model it fits: none beyond
// a small fraction of its own standard error. The encoders' quantisation error is a property
// of the trajectory, not of the seed: synth-log's excitation is deterministic and its
// controller acts on the quantised, noise-free motor encoder, so logs of one excitation and
// different seeds share one quantisation error and one error of the estimates from it, and a
// coverage study over seeds must vary the trajectory (reports/identification_uncertainty/
// coverage.py draws each log's set point from its seed).
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "identification/identify.h"
#include "identification/synthetic_log.h"
#include "tests/identification/truth_rig.h"
#include "tests/io/io_test_util.h"

namespace ninatune::identification {
namespace {

constexpr int kKs = 3;            // ParameterNames order: J_load, b_load, g_load, k_s, ...
constexpr int kLoadOffset = 9;    // q_load_offset
constexpr double kTruthKs = 850.0;

// The coverage study's log (reports/identification_uncertainty/coverage.py): 6 s of the
// estimation multisine after a 1 s ramp, 4 generator substeps, real sensors (16/12-bit
// encoders, torque sigma 0.05 N m) and the torque sensor's 0.15 N m offset.
ExcitationSpec CoverageExcitation(double set_point) {
  ExcitationSpec e = RealSensorExcitation();
  e.duration = 6.0;
  e.ramp_time = 1.0;
  e.set_point = set_point;
  e.torque_sensor_offset = 0.15;
  return e;
}

IdentifyResult Fit(const io::testing::ScratchDir& dir, const ExcitationSpec& e,
                   std::uint64_t seed) {
  IdentifyOptions options;
  options.logs = {dir.Write("bias.csv", SynthesizeRigLog(TruthRig(), e, seed))};
  return Identify(options);
}

// Noise-free, unquantised encoders and torque sensor: what is left of the estimates' error is
// the fit's own (the RK4 step at the log period against the generator's 4 substeps, the
// torque hold, the joins, the preprocessing). With the real sensors the single-log sigma of
// k_s is 8.8e-5 of 850 and of q_load_offset 1e-6 rad; the bias once attributed to the fit
// itself was +1.7e-4 of 850 and -2e-6 rad. The fit's own error (auto: 1 sub-step): -5.2e-6
// of 850 and 9.6e-8 rad, the RK4 step's (with 4 sub-steps both vanish to the printed digits).
// A torque hold that mixes a tenth of the next sample into each step gives -1.1e-4 and
// 1.6e-6 rad, the size of that bias.
TEST(FitBiasTest, AModelExactLogIsRecoveredFarInsideTheSensorsError) {
  const io::testing::ScratchDir dir;
  ExcitationSpec e = CoverageExcitation(0.6);
  e.load_encoder_counts = 0;
  e.motor_encoder_counts = 0;
  e.torque_sensor_std = 0.0;
  const IdentifyResult r = Fit(dir, e, 1);
  ASSERT_TRUE(r.output_error_used);
  EXPECT_EQ(r.output_error.status, FitStatus::kConverged) << r.output_error.message;
  std::printf("[ exact ] k_s %.9g, q_load_offset %.3g\n", r.parameters[kKs].value,
              r.parameters[kLoadOffset].value);
  EXPECT_NEAR(r.parameters[kKs].value / kTruthKs - 1.0, 0.0, 2e-5);
  EXPECT_NEAR(r.parameters[kLoadOffset].value, 0.0, 3e-7);
}

struct KsErrors {
  double mean = 0.0;          // of (k_s - truth), N m/rad
  double spread = 0.0;        // their standard deviation
  double standard_error = 0.0;  // of the mean
  double rms_sigma = 0.0;     // of the fits' own sigma
};

KsErrors KsErrorsOver(const io::testing::ScratchDir& dir, const std::vector<double>& set_points,
                      const std::vector<std::uint64_t>& seeds) {
  std::vector<double> errors;
  double sigma2 = 0.0;
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    const IdentifyResult r = Fit(dir, CoverageExcitation(set_points[i]), seeds[i]);
    EXPECT_EQ(r.output_error.status, FitStatus::kConverged) << r.output_error.message;
    errors.push_back(r.parameters[kKs].value - kTruthKs);
    sigma2 += r.parameters[kKs].sigma * r.parameters[kKs].sigma;
  }
  const double n = static_cast<double>(errors.size());
  KsErrors out;
  for (const double x : errors) out.mean += x / n;
  double var = 0.0;
  for (const double x : errors) var += (x - out.mean) * (x - out.mean) / (n - 1.0);
  out.spread = std::sqrt(var);
  out.standard_error = std::sqrt(var / n);
  out.rms_sigma = std::sqrt(sigma2 / n);
  return out;
}

// The claim: the quantisation error's effect on k_s changes with the trajectory, not with the
// seed. Eight trajectories (set points 0.59-0.61 rad, 0.0027 apart: 28 load-encoder counts, far
// beyond the ~1e-5 rad at which recordings decorrelate; one seed each) against six seeds of one
// trajectory (set point 0.6: only the torque sensor's noise differs, the quantisation error is
// the same in every log). Measured: spread (SD) of the k_s error over trajectories 0.056 N m/rad
// (0.0066 % of 850), over the seeds of one trajectory 0.0059 N m/rad (0.0007 %; 12 seeds of
// the coverage study's log at 0.6 give 0.0022 %, reports/identification_uncertainty/bias.py),
// a ratio of 9.6; the fits' sigma 0.075 N m/rad.
// - spread across > 4 x spread within: were the error a bias of the fit independent of the
//   trajectory, both spreads would be the torque noise's, and the ratio of two SDs of one
//   distribution from 8 and 6 samples exceeds 4 with probability 0.4 % (F(7, 5) > 16); the
//   measured 9.6 leaves a factor 2.4. Broken on purpose it fails: all eight set points 0.6
//   gives 0.0130 against 4 x 0.0059; unquantised encoders with a constant 0.03 N m/rad added
//   to every error (a pure bias of 0.4 sigma) gives 0.0009 against 4 x 0.0004.
// - spread within < 0.35 x the fits' sigma (measured 0.08): the seeds of one trajectory scatter
//   by a small part of the sigma, so a mean over them is one draw of that trajectory's error,
//   not a bias of the fit.
// - |mean across| < 0.5 x the fits' sigma (measured 0.21): over trajectories the error
//   averages to well under the 1.9 sigma once put on the fit. (It is not zero: over 60
//   three-log replicates of the coverage study k_s +0.0019 % +- 0.0004 %.)
TEST(FitBiasTest, TheQuantisationErrorBelongsToTheTrajectoryNotToTheSeed) {
  const io::testing::ScratchDir dir;
  std::vector<double> varied, fixed;
  std::vector<std::uint64_t> varied_seeds, fixed_seeds;
  for (int i = 0; i < 8; ++i) {
    varied.push_back(0.59 + 0.0027 * i);
    varied_seeds.push_back(200 + static_cast<std::uint64_t>(i));
  }
  for (int i = 0; i < 6; ++i) {
    fixed.push_back(0.6);
    fixed_seeds.push_back(300 + static_cast<std::uint64_t>(i));
  }
  const KsErrors across = KsErrorsOver(dir, varied, varied_seeds);
  const KsErrors within = KsErrorsOver(dir, fixed, fixed_seeds);
  std::printf("[ k_s ] trajectories: mean %.4f +- %.4f, spread %.4f, RMS sigma %.4f; one "
              "trajectory: mean %.4f, spread %.4f, RMS sigma %.4f\n",
              across.mean, across.standard_error, across.spread, across.rms_sigma, within.mean,
              within.spread, within.rms_sigma);
  EXPECT_GT(across.spread, 4.0 * within.spread);
  EXPECT_LT(within.spread, 0.35 * within.rms_sigma);
  EXPECT_LT(std::abs(across.mean), 0.5 * across.rms_sigma);
}

}  // namespace
}  // namespace ninatune::identification
