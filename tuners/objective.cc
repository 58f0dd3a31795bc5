#include "tuners/objective.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "src/metrics/tracking_metrics.h"
#include "src/simulation/simulator.h"

namespace ninatune::tuners {

std::vector<std::string> SubsystemNames(const controllers::ControllerConfig& controller) {
  std::vector<std::string> names;
  for (int j = 0; j < controller.num_joints(); ++j) {
    for (const controllers::SubsystemSide side : controllers::kSubsystemSides) {
      names.push_back(controllers::SubsystemName(side, j));
    }
  }
  return names;
}

namespace {

double MaxAbsAfter(const std::vector<double>& time, const std::vector<double>& a,
                   const std::vector<double>* b, double t_from) {
  double m = 0.0;
  const std::size_t n = std::min(time.size(), a.size());
  for (std::size_t i = 0; i < n; ++i) {
    if (time[i] <= t_from) continue;
    const double v = b != nullptr && i < b->size() ? a[i] - (*b)[i] : a[i];
    if (std::isnan(v)) return std::numeric_limits<double>::infinity();
    m = std::max(m, std::abs(v));
  }
  return m;
}

}  // namespace

EvaluationSettings EvaluationSettingsOf(const TuningProblem& problem) {
  return {SimulationOptionsOf(problem.runs), problem.objective};
}

ScenarioOutcome EvaluateScenario(const EvaluationSettings& settings,
                                 const controllers::ControllerConfig& controller,
                                 const TuningScenario& scenario) {
  const simulation::SimulationResult result =
      simulation::Simulate(scenario.plant, controller, scenario.scenario, settings.simulation);
  ScenarioOutcome out;
  out.status = result.status;
  out.end_time = result.end_time;
  out.wall_seconds = result.wall_seconds;
  out.counters = result.counters;
  const std::vector<std::string> names = SubsystemNames(controller);
  const simulation::Scenario& sc = scenario.scenario;
  metrics::MetricsOptions metric_options;
  metric_options.steady_state_start = sc.steady_state_start;
  metric_options.estimation_steady_start = sc.estimation_steady_start;
  const ObjectiveSpec& o = settings.objective;
  double cost = 0.0;
  const auto add = [&cost](const ObjectiveTerm& term, double value) {
    if (term.weight > 0.0) cost += term.weight * value / term.scale;
  };
  const std::vector<double>& time = result.trace.time;
  for (const std::string& name : names) {
    const simulation::SubsystemTrace* s = result.trace.Find(name);
    if (s == nullptr) {
      out.bounds.push_back({});
      out.max_abs_xi_steady.push_back(0.0);
      out.max_abs_error_deg.push_back(0.0);
      continue;
    }
    out.bounds.push_back(EstimateNonlinearityBounds(time, s->F, settings.objective.theorem2));
    out.max_abs_xi_steady.push_back(MaxAbsAfter(time, s->xi, nullptr, sc.steady_state_start));
    out.max_abs_error_deg.push_back(MaxAbsAfter(time, s->e, nullptr, sc.steady_state_start) *
                                    180.0 / std::numbers::pi);
    if (result.status != simulation::SimulationStatus::kOk) continue;
    const metrics::SubsystemMetrics m = metrics::ComputeSubsystemMetrics(time, *s, metric_options);
    if (!s->motor_side) {
      add(o.itae, m.itae);
      add(o.ise, m.ise);
      add(o.max_error, m.max_abs_deg);
      add(o.convergence_time, m.ctp_s);
    } else {
      add(o.chattering, m.tau_tv_per_s);
      add(o.peak_torque, m.peak_tau);
    }
    add(o.estimation_error, MaxAbsAfter(time, s->F, &s->F_hat, sc.estimation_steady_start));
  }
  if (result.status != simulation::SimulationStatus::kOk || !std::isfinite(cost)) {
    const double progress = sc.duration > 0.0 ? std::clamp(result.end_time / sc.duration, 0.0, 1.0)
                                              : 0.0;
    cost = o.failure_penalty * (2.0 - progress);
    if (result.status == simulation::SimulationStatus::kOk) {
      out.status = simulation::SimulationStatus::kNonFinite;
    }
  }
  out.cost = cost;
  return out;
}

CandidateEvaluation Aggregate(const EvaluationSettings& settings,
                              const controllers::ControllerConfig& controller,
                              std::vector<ScenarioOutcome> outcomes) {
  CandidateEvaluation c;
  const std::vector<std::string> names = SubsystemNames(controller);
  std::vector<NonlinearityBounds> merged(names.size());
  bool all_ok = true;
  double sum = 0.0;
  double worst = -std::numeric_limits<double>::infinity();
  for (const ScenarioOutcome& o : outcomes) {
    c.scenario_costs.push_back(o.cost);
    sum += o.cost;
    worst = std::max(worst, o.cost);
    if (o.status != simulation::SimulationStatus::kOk) {
      all_ok = false;
      ++c.failures[static_cast<std::size_t>(o.status)];
      continue;
    }
    for (std::size_t k = 0; k < names.size() && k < o.bounds.size(); ++k) {
      merged[k] = MergeBounds(merged[k], o.bounds[k]);
    }
  }
  c.cost = settings.objective.aggregation == Aggregation::kWorst
               ? worst
               : sum / static_cast<double>(std::max<std::size_t>(outcomes.size(), 1));
  bool holds = all_ok;
  for (std::size_t k = 0; k < names.size(); ++k) {
    const Theorem2Check check = CheckTheorem2(*FindGains(controller, names[k]), merged[k],
                                              settings.objective.theorem2_margin);
    Theorem2Check reported = check;
    // Without every run finished, W_s and F_s are unknown: the bound is not established.
    if (!all_ok) reported.holds = false;
    c.theorem2.push_back(reported);
    c.constraints.push_back(all_ok ? check.constraint : 1.0);
    holds = holds && check.holds;
  }
  c.feasible = holds;
  c.outcomes = std::move(outcomes);
  return c;
}

}  // namespace ninatune::tuners
