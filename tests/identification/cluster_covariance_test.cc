// The cluster-robust meat over logs (identification/long_run_covariance.h) on a problem with a
// known answer, and the Student-t quantile of its intervals (identification/student_t.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <random>
#include <vector>

#include "identification/long_run_covariance.h"
#include "identification/student_t.h"

namespace ninatune::identification {
namespace {

// The quantiles of the tables (two-sided 95 %: 0.975), to their printed three decimals.
TEST(StudentTTest, QuantilesMatchTheTables) {
  EXPECT_NEAR(StudentTQuantile(0.975, 1), 12.706, 5e-4);
  EXPECT_NEAR(StudentTQuantile(0.975, 2), 4.303, 5e-4);
  EXPECT_NEAR(StudentTQuantile(0.975, 3), 3.182, 5e-4);
  EXPECT_NEAR(StudentTQuantile(0.975, 4), 2.776, 5e-4);
  EXPECT_NEAR(StudentTQuantile(0.975, 5), 2.571, 5e-4);
  EXPECT_NEAR(StudentTQuantile(0.975, 30), 2.042, 5e-4);
  EXPECT_NEAR(StudentTQuantile(0.95, 1), 6.314, 5e-4);
  EXPECT_NEAR(StudentTQuantile(0.995, 9), 3.250, 5e-4);
  EXPECT_NEAR(StudentTQuantile(0.975, 2000), 1.9612, 5e-4);  // towards the normal's 1.95996
  EXPECT_DOUBLE_EQ(StudentTQuantile(0.5, 3), 0.0);
}

// The distribution function: symmetric, 1/2 at zero, and for one degree of freedom the
// Cauchy's 1/2 + atan(t) / pi; for two, 1/2 + t / (2 sqrt(2 + t^2)).
TEST(StudentTTest, DistributionFunctionIsTheClosedForm) {
  for (const double t : {-30.0, -2.5, -0.3, 0.0, 0.7, 4.0, 100.0}) {
    EXPECT_NEAR(StudentTCdf(t, 1), 0.5 + std::atan(t) / std::numbers::pi, 1e-15) << t;
    EXPECT_NEAR(StudentTCdf(t, 2), 0.5 + t / (2.0 * std::sqrt(2.0 + t * t)), 1e-15) << t;
    for (const int dof : {3, 4, 7, 12}) {
      EXPECT_NEAR(StudentTCdf(t, dof) + StudentTCdf(-t, dof), 1.0, 1e-15) << t << " " << dof;
    }
  }
  EXPECT_TRUE(std::isnan(StudentTCdf(std::nan(""), 3)));
  EXPECT_NEAR(StudentTCdf(-INFINITY, 4), 0.0, 1e-15);
  EXPECT_NEAR(StudentTCdf(INFINITY, 4), 1.0, 1e-15);
  EXPECT_THROW(StudentTQuantile(0.975, 0), std::invalid_argument);
  EXPECT_THROW(StudentTQuantile(1.0, 3), std::invalid_argument);
}

// y_ck = a + b x_ck + u_c + e_ck, fitted jointly (one a, one b) to C = 4 groups of 500
// samples: x white, e white (sigma 1), u_c one draw per group (sigma 0.2), which moves the
// intercept by the groups' mean offset. The exact covariance of the estimate is
// (X^T X)^-1 X^T Sigma X (X^T X)^-1, Sigma = I + 0.04 blockdiag(1 1^T): var(a) about
// 0.04 / C + 1 / N, some 20 times the white 1 / N. Within a group the offset is a constant
// that the HAC meat (a few lags, bandwidth from the scores' small lag-one correlation) barely
// sees; the cluster meat over the groups has it, unbiased (the C / (C - 1) factor), and its
// intervals with t_{0.975, C - 1} = 3.18 cover a in about 95 % of 400 replicates, the HAC
// ones in under half. The slope (no group effect) is covered by the wider of the two
// intervals, as the fit makes them (identification/output_error.h).
TEST(ClusterCovarianceTest, ClusterIntervalsCoverAGroupOffsetThatHacMisses) {
  constexpr int kGroups = 4;
  constexpr int kPerGroup = 500;
  constexpr int kReplicates = 400;
  constexpr double kOffsetSigma = 0.2;
  constexpr int kSamples = kGroups * kPerGroup;
  std::mt19937_64 rng(17);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd x(kSamples, 2);
  for (int k = 0; k < kSamples; ++k) {
    x(k, 0) = 1.0;
    x(k, 1) = normal(rng);
  }
  const Eigen::MatrixXd bread = (x.transpose() * x).inverse();
  Eigen::MatrixXd xsx = x.transpose() * x;
  for (int c = 0; c < kGroups; ++c) {
    const Eigen::VectorXd sum = x.middleRows(c * kPerGroup, kPerGroup).colwise().sum().transpose();
    xsx += kOffsetSigma * kOffsetSigma * sum * sum.transpose();
  }
  const Eigen::MatrixXd exact = bread * xsx * bread;
  const double t = StudentTQuantile(0.975, kGroups - 1);
  double cluster_sum = 0.0;
  int hac_covered = 0, cluster_covered = 0, slope_covered = 0;
  const auto wider = [&](double hac, double cluster) {
    return std::max(1.96 * std::sqrt(hac), t * std::sqrt(cluster));
  };
  for (int r = 0; r < kReplicates; ++r) {
    Eigen::VectorXd y(kSamples);
    for (int c = 0; c < kGroups; ++c) {
      const double u = kOffsetSigma * normal(rng);
      for (int k = c * kPerGroup; k < (c + 1) * kPerGroup; ++k) {
        y[k] = 1.0 + 0.5 * x(k, 1) + u + normal(rng);
      }
    }
    const Eigen::VectorXd theta = bread * (x.transpose() * y);
    const Eigen::VectorXd residual = y - x * theta;
    const Eigen::MatrixXd scores = x.array().colwise() * residual.array();
    std::vector<Eigen::MatrixXd> series;
    for (int c = 0; c < kGroups; ++c) series.push_back(scores.middleRows(c * kPerGroup, kPerGroup));
    const ClusterCovariance clusters = EstimateClusterCovariance(series);
    ASSERT_EQ(clusters.clusters, kGroups);
    const Eigen::MatrixXd cluster = SandwichCovariance(bread, clusters.meat);
    const Eigen::MatrixXd hac = SandwichCovariance(bread, EstimateLongRunCovariance(series).meat);
    cluster_sum += cluster(0, 0);
    hac_covered += std::abs(theta[0] - 1.0) <= 1.96 * std::sqrt(hac(0, 0)) ? 1 : 0;
    cluster_covered += std::abs(theta[0] - 1.0) <= t * std::sqrt(cluster(0, 0)) ? 1 : 0;
    slope_covered += std::abs(theta[1] - 0.5) <= wider(hac(1, 1), cluster(1, 1)) ? 1 : 0;
  }
  const double ratio = cluster_sum / kReplicates / exact(0, 0);
  std::printf("[ cluster ] var(a) exact / white %.1f; cluster / exact %.3f; coverage of a: "
              "cluster %d, hac %d of %d; of b: the wider %d\n",
              exact(0, 0) / bread(0, 0), ratio, cluster_covered, hac_covered, kReplicates,
              slope_covered);
  EXPECT_GT(exact(0, 0) / bread(0, 0), 15.0);  // the group offsets dominate
  EXPECT_NEAR(ratio, 1.0, 0.12);
  EXPECT_GE(cluster_covered, 0.92 * kReplicates);
  EXPECT_LE(cluster_covered, 0.98 * kReplicates);
  EXPECT_LT(hac_covered, 0.5 * kReplicates);
  EXPECT_GE(slope_covered, 0.93 * kReplicates);
  EXPECT_LE(slope_covered, 0.995 * kReplicates);
}

// The share of 400 replicates whose t_{0.975, C - 1} cluster interval covers the intercept
// a of y = a + b x + u_c + e fitted jointly to groups of the given sizes (x, e white, u_c one
// draw per group of sigma `offset_sigma`, as above). kCr1: the meat without the groups'
// information (the plain mean, as before the leverage correction); kCr2: with it.
// kBellMcCaffrey: t at ClusterDegreesOfFreedom's (CR2 only) instead of C - 1.
enum class Quantile { kClusters, kBellMcCaffrey };
double InterceptCoverage(const std::vector<int>& sizes, double offset_sigma, std::uint64_t seed,
                         ClusterCorrection correction = ClusterCorrection::kCr1,
                         Quantile quantile = Quantile::kClusters) {
  constexpr int kReplicates = 400;
  int samples = 0;
  for (const int n : sizes) samples += n;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal;
  const double t = StudentTQuantile(0.975, static_cast<int>(sizes.size()) - 1);
  int covered = 0;
  for (int r = 0; r < kReplicates; ++r) {
    Eigen::MatrixXd x(samples, 2);
    Eigen::VectorXd y(samples);
    int group_end = 0;
    double u = 0.0;
    for (int k = 0, g = 0; k < samples; ++k) {
      if (k == group_end) {
        group_end += sizes[g++];
        u = offset_sigma * normal(rng);
      }
      x(k, 0) = 1.0;
      x(k, 1) = normal(rng);
      y[k] = 1.0 + 0.5 * x(k, 1) + u + normal(rng);
    }
    const Eigen::MatrixXd bread = (x.transpose() * x).inverse();
    const Eigen::VectorXd theta = bread * (x.transpose() * y);
    const Eigen::VectorXd residual = y - x * theta;
    const Eigen::MatrixXd scores = x.array().colwise() * residual.array();
    std::vector<Eigen::MatrixXd> series, information;
    int first = 0;
    for (const int n : sizes) {
      series.push_back(scores.middleRows(first, n));
      information.push_back(x.middleRows(first, n).transpose() * x.middleRows(first, n));
      first += n;
    }
    const ClusterCovariance meat =
        correction == ClusterCorrection::kCr2
            ? EstimateClusterCovariance(series, {}, information, ClusterCorrection::kCr2)
            : EstimateClusterCovariance(series);
    const Eigen::MatrixXd cluster = SandwichCovariance(bread, meat.meat);
    const double quantile_a = quantile == Quantile::kBellMcCaffrey
                                  ? StudentTQuantileFractional(
                                        0.975, ClusterDegreesOfFreedom(meat, bread)[0])
                                  : t;
    covered += std::abs(theta[0] - 1.0) <= quantile_a * std::sqrt(cluster(0, 0)) ? 1 : 0;
  }
  return static_cast<double>(covered) / kReplicates;
}

// The limit of the cluster meat (CR1, no leverage adjustment: long_run_covariance.h): with
// groups of very different information it falls short, and the t intervals under-cover.
// Measured here for the intercept with group offsets of sigma 0.2 (400 replicates each,
// binomial sigma about 1.5 %): equal groups of 500 94.0 %; 500/500/50 86.8 %, 500/50 82.8 %,
// 1000/1000/20 81.0 %. (For the slope, or without offsets, 91-93 %.) This states the
// limit; it is not a target.
TEST(ClusterCovarianceTest, UnbalancedGroupsUnderCover) {
  constexpr double kOffset = 0.2;
  const double equal = InterceptCoverage({500, 500, 500}, kOffset, 21);
  const double one_small = InterceptCoverage({500, 500, 50}, kOffset, 22);
  const double two_unequal = InterceptCoverage({500, 50}, kOffset, 23);
  const double tiny = InterceptCoverage({1000, 1000, 20}, kOffset, 24);
  std::printf("[ cluster ] coverage of a by t sigma_CR: 500/500/500 %.3f, 500/500/50 %.3f, "
              "500/50 %.3f, 1000/1000/20 %.3f\n",
              equal, one_small, two_unequal, tiny);
  EXPECT_GE(equal, 0.92);
  EXPECT_LE(equal, 0.98);
  EXPECT_LT(one_small, 0.90);
  EXPECT_LT(two_unequal, 0.90);
  EXPECT_LT(tiny, 0.90);
}

// The leverage correction (CR2, Bell and McCaffrey) on the same groups and seeds as above,
// with t at C - 1 and at Bell and McCaffrey's degrees of freedom (ClusterDegreesOfFreedom).
// Measured (400 replicates each, binomial sigma about 1.1-1.9 %: 1.84 % at 83.8 %), CR1 / CR2 / CR2 with their
// degrees of freedom: 500/500/500 94.0 / 94.0 / 94.0 %, 500/500/50 86.8 / 87.8 / 96.0 %, 500/50
// 82.8 / 90.0 / 90.0 % (two groups: one degree of freedom either way), 1000/1000/20 81.0 /
// 83.8 / 94.8 %. CR2 restores the meat's expectation (ClusterLeverageTest); the rest of the
// shortfall was the degrees of freedom (one small group: fewer effective clusters).
// Asserted: each at most three binomial sigmas below its figure, none above 98.3 %, and on
// the same replicates never below the step before (corrections that only widen).
TEST(ClusterCovarianceTest, LeverageCorrectedUnbalancedGroupsCoverMore) {
  constexpr double kOffset = 0.2;
  const ClusterCorrection cr2 = ClusterCorrection::kCr2;
  const std::vector<std::vector<int>> sizes = {
      {500, 500, 500}, {500, 500, 50}, {500, 50}, {1000, 1000, 20}};
  const std::vector<double> measured = {0.940, 0.878, 0.900, 0.838};
  const std::vector<double> measured_bm = {0.940, 0.960, 0.900, 0.948};
  for (std::size_t i = 0; i < sizes.size(); ++i) {
    const std::uint64_t seed = 21 + i;
    const double cr1_coverage = InterceptCoverage(sizes[i], kOffset, seed);
    const double cr2_coverage = InterceptCoverage(sizes[i], kOffset, seed, cr2);
    const double bm_coverage =
        InterceptCoverage(sizes[i], kOffset, seed, cr2, Quantile::kBellMcCaffrey);
    std::printf("[ cluster ] coverage of a, groups %zu: CR1 %.4f, CR2 %.4f, CR2 with BM df %.4f\n",
                i, cr1_coverage, cr2_coverage, bm_coverage);
    const double sigma = std::sqrt(measured[i] * (1.0 - measured[i]) / 400.0);
    EXPECT_GE(cr2_coverage, measured[i] - 3.0 * sigma) << i;
    EXPECT_LE(cr2_coverage, 0.983) << i;
    EXPECT_GE(cr2_coverage, cr1_coverage) << i;
    const double sigma_bm = std::sqrt(measured_bm[i] * (1.0 - measured_bm[i]) / 400.0);
    EXPECT_GE(bm_coverage, measured_bm[i] - 3.0 * sigma_bm) << i;
    EXPECT_LE(bm_coverage, 0.983) << i;
    EXPECT_GE(bm_coverage, cr2_coverage) << i;
  }
}

// Without the logs' information the meat is centred on the totals' mean: a shift common to
// every cluster's total changes nothing. (A prior's pull is proportional to each log's
// information instead, which the centring by information removes: the next test.)
TEST(ClusterCovarianceTest, ACommonShiftOfTheTotalsIsNoScatter) {
  const Eigen::MatrixXd one = Eigen::MatrixXd::Ones(10, 2);
  const Eigen::VectorXd shift = Eigen::Vector2d(3.0, -7.0);
  const ClusterCovariance plain = EstimateClusterCovariance({one, -one, 2.0 * one});
  const ClusterCovariance shifted =
      EstimateClusterCovariance({one, -one, 2.0 * one}, {shift, shift, shift});
  ASSERT_EQ(shifted.clusters, 3);
  EXPECT_LT((shifted.meat - plain.meat).norm(), 1e-12 * plain.meat.norm());
  // Two equal totals: no scatter whatever their value.
  EXPECT_EQ(EstimateClusterCovariance({one, one}).meat.norm(), 0.0);
}

// Centred by information: at the solution a log's part of a common pull (a prior's, an
// active bound's) is about H_c Delta, proportional to its information. With logs of unequal
// information (here 10:1 and differently shaped) that pull is no scatter, and on top of
// scatter that sums to zero it leaves the scatter's meat; the plain mean would count
// (H_c - Hbar) Delta.
TEST(ClusterCovarianceTest, APullProportionalToEachLogsInformationIsNoScatter) {
  Eigen::MatrixXd h_long(2, 2), h_short(2, 2);
  h_long << 500.0, 40.0, 40.0, 300.0;
  h_short << 50.0, -10.0, -10.0, 20.0;
  const Eigen::VectorXd delta = Eigen::Vector2d(0.2, -0.05);
  const Eigen::MatrixXd one_row_long = (h_long * delta).transpose();
  const Eigen::MatrixXd one_row_short = (h_short * delta).transpose();
  const ClusterCovariance pull =
      EstimateClusterCovariance({one_row_long, one_row_short}, {}, {h_long, h_short});
  ASSERT_EQ(pull.clusters, 2);
  EXPECT_LT(pull.meat.norm(), 1e-12 * (h_long * delta).squaredNorm());
  const ClusterCovariance plain = EstimateClusterCovariance({one_row_long, one_row_short});
  EXPECT_GT(plain.meat.norm(), 0.1 * (h_long * delta).squaredNorm());
  // Scatter (+-g, summing to zero) under the pull: the scatter's meat, for CR1 2 x 2 g g^T;
  // for CR2 the corrected meat of the scatter alone (the pull is removed before the leverage
  // correction, so it is not amplified).
  const Eigen::VectorXd g = Eigen::Vector2d(3.0, 1.0);
  const ClusterCovariance both =
      EstimateClusterCovariance({one_row_long, one_row_short}, {g, Eigen::VectorXd(-g)},
                                {h_long, h_short}, ClusterCorrection::kCr1);
  EXPECT_LT((both.meat - 4.0 * g * g.transpose()).norm(), 1e-9 * g.squaredNorm());
  const Eigen::MatrixXd none = Eigen::MatrixXd::Zero(1, 2);
  const ClusterCovariance scatter_cr2 = EstimateClusterCovariance(
      {none, none}, {g, Eigen::VectorXd(-g)}, {h_long, h_short});
  const ClusterCovariance both_cr2 = EstimateClusterCovariance(
      {one_row_long, one_row_short}, {g, Eigen::VectorXd(-g)}, {h_long, h_short});
  EXPECT_GT(scatter_cr2.meat.norm(), 4.0 * g.squaredNorm());  // the short log's leverage
  EXPECT_LT((both_cr2.meat - scatter_cr2.meat).norm(), 1e-9 * scatter_cr2.meat.norm());
  // Equal information: the plain mean.
  const Eigen::MatrixXd one = Eigen::MatrixXd::Ones(10, 2);
  const ClusterCovariance equal =
      EstimateClusterCovariance({one, -one, 2.0 * one}, {}, {h_long, h_long, h_long});
  const ClusterCovariance mean = EstimateClusterCovariance({one, -one, 2.0 * one});
  EXPECT_LT((equal.meat - mean.meat).norm(), 1e-12 * mean.meat.norm());
}

// Fewer than two non-empty series: no cluster meat (zero), and the count says so.
TEST(ClusterCovarianceTest, OneSeriesIsNoCluster) {
  const Eigen::MatrixXd one = Eigen::MatrixXd::Ones(10, 2);
  const ClusterCovariance single = EstimateClusterCovariance({one, Eigen::MatrixXd(0, 2)});
  EXPECT_EQ(single.clusters, 1);
  EXPECT_EQ(single.meat.norm(), 0.0);
  const ClusterCovariance two = EstimateClusterCovariance({one, -one});
  EXPECT_EQ(two.clusters, 2);
  // Totals (10, 10) and (-10, -10): 2 / 1 x (2 x 100) in every entry.
  EXPECT_NEAR(two.meat(0, 1), 400.0, 1e-12);
}

}  // namespace
}  // namespace ninatune::identification
