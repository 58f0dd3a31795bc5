// Several starts of the output error (`identification.starts: {count, factor, seed}`,
// experiment_spec.h StartsSpec), and the intervals over the minima the data cannot tell apart.
//
// Why: under model mismatch the shooting cost of a real log has several minima that pass
// every gate (reports/kuka/README.md: KUKA axis 2 B from two starts, k_s 3.6e5 and 4e6, each
// with a local 95 % interval that excludes the other). The local interval describes one
// minimum; a second minimum the data do not reject is a parameter vector the interval should
// hold.
//
// The starts: start 0 is the usual one (identify.cc OutputErrorStart); start i >= 1 draws
// every free positive parameter log-uniformly within `factor` of its usual start (within its
// bounds and above its floor), and a free parameter of either sign that the table marks
// drawn_signed (g_load under gravity_sign: any) uniformly within (factor - 1) |start| of its
// start, so of either sign for a factor above 2 (within its bounds); the offsets, the fixed
// parameters and the priors are kept.
// Each start is fitted and validated as the one fit is (with the shooting sub-steps of start
// 0, so that every fit is of the same problem), `--threads` of them at a time.
//
// The decision:
// - a start passes when its fit is a plant: no fault of any kind (validation gates
//   included);
// - F(p; sigma) is a fit's cost at channel noise levels sigma: its output residuals, its
//   joins (the shooting states' continuity defects: not small on a real log, where the
//   states absorb model error) and its priors, at the final solution (least squares:
//   starts are refused with a robust loss, whose IRLS weights the information carries);
// - the best is the passing start of the lowest F at the data's noise levels (the same
//   weights for every start: OutputErrorResult::data_noise_sigma), then, until it stays, the
//   passing start of the lowest F at the best's own final weights (its channel sigma: the
//   weights its information H and its covariance were made with), so that the best is the
//   lowest of the starts at the cost it is tested on (at most one pass per start; it is a
//   stationary point of that cost only as far as the fit's re-solve rule makes it one: the
//   re-solve at the re-estimated levels is skipped when their ratios moved by less than
//   10 %, output_error.cc); and where an earlier
//   start reached the best's own minimum (below), that start is the best, so that more
//   starts that find the same minimum give the plant of fewer;
// - against the best, each passing start j gets the quasi-likelihood ratio
//   QLR_j = 2 (F(p_j) - F(p_best)) at the best's final weights, each start's cost at its
//   own solution (states and parameters not re-minimised at those weights: a QLR no smaller
//   than the re-minimised one, so the test rejects rather more than the exact one). Under the best fit's
//   covariance QLR ~ sum_k lambda_k chi^2_1, lambda the eigenvalues of H Sigma
//   (OutputErrorResult::variance_inflation: 1 for white residuals, larger with correlated
//   ones). Satterthwaite's two-moment match (Rao and Scott's second-order correction):
//   QLR / c ~ chi^2_nu with c = sum lambda^2 / sum lambda, nu = (sum lambda)^2 / sum lambda^2.
//   Start j is in the 95 % set when QLR_j / c <= chi^2_{0.95, nu} (a joint test of the whole
//   parameter vector);
// - a start is at the best's own minimum (reached again, within the solver's tolerance) when
//   its parameters lie within the best's one-sigma ellipsoid: d^T R^+ d <= 1, d the
//   difference over the free parameters with a finite sigma in units of their sigmas, R the
//   best's covariance of them scaled to unit diagonal (a correlation matrix) and R^+ its
//   pseudo-inverse (eigenvalues below 1e-12 of the largest dropped: a direction of zero
//   variance there is one the data do not see, output_error.h, and a move along it does not
//   count); without a covariance, every such parameter within 0.1 of its sigma;
// - every interval of the best is widened to the hull of the intervals (and values) of the
//   other starts in the set, those at its own minimum left out; its sigma is scaled by the
//   widening of the interval's wider side from the value (WidenInterval: in log p for a
//   log-scaled parameter, whose interval is exp(z +- 1.96 sigma_z); an end at or below 0 for
//   a log-scaled one measures no side; no factor when neither side had a width), and so are
//   its row and column of the covariance (the correlation kept). A parameter without a finite interval in some
//   start of the set contributes that start's value only. The widened interval is the hull
//   of marginal 95 % intervals of minima a joint test keeps: neither a marginal nor a
//   simultaneous 95 % interval; the plant file and the console name every widened one.
//
// It is the asymptotic test of a quadratic cost around the best minimum: far from it, where
// the cost is not quadratic, it is an approximation, and the set holds only the minima the
// starts found (more starts, more minima: the result depends on count and seed). With
// hac_and_logs the covariance carries the per-parameter t / 1.96 widening, which the lambdas
// then include (conservative). The shooting sub-steps are start 0's, so a draw much stiffer
// than it can fail where its own sub-steps would not. With no passing start the result is
// start 0's (its faults). Memory: each start's result (without the preprocessed logs) is
// kept until the decision, about the size of its validation trajectories.
//
// Thread safety: pure functions, but ForEachStart, which runs its callback on several
// threads at once.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "identification/experiment_spec.h"
#include "identification/numerical_outcome.h"
#include "identification/output_error.h"

