#include "identification/output_error.h"

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <ceres/ceres.h>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>

#include "identification/output_error_covariance.h"
#include "identification/shooting_model.h"

namespace ninatune::identification {

const char* FitStatusName(FitStatus status) {
  switch (status) {
    case FitStatus::kConverged: return "converged";
    case FitStatus::kNoConvergence: return "no_convergence";
    case FitStatus::kFailed: return "failed";
  }
  return "failed";
}

namespace {

constexpr double kContinuityFraction = 0.1;  // continuity residual scale, in noise sigmas
constexpr int kFirstStageDivisor = 4;         // first-stage segments: a quarter as long
constexpr double kVelocityScale = 100.0;     // 1/s: velocity-state sigma = 100 x position sigma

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
  ShootingConstants constants;
  int num_active_channels = 0;
  // Counters of the whole fit (owned by it; atomic because Ceres may evaluate blocks in
  // parallel).
  std::atomic<long>* evaluations = nullptr;
  std::atomic<long>* non_finite = nullptr;
};

// Output and continuity residuals of one segment (see the header for the maths).
template <typename Model>
struct SegmentResidual {
  explicit SegmentResidual(const SegmentData* data) : data_(data) {}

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
        const double w = data_->channel_weight[c] * data_->residual_weight[k * channels + c];
        residuals[r++] = T(w) * (T(data_->outputs[c][k]) - y[c]);
      }
      Rk4Step<Model>(plant, data_->input[k], data_->step, x);
      for (int i = 0; i < n; ++i) {
        if (!isfinite(x[i])) return not_finite();  // a trial step blew up
      }
    }
    if (x_next != nullptr) {
      for (int i = 0; i < n; ++i) residuals[r++] = T(data_->continuity_weight[i]) * (x[i] - x_next[i]);
    }
    for (int i = 0; i < r; ++i) {
      if (!isfinite(residuals[i])) return not_finite();
    }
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

  static int NumResiduals(const SegmentData& d, bool has_next) {
    return d.num_steps * d.num_active_channels + (has_next ? Model::kStateSize : 0);
  }

  static ceres::CostFunction* Create(const SegmentData* data, bool has_next) {
    const int m = NumResiduals(*data, has_next);
    if (has_next) {
      return new ceres::AutoDiffCostFunction<SegmentResidual, ceres::DYNAMIC, Model::kNumParameters,
                                             Model::kStateSize, Model::kStateSize>(
          new SegmentResidual(data), m);
    }
    return new ceres::AutoDiffCostFunction<SegmentResidual, ceres::DYNAMIC, Model::kNumParameters,
                                           Model::kStateSize>(new SegmentResidual(data), m);
  }

 private:
  const SegmentData* data_;
};

// The Gaussian prior of parameter j: (p - mean) / sigma, p = exp(z_j) for a log parameter.
template <int kNumParameters>
struct PriorResidual {
  int j = 0;
  bool log = false;
  double mean = 0.0, sigma = 1.0;
  template <typename T>
  bool operator()(const T* z, T* residual) const {
    using std::exp;
    const T p = log ? exp(z[j]) : z[j];
    residual[0] = (p - T(mean)) / T(sigma);
    return true;
  }
};

std::vector<std::string> ChannelNames(ModelKind kind) {
  if (kind == ModelKind::kRig) return {"q_load", "q_motor", "tau_load"};
  return {"q"};
}

std::string InputName(ModelKind kind) { return kind == ModelKind::kRig ? "tau_motor" : "tau"; }

