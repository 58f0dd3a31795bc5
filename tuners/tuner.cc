#include "tuners/tuner.h"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <exception>
#include <filesystem>
#include <limits>
#include <map>
#include <nlopt.hpp>
#include <stdexcept>

#include "src/core/check.h"
#include "src/core/hash.h"
#include "src/core/input_error.h"
#include "src/io/gains_file.h"
#include "src/io/yaml_reader.h"
#include "tuners/cma_es.h"
#include "tuners/nlopt_choices.h"
#include "tuners/search_cmaes.h"
#include "tuners/search_points.h"
#include "tuners/stability_block.h"
#include "tuners/tuning_history.h"

namespace ninatune::tuners {
namespace {

using Clock = std::chrono::steady_clock;

// Thrown inside the evaluation when a budget is spent; turned into an NLopt forced stop.
struct BudgetSpent {};
// Thrown inside the evaluation when TuneOptions::stop was set; ends the search.
struct Interrupted {};

}  // namespace

double PenalisedCost(double cost, bool feasible, double violation, double failure_penalty) {
  return feasible ? cost : cost + failure_penalty * (1.0 + std::max(0.0, violation));
}

namespace {

class Search {
 public:
  Search(const TuningProblem& problem, const TuneOptions& options, BatchEvaluator& evaluator)
      : problem_(problem),
        settings_(EvaluationSettingsOf(problem)),
        options_(options),
        evaluator_(evaluator),
        start_(Clock::now()) {
    max_evals_ = options.max_evals.value_or(problem.search.max_evals);
    seed_ = options.seed.value_or(problem.search.seed);
    labels_ = DecisionLabels(problem.decision);
    hash_ = ProblemHash(problem);
    lower_ = LowerBounds(problem.decision);
    upper_ = UpperBounds(problem.decision);
    last_progress_ = start_;
  }

  TuneResult Run() {
    if (options_.resume && options_.history_path.empty()) {
      throw core::InputError("", 0, "--resume", "resuming needs the history file (--history)");
    }
    const HistoryHeader header{hash_, seed_, Dimension(problem_.decision), max_evals_};
    if (options_.resume) {
      std::size_t complete_bytes = 0;
      replay_ = ReadHistory(options_.history_path, header, &complete_bytes);
      // A run killed while writing leaves a torn last line: cut it off, so that the next
      // line starts on a line of its own.
      if (options_.write_history) {
        std::error_code ec;
        if (std::filesystem::file_size(options_.history_path, ec) != complete_bytes) {
          std::filesystem::resize_file(options_.history_path, complete_bytes, ec);
          if (ec) {
            throw core::InputError(options_.history_path, 0, "--history",
                                   "cannot cut off the torn last line: " + ec.message());
          }
        }
      }
    }
    if (!options_.history_path.empty() && options_.write_history) {
      history_ = std::fopen(options_.history_path.c_str(), options_.resume ? "ab" : "wb");
      if (history_ == nullptr) {
        throw core::InputError(options_.history_path, 0, "--history", "cannot open for writing");
      }
      if (!options_.resume) WriteHistory(FormatHistoryHeader(header));
    }
    TuneResult result;
    result.seed = seed_;
    result.problem_hash = hash_;
    result.start_x = StartDecision(problem_.decision);
    try {
      EvaluateBatch({result.start_x}, "start");
      if (problem_.search.lhs_points > 0) {
        EvaluateBatch(LatinHypercube(problem_.search.lhs_points, lower_, upper_, seed_), "lhs");
      }
      if (problem_.search.global_algorithm != GlobalAlgorithm::kNone &&
          problem_.search.global_evals > 0) {
        GlobalStage();
      }
      if (problem_.search.local_algorithm != LocalAlgorithm::kNone &&
          problem_.search.local_evals > 0) {
        LocalStages();
      }
      stop_reason_ = StopReason::kStagesDone;
    } catch (const BudgetSpent&) {
    } catch (const Interrupted&) {
      stop_reason_ = StopReason::kInterrupted;
    }
    if (history_ != nullptr && std::fclose(history_) != 0) {
      history_ = nullptr;
      throw std::runtime_error(fmt::format("{}: cannot write the tuning history: closing failed: {}",
                                           options_.history_path, std::strerror(errno)));
    }
    history_ = nullptr;
    Progress(ProgressLine::kFinal);
    result.search_seconds = Seconds();

    result.stop_reason = stop_reason_;
    result.evaluations = static_cast<int>(points_.size());
    result.replayed = replayed_;
    result.simulations = simulations_;
    result.failures = failures_;
    result.optimizer_stops = optimizer_stops_;
    if (stop_reason_ == StopReason::kInterrupted) {
      result.status = TuneStatus::kInterrupted;
      result.message = fmt::format("interrupted after {} evaluations", points_.size());
      result.wall_seconds = Seconds();
      return result;
    }
    result.start_controller = ApplyDecision(problem_, result.start_x);
    result.start_evaluation = EvaluateController(problem_, result.start_controller, evaluator_);
    const PointRecord* best = BestFeasible();
    if (best == nullptr) {
      result.status = TuneStatus::kInfeasible;
      result.message = "no evaluated point satisfies every Theorem-2 constraint with every scenario finished";
      // Report the least-violating point, clearly marked infeasible.
      const PointRecord* least = &points_.front();
      for (const PointRecord& p : points_) {
        if (BetterPoint(p, *least)) least = &p;
      }
      best = least;
    }
    result.best_index = best->index;
    result.best_x = best->x;
    result.best_controller = ApplyDecision(problem_, best->x);
    result.best_evaluation = EvaluateController(problem_, result.best_controller, evaluator_);
    if (best->feasible) {
      if (result.best_evaluation.feasible) {
        result.status = TuneStatus::kSuccess;
      } else {
        result.status = TuneStatus::kInfeasible;
        result.message = "the best point failed the Theorem-2 re-check";
      }
    }
    result.wall_seconds = Seconds();
    return result;
  }

