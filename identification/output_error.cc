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

#include "identification/ceres_jacobian.h"
#include "identification/output_error_covariance.h"
#include "identification/output_error_residuals.h"
#include "identification/shooting_model.h"
#include "identification/shooting_substeps.h"
#include "src/core/check.h"

namespace ninatune::identification {

namespace {

constexpr double kContinuityFraction = 0.1;  // continuity residual scale, in noise sigmas
constexpr int kFirstStageDivisor = 4;         // first-stage segments: a quarter as long
constexpr double kVelocityScale = 100.0;     // 1/s: velocity-state sigma = 100 x position sigma

std::vector<std::string> ChannelNames(ModelKind kind) {
  return kind == ModelKind::kRig ? std::vector<std::string>{"q_load", "q_motor", "tau_load"}
                                 : std::vector<std::string>{"q"};
}

std::string InputName(ModelKind kind) { return kind == ModelKind::kRig ? "tau_motor" : "tau"; }

// The shooting problem of one fit (see the header): the parameter block z, the segments with
// their start states, the noise levels and the record of the solves. Steps: BuildSegments
// (one continuation stage's segments), SetWeights, Solve, UpdateNoiseLevels; the covariance
// step reads the last solve's problem. Holds pointers into itself (the segments' counters):
// neither copied nor moved.
template <typename Model>
class ShootingProblem {
 public:
  static constexpr int np = Model::kNumParameters;
  static constexpr int ns = Model::kStateSize;

  ShootingProblem(ModelKind kind, const std::vector<ExperimentLog>& logs,
                  const std::vector<PreprocessedLog>& filtered, const KnownConstants& constants,
                  const std::vector<ParameterStart>& start, const OutputErrorOptions& options,
                  OutputErrorResult* result);
  ShootingProblem(const ShootingProblem&) = delete;
  ShootingProblem& operator=(const ShootingProblem&) = delete;

  // The segments of one continuation stage: `divisor` 1 gives segments of
  // options.segment_duration, 4 a quarter as long; a segment that starts where a segment of
  // the previous stage started (KeepSolvedStates) starts from that stage's solved state.
  void BuildSegments(int divisor);
  void KeepSolvedStates();
  // Output weights 1 / sigma_c and continuity weights from the current noise levels.
  void SetWeights();
  // One Ceres solve of the current segments (recorded in result.solves); the problem stays
  // alive for the covariance step. False when Ceres ended it without a usable solution: the
  // fit failed there (Conclude), and no later stage may start from its point.
  bool Solve(const std::string& stage);
  // The noise levels from the residual RMS of every channel; kRobust also the IRLS weights of
  // the robust loss. False (the levels kept, the fit failed: Conclude) when a segment does
  // not evaluate at the solution or a level is not finite.
  enum class WeightUpdate { kNoiseLevels, kNoiseLevelsAndRobust };
  bool UpdateNoiseLevels(WeightUpdate update);
  // Whether the noise levels of the logged channels kept their ratios within 10 % of `before`.
  bool NoiseRatiosKept(const std::vector<double>& before) const;
  // The RMS of the output residuals at the current solution in units of the data's noise
  // levels (OutputErrorResult::residual_rms_sigma), after the last solve; NaN and a failed
  // fit when a segment does not evaluate there.
  void RecordResidualRms();

  // After the solves: status, message, costs, counters and the parameters' values.
  void Conclude();
  void TakeCounts();
  // The covariance step's input at the solution (Jacobian, residuals, layout, values).
  CovarianceStep CovarianceInput();

  int num_segments() const { return static_cast<int>(segments_.size()); }

 private:
  static FitStatus Termination(const ceres::Solver::Summary& s);
  std::unique_ptr<SegmentData> MakeSegment(std::size_t log, int k0, int steps);
  void AddPriorsBoundsAndFixed(ceres::Problem* problem);
  // visit(segment, k, c, raw) for every output residual of the current solution: sample k of
  // the segment, channel c, raw = measured minus simulated in the channel's units (the
  // weights do not enter). False when a segment's simulation is not finite (its residuals
  // are not visited).
  template <typename Visit>
  bool VisitOutputResiduals(Visit visit);
  // OutputErrorResult::join_defect_squares and its weights' channel and factor.
  void RecordJoinDefects();

