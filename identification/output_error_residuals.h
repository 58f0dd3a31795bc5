// The residuals of the output-error shooting problem (identification/output_error.h): one
// segment's output and continuity residuals, and a parameter's prior. Internal to
// identification/output_error.cc (Ceres types; no public header includes it).
//
// Segment s, with p = exp(z) for the log parameters and x simulated by RK4 from its start
// state x_s under the held inputs:
//   outputs      w_c r_{k,c} (y_k - y_hat_k) for every step k and logged channel c, w_c = 1/sigma_c
//                and r_{k,c} the IRLS weight of a robust loss (1 without);
//   continuity   w_i (x_hat(end of s) - x_{s+1})_i, when the segment is joined to the next.
// A state whose value, or a residual whose value or derivatives, is not finite returns false
// (Ceres rejects a trial step as one of infinite cost, and a Jacobian it cannot use ends the
// solve), and so does a segment whose weighted residuals (outputs and joins) are each finite
// but whose sum of squares is not (beyond 1e154 noise levels: Ceres's cost would be inf); each
// is counted as a non-finite evaluation. (ceres::isfinite of a Jet tests its value only:
// AllFinite tests both.)
#pragma once

#include <ceres/ceres.h>

#include <array>
#include <atomic>
#include <cmath>
#include <vector>

#include "identification/experiment_spec.h"
#include "identification/shooting_model.h"

namespace ninatune::identification {

// Whether a segment's end state is joined to the next segment's start state (a continuity
// residual) or the segment ends its log.
enum class SegmentJoin { kToNext, kLast };

// The units of the output residuals: weighted (w_c r_{k,c} (y_k - y_hat_k), what the solver
// minimises) or raw (y_k - y_hat_k in the channel's units, what the noise levels and the
// residual RMS measure, whatever the weights are).
enum class OutputUnits { kWeighted, kRaw };

// One shooting segment's data; owned by the fit, outlives the problem.
struct SegmentData {
  std::vector<double> input_values;  // held torque of every (decimated) step
  const double* input = nullptr;     // = input_values.data()
  int num_steps = 0;
  std::vector<std::vector<double>> output_values;  // per channel, every step's sample
  std::vector<const double*> outputs;  // per model output channel, nullptr when not logged
  std::vector<double> channel_weight;  // 1 / sigma_c
  std::vector<double> residual_weight; // IRLS weights, num_steps x channels
  std::vector<double> continuity_weight;
  std::array<bool, RigShootingModel::kNumParameters> log_parameter{};
  double step = 0.0;
  int substeps = 1;  // RK4 sub-steps of `step` (StableSubsteps), fixed during a fit
  ShootingConstants constants;
  int num_active_channels = 0;
  SegmentJoin join = SegmentJoin::kLast;
  // Counters of the whole fit (owned by it; atomic because Ceres may evaluate blocks in
  // parallel).
  std::atomic<long>* evaluations = nullptr;
  std::atomic<long>* non_finite = nullptr;
};

// The IRLS weight sqrt(w) of an output residual of `scaled` = |r| / (sigma_c loss_scale)
// under a robust loss: Huber w = 1 / scaled beyond 1, Cauchy w = 1 / (1 + scaled^2).
inline double RobustResidualWeight(LossKind loss, double scaled) {
  if (loss == LossKind::kHuber && scaled > 1.0) return std::sqrt(1.0 / scaled);
  if (loss == LossKind::kCauchy) return std::sqrt(1.0 / (1.0 + scaled * scaled));
  return 1.0;
}

// The value of a residual, without the derivatives of an autodiff Jet; whether a residual is
// finite, value and derivatives.
inline double ValueOf(double x) { return x; }
template <typename T, int N>
double ValueOf(const ceres::Jet<T, N>& x) {
  return x.a;
}
inline bool AllFinite(double x) { return std::isfinite(x); }
template <typename T, int N>
bool AllFinite(const ceres::Jet<T, N>& x) {
  return std::isfinite(x.a) && x.v.allFinite();
}

// Output and continuity residuals of one segment (see the header for the maths).
template <typename Model>
struct SegmentResidual {
  explicit SegmentResidual(const SegmentData* data, OutputUnits units = OutputUnits::kWeighted)
      : data_(data), units_(units) {}