 private:
  double Seconds() const {
    return std::chrono::duration<double>(Clock::now() - start_).count();
  }

  // Every write and flush is checked: a checkpoint that silently is not there (--history
  // /dev/full, a full disk) is a failure (exit 1) naming the file, not a success.
  void WriteHistory(const std::string& line) {
    if (std::fputs(line.c_str(), history_) == EOF || std::fflush(history_) != 0) {
      const int error = errno;
      std::fclose(history_);
      history_ = nullptr;
      throw std::runtime_error(fmt::format("{}: cannot write the tuning history: {}",
                                           options_.history_path, std::strerror(error)));
    }
  }

  const PointRecord* BestFeasible() const {
    const PointRecord* best = nullptr;
    for (const PointRecord& p : points_) {
      if (p.feasible && (best == nullptr || BetterPoint(p, *best))) best = &p;
    }
    return best;
  }

  // Evaluates points in order (truncated to the budget); returns one result per evaluated
  // point. Throws BudgetSpent once the budget is spent and nothing could be evaluated.
  std::vector<PointRecord> EvaluateBatch(const std::vector<std::vector<double>>& xs,
                                         const std::string& stage) {
    std::vector<PointRecord> out;
    std::vector<std::vector<double>> live;
    // Decisions from local state (a signal, the clock) go through Agree, so every process of
    // a distributed run takes the same branch.
    if (evaluator_.Agree(options_.stop != nullptr && options_.stop->load())) throw Interrupted{};
    const bool out_of_time = problem_.search.wall_time > 0.0 &&
                             evaluator_.Agree(Seconds() > problem_.search.wall_time);
    for (const std::vector<double>& x : xs) {
      if (static_cast<int>(points_.size() + live.size()) >= max_evals_) {
        stop_reason_ = StopReason::kMaxEvals;
        break;
      }
      if (out_of_time) {
        stop_reason_ = StopReason::kWallTime;
        break;
      }
      const std::size_t index = points_.size() + live.size();
      if (live.empty() && index < replay_.size()) {
        const RecordedEvaluation& r = replay_[index];
        if (r.x != x) {
          throw core::InputError(options_.history_path, static_cast<int>(index) + 2, "x",
                                 "the resumed search asked for another point than the history "
                                 "records (was the problem changed?)");
        }
        Record(x, r.cost, r.feasible, r.constraints, r.failures, r.simulations);
        ++replayed_;
        out.push_back(points_.back());
        continue;
      }
      live.push_back(x);
    }
    if (!live.empty()) {
      std::vector<controllers::ControllerConfig> controllers;
      controllers.reserve(live.size());
      for (const auto& x : live) controllers.push_back(ApplyDecision(problem_, x));
      std::vector<EvaluationJob> jobs;
      for (const auto& c : controllers) {
        for (const TuningScenario& s : problem_.set.scenarios) jobs.push_back({&c, &s});
      }
      const long sims_before = simulations_;
      std::vector<ScenarioOutcome> outcomes = evaluator_.Evaluate(
          settings_, jobs,
          [this, sims_before](long finished) {
            running_simulations_ = sims_before + finished;
            Progress(ProgressLine::kWhenDue);
          },
          options_.stop);
      running_simulations_ = 0;
      const std::size_t m = problem_.set.scenarios.size();
      // A cancelled batch keeps its complete prefix of points (the history stays in order).
      std::size_t complete = live.size();
      for (std::size_t j = 0; j < outcomes.size(); ++j) {
        if (outcomes[j].cancelled) {
          complete = j / m;
          break;
        }
      }
      for (std::size_t i = 0; i < complete; ++i) {
        std::vector<ScenarioOutcome> mine(std::make_move_iterator(outcomes.begin() + i * m),
                                          std::make_move_iterator(outcomes.begin() + (i + 1) * m));
        const CandidateEvaluation e = Aggregate(settings_, controllers[i], std::move(mine));
        const int index = static_cast<int>(points_.size());
        if (history_ != nullptr) {
          WriteHistory(FormatHistoryLine(index, stage, live[i], labels_, e,
                                         static_cast<long>(m)));
        }
        Record(live[i], e.cost, e.feasible, e.constraints, e.failures, static_cast<long>(m));
        out.push_back(points_.back());
      }
      if (complete < live.size()) throw Interrupted{};
    }
    Progress(ProgressLine::kWhenDue);
    if (out.empty()) throw BudgetSpent{};
    return out;
  }

