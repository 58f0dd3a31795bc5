#include "tuners/verification.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "src/io/text_file.h"
#include "tuners/tuner.h"
#include "tuners/tuning_history.h"

namespace ninatune::tuners {
namespace {

simulation::Scenario DefaultScenario(const models::FlexiblePlant& plant) {
  simulation::Scenario s;
  s.output_period = 1e-3;
  if (std::holds_alternative<models::TwoLinkFlexibleArm<double>>(plant)) {
    // Paper Section 6.2: alpha_r1 = pi/6 (1 + sin 2t), alpha_r2 = pi/6 (1 + cos 2t).
    s.name = "section6_sinusoid";
    s.duration = 10.0;
    const double a = std::numbers::pi / 6.0;
    s.reference = {{controllers::SinusoidReference{a, a, 2.0, 0.0}, 0.0},
                   {controllers::SinusoidReference{a, a, 2.0, std::numbers::pi / 2.0}, 0.0}};
    s.steady_state_start = 4.0;
    s.estimation_steady_start = 4.0;
  } else {
    // Paper Section 7.2: hold to 3 s, 18 deg/s to 90 deg, swing 21.6 deg at 0.8 Hz.
    s.name = "section7_ramp_swing";
    s.duration = 20.0;
    controllers::RampSwingReference r;
    r.start = 0.0;
    r.ramp_start_time = 3.0;
    r.rate = 18.0 * std::numbers::pi / 180.0;
    r.target = std::numbers::pi / 2.0;
    r.amplitude = 0.12 * std::numbers::pi;
    r.frequency = 0.8;
    s.reference = {{r, 0.0}};
    s.steady_state_start = 10.0;
    s.estimation_steady_start = 10.0;
  }
  return s;
}

}  // namespace

TuningProblem DefaultVerificationProblem(const std::string& plant_path,
                                         const io::GainsFile& gains) {
  TuningProblem p;
  p.source = "(default verification set)";
  p.plant_path = plant_path;
  p.plant_text = io::ReadTextFile(plant_path);
  p.plant = io::FlexiblePlantOrThrow(io::LoadPlantFile(plant_path), plant_path);
  p.start_gains = gains;
  p.mode = simulation::ControlMode::kContinuous;
  p.simulation.mode = p.mode;
  p.simulation.record_trace = true;
  p.simulation.wall_clock_budget = 120.0;
  p.scenarios.push_back({"", p.plant, DefaultScenario(p.plant)});
  p.scenarios.back().name = p.scenarios.back().scenario.name;
  p.objective.itae.weight = 1.0;
  return p;
}

VerificationReport VerifyGains(const TuningProblem& problem,
                               const controllers::ControllerConfig& controller,
                               std::optional<double> sample_time, BatchEvaluator& evaluator) {
  VerificationReport report;
  report.required_margin = problem.theorem2_margin;
  const std::vector<std::string> names = SubsystemNames(controller);
  const bool primary_sampled = problem.mode == simulation::ControlMode::kSampled;
  const std::string primary_mode =
      primary_sampled ? fmt::format("sampled T_c = {:g} s", problem.simulation.sample_time)
                      : std::string("continuous");
  const CandidateEvaluation primary = EvaluateController(problem, controller, evaluator);
  for (std::size_t k = 0; k < names.size(); ++k) {
    SubsystemVerification v;
    v.name = names[k];
    v.theorem2 = primary.theorem2[k];
    for (const ScenarioOutcome& o : primary.outcomes) {
      v.max_abs_xi = std::max(v.max_abs_xi, o.max_abs_xi_steady[k]);
    }
    bool all_finished = true;
    for (const ScenarioOutcome& o : primary.outcomes) {
      all_finished = all_finished && o.status == simulation::SimulationStatus::kOk;
    }
    if (!all_finished) {
      report.reasons.push_back(fmt::format(
          "{}: Theorem 2 not established: W_s, F_s are unknown because a scenario did not finish",
          v.name));
    } else if (!v.theorem2.holds) {
      report.reasons.push_back(fmt::format(
          "{}: Theorem 2 fails: K = {:.6g} is not above (1 + {:g}) K_min = {:.6g}", v.name,
          v.theorem2.k, problem.theorem2_margin, (1.0 + problem.theorem2_margin) * v.theorem2.k_min));
    } else if (!(v.max_abs_xi <= v.theorem2.ultimate_xi_bound)) {
      report.reasons.push_back(fmt::format("{}: largest |xi| after t_M1 {:.6g} exceeds the bound {:.6g}",
                                           v.name, v.max_abs_xi, v.theorem2.ultimate_xi_bound));
    }
    report.subsystems.push_back(v);
  }
  const auto add_scenarios = [&](const CandidateEvaluation& e, const std::string& mode) {
    for (std::size_t s = 0; s < e.outcomes.size(); ++s) {
      const ScenarioOutcome& o = e.outcomes[s];
      ScenarioVerification sv{problem.scenarios[s].name, mode, simulation::StatusName(o.status), 0.0};
      for (std::size_t k = 0; k < names.size(); ++k) {
        if (names[k].rfind("load_", 0) == 0) {
          sv.max_abs_load_error_deg = std::max(sv.max_abs_load_error_deg, o.max_abs_error_deg[k]);
        }
      }
      if (o.status != simulation::SimulationStatus::kOk) {
        report.reasons.push_back(fmt::format("scenario {} ({}): {} at t = {:.4g} s", sv.scenario,
                                             mode, sv.status, o.end_time));
      }
      report.scenarios.push_back(sv);
    }
  };
  add_scenarios(primary, primary_mode);

  const std::optional<double> tc = sample_time ? sample_time : controller.sample_time;
  if (!tc) {
    report.sampled_note =
        "no --sample-time and no sample_time in the gains file: continuous-only gains, sampled "
        "check skipped";
  } else if (primary_sampled && *tc == problem.simulation.sample_time) {
    report.sampled_checked = true;
    report.sample_time = *tc;
    for (SubsystemVerification& v : report.subsystems) v.max_abs_xi_sampled = v.max_abs_xi;
    report.sampled_note = "the scenario set already ran sampled at this T_c";
  } else {
    report.sampled_checked = true;
    report.sample_time = *tc;
    TuningProblem sampled = problem;
    sampled.mode = simulation::ControlMode::kSampled;
    sampled.simulation.mode = simulation::ControlMode::kSampled;
    sampled.simulation.sample_time = *tc;
    const CandidateEvaluation e = EvaluateController(sampled, controller, evaluator);
    add_scenarios(e, fmt::format("sampled T_c = {:g} s", *tc));
    for (std::size_t k = 0; k < names.size(); ++k) {
      SubsystemVerification& v = report.subsystems[k];
      for (const ScenarioOutcome& o : e.outcomes) {
        v.max_abs_xi_sampled = std::max(v.max_abs_xi_sampled, o.max_abs_xi_steady[k]);
      }
      bool all_ok = true;
      for (const ScenarioOutcome& o : e.outcomes) all_ok = all_ok && o.status == simulation::SimulationStatus::kOk;
      if (all_ok && v.theorem2.holds && !(v.max_abs_xi_sampled <= v.theorem2.ultimate_xi_bound)) {
        report.reasons.push_back(fmt::format(
            "{}: sampled at T_c = {:g} s, largest |xi| after t_M1 {:.6g} exceeds the bound {:.6g}",
            v.name, *tc, v.max_abs_xi_sampled, v.theorem2.ultimate_xi_bound));
      }
    }
  }
  report.holds = report.reasons.empty();
  return report;
}

std::string VerificationJson(const VerificationReport& r) {
  std::string out = fmt::format("{{\"holds\":{},\"required_relative_margin\":{},", r.holds ? "true" : "false",
                                JsonNumber(r.required_margin));
  out += fmt::format("\"sampled_checked\":{},\"sample_time\":{},\"sampled_note\":{},",
                     r.sampled_checked ? "true" : "false",
                     r.sampled_checked ? JsonNumber(r.sample_time) : std::string("null"),
                     JsonString(r.sampled_note));
  out += "\"subsystems\":[";
  for (std::size_t k = 0; k < r.subsystems.size(); ++k) {
    const SubsystemVerification& v = r.subsystems[k];
    out += fmt::format(
        "{}{{\"name\":{},\"K\":{},\"K_min\":{},\"margin\":{},\"W_s\":{},\"F_s\":{},"
        "\"xi_bound\":{},\"max_abs_xi\":{},\"max_abs_xi_sampled\":{},\"holds\":{}}}",
        k ? "," : "", JsonString(v.name), JsonNumber(v.theorem2.k), JsonNumber(v.theorem2.k_min),
        JsonNumber(v.theorem2.margin), JsonNumber(v.theorem2.bounds.alternating),
        JsonNumber(v.theorem2.bounds.steady), JsonNumber(v.theorem2.ultimate_xi_bound),
        JsonNumber(v.max_abs_xi), JsonNumber(v.max_abs_xi_sampled),
        v.theorem2.holds ? "true" : "false");
  }
  out += "],\"scenarios\":[";
  for (std::size_t s = 0; s < r.scenarios.size(); ++s) {
    const ScenarioVerification& v = r.scenarios[s];
    out += fmt::format("{}{{\"scenario\":{},\"mode\":{},\"status\":{},\"max_abs_load_error_deg\":{}}}",
                       s ? "," : "", JsonString(v.scenario), JsonString(v.mode),
                       JsonString(v.status), JsonNumber(v.max_abs_load_error_deg));
  }
  out += "],\"reasons\":[";
  for (std::size_t i = 0; i < r.reasons.size(); ++i) {
    out += (i ? "," : "") + JsonString(r.reasons[i]);
  }
  return out + "]}\n";
}

}  // namespace ninatune::tuners
