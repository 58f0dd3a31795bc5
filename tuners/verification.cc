#include "tuners/verification.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "src/core/check.h"
#include "src/core/input_error.h"
#include "src/io/json_value.h"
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

void RequireNinaGains(const controllers::ControllerConfig& controller, const std::string& source) {
  if (controller.type == controllers::ControllerType::kNina) return;
  throw core::InputError(source, 0, "controller.type",
                         fmt::format("verification checks Theorem 2, a bound on NINA gains; found "
                                     "'{}' (simulate and compare run any controller)",
                                     controllers::ControllerTypeName(controller.type)));
}

VerificationSet DefaultVerificationSet(const std::string& plant_path) {
  VerificationSet set;
  set.source = "(default verification set)";
  set.plant = io::FlexiblePlantOrThrow(
      io::ParsePlantFile(io::ReadTextFile(plant_path), plant_path), plant_path);
  set.settings.simulation.mode = simulation::ControlMode::kContinuous;
  set.settings.simulation.record_trace = true;
  set.settings.simulation.wall_clock_budget = 120.0;
  set.settings.objective.itae.weight = 1.0;
  set.scenarios.push_back({"", set.plant, DefaultScenario(set.plant)});
  set.scenarios.back().name = set.scenarios.back().scenario.name;
  return set;
}

VerificationSet VerificationSetOf(TuningProblem problem) {
  VerificationSet set;
  set.source = std::move(problem.files.source);
  set.source_text = std::move(problem.files.text);
  set.settings = EvaluationSettingsOf(problem);
  set.plant = std::move(problem.set.plant);
  set.scenarios = std::move(problem.set.scenarios);
  return set;
}