  void Record(const std::vector<double>& x, double cost, bool feasible,
              const std::vector<double>& constraints, const FailureCounts& failures,
              long simulations) {
    points_.push_back({static_cast<int>(points_.size()), x, cost, feasible,
                       MaxViolation(constraints), constraints});
    memo_.emplace(x, points_.size() - 1);
    last_constraints_ = constraints;
    simulations_ += simulations;
    for (std::size_t k = 0; k < failures_.size(); ++k) failures_[k] += failures[k];
    const PointRecord* best = BestFeasible();
    if (best != nullptr && best->index == points_.back().index) best_constraints_ = constraints;
  }

  // The closing line, or a line when the progress period has passed since the last one.
  enum class ProgressLine { kFinal, kWhenDue };

  void Progress(ProgressLine line) {
    const bool final_line = line == ProgressLine::kFinal;
    if (options_.progress_stream == nullptr) return;
    const auto now = Clock::now();
    if (!final_line && std::chrono::duration<double>(now - last_progress_).count() <
                           options_.progress_period) {
      return;
    }
    last_progress_ = now;
    const double elapsed = Seconds();
    const PointRecord* best = BestFeasible();
    const int done = static_cast<int>(points_.size());
    const int live_done = done - replayed_;
    const double per_eval = live_done > 0 ? elapsed / live_done : 0.0;
    double min_margin = std::numeric_limits<double>::quiet_NaN();
    if (best != nullptr) {
      // Relative margin G / K_min as (K - K_min)/K_min = -c K/K_min ... reported as -constraint
      // (the slack of ((1+m) K_min - K)/K <= 0).
      min_margin = std::numeric_limits<double>::infinity();
      for (const double c : best_constraints_) min_margin = std::min(min_margin, -c);
    }
    fmt::print(options_.progress_stream,
               "tune: {} evals {}/{} | sims {} | best {} | min slack {} | {:.1f} sims/s | failures {} | "
               "{:.0f} s, ETA {:.0f} s\n",
               final_line ? "done," : "", done, max_evals_,
               std::max(simulations_, running_simulations_),
               best ? fmt::format("{:.6g} (eval {})", best->cost, best->index)
                    : std::string("none feasible"),
               best ? fmt::format("{:.3g}", min_margin) : std::string("-"),
               elapsed > 0.0
                   ? static_cast<double>(std::max(simulations_, running_simulations_)) / elapsed
                   : 0.0,
               FailureSummary(failures_), elapsed,
               std::max(0, max_evals_ - done) * per_eval);
    std::fflush(options_.progress_stream);
  }

