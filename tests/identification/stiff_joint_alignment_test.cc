// The stiff-joint rule of the channel-delay estimate (identification/alignment.h): whether
// q_load's delay comes from the equation error or from the smallest deflection must not
// depend on the excitation's amplitude.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "identification/alignment.h"
#include "identification/experiment_log.h"
#include "identification/experiment_spec.h"
#include "identification/preprocessing.h"

namespace ninatune::identification {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kEta = 100.0;

// A slow link motion (0.3-1.3 Hz, RMS 0.13 rad) and a deflection that is not driven by it
// (1.5-2.5 Hz, RMS 1.2e-3 rad, 0.9 % of the motion, what the coupling to other axes gives a
// real robot's joint); the torque balances the motor side only, so the link row of the
// equation error is all model error, as on the KUKA axes.
double Link(double t) {
  return 0.15 * std::sin(2.0 * kPi * 0.3 * t) + 0.1 * std::sin(2.0 * kPi * 0.7 * t + 1.0) +
         0.05 * std::sin(2.0 * kPi * 1.3 * t + 2.0);
}
double Deflection(double t, double scale) {
  return scale * 1.2e-3 * (std::sin(2.0 * kPi * 1.5 * t + 0.5) + std::sin(2.0 * kPi * 2.5 * t + 1.5));
}

// 10 s of `sample_time` samples, the link encoder `delay` s late, the deflection `scale` times
// the one above.
ExperimentLog StiffJointLog(double delay, double sample_time, double scale) {
  ExperimentLog log;
  log.source = "stiff.csv";
  log.sample_time = sample_time;
  const int n = static_cast<int>(std::lround(10.0 / sample_time));
  std::vector<double> t(n), q_load(n), q_motor(n), tau(n);
  for (int i = 0; i < n; ++i) {
    const double s = i * log.sample_time;
    t[i] = s;
    q_load[i] = Link(s - delay);
    q_motor[i] = kEta * (Link(s) + Deflection(s, scale));
    // J_motor q_motor_ddot + (k_s / eta) deflection, J_motor 0.03, k_s 3e5 (the deflection's
    // torque at the motor), by the second difference of the motor angle.
    const double h = 1e-4;
    const double ddot = kEta *
                        (Link(s + h) - 2.0 * Link(s) + Link(s - h) + Deflection(s + h, scale) -
                         2.0 * Deflection(s, scale) + Deflection(s - h, scale)) /
                        (h * h);
    tau[i] = 0.03 * ddot + 3e5 / kEta * Deflection(s, scale);
  }
  log.signals = {{"t", t}, {"q_load", q_load}, {"q_motor", q_motor}, {"tau_motor", tau}};
  return log;
}

std::vector<ChannelDelay> DelaysOf(const ExperimentLog& log) {
  KnownConstants constants;
  constants.gear_ratio = kEta;
  constants.coulomb_velocity = 0.01;
  PreprocessingSpec pre;
  pre.cutoff_hz = 20.0;
  return EstimateDelays(ModelKind::kRig, {log}, constants, pre, {}, GravitySign::kNonNegative);
}

// The deflection is 0.9 % of the link motion's RMS (the rule before, 0.5 %, called it
// flexible and took the equation error's q_load delay, which the link row cannot resolve
// here: it ran to the search range's end). Measured on the unshifted log the deflection is
// 0.99 of the link's motion over one 4 ms sample, most of it the 3 ms lag itself; after the
// smallest-deflection shift it is 0.64. The smallest deflection finds the 3 ms delay.
TEST(StiffJointAlignmentTest, ASmallLinkMotionDoesNotMakeAStiffJointFlexible) {
  const std::vector<ChannelDelay> d = DelaysOf(StiffJointLog(0.003, 0.004, 1.0));
  ASSERT_FALSE(d.empty());
  EXPECT_EQ(d[0].channel, "q_load");
  EXPECT_EQ(d[0].method, "smallest deflection");
  EXPECT_NEAR(d[0].estimated, 0.003, 2e-4);
  EXPECT_TRUE(d[0].applied);
}

// A stiffer joint (0.4 of the deflection above) sampled at 2 ms, the link 3 ms (1.5 samples)
// late: on the unshifted log the lag's own delay times q_load_dot is 1.5 of the link's motion
// over one sample, which the rule on the unshifted deflection called flexible (the equation
// error's delay); the residual deflection after the provisional shift, the joint's own, is
// about 0.5 of it. (The ratio scales with 1 / h: the joint above, at 2 ms, measures 1.27.)
TEST(StiffJointAlignmentTest, TwoMillisecondSamplesWithALagOfOneAndAHalfSamplesStayStiff) {
  const std::vector<ChannelDelay> d = DelaysOf(StiffJointLog(0.003, 0.002, 0.4));
  ASSERT_FALSE(d.empty());
  EXPECT_EQ(d[0].method, "smallest deflection");
  EXPECT_NEAR(d[0].estimated, 0.003, 2e-4);
  EXPECT_TRUE(d[0].applied);
}

// 4 ms samples, the link 7 ms (1.75 samples) late: whether the joint counts as stiff must not
// depend on the lag being estimated (after the shift 0.64, as with 3 ms).
TEST(StiffJointAlignmentTest, ALagOfMoreThanOneSampleDoesNotMakeAStiffJointFlexible) {
  const std::vector<ChannelDelay> d = DelaysOf(StiffJointLog(0.007, 0.004, 1.0));
  ASSERT_FALSE(d.empty());
  EXPECT_EQ(d[0].method, "smallest deflection");
  EXPECT_NEAR(d[0].estimated, 0.007, 2e-4);
  EXPECT_TRUE(d[0].applied);
}

// Axis 2 of the KUKA KR300 recordings (../shared/datasets/kuka_kr300/, with its README): on
// recording C the rule before took the equation error's q_load delay of 30.2 ms; every
// recording's link-encoder delay is about 3 ms. Skipped where the dataset is absent.
TEST(StiffJointAlignmentTest, KukaAxis2RecordingCFindsTheThreeMillisecondDelay) {
  const char* env = std::getenv("NINATUNE_SHARED_DIR");
  const std::filesystem::path csv = std::filesystem::path(env != nullptr ? env : "/work/shared") /
                                    "datasets" / "kuka_kr300" / "kuka_C_axes23.csv";
  const std::filesystem::path spec_path =
      std::filesystem::path(NINATUNE_SOURCE_DIR) / "configs" / "identification" / "kuka_axis2.yaml";
  if (!std::filesystem::exists(csv)) GTEST_SKIP() << csv << " absent";
  const ExperimentSpec spec = LoadExperimentSpec(spec_path.string());
  const std::vector<ExperimentLog> logs = {LoadExperimentLog(csv.string(), ModelKind::kRig, spec)};
  const KnownConstants constants = ResolveConstants(ModelKind::kRig, logs, spec, std::nullopt);
  PreprocessingSpec pre;
  pre.cutoff_hz = Preprocess(logs.front(), ModelKind::kRig, pre, constants).cutoff_hz;
  const std::vector<ChannelDelay> d = EstimateDelays(ModelKind::kRig, logs, constants, pre, {}, GravitySign::kNonNegative);
  ASSERT_FALSE(d.empty());
  EXPECT_EQ(d[0].method, "smallest deflection");
  EXPECT_NEAR(d[0].estimated, 0.0031, 3e-4);
}

}  // namespace
}  // namespace ninatune::identification
