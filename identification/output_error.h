// Output error by multiple shooting (DESIGN.md section 6.4-6.5).
//
// Every log is cut into segments of `segment_duration` (default 0.2 s). Each segment s has
// its own initial state x_s (a Ceres parameter block, started from the filtered data and its
// central differences) and is simulated with RK4 from the measured motor torque (zero-order
// hold). Residuals of segment s, all in one block:
//   outputs      (y_k - y_hat_k) / sigma_c for every sample k of the segment and channel c
//                (q_load, q_motor and, when logged, tau_load; rigid axis: q);
//   continuity   (x_hat(end of s) - x_{s+1}) / sigma_join, sigma_join = 0.1 sigma_position
//                for the angles and 0.1 x 100/s x sigma_position for the velocities.
// The joins are soft on purpose: they absorb the small integration error of a fixed-step RK4
// at the friction sign changes (a stiffer velocity join, 10/s instead of 100/s, biased g_load
// and tau_c_motor by several sigma and broke the 95 % coverage test).
//
// Why 0.2 s and two stages. With 1 s segments the fit of a rig with motor Coulomb friction
// stalled after 50 iterations in a biased minimum (example 2 kg log: b_load 0.016 for 0.08,
// b_motor +9 %); with 0.2 s it converges in 6-9 iterations to the truth (every parameter
// within 0.6 %). The solve runs first on segments a quarter as long (0.05 s: each segment's
// map from start state to outputs is nearly linear, so even a +-50 % start converges), then
// on the full segments started from that solution (states reused where segments coincide).
//
// Decimation d (spec `output_error_decimation`, default 1): RK4 step d x the log period with
// the mean of the d held torques (the exact impulse; the timing inside the step is lost) and
// residuals at every d-th sample. Measured on a 60 s, 1 kHz log of the 2 kg example rig:
// d = 2 takes 1.6 s instead of 3.4 s; b_load moves by +1.5 % (1.3 sigma), the others by
// under 0.2 %, but J_motor, tau_c_motor and g_load by 3-7 of their (d = 1) sigma; d = 4
// biases b_load by -7 % and b_motor by +2 %. Use d > 1 only when time matters more than
// the last sigma (the 60 s benchmark uses d = 2).
//
// RK4 sub-steps (spec `shooting_substeps`, default auto). Inside the Coulomb band
// |qm_dot| < v_c the motor friction's slope tau_c / v_c over J_motor makes h lambda of one
// RK4 step large (30-60 at the axis 2 KUKA starts at 4 ms, reports/kuka/), far outside RK4's
// stability interval on the real axis (2.785): the shooting amplifies the state
// sensitivities there. Auto: n from StableSubsteps (shooting_model.h) at the start values,
// 1 wherever one step is stable (every log of the example rig, EMPS and the defect logs, so
// their results are unchanged) or where the start is not physical; n is fixed for the fit so
// the cost stays smooth; a spec's count is used as given; the work is bounded and announced
// before the fit (shooting_substeps.h); the validation uses the fit's n. On the KUKA logs
// (reports/kuka/README.md): the equation-error start of axis 2 A already has h lambda 44 at
// 4 ms, so auto picks 22 sub-steps and every residual evaluation costs about 22x; the
// KUKA specs hold `shooting_substeps: 1` so that their runs stay within run.sh's 600 s.
//
// The parameter block is z, with p = exp(z) for the positive parameters (every one but the
// sensor offset / force offset) and p = z for the offsets; bounds act on z; fixed
// parameters are held by a ceres::SubsetManifold. Autodiff (ceres::Jet) goes through
// models::FlexibleJointDerivative and the templated RK4 of shooting_model.h. Ceres stops
// when the cost moves by less than 1e-7 of itself (the cost is about N/2 in noise units, so
// that is far below the 0.5 a one-sigma change of a parameter costs).
//
// Noise levels sigma_c are estimated: first from the high-frequency part of every channel,
// then, after the solve, from the residual RMS; the problem is solved again unless the
// ratios of the noise levels moved by less than 10 % (only the ratios move the optimum; the
// covariance always uses the re-estimated levels, so the residuals it sees have unit variance).
// A robust loss (spec `loss`) acts per sample by iteratively reweighted least squares
// (a Ceres LossFunction would act on the whole segment block).
//
// Residual RMS (residual_rms_sigma): after the last solve (a failed one: at its start, which
// Ceres restores), the RMS of the raw output
// residuals (measured minus simulated; not the joins or priors, not a robust loss's weights)
// in units of the first-guess noise levels, the same yardstick for every fit of a log at one
// preprocessing (the levels follow the cut-off); sqrt(2 final_cost / N) is not, since after a
// re-solve the weights are the previous residual RMS, which pulls that quotient towards 1
// whatever the fit (a rig fit with k_s held at 0.35x its truth: 1.41 by the cost, 540 by
// this). identify rejects a fit above the spec's max_residual_rms (fit_gates.h). A solution
// whose segments do not simulate, or whose re-estimated noise levels are not finite, is a
// failed fit (never re-solved with such levels).
//
// Uncertainty: the marginal covariance of z (the shooting states are nuisance parameters)
// from ceres::Covariance (sparse QR) when the problem has at most
// `ceres_covariance_max_residuals` residuals, otherwise the identical quantity from the
// inverse of the Schur complement of J^T J (states by LDL^T, QR if D is ill-conditioned), mapped
// to the parameters by the delta method (sigma_p = p sigma_z for log parameters); 95 %
// intervals are exp(z +- 1.96 sigma_z) for log parameters (always positive) and
// p +- 1.96 sigma_p for offsets (and g_load under gravity_sign: any). Rank deficiency: the Schur complement is eigen-decomposed
// after scaling to unit diagonal; eigenvectors with eigenvalue below 1e-8 of the largest name
// the parameters that the data cannot separate, and those parameters get no interval.
// Coverage over 50 noisy 3 s replicates at 50 set points: 97.2 % (IdentificationUncertaintyTest);
// there the RMS sigma of b_load, k_s and k_d is 1.1-1.35x their RMS error (1.8-2.1x at one set
// point; why it is wider is unverified: perhaps the soft joins leave the velocities partly free).
//
// Non-white residuals (`uncertainty: hac`, the default; `white` gives the covariance above
// alone). The covariance above is the inverse information Schur^-1, right only when the
// output residuals are white with the estimated sigma; under model mismatch they are not
// (every real log). The default is the sandwich Schur^-1 S Schur^-1 (the z block of
// H^-1 S_full H^-1 with the states profiled out): S is the Newey-West (Bartlett) long-run
// covariance of the profile scores sum_c Jtilde_{k,c}^T r_{k,c} per instant k
// (identification/shooting_scores.h, identification/long_run_covariance.h; bandwidth by
// Andrews' AR(1) plug-in, lags within a log only), plus the information of the joins and of
// the priors, taken as pseudo-observations with their stated sigma. With white residuals it
// is the inverse information again (sigma_over_white 0.83-1.0 on model-exact logs); with
// correlated residuals it is wider (1.1-12x on the logs of
// reports/identification_uncertainty/). It measures the variance that correlated residuals
// add, not the bias of a model that lacks a term: see that report for what it covers.
// The delta method and the intervals are as above, from the sandwich; ParameterEstimate
// keeps the white sigma beside it (white_sigma).
//
// Scatter between recordings (`uncertainty: hac_and_logs`, the default; with one log it is
// `hac`). An unmodelled effect that is one draw per recording (a cogging torque the rig
// meets near one configuration, at a phase of its own in every log) moves the estimates by
// a different amount in every log, but within one log it is nearly constant and the shooting
// states absorb most of it: the HAC meat does not see it (reports/identification_uncertainty/).
// With C >= 2 estimation logs the fit also takes the cluster-robust meat over the logs,
// S_CR = sum_c d_c* d_c*^T (CR2, below; for equal logs C / (C - 1) sum_c (s_c - sbar)
// (s_c - sbar)^T) with s_c the sum of log c's profile scores, its output residuals' and its
// joins' (identification/shooting_scores.h,
// identification/long_run_covariance.h), sbar replaced by H_c H^-1 sum_c' s_c' (H_c log c's
// information over its output and join rows: with priors, an active bound or a fit short of
// convergence the totals sum to that common pull, not to zero, and it falls on each log in
// proportion to its information: so centred, it is no scatter). Per parameter the interval
// half-width (in z) is the wider of 1.96 sigma_HAC and t_{0.975, nu} sigma_logs, nu Bell and
// McCaffrey's degrees of freedom of that parameter's cluster variance (at most C - 1, fewer
// where one log's term is small, the others' centred terms then nearly opposite, one
// contrast; independent errors within a log assumed: long_run_covariance.h; identification/student_t.h: t is
// 12.7 at nu = 1, 4.30 at 2, 6.02 at 1.5), with
// t^2 sigma_logs^2 = t^2 V_CR + 1.96^2 V_priors: the priors' part is known, not estimated
// from C logs, so z for the known-variance part and t for the estimated one (a conservative
// Behrens-Fisher-type interval, as in Banerjee 1961); `sigma` is the half-width / 1.96. It
// covers scatter between recordings, not a bias that is the same in every recording (a
// missing friction term). Leverage (CR2, Bell and McCaffrey 2002; long_run_covariance.h): a
// log that carries most of the information pulls the fit towards itself and shrinks its own
// centred total, so each is corrected to (I - H_c H^-1)^{-1/2} (s_c - H_c H^-1 sum s) with H
// the logs' information sum_c H_c, and S_CR = sum_c of their outer products (for equal logs
// exactly the C / (C - 1) above; without it, CR1, logs of very different information
// under-covered). A direction that one log alone informs has no scatter the other logs could
// show: the meat leaves it out, and a parameter with more than 1 % of its variance in such
// directions keeps the same interval max(1.96 sigma_HAC, t sigma_logs) with sigma_logs over
// the remaining directions (bread S_CR2 bread is a valid between-log variance for them; in
// the linear model, theta2 informed by one of two logs of 30: coverage 98.6 %, against 88.7 %
// for the HAC interval alone); the plant file names it, its share and the log
// (logs_scatter_not_estimable), and identify prints a notice. The plant file records
// the correction (cluster_correction: cr2) and each log's information share
// (logs_information_share, one per log in the order of the logs, 0 for a log without
// samples).
//
// The covariance handed on (the plant file's, which tune and verify sample as N(p, Sigma))
// is the HAC one with its rows and columns scaled by the per-parameter widening, the HAC
// correlation kept: its 1-sigma is the 95 % half-width / 1.96, so a normal draw has the
// interval's 95 % width but not the Student-t's heavier tails, and it does not have the
// shape of the between-log scatter (of rank at most C - 1).
//
// The covariance step (Schur information, rank test, white and sandwich covariance,
// intervals) is identification/output_error_covariance.h; output_error.cc builds and solves the shooting problem in named
// steps: ShootingProblem (the parameter block z, the segments with their start states and
// the residuals of identification/output_error_residuals.h, the noise levels), its
// continuation (short segments, full segments, re-solves with re-estimated noise levels),
// then the covariance step on the last solve.
//
// Numerical outcomes (identification/numerical_outcome.h): a segment whose RK4 states or
// residuals are not finite returns false to Ceres (which rejects the trial step and shrinks
// its trust region); every such evaluation is counted in non_finite_evaluations, of
// residual_evaluations in all. Every Ceres solve is recorded (stage, termination,
// iterations, costs); the status is the last solve's, and a solve that Ceres ends without a
// usable solution (FAILURE: its residuals or Jacobian not evaluable at its start or at an
// accepted step, or its linear solver failing; Ceres then restores the solve's start) ends the
// fit as failed: no later stage starts from there (a re-solve weighted by the residuals of a
// diverged point "converges" at a cost near 0 whatever the fit). Rank deficiency of the Schur
// complement gives rank_deficiencies (and the not_separable text), except for a positive
// parameter held at
// zero: the fit drove it below 1e-6 of its start (or of its prior's scale) and the data alone
// cannot tell it from 0 (their white information on z = log p, with the others known, below
// 1.96^2); its z-column vanishes with p = exp(z), so the rank is lost to the parametrisation,
// not to the data: listed in at_zero (and, if it must be > 0, k_d, a rank deficiency). One
// the data pin far below its start is a value; an elimination that fails or a non-finite information sets covariance_failed.
//
// Priors (spec `prior: {mean, sigma}` or `prior: {median, factor}`): one residual (p - mean) /
// sigma, or (log p - log median) / log factor, per parameter with a prior, in every solve; the
// covariance is then the posterior one. The rank test runs twice: on the posterior
// information (its deficiencies are faults) and on the data's alone (with the priors'
// (dr/dz)^2 taken off the diagonal, PriorSpec::Slope); a direction the data do not see
// but the posterior does is listed in decided_by_prior, and so is a parameter whose data-only
// (marginal) information is below its prior's, i.e. whose posterior variance, in the
// covariance the intervals are made of (the sandwich by default), is above half the prior's
// (output_error_covariance.cc, ListPriorDominated; the message gives both).
//
// Thread safety: FitOutputError shares nothing between calls.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "identification/experiment_log.h"
#include "identification/numerical_outcome.h"
#include "identification/preprocessing.h"