  // --- NLopt stages --------------------------------------------------------------------------
  struct Callback {
    Search* search;
    nlopt::opt* opt;
    const char* stage;
    std::vector<double> last_x;
    double last_cost = 0.0;
    bool last_feasible = false;
    std::vector<double> last_constraints;
    std::exception_ptr error;
    bool budget_spent = false;
    bool interrupted = false;
  };

  static bool EvaluateInto(Callback* cb, const double* x, unsigned n) {
    std::vector<double> point(x, x + n);
    if (point == cb->last_x) return true;
    // A point evaluated before (ISRES re-proposes its initial x, COBYLA its start) is answered
    // from memory: no simulation, no evaluation counted. Deterministic, and the same on resume.
    if (const auto it = cb->search->memo_.find(point); it != cb->search->memo_.end()) {
      const PointRecord& p = cb->search->points_[it->second];
      cb->last_x = point;
      cb->last_cost = p.cost;
      cb->last_feasible = p.feasible;
      cb->last_constraints = p.constraints;
      return true;
    }
    try {
      cb->search->EvaluateBatch({point}, cb->stage);
      cb->last_x = point;
      cb->last_cost = cb->search->points_.back().cost;
      cb->last_feasible = cb->search->points_.back().feasible;
      cb->last_constraints = cb->search->last_constraints_;
      return true;
    } catch (const BudgetSpent&) {
      cb->budget_spent = true;
    } catch (const Interrupted&) {
      cb->interrupted = true;
    } catch (...) {
      cb->error = std::current_exception();
    }
    cb->opt->force_stop();
    return false;
  }

  static double Objective(unsigned n, const double* x, double* grad, void* data) {
    (void)grad;  // derivative-free algorithms only
    auto* cb = static_cast<Callback*>(data);
    if (!EvaluateInto(cb, x, n)) return HUGE_VAL;
    return cb->last_cost;
  }

  static double PenalisedObjective(unsigned n, const double* x, double* grad, void* data) {
    (void)grad;
    auto* cb = static_cast<Callback*>(data);
    if (!EvaluateInto(cb, x, n)) return HUGE_VAL;
    return PenalisedCost(cb->last_cost, cb->last_feasible, MaxViolation(cb->last_constraints),
                         cb->search->problem_.objective.failure_penalty);
  }

  static void Constraints(unsigned m, double* result, unsigned n, const double* x, double* grad,
                          void* data) {
    (void)grad;
    auto* cb = static_cast<Callback*>(data);
    if (!EvaluateInto(cb, x, n)) {
      for (unsigned i = 0; i < m; ++i) result[i] = 1.0;
      return;
    }
    for (unsigned i = 0; i < m; ++i) result[i] = cb->last_constraints[i];
  }

  enum class ConstraintHandling { kNative, kPenalty };

  void RunOptimizer(nlopt::opt* opt, std::vector<double> x, const std::string& stage,
                    ConstraintHandling handling) {
    Callback cb{this, opt, stage.c_str(), {}, 0.0, false, {}, nullptr, false, false};
    opt->set_lower_bounds(lower_);
    opt->set_upper_bounds(upper_);
    if (handling == ConstraintHandling::kPenalty) {
      opt->set_min_objective(&Search::PenalisedObjective, &cb);
    } else {
      opt->set_min_objective(&Search::Objective, &cb);
      const std::size_t m = problem_.set.scenarios.empty()
                                ? 0
                                : 2 * problem_.decision.start_gains.controller.load.size();
      opt->add_inequality_mconstraint(&Search::Constraints, &cb, std::vector<double>(m, 0.0));
    }
    double f = 0.0;
    OptimizerOutcome outcome = OptimizerOutcome::kFailure;
    try {
      outcome = OutcomeOf(opt->optimize(x, f));
    } catch (const nlopt::forced_stop&) {
      outcome = OptimizerOutcome::kForcedStop;
    } catch (const nlopt::roundoff_limited&) {
      outcome = OptimizerOutcome::kRoundoffLimited;
    } catch (const std::runtime_error&) {
      // NLopt's generic failure after a forced stop or an internal limit; our own records are
      // the result, so nothing is lost.
      outcome = OptimizerOutcome::kFailure;
    }
    optimizer_stops_.push_back({stage, outcome});
    if (cb.error) std::rethrow_exception(cb.error);
    if (cb.interrupted) throw Interrupted{};
    if (cb.budget_spent) throw BudgetSpent{};
  }

