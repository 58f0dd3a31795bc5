// The leverage correction (CR2) of the cluster-robust meat over logs
// (identification/long_run_covariance.h) against its row-space definition, its expectation
// under homoskedastic errors, its equal-cluster limit (CR1), a cluster that holds all the
// information of a direction, and the size check of its information argument.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <stdexcept>
#include <vector>

#include "identification/long_run_covariance.h"

namespace ninatune::identification {
namespace {

// A linear model's rows for groups of the given sizes: intercept, slope and a third column.
Eigen::MatrixXd Design(const std::vector<int>& sizes, std::mt19937_64* rng) {
  int n = 0;
  for (const int s : sizes) n += s;
  std::normal_distribution<double> normal;
  Eigen::MatrixXd x(n, 3);
  for (int k = 0; k < n; ++k) {
    x(k, 0) = 1.0;
    x(k, 1) = normal(*rng);
    x(k, 2) = normal(*rng) + 0.5 * x(k, 1);
  }
  return x;
}

// The principal inverse square root of a symmetric positive definite matrix.
Eigen::MatrixXd InverseSqrt(const Eigen::MatrixXd& m) {
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(m);
  return eig.eigenvectors() * eig.eigenvalues().cwiseSqrt().cwiseInverse().asDiagonal() *
         eig.eigenvectors().transpose();
}

// Bell and McCaffrey's CR2 meat in the row space: sum_c X_c^T (I - P_cc)^{-1/2} e_c (...)^T,
// P_cc = X_c (X^T X)^-1 X_c^T, e the residuals of the least-squares fit to y.
Eigen::MatrixXd RowSpaceCr2(const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                            const std::vector<int>& sizes) {
  const Eigen::MatrixXd a = (x.transpose() * x).inverse();
  const Eigen::VectorXd e = y - x * (a * (x.transpose() * y));
  Eigen::MatrixXd meat = Eigen::MatrixXd::Zero(x.cols(), x.cols());
  int first = 0;
  for (const int n : sizes) {
    const Eigen::MatrixXd xc = x.middleRows(first, n);
    const Eigen::MatrixXd free = Eigen::MatrixXd::Identity(n, n) - xc * a * xc.transpose();
    const Eigen::VectorXd s = xc.transpose() * (InverseSqrt(free) * e.segment(first, n));
    meat += s * s.transpose();
    first += n;
  }
  return meat;
}

// Bell and McCaffrey's degrees of freedom of (A S_CR2 A)_kk in the row space: (tr G^T G)^2 /
// tr (G^T G)^2, column c of G = (I - P)_{c rows}^T (I - P_cc)^{-1/2} X_c A e_k.
double RowSpaceDegreesOfFreedom(const Eigen::MatrixXd& x, const std::vector<int>& sizes, int k) {
  const Eigen::Index n = x.rows();
  const Eigen::MatrixXd a = (x.transpose() * x).inverse();
  const Eigen::MatrixXd residual_maker = Eigen::MatrixXd::Identity(n, n) - x * a * x.transpose();
  Eigen::MatrixXd g(n, static_cast<Eigen::Index>(sizes.size()));
  int first = 0;
  for (std::size_t c = 0; c < sizes.size(); ++c) {
    const Eigen::MatrixXd xc = x.middleRows(first, sizes[c]);
    const Eigen::MatrixXd free =
        Eigen::MatrixXd::Identity(sizes[c], sizes[c]) - xc * a * xc.transpose();
    g.col(static_cast<Eigen::Index>(c)) = residual_maker.middleRows(first, sizes[c]).transpose() *
                                           (InverseSqrt(free) * (xc * a.col(k)));
    first += sizes[c];
  }
  const Eigen::MatrixXd gg = g.transpose() * g;
  return gg.trace() * gg.trace() / gg.squaredNorm();
}

// The inputs of EstimateClusterCovariance for the fit of y to x with an optional Gaussian
// prior on every coefficient (pseudo-observations sqrt(prior) (theta - mean)): per group the
// scores X_c^T e_c row by row, and its information X_c^T X_c.
struct GroupScores {
  std::vector<Eigen::MatrixXd> series;
  std::vector<Eigen::MatrixXd> information;
};
GroupScores Scores(const Eigen::MatrixXd& x, const Eigen::VectorXd& y, const std::vector<int>& sizes,
                   const Eigen::MatrixXd& prior, const Eigen::VectorXd& prior_mean) {
  const Eigen::MatrixXd h = x.transpose() * x + prior;
  const Eigen::VectorXd theta = h.ldlt().solve(x.transpose() * y + prior * prior_mean);
  const Eigen::VectorXd e = y - x * theta;
  GroupScores out;
  int first = 0;
  for (const int n : sizes) {
    const Eigen::MatrixXd xc = x.middleRows(first, n);
    out.series.push_back(xc.array().colwise() * e.segment(first, n).array());
    out.information.push_back(xc.transpose() * xc);
    first += n;
  }
  return out;
}

// The push-through identity: (I - H_c H^-1)^{-1/2} s_c, computed in parameter space, gives
// the row-space CR2 meat of groups of unequal size, to rounding.
TEST(ClusterLeverageTest, ParameterSpaceEqualsTheRowSpaceDefinition) {
  const std::vector<int> sizes = {40, 17, 6, 25};
  std::mt19937_64 rng(3);
  std::normal_distribution<double> normal;
  const Eigen::MatrixXd x = Design(sizes, &rng);
  Eigen::VectorXd y(x.rows());
  for (Eigen::Index k = 0; k < x.rows(); ++k) y[k] = 1.0 - x(k, 1) + 2.0 * normal(rng);
  const Eigen::MatrixXd none = Eigen::MatrixXd::Zero(3, 3);
  const GroupScores g = Scores(x, y, sizes, none, Eigen::VectorXd::Zero(3));
  const ClusterCovariance cr2 = EstimateClusterCovariance(g.series, {}, g.information);
  ASSERT_EQ(cr2.correction, ClusterCorrection::kCr2);
  const Eigen::MatrixXd expected = RowSpaceCr2(x, y, sizes);
  EXPECT_LT((cr2.meat - expected).norm(), 1e-10 * expected.norm());
  const Eigen::VectorXd dof = ClusterDegreesOfFreedom(cr2, (x.transpose() * x).inverse());
  for (int k = 0; k < 3; ++k) {
    const double row_space = std::min(RowSpaceDegreesOfFreedom(x, sizes, k), 3.0);  // C - 1
    EXPECT_NEAR(dof[k], row_space, 1e-9 * row_space) << k;
    EXPECT_GT(dof[k], 0.0);
    EXPECT_LT(dof[k], 2.9) << k;  // the group of 6 counts less
  }
  EXPECT_TRUE(cr2.not_estimable_logs.empty());
  EXPECT_EQ(cr2.not_estimable_share.norm(), 0.0);
  // CR1 differs here (it is not the same estimator for unequal groups).
  const ClusterCovariance cr1 =
      EstimateClusterCovariance(g.series, {}, g.information, ClusterCorrection::kCr1);
  EXPECT_EQ(cr1.correction, ClusterCorrection::kCr1);
  EXPECT_GT((cr1.meat - expected).norm(), 0.05 * expected.norm());
  // With a prior whose mean is off, the centring by information removes its pull and noise
  // exactly: the meat is the row-space CR2 of the fit without the prior.
  const Eigen::MatrixXd prior = Eigen::Vector3d(400.0, 30.0, 5.0).asDiagonal();
  const GroupScores pulled = Scores(x, y, sizes, prior, Eigen::Vector3d(1.3, -0.6, 0.4));
  const ClusterCovariance with_prior = EstimateClusterCovariance(pulled.series, {}, pulled.information);
  EXPECT_LT((with_prior.meat - expected).norm(), 1e-9 * expected.norm());
}

// Under homoskedastic errors (Sigma = I) E[S_CR2] = sum_c H_c = H for any group sizes, with
// or without a prior. The expectation is exact: the meat is a sum of squares of linear maps
// of the errors, so E over e ~ N(0, I) is the sum of the meats of the unit error vectors.
// CR1 falls short for unequal groups (here its intercept entry is 0.828 of H's).
TEST(ClusterLeverageTest, UnbiasedUnderHomoskedasticErrorsForUnequalGroups) {
  const std::vector<int> sizes = {40, 40, 6};
  std::mt19937_64 rng(5);
  const Eigen::MatrixXd x = Design(sizes, &rng);
  const Eigen::MatrixXd h = x.transpose() * x;
  const Eigen::MatrixXd prior = Eigen::Vector3d(90.0, 0.0, 2.0).asDiagonal();
  for (const bool with_prior : {false, true}) {
    Eigen::MatrixXd cr2 = Eigen::MatrixXd::Zero(3, 3), cr1 = Eigen::MatrixXd::Zero(3, 3);
    for (Eigen::Index j = 0; j < x.rows(); ++j) {
      const Eigen::VectorXd unit = Eigen::VectorXd::Unit(x.rows(), j);
      const GroupScores g = Scores(x, unit, sizes, with_prior ? prior : Eigen::MatrixXd::Zero(3, 3),
                                   Eigen::VectorXd::Zero(3));
      cr2 += EstimateClusterCovariance(g.series, {}, g.information).meat;
      cr1 += EstimateClusterCovariance(g.series, {}, g.information, ClusterCorrection::kCr1).meat;
    }
    std::printf("[ leverage ] E[S](0,0) / H(0,0), groups 40/40/6%s: CR2 %.6f, CR1 %.4f\n",
                with_prior ? ", prior" : "", cr2(0, 0) / h(0, 0), cr1(0, 0) / h(0, 0));
    EXPECT_LT((cr2 - h).norm(), 1e-9 * h.norm()) << with_prior;
    EXPECT_LT(cr1(0, 0), 0.85 * h(0, 0)) << with_prior;
  }
}

// Equal information (B_c = I / C): CR2 is exactly CR1's factor C / (C - 1).
TEST(ClusterLeverageTest, EqualLogsGiveTheCr1Factor) {
  std::mt19937_64 rng(9);
  std::normal_distribution<double> normal;
  std::vector<Eigen::MatrixXd> series;
  for (int c = 0; c < 3; ++c) {
    Eigen::MatrixXd s(20, 2);
    for (Eigen::Index k = 0; k < s.size(); ++k) s.data()[k] = normal(rng);
    series.push_back(s);
  }
  Eigen::MatrixXd hc(2, 2);
  hc << 30.0, 4.0, 4.0, 9.0;
  const std::vector<Eigen::MatrixXd> information(3, hc);
  const ClusterCovariance cr2 = EstimateClusterCovariance(series, {}, information);
  const ClusterCovariance cr1 =
      EstimateClusterCovariance(series, {}, information, ClusterCorrection::kCr1);
  EXPECT_EQ(cr2.correction, ClusterCorrection::kCr2);
  EXPECT_LT((cr2.meat - cr1.meat).norm(), 1e-12 * cr1.meat.norm());
  // And Bell and McCaffrey's degrees of freedom are C - 1.
  const Eigen::MatrixXd bread = (3.0 * hc).inverse();
  const Eigen::VectorXd dof = ClusterDegreesOfFreedom(cr2, bread);
  EXPECT_NEAR(dof[0], 2.0, 1e-12);
  EXPECT_NEAR(dof[1], 2.0, 1e-12);
  EXPECT_EQ(ClusterDegreesOfFreedom(cr1, bread), Eigen::VectorXd::Constant(2, 2.0));
}

// A direction that one log alone informs (here the second parameter: the other log's column
// is zero) has no scatter to show: it is left out and reported, nothing is NaN. Its share of
// the parameter's variance is 1 / (H_22 H^-1_22) (the part of its variance that does not run
// through the first parameter); the first parameter has none in it.
TEST(ClusterLeverageTest, ALogHoldingAllTheInformationOfADirectionIsReported) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> normal;
  const std::vector<int> sizes = {30, 30};
  Eigen::MatrixXd x(60, 2);
  Eigen::VectorXd y(60);
  for (int k = 0; k < 60; ++k) {
    x(k, 0) = 1.0;
    x(k, 1) = k < 30 ? normal(rng) + 0.4 : 0.0;
    y[k] = 2.0 + x(k, 1) + normal(rng);
  }
  const GroupScores g = Scores(x, y, sizes, Eigen::MatrixXd::Zero(2, 2), Eigen::VectorXd::Zero(2));
  const ClusterCovariance cr2 = EstimateClusterCovariance(g.series, {}, g.information);
  ASSERT_TRUE(cr2.meat.allFinite());
  ASSERT_EQ(cr2.not_estimable_logs, std::vector<int>{0});
  const Eigen::MatrixXd h = x.transpose() * x;
  EXPECT_NEAR(cr2.not_estimable_share[1], 1.0 / (h(1, 1) * h.inverse()(1, 1)), 1e-9);
  EXPECT_GT(cr2.not_estimable_share[1], 0.5);
  EXPECT_LT(cr2.not_estimable_share[0], 1e-12);
  // The intercept's direction is estimable: the other log has half its information.
  EXPECT_GT(cr2.meat(0, 0), 0.0);
}

// Bell and McCaffrey's ratio can exceed C - 1 when the logs' designs differ (the slope's
// spread and the third column's mean per group here): the degrees of freedom are capped at
// C - 1, the most C totals can carry; the reference is the uncapped row-space ratio.
TEST(ClusterLeverageTest, DegreesOfFreedomAreCappedAtTheLogsLessOne) {
  const std::vector<int> sizes = {26, 26, 6};
  const double spread[3] = {0.2, 2.5, 1.0};
  const double shift[3] = {-1.5, 1.8, 0.3};
  std::mt19937_64 rng(3);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd x = Design(sizes, &rng);
  int first = 0;
  for (int c = 0; c < 3; ++c) {
    x.block(first, 1, sizes[c], 1) *= spread[c];
    x.block(first, 2, sizes[c], 1).array() += shift[c];
    first += sizes[c];
  }
  Eigen::VectorXd y(x.rows());
  for (Eigen::Index k = 0; k < x.rows(); ++k) y[k] = 1.0 + x(k, 1) + normal(rng);
  const GroupScores g = Scores(x, y, sizes, Eigen::MatrixXd::Zero(3, 3), Eigen::VectorXd::Zero(3));
  const ClusterCovariance cr2 = EstimateClusterCovariance(g.series, {}, g.information);
  const Eigen::VectorXd dof = ClusterDegreesOfFreedom(cr2, (x.transpose() * x).inverse());
  // The intercept's ratio is above 2 (2.066), the others below it.
  const double raw = RowSpaceDegreesOfFreedom(x, sizes, 0);
  ASSERT_GT(raw, 2.05);
  EXPECT_EQ(dof[0], 2.0);
  for (int k = 1; k < 3; ++k) {
    const double below = RowSpaceDegreesOfFreedom(x, sizes, k);
    ASSERT_LT(below, 2.0) << k;
    EXPECT_NEAR(dof[k], below, 1e-9 * below) << k;
  }
}

// Two directions each one log's alone (the slope's in the first log, the third column's in
// the last): each log's share names only its own parameter, so the logs behind a flagged
// parameter are told apart.
TEST(ClusterLeverageTest, EachLogsLostDirectionsNameItsOwnParameters) {
  const std::vector<int> sizes = {30, 30, 30};
  std::mt19937_64 rng(5);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd x = Design(sizes, &rng);
  x.block(30, 1, 60, 1).setZero();
  x.block(0, 2, 60, 1).setZero();
  Eigen::VectorXd y(x.rows());
  for (Eigen::Index k = 0; k < x.rows(); ++k) y[k] = 1.0 + x(k, 1) - x(k, 2) + normal(rng);
  const GroupScores g = Scores(x, y, sizes, Eigen::MatrixXd::Zero(3, 3), Eigen::VectorXd::Zero(3));
  const ClusterCovariance cr2 = EstimateClusterCovariance(g.series, {}, g.information);
  ASSERT_EQ(cr2.not_estimable_logs, (std::vector<int>{0, 2}));
  ASSERT_EQ(cr2.not_estimable_share_by_log.size(), 2u);
  const Eigen::MatrixXd h = x.transpose() * x;
  const Eigen::MatrixXd a = h.inverse();
  EXPECT_NEAR(cr2.not_estimable_share_by_log[0][1], 1.0 / (h(1, 1) * a(1, 1)), 1e-9);
  EXPECT_LT(cr2.not_estimable_share_by_log[0][2], 1e-12);
  EXPECT_NEAR(cr2.not_estimable_share_by_log[1][2], 1.0 / (h(2, 2) * a(2, 2)), 1e-9);
  EXPECT_LT(cr2.not_estimable_share_by_log[1][1], 1e-12);
}

// The information must be one matrix per series, or none (a programming error otherwise).
TEST(ClusterLeverageTest, InformationOfTheWrongSizeThrows) {
  const Eigen::MatrixXd one = Eigen::MatrixXd::Ones(4, 2);
  const Eigen::MatrixXd h = Eigen::MatrixXd::Identity(2, 2);
  EXPECT_THROW(EstimateClusterCovariance({one, -one}, {}, {h}), std::invalid_argument);
  EXPECT_THROW(EstimateClusterCovariance({one, -one}, {}, {h, h, h}), std::invalid_argument);
  EXPECT_NO_THROW(EstimateClusterCovariance({one, -one}, {}, {h, h}));
  // None: the plain mean and CR1, whatever is asked.
  EXPECT_EQ(EstimateClusterCovariance({one, -one}).correction, ClusterCorrection::kCr1);
}

}  // namespace
}  // namespace ninatune::identification
