// Output error by multiple shooting (DESIGN.md section 6.4-6.5).
//
// Every log is cut into segments of `segment_duration`. Each segment s has its own initial
// state x_s (a Ceres parameter block, started from the filtered data and its central
// differences) and is simulated with RK4 at the log's sample period from the measured motor
// torque (zero-order hold). Residuals of segment s, all in one block:
//   outputs      (y_k - y_hat_k) / sigma_c for every sample k of the segment and channel c
//                (q_load, q_motor and, when logged, tau_load; rigid axis: q);
//   continuity   (x_hat(end of s) - x_{s+1}) / (0.1 sigma_state), enforcing that the
//                segments join into one trajectory up to a tenth of the noise.
// The parameter block is z, with p = exp(z) for the positive parameters (every one but the
// sensor offset / force offset) and p = z for the offsets; bounds act on z; fixed
// parameters are held by a ceres::SubsetManifold. Autodiff (ceres::Jet) goes through
// models::FlexibleJointDerivative and the templated RK4 of shooting_model.h.
//
// Noise levels sigma_c are estimated: first from the high-frequency part of every channel,
// then, after a first solve, from that fit's residual RMS, and the problem is solved again.
// A robust loss (spec `loss`) acts per sample by iteratively reweighted least squares
// (a Ceres LossFunction would act on the whole segment block).
//
// Uncertainty: ceres::Covariance (dense SVD, null-space handling) of z, mapped to the
// parameters by the delta method (sigma_p = p sigma_z for log parameters); 95 % intervals
// are exp(z +- 1.96 sigma_z) for log parameters (always positive) and p +- 1.96 sigma_p for
// offsets. Rank deficiency: the information matrix of the parameters (the shooting states
// eliminated by a Schur complement) is eigen-decomposed after scaling to unit diagonal;
// eigenvectors with eigenvalue below 1e-8 of the largest name the parameters that the data
// cannot separate, and those parameters get no interval.
//
// Thread safety: FitOutputError shares nothing between calls.
#pragma once

#include <string>
#include <vector>

#include "identification/experiment_log.h"
#include "identification/preprocessing.h"

namespace ninatune::identification {

struct OutputErrorOptions {
  double segment_duration = 1.0;  // s
  int max_iterations = 50;
  LossKind loss = LossKind::kNone;
  double loss_scale = 3.0;        // in noise sigmas
  int num_threads = 1;
  bool compute_covariance = true;
};

struct ParameterStart {
  double value = 0.0;
  bool fixed = false;
  std::optional<double> lower, upper;
};

enum class FitStatus { kConverged, kNoConvergence, kFailed };
const char* FitStatusName(FitStatus status);

struct ParameterEstimate {
  std::string name;
  double value = 0.0;
  double sigma = 0.0;        // 1-sigma; 0 for fixed, NaN for not identifiable
  double lower95 = 0.0, upper95 = 0.0;
  bool fixed = false;
  bool identifiable = true;
};

struct OutputErrorResult {
  FitStatus status = FitStatus::kFailed;
  std::string message;
  std::vector<ParameterEstimate> parameters;       // ParameterNames(kind) order
  std::vector<std::vector<double>> covariance;     // physical units; empty if not computed
  std::vector<std::vector<double>> correlation;
  std::vector<std::string> not_separable;          // e.g. "b_load, k_d (0.71 b_load - 0.70 k_d)"
  std::vector<std::string> channels;               // output channel names
  std::vector<double> channel_sigma;               // estimated noise, channel units
  double initial_cost = 0.0, final_cost = 0.0;
  int iterations = 0;
  int num_segments = 0;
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
