#include "identification/shooting_scores.h"

#include <algorithm>

namespace ninatune::identification {

ShootingScores ShootingScoreSeries(const Eigen::SparseMatrix<double>& jacobian,
                                   const std::vector<double>& residuals,
                                   const Eigen::MatrixXd& state_projection, int num_parameters,
                                   const std::vector<ShootingBlockLayout>& blocks,
                                   std::size_t num_logs) {
  const int nz = num_parameters;
  const Eigen::Index cols = jacobian.cols();
  Eigen::MatrixXd projected = Eigen::MatrixXd(jacobian.leftCols(nz));
  if (cols > nz && state_projection.size() > 0) {
    projected.noalias() -= jacobian.rightCols(cols - nz) * state_projection;
  }
  std::vector<int> instants(num_logs, 0);
  for (const ShootingBlockLayout& b : blocks) {
    instants[b.log] = std::max(instants[b.log], b.first_instant + b.steps);
  }
  ShootingScores out;
  out.series.resize(num_logs);
  out.join_information = Eigen::MatrixXd::Zero(nz, nz);
  out.join_totals.assign(num_logs, Eigen::VectorXd::Zero(nz));
  out.information_diagonal.assign(num_logs, Eigen::VectorXd::Zero(nz));
  // Each log's whole information weighs the cluster meat over logs alone (two or more logs).
  const bool per_log_information = num_logs >= 2;
  if (per_log_information) out.information.assign(num_logs, Eigen::MatrixXd::Zero(nz, nz));
  for (std::size_t l = 0; l < num_logs; ++l) out.series[l] = Eigen::MatrixXd::Zero(instants[l], nz);
  Eigen::Index row = 0;
  for (const ShootingBlockLayout& b : blocks) {
    Eigen::MatrixXd& s = out.series[b.log];
    Eigen::VectorXd& information = out.information_diagonal[b.log];
    for (int k = 0; k < b.steps; ++k) {
      for (int c = 0; c < b.channels; ++c, ++row) {
        s.row(b.first_instant + k) += residuals[static_cast<std::size_t>(row)] * projected.row(row);
        information += projected.row(row).transpose().cwiseAbs2();
        if (per_log_information) {
          out.information[b.log].noalias() += projected.row(row).transpose() * projected.row(row);
        }
      }
    }
    for (int i = 0; i < b.continuity; ++i, ++row) {
      out.join_information.noalias() += projected.row(row).transpose() * projected.row(row);
      if (per_log_information) {
        out.information[b.log].noalias() += projected.row(row).transpose() * projected.row(row);
      }
      out.join_totals[b.log] +=
          residuals[static_cast<std::size_t>(row)] * projected.row(row).transpose();
    }
  }
  return out;
}

}  // namespace ninatune::identification
