// Plants drawn from the identified covariance (tuners/plant_sampling.h): determinism, the
// prefix property, the moments, semidefinite covariances, bad input, and the tuning problem's
// `covariance_samples` drawing through the same sampler.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "src/core/input_error.h"
#include "src/io/gains_file.h"
#include "src/io/plant_file.h"
#include "tests/rig_covariance.h"
#include "tests/tuners/tuner_test_util.h"
#include "tuners/plant_sampling.h"
#include "tuners/tuning_problem.h"

namespace ninatune::tuners {
namespace {

using testing::Source;

const std::string kRigPath = Source("configs/plants/rig_2kg.yaml");

using ninatune::testing::RigWithCovariance;

std::vector<double> NominalParameters(const io::PlantFile& file) {
  const auto& rig = std::get<models::FlexibleJointRig<double>>(file.model);
  std::vector<double> values(rig.parameters().Size());
  rig.parameters().ToArray(values.data());
  return values;
}

TEST(PlantSamplingTest, SameSeedSameBitsAndTenSamplesAreAPrefixOfAHundred) {
  const io::PlantFile file = RigWithCovariance(0.05);
  const PlantSampler a(file, kRigPath, 7);
  const PlantSampler b(file, kRigPath, 7);
  const PlantSampler other_seed(file, kRigPath, 8);
  std::vector<std::vector<double>> hundred;
  for (int i = 0; i < 100; ++i) hundred.push_back(b.Parameters(i));
  for (int i = 0; i < 10; ++i) {
    EXPECT_EQ(a.Parameters(i), hundred[i]) << "sample " << i;  // bit for bit
    EXPECT_NE(other_seed.Parameters(i), hundred[i]) << "sample " << i;
  }
  // Samples differ from each other and from the nominal.
  EXPECT_NE(hundred[0], hundred[1]);
  EXPECT_NE(hundred[0], NominalParameters(file));
  // SamplePlants is the same draws as plants, and its prefix property holds too.
  const std::vector<models::FlexiblePlant> ten = SamplePlants(file, 10, 7, kRigPath);
  const std::vector<models::FlexiblePlant> twenty = SamplePlants(file, 20, 7, kRigPath);
  ASSERT_EQ(ten.size(), 10u);
  for (int i = 0; i < 10; ++i) {
    const auto& p10 = std::get<models::FlexibleJointRig<double>>(ten[i]).parameters();
    const auto& p20 = std::get<models::FlexibleJointRig<double>>(twenty[i]).parameters();
    std::vector<double> v10(p10.Size()), v20(p20.Size());
    p10.ToArray(v10.data());
    p20.ToArray(v20.data());
    EXPECT_EQ(v10, hundred[i]);
    EXPECT_EQ(v20, hundred[i]);
  }
}

TEST(PlantSamplingTest, StreamSeedsOfNeighbouringIndicesAndSeedsDiffer) {
  EXPECT_NE(SampleStreamSeed(1, 0), SampleStreamSeed(1, 1));
  EXPECT_NE(SampleStreamSeed(1, 0), SampleStreamSeed(2, 0));
  EXPECT_NE(SampleStreamSeed(1, 1), SampleStreamSeed(2, 0));
  EXPECT_EQ(SampleStreamSeed(5, 3), SampleStreamSeed(5, 3));
}

TEST(PlantSamplingTest, ZeroCovarianceGivesTheNominalPlantBitForBit) {
  io::PlantFile rig = RigWithCovariance(0.0);
  const PlantSampler rig_sampler(rig, kRigPath, 3);
  for (int i = 0; i < 20; ++i) EXPECT_EQ(rig_sampler.Parameters(i), NominalParameters(rig)) << i;

  const std::string arm_path = Source("configs/plants/two_link_table1.yaml");
  io::PlantFile arm = io::LoadPlantFile(arm_path);
  const auto& model = std::get<models::TwoLinkFlexibleArm<double>>(arm.model);
  std::vector<double> nominal(model.parameters().Size());
  model.parameters().ToArray(nominal.data());
  arm.covariance.assign(nominal.size(), std::vector<double>(nominal.size(), 0.0));
  const PlantSampler arm_sampler(arm, arm_path, 3);
  for (int i = 0; i < 20; ++i) {
    const models::FlexiblePlant plant = arm_sampler.Plant(i);
    const auto& sample = std::get<models::TwoLinkFlexibleArm<double>>(plant);
    std::vector<double> values(sample.parameters().Size());
    sample.parameters().ToArray(values.data());
    EXPECT_EQ(values, nominal) << i;
    EXPECT_EQ(sample.link_inertia(), model.link_inertia());
  }
}

// Mean and covariance of the draws match the file's, including a correlated pair (the
// Cholesky factor's off-diagonal term). Spreads are small, so truncation to physical values
// never bites.
TEST(PlantSamplingTest, SampleMeanAndCovarianceMatchTheFile) {
  io::PlantFile file = RigWithCovariance(0.0);
  const std::vector<double> nominal = NominalParameters(file);
  const double s_j = 0.02, s_g = 0.3, rho = 0.8;  // J_load (index 0), g_load (index 2)
  file.covariance[0][0] = s_j * s_j;
  file.covariance[2][2] = s_g * s_g;
  file.covariance[0][2] = file.covariance[2][0] = rho * s_j * s_g;
  const PlantSampler sampler(file, kRigPath, 11);
  const int n = 4000;
  double mean_j = 0, mean_g = 0, var_j = 0, var_g = 0, cov = 0;
  std::vector<std::vector<double>> draws;
  for (int i = 0; i < n; ++i) draws.push_back(sampler.Parameters(i));
  for (const auto& d : draws) {
    mean_j += d[0] / n;
    mean_g += d[2] / n;
    EXPECT_EQ(d[3], nominal[3]);  // k_s has no spread
  }
  for (const auto& d : draws) {
    var_j += (d[0] - mean_j) * (d[0] - mean_j) / (n - 1);
    var_g += (d[2] - mean_g) * (d[2] - mean_g) / (n - 1);
    cov += (d[0] - mean_j) * (d[2] - mean_g) / (n - 1);
  }
  // Standard errors: mean s / sqrt(n) = 1.6 % of s; variance about sqrt(2 / n) = 2.2 %.
  EXPECT_NEAR(mean_j, nominal[0], 5.0 * s_j / std::sqrt(n));
  EXPECT_NEAR(mean_g, nominal[2], 5.0 * s_g / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(var_j), s_j, 0.06 * s_j);
  EXPECT_NEAR(std::sqrt(var_g), s_g, 0.06 * s_g);
  EXPECT_NEAR(cov / std::sqrt(var_j * var_g), rho, 0.03);
}

// A rank-1 covariance (J_load and g_load moving together, as when only their ratio is
// identifiable): every draw lies on the line, no jitter leaks into the null direction.
TEST(PlantSamplingTest, SemidefiniteCovarianceDrawsAlongItsRangeOnly) {
  io::PlantFile file = RigWithCovariance(0.0);
  const std::vector<double> nominal = NominalParameters(file);
  const double s_j = 0.01, s_g = 0.14;
  file.covariance[0][0] = s_j * s_j;
  file.covariance[2][2] = s_g * s_g;
  file.covariance[0][2] = file.covariance[2][0] = s_j * s_g;
  const PlantSampler sampler(file, kRigPath, 2);
  for (int i = 0; i < 50; ++i) {
    const std::vector<double> d = sampler.Parameters(i);
    EXPECT_NEAR((d[0] - nominal[0]) / s_j, (d[2] - nominal[2]) / s_g, 1e-9) << i;
    EXPECT_NE(d[0], nominal[0]) << i;
  }
}

TEST(PlantSamplingTest, MissingOrUnphysicalCovarianceIsAnInputErrorNamingThePlantFile) {
  const io::PlantFile none = io::LoadPlantFile(kRigPath);
  try {
    PlantSampler sampler(none, kRigPath, 1);
    ADD_FAILURE() << "a plant file without covariance was accepted";
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.file(), kRigPath);
    EXPECT_EQ(e.key(), "plant.covariance");
  }
  // b_load = -b_motor on every draw (perfect anti-correlation around 0): never physical.
  io::PlantFile opposite = RigWithCovariance(0.0);
  opposite.covariance[1][1] = opposite.covariance[6][6] = 1e-4;
  opposite.covariance[1][6] = opposite.covariance[6][1] = -1e-4;
  const PlantSampler sampler(opposite, kRigPath, 1);
  try {
    sampler.Plant(0);
    ADD_FAILURE() << "an unphysical sample was returned";
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.key(), "plant.covariance");
    EXPECT_NE(std::string(e.what()).find("too wide"), std::string::npos) << e.what();
  }
}