  // CMA-ES from the best point so far (or the box's centre) in the log10 box's unit cube, a
  // generation per batch, ranked by the penalised cost; restarts: search_cmaes.h.
  void CmaesStage() {
    const std::size_t n = lower_.size();
    const SearchSpec& search = problem_.search;
    const std::vector<double> from =
        std::min_element(points_.begin(), points_.end(), BetterPoint)->x;
    CmaesRunSettings run{.sigma = search.global_sigma, .population = search.global_population,
                         .seed = seed_, .max_resamples = search.global_resamples,
                         .restarts = search.global_restarts, .stall = search.global_stall,
                         .growth = search.global_growth};
    const bool centre = search.global_from == CmaesStart::kCentre;
    for (std::size_t i = 0; i < n; ++i) {
      run.mean.push_back(centre ? 0.5 : (from[i] - lower_[i]) / (upper_[i] - lower_[i]));
    }
    if (search.global_sigma_of == SigmaOf::kShortest) run.scales = ShortestRangeScales(lower_, upper_);
    RestartingCmaEs cma(std::move(run));
    std::string stage(GlobalAlgorithmName(GlobalAlgorithm::kCmaes));
    const int last = static_cast<int>(points_.size()) + search.global_evals;
    while (static_cast<int>(points_.size()) < last) {
      std::vector<std::vector<double>> xs = cma.Ask();
      if (static_cast<int>(points_.size() + xs.size()) > last) break;  // no partial generation
      for (std::vector<double>& u : xs) {
        for (std::size_t i = 0; i < n; ++i) u[i] = lower_[i] + u[i] * (upper_[i] - lower_[i]);
      }
      const std::vector<PointRecord> got = EvaluateBatch(xs, stage);
      if (got.size() < xs.size()) throw BudgetSpent{};
      std::vector<double> fitness;
      for (const PointRecord& p : got) {
        fitness.push_back(PenalisedCost(p.cost, p.feasible, p.violation,
                                        problem_.objective.failure_penalty));
      }
      if (cma.Tell(fitness, last - static_cast<int>(points_.size()))) {
        optimizer_stops_.push_back({stage, OptimizerOutcome::kStalled});
        stage = "cmaes_restart";
      }
      cmaes_deviations_ = cma.StandardDeviations();
    }
    optimizer_stops_.push_back({stage, OptimizerOutcome::kMaxevalReached});
  }

  // ISRES handles the constraints itself (stochastic ranking); CRS2-LM and ESCH know bounds
  // only and search the penalised cost.
  void GlobalStage() {
    const GlobalAlgorithm algorithm = problem_.search.global_algorithm;
    if (algorithm == GlobalAlgorithm::kCmaes) {
      CmaesStage();
      return;
    }
    const unsigned n = static_cast<unsigned>(lower_.size());
    nlopt::srand(static_cast<unsigned long>(seed_));
    nlopt::opt opt(GlobalAlgorithmId(algorithm), n);
    opt.set_maxeval(problem_.search.global_evals);
    if (problem_.search.global_population > 0) {
      opt.set_population(static_cast<unsigned>(problem_.search.global_population));
    }
    const PointRecord* best = BestFeasible();
    RunOptimizer(&opt, best ? best->x : points_.front().x,
                 std::string(GlobalAlgorithmName(algorithm)),
                 algorithm == GlobalAlgorithm::kIsres ? ConstraintHandling::kNative
                                                      : ConstraintHandling::kPenalty);
  }

  void LocalStages() {
    std::vector<PointRecord> ranked = points_;
    std::sort(ranked.begin(), ranked.end(), BetterPoint);
    std::vector<std::vector<double>> starts;
    for (const PointRecord& p : ranked) {
      if (static_cast<int>(starts.size()) >= problem_.search.local_starts) break;
      if (std::find(starts.begin(), starts.end(), p.x) == starts.end()) starts.push_back(p.x);
    }
    double step = problem_.search.local_step;
    for (const std::vector<double>& x0 : starts) LocalRun(x0, step);
    // Restarts from the best point so far, each with half the previous initial step: a
    // local method that converged (or stalled) looks again closer in.
    for (int k = 0; k < problem_.search.local_restarts; ++k) {
      step *= 0.5;
      std::vector<PointRecord> now = points_;
      LocalRun(std::min_element(now.begin(), now.end(), BetterPoint)->x, step);
    }
  }

