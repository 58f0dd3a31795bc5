// The covariance step of the output error (identification/output_error.h, "Uncertainty" and
// "Numerical outcomes"), apart from the shooting problem: from the Jacobian and residuals at
// the solution, the information of the free parameters with the shooting states eliminated
// (Schur complement: the LDL^T of the state block, or the QR of its unit-scaled columns when
// that block is too ill-conditioned for the normal equations), its rank test (not_separable,
// rank_deficiencies, at_zero, decided_by_prior), the white covariance (ceres::Covariance through a callback, or the
// pseudo-inverse of the Schur complement), the sandwich covariance (HAC; with two or more
// logs also the cluster-robust one over the logs), and the parameters' sigmas and 95 %
// intervals. No Ceres header here: the caller evaluates the problem.
//
// Thread safety: ComputeCovariance shares nothing between calls.
#pragma once

#include <Eigen/Dense>
#include <Eigen/Sparse>

#include <functional>
#include <string>
#include <vector>

#include "identification/experiment_spec.h"
#include "identification/output_error.h"
#include "identification/shooting_scores.h"

namespace ninatune::identification {

struct CovarianceStep {
  bool evaluated = false;  // the Jacobian at the solution was finite
  // Rows: every segment's residual block in order (`layout`), then the priors'; columns: the
  // free parameters (tangent space, ascending), then num_states x state_size states.
  Eigen::SparseMatrix<double> jacobian;
  std::vector<double> residuals;
  int num_states = 0;
  int state_size = 0;
  std::vector<ShootingBlockLayout> layout;
  std::size_t num_logs = 0;
  std::vector<std::string> names;     // every parameter, ParameterNames order
  std::vector<ParameterStart> start;  // fixed flags, priors, starts (for at_zero)
  std::vector<double> z;              // the solution, fit coordinates
  std::vector<double> values;         // the solution, physical
  std::vector<bool> is_log;           // p = exp(z)
  // The sign each parameter must have (ParameterTable): a kPositive one held at zero (driven
  // below 1e-6 of its start, the data blind to it) is a rank deficiency (not identifiable), a
  // kNonNegative one only at_zero.
  std::vector<ParameterSign> sign;
  // The marginal covariance of the free parameters by ceres::Covariance (sparse QR), or empty
  // (too many residuals): the pseudo-inverse of the Schur complement is used instead.
  std::function<bool(int free_parameters, Eigen::MatrixXd* covariance)> sparse_qr_covariance;
};

// Fills result's covariance, correlation, method, rank fields and the free parameters'
// sigma, white_sigma, intervals and identifiable/at_zero flags (`result->parameters` must hold
// every parameter's value already). A failure sets covariance_failed and its message and
// leaves the free parameters without intervals (NaN sigma, [-inf, inf]).
void ComputeCovariance(const CovarianceStep& step, UncertaintyMethod method, OutputErrorResult* result);

}  // namespace ninatune::identification