template <typename Model>
OutputErrorResult Fit(ModelKind kind, const std::vector<ExperimentLog>& logs,
                      const std::vector<PreprocessedLog>& filtered, const KnownConstants& constants,
                      const std::vector<ParameterStart>& start_in,
                      const OutputErrorOptions& options) {
  constexpr int np = Model::kNumParameters;
  constexpr int ns = Model::kStateSize;
  const auto wall_start = std::chrono::steady_clock::now();
  // Ceres logs rejected (non-finite) trial steps as glog warnings; they are expected here.
  FLAGS_minloglevel = std::max(FLAGS_minloglevel, 3);
  OutputErrorResult result;
  const std::vector<std::string> names = ParameterNames(kind);
  result.channels = ChannelNames(kind);
  const int channels = static_cast<int>(result.channels.size());
  std::vector<ParameterStart> start = start_in;
  std::vector<bool> channel_logged(channels, true);
  for (int c = 0; c < channels; ++c) {
    for (const ExperimentLog& log : logs) channel_logged[c] = channel_logged[c] && log.has(result.channels[c]);
  }
  if (kind == ModelKind::kRig && !channel_logged[2]) start[8].fixed = true;  // offset unseen

  // Log parameters: those the parameter table marks log_scaled (the positive ones) that the
  // fit moves. A fixed parameter is held at exactly its given value, so it stays linear (0
  // has no logarithm).
  const std::vector<ParameterInfo>& table = ParameterTable(kind);
  std::array<bool, RigShootingModel::kNumParameters> is_log{};
  for (int j = 0; j < np; ++j) is_log[j] = !start[j].fixed && table[j].log_scaled;
  std::array<double, np> z{};
  for (int j = 0; j < np; ++j) {
    z[j] = is_log[j] ? std::log(start[j].value) : start[j].value;
  }

  // Noise levels: first guess from the high-frequency content of each channel.
  result.channel_sigma.assign(channels, 1.0);
  for (int c = 0; c < channels; ++c) {
    if (!channel_logged[c]) continue;
    double sum = 0.0;
    for (const PreprocessedLog& f : filtered) sum += std::pow(f.noise_rms.at(result.channels[c]), 2);
    result.channel_sigma[c] = std::max(std::sqrt(sum / filtered.size()), 1e-9);
  }

  // Segments and their start states.
  std::vector<std::unique_ptr<SegmentData>> segments;
  std::vector<std::array<double, ns>> states;
  std::vector<bool> has_next;
  std::vector<std::pair<std::size_t, int>> segment_start;  // (log, decimated sample)
  std::map<std::pair<std::size_t, int>, std::array<double, ns>> solved_states;
  std::atomic<long> evaluations{0}, non_finite{0};
  auto build_segments = [&](int divisor) {
  segments.clear();
  states.clear();
  has_next.clear();
  segment_start.clear();
  for (std::size_t l = 0; l < logs.size(); ++l) {
    const ExperimentLog& log = logs[l];
    const PreprocessedLog& f = filtered[l];
    const int n = static_cast<int>(log.size());
    const int d = std::max(1, options.decimation);
    const int coarse = (n - 1) / d + 1;  // samples 0, d, 2d, ...
    const int per_segment =
        std::max(10, static_cast<int>(std::lround(options.segment_duration / (d * log.sample_time)))) / divisor;
    const std::vector<double>& input = log.at(InputName(kind));
    const std::vector<std::string> state_signals =
        kind == ModelKind::kRig
            ? std::vector<std::string>{"q_load", "q_motor", "q_load_dot", "q_motor_dot"}
            : std::vector<std::string>{"q", "q_dot"};
    for (int k0 = 0; k0 < coarse - 1; k0 += per_segment) {
      int steps = std::min(per_segment, coarse - k0);
      if (coarse - (k0 + steps) < per_segment / 2 && k0 + steps < coarse) steps = coarse - k0;  // no stub
      auto seg = std::make_unique<SegmentData>();
      seg->input_values.resize(steps);
      for (int k = 0; k < steps; ++k) {
        const int first = (k0 + k) * d;
        const int last = std::min(first + d, n);
        double sum = 0.0;
        for (int i = first; i < last; ++i) sum += input[i];
        seg->input_values[k] = sum / (last - first);
      }
      seg->input = seg->input_values.data();
      seg->num_steps = steps;
      seg->step = d * log.sample_time;
      seg->constants = {constants.gear_ratio, constants.coulomb_velocity};
      seg->log_parameter = is_log;
      seg->evaluations = &evaluations;
      seg->non_finite = &non_finite;
      seg->output_values.resize(channels);
      for (int c = 0; c < channels; ++c) {
        if (channel_logged[c]) {
          const std::vector<double>& y = log.at(result.channels[c]);
          for (int k = 0; k < steps; ++k) seg->output_values[c].push_back(y[(k0 + k) * d]);
          ++seg->num_active_channels;
        }
      }
      for (int c = 0; c < channels; ++c) {
        seg->outputs.push_back(channel_logged[c] ? seg->output_values[c].data() : nullptr);
      }
      seg->residual_weight.assign(static_cast<std::size_t>(steps * channels), 1.0);
      const int fi = std::clamp(k0 * d, 0, static_cast<int>(f.size()) - 1);
      std::array<double, ns> x0{};
      for (int i = 0; i < ns; ++i) x0[i] = f.at(state_signals[i])[fi];
      if (kind == ModelKind::kRig) x0[0] -= start[RigShootingModel::kLoadEncoderOffset].value;
      const auto solved = solved_states.find({l, k0});
      states.push_back(solved != solved_states.end() ? solved->second : x0);
      segment_start.emplace_back(l, k0);
      const bool next = k0 + steps < coarse;
      has_next.push_back(next);
      segments.push_back(std::move(seg));
      if (!next) break;
    }
  }
  };

  auto set_weights = [&](double continuity_factor) {
    for (auto& d : segments) {
      d->channel_weight.assign(channels, 0.0);
      for (int c = 0; c < channels; ++c) d->channel_weight[c] = 1.0 / result.channel_sigma[c];
      d->continuity_weight.assign(ns, 0.0);
      for (int i = 0; i < ns; ++i) {
        const int pos = i % Model::kPositionStates;
        const double sigma = result.channel_sigma[pos] * (i < Model::kPositionStates ? 1.0 : kVelocityScale);
        d->continuity_weight[i] = continuity_factor / (kContinuityFraction * sigma);
      }
    }
  };

  ceres::Solver::Summary summary;
  auto termination = [](const ceres::Solver::Summary& s) {
    if (s.termination_type == ceres::FAILURE || !s.IsSolutionUsable()) return FitStatus::kFailed;
    return s.termination_type == ceres::CONVERGENCE ? FitStatus::kConverged
                                                    : FitStatus::kNoConvergence;
  };
  std::vector<ceres::ResidualBlockId> segment_blocks, prior_blocks;  // of the last solve
  auto solve = [&](const std::string& stage) {
    const bool first = result.solves.empty();
    segment_blocks.clear();
    prior_blocks.clear();
    ceres::Problem::Options problem_options;
    problem_options.manifold_ownership = ceres::TAKE_OWNERSHIP;
    auto problem = std::make_unique<ceres::Problem>(problem_options);
    for (std::size_t s = 0; s < segments.size(); ++s) {
      ceres::CostFunction* cost = SegmentResidual<Model>::Create(segments[s].get(), has_next[s]);
      segment_blocks.push_back(
          has_next[s] ? problem->AddResidualBlock(cost, nullptr, z.data(), states[s].data(), states[s + 1].data())
                      : problem->AddResidualBlock(cost, nullptr, z.data(), states[s].data()));
    }
    for (int j = 0; j < np; ++j) {
      if (!start[j].prior || start[j].fixed) continue;
      prior_blocks.push_back(problem->AddResidualBlock(
          new ceres::AutoDiffCostFunction<PriorResidual<np>, 1, np>(
              new PriorResidual<np>{j, is_log[j], start[j].prior->mean, start[j].prior->sigma}),
          nullptr, z.data()));
    }
    std::vector<int> fixed;
    for (int j = 0; j < np; ++j) {
      if (start[j].fixed) fixed.push_back(j);
    }
    if (static_cast<int>(fixed.size()) == np) {
      problem->SetParameterBlockConstant(z.data());
    } else if (!fixed.empty()) {
      problem->SetManifold(z.data(), new ceres::SubsetManifold(np, fixed));
    }
    for (int j = 0; j < np; ++j) {
      if (start[j].fixed) continue;
      auto to_z = [&](double v) { return is_log[j] ? std::log(v) : v; };
      if (start[j].lower && (!is_log[j] || *start[j].lower > 0.0)) {
        problem->SetParameterLowerBound(z.data(), j, to_z(*start[j].lower));
      }
      if (start[j].upper && (!is_log[j] || *start[j].upper > 0.0)) {
        problem->SetParameterUpperBound(z.data(), j, to_z(*start[j].upper));
      }
    }
    ceres::Solver::Options solver;
    solver.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
    solver.max_num_iterations = options.max_iterations;
    solver.num_threads = options.num_threads;
    solver.logging_type = ceres::SILENT;
    solver.minimizer_progress_to_stdout = false;
    // Stop when the cost moves by less than 1e-7 of itself: the cost is about N/2 in noise
    // units, so that is far below the 0.5 a one-sigma parameter change costs.
    solver.function_tolerance = 1e-7;
    solver.parameter_tolerance = 1e-10;
    ceres::Solver::Summary s;
    ceres::Solve(solver, problem.get(), &s);
    if (first) result.initial_cost = s.initial_cost;
    const int iterations = std::max(0, static_cast<int>(s.iterations.size()) - 1);
    result.iterations += iterations;
    result.solves.push_back({stage, termination(s), iterations, s.message});
    summary = s;
    return problem;
  };

  // Per-channel RMS of the output residuals (unweighted), and IRLS weights.
  auto channel_rms = [&](bool update_irls) {
    std::vector<double> sum(channels, 0.0);
    std::vector<double> count(channels, 0.0);
    for (std::size_t s = 0; s < segments.size(); ++s) {
      SegmentData& d = *segments[s];
      std::vector<double> r(static_cast<std::size_t>(SegmentResidual<Model>::NumResiduals(d, false)));
      SegmentResidual<Model>(&d).Evaluate(z.data(), states[s].data(), static_cast<const double*>(nullptr), r.data());
      int ri = 0;
      for (int k = 0; k < d.num_steps; ++k) {
        for (int c = 0; c < channels; ++c) {
          if (d.outputs[c] == nullptr) continue;
          const double w = d.channel_weight[c] * d.residual_weight[k * channels + c];
          const double raw = w > 0.0 ? r[ri] / w : 0.0;
          ++ri;
          sum[c] += raw * raw;
          count[c] += 1.0;
          if (update_irls) {
            const double scaled = std::abs(raw) / result.channel_sigma[c] / options.loss_scale;
            double weight = 1.0;
            if (options.loss == LossKind::kHuber && scaled > 1.0) weight = 1.0 / scaled;
            if (options.loss == LossKind::kCauchy) weight = 1.0 / (1.0 + scaled * scaled);
            d.residual_weight[k * channels + c] = std::sqrt(weight);
          }
        }
      }
    }
    for (int c = 0; c < channels; ++c) {
      if (count[c] > 0.0) result.channel_sigma[c] = std::max(std::sqrt(sum[c] / count[c]), 1e-12);
    }
  };

  // Continuation: first with segments a quarter as long (every segment's map from start
  // state to outputs nearly linear, so a poor start such as +-50 % cannot lock into a wrong
  // minimum), then the segments of `segment_duration`, started from the first stage's
  // parameters and from its states where the segment starts coincide.
  build_segments(kFirstStageDivisor);
  set_weights(1.0);
  std::unique_ptr<ceres::Problem> problem = solve("short segments");
  for (std::size_t s = 0; s < states.size(); ++s) solved_states[segment_start[s]] = states[s];
  problem.reset();
  build_segments(1);
  result.num_segments = static_cast<int>(segments.size());
  set_weights(1.0);
  problem = solve("full segments");
  const int passes = options.loss == LossKind::kNone ? 1 : 3;
  for (int pass = 0; pass < passes; ++pass) {
    const std::vector<double> before = result.channel_sigma;
    channel_rms(options.loss != LossKind::kNone);
    set_weights(1.0);
    // Only the relative channel weights move the optimum: when the re-estimated noise
    // levels keep their ratios within 10 %, the solution stands (the cost functions read the
    // new weights, so the covariance below uses them) and the re-solve is skipped.
    double lo = INFINITY, hi = 0.0;
    for (int c = 0; c < channels; ++c) {
      if (!channel_logged[c]) continue;
      lo = std::min(lo, result.channel_sigma[c] / before[c]);
      hi = std::max(hi, result.channel_sigma[c] / before[c]);
    }
    if (options.loss == LossKind::kNone && hi < 1.1 * lo) break;
    problem = solve(fmt::format("re-solve {}", pass + 1));
  }
  result.status = termination(summary);
  result.message = summary.message;
  auto take_counts = [&] {
    result.residual_evaluations = evaluations.load();
    result.non_finite_evaluations = non_finite.load();
  };
  result.final_cost = summary.final_cost;
  result.num_residuals = static_cast<std::size_t>(summary.num_residuals);
  // A cost of 0 or a non-finite cost is no fit, whatever Ceres's termination says: the noise
  // of a real log never fits exactly, and a start whose shooting cost is not finite (an
  // unstable equation-error start) leaves nothing to converge from.
  if (!std::isfinite(result.initial_cost) || !std::isfinite(result.final_cost) ||
      !(result.final_cost > 0.0)) {
    result.status = FitStatus::kFailed;
    result.message = fmt::format(
        "the shooting cost went from {:.6g} to {:.6g}, which is not a fit (a cost of 0 or not "
        "finite is what a start that makes the model unstable at the RK4 step of {:.3g} s "
        "gives, e.g. an equation-error start on a log with channel delays: give initial "
        "values in the spec or a smaller output_error_decimation); Ceres: {}",
        result.initial_cost, result.final_cost,
        std::max(1, options.decimation) * (logs.empty() ? 0.0 : logs.front().sample_time),
        summary.message);
  }

  // Physical values.
  std::array<double, np> p{};
  for (int j = 0; j < np; ++j) p[j] = is_log[j] ? std::exp(z[j]) : z[j];
  result.parameters.resize(np);
  for (int j = 0; j < np; ++j) {
    ParameterEstimate& e = result.parameters[j];
    e.name = names[j];
    e.value = p[j];
    e.fixed = start[j].fixed;
    e.lower95 = e.upper95 = e.value;
  }
  if (result.status == FitStatus::kFailed) {  // the values it reached, without intervals
    for (ParameterEstimate& e : result.parameters) {
      if (e.fixed) continue;
      e.sigma = e.white_sigma = std::nan("");
      e.lower95 = -INFINITY;
      e.upper95 = INFINITY;
    }
  }
  if (!options.compute_covariance || result.status == FitStatus::kFailed) {
    take_counts();
    result.solve_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    return result;
  }

  // The covariance step (identification/output_error_covariance.h) on the Jacobian and the
  // residuals at the solution: segments first, in order (the score layout), then the priors.
  ceres::Problem::EvaluateOptions evaluate;
  evaluate.parameter_blocks.push_back(z.data());
  for (auto& x : states) evaluate.parameter_blocks.push_back(x.data());
  evaluate.residual_blocks = segment_blocks;
  evaluate.residual_blocks.insert(evaluate.residual_blocks.end(), prior_blocks.begin(), prior_blocks.end());
  ceres::CRSMatrix crs;
  CovarianceStep step;
  step.evaluated = problem->Evaluate(evaluate, nullptr, &step.residuals, nullptr, &crs);
  if (step.evaluated) {
    std::vector<Eigen::Triplet<double>> triplets;
    triplets.reserve(crs.values.size());
    for (int row = 0; row < crs.num_rows; ++row) {
      for (int a = crs.rows[row]; a < crs.rows[row + 1]; ++a) triplets.emplace_back(row, crs.cols[a], crs.values[a]);
    }
    step.jacobian.resize(crs.num_rows, crs.num_cols);
    step.jacobian.setFromTriplets(triplets.begin(), triplets.end());
  }
  step.num_states = static_cast<int>(states.size());
  step.state_size = ns;
  for (std::size_t s = 0; s < segments.size(); ++s) {
    step.layout.push_back({segment_start[s].first, segment_start[s].second, segments[s]->num_steps,
                           segments[s]->num_active_channels, has_next[s] ? ns : 0});
  }
  step.num_logs = logs.size();
  step.names = names;
  step.start = start;
  step.z.assign(z.begin(), z.end());
  step.values.assign(p.begin(), p.end());
  for (int j = 0; j < np; ++j) step.is_log.push_back(is_log[j]);
  if (result.num_residuals <= options.ceres_covariance_max_residuals) {
    // ceres::Covariance (sparse QR of the whole Jacobian), in the tangent space of the
    // SubsetManifold: the free coordinates, in ascending order. The ambient-space variant
    // lifts through the manifold's Jacobian in matrices that libceres.a allocates with its
    // own Eigen alignment settings and this binary may free with another's
    // (AddressSanitizer: bad-free); nothing here needs the zero rows of the fixed coordinates.
    step.sparse_qr_covariance = [&](int nz, Eigen::MatrixXd* out) {
      ceres::Covariance::Options covariance_options;
      covariance_options.algorithm_type = ceres::SPARSE_QR;
      covariance_options.num_threads = options.num_threads;
      ceres::Covariance covariance(covariance_options);
      std::vector<std::pair<const double*, const double*>> blocks = {{z.data(), z.data()}};
      if (!covariance.Compute(blocks, problem.get())) return false;
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> c(nz, nz);
      covariance.GetCovarianceBlockInTangentSpace(z.data(), z.data(), c.data());
      *out = c;
      return true;
    };
  }
  ComputeCovariance(step, options.uncertainty, &result);
  take_counts();
  result.solve_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace

OutputErrorResult FitOutputError(ModelKind kind, const std::vector<ExperimentLog>& logs,
                                 const std::vector<PreprocessedLog>& filtered,
                                 const KnownConstants& constants,
                                 const std::vector<ParameterStart>& start,
                                 const OutputErrorOptions& options) {
  if (kind == ModelKind::kRig) {
    return Fit<RigShootingModel>(kind, logs, filtered, constants, start, options);
  }
  return Fit<RigidAxisShootingModel>(kind, logs, filtered, constants, start, options);
}

}  // namespace ninatune::identification