namespace {

// How the sampled check at T_c runs.
struct SampledPlan {
  enum class Kind { kSkipped, kSameAsPrimary, kSeparate };
  Kind kind = Kind::kSkipped;
  double sample_time = 0.0;
  std::string note;
};

SampledPlan PlanSampledCheck(const EvaluationSettings& settings,
                             const controllers::ControllerConfig& controller,
                             std::optional<double> sample_time) {
  SampledPlan plan;
  const std::optional<double> tc = sample_time ? sample_time : controller.sample_time;
  if (!tc) {
    plan.note =
        "no --sample-time and no sample_time in the gains file: continuous-only gains, sampled "
        "check skipped";
  } else if (settings.simulation.mode == simulation::ControlMode::kSampled &&
             *tc == settings.simulation.sample_time) {
    plan.kind = SampledPlan::Kind::kSameAsPrimary;
    plan.sample_time = *tc;
    plan.note = "the scenario set already ran sampled at this T_c";
  } else {
    plan.kind = SampledPlan::Kind::kSeparate;
    plan.sample_time = *tc;
  }
  return plan;
}

// The settings of the sampled check at T_c: `settings` run as a sampled controller.
EvaluationSettings SampledSettings(const EvaluationSettings& settings, double sample_time) {
  EvaluationSettings sampled = settings;
  sampled.simulation.mode = simulation::ControlMode::kSampled;
  sampled.simulation.sample_time = sample_time;
  return sampled;
}

bool AllFinished(const std::vector<ScenarioOutcome>& outcomes) {
  for (const ScenarioOutcome& o : outcomes) {
    if (o.status != simulation::SimulationStatus::kOk) return false;
  }
  return true;
}

// The checks of one scenario set: `primary` in the settings' mode, `sampled` at T_c when the
// plan runs it separately (else null). `scenario_names[s]` names outcome s.
VerificationReport Judge(const EvaluationSettings& settings,
                         const std::vector<std::string>& scenario_names,
                         const controllers::ControllerConfig& controller, const SampledPlan& plan,
                         std::vector<ScenarioOutcome> primary,
                         const std::vector<ScenarioOutcome>* sampled) {
  VerificationReport report;
  report.required_margin = settings.objective.theorem2_margin;
  const std::vector<std::string> names = SubsystemNames(controller);
  const std::string primary_mode =
      settings.simulation.mode == simulation::ControlMode::kSampled
          ? fmt::format("sampled T_c = {:g} s", settings.simulation.sample_time)
          : std::string("continuous");
  const bool all_finished = AllFinished(primary);
  const CandidateEvaluation evaluation = Aggregate(settings, controller, std::move(primary));
  for (std::size_t k = 0; k < names.size(); ++k) {
    SubsystemVerification v;
    v.name = names[k];
    v.theorem2 = evaluation.theorem2[k];
    for (const ScenarioOutcome& o : evaluation.outcomes) {
      v.max_abs_xi = std::max(v.max_abs_xi, o.max_abs_xi_steady[k]);
    }
    if (!all_finished) {
      report.reasons.push_back(fmt::format(
          "{}: Theorem 2 not established: W_s, F_s are unknown because a scenario did not finish",
          v.name));
    } else if (!v.theorem2.holds) {
      report.reasons.push_back(fmt::format(
          "{}: Theorem 2 fails: K = {:.6g} is not above (1 + {:g}) K_min = {:.6g}", v.name,
          v.theorem2.k, settings.objective.theorem2_margin,
          (1.0 + settings.objective.theorem2_margin) * v.theorem2.k_min));
    } else if (!(v.max_abs_xi <= v.theorem2.ultimate_xi_bound)) {
      report.reasons.push_back(fmt::format("{}: largest |xi| after t_M1 {:.6g} exceeds the bound {:.6g}",
                                           v.name, v.max_abs_xi, v.theorem2.ultimate_xi_bound));
    }
    report.subsystems.push_back(v);
  }
  const auto add_scenarios = [&](const std::vector<ScenarioOutcome>& outcomes,
                                 const std::string& mode) {
    for (std::size_t s = 0; s < outcomes.size(); ++s) {
      const ScenarioOutcome& o = outcomes[s];
      ScenarioVerification sv{scenario_names[s], mode, o.status, 0.0};
      for (std::size_t k = 0; k < names.size(); ++k) {
        if (names[k].rfind("load_", 0) == 0) {
          sv.max_abs_load_error_deg = std::max(sv.max_abs_load_error_deg, o.max_abs_error_deg[k]);
        }
      }
      if (o.status != simulation::SimulationStatus::kOk) {
        report.reasons.push_back(fmt::format("scenario {} ({}): {} at t = {:.4g} s", sv.scenario,
                                             mode, simulation::StatusName(sv.status), o.end_time));
      }
      report.scenarios.push_back(sv);
    }
  };
  add_scenarios(evaluation.outcomes, primary_mode);

  report.sampled_note = plan.note;
  if (plan.kind == SampledPlan::Kind::kSameAsPrimary) {
    report.sampled_checked = true;
    report.sample_time = plan.sample_time;
    for (SubsystemVerification& v : report.subsystems) v.max_abs_xi_sampled = v.max_abs_xi;
  } else if (plan.kind == SampledPlan::Kind::kSeparate) {
    NINATUNE_CHECK(sampled != nullptr, "the sampled runs of a separate sampled check");
    report.sampled_checked = true;
    report.sample_time = plan.sample_time;
    add_scenarios(*sampled, fmt::format("sampled T_c = {:g} s", plan.sample_time));
    const bool all_ok = AllFinished(*sampled);
    for (std::size_t k = 0; k < names.size(); ++k) {
      SubsystemVerification& v = report.subsystems[k];
      for (const ScenarioOutcome& o : *sampled) {
        v.max_abs_xi_sampled = std::max(v.max_abs_xi_sampled, o.max_abs_xi_steady[k]);
      }
      if (all_ok && v.theorem2.holds && !(v.max_abs_xi_sampled <= v.theorem2.ultimate_xi_bound)) {
        report.reasons.push_back(fmt::format(
            "{}: sampled at T_c = {:g} s, largest |xi| after t_M1 {:.6g} exceeds the bound {:.6g}",
            v.name, plan.sample_time, v.max_abs_xi_sampled, v.theorem2.ultimate_xi_bound));
      }
    }
  }
  report.holds = report.reasons.empty();
  report.bounds_known = all_finished;
  return report;
}

// Nearest rank: the smallest value with at least q of the values at or below it.
double Percentile(const std::vector<double>& sorted, double q) {
  const std::size_t n = sorted.size();
  const std::size_t rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(n)));
  return sorted[std::clamp<std::size_t>(rank, 1, n) - 1];
}

// Every (sample, scenario) pair of samples first .. first + count - 1 as one scenario set,
// sample-major, and one verdict per sample with its index and parameters filled in. Only the
// scenarios are built per batch; the set's settings are shared by every batch.
std::vector<TuningScenario> BatchScenarios(const PlantSampler& sampler,
                                           const std::vector<const TuningScenario*>& base,
                                           int first, int count,
                                           std::vector<SampleVerdict>* verdicts) {
  std::vector<TuningScenario> batch;
  batch.reserve(static_cast<std::size_t>(count) * base.size());
  verdicts->assign(static_cast<std::size_t>(count), SampleVerdict{});
  for (int i = 0; i < count; ++i) {
    (*verdicts)[i].index = first + i;
    (*verdicts)[i].parameters = sampler.Parameters(first + i);
    const models::FlexiblePlant plant = sampler.Plant(first + i);
    for (const TuningScenario* s : base) {
      TuningScenario ts = *s;
      ts.plant = plant;
      ts.covariance_sample = first + i + 1;
      batch.push_back(std::move(ts));
    }
  }
  return batch;
}

