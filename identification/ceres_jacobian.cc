#include "identification/ceres_jacobian.h"

namespace ninatune::identification {

bool EvaluateResidualsAndJacobian(ceres::Problem* problem,
                                  const std::vector<double*>& parameter_blocks,
                                  const std::vector<ceres::ResidualBlockId>& residual_blocks,
                                  std::vector<double>* residuals,
                                  Eigen::SparseMatrix<double>* jacobian) {
  ceres::Problem::EvaluateOptions evaluate;
  evaluate.parameter_blocks = parameter_blocks;
  evaluate.residual_blocks = residual_blocks;
  ceres::CRSMatrix crs;
  if (!problem->Evaluate(evaluate, nullptr, residuals, nullptr, &crs)) return false;
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(crs.values.size());
  for (int row = 0; row < crs.num_rows; ++row) {
    for (int a = crs.rows[row]; a < crs.rows[row + 1]; ++a) {
      triplets.emplace_back(row, crs.cols[a], crs.values[a]);
    }
  }
  jacobian->resize(crs.num_rows, crs.num_cols);
  jacobian->setFromTriplets(triplets.begin(), triplets.end());
  return true;
}

std::function<bool(int, Eigen::MatrixXd*)> SparseQrCovariance(ceres::Problem* problem,
                                                              const double* z, int num_threads) {
  return [problem, z, num_threads](int nz, Eigen::MatrixXd* out) {
    ceres::Covariance::Options covariance_options;
    covariance_options.algorithm_type = ceres::SPARSE_QR;
    covariance_options.num_threads = num_threads;
    ceres::Covariance covariance(covariance_options);
    std::vector<std::pair<const double*, const double*>> blocks = {{z, z}};
    if (!covariance.Compute(blocks, problem)) return false;
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> c(nz, nz);
    covariance.GetCovarianceBlockInTangentSpace(z, z, c.data());
    *out = c;
    return true;
  };
}

}  // namespace ninatune::identification
