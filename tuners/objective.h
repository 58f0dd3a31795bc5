// The robust objective over a scenario set (DESIGN.md section 7) and the Theorem-2
// constraints of one candidate.
//
// Per scenario s, the weighted, scaled sum of the terms of the problem file:
//
//   c_s = sum_terms weight * value_s / scale
//
// with the tracking terms (ITAE, ISE, max |e| after t_M1 in degrees, convergence time CTP)
// summed over the load subsystems, chattering (total variation of torque per second) and peak
// torque over the motor subsystems, and the estimation error max |F - F_hat| after t_M2 over
// every subsystem. A simulation that does not finish (diverged, solver_failed, non_finite,
// budget_exceeded) costs
//
//   c_s = failure_penalty * (2 - t_end / duration)
//
// so a run that fails later is still ranked above one that fails at once, and every failure
// costs more than any finished run of ordinary size. The candidate's cost aggregates c_s in
// scenario order: the mean, or the worst case (max). Failed scenarios make the candidate
// infeasible (every Theorem-2 constraint is set to +1).
//
// Theorem 2 uses W_s, F_s merged (max) over the finished scenarios of the set, so it holds
// for the whole set at once.
//
// Thread safety: EvaluateScenario and Aggregate are pure functions of their arguments.
#pragma once

#include <array>
#include <iterator>
#include <string>
#include <vector>

#include "src/controllers/controller_config.h"
#include "src/simulation/trace.h"
#include "tuners/theorem2_bound.h"
#include "tuners/tuning_problem.h"

namespace ninatune::tuners {

// Subsystem names of a controller in the file order load_1, motor_1, load_2, ...
std::vector<std::string> SubsystemNames(const controllers::ControllerConfig& controller);

// What one (gains, scenario) simulation contributes. Plain data: this is what a distributed
// executor would send back.
struct ScenarioOutcome {
  simulation::SimulationStatus status = simulation::SimulationStatus::kOk;
  double end_time = 0.0;  // s
  double cost = 0.0;      // c_s above
  // Per subsystem (SubsystemNames order):
  std::vector<NonlinearityBounds> bounds;
  std::vector<double> max_abs_xi_steady;  // max |xi| after t_M1, rad/s
  std::vector<double> max_abs_error_deg;  // max |e| after t_M1, deg
  double wall_seconds = 0.0;
  // Integrator work of the simulation, so that a slow candidate can be told apart from a slow
  // machine (the tuning history writes the kSolverCounterFields with a history key).
  simulation::SolverCounters counters;
  bool cancelled = false;  // not run: the batch was cancelled (BatchEvaluator::Evaluate)
};

// The integrator counters of a SolverCounters: every member once, in the order the tuning
// history writes them (`history_key`; nullptr: not in the history) and the outcome codec sends
// them.
struct SolverCounterField {
  const char* history_key;
  long simulation::SolverCounters::*member;
};
inline constexpr SolverCounterField kSolverCounterFields[] = {
    {"steps", &simulation::SolverCounters::steps},
    {"error_test_failures", &simulation::SolverCounters::error_test_failures},
    {"jacobians", &simulation::SolverCounters::jacobian_evaluations},
    {"rhs", &simulation::SolverCounters::rhs_evaluations},
    {"nonlinear_failures", &simulation::SolverCounters::nonlinear_failures},
    {nullptr, &simulation::SolverCounters::linear_setups},
    {nullptr, &simulation::SolverCounters::restarts},
};
static_assert(sizeof(simulation::SolverCounters) == std::size(kSolverCounterFields) * sizeof(long),
              "kSolverCounterFields lists every member of SolverCounters");

// What evaluating a (gains, scenario) pair needs beyond the pair: how the scenario runs and
// how its run is scored. A tuning problem has one (EvaluationSettingsOf); verification builds
// its own (tuners/verification.h), and a sampled check or a sample-rate trial is a copy with
// `simulation` changed. Small plain data: copying it copies no scenario or plant.
struct EvaluationSettings {
  simulation::SimulationOptions simulation;  // mode, T_c, tolerances, budget
  // Terms, aggregation, failure penalty; the Theorem-2 margin m of Aggregate's constraints and
  // how W_s, F_s are estimated from a run.
  ObjectiveSpec objective;
};

// The settings of `problem`'s own runs: its `runs` and `objective`.
EvaluationSettings EvaluationSettingsOf(const TuningProblem& problem);

// Runs one scenario and scores it. Pure: safe to call from several threads.
ScenarioOutcome EvaluateScenario(const EvaluationSettings& settings,
                                 const controllers::ControllerConfig& controller,
                                 const TuningScenario& scenario);

// Number of failed simulations, by kind (index = SimulationStatus, 0 = ok is unused).
using FailureCounts = std::array<long, 5>;

struct CandidateEvaluation {
  double cost = 0.0;
  std::vector<double> scenario_costs;
  std::vector<Theorem2Check> theorem2;  // per subsystem
  std::vector<double> constraints;      // per subsystem, <= 0 feasible
  bool feasible = false;                // every scenario finished and every constraint holds
  FailureCounts failures{};
  std::vector<ScenarioOutcome> outcomes;
};

// Aggregates the outcomes of one candidate (in scenario order).
CandidateEvaluation Aggregate(const EvaluationSettings& settings,
                              const controllers::ControllerConfig& controller,
                              std::vector<ScenarioOutcome> outcomes);

}  // namespace ninatune::tuners
