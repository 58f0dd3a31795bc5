// The delete-one-block jackknife of the output error (spec `jackknife: {blocks: K}`,
// experiment_spec.h JackknifeSpec): intervals that hold when the log's own segments disagree.
//
// Why: the local intervals (white, HAC, over logs: output_error.h) linearise the cost at one
// minimum and take the residuals as one stationary process. Under model mismatch that
// changes along the log (an axis whose inertia and gravity follow the pose of five others)
// the minimum itself moves with the part of the log it is fitted to: the first and the second
// 5 s of the KUKA axis 2 B recording put k_s at 1.4e7 and 4.4e5, while the whole log's HAC
// interval is [1.97e5, 5.30e5] (reports/kuka/README.md, "The jackknife over the log's blocks").
// No local interval can see a move of that size; refitting without part of the log can.
//
// The method: the estimation logs, end to end in their order, are cut into K blocks of equal
// sample count (KeptRanges). Fit j repeats the output error without block j: a log it falls
// in becomes the part before and the part after it, each a log of its own (its own shooting
// segments; no join across the gap), a part shorter than one shooting segment left out; the
// other logs are kept whole. The blocks are of equal sample count, not of equal time, when
// the logs' sample times differ. With several logs a block may span two of them, and the
// jackknife then also sees how the logs differ (as the cluster term over the logs does,
// output_error.h, but through refits rather than a linearisation). Every fit j starts at
// the estimates (a parameter the fit drove to zero at its floor), with the same channels (one
// the fit did not use stays out), fixed parameters, sub-steps, spec and noise-level rule as
// the fit itself (its first-guess noise levels the fit's own:
// OutputErrorOptions::first_noise_sigma), without its covariance. In z
// (log p for a log-scaled parameter, p for an offset), with z_(j) fit j's value and z_hat the
// whole log's estimate, the jackknife variance is
//   v = (K - 1) / K sum_j (z_(j) - z_hat)^2
// (the grouped jackknife of dependent data, blocks long against the residuals' correlation;
// about z_hat rather than about the fits' mean z_.: their sum of squares is larger by
// K (z_. - z_hat)^2, so that fits that all move one way, the nonlinear bias the mean form
// leaves out, widen it too: with K = 2 two fits that agree with each other 2.5 sigma from
// z_hat gave an interval that held neither), and the jackknife interval
// z_hat +- t_{0.975, K - 1} sqrt(v). Where a fit drove a positive parameter to zero (below 1e-6 of the
// estimate, where log p says nothing of it), its jackknife is taken in p instead: the lower
// end clipped at 0, and its sigma at least the jackknife's half-width / 1.96 in p (so that
// the plant's sigma carries the spread that the clipped side cannot show). Each free parameter with an interval gets the hull of its own
// interval and the jackknife's; its sigma (and its row and column of the covariance) is
// scaled by the widening (multi_start.h WidenInterval: the wider side, in log p for a
// log-scaled one, so that after the starts' widening it does not compound), and the
// plant file and the console name every widened one. The interval is never narrower than the
// local one: the jackknife is a second, nonlinear estimate of the same variance, and its
// own K - 1 degrees of freedom make it noisy (t_{0.975, 4} = 2.78 for K = 5).
//
// What it covers: estimates that move with the part of the log they are fitted to, also
// across minima. What it does not: a bias that is the same in every block (a friction term
// the model lacks entirely). The blocks are exchangeable only as far as the log's excitation
// is similar along it; a block that alone excites a parameter makes that parameter's fit
// without it poor, and its jackknife interval wide (correctly: the rest of the log does not
// show it).
//
// A fit without a block that does not converge (or does not simulate) leaves the jackknife
// without its variance: the whole identification then has a fault, and no plant.
//
// Thread safety: pure functions, but RunJackknife, which fits the K blocks on `threads`
// std::threads at once (multi_start.h ForEachStart; one Ceres thread each: the same bytes at
// any count).
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "identification/experiment_log.h"
#include "identification/experiment_spec.h"
#include "identification/output_error.h"
#include "identification/preprocessing.h"