namespace ninatune::identification {

// One start's fit as the decision sees it.
struct StartOutcome {
  bool passed = false;   // a plant: no fault
  std::string outcome;   // "plant", or the kind of its first fault
  std::vector<ParameterEstimate> parameters;
  std::vector<double> residual_rms_channel, residual_count_channel;  // output_error.h
  std::vector<double> join_defect_squares;                            // output_error.h
  std::vector<int> join_sigma_channel;
  std::vector<double> join_sigma_factor;
  std::vector<double> channel_sigma;     // its final weights' noise levels
  std::vector<double> data_noise_sigma;  // the data's (the same for every start)
  std::vector<double> variance_inflation;
  std::vector<std::vector<double>> covariance;  // OutputErrorResult::covariance
};

struct StartRecord {
  int start = 0;
  std::string outcome;
  // The cost at the data's noise levels (where the choice of the best begins; the best is
  // then the lowest at its own weights, which need not be the lowest objective).
  double objective = 0.0;
  double statistic = 0.0;  // QLR / c against the best (0 for the best; NaN: did not pass)
  bool in_set = false;
  bool same_as_best = false;  // within the best's one-sigma ellipsoid (see above)
};

struct StartsDecision {
  int best = -1;  // the start whose fit is the result; -1: none passed
  double scale = 0.0, dof = 0.0, threshold = 0.0;  // c, nu, chi^2_{0.95, nu}
  std::vector<StartRecord> records;                // one per start, in order
  // The parameters whose interval the set widened, their hull and the sigma's factor.
  std::vector<std::string> widened;
  std::vector<double> widened_lower, widened_upper, widening;
};

// A start's outcome from its fit's faults (none: "plant"), estimates and output error.
StartOutcome OutcomeOf(const std::vector<IdentificationFault>& faults,
                       const std::vector<ParameterEstimate>& parameters, const OutputErrorResult& fit);

// Calls fit(i) for every i < count, `threads` at a time (0: one per core; std::thread, not
// OpenMP: the identification library is compiled without it, so that Eigen's products stay
// single-threaded and bit-identical whatever the count), and prints "identify: start i of
// count: <what fit returned>" to stderr as each ends. Rethrows the first exception (by i)
// once all have ended.
// `what` names the unit in that line ("start", "jackknife fit").
void ForEachStart(std::size_t count, int threads, const std::function<const char*(std::size_t)>& fit,
                  const char* what = "start");

// Start 0 is `base`; starts 1 .. count - 1 as above, from spec.seed (the same draws on every
// machine: a 64-bit Mersenne twister's top 53 bits).
std::vector<std::vector<ParameterStart>> DrawStarts(const std::vector<ParameterStart>& base,
                                                    const std::vector<ParameterInfo>& table,
                                                    const StartsSpec& spec);

// The fit's cost at noise levels `sigma`: 1/2 sum_c n_c rms_c^2 / sigma_c^2 over the channels
// with residuals, the joins' 1/2 sum_i D_i / (f_i sigma_{c_i})^2 (OutputErrorResult::
// join_defect_squares), and 1/2 the squared residuals of `start`'s priors at the fit's values.
double CostAtNoiseLevels(const StartOutcome& s, const std::vector<double>& sigma,
                         const std::vector<ParameterStart>& start);

// Satterthwaite's c and nu of sum_k lambda_k chi^2_1 (positive lambdas; c = 1, nu = the count
// when all are 1). std::invalid_argument for an empty list or a lambda that is not finite and > 0.
struct Satterthwaite {
  double scale = 1.0;
  double dof = 0.0;
};
Satterthwaite SatterthwaiteOf(const std::vector<double>& lambda);

// The best start, each start's statistic and whether it is in the 95 % set. `start`: the
// priors (those of every start).
StartsDecision DecideStarts(const std::vector<StartOutcome>& outcomes,
                            const std::vector<ParameterStart>& start);

// Widens e's interval (index k) to the hull of it and [lower, upper], and its sigma by the
// factor of the interval's wider side from the value, after over before (in z: log p for a
// log-scaled parameter, where an end at or below 0 measures no side; none when no side had
// a width), or so that sigma is at least `min_sigma` (a sigma of 0 stays 0), at least 1; so
// row and column k of the
// covariance (physical units; may be empty). The wider side, not each side on its own: after
// a one-sided widening (which scaled sigma to that side) a second one does not compound.
// Returns the factor.
double WidenInterval(double lower, double upper, bool log_scaled, std::size_t k, ParameterEstimate* e,
                     std::vector<std::vector<double>>* covariance, double min_sigma = 0.0);

// Widens `best`'s intervals (and sigma, and the covariance's rows and columns, physical units,
// ParameterNames order; may be empty) to the hull over the starts in the set; records them in
// `decision`. `table`: which parameters are log-scaled (their factor is taken in log p).
void WidenToStartSet(const std::vector<StartOutcome>& outcomes, const std::vector<ParameterInfo>& table,
                     StartsDecision* decision,
                     std::vector<ParameterEstimate>* best,
                     std::vector<std::vector<double>>* covariance);

}  // namespace ninatune::identification