// The sample's K / K_min (NaN when a run did not finish, infinite for K_min = 0) and its
// |xi| against the ultimate bound, per subsystem, from its verification `r`.
void AddMarginRatios(const VerificationReport& r, SampleVerdict* verdict) {
  SampleVerdict& v = *verdict;
  for (const SubsystemVerification& s : r.subsystems) {
    v.k_over_k_min.push_back(!v.bounds_known ? std::numeric_limits<double>::quiet_NaN()
                             : s.theorem2.k_min > 0.0
                                 ? s.theorem2.k / s.theorem2.k_min
                                 : std::numeric_limits<double>::infinity());
    v.xi_over_bound.push_back(s.max_abs_xi / s.theorem2.ultimate_xi_bound);
    if (r.sampled_checked) {
      v.xi_over_bound_sampled.push_back(s.max_abs_xi_sampled / s.theorem2.ultimate_xi_bound);
    }
  }
}

// Worst relative margin (ties: the first subsystem, then the first sample) and the spread
// of K / K_min over the samples whose bounds are known.
void SummariseKRatios(MonteCarloReport* monte_carlo) {
  MonteCarloReport& report = *monte_carlo;
  report.worst_relative_margin = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t k = 0; k < report.subsystem_names.size(); ++k) {
    KRatioSpread spread;
    spread.name = report.subsystem_names[k];
    std::vector<double> ratios;
    for (const SampleVerdict& v : report.verdicts) {
      if (!v.bounds_known) continue;
      const double ratio = v.k_over_k_min[k];
      ratios.push_back(ratio);
      const double relative_margin = ratio - 1.0;
      if (report.worst_sample < 0 || relative_margin < report.worst_relative_margin) {
        report.worst_relative_margin = relative_margin;
        report.worst_sample = v.index;
        report.worst_subsystem = spread.name;
      }
    }
    std::sort(ratios.begin(), ratios.end());
    spread.count = static_cast<int>(ratios.size());
    if (!ratios.empty()) {
      spread.min = ratios.front();
      spread.p05 = Percentile(ratios, 0.05);
      spread.median = Percentile(ratios, 0.5);
      spread.p95 = Percentile(ratios, 0.95);
      spread.max = ratios.back();
    }
    report.k_over_k_min.push_back(spread);
  }
}

}  // namespace

VerificationReport VerifyGains(const VerificationSet& set,
                               const controllers::ControllerConfig& controller,
                               std::optional<double> sample_time, BatchEvaluator& evaluator) {
  const SampledPlan plan = PlanSampledCheck(set.settings, controller, sample_time);
  std::vector<std::string> scenario_names;
  for (const TuningScenario& s : set.scenarios) scenario_names.push_back(s.name);
  std::vector<ScenarioOutcome> primary =
      evaluator.Evaluate(set.settings, JobsFor(set.scenarios, controller));
  std::vector<ScenarioOutcome> sampled;
  if (plan.kind == SampledPlan::Kind::kSeparate) {
    sampled = evaluator.Evaluate(SampledSettings(set.settings, plan.sample_time),
                                 JobsFor(set.scenarios, controller));
  }
  return Judge(set.settings, scenario_names, controller, plan, std::move(primary), &sampled);
}

