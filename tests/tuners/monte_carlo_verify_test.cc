// The Monte Carlo verification over plants drawn from the covariance (tuners/verification.h,
// `verify --samples`). The tests run the Section 7.2 ramp-and-swing on the 2 kg rig, shortened
// to 11 s (t_M1 = 10 s stays in the waving phase), on a handful of samples.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "src/core/input_error.h"
#include "src/io/gains_file.h"
#include "src/io/plant_file.h"
#include "tests/rig_covariance.h"
#include "tests/tuners/tuner_test_util.h"
#include "tuners/batch_evaluator.h"
#include "tuners/plant_sampling.h"
#include "tuners/result_json.h"
#include "tuners/tuning_problem.h"
#include "tuners/verification.h"

namespace ninatune::tuners {
namespace {

using testing::Source;

const std::string kRigPath = Source("configs/plants/rig_2kg.yaml");

using ninatune::testing::RigWithCovariance;

// The rig's default verification set shortened to 11 s (t_M1 = 10 s: the waving phase).
VerificationSet ShortRigSet() {
  VerificationSet set = DefaultVerificationSet(kRigPath);
  set.scenarios.front().scenario.duration = 11.0;
  return set;
}

// The earlier shipped rig gains (tests/tuners/rig_gains_measured_velocities.yaml) with
// motor_1's adaptation gain A raised so that K / K_min of the nominal plant is
// `ratio` (K_min is proportional to A), and no sample_time (no sampled check: faster).
io::GainsFile GainsWithMotorRatio(double ratio, BatchEvaluator& evaluator) {
  io::GainsFile g = io::LoadGainsFile(Source("tests/tuners/rig_gains_measured_velocities.yaml"));
  g.controller.sample_time.reset();
  const VerificationReport r = VerifyGains(ShortRigSet(), g.controller, {}, evaluator);
  const Theorem2Check& motor = r.subsystems[1].theorem2;
  g.controller.motor[0].gains.A *= motor.k / motor.k_min / ratio;
  return g;
}

MonteCarloReport RunMonteCarlo(const io::PlantFile& file, const io::GainsFile& gains, int samples,
                               BatchEvaluator& evaluator, int samples_per_batch = 0,
                               std::optional<double> sample_time = {}) {
  MonteCarloOptions options;
  options.samples = samples;
  options.seed = 1;
  options.sample_time = sample_time;
  options.samples_per_batch = samples_per_batch;
  const PlantSampler sampler(file, kRigPath, options.seed);
  return VerifyMonteCarlo(ShortRigSet(), sampler, gains.controller, options, evaluator);
}

// Zero covariance: every sample is the nominal plant, so every verdict is the nominal one;
// a covariance wide enough turns some samples into Theorem-2 failures (K_min from each
// sample's own W_s, F_s), and the verdict with them.
TEST(MonteCarloVerifyTest, VerdictFlipsWhenTheCovarianceIsWideEnough) {
  const auto evaluator = MakeOpenMpEvaluator(2);
  const io::GainsFile gains = GainsWithMotorRatio(1.15, *evaluator);
  const VerificationReport nominal =
      VerifyGains(ShortRigSet(), gains.controller, {}, *evaluator);
  ASSERT_TRUE(nominal.holds) << (nominal.reasons.empty() ? "" : nominal.reasons.front());
  const double nominal_ratio = nominal.subsystems[1].theorem2.k / nominal.subsystems[1].theorem2.k_min;
  EXPECT_NEAR(nominal_ratio, 1.15, 0.01);

  const MonteCarloReport narrow = RunMonteCarlo(RigWithCovariance(0.0), gains, 4, *evaluator);
  EXPECT_TRUE(narrow.holds);
  EXPECT_EQ(narrow.holding, 4);
  EXPECT_TRUE(narrow.failing.empty());
  for (const SampleVerdict& v : narrow.verdicts) {
    EXPECT_TRUE(v.holds);
    EXPECT_EQ(v.k_over_k_min[1], nominal_ratio) << v.index;  // the same runs, bit for bit
  }
  EXPECT_EQ(narrow.worst_relative_margin, nominal_ratio - 1.0);

  const MonteCarloReport wide = RunMonteCarlo(RigWithCovariance(0.1), gains, 8, *evaluator);
  EXPECT_FALSE(wide.holds);
  ASSERT_FALSE(wide.failing.empty());
  EXPECT_LT(wide.failing.size(), 8u) << "the construction should leave some samples holding";
  EXPECT_EQ(wide.holding + static_cast<int>(wide.failing.size()), 8);
  EXPECT_LT(wide.worst_relative_margin, 0.1);
  EXPECT_EQ(wide.worst_subsystem, "motor_1");
  for (const int i : wide.failing) {
    const SampleVerdict& v = wide.verdicts[i];
    EXPECT_EQ(v.index, i);
    EXPECT_FALSE(v.holds);
    EXPECT_LT(v.k_over_k_min[1], 1.1) << i;
    ASSERT_FALSE(v.reasons.empty());
    EXPECT_NE(v.reasons.front().find("motor_1: Theorem 2 fails"), std::string::npos) << v.reasons.front();
  }
  EXPECT_NE(std::find(wide.failing.begin(), wide.failing.end(), wide.worst_sample), wide.failing.end());
  // Percentiles bracket the verdicts.
  const KRatioSpread& motor = wide.k_over_k_min[1];
  EXPECT_EQ(motor.count, 8);
  EXPECT_LT(motor.min, 1.1);
  EXPECT_GE(motor.max, 1.1);
  EXPECT_LE(motor.min, motor.median);
  EXPECT_LE(motor.median, motor.max);
}

// A run that does not finish fails its sample: at T_c = 20 ms the loop of the earlier rig
// gains diverges.
TEST(MonteCarloVerifyTest, ASampleWhoseRunDivergesFails) {
  const auto evaluator = MakeOpenMpEvaluator(2);
  io::GainsFile gains = io::LoadGainsFile(Source("tests/tuners/rig_gains_measured_velocities.yaml"));
  const MonteCarloReport r = RunMonteCarlo(RigWithCovariance(0.02), gains, 2, *evaluator, 0, 0.02);
  EXPECT_TRUE(r.sampled_checked);
  EXPECT_FALSE(r.holds);
  ASSERT_EQ(r.failing.size(), 2u);
  for (const SampleVerdict& v : r.verdicts) {
    EXPECT_TRUE(v.bounds_known);  // the continuous runs finished
    ASSERT_FALSE(v.reasons.empty());
    EXPECT_NE(v.reasons.front().find("(sampled T_c = 0.02 s): diverged"), std::string::npos)
        << v.reasons.front();
  }
}

// Same bytes at 1 and 2 threads and for any batch size; all pairs of a batch in one call per
// mode (here: one batch, continuous and sampled = 2 calls); verdicts of a prefix of samples
// are those of the longer run.
TEST(MonteCarloVerifyTest, JsonIsTheSameAtOneAndTwoThreadsAndAnyBatchSize) {
  const io::GainsFile gains = io::LoadGainsFile(Source("configs/gains/rig_tuned.yaml"));
  const io::PlantFile file = RigWithCovariance(0.05);
  const auto one = MakeOpenMpEvaluator(1);
  const auto two = MakeOpenMpEvaluator(2);
  const VerificationReport nominal = VerifyGains(ShortRigSet(), gains.controller, {}, *one);
  const MonteCarloReport a = RunMonteCarlo(file, gains, 3, *one);
  const MonteCarloReport b = RunMonteCarlo(file, gains, 3, *two);
  const MonteCarloReport c = RunMonteCarlo(file, gains, 3, *two, 2);
  EXPECT_TRUE(a.sampled_checked);
  EXPECT_EQ(a.batches, 2);
  EXPECT_EQ(c.batches, 4);
  const std::string json = MonteCarloJson(nominal, a);
  EXPECT_EQ(json, MonteCarloJson(nominal, b));
  EXPECT_EQ(json, MonteCarloJson(nominal, c));
  EXPECT_NE(json.find("\"verdicts\":[{\"index\":0,"), std::string::npos);

  const MonteCarloReport prefix = RunMonteCarlo(file, gains, 2, *two);
  ASSERT_EQ(prefix.verdicts.size(), 2u);
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(prefix.verdicts[i].parameters, a.verdicts[i].parameters);
    EXPECT_EQ(prefix.verdicts[i].k_over_k_min, a.verdicts[i].k_over_k_min);
    EXPECT_EQ(prefix.verdicts[i].xi_over_bound_sampled, a.verdicts[i].xi_over_bound_sampled);
  }
}

TEST(MonteCarloVerifyTest, ZeroSamplesIsAnInputError) {
  const auto evaluator = MakeOpenMpEvaluator(1);
  const io::GainsFile gains = io::LoadGainsFile(Source("configs/gains/rig_tuned.yaml"));
  EXPECT_THROW(RunMonteCarlo(RigWithCovariance(0.05), gains, 0, *evaluator), core::InputError);
}

}  // namespace
}  // namespace ninatune::tuners
