// Heteroskedasticity- and autocorrelation-consistent (HAC) long-run covariance of score
// series, the "meat" of the sandwich covariance of a least-squares fit whose residuals are
// not white (identification/output_error.h, `uncertainty: hac`).
//
// A least-squares estimate theta = argmin 1/2 sum_k |r_k(theta)|^2 with Jacobian rows J_k has,
// to first order, Cov(theta) = H^-1 S H^-1 with H = sum_k J_k^T J_k and S the long-run
// covariance of the scores g_k = J_k^T r_k (k the time index, all residuals of one instant
// summed). With white unit-variance residuals S = H and the covariance is H^-1 (the "white"
// estimate); with correlated residuals (model mismatch: every real log) S is larger, and H^-1
// is too narrow.
//
// S is estimated by Newey and West (1987): S = G_0 + sum_{l=1}^{L} w_l (G_l + G_l^T),
// G_l = sum_k g_k g_{k-l}^T, with the Bartlett weights w_l = 1 - l / (L + 1) (positive semi-
// definite by construction). The bandwidth L comes from the data by Andrews' (1991) AR(1)
// plug-in for the Bartlett kernel: each score component a is fitted by an AR(1) (rho_a,
// innovation variance s_a^2), alpha = sum_a 4 rho_a^2 s_a^4 / ((1 - rho_a)^6 (1 + rho_a)^2) /
// sum_a s_a^4 / (1 - rho_a)^4, L = 1.1447 (alpha T)^(1/3), T the number of instants; rho is
// clipped to 0.99 and L to [0, T/2] (a bandwidth near T/2 says the series is too short for
// its correlation: the estimate is then a lower bound).
//
// Several series (one per log) are independent of each other: their G_l add, lags never cross
// a series boundary, and one bandwidth is chosen from all of them (the AR(1) fits pool the
// lag-0 and lag-1 products).
//
// Cluster-robust (over series). The long-run covariance above sees only the correlation
// within a series' bandwidth: an error that is one draw per series (a log's unmodelled
// effect at one phase, e.g. a cogging torque that the rig meets near one configuration)
// looks like a constant to it, and the shooting states absorb most of it. With C >= 2
// independent series (logs) whose scores have the same expectation, the meat is estimated
// from the series' totals s_c = sum_k g_{c,k} instead: S_CR = C / (C - 1) sum_c (s_c - sbar)
// (s_c - sbar)^T, sbar their mean (Liang and Zeger 1986, with the usual small-sample
// factor), which holds every correlation inside a series whatever its length, at the price
// of C - 1 degrees of freedom: intervals from it use the Student-t quantile at C - 1
// (identification/student_t.h). Centred, with sbar replaced by H_c H^-1 sum_c' s_c' (H_c a
// series' information, H their sum) where the information is given: with priors, an active
// bound or a fit stopped short of convergence the totals sum to that common pull, not to
// zero, and log c's part of it is about H_c Delta (proportional to its information, not
// equal); uncentred, the pull counted as scatter (two copies of one log with a tight prior
// on k_s: its cluster sigma far above the HAC one instead of about zero), and centred on the
// plain mean it still did for logs of unequal information ((H_c - Hbar) Delta). The weights
// sum to one (the centred totals sum to zero) and are 1 / C for equal logs (the plain mean).
//
// Limit (CR1): S_CR assumes the clusters carry comparable information. When they do not
// (one log much shorter or less exciting), E[S_CR] falls short of S and t_{C-1} intervals
// under-cover. For C = 2 and a share w of the information in one log, E[S_CR] = 4 w (1 - w)
// S when there is no effect between logs (each log's score variance proportional to its
// information); with a dominant offset per log it is 8 w^2 (1 - w)^2 / (w^2 + (1 - w)^2) S.
// In a linear model with a group offset: 86.8 % for groups of 500/500/50 samples, 82.8 % for
// 500/50, 81.0 % for 1000/1000/20 (94.0 % for equal groups; ClusterCovarianceTest). No
// leverage adjustment (CR2) is made; the plant file records each log's information share
// (output_error.h).
//
// Thread safety: pure functions.
#pragma once

#include <Eigen/Dense>

#include <optional>
#include <vector>

namespace ninatune::identification {

struct LongRunCovarianceOptions {
  // Lags of the Bartlett kernel; absent: Andrews' AR(1) plug-in (see the header).
  std::optional<int> bandwidth;
  double max_rho = 0.99;
};

struct LongRunCovariance {
  Eigen::MatrixXd meat;  // S, p x p
  int bandwidth = 0;     // L, in instants
  double mean_rho = 0.0;  // the score components' AR(1) coefficients, averaged (a diagnostic)
};

// `series`: one matrix per independent series, rows the instants in time order, columns the p
// score components. Every matrix must have the same number of columns.
LongRunCovariance EstimateLongRunCovariance(const std::vector<Eigen::MatrixXd>& series,
                                            const LongRunCovarianceOptions& options = {});

struct ClusterCovariance {
  Eigen::MatrixXd meat;  // S_CR, p x p (zero with fewer than two clusters)
  int clusters = 0;      // C: the series with at least one instant
};

// `series` as for EstimateLongRunCovariance; a cluster's total s_c is its column sum plus
// extra_totals[c] where given (a log's joins' scores: shooting_scores.h). `information`: per
// series its information H_c (p x p), the centring's weights; empty: the plain mean. An empty
// series is no cluster.
ClusterCovariance EstimateClusterCovariance(const std::vector<Eigen::MatrixXd>& series,
                                            const std::vector<Eigen::VectorXd>& extra_totals = {},
                                            const std::vector<Eigen::MatrixXd>& information = {});

// The sandwich bread * S * bread (bread = H^-1, symmetric), symmetrised.
Eigen::MatrixXd SandwichCovariance(const Eigen::MatrixXd& bread, const Eigen::MatrixXd& meat);

}  // namespace ninatune::identification