  void LocalRun(const std::vector<double>& x0, double step_fraction) {
    const unsigned n = static_cast<unsigned>(lower_.size());
    const std::vector<double> step = LocalSteps(
        lower_, upper_, step_fraction, problem_.search.local_step,
        problem_.search.local_step_of == LocalStepOf::kCmaes ? cmaes_deviations_
                                                             : std::vector<double>{});
    const LocalAlgorithm algorithm = problem_.search.local_algorithm;
    const std::string name(LocalAlgorithmName(algorithm));
    const nlopt::algorithm local_id = LocalAlgorithmId(algorithm);
    const bool penalty = problem_.search.local_constraints == LocalConstraints::kPenalty;
    // COBYLA takes the constraints itself; the others are wrapped in AUGLAG below.
    if (penalty || algorithm == LocalAlgorithm::kCobyla) {
      nlopt::opt opt(local_id, n);
      opt.set_maxeval(problem_.search.local_evals);
      opt.set_initial_step(step);
      opt.set_xtol_abs(1e-4);
      RunOptimizer(&opt, x0, penalty ? name + "_penalty" : name,
                   penalty ? ConstraintHandling::kPenalty : ConstraintHandling::kNative);
      return;
    }
    nlopt::opt opt(nlopt::AUGLAG, n);
    nlopt::opt local(local_id, n);
    local.set_xtol_abs(1e-4);
    local.set_initial_step(step);
    local.set_maxeval(problem_.search.local_evals);
    opt.set_local_optimizer(local);
    opt.set_maxeval(problem_.search.local_evals);
    RunOptimizer(&opt, x0, "auglag_" + name, ConstraintHandling::kNative);
  }

  const TuningProblem& problem_;
  const EvaluationSettings settings_;  // of problem_, for every batch
  const TuneOptions& options_;
  BatchEvaluator& evaluator_;
  Clock::time_point start_;
  Clock::time_point last_progress_;
  int max_evals_ = 0;
  std::uint64_t seed_ = 0;
  std::vector<std::string> labels_;
  std::string hash_;
  std::vector<double> lower_, upper_;
  std::vector<RecordedEvaluation> replay_;
  std::FILE* history_ = nullptr;
  std::vector<PointRecord> points_;
  std::map<std::vector<double>, std::size_t> memo_;  // x -> index in points_
  std::vector<double> last_constraints_;
  std::vector<double> best_constraints_;
  // The CMA-ES stage's last standard deviation of each variable, as a fraction of its
  // range (empty before or without a CMA-ES stage): the local step of `step_of: cmaes`.
  std::vector<double> cmaes_deviations_;
  long simulations_ = 0;
  long running_simulations_ = 0;  // inside a batch, for the progress line only
  FailureCounts failures_{};
  int replayed_ = 0;
  StopReason stop_reason_ = StopReason::kMaxEvals;
  std::vector<OptimizerStop> optimizer_stops_;
};

}  // namespace

std::vector<std::string> DecisionLabels(const DecisionSpace& decision) {
  std::vector<std::string> labels;
  for (const FreeGain& f : decision.free) {
    std::string s;
    for (const std::string& n : f.subsystems) s += (s.empty() ? "" : "+") + n;
    labels.push_back(s + "." + f.gain);
  }
  return labels;
}

std::string ProblemHash(const TuningProblem& problem) {
  return core::HashText(problem.files.text + "\n--plant--\n" + problem.files.plant_text +
                        "\n--start--\n" + io::FormatGainsFile(problem.decision.start_gains));
}

TuneResult Tune(const TuningProblem& problem, const TuneOptions& options,
                BatchEvaluator& evaluator) {
  Search search(problem, options, evaluator);
  return search.Run();
}

CandidateEvaluation EvaluateController(const TuningProblem& problem,
                                       const controllers::ControllerConfig& controller,
                                       BatchEvaluator& evaluator) {
  const EvaluationSettings settings = EvaluationSettingsOf(problem);
  return Aggregate(settings, controller,
                   evaluator.Evaluate(settings, JobsFor(problem.set.scenarios, controller)));
}

}  // namespace ninatune::tuners