namespace ninatune::identification {

// Per log, the sample ranges [first, last) that fit `left_out` (of `blocks`) keeps, the logs
// (of `sizes` samples) taken end to end in their order and cut into `blocks` blocks of equal
// sample count (block j: samples [floor(j N / K), floor((j + 1) N / K)) of the N in all): of
// a log the block falls in, the part before it and the part after it, each only if it has
// at least that log's `min_samples`; a log it does not touch, whole.
std::vector<std::vector<std::pair<std::size_t, std::size_t>>> KeptRanges(
    const std::vector<std::size_t>& sizes, int blocks, int left_out,
    const std::vector<std::size_t>& min_samples);

// Samples [first, last) of a log (every signal; the time column keeps its values).
ExperimentLog SliceLog(const ExperimentLog& log, std::size_t first, std::size_t last);
// The undecimated filtered log (Preprocess with decimation 1) of samples [first, last) of its
// log: Preprocess drops two samples at each end, so its sample i is the log's i + 2, and the
// slice's are the filtered samples [first, last - 4), the samples Preprocess of the sliced
// log would keep, filtered over the whole log (no new filter edges); the noise levels
// (noise_rms) stay the whole log's. last - first must exceed 4.
PreprocessedLog SliceFiltered(const PreprocessedLog& filtered, std::size_t first, std::size_t last);

// The jackknife interval in z of an estimate z_hat from the K fits' values: {lower, upper}
// = z_hat -+ t sqrt((K - 1) / K sum (z_j - z_hat)^2). K >= 2.
std::pair<double, double> JackknifeInterval(double z_hat, const std::vector<double>& z, double t);

struct JackknifeResult {
  int blocks = 0;
  double t_quantile = 0.0;  // t_{0.975, K - 1}
  // Per fit j: its status, "converged" or why it is not, and its estimates (ParameterNames
  // order).
  std::vector<FitStatus> status;
  std::vector<std::string> outcomes;
  std::vector<std::vector<double>> values;
  bool complete = false;  // every fit converged
  // Per parameter (ParameterNames order): the jackknife interval (NaN where there is none:
  // fixed, at zero, not identifiable, a sigma that is not finite, an interval that is not
  // (unbounded, below), or no complete jackknife).
  std::vector<double> lower95, upper95;
  // The parameters whose interval it widened, their new interval and the sigma's factor.
  std::vector<std::string> widened;
  std::vector<double> widened_lower, widened_upper, widening;
  // The positive parameters whose jackknife was taken in p (a fit drove them to zero).
  std::vector<std::string> in_p;
  // The parameters whose jackknife interval is not finite (a fit without a block took one to
  // the end of the numbers): no interval can be given, a fault of the identification.
  std::vector<std::string> unbounded;
};

// The K fits without one block each, from `start` (the estimates, with the spec's fixed
// parameters, bounds and priors), `threads` at a time; fills status, outcomes, values,
// complete.
// `options`: the fit's own (its sub-steps; the covariance is not computed).
JackknifeResult RunJackknife(ModelKind kind, const std::vector<ExperimentLog>& logs,
                             const std::vector<PreprocessedLog>& filtered,
                             const KnownConstants& constants, const std::vector<ParameterStart>& start,
                             OutputErrorOptions options, int blocks, int threads);

// A warning per positive parameter whose jackknife interval spans more than a factor
// kUndetermined (two decades: the log does not give its order of magnitude) or reaches 0.
inline constexpr double kUndetermined = 100.0;
std::vector<std::string> UndeterminedWarnings(const std::vector<ParameterInfo>& table,
                                              const JackknifeResult& jackknife,
                                              const std::vector<ParameterEstimate>& estimates);

// The shortest part RunJackknife keeps, in log samples: one shooting segment.
std::size_t JackknifeMinSamples(const ExperimentLog& log, const OutputErrorOptions& options);

// With a complete jackknife: each free parameter's jackknife interval, and its interval (and
// sigma, and the covariance's row and column, physical units; may be empty) widened to the
// hull of both (a parameter taken in p: sigma at least its jackknife half-width / 1.96, and
// listed in `in_p`); a parameter whose jackknife interval is not finite is listed in
// `unbounded` and left as it was. `table`: which parameters are log-scaled.
void WidenToJackknife(const std::vector<ParameterInfo>& table, JackknifeResult* jackknife,
                      std::vector<ParameterEstimate>* estimates,
                      std::vector<std::vector<double>>* covariance);

}  // namespace ninatune::identification
