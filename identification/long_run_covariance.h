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
// of C - 1 degrees of freedom: intervals from CR1 use the Student-t quantile at C - 1, those
// from CR2 (below) at Bell and McCaffrey's degrees of freedom (identification/student_t.h). Centred, with sbar replaced by H_c H^-1 sum_c' s_c' (H_c a
// series' information, H their sum) where the information is given: with priors, an active
// bound or a fit stopped short of convergence the totals sum to that common pull, not to
// zero, and log c's part of it is about H_c Delta (proportional to its information, not
// equal); uncentred, the pull counted as scatter (two copies of one log with a tight prior
// on k_s: its cluster sigma far above the HAC one instead of about zero), and centred on the
// plain mean it still did for logs of unequal information ((H_c - Hbar) Delta). The weights
// sum to one (the centred totals sum to zero) and are 1 / C for equal logs (the plain mean).
//
// Leverage (CR2, the default where the information is given). S_CR assumes the clusters
// carry comparable information. When they do not (one log much shorter or less exciting), a
// log that carries most of the information pulls the fit towards itself and its own centred
// total is shrunk: E[S_CR] falls short of S and t_{C-1} intervals under-cover (CR1: for C = 2
// and a share w of the information in one log, E[S_CR] = 4 w (1 - w) S when there is no
// effect between logs; in a linear model with a group offset 86.8 % for groups of 500/500/50
// samples, 82.8 % for 500/50, 81.0 % for 1000/1000/20, 94.0 % for equal groups). Bell and
// McCaffrey (2002) correct each cluster's residuals by (I - P_cc)^{-1/2}, P_cc = X_c (X^T
// X)^-1 X_c^T; in parameter space (X_c^T f(X_c A X_c^T) = f(X_c^T X_c A) X_c^T) that is
// d_c* = (I - H_c H^-1)^{-1/2} d_c = L (I - B_c)^{-1/2} L^-1 d_c, H = L L^T, B_c = L^-1 H_c L^-T
// (symmetric, eigenvalues in [0, 1]), and S_CR2 = sum_c d_c* d_c*^T (no C / (C - 1): for equal
// logs, B_c = I / C, it is exactly that factor). H is the logs' information sum_c H_c without
// the priors: centred as above, d_c = s_c - H_c H^-1 sum s is exactly the score of the fit
// without the priors (in a linear model the priors' pull and noise cancel), whose leverage is
// H_c H^-1; with it E[S_CR2] = sigma^2 H under homoskedastic errors, for any group sizes
// (ClusterLeverageTest; with the priors in H the correction would be smaller and fall
// short). H is taken on its range (unit-diagonal scaling, eigenvalues above 1e-10 of the
// largest): a direction no log informs has no scores either. An eigenvalue of B_c within 1e-6 of 1 is a direction in which
// log c holds all the logs' information: the other logs cannot show its scatter (d_c is zero
// there and the correction infinite); that direction is left out of the meat and reported
// (not_estimable_share: per parameter the share of its variance H^-1_kk in such directions,
// not_estimable_logs: the logs that hold them). Measured in the same linear model with t at
// C - 1: 87.8 % for 500/500/50, 90.0 % for 500/50, 83.8 % for 1000/1000/20, 94.0 % for equal
// groups: the meat's expectation is restored, the rest of the shortfall is the degrees of
// freedom; at Bell and McCaffrey's (ClusterDegreesOfFreedom, below) 96.0 %, 90.0 % (two
// groups: one either way), 94.8 %, 94.0 % (ClusterCovarianceTest).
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

// How each cluster's centred total is corrected for its leverage (see the header).
enum class ClusterCorrection {
  kCr2,  // (I - H_c H^-1)^{-1/2} d_c, Bell and McCaffrey; needs the clusters' information
  kCr1,  // C / (C - 1) sum d_c d_c^T, Liang and Zeger
};
const char* ClusterCorrectionName(ClusterCorrection correction);  // "cr2", "cr1"

struct ClusterCovariance {
  Eigen::MatrixXd meat;  // S_CR, p x p (zero with fewer than two clusters)
  int clusters = 0;      // C: the series with at least one instant
  // The correction applied: kCr2 only when it was asked for and the information was given.
  ClusterCorrection correction = ClusterCorrection::kCr1;
  // kCr2: per parameter the share of its variance H^-1_kk in directions whose scatter the
  // clusters cannot show (one cluster holds all their information: left out of the meat),
  // zero elsewhere (p; empty for kCr1); and the series indices of the clusters that hold them.
  Eigen::VectorXd not_estimable_share;
  std::vector<int> not_estimable_logs;
  // Per entry of not_estimable_logs: each parameter's share of its variance in that log's
  // lost directions (the logs behind a parameter flagged by not_estimable_share).
  std::vector<Eigen::VectorXd> not_estimable_share_by_log;
  // kCr2, for ClusterDegreesOfFreedom: per cluster its correction T_c (d_c* = T_c d_c) and
  // its information H_c, and H^+ (the logs' information's pseudo-inverse).
  std::vector<Eigen::MatrixXd> corrections;
  std::vector<Eigen::MatrixXd> cluster_information;
  Eigen::MatrixXd information_inverse;
};

// `series` as for EstimateLongRunCovariance; a cluster's total s_c is its column sum plus
// extra_totals[c] where given (a log's joins' scores: shooting_scores.h). `information`: per
// series its information H_c (p x p), the centring's weights and the leverage's; empty: the
// plain mean and kCr1 whatever `correction` asks; otherwise it must have one entry per series
// (std::invalid_argument). An empty series is no cluster.
ClusterCovariance EstimateClusterCovariance(const std::vector<Eigen::MatrixXd>& series,
                                            const std::vector<Eigen::VectorXd>& extra_totals = {},
                                            const std::vector<Eigen::MatrixXd>& information = {},
                                            ClusterCorrection correction = ClusterCorrection::kCr2);

// Per parameter k, the degrees of freedom of (bread S_CR2 bread)_kk by Bell and McCaffrey's
// (2002) Satterthwaite approximation under the working model of independent homoskedastic
// errors: (tr Q)^2 / tr Q^2 with Q_ce = delta_ce u_c^T H_c u_c - (H_c u_c)^T H^+ (H_e u_e),
// u_c = T_c^T bread e_k (the covariance of the clusters' terms u_c^T d_c, in parameter space
// alone), capped at C - 1 (the approximation can exceed it slightly for unequal clusters);
// C - 1 for equal logs. Fewer when one log's term is small: the others' centred terms are
// then nearly opposite (two big logs and a short one: about one contrast, 1.18). The working
// model assumes independent homoskedastic errors within a log; the output residuals are
// autocorrelated (HAC bandwidth about 14), so the degrees of freedom are approximate.
// C - 1 for kCr1.
Eigen::VectorXd ClusterDegreesOfFreedom(const ClusterCovariance& clusters,
                                        const Eigen::MatrixXd& bread);

// The sandwich bread * S * bread (bread = H^-1, symmetric), symmetrised.
Eigen::MatrixXd SandwichCovariance(const Eigen::MatrixXd& bread, const Eigen::MatrixXd& meat);

}  // namespace ninatune::identification
