// Each log's profile information of ShootingScoreSeries (identification/shooting_scores.h)
// against its definition on a small shooting Jacobian: per log the sum of Jtilde^T Jtilde
// over that log's output and join rows, and over every log (plus the prior rows the scores
// ignore) the Schur complement of J^T J, the full problem's information in the parameters.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "identification/shooting_scores.h"

namespace ninatune::identification {
namespace {

constexpr int kParameters = 3;
constexpr int kStateSize = 2;

struct Problem {
  std::vector<ShootingBlockLayout> blocks;
  Eigen::MatrixXd jacobian;  // dense: segment rows in block order, then one prior row
  std::vector<int> log_of_row;  // -1 for the prior row
  std::vector<double> residuals;
};

// Segments per log (`segments[l]` of them, each `steps` x 2 outputs and 2 join rows coupling
// it to its successor's states), random entries; the last row a prior on parameter 0.
Problem RandomProblem(const std::vector<int>& segments, int steps, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal;
  Problem p;
  int total_segments = 0;
  for (std::size_t l = 0; l < segments.size(); ++l) {
    for (int s = 0; s < segments[l]; ++s) {
      p.blocks.push_back({l, s * steps, steps, 2, s + 1 < segments[l] ? 2 : 0});
      ++total_segments;
    }
  }
  int rows = 1;
  for (const ShootingBlockLayout& b : p.blocks) rows += b.steps * b.channels + b.continuity;
  p.jacobian = Eigen::MatrixXd::Zero(rows, kParameters + kStateSize * total_segments);
  int row = 0;
  for (int seg = 0; seg < total_segments; ++seg) {
    const ShootingBlockLayout& b = p.blocks[seg];
    const int own = kParameters + kStateSize * seg;
    for (int k = 0; k < b.steps * b.channels + b.continuity; ++k, ++row) {
      for (int a = 0; a < kParameters; ++a) p.jacobian(row, a) = normal(rng);
      for (int a = 0; a < kStateSize; ++a) p.jacobian(row, own + a) = normal(rng);
      if (k >= b.steps * b.channels) {  // a join: the successor's start state too
        for (int a = 0; a < kStateSize; ++a) p.jacobian(row, own + kStateSize + a) = normal(rng);
      }
      p.log_of_row.push_back(static_cast<int>(b.log));
      p.residuals.push_back(normal(rng));
    }
  }
  p.jacobian(row, 0) = 3.0;  // the prior
  p.log_of_row.push_back(-1);
  p.residuals.push_back(normal(rng));
  return p;
}

TEST(ShootingScoresTest, EachLogsInformationIsItsRowsAndTheyAddToTheSchurComplement) {
  const Problem p = RandomProblem({3, 2}, 4, 13);
  const Eigen::MatrixXd jz = p.jacobian.leftCols(kParameters);
  const Eigen::MatrixXd jx = p.jacobian.rightCols(p.jacobian.cols() - kParameters);
  const Eigen::MatrixXd d = jx.transpose() * jx;
  const Eigen::MatrixXd b = jz.transpose() * jx;
  const Eigen::MatrixXd projection = d.ldlt().solve(b.transpose());  // D^-1 B^T
  const ShootingScores scores = ShootingScoreSeries(p.jacobian.sparseView(), p.residuals,
                                                    projection, kParameters, p.blocks, 2);
  ASSERT_EQ(scores.information.size(), 2u);
  const Eigen::MatrixXd jtilde = jz - jx * projection;
  std::vector<Eigen::MatrixXd> expected(2, Eigen::MatrixXd::Zero(kParameters, kParameters));
  for (Eigen::Index r = 0; r < jtilde.rows(); ++r) {
    if (p.log_of_row[r] < 0) continue;
    expected[p.log_of_row[r]] += jtilde.row(r).transpose() * jtilde.row(r);
  }
  for (int l = 0; l < 2; ++l) {
    EXPECT_LT((scores.information[l] - expected[l]).norm(), 1e-10 * expected[l].norm()) << l;
  }
  const Eigen::MatrixXd schur = jz.transpose() * jz - b * projection;
  const Eigen::MatrixXd prior = jz.bottomRows(1).transpose() * jz.bottomRows(1);
  const Eigen::MatrixXd sum = scores.information[0] + scores.information[1] + prior;
  EXPECT_LT((sum - schur).norm(), 1e-10 * schur.norm());
  // The log of three segments holds about three fifths of the information.
  EXPECT_GT(scores.information[0].trace(), 1.2 * scores.information[1].trace());
}

// With one log no cluster meat is made, and its information is not computed.
TEST(ShootingScoresTest, OneLogHasNoPerLogInformation) {
  const Problem p = RandomProblem({2}, 3, 17);
  const Eigen::MatrixXd jx = p.jacobian.rightCols(p.jacobian.cols() - kParameters);
  const Eigen::MatrixXd projection =
      (jx.transpose() * jx).ldlt().solve((p.jacobian.leftCols(kParameters).transpose() * jx).transpose());
  const ShootingScores scores = ShootingScoreSeries(p.jacobian.sparseView(), p.residuals,
                                                    projection, kParameters, p.blocks, 1);
  EXPECT_TRUE(scores.information.empty());
  ASSERT_EQ(scores.series.size(), 1u);
  EXPECT_EQ(scores.series[0].rows(), 6);
}

}  // namespace
}  // namespace ninatune::identification
