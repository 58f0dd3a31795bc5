// The HAC long-run covariance and the sandwich (identification/long_run_covariance.h) on a
// linear least-squares problem whose true covariance is known in closed form.
#include "identification/long_run_covariance.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace ninatune::identification {
namespace {

// G_0 + sum_{l=1}^{L} (1 - l/(L+1)) (G_l + G_l^T) summed over the series, by its definition.
Eigen::MatrixXd DirectBartlett(const std::vector<Eigen::MatrixXd>& series, int bandwidth) {
  const Eigen::Index p = series.front().cols();
  Eigen::MatrixXd s = Eigen::MatrixXd::Zero(p, p);
  for (const Eigen::MatrixXd& x : series) {
    for (int lag = 0; lag <= bandwidth; ++lag) {
      Eigen::MatrixXd g = Eigen::MatrixXd::Zero(p, p);
      for (Eigen::Index k = lag; k < x.rows(); ++k) g += x.row(k).transpose() * x.row(k - lag);
      const double w = 1.0 - lag / (bandwidth + 1.0);
      s += lag == 0 ? g : Eigen::MatrixXd(w * (g + g.transpose()));
    }
  }
  return s;
}

TEST(LongRunCovarianceTest, WindowSumsEqualTheBartlettLagSum) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> normal;
  std::vector<Eigen::MatrixXd> series = {Eigen::MatrixXd(50, 3), Eigen::MatrixXd(31, 3)};
  for (Eigen::MatrixXd& x : series) {
    for (Eigen::Index k = 0; k < x.rows(); ++k) {
      for (int a = 0; a < 3; ++a) x(k, a) = normal(rng) + (k > 0 ? 0.6 * x(k - 1, a) : 0.0);
    }
  }
  for (const int bandwidth : {0, 1, 5, 20}) {
    LongRunCovarianceOptions options;
    options.bandwidth = bandwidth;
    const LongRunCovariance s = EstimateLongRunCovariance(series, options);
    EXPECT_EQ(s.bandwidth, bandwidth);
    EXPECT_LT((s.meat - DirectBartlett(series, bandwidth)).norm(), 1e-9 * s.meat.norm()) << bandwidth;
  }
}

// y_k = a + b x_k + e_k with a fixed AR(1) regressor x (rho 0.7) and AR(1) errors e (rho 0.7,
// unit innovations). The least-squares estimate has the exact covariance
// (X^T X)^-1 X^T Sigma X (X^T X)^-1, Sigma_ij = rho^|i-j| / (1 - rho^2). Over 200 replicates
// the white estimate s^2 (X^T X)^-1 is too narrow (about a third of the true variance of b:
// the scores x_k e_k have lag-one correlation 0.49, a long-run factor 1.49/0.51 = 2.9); the
// HAC sandwich, averaged over the replicates, is within 15 % of the truth (the Bartlett
// kernel's bias at the plug-in bandwidth is about -8 % here) and its 95 % intervals cover b
// in 88-99 % of the replicates, the white ones in under 80 %.
TEST(LongRunCovarianceTest, SandwichIsRightAndWhiteIsTooNarrowUnderAr1Residuals) {
  constexpr int kSamples = 4000;
  constexpr int kReplicates = 200;
  constexpr double kRho = 0.7;
  std::mt19937_64 rng(11);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd x(kSamples, 2);
  double ar = 0.0;
  for (int k = 0; k < kSamples; ++k) {
    ar = kRho * ar + normal(rng);
    x(k, 0) = 1.0;
    x(k, 1) = ar;
  }
  const Eigen::MatrixXd bread = (x.transpose() * x).inverse();
  // X^T Sigma X without forming Sigma: Sigma X by the AR(1) recursion both ways.
  Eigen::MatrixXd sigma_x(kSamples, 2);
  for (int a = 0; a < 2; ++a) {
    Eigen::VectorXd forward(kSamples), backward(kSamples);
    for (int k = 0; k < kSamples; ++k) forward[k] = x(k, a) + (k > 0 ? kRho * forward[k - 1] : 0.0);
    for (int k = kSamples - 1; k >= 0; --k) {
      backward[k] = x(k, a) + (k + 1 < kSamples ? kRho * backward[k + 1] : 0.0);
    }
    sigma_x.col(a) = (forward + backward - x.col(a)) / (1.0 - kRho * kRho);
  }
  const double true_variance = (bread * (x.transpose() * sigma_x) * bread)(1, 1);
  const double true_b = 0.5;

  double white_sum = 0.0, hac_sum = 0.0;
  int white_covered = 0, hac_covered = 0;
  for (int r = 0; r < kReplicates; ++r) {
    Eigen::VectorXd y(kSamples);
    double e = normal(rng) / std::sqrt(1.0 - kRho * kRho);
    for (int k = 0; k < kSamples; ++k) {
      if (k > 0) e = kRho * e + normal(rng);
      y[k] = 1.0 + true_b * x(k, 1) + e;
    }
    const Eigen::VectorXd theta = bread * (x.transpose() * y);
    const Eigen::VectorXd residual = y - x * theta;
    const double s2 = residual.squaredNorm() / (kSamples - 2);
    const double white = s2 * bread(1, 1);
    const Eigen::MatrixXd scores = x.array().colwise() * residual.array();
    const LongRunCovariance meat = EstimateLongRunCovariance({scores});
    const double hac = SandwichCovariance(bread, meat.meat)(1, 1);
    white_sum += white;
    hac_sum += hac;
    white_covered += std::abs(theta[1] - true_b) <= 1.96 * std::sqrt(white) ? 1 : 0;
    hac_covered += std::abs(theta[1] - true_b) <= 1.96 * std::sqrt(hac) ? 1 : 0;
  }
  const double white_ratio = white_sum / kReplicates / true_variance;
  const double hac_ratio = hac_sum / kReplicates / true_variance;
  std::printf("[ hac ] variance / true: white %.3f, hac %.3f; coverage white %d, hac %d of %d\n",
              white_ratio, hac_ratio, white_covered, hac_covered, kReplicates);
  EXPECT_LT(white_ratio, 0.5);
  EXPECT_NEAR(hac_ratio, 1.0, 0.15);
  EXPECT_GE(hac_covered, 0.88 * kReplicates);
  EXPECT_LE(hac_covered, 0.99 * kReplicates);
  EXPECT_LT(white_covered, 0.80 * kReplicates);
}

// White scores: the plug-in bandwidth stays small and the meat is close to G_0.
TEST(LongRunCovarianceTest, WhiteScoresGetASmallBandwidth) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd x(5000, 2);
  for (Eigen::Index k = 0; k < x.rows(); ++k) {
    for (int a = 0; a < 2; ++a) x(k, a) = normal(rng);
  }
  const LongRunCovariance s = EstimateLongRunCovariance({x});
  EXPECT_LE(s.bandwidth, 3);
  const Eigen::MatrixXd g0 = x.transpose() * x;
  EXPECT_LT((s.meat - g0).norm(), 0.05 * g0.norm());
}

}  // namespace
}  // namespace ninatune::identification