namespace ninatune::identification {

struct OutputErrorOptions {
  double segment_duration = 0.2;  // s
  // g_load's sign (experiment_spec.h): kAny fits it linearly, as an offset.
  GravitySign gravity_sign = GravitySign::kNonNegative;
  // Output-error decimation d: RK4 step d x the log period, input = mean of the d held
  // torques of the step (exact impulse), residuals at every d-th sample. See the header.
  int decimation = 1;
  // ceres::Covariance (sparse QR of the whole Jacobian) up to this many residuals; above it
  // the same marginal covariance is taken from the Schur complement of J^T J (faster).
  std::size_t ceres_covariance_max_residuals = 50000;
  int max_iterations = 50;
  LossKind loss = LossKind::kNone;
  double loss_scale = 3.0;        // in noise sigmas
  int num_threads = 1;
  bool compute_covariance = true;
  // kHac: sandwich covariance with a Newey-West long-run covariance of the profile scores
  // (see the header); kHacAndLogs: that and, with two or more logs, the cluster-robust
  // sandwich over the logs (the wider per parameter); kWhite: the inverse information matrix
  // (white residuals assumed).
  UncertaintyMethod uncertainty = UncertaintyMethod::kHacAndLogs;
  // RK4 sub-steps per step (spec shooting_substeps): 0 chooses them from the start values
  // (StableSubsteps in shooting_model.h: 1 unless one RK4 step is unstable in the Coulomb
  // band), fixed for the whole fit.
  int substeps = 0;
  // The first guess of the noise levels (one per output channel, channel units; the
  // OutputErrorResult::channels order) instead of the filtered logs' high-frequency part:
  // the jackknife's fits (jackknife.h) take the whole fit's, whose logs they are parts of.
  // Empty: from the logs; otherwise one per channel (std::out_of_range when short), floored
  // at 1e-9 as the logs' are.
  std::vector<double> first_noise_sigma;
};

struct ParameterStart {
  double value = 0.0;
  bool fixed = false;
  std::optional<double> lower, upper;
  std::optional<PriorSpec> prior;  // a prior residual (MAP), experiment_spec.h
  // The value the start was raised from to the parameter's floor (an equation-error value
  // that is not positive, or not finite); empty when the start is not a floor.
  std::optional<double> below_floor;
};

enum class FitStatus { kConverged, kNoConvergence, kFailed };
const char* FitStatusName(FitStatus status);
// A recorded cost as printed: "{:.4g}", or "not evaluable" for NaN (a cost Ceres could not
// evaluate, SolveRecord).
std::string CostText(double cost);

struct ParameterEstimate {
  std::string name;
  double value = 0.0;
  double sigma = 0.0;        // 1-sigma; 0 for fixed, NaN for not identifiable
  double lower95 = 0.0, upper95 = 0.0;
  // The white-residual 1-sigma (inverse information), beside `sigma` when that is the HAC
  // one; NaN where sigma is.
  double white_sigma = 0.0;
  // kHacAndLogs with two or more logs (OutputErrorResult::logs > 0): the HAC 1-sigma and the
  // cluster-robust one over the logs (its priors' part scaled by 1.96 / t: see above);
  // `sigma` is then the wider interval's half-width / 1.96 (max(hac_sigma, t logs_sigma /
  // 1.96), t = logs_t_quantile below). NaN otherwise. For a parameter in
  // OutputErrorResult::logs_not_estimable logs_sigma leaves out the directions one log alone
  // informs (the HAC sigma covers those).
  double hac_sigma = std::nan("");
  double logs_sigma = std::nan("");
  // The cluster term's Bell-McCaffrey degrees of freedom and its t_{0.975} quantile (NaN as
  // logs_sigma).
  double logs_dof = std::nan("");
  double logs_t_quantile = std::nan("");
  bool fixed = false;
  bool identifiable = true;
  // The fit drove this positive parameter to zero and the data cannot tell it from 0 (held at
  // zero, see above): the data put it at its lower limit; it has no sigma (identifiable =
  // false) and the interval [0, inf).
  bool at_zero = false;
};

// One Ceres solve of the fit: which stage, how it ended, after how many iterations, and its
// cost at the start and the end under its own weights: the data's noise levels for the first
// two stages, the noise levels re-estimated from the previous solve's residuals for a
// re-solve (`reweighted`). Costs under different weights do not compare: a re-solve's weights
// pull its cost towards N/2 whatever the fit (output_error.h, residual_rms_sigma).
struct SolveRecord {
  std::string stage;  // "short segments", "full segments", "re-solve 1", ...
  FitStatus termination = FitStatus::kFailed;
  int iterations = 0;
  std::string message;  // Ceres's
  double initial_cost = std::nan(""), final_cost = std::nan("");  // NaN: not evaluable
  bool reweighted = false;
};

struct OutputErrorResult {
  FitStatus status = FitStatus::kFailed;
  // Ceres's message; for a failed fit, why it failed, then "Ceres: " and Ceres's message.
  std::string message;
  std::vector<ParameterEstimate> parameters;       // ParameterNames(kind) order
  std::vector<std::vector<double>> covariance;     // physical units; empty if not computed
  std::vector<std::vector<double>> correlation;
  std::vector<std::string> not_separable;          // e.g. "b_load, k_d (0.71 b_load - 0.70 k_d)"
  std::vector<RankDeficiency> rank_deficiencies;   // the same, structured
  std::vector<std::string> at_zero;                // parameters driven to zero (not faults)
  // Directions the data alone do not see (the same test as rank_deficiencies, on the
  // information matrix without the prior residuals) that a prior on one of their members
  // decides: not faults, the plant file lists them (not_identifiable).
  std::vector<RankDeficiency> decided_by_prior;
  // "ceres_sparse_qr", "schur_complement" or "not_computed".
  std::string covariance_method = "not_computed";
  // How the intervals were made (OutputErrorOptions::uncertainty) and, for kHac, the
  // Bartlett bandwidth (instants of the decimated log) and the mean AR(1) coefficient of
  // the score components that chose it.
  UncertaintyMethod uncertainty = UncertaintyMethod::kWhite;
  int hac_bandwidth = 0;
  double hac_score_rho = 0.0;
  // kHacAndLogs: the number of logs C of the cluster-robust meat and the Student-t quantile
  // t_{0.975, C - 1} at its most degrees of freedom (each parameter's own, at its
  // Bell-McCaffrey degrees of freedom: ParameterEstimate; 0 and 0 when the fit had one log:
  // kHac then), and
  // per log (those with samples, in order) its share of the information: the mean over the
  // free parameters of H_c,kk / H_kk, H_c the profile information of log c's output
  // residuals (1 / C each for equal logs; a share far from it: see the limit above).
  int logs = 0;
  double logs_t_quantile = 0.0;
  std::vector<double> logs_information_share;
  // kHacAndLogs with two or more logs: the cluster meat's leverage correction ("cr2"; "cr1"
  // without the logs' information), the parameters with more than 1 % of their variance in
  // directions that one log alone informs (their scatter there cannot be estimated: their
  // logs_sigma is the scatter over the other directions, still max'ed with the HAC one), that
  // share of each, and the logs (indices in the order of the logs) behind those directions.
  std::string logs_correction;
  std::vector<std::string> logs_not_estimable;
  std::vector<double> logs_not_estimable_share;
  std::vector<int> logs_holding_all;
  // The eigenvalues lambda of H Sigma (H the information with the priors, Sigma the
  // covariance the intervals use, both over the directions the data see), ascending: how
  // much wider than the white one the covariance is along each of H's principal directions
  // (all 1 for kWhite). The quasi-likelihood ratio 2 (cost(p) - cost(p_hat)) of a nearby p
  // is then distributed as sum_i lambda_i chi^2_1 (Rao and Scott's design effects; the
  // starts' test, multi_start.h). Empty when the covariance was not computed.
  std::vector<double> variance_inflation;
  bool covariance_failed = false;
  std::string covariance_message;                  // why, when it failed
  std::vector<SolveRecord> solves;
  long residual_evaluations = 0;                   // segment residual blocks evaluated
  long non_finite_evaluations = 0;                 // of which not finite (rejected)
  std::vector<std::string> channels;               // output channel names
  std::vector<bool> channel_logged;                // per channel: in every estimation log
  std::vector<double> channel_sigma;               // estimated noise, channel units
  // The first guess of the noise levels: the high-frequency part of every channel
  // (PreprocessedLog::noise_rms), fixed for the fit; the weights of the first solves.
  std::vector<double> data_noise_sigma;
  // The raw output residuals at the final solution (no join or prior residuals, no
  // robust loss weights): their number and their RMS in units of data_noise_sigma,
  // sqrt(sum_c sum_k (r_kc / data_noise_sigma_c)^2 / N). Of order 1 for a fit that explains
  // its log down to the sensor noise. It is the sqrt(2 cost / N) of a solve weighted by
  // those levels without joins or priors; a re-solve's weights are the previous residual
  // RMS, which pulls its sqrt(2 cost / N) towards 1 (1.41 on a rig fit at 540 here, 1.50-1.60
  // on KUKA fits at 178-192), so it is measured against the data's levels, the same for every
  // fit of one log at one preprocessing. Measured by one more evaluation of every segment
  // after the last solve (not counted in residual_evaluations); NaN when a segment does not
  // simulate there (the fit failed). Gated by the spec's max_residual_rms (fit_gates.h).
  std::size_t measurement_residuals = 0;
  double residual_rms_sigma = std::nan("");
  // Per channel, the RMS of those raw residuals (channel units; 0 for an unlogged channel).
  std::vector<double> residual_rms_channel;
  // Per channel, how many raw residuals that RMS is over (0 for an unlogged channel): with
  // it, the output part of the cost under any channel weights (multi_start.h).
  std::vector<double> residual_count_channel;
  // Per shooting state i, the sum over the joins of its squared continuity defect (state
  // units; NaN when a segment does not simulate), and its join's noise level
  // join_sigma_factor_i channel_sigma[join_sigma_channel_i] (the weight is its inverse). With them, the joins'
  // part of the cost under any channel weights (multi_start.h).
  std::vector<double> join_defect_squares;
  std::vector<int> join_sigma_channel;
  std::vector<double> join_sigma_factor;
  // residual_rms_sigma as the plant file records it (four decimals): what the gate compares
  // and its message prints, so that file, message and decision agree.
  double RecordedResidualRms() const { return std::round(residual_rms_sigma * 1e4) / 1e4; }
  // The first solve's start and the last solve's end, each under its own weights (SolveRecord:
  // they do not compare after a re-solve); NaN where Ceres could not evaluate them.
  double initial_cost = 0.0, final_cost = 0.0;
  int iterations = 0;
  int num_segments = 0;  // of the last solve (the short segments' when that one failed)
  int substeps = 1;             // RK4 sub-steps of each step (OutputErrorOptions::substeps)
  double step_stiffness = 0.0;  // h lambda of one step at the start (StiffestSlope)
  std::size_t num_residuals = 0;
  double solve_seconds = 0.0;
};

// `filtered`: the logs preprocessed without decimation (starts of the shooting states).
// `start`: one entry per parameter (ParameterNames order); a rig log without tau_load
// cannot see the sensor offset, which is then held fixed at its start.
OutputErrorResult FitOutputError(ModelKind kind, const std::vector<ExperimentLog>& logs,
                                 const std::vector<PreprocessedLog>& filtered,
                                 const KnownConstants& constants,
                                 const std::vector<ParameterStart>& start,
                                 const OutputErrorOptions& options);

}  // namespace ninatune::identification