  ModelKind kind_;
  const std::vector<ExperimentLog>& logs_;
  const std::vector<PreprocessedLog>& filtered_;
  const KnownConstants& constants_;
  std::vector<ParameterStart> start_;
  const OutputErrorOptions& options_;
  OutputErrorResult& result_;
  std::vector<std::string> names_;
  int channels_ = 0;
  std::vector<bool> channel_logged_;
  std::array<bool, RigShootingModel::kNumParameters> is_log_{};
  std::array<double, np> z_{};

  std::vector<std::unique_ptr<SegmentData>> segments_;
  std::vector<std::array<double, ns>> states_;
  std::vector<std::pair<std::size_t, int>> segment_start_;  // (log, decimated sample)
  std::map<std::pair<std::size_t, int>, std::array<double, ns>> solved_states_;
  std::atomic<long> evaluations_{0}, non_finite_{0};

  std::unique_ptr<ceres::Problem> problem_;  // of the last solve
  std::vector<ceres::ResidualBlockId> segment_blocks_, prior_blocks_;
  ceres::Solver::Summary summary_;
  // Why the fit failed after its solves (its solution does not simulate the log, or gives
  // noise levels that are not finite), set by Fail (false); Conclude makes it the status.
  std::string failure_;
  bool Fail(const std::string& why);
  // Whether the noise levels are the ones re-estimated from a solve's residuals (SolveRecord).
  bool reweighted_ = false;
  // A solve ended without a usable solution (Solve; its failure_ says so, with its costs).
  bool solve_failed_ = false;
};

template <typename Model>
ShootingProblem<Model>::ShootingProblem(ModelKind kind, const std::vector<ExperimentLog>& logs,
                                        const std::vector<PreprocessedLog>& filtered,
                                        const KnownConstants& constants,
                                        const std::vector<ParameterStart>& start,
                                        const OutputErrorOptions& options,
                                        OutputErrorResult* result)
    : kind_(kind), logs_(logs), filtered_(filtered), constants_(constants), start_(start),
      options_(options), result_(*result), names_(ParameterNames(kind)) {
  result_.channels = ChannelNames(kind);
  channels_ = static_cast<int>(result_.channels.size());
  channel_logged_.assign(channels_, true);
  for (int c = 0; c < channels_; ++c) {
    for (const ExperimentLog& log : logs) {
      channel_logged_[c] = channel_logged_[c] && log.has(result_.channels[c]);
    }
  }
  if (kind == ModelKind::kRig && !channel_logged_[2]) start_[8].fixed = true;  // offset unseen

  // Log parameters: those the parameter table marks log_scaled (the positive ones) that the
  // fit moves. A fixed parameter is held at exactly its given value, so it stays linear (0
  // has no logarithm).
  const std::vector<ParameterInfo>& table = ParameterTable(kind, options_.gravity_sign);
  for (int j = 0; j < np; ++j) is_log_[j] = !start_[j].fixed && table[j].log_scaled;
  // The RK4 sub-steps of every segment, fixed for the whole fit so that the cost stays smooth.
  const SubstepChoice choice = ChooseShootingSubsteps(kind_, logs_, constants_, start_, options_);
  result_.step_stiffness = choice.step_stiffness;
  result_.substeps = choice.substeps;
  for (int j = 0; j < np; ++j) z_[j] = is_log_[j] ? std::log(start_[j].value) : start_[j].value;

  // Noise levels: first guess from the high-frequency content of each channel.
  result_.channel_sigma.assign(channels_, 1.0);
  for (int c = 0; c < channels_; ++c) {
    if (!channel_logged_[c]) continue;
    double sum = 0.0;
    for (const PreprocessedLog& f : filtered) {
      sum += std::pow(f.noise_rms.at(result_.channels[c]), 2);
    }
    result_.channel_sigma[c] = std::max(std::sqrt(sum / filtered.size()), 1e-9);
    if (!options.first_noise_sigma.empty()) {
      result_.channel_sigma[c] = std::max(options.first_noise_sigma.at(static_cast<std::size_t>(c)), 1e-9);
    }
  }
  result_.data_noise_sigma = result_.channel_sigma;
  result_.channel_logged = channel_logged_;
}

// Segment of `steps` decimated steps of log `l` from decimated sample k0: inputs (mean of the
// held torques of each step), outputs, constants; its start state is set by BuildSegments.
template <typename Model>
std::unique_ptr<SegmentData> ShootingProblem<Model>::MakeSegment(std::size_t l, int k0, int steps) {
  const ExperimentLog& log = logs_[l];
  const int n = static_cast<int>(log.size());
  const int d = std::max(1, options_.decimation);
  const std::vector<double>& input = log.at(InputName(kind_));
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
  seg->substeps = result_.substeps;
  seg->constants = {constants_.gear_ratio, constants_.coulomb_velocity};
  seg->log_parameter = is_log_;
  seg->evaluations = &evaluations_;
  seg->non_finite = &non_finite_;
  seg->output_values.resize(channels_);
  for (int c = 0; c < channels_; ++c) {
    if (channel_logged_[c]) {
      const std::vector<double>& y = log.at(result_.channels[c]);
      for (int k = 0; k < steps; ++k) seg->output_values[c].push_back(y[(k0 + k) * d]);
      ++seg->num_active_channels;
    }
  }
  for (int c = 0; c < channels_; ++c) {
    seg->outputs.push_back(channel_logged_[c] ? seg->output_values[c].data() : nullptr);
  }
  seg->residual_weight.assign(static_cast<std::size_t>(steps * channels_), 1.0);
  return seg;
}

// Signal `name` of the undecimated filtered log at the log's sample `k`. Preprocess drops
// kPreprocessingEdge samples at each end, so the filtered index is k - 2; the log's samples 0
// and 1 (before the first filtered one) are extrapolated back along the signal's filtered
// derivative ("q" -> "q_dot", "q_dot" -> "q_ddot"), and those past the last filtered one take it.
double FilteredAtLogSample(const PreprocessedLog& f, const std::string& name, int k) {
  constexpr int kDropped = static_cast<int>(kPreprocessingEdge);
  const int last = static_cast<int>(f.size()) - 1;
  const int i = std::min(k - kDropped, last);
  if (i >= 0) return f.at(name)[i];
  const bool velocity = name.ends_with("_dot");
  const std::string derivative =
      velocity ? name.substr(0, name.size() - 4) + "_ddot" : name + "_dot";
  return f.at(name)[0] + i * f.sample_time * f.at(derivative)[0];
}

template <typename Model>
void ShootingProblem<Model>::BuildSegments(int divisor) {
  problem_.reset();  // it points into the states
  segments_.clear();
  states_.clear();
  segment_start_.clear();
  const std::vector<std::string> state_signals =
      kind_ == ModelKind::kRig
          ? std::vector<std::string>{"q_load", "q_motor", "q_load_dot", "q_motor_dot"}
          : std::vector<std::string>{"q", "q_dot"};
  for (std::size_t l = 0; l < logs_.size(); ++l) {
    const ExperimentLog& log = logs_[l];
    const PreprocessedLog& f = filtered_[l];
    NINATUNE_CHECK(f.decimation == 1 && f.size() + 2 * kPreprocessingEdge == log.size(),
                   "the output error needs the undecimated filtered log");
    const int n = static_cast<int>(log.size());
    const int d = std::max(1, options_.decimation);
    const int coarse = (n - 1) / d + 1;  // samples 0, d, 2d, ...
    const long full = std::lround(options_.segment_duration / (d * log.sample_time));
    const int per_segment = std::max(10, static_cast<int>(full)) / divisor;
    for (int k0 = 0; k0 < coarse - 1; k0 += per_segment) {
      int steps = std::min(per_segment, coarse - k0);
      // No stub segment at the end.
      if (coarse - (k0 + steps) < per_segment / 2 && k0 + steps < coarse) steps = coarse - k0;
      std::unique_ptr<SegmentData> seg = MakeSegment(l, k0, steps);
      std::array<double, ns> x0{};
      for (int i = 0; i < ns; ++i) x0[i] = FilteredAtLogSample(f, state_signals[i], k0 * d);
      if (kind_ == ModelKind::kRig) x0[0] -= start_[RigShootingModel::kLoadEncoderOffset].value;
      const auto solved = solved_states_.find({l, k0});
      states_.push_back(solved != solved_states_.end() ? solved->second : x0);
      segment_start_.emplace_back(l, k0);
      seg->join = k0 + steps < coarse ? SegmentJoin::kToNext : SegmentJoin::kLast;
      const bool last = seg->join == SegmentJoin::kLast;
      segments_.push_back(std::move(seg));
      if (last) break;
    }
  }
}

template <typename Model>
void ShootingProblem<Model>::KeepSolvedStates() {
  for (std::size_t s = 0; s < states_.size(); ++s) solved_states_[segment_start_[s]] = states_[s];
}

template <typename Model>
void ShootingProblem<Model>::SetWeights() {
  for (auto& d : segments_) {
    d->channel_weight.assign(channels_, 0.0);
    for (int c = 0; c < channels_; ++c) d->channel_weight[c] = 1.0 / result_.channel_sigma[c];
    d->continuity_weight.assign(ns, 0.0);
    for (int i = 0; i < ns; ++i) {
      const int pos = i % Model::kPositionStates;
      const double sigma =
          result_.channel_sigma[pos] * (i < Model::kPositionStates ? 1.0 : kVelocityScale);
      d->continuity_weight[i] = 1.0 / (kContinuityFraction * sigma);
    }
  }
}

template <typename Model>
FitStatus ShootingProblem<Model>::Termination(const ceres::Solver::Summary& s) {
  if (s.termination_type == ceres::FAILURE || !s.IsSolutionUsable()) return FitStatus::kFailed;
  return s.termination_type == ceres::CONVERGENCE ? FitStatus::kConverged
                                                  : FitStatus::kNoConvergence;
}

// The prior residuals, the fixed parameters (a SubsetManifold) and the bounds (on z).
template <typename Model>
void ShootingProblem<Model>::AddPriorsBoundsAndFixed(ceres::Problem* problem) {
  for (int j = 0; j < np; ++j) {
    if (!start_[j].prior || start_[j].fixed) continue;
    prior_blocks_.push_back(problem->AddResidualBlock(
        new ceres::AutoDiffCostFunction<PriorResidual<np>, 1, np>(
            new PriorResidual<np>{j, is_log_[j], *start_[j].prior}),
        nullptr, z_.data()));
  }
  std::vector<int> fixed;
  for (int j = 0; j < np; ++j) {
    if (start_[j].fixed) fixed.push_back(j);
  }
  if (static_cast<int>(fixed.size()) == np) {
    problem->SetParameterBlockConstant(z_.data());
  } else if (!fixed.empty()) {
    problem->SetManifold(z_.data(), new ceres::SubsetManifold(np, fixed));
  }
  for (int j = 0; j < np; ++j) {
    if (start_[j].fixed) continue;
    auto to_z = [&](double v) { return is_log_[j] ? std::log(v) : v; };
    if (start_[j].lower && (!is_log_[j] || *start_[j].lower > 0.0)) {
      problem->SetParameterLowerBound(z_.data(), j, to_z(*start_[j].lower));
    }
    if (start_[j].upper && (!is_log_[j] || *start_[j].upper > 0.0)) {
      problem->SetParameterUpperBound(z_.data(), j, to_z(*start_[j].upper));
    }
  }
}

template <typename Model>
bool ShootingProblem<Model>::Solve(const std::string& stage) {
  const bool first = result_.solves.empty();
  segment_blocks_.clear();
  prior_blocks_.clear();
  ceres::Problem::Options problem_options;
  problem_options.manifold_ownership = ceres::TAKE_OWNERSHIP;
  auto problem = std::make_unique<ceres::Problem>(problem_options);
  for (std::size_t s = 0; s < segments_.size(); ++s) {
    ceres::CostFunction* cost = SegmentResidual<Model>::Create(segments_[s].get());
    segment_blocks_.push_back(
        segments_[s]->join == SegmentJoin::kToNext
            ? problem->AddResidualBlock(cost, nullptr, z_.data(), states_[s].data(),
                                        states_[s + 1].data())
            : problem->AddResidualBlock(cost, nullptr, z_.data(), states_[s].data()));
  }
  AddPriorsBoundsAndFixed(problem.get());
  ceres::Solver::Options solver;
  solver.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  solver.max_num_iterations = options_.max_iterations;
  solver.num_threads = options_.num_threads;
  solver.logging_type = ceres::SILENT;
  solver.minimizer_progress_to_stdout = false;
  // Stop when the cost moves by less than 1e-7 of itself: the cost is about N/2 in noise
  // units, so that is far below the 0.5 a one-sigma parameter change costs.
  solver.function_tolerance = 1e-7;
  solver.parameter_tolerance = 1e-10;
  ceres::Solver::Summary s;
  ceres::Solve(solver, problem.get(), &s);
  // Ceres's -1 for a cost it could not evaluate is recorded as NaN (null in the files).
  auto cost = [](double c) { return c < 0.0 ? std::nan("") : c; };
  if (first) result_.initial_cost = cost(s.initial_cost);
  const int iterations = std::max(0, static_cast<int>(s.iterations.size()) - 1);
  result_.iterations += iterations;
  result_.solves.push_back({stage, Termination(s), iterations, s.message, cost(s.initial_cost),
                            cost(s.final_cost), reweighted_});
  summary_ = s;
  problem_ = std::move(problem);
  const SolveRecord& record = result_.solves.back();
  if (record.termination != FitStatus::kFailed) return true;
  solve_failed_ = true;
  failure_ = fmt::format(
      "solve '{}' ended without a usable solution after {} iterations (cost {} -> {}), so the "
      "fit stops there (e.g. the model's outputs at its start or at a step so far from the log "
      "that Ceres cannot evaluate them or their derivatives; Ceres's message says which); give "
      "initial values or priors in the spec, or a smaller output_error_decimation",
      stage, iterations, CostText(record.initial_cost), CostText(record.final_cost));
  return false;
}

template <typename Model>
template <typename Visit>
bool ShootingProblem<Model>::VisitOutputResiduals(Visit visit) {
  for (std::size_t s = 0; s < segments_.size(); ++s) {
    SegmentData& d = *segments_[s];
    const int count = SegmentResidual<Model>::NumResiduals(d, SegmentJoin::kLast);
    std::vector<double> r(static_cast<std::size_t>(count));
    const double* no_next_state = nullptr;
    if (!SegmentResidual<Model>(&d, OutputUnits::kRaw)
             .Evaluate(z_.data(), states_[s].data(), no_next_state, r.data())) {
      return false;
    }
    int ri = 0;
    for (int k = 0; k < d.num_steps; ++k) {
      for (int c = 0; c < channels_; ++c) {
        if (d.outputs[c] == nullptr) continue;
        visit(d, k, c, r[ri++]);
      }
    }
  }
  return true;
}

// Per-channel RMS of the output residuals (unweighted) as the new noise levels, and the IRLS
// weights of the robust loss.
template <typename Model>
bool ShootingProblem<Model>::UpdateNoiseLevels(WeightUpdate update) {
  std::vector<double> sum(channels_, 0.0);
  std::vector<double> count(channels_, 0.0);
  const bool evaluated = VisitOutputResiduals([&](SegmentData& d, int k, int c, double raw) {
    sum[c] += raw * raw;
    count[c] += 1.0;
    if (update == WeightUpdate::kNoiseLevelsAndRobust) {
      const double scaled = std::abs(raw) / result_.channel_sigma[c] / options_.loss_scale;
      d.residual_weight[k * channels_ + c] = RobustResidualWeight(options_.loss, scaled);
    }
  });
  std::vector<double> sigma = result_.channel_sigma;
  std::vector<std::string> not_finite;
  for (int c = 0; c < channels_; ++c) {
    if (count[c] > 0.0) sigma[c] = std::max(std::sqrt(sum[c] / count[c]), 1e-12);
    if (!std::isfinite(sigma[c])) not_finite.push_back(result_.channels[c]);
  }
  if (!evaluated) return Fail("a segment's states are not finite");
  if (!not_finite.empty()) {
    return Fail(fmt::format("the noise levels of {} re-estimated from its residuals are not "
                            "finite", fmt::join(not_finite, ", ")));
  }
  result_.channel_sigma = sigma;
  reweighted_ = true;
  return true;
}

template <typename Model>
bool ShootingProblem<Model>::Fail(const std::string& why) {
  const std::string solve =
      result_.solves.empty() ? "the start" : "solve '" + result_.solves.back().stage + "'";
  failure_ =
      fmt::format("the model does not simulate the log at the solution of {} ({})", solve, why);
  return false;
}

template <typename Model>
void ShootingProblem<Model>::RecordResidualRms() {
  // A measurement at the solution, not a trial of the solver: not counted in the
  // evaluations (a diverged fit's non-finite count stays the solver's own).
  const long evaluations = evaluations_.load(), non_finite = non_finite_.load();
  double sum = 0.0;
  std::size_t n = 0;
  std::vector<double> channel_sum(channels_, 0.0), channel_count(channels_, 0.0);
  const bool evaluated = VisitOutputResiduals([&](SegmentData&, int, int c, double raw) {
    sum += std::pow(raw / result_.data_noise_sigma[c], 2);
    ++n;
    channel_sum[c] += raw * raw;
    ++channel_count[c];
  });
  result_.residual_rms_channel.assign(channels_, 0.0);
  result_.residual_count_channel = channel_count;
  for (int c = 0; c < channels_; ++c) {
    if (channel_count[c] == 0) continue;
    result_.residual_rms_channel[c] = std::sqrt(channel_sum[c] / channel_count[c]);
  }
  RecordJoinDefects();  // a measurement as well: before the counts are put back
  evaluations_ = evaluations;
  non_finite_ = non_finite;
  result_.measurement_residuals = evaluated ? n : 0;
  result_.residual_rms_sigma = evaluated && n > 0 ? std::sqrt(sum / n) : std::nan("");
  if (!evaluated && failure_.empty()) Fail("a segment's states are not finite");
}

template <typename Model>
void ShootingProblem<Model>::RecordJoinDefects() {
  std::vector<double>& squares = result_.join_defect_squares;
  squares.assign(ns, 0.0);
  result_.join_sigma_channel.assign(ns, 0);
  result_.join_sigma_factor.assign(ns, 0.0);
  for (int i = 0; i < ns; ++i) {  // as SetWeights
    result_.join_sigma_channel[i] = i % Model::kPositionStates;
    result_.join_sigma_factor[i] =
        kContinuityFraction * (i < Model::kPositionStates ? 1.0 : kVelocityScale);
  }
  for (std::size_t s = 0; s + 1 < segments_.size(); ++s) {
    SegmentData& d = *segments_[s];
    if (d.join != SegmentJoin::kToNext) continue;
    std::vector<double> r(static_cast<std::size_t>(SegmentResidual<Model>::NumResiduals(d, d.join)));
    if (!SegmentResidual<Model>(&d, OutputUnits::kRaw)
             .Evaluate(z_.data(), states_[s].data(), states_[s + 1].data(), r.data())) {
      squares.assign(ns, std::nan(""));
      return;
    }
    const std::size_t first = r.size() - static_cast<std::size_t>(ns);
    for (int i = 0; i < ns; ++i) {
      const double defect = r[first + static_cast<std::size_t>(i)] / d.continuity_weight[i];
      squares[i] += defect * defect;
    }
  }
}

template <typename Model>
bool ShootingProblem<Model>::NoiseRatiosKept(const std::vector<double>& before) const {
  double lo = INFINITY, hi = 0.0;
  for (int c = 0; c < channels_; ++c) {
    if (!channel_logged_[c]) continue;
    lo = std::min(lo, result_.channel_sigma[c] / before[c]);
    hi = std::max(hi, result_.channel_sigma[c] / before[c]);
  }
  return hi < 1.1 * lo;
}

template <typename Model>
void ShootingProblem<Model>::TakeCounts() {
  result_.residual_evaluations = evaluations_.load();
  result_.non_finite_evaluations = non_finite_.load();
}

template <typename Model>
void ShootingProblem<Model>::Conclude() {
  OutputErrorResult& result = result_;
  result.status = Termination(summary_);
  result.message = summary_.message;
  result.final_cost = result.solves.empty() ? std::nan("") : result.solves.back().final_cost;
  result.num_residuals = static_cast<std::size_t>(summary_.num_residuals);
  // A cost of 0 or a non-finite cost is no fit, whatever Ceres's termination says: the noise
  // of a real log never fits exactly, and a start whose shooting cost is not finite (an
  // unstable equation-error start) leaves nothing to converge from. (A failed solve says so
  // itself, with its costs: failure_.)
  if (!solve_failed_ && (!std::isfinite(result.initial_cost) || !std::isfinite(result.final_cost) ||
                         !(result.final_cost > 0.0))) {
    result.status = FitStatus::kFailed;
    result.message = fmt::format(
        "the shooting cost went from {:.6g} to {:.6g}, which is not a fit (a cost of 0 or not "
        "finite is what a start that makes the model unstable at the RK4 step of {:.3g} s "
        "gives, e.g. an equation-error start on a log with channel delays: give initial "
        "values in the spec or a smaller output_error_decimation); Ceres: {}",
        result.initial_cost, result.final_cost,
        std::max(1, options_.decimation) * (logs_.empty() ? 0.0 : logs_.front().sample_time),
        summary_.message);
  }
  if (!failure_.empty()) {
    result.status = FitStatus::kFailed;
    result.message = fmt::format("{}; Ceres: {}", failure_, result.message);
  }
  // Physical values.
  result.parameters.resize(np);
  for (int j = 0; j < np; ++j) {
    ParameterEstimate& e = result.parameters[j];
    e.name = names_[j];
    e.value = is_log_[j] ? std::exp(z_[j]) : z_[j];
    e.fixed = start_[j].fixed;
    e.lower95 = e.upper95 = e.value;
  }
  // A failed fit: the values it reached (after a solve that failed, that solve's start, which
  // Ceres restores), without intervals.
  if (result.status == FitStatus::kFailed) {
    for (ParameterEstimate& e : result.parameters) {
      if (e.fixed) continue;
      e.sigma = e.white_sigma = std::nan("");
      e.lower95 = -INFINITY;
      e.upper95 = INFINITY;
    }
  }
}

// The covariance step's input (identification/output_error_covariance.h): the Jacobian and
// the residuals at the solution, segments first, in order (the score layout), then the priors.
template <typename Model>
CovarianceStep ShootingProblem<Model>::CovarianceInput() {
  std::vector<double*> parameter_blocks = {z_.data()};
  for (auto& x : states_) parameter_blocks.push_back(x.data());
  std::vector<ceres::ResidualBlockId> residual_blocks = segment_blocks_;
  residual_blocks.insert(residual_blocks.end(), prior_blocks_.begin(), prior_blocks_.end());
  CovarianceStep step;
  step.evaluated = EvaluateResidualsAndJacobian(problem_.get(), parameter_blocks, residual_blocks,
                                                &step.residuals, &step.jacobian);
  step.num_states = static_cast<int>(states_.size());
  step.state_size = ns;
  for (std::size_t s = 0; s < segments_.size(); ++s) {
    const SegmentData& d = *segments_[s];
    step.layout.push_back({segment_start_[s].first, segment_start_[s].second, d.num_steps,
                           d.num_active_channels, d.join == SegmentJoin::kToNext ? ns : 0});
  }
  step.num_logs = logs_.size();
  step.names = names_;
  step.start = start_;
  step.z.assign(z_.begin(), z_.end());
  for (const ParameterEstimate& e : result_.parameters) step.values.push_back(e.value);
  for (int j = 0; j < np; ++j) step.is_log.push_back(is_log_[j]);
  for (const ParameterInfo& row : ParameterTable(kind_, options_.gravity_sign)) step.sign.push_back(row.sign);
  if (result_.num_residuals <= options_.ceres_covariance_max_residuals) {
    // ceres::Covariance (sparse QR of the whole Jacobian), in the tangent space of the
    // SubsetManifold: the free coordinates, in ascending order.
    step.sparse_qr_covariance = SparseQrCovariance(problem_.get(), z_.data(), options_.num_threads);
  }
  return step;
}

// The continuation (see the header): first with segments a quarter as long (every segment's
// map from start state to outputs nearly linear, so a poor start such as +-50 % cannot lock
// into a wrong minimum), then the segments of `segment_duration`, started from the first
// stage's parameters and from its states where the segment starts coincide; then the noise
// levels re-estimated from the residuals and the problem re-solved while their ratios move
// (and three IRLS passes with a robust loss).
template <typename Model>
void SolveWithContinuation(const OutputErrorOptions& options, ShootingProblem<Model>* shooting,
                           OutputErrorResult* result) {
  shooting->BuildSegments(kFirstStageDivisor);
  result->num_segments = shooting->num_segments();  // the last solve's
  shooting->SetWeights();
  if (!shooting->Solve("short segments")) return;
  shooting->KeepSolvedStates();
  shooting->BuildSegments(1);
  result->num_segments = shooting->num_segments();
  shooting->SetWeights();
  if (!shooting->Solve("full segments")) return;
  using WeightUpdate = typename ShootingProblem<Model>::WeightUpdate;
  const bool robust = options.loss != LossKind::kNone;
  const int passes = robust ? 3 : 1;
  for (int pass = 0; pass < passes; ++pass) {
    const std::vector<double> before = result->channel_sigma;
    if (!shooting->UpdateNoiseLevels(robust ? WeightUpdate::kNoiseLevelsAndRobust
                                            : WeightUpdate::kNoiseLevels)) {
      break;  // the fit failed (Conclude): no re-solve from levels that are not finite
    }
    shooting->SetWeights();
    // Only the relative channel weights move the optimum: when the re-estimated noise
    // levels keep their ratios within 10 %, the solution stands (the cost functions read the
    // new weights, so the covariance step uses them) and the re-solve is skipped.
    if (!robust && shooting->NoiseRatiosKept(before)) break;
    if (!shooting->Solve(fmt::format("re-solve {}", pass + 1))) break;
  }
}

template <typename Model>
OutputErrorResult Fit(ModelKind kind, const std::vector<ExperimentLog>& logs,
                      const std::vector<PreprocessedLog>& filtered, const KnownConstants& constants,
                      const std::vector<ParameterStart>& start, const OutputErrorOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  // Ceres logs rejected (non-finite) trial steps as glog warnings; they are expected here.
  // Set once (a thread-safe static): several starts fit at once (multi_start.h).
  static const bool quiet = [] {
    FLAGS_minloglevel = std::max(FLAGS_minloglevel, 3);
    return true;
  }();
  (void)quiet;
  OutputErrorResult result;
  ShootingProblem<Model> shooting(kind, logs, filtered, constants, start, options, &result);
  SolveWithContinuation(options, &shooting, &result);
  shooting.RecordResidualRms();
  shooting.Conclude();
  if (options.compute_covariance && result.status != FitStatus::kFailed) {
    ComputeCovariance(shooting.CovarianceInput(), options.uncertainty, &result);
  }
  shooting.TakeCounts();
  const auto wall = std::chrono::steady_clock::now() - wall_start;
  result.solve_seconds = std::chrono::duration<double>(wall).count();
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
