// The score series of a multiple-shooting fit for the sandwich covariance
// (identification/long_run_covariance.h): per log, one row per instant (decimated sample) and
// one column per free parameter, row k = sum over the residuals i of instant k of
// Jtilde_i^T r_i, where Jtilde = J_z - J_x D^-1 B^T is the parameter Jacobian with the
// shooting states projected out (D = J_x^T J_x, B = J_z^T J_x): the profile score of the
// parameters, whose sum over instants has covariance S in Cov(z) = Schur^-1 S Schur^-1 (the
// z block of the full sandwich H^-1 S_full H^-1).
//
// The continuity (join) residuals are not data: they are soft constraints whose scale
// (0.1 noise sigma) stands for the model's integration error at the joins. They are left out
// of the series and returned as their information sum Jtilde_j^T Jtilde_j instead: the
// caller adds it to the long-run covariance, as a prior's, so that with white output
// residuals the sandwich is the inverse information (the white estimate) and only
// correlation of the output residuals widens it. (Taken as exact constraints instead, the
// joins make the sandwich narrower than the white estimate by up to 0.7 on a model-exact log,
// and the truth then falls outside for k_s and q_load_offset on every seed: the RK4 and join
// bias the white intervals hide.)
//
// For the cluster-robust meat over logs (long_run_covariance.h) the joins' scores are also
// summed per log (join_totals): a log's total score is its output residuals' plus its
// joins'. At the solution the totals over all logs sum to minus the priors' gradient (and an
// active bound's or an unconverged fit's residual gradient), a pull that falls on the logs in
// proportion to their information (log c's part about H_c Delta); the cluster meat centres
// each total on its information's share of the sum, so it sees how the logs differ, not
// that pull. (The output residuals' totals alone carry the joins' systematic pull, the same
// in every log: two copies of one log then looked like scatter, sigma_logs up to 2.1
// sigma_hac.) information_diagonal is per log the diagonal of Jtilde^T Jtilde over its
// output rows (each log's share of the information, output_error.h); information is per log
// the whole Jtilde^T Jtilde over its output and join rows (the centring's weights and the
// leverage of the cluster meat's CR2 correction), computed for two or more logs only (empty
// for one: the cluster meat needs two).
//
// Thread safety: pure function.
#pragma once

#include <Eigen/Dense>
#include <Eigen/Sparse>

#include <cstddef>
#include <vector>

namespace ninatune::identification {

// The rows of one segment's residual block, in the order the block writes them: `steps` x
// `channels` output residuals (instant-major), then `continuity` join residuals.
struct ShootingBlockLayout {
  std::size_t log = 0;
  int first_instant = 0;
  int steps = 0;
  int channels = 0;
  int continuity = 0;
};

// `jacobian`: every segment block's rows in `blocks` order (further rows, e.g. priors, are
// ignored), its first `num_parameters` columns the free parameters, the rest the states.
// `state_projection`: D^-1 B^T (states x num_parameters); empty when there are no states.
struct ShootingScores {
  std::vector<Eigen::MatrixXd> series;  // per log: instants x num_parameters
  Eigen::MatrixXd join_information;     // sum of Jtilde^T Jtilde over the join rows
  std::vector<Eigen::VectorXd> join_totals;  // per log: sum of Jtilde^T r over its join rows
  std::vector<Eigen::VectorXd> information_diagonal;  // per log: diag Jtilde^T Jtilde, outputs
  std::vector<Eigen::MatrixXd> information;  // per log: Jtilde^T Jtilde, outputs and joins
                                             // (empty with one log)
};
ShootingScores ShootingScoreSeries(const Eigen::SparseMatrix<double>& jacobian,
                                   const std::vector<double>& residuals,
                                   const Eigen::MatrixXd& state_projection, int num_parameters,
                                   const std::vector<ShootingBlockLayout>& blocks,
                                   std::size_t num_logs);

}  // namespace ninatune::identification
