// The Ceres side of the output error's covariance step (identification/output_error.h,
// identification/output_error_covariance.h): the residuals and the Jacobian of a solved
// problem as Eigen objects, and ceres::Covariance of one parameter block as a callback.
//
// Thread safety: each call uses only its problem (not shared between fits).
#pragma once

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <ceres/ceres.h>

#include <functional>
#include <vector>

namespace ninatune::identification {

// Evaluates `problem` at its current values: the residuals of `residual_blocks` (in order)
// and their Jacobian with respect to `parameter_blocks` (columns in order). False: Ceres
// could not evaluate it (the outputs are then not usable).
bool EvaluateResidualsAndJacobian(ceres::Problem* problem,
                                  const std::vector<double*>& parameter_blocks,
                                  const std::vector<ceres::ResidualBlockId>& residual_blocks,
                                  std::vector<double>* residuals,
                                  Eigen::SparseMatrix<double>* jacobian);

// ceres::Covariance (sparse QR of the whole Jacobian) of the block `z` in the tangent space
// of its manifold (the free coordinates, ascending), as the covariance step's callback
// (nz: the free coordinates). The ambient-space variant lifts through the manifold's
// Jacobian in matrices that libceres.a allocates with its own Eigen alignment settings and
// this binary may free with another's (AddressSanitizer: bad-free); nothing here needs the
// zero rows of the fixed coordinates. `problem` and `z` must outlive the callback.
std::function<bool(int nz, Eigen::MatrixXd* covariance)> SparseQrCovariance(
    ceres::Problem* problem, const double* z, int num_threads);

}  // namespace ninatune::identification