// g_load (index 2) with a sigma as large as its value: below 0 only where the file says the
// gravity has either sign (its identification.gravity_sign is `any`, or its nominal g_load is
// negative); otherwise truncated at 0, as the default fit's g_load >= 0 is.
TEST(PlantSamplingTest, ANegativeGravityIsDrawnOnlyWhereTheFileAllowsIt) {
  io::PlantFile file = RigWithCovariance(0.0);
  const double g = NominalParameters(file)[2];
  file.covariance[2][2] = g * g;  // sigma = g: about 16 % of the Gaussian is below 0
  auto negative_draws = [&](const io::PlantFile& f) {
    const PlantSampler sampler(f, kRigPath, 3);
    int negative = 0;
    for (int i = 0; i < 200; ++i) negative += sampler.Parameters(i)[2] < 0.0;
    return negative;
  };
  EXPECT_EQ(negative_draws(file), 0);
  io::PlantFile any = file;
  any.identification_yaml = "gravity_sign: any\n";
  const int from_any = negative_draws(any);
  EXPECT_GT(from_any, 10);   // 200 x 0.16 = 32 expected
  EXPECT_LT(from_any, 60);
  io::PlantFile other = file;
  other.identification_yaml = "gravity_sign: non_negative\n";
  EXPECT_EQ(negative_draws(other), 0);
  // A nominal g_load below 0 is a rig with that sign.
  io::PlantFile inverted = file;
  auto& rig = std::get<models::FlexibleJointRig<double>>(inverted.model);
  models::RigParameters<double> p = rig.parameters();
  p.g_load = -g;
  rig = models::FlexibleJointRig<double>(p, rig.constants());
  EXPECT_GT(negative_draws(inverted), 100);
}