MonteCarloReport VerifyMonteCarlo(const VerificationSet& set, const PlantSampler& sampler,
                                  const controllers::ControllerConfig& controller,
                                  const MonteCarloOptions& options, BatchEvaluator& evaluator) {
  if (options.samples < 1) {
    throw core::InputError("", 0, "--samples",
                           fmt::format("expected a number of samples >= 1, found {}", options.samples));
  }
  MonteCarloReport report;
  report.samples = options.samples;
  report.seed = options.seed;
  report.parameter_names = sampler.parameter_names();
  report.subsystem_names = SubsystemNames(controller);
  report.required_margin = set.settings.objective.theorem2_margin;
  const SampledPlan plan = PlanSampledCheck(set.settings, controller, options.sample_time);
  report.sampled_checked = plan.kind != SampledPlan::Kind::kSkipped;
  report.sample_time = plan.sample_time;
  report.sampled_note = plan.note;

  std::vector<const TuningScenario*> base;
  for (const TuningScenario& s : set.scenarios) {
    if (s.covariance_sample == 0) {
      base.push_back(&s);
      report.base_scenarios.push_back(s.name);
    }
  }
  NINATUNE_CHECK(!base.empty(), "a scenario set has at least one scenario of its own");
  const int per_sample = static_cast<int>(base.size());
  const int m = options.samples;
  const int batch_samples = options.samples_per_batch > 0
                                ? options.samples_per_batch
                                : std::max(64, (m + 15) / 16);
  const int passes = plan.kind == SampledPlan::Kind::kSeparate ? 2 : 1;
  MonteCarloProgress progress;
  progress.samples = m;
  progress.simulations_total = static_cast<long>(m) * per_sample * passes;
  const auto report_progress = [&] {
    if (options.on_progress) options.on_progress(progress);
  };

  // The settings of the sampled pass at T_c, made once for every batch.
  const std::optional<EvaluationSettings> sampled_settings =
      plan.kind == SampledPlan::Kind::kSeparate
          ? std::optional<EvaluationSettings>(SampledSettings(set.settings, plan.sample_time))
          : std::nullopt;
  for (int first = 0; first < m; first += batch_samples) {
    const int count = std::min(batch_samples, m - first);
    std::vector<SampleVerdict> verdicts;
    const std::vector<TuningScenario> batch = BatchScenarios(sampler, base, first, count, &verdicts);
    const long done_before = progress.simulations_done;
    const auto on_job_done = [&](long jobs_done) {
      progress.simulations_done = done_before + jobs_done;
      report_progress();
    };
    std::vector<ScenarioOutcome> primary =
        evaluator.Evaluate(set.settings, JobsFor(batch, controller), on_job_done);
    ++report.batches;
    progress.simulations_done = done_before + static_cast<long>(primary.size());
    std::vector<ScenarioOutcome> sampled;
    if (sampled_settings) {
      const long done_mid = progress.simulations_done;
      sampled = evaluator.Evaluate(*sampled_settings, JobsFor(batch, controller),
                                   [&](long jobs_done) {
                                     progress.simulations_done = done_mid + jobs_done;
                                     report_progress();
                                   });
      ++report.batches;
      progress.simulations_done = done_mid + static_cast<long>(sampled.size());
    }
    for (int i = 0; i < count; ++i) {
      const auto slice = [&](const std::vector<ScenarioOutcome>& all) {
        const auto begin = all.begin() + static_cast<std::ptrdiff_t>(i) * per_sample;
        return std::vector<ScenarioOutcome>(begin, begin + per_sample);
      };
      const std::vector<ScenarioOutcome> sampled_slice =
          passes == 2 ? slice(sampled) : std::vector<ScenarioOutcome>();
      std::vector<ScenarioOutcome> primary_slice = slice(primary);
      SampleVerdict& v = verdicts[i];
      v.bounds_known = AllFinished(primary_slice);
      const VerificationReport r = Judge(set.settings, report.base_scenarios, controller, plan,
                                         std::move(primary_slice), &sampled_slice);
      AddMarginRatios(r, &v);
      v.holds = r.holds;
      v.reasons = r.reasons;
      if (v.holds) {
        ++report.holding;
      } else {
        report.failing.push_back(v.index);
        ++progress.samples_failing;
      }
      report.verdicts.push_back(std::move(v));
    }
    progress.samples_judged = first + count;
    report_progress();
  }

  SummariseKRatios(&report);
  report.holds = report.failing.empty();
  return report;
}

std::optional<SampleRateResult> SearchSampleRate(const VerificationSet& set,
                                                 const controllers::ControllerConfig& controller,
                                                 std::optional<double> sample_time,
                                                 const VerificationReport& report,
                                                 SampleRateSearch search,
                                                 BatchEvaluator& evaluator) {
  controllers::ControllerConfig deployed = controller;
  if (sample_time) deployed.sample_time = sample_time;
  switch (search) {
    case SampleRateSearch::kOn:
      return FindMaxSafeSampleTime(set.scenarios, set.settings, deployed, UltimateXiBounds(report),
                                   evaluator);
    case SampleRateSearch::kAuto:
      if (!deployed.sample_time) return std::nullopt;
      return FindMaxSafeSampleTime(set.scenarios, set.settings, deployed, UltimateXiBounds(report),
                                   evaluator, AutoSampleRateOptions(*deployed.sample_time));
    case SampleRateSearch::kOff:
      break;
  }
  return std::nullopt;
}

std::vector<double> UltimateXiBounds(const VerificationReport& report) {
  std::vector<double> bounds;
  for (const SubsystemVerification& v : report.subsystems) {
    bounds.push_back(report.bounds_known ? v.theorem2.ultimate_xi_bound
                                         : std::numeric_limits<double>::infinity());
  }
  return bounds;
}

}  // namespace ninatune::tuners