  template <typename T>
  bool Evaluate(const T* z, const T* x0, const T* x_next, T* residuals) const {
    using std::exp;
    constexpr int n = Model::kStateSize;
    T p[Model::kNumParameters];
    for (int j = 0; j < Model::kNumParameters; ++j) {
      p[j] = data_->log_parameter[j] ? exp(z[j]) : z[j];
    }
    const auto plant = Model::Rig(p, data_->constants);
    using std::isfinite;
    if (data_->evaluations != nullptr) data_->evaluations->fetch_add(1, std::memory_order_relaxed);
    auto not_finite = [this] {
      if (data_->non_finite != nullptr) data_->non_finite->fetch_add(1, std::memory_order_relaxed);
      return false;  // Ceres rejects the trial step
    };
    T x[n];
    for (int i = 0; i < n; ++i) x[i] = x0[i];
    int r = 0;
    const int channels = static_cast<int>(data_->outputs.size());
    for (int k = 0; k < data_->num_steps; ++k) {
      T y[Model::kNumOutputs];
      Model::Outputs(p, data_->constants, x, y);
      for (int c = 0; c < channels; ++c) {
        if (data_->outputs[c] == nullptr) continue;
        const double w = units_ == OutputUnits::kRaw
                             ? 1.0
                             : data_->channel_weight[c] * data_->residual_weight[k * channels + c];
        residuals[r++] = T(w) * (T(data_->outputs[c][k]) - y[c]);
      }
      Rk4Substeps<Model>(plant, data_->input[k], data_->step, data_->substeps, x);
      for (int i = 0; i < n; ++i) {
        if (!isfinite(x[i])) return not_finite();  // a trial step blew up
      }
    }
    if (x_next != nullptr) {
      for (int i = 0; i < n; ++i) residuals[r++] = T(data_->continuity_weight[i]) * (x[i] - x_next[i]);
    }
    double squares = 0.0;
    for (int i = 0; i < r; ++i) {
      if (!AllFinite(residuals[i])) return not_finite();
      squares += ValueOf(residuals[i]) * ValueOf(residuals[i]);
    }
    if (units_ == OutputUnits::kWeighted && !std::isfinite(squares)) return not_finite();
    return true;
  }

  template <typename T>
  bool operator()(const T* z, const T* x0, const T* x_next, T* residuals) const {
    return Evaluate(z, x0, x_next, residuals);
  }
  template <typename T>
  bool operator()(const T* z, const T* x0, T* residuals) const {
    return Evaluate(z, x0, static_cast<const T*>(nullptr), residuals);
  }

  static int NumResiduals(const SegmentData& d, SegmentJoin join) {
    return d.num_steps * d.num_active_channels + (join == SegmentJoin::kToNext ? Model::kStateSize : 0);
  }

  static ceres::CostFunction* Create(const SegmentData* data) {
    const int m = NumResiduals(*data, data->join);
    if (data->join == SegmentJoin::kToNext) {
      return new ceres::AutoDiffCostFunction<SegmentResidual, ceres::DYNAMIC, Model::kNumParameters,
                                             Model::kStateSize, Model::kStateSize>(
          new SegmentResidual(data), m);
    }
    return new ceres::AutoDiffCostFunction<SegmentResidual, ceres::DYNAMIC, Model::kNumParameters,
                                           Model::kStateSize>(new SegmentResidual(data), m);
  }

 private:
  const SegmentData* data_;
  OutputUnits units_;
};

// The prior of parameter j (experiment_spec.h PriorSpec), p = exp(z_j) for a log parameter:
// Gaussian (p - mean) / sigma; log-normal (log p - log median) / log factor, which is
// (z_j - log median) / log factor for a log parameter (a non-positive p of a parameter that is
// not log-scaled is no residual: the evaluation fails).
template <int kNumParameters>
struct PriorResidual {
  int j = 0;
  bool log = false;
  PriorSpec prior;
  template <typename T>
  bool operator()(const T* z, T* residual) const {
    using std::exp;
    using std::log;
    if (prior.kind == PriorKind::kGaussian) {
      const T p = this->log ? exp(z[j]) : z[j];
      residual[0] = (p - T(prior.mean)) / T(prior.sigma);
      return true;
    }
    if (!this->log && !(z[j] > T(0.0))) return false;
    const T log_p = this->log ? z[j] : log(z[j]);
    residual[0] = (log_p - T(std::log(prior.median))) / T(std::log(prior.factor));
    return true;
  }
};

}  // namespace ninatune::identification