// The tuning problem's `covariance_samples` are the shared sampler's samples 0 .. N-1.
TEST(PlantSamplingTest, TuningProblemCovarianceSamplesAreTheSamplersSamples) {
  const auto dir = testing::TempDir("covariance_samples");
  const std::string plant = (dir / "plant.yaml").string();
  io::WritePlantFile(plant, RigWithCovariance(0.05));
  const std::string text =
      "tuning:\n"
      "  plant: " + plant + "\n"
      "  start_gains: " + Source("configs/gains/rig_tuned.yaml") + "\n"
      "  mode: continuous\n"
      "  free:\n"
      "    - {gain: K, subsystems: [load_1], bounds: [0.1, 100]}\n"
      "  scenarios:\n"
      "    - {file: " + Source("configs/scenarios/section7_ramp_swing.yaml") + ", duration: 1.0}\n"
      "    - {file: " + Source("configs/scenarios/section7_ramp_swing.yaml") +
      ", name: heavy, duration: 1.0, load_scale: 1.6}\n"
      "  covariance_samples: {count: 3, seed: 9}\n"
      "  objective:\n"
      "    terms: {itae: {weight: 1, scale: 0.01}}\n";
  const TuningProblem p = ParseTuningProblem(text, (dir / "problem.yaml").string());
  ASSERT_EQ(p.set.scenarios.size(), 8u);
  const PlantSampler sampler(io::LoadPlantFile(plant), plant, 9);
  for (std::size_t s = 0; s < p.set.scenarios.size(); ++s) {
    const int k = p.set.scenarios[s].covariance_sample;
    EXPECT_EQ(k, s < 2 ? 0 : 1 + static_cast<int>(s - 2) / 2) << s;
    if (k == 0) continue;
    const auto& rig = std::get<models::FlexibleJointRig<double>>(p.set.scenarios[s].plant);
    std::vector<double> values(rig.parameters().Size());
    rig.parameters().ToArray(values.data());
    EXPECT_EQ(values, sampler.Parameters(k - 1)) << p.set.scenarios[s].name;
  }
  // Without a covariance in the plant file: the problem's key and the plant file are named.
  std::string bare = text;
  bare.replace(bare.find(plant), plant.size(), kRigPath);
  try {
    ParseTuningProblem(bare, "bare.yaml");
    ADD_FAILURE() << "covariance samples of a plant without covariance were accepted";
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.file(), "bare.yaml");
    EXPECT_EQ(e.key(), "tuning.covariance_samples");
    EXPECT_NE(std::string(e.what()).find(kRigPath), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ninatune::tuners
