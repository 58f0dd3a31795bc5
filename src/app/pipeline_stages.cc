#include "src/app/pipeline_stages.h"

#include <fmt/format.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <tuple>
#include <utility>
#include <variant>

#include "identification/identify.h"
#include "src/app/evaluator.h"
#include "src/app/identify_outcome.h"
#include "src/app/interrupt.h"
#include "src/core/input_error.h"
#include "src/io/atomic_file.h"
#include "src/io/gains_file.h"
#include "src/io/plant_file.h"
#include "src/io/text_file.h"
#include "src/io/trace_csv.h"
#include "src/io/yaml_reader.h"
#include "src/simulation/simulator.h"
#include "tuners/batch_evaluator.h"
#include "tuners/c_controller_export.h"
#include "tuners/export_formats.h"
#include "tuners/tuner.h"
#include "tuners/tuning_history.h"
#include "tuners/tuning_problem.h"
#include "tuners/verification.h"

namespace ninatune::app {
namespace {

namespace fs = std::filesystem;
// The saved history of an interrupted tune stage, in the run's directory.
constexpr const char* kTuneCheckpoint = "tune.checkpoint.jsonl";
constexpr int kExitInterrupted = 130;
using tuners::JsonNumber;
using tuners::JsonString;

constexpr int kExitFailure = 1;
constexpr int kExitBoundViolated = 3;
constexpr const char* kPython = "/usr/bin/python3";  // Debian's, with matplotlib

std::string Path(const std::string& dir, const std::string& name) {
  return (fs::path(dir) / name).string();
}

template <typename T, typename F>
std::string JsonList(const std::vector<T>& items, F&& format) {
  std::string s = "[";
  for (std::size_t i = 0; i < items.size(); ++i) s += (i ? "," : "") + format(items[i]);
  return s + "]";
}

std::string JsonNumbers(const std::vector<double>& v) {
  return JsonList(v, [](double x) { return JsonNumber(x); });
}

std::string JsonStrings(const std::vector<std::string>& v) {
  return JsonList(v, [](const std::string& x) { return JsonString(x); });
}

// ---------------------------------------------------------------------------------------
// identify

std::string LogJson(const std::string& role, const std::string& path,
                    identification::ModelKind kind, const identification::ExperimentSpec& spec) {
  const identification::ExperimentLog log = identification::LoadExperimentLog(path, kind, spec);
  std::vector<std::string> channels;
  for (const auto& [name, samples] : log.signals) channels.push_back(name);
  std::string metadata = "{";
  for (const auto& [key, value] : log.metadata) {
    metadata += (metadata.size() > 1 ? "," : "") + JsonString(key) + ":" + JsonString(value);
  }
  metadata += "}";
  const auto& t = log.at("t");
  return fmt::format(
      "{{\"role\":{},\"path\":{},\"hash\":{},\"rows\":{},\"duration\":{},\"sample_time\":{},"
      "\"max_jitter\":{},\"channels\":{},\"metadata\":{},\"checks\":{}}}",
      JsonString(role), JsonString(path), JsonString(tuners::HashText(io::ReadTextFile(path))),
      log.size(), JsonNumber(t.empty() ? 0.0 : t.back() - t.front()), JsonNumber(log.sample_time),
      JsonNumber(log.max_jitter), JsonStrings(channels), metadata,
      JsonStrings({"required columns present", "time strictly increasing",
                   "sampling uniform enough", "all values finite"}));
}

// One JSON object per (log, channel set) of `results`, appended to `out`.
void AppendFitsJson(const std::string& role,
                    const std::vector<identification::ValidationResult>& results,
                    std::vector<std::string>* out) {
  for (const identification::ValidationResult& v : results) {
    out->push_back(fmt::format(
        "{{\"role\":{},\"source\":{},\"channels\":{}}}", JsonString(role), JsonString(v.source),
        JsonList(v.channels, [](const identification::ChannelValidation& c) {
          return fmt::format(
              "{{\"name\":{},\"fit_percent\":{},\"rmse\":{},\"white\":{},\"lags_outside\":{}}}",
              JsonString(c.name), JsonNumber(c.fit_percent), JsonNumber(c.rmse),
              c.white ? "true" : "false", c.lags_outside);
        })));
  }
}

// identify/numerical_outcomes.json: faults by kind and in full, the parameters that are not
// identifiable, residual evaluations (and how many were not finite), the Ceres solves, the
// covariance method, and a one-line summary.
std::string IdentifyOutcomesJson(const identification::IdentifyResult& r) {
  const auto counts = identification::CountFaults(r.faults);
  std::string by_kind = "{";
  for (int k = 0; k < identification::kNumFaultKinds; ++k) {
    by_kind += fmt::format("{}{}:{}", k ? "," : "",
                           JsonString(identification::FaultKindName(
                               static_cast<identification::FaultKind>(k))),
                           counts[k]);
  }
  by_kind += "}";
  std::vector<std::string> not_identifiable;
  for (const identification::IdentificationFault& f : r.faults) {
    if (f.kind != identification::FaultKind::kNotIdentifiable) continue;
    for (const std::string& p : f.parameters) {
      if (std::find(not_identifiable.begin(), not_identifiable.end(), p) == not_identifiable.end())
        not_identifiable.push_back(p);
    }
  }
  const auto& oe = r.output_error;
  std::string summary = fmt::format("{} fault(s)", r.faults.size());
  for (int k = 0; k < identification::kNumFaultKinds; ++k) {
    if (counts[k] > 0) {
      summary += fmt::format(", {} {}", counts[k],
                             identification::FaultKindName(static_cast<identification::FaultKind>(k)));
    }
  }
  if (!not_identifiable.empty()) {
    summary += fmt::format(" (not identifiable: {})", fmt::join(not_identifiable, ", "));
  }
  if (r.output_error_used) {
    summary += fmt::format("; {} of {} residual evaluations not finite; {} Ceres solve(s)",
                           oe.non_finite_evaluations, oe.residual_evaluations, oe.solves.size());
    int unconverged = 0;
    for (const auto& s : oe.solves) unconverged += s.termination != identification::FitStatus::kConverged;
    if (unconverged > 0) summary += fmt::format(", {} not converged", unconverged);
    summary += fmt::format("; covariance {}", oe.covariance_method);
  }
  return fmt::format(
      "{{\"stage\":\"identify\",\"summary\":{},\"faults\":{},\"fault_list\":{},"
      "\"not_identifiable\":{},\"method\":{},\"residual_evaluations\":{},"
      "\"non_finite_evaluations\":{},\"solves\":{},\"covariance\":{},\"at_zero\":{},"
      "\"equation_error_condition_number\":{}}}\n",
      JsonString(summary), by_kind,
      JsonList(r.faults,
               [](const identification::IdentificationFault& f) {
                 return fmt::format("{{\"kind\":{},\"parameters\":{},\"message\":{}}}",
                                    JsonString(identification::FaultKindName(f.kind)),
                                    JsonStrings(f.parameters), JsonString(f.message));
               }),
      JsonStrings(not_identifiable),
      JsonString(r.output_error_used ? "output_error" : "equation_error"),
      r.output_error_used ? oe.residual_evaluations : 0,
      r.output_error_used ? oe.non_finite_evaluations : 0,
      JsonList(oe.solves,
               [](const identification::SolveRecord& s) {
                 return fmt::format("{{\"stage\":{},\"termination\":{},\"iterations\":{}}}",
                                    JsonString(s.stage),
                                    JsonString(identification::FitStatusName(s.termination)),
                                    s.iterations);
               }),
      JsonString(r.output_error_used ? oe.covariance_method : "equation_error"),
      JsonStrings(oe.at_zero), JsonNumber(r.equation_error.condition_number));
}

int RunIdentifyStage(const PipelineConfig& c, const std::string& work) {
  identification::IdentifyOptions options;
  options.model =
      c.model == "rig" ? identification::ModelKind::kRig : identification::ModelKind::kRigidAxis;
  options.logs = c.logs;
  options.validation_logs = c.validation_logs;
  if (!c.spec.empty()) options.spec_path = c.spec;
  options.gear_ratio = c.gear_ratio;
  if (!c.method.empty()) options.output_error = c.method == "output_error";

  const identification::IdentifyResult r = identification::Identify(options);
  for (const std::string& w : r.warnings) fmt::print(stderr, "  warning: {}\n", w);
  io::WriteFileAtomically(Path(work, kNumericalOutcomesFile), IdentifyOutcomesJson(r));
  const int code = IdentifyExitCode(r);
  if (code == 0) io::WritePlantFile(Path(work, "plant.yaml"), r.plant);
  if (r.rejected_plant) {  // for inspection only; tune reads plant.yaml, which is absent
    io::WritePlantFile(Path(work, "plant.rejected.yaml"), *r.rejected_plant);
  }

  std::vector<std::string> csvs;
  const auto& shown = r.validation.empty() ? r.estimation_fit : r.validation;
  for (const auto& v : shown) {
    const std::string name = fs::path(v.source).stem().string() + "_validation.csv";
    io::WriteFileAtomically(Path(work, name), identification::ValidationCsv(v));
    csvs.push_back(name);
  }

  std::vector<std::string> logs;
  for (const std::string& l : c.logs)
    logs.push_back(LogJson("estimation", l, options.model, r.spec));
  for (const std::string& l : c.validation_logs) {
    logs.push_back(LogJson("validation", l, options.model, r.spec));
  }
  const auto& oe = r.output_error;
  std::vector<std::string> names;
  for (const auto& p : (r.output_error_used ? oe.parameters : r.parameters))
    names.push_back(p.name);
  const std::string correlation =
      r.output_error_used && !oe.correlation.empty()
          ? fmt::format("{{\"names\":{},\"matrix\":{}}}", JsonStrings(names),
                        JsonList(oe.correlation,
                                 [](const std::vector<double>& row) { return JsonNumbers(row); }))
          : std::string("null");
  std::vector<std::string> fits;
  AppendFitsJson("estimation", r.estimation_fit, &fits);
  AppendFitsJson("validation", r.validation, &fits);
  const std::string json = fmt::format(
      "{{\"model\":{},\"method\":{},\"seconds\":{},"
      "\"output_error\":{},\"logs\":[{}],\"warnings\":{},\"faults\":{},\"parameters\":{},"
      "\"correlation\":{},\"not_separable\":{},\"fits\":[{}],\"validation_csv\":{}}}\n",
      JsonString(c.model), JsonString(r.output_error_used ? "output_error" : "equation_error"),
      JsonNumber(r.seconds),
      r.output_error_used
          ? fmt::format("{{\"status\":{},\"message\":{},\"iterations\":{},\"segments\":{},"
                        "\"initial_cost\":{},\"final_cost\":{}}}",
                        JsonString(identification::FitStatusName(oe.status)),
                        JsonString(oe.message), oe.iterations, oe.num_segments,
                        JsonNumber(oe.initial_cost), JsonNumber(oe.final_cost))
          : std::string("null"),
      fmt::join(logs, ","), JsonStrings(r.warnings),
      JsonList(r.faults,
               [](const identification::IdentificationFault& f) {
                 return JsonString(std::string(identification::FaultKindName(f.kind)) + ": " +
                                   f.message);
               }),
      JsonList(r.parameters,
               [](const identification::ParameterEstimate& p) {
                 return fmt::format(
                     "{{\"name\":{},\"value\":{},\"sigma\":{},\"lower95\":{},\"upper95\":{},"
                     "\"fixed\":{},\"identifiable\":{},\"at_zero\":{}}}",
                     JsonString(p.name), JsonNumber(p.value), JsonNumber(p.sigma),
                     JsonNumber(p.lower95), JsonNumber(p.upper95), p.fixed ? "true" : "false",
                     p.identifiable ? "true" : "false", p.at_zero ? "true" : "false");
               }),
      correlation, JsonStrings(r.output_error_used ? oe.not_separable : std::vector<std::string>{}),
      fmt::join(fits, ","), JsonStrings(csvs));
  io::WriteFileAtomically(Path(work, "identify.json"), json);

  if (!r.parameters.empty()) fmt::print("{}", identification::FormatParameterTable(r.parameters));
  for (const auto& v : r.validation) {
    fmt::print("  validation {}:", fs::path(v.source).filename().string());
    for (const auto& ch : v.channels) fmt::print(" {} fit {:.2f} %", ch.name, ch.fit_percent);
    fmt::print("\n");
  }
  PrintNumericalOutcomes(stdout, r, "  ");
  if (code != 0) {
    std::fflush(stdout);
    PrintFaults(r, "  ");
    fmt::print(stderr, "  no plant file written\n");
  }
  return code;
}

// ---------------------------------------------------------------------------------------
// tune

std::string Theorem2Json(const std::vector<std::string>& names,
                         const std::vector<tuners::Theorem2Check>& checks) {
  std::string s = "[";
  for (std::size_t k = 0; k < checks.size() && k < names.size(); ++k) {
    const auto& t = checks[k];
    s += fmt::format(
        "{}{{\"name\":{},\"K\":{},\"K_min\":{},\"margin\":{},\"W_s\":{},\"F_s\":{},"
        "\"xi_bound\":{},\"holds\":{}}}",
        k ? "," : "", JsonString(names[k]), JsonNumber(t.k), JsonNumber(t.k_min),
        JsonNumber(t.margin), JsonNumber(t.bounds.alternating), JsonNumber(t.bounds.steady),
        JsonNumber(t.ultimate_xi_bound), t.holds ? "true" : "false");
  }
  return s + "]";
}

std::string GainsJson(const controllers::ControllerConfig& config) {
  std::string s = "{";
  bool first = true;
  for (const std::string& name : tuners::SubsystemNames(config)) {
    const auto* g = tuners::FindGains(config, name);
    std::string fields;
    for (const auto& f : controllers::NinaGains<double>::Fields()) {
      fields += (fields.empty() ? "" : ",") + JsonString(std::string(f.name)) + ":" +
                JsonNumber(g->*(f.member));
    }
    s += (first ? "" : ",") + JsonString(name) + ":{" + fields + "}";
    first = false;
  }
  return s + "}";
}

std::string OutcomeJson(const tuners::ScenarioOutcome& o) {
  return fmt::format("{{\"status\":{},\"cost\":{},\"end_time\":{},\"max_abs_error_deg\":{}}}",
                     JsonString(simulation::StatusName(o.status)), JsonNumber(o.cost),
                     JsonNumber(o.end_time), JsonNumbers(o.max_abs_error_deg));
}

void WriteTrace(const tuners::TuningProblem& problem, const controllers::ControllerConfig& gains,
                const std::string& path) {
  const tuners::TuningScenario& s = problem.scenarios.front();
  const simulation::SimulationResult r =
      simulation::Simulate(s.plant, gains, s.scenario, problem.simulation);
  io::WriteTraceCsv(path, r.trace);
}

std::string TunePlant(const PipelineSettings& s) {
  return Path(Path(s.out_dir, "identify"), "plant.yaml");
}

// The problem on the identified plant. For the rig, the start gains' inverse map (the
// motor reference of Eq. (51) uses k_s and k_d) takes the identified stiffness and damping,
// so the tuned, exported gains carry the rig's values instead of the template's.
tuners::TuningProblem PipelineTuningProblem(const PipelineConfig& c, const PipelineSettings& s) {
  tuners::TuningProblem problem = tuners::LoadTuningProblem(c.tune_problem, TunePlant(s));
  if (const auto* rig = std::get_if<models::FlexibleJointRig<double>>(&problem.plant)) {
    auto& map = problem.start_gains.controller.inverse_map;
    if (map.size() == 1) map[0] = {rig->parameters().k_s, rig->parameters().k_d};
  }
  return problem;
}

std::string TuneInputs(const PipelineConfig& c, const PipelineSettings& s) {
  const tuners::TuningProblem problem = PipelineTuningProblem(c, s);
  const auto& map = problem.start_gains.controller.inverse_map;
  return fmt::format("inverse_map {} {}\nproblem {}\nproblem_hash {}\nmax_evals {}\nseed {}\n",
                     map.empty() ? "-" : io::FormatDouble(map[0].k_s),
                     map.empty() ? "-" : io::FormatDouble(map[0].k_d), c.tune_problem,
                     tuners::ProblemHash(problem), c.max_evals ? *c.max_evals : -1,
                     c.seed ? std::to_string(*c.seed) : std::string("-"));
}

// {"diverged": n, "solver_failed": n, "non_finite": n, "budget_exceeded": n} and the total.
std::string FailuresJson(const tuners::FailureCounts& failures, long* total) {
  std::string s = "{";
  *total = 0;
  for (std::size_t k = 1; k < failures.size(); ++k) {
    s += fmt::format("{}{}:{}", k > 1 ? "," : "",
                     JsonString(simulation::StatusName(static_cast<simulation::SimulationStatus>(k))),
                     failures[k]);
    *total += failures[k];
  }
  return s + "}";
}

// tune/numerical_outcomes.json: failed simulations of the search by kind, how each NLopt
// stage ended (counted by outcome and in stage order), the search's stop reason.
std::string TuneOutcomesJson(const tuners::TuneResult& r) {
  long failed = 0;
  const std::string failures = FailuresJson(r.failures, &failed);
  std::string stops = "{", stop_text;
  for (const auto& [name, count] : tuners::CountOptimizerStops(r.optimizer_stops)) {
    stops += fmt::format("{}{}:{}", stops.size() > 1 ? "," : "", JsonString(name), count);
    stop_text += fmt::format("{}{} {}", stop_text.empty() ? "" : ", ", name, count);
  }
  stops += "}";
  std::string failure_text;
  for (std::size_t k = 1; k < r.failures.size(); ++k) {
    if (r.failures[k] == 0) continue;
    failure_text += fmt::format("{}{} {}", failure_text.empty() ? "" : ", ",
                                simulation::StatusName(static_cast<simulation::SimulationStatus>(k)),
                                r.failures[k]);
  }
  const std::string summary = fmt::format(
      "{} of {} simulations failed{}; NLopt stops: {}; search stop: {}", failed, r.simulations,
      failure_text.empty() ? "" : " (" + failure_text + ")",
      stop_text.empty() ? "none" : stop_text, r.stop_reason);
  return fmt::format(
      "{{\"stage\":\"tune\",\"summary\":{},\"simulations\":{},\"failed_simulations\":{},"
      "\"simulation_failures\":{},\"optimizer_stops\":{},\"optimizer_stop_list\":{},"
      "\"stop_reason\":{}}}\n",
      JsonString(summary), r.simulations, failed, failures, stops,
      JsonStrings(r.optimizer_stops), JsonString(r.stop_reason));
}

// Tune with the run's checkpoint: Ctrl-C keeps the finished evaluations, saved beside the
// stage directories (the next run clears tune.partial), and the next run resumes from them.
// Returns the result; an interrupted one has its history saved to `checkpoint`.
tuners::TuneResult TuneWithCheckpoint(const tuners::TuningProblem& problem,
                                      const std::string& checkpoint, tuners::TuneOptions* options,
                                      tuners::BatchEvaluator& evaluator) {
  std::error_code ec;
  if (fs::is_regular_file(checkpoint, ec)) {
    fs::copy_file(checkpoint, options->history_path, fs::copy_options::overwrite_existing, ec);
    if (!ec) {
      options->resume = true;
      fmt::print("  resuming from the checkpoint {} of an interrupted run\n", checkpoint);
      std::fflush(stdout);
    }
  }
  const InterruptGuard interrupt(fmt::format(
      "ninatune run: stopping the tune stage; its finished evaluations are kept in {} and the "
      "next `ninatune run` resumes from them\n",
      checkpoint));
  options->stop = interrupt.flag();
  tuners::TuneResult r;
  try {
    r = tuners::Tune(problem, *options, evaluator);
  } catch (const core::InputError& e) {
    if (!options->resume) throw;
    // The checkpoint belongs to another problem or seed (the pipeline changed): start over.
    fmt::print("  the checkpoint does not fit this problem ({}); starting over\n", e.what());
    fs::remove(checkpoint, ec);
    fs::remove(options->history_path, ec);
    options->resume = false;
    r = tuners::Tune(problem, *options, evaluator);
  }
  if (r.status == tuners::TuneStatus::kInterrupted) {
    fs::copy_file(options->history_path, checkpoint, fs::copy_options::overwrite_existing, ec);
    if (ec) {
      throw std::runtime_error(fmt::format("{}: cannot save the tuning checkpoint: {}", checkpoint,
                                           ec.message()));
    }
    fmt::print(stderr, "  tune interrupted ({}); {} evaluations kept in {}\n", r.message,
               r.evaluations, checkpoint);
    return r;
  }
  fs::remove(checkpoint, ec);
  return r;
}

int RunTuneStage(const PipelineConfig& c, const PipelineSettings& s, const std::string& work) {
  const tuners::TuningProblem problem = PipelineTuningProblem(c, s);
  tuners::TuneOptions options;
  options.seed = c.seed;
  options.max_evals = c.max_evals;
  options.history_path = Path(work, "history.jsonl");
  options.progress_stream = s.quiet ? nullptr : stderr;
  const auto evaluator = MakeEvaluator(s.threads);
  fmt::print("  {} decision variables, {} scenarios, budget {} evaluations, {} thread(s)\n",
             tuners::Dimension(problem), problem.scenarios.size(),
             c.max_evals ? *c.max_evals : problem.search.max_evals, evaluator->threads());
  std::fflush(stdout);
  const tuners::TuneResult r = TuneWithCheckpoint(problem, Path(s.out_dir, kTuneCheckpoint),
                                                  &options, *evaluator);
  if (r.status == tuners::TuneStatus::kInterrupted) return kExitInterrupted;

  io::GainsFile gains;
  gains.controller = r.best_controller;
  gains.stability_yaml =
      tuners::StabilityYaml(r.best_controller, r.best_evaluation, problem.theorem2_margin) +
      tuners::TunedSampleRateYaml(problem, r, *evaluator);
  gains.provenance_yaml = tuners::ProvenanceYaml(problem, r, NINATUNE_VERSION);
  io::WriteGainsFile(Path(work, "gains.yaml"), gains);
  WriteTrace(problem, r.start_controller, Path(work, "trace_start.csv"));
  WriteTrace(problem, r.best_controller, Path(work, "trace_tuned.csv"));

  const std::vector<std::string> names = tuners::SubsystemNames(r.best_controller);
  const std::vector<std::string> labels = tuners::DecisionLabels(problem);
  const std::vector<double> lower = tuners::LowerBounds(problem),
                            upper = tuners::UpperBounds(problem);
  std::vector<std::string> free;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    free.push_back(
        fmt::format("{{\"label\":{},\"lower\":{},\"upper\":{},\"start\":{},\"tuned\":{}}}",
                    JsonString(labels[i]), JsonNumber(std::pow(10.0, lower[i])),
                    JsonNumber(std::pow(10.0, upper[i])), JsonNumber(std::pow(10.0, r.start_x[i])),
                    JsonNumber(std::pow(10.0, r.best_x[i]))));
  }
  std::vector<std::string> scenarios;
  for (std::size_t k = 0; k < problem.scenarios.size(); ++k) {
    scenarios.push_back(fmt::format(
        "{{\"name\":{},\"duration\":{},\"start\":{},\"tuned\":{}}}",
        JsonString(problem.scenarios[k].name), JsonNumber(problem.scenarios[k].scenario.duration),
        k < r.start_evaluation.outcomes.size() ? OutcomeJson(r.start_evaluation.outcomes[k])
                                               : "null",
        k < r.best_evaluation.outcomes.size() ? OutcomeJson(r.best_evaluation.outcomes[k])
                                              : "null"));
  }
  const auto& o = problem.objective;
  std::vector<std::string> terms;
  const std::array<std::pair<const char*, tuners::ObjectiveTerm>, 7> all_terms{
      {{"itae", o.itae},
       {"ise", o.ise},
       {"max_error", o.max_error},
       {"convergence_time", o.convergence_time},
       {"chattering", o.chattering},
       {"peak_torque", o.peak_torque},
       {"estimation_error", o.estimation_error}}};
  for (const auto& [name, term] : all_terms) {
    if (term.weight == 0.0) continue;
    terms.push_back(fmt::format("{{\"name\":{},\"weight\":{},\"scale\":{}}}", JsonString(name),
                                JsonNumber(term.weight), JsonNumber(term.scale)));
  }
  std::vector<double> failures(r.failures.begin(), r.failures.end());
  const std::string json = fmt::format(
      "{{\"problem\":{},\"problem_hash\":{},\"plant\":{},\"start_gains\":{},\"mode\":{},"
      "\"sample_time\":{},\"aggregation\":{},\"terms\":[{}],\"failure_penalty\":{},"
      "\"theorem2\":{{\"margin\":{},\"window\":{},\"safety_factor\":{}}},"
      "\"search\":{{\"seed\":{},\"max_evals\":{},\"lhs_points\":{},\"global\":{},"
      "\"global_evals\":{},\"local\":{},\"local_evals\":{},\"local_starts\":{}}},"
      "\"status\":{},\"message\":{},\"stop_reason\":{},\"evaluations\":{},\"best_index\":{},"
      "\"simulations\":{},\"failures\":{},\"search_seconds\":{},\"wall_seconds\":{},"
      "\"threads\":{},\"free\":[{}],\"scenarios\":[{}],\"start_cost\":{},\"tuned_cost\":{},"
      "\"start_feasible\":{},\"start_gains_values\":{},\"tuned_gains_values\":{},"
      "\"theorem2_start\":{},\"theorem2_tuned\":{},\"trace_scenario\":{}}}\n",
      JsonString(problem.source), JsonString(r.problem_hash), JsonString(problem.plant_path),
      JsonString(problem.start_gains_path),
      JsonString(problem.mode == simulation::ControlMode::kSampled ? "sampled" : "continuous"),
      problem.sample_time ? JsonNumber(*problem.sample_time) : "null",
      JsonString(o.aggregation == tuners::Aggregation::kWorst ? "worst" : "mean"),
      fmt::join(terms, ","), JsonNumber(o.failure_penalty), JsonNumber(problem.theorem2_margin),
      JsonNumber(problem.theorem2.window), JsonNumber(problem.theorem2.safety_factor), r.seed,
      c.max_evals ? *c.max_evals : problem.search.max_evals, problem.search.lhs_points,
      JsonString(problem.search.global_algorithm), problem.search.global_evals,
      JsonString(problem.search.local_algorithm), problem.search.local_evals,
      problem.search.local_starts,
      JsonString(r.status == tuners::TuneStatus::kSuccess ? "success" : "infeasible"),
      JsonString(r.message), JsonString(r.stop_reason), r.evaluations, r.best_index, r.simulations,
      JsonNumbers(failures), JsonNumber(r.search_seconds), JsonNumber(r.wall_seconds),
      evaluator->threads(), fmt::join(free, ","), fmt::join(scenarios, ","),
      JsonNumber(r.start_evaluation.cost), JsonNumber(r.best_evaluation.cost),
      r.start_evaluation.feasible ? "true" : "false", GainsJson(r.start_controller),
      GainsJson(r.best_controller), Theorem2Json(names, r.start_evaluation.theorem2),
      Theorem2Json(names, r.best_evaluation.theorem2), JsonString(problem.scenarios.front().name));
  io::WriteFileAtomically(Path(work, "tune.json"), json);
  io::WriteFileAtomically(Path(work, kNumericalOutcomesFile), TuneOutcomesJson(r));

  fmt::print("  {} evaluations, {} simulations in {:.1f} s, stop: {}; cost {:.6g} -> {:.6g}\n",
             r.evaluations, r.simulations, r.wall_seconds, r.stop_reason, r.start_evaluation.cost,
             r.best_evaluation.cost);
  if (r.status != tuners::TuneStatus::kSuccess) {
    fmt::print(stderr, "no gains satisfy Theorem 2: {}\n", r.message);
    return kExitFailure;
  }
  return 0;
}

// ---------------------------------------------------------------------------------------
// verify

std::string GainsPath(const PipelineSettings& s) {
  return Path(Path(s.out_dir, "tune"), "gains.yaml");
}

tuners::TuningProblem VerifyProblem(const PipelineConfig& c, const PipelineSettings& s,
                                    const io::GainsFile& gains) {
  return c.verify_problem.empty() ? tuners::DefaultVerificationProblem(TunePlant(s), gains)
                                  : tuners::LoadTuningProblem(c.verify_problem, TunePlant(s));
}

std::string VerifyInputs(const PipelineConfig& c, const PipelineSettings& s) {
  const io::GainsFile gains = io::LoadGainsFile(GainsPath(s));
  const tuners::TuningProblem problem = VerifyProblem(c, s, gains);
  return fmt::format("{}\n{}\nproblem {} {}\nsample_time {}\n", FileDigest(GainsPath(s)),
                     FileDigest(TunePlant(s)), problem.source, tuners::HashText(problem.text),
                     c.sample_time ? io::FormatDouble(*c.sample_time) : std::string("-"));
}

// verify/numerical_outcomes.json: the simulations of the verification that did not finish,
// per scenario and mode, and their count by kind.
std::string VerifyOutcomesJson(const tuners::VerificationReport& r) {
  // In SimulationStatus order, as the tune stage's counts.
  std::vector<std::pair<std::string, int>> by_kind;
  for (std::size_t k = 1; k < std::tuple_size_v<tuners::FailureCounts>; ++k) {
    by_kind.emplace_back(simulation::StatusName(static_cast<simulation::SimulationStatus>(k)), 0);
  }
  std::vector<std::string> failed;
  std::string text;
  for (const tuners::ScenarioVerification& v : r.scenarios) {
    if (v.status == "ok") continue;
    const auto kind = std::find_if(by_kind.begin(), by_kind.end(),
                                   [&](const auto& entry) { return entry.first == v.status; });
    if (kind != by_kind.end()) {
      ++kind->second;
    } else {
      by_kind.emplace_back(v.status, 1);
    }
    failed.push_back(fmt::format("{{\"scenario\":{},\"mode\":{},\"status\":{}}}",
                                 JsonString(v.scenario), JsonString(v.mode), JsonString(v.status)));
    text += fmt::format("{}{} ({}): {}", text.empty() ? "" : ", ", v.scenario, v.mode, v.status);
  }
  std::string kinds = "{";
  for (const auto& [kind, count] : by_kind) {
    kinds += fmt::format("{}{}:{}", kinds.size() > 1 ? "," : "", JsonString(kind), count);
  }
  kinds += "}";
  const std::string summary =
      fmt::format("{} of {} scenario simulations failed{}", failed.size(), r.scenarios.size(),
                  text.empty() ? "" : ": " + text);
  return fmt::format(
      "{{\"stage\":\"verify\",\"summary\":{},\"scenario_simulations\":{},\"failed\":{},"
      "\"failures\":{},\"failed_scenarios\":[{}]}}\n",
      JsonString(summary), r.scenarios.size(), failed.size(), kinds, fmt::join(failed, ","));
}

int RunVerifyStage(const PipelineConfig& c, const PipelineSettings& s, const std::string& work) {
  const io::GainsFile gains = io::LoadGainsFile(GainsPath(s));
  const tuners::TuningProblem problem = VerifyProblem(c, s, gains);
  const auto evaluator = MakeEvaluator(s.threads);
  tuners::VerificationReport r =
      tuners::VerifyGains(problem, gains.controller, c.sample_time, *evaluator);
  controllers::ControllerConfig deployed = gains.controller;
  if (c.sample_time) deployed.sample_time = c.sample_time;
  // As `verify` does by default: searched when a deployment T_c is known.
  if (deployed.sample_time) {
    r.sample_rate = tuners::FindMaxSafeSampleTime(
        problem, deployed, tuners::UltimateXiBounds(r), *evaluator,
        tuners::AutoSampleRateOptions(*deployed.sample_time));
  }
  io::WriteFileAtomically(Path(work, "verification.json"), tuners::VerificationJson(r));
  io::WriteFileAtomically(Path(work, kNumericalOutcomesFile), VerifyOutcomesJson(r));
  for (const tuners::SubsystemVerification& v : r.subsystems) {
    fmt::print(
        "  {:<8} K {:.5g} > K_min {:.5g} (margin {:.5g}); |xi| bound {:.4g}, seen {:.4g}{}"
        " {}\n",
        v.name, v.theorem2.k, v.theorem2.k_min, v.theorem2.margin, v.theorem2.ultimate_xi_bound,
        v.max_abs_xi,
        r.sampled_checked ? fmt::format(", sampled {:.4g}", v.max_abs_xi_sampled) : "",
        v.theorem2.holds ? "holds" : "FAILS");
  }
  if (!r.sampled_checked) fmt::print("  sampled check skipped: {}\n", r.sampled_note);
  if (r.sample_rate) fmt::print("  {}\n", tuners::SampleRateSummary(*r.sample_rate));
  if (!r.holds) {
    for (const std::string& reason : r.reasons) fmt::print(stderr, "  - {}\n", reason);
    return kExitBoundViolated;
  }
  return 0;
}

// ---------------------------------------------------------------------------------------
// export

std::string ExportFileName(const std::string& format) {
  if (format == "json") return "gains.json";
  if (format == "c-header") return "ninatune_gains.h";
  if (format == "ros2") return "gains_ros2.yaml";
  return "gains.yaml";
}

// The plant enters through its gear ratios (the c-controller export).
std::string ExportInputs(const PipelineConfig& c, const PipelineSettings& s) {
  return fmt::format("{}\n{}\n{}\nformats {}\nversion {}\n", FileDigest(GainsPath(s)),
                     FileDigest(Path(Path(s.out_dir, "verify"), "verification.json")),
                     FileDigest(TunePlant(s)), fmt::join(c.export_formats, ","), NINATUNE_VERSION);
}

// Gains with a deployment period are also exported as the controller itself (C99 step
// function, tuners/c_controller_export.h), with the identified plant's gear ratios.
void ExportCController(const io::GainsFile& gains, const tuners::ExportInfo& info,
                       const PipelineSettings& s, const std::string& work,
                       std::vector<std::string>* files) {
  if (!gains.controller.sample_time || gains.controller.type != controllers::ControllerType::kNina) return;
  tuners::CControllerOptions options;
  options.gear_ratio = models::GearRatiosOf(
      io::FlexiblePlantOrThrow(io::LoadPlantFile(TunePlant(s)), TunePlant(s)));
  const tuners::CControllerFiles c = tuners::FormatCController(gains, options, info);
  for (const auto& [name, text] : {std::pair{tuners::kCControllerHeaderName, &c.header},
                                   std::pair{tuners::kCControllerSourceName, &c.source}}) {
    io::WriteFileAtomically(Path(work, name), *text);
    files->push_back(fmt::format("{{\"format\":\"c-controller\",\"file\":{},\"hash\":{},\"bytes\":{}}}",
                                 JsonString(name), JsonString(tuners::HashText(*text)), text->size()));
    fmt::print("  c-controller -> {}\n", Path(Path(s.out_dir, "export"), name));
  }
}

int RunExportStage(const PipelineConfig& c, const PipelineSettings& s, const std::string& work) {
  const std::string gains_path = GainsPath(s);
  const io::GainsFile gains = io::LoadGainsFile(gains_path);
  tuners::ExportInfo info;
  info.source_path = gains_path;
  info.source_hash = tuners::HashText(io::ReadTextFile(gains_path));
  info.toolkit_version = NINATUNE_VERSION;
  info.verification = "verified by `ninatune run` against " + TunePlant(s) + ": holds";
  std::vector<std::string> files;
  for (const std::string& format : c.export_formats) {
    const std::string name = ExportFileName(format);
    const std::string text = tuners::FormatExport(gains, tuners::ParseExportFormat(format), info);
    io::WriteFileAtomically(Path(work, name), text);
    files.push_back(fmt::format("{{\"format\":{},\"file\":{},\"hash\":{},\"bytes\":{}}}",
                                JsonString(format), JsonString(name),
                                JsonString(tuners::HashText(text)), text.size()));
    fmt::print("  {} -> {}\n", format, Path(Path(s.out_dir, "export"), name));
  }
  ExportCController(gains, info, s, work, &files);
  io::WriteFileAtomically(
      Path(work, "export.json"),
      fmt::format("{{\"source\":{},\"source_hash\":{},\"verification\":{},\"toolkit_version\":{},"
                  "\"files\":[{}]}}\n",
                  JsonString(info.source_path), JsonString(info.source_hash),
                  JsonString(info.verification), JsonString(info.toolkit_version),
                  fmt::join(files, ",")));
  return 0;
}

// ---------------------------------------------------------------------------------------
// report

std::string ReportScript() {
  return (fs::path(NINATUNE_SOURCE_DIR) / "reports" / "render_report.py").string();
}

std::string ShellQuote(const std::string& s) {
  std::string q = "'";
  for (char ch : s) q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return q + "'";
}

std::string ReportInputs(const PipelineConfig& c, const PipelineSettings& s) {
  std::string text =
      "pipeline " + FileDigest(c.source) + "\nscript " + FileDigest(ReportScript()) + "\n";
  for (const char* stage : {"identify", "tune", "verify", "export"}) {
    text += fmt::format("[{}]\n{}", stage, DirectoryDigest(Path(s.out_dir, stage)));
  }
  return text;
}

int RunReportStage(const PipelineConfig& c, const PipelineSettings& s, const std::string& work) {
  if (!fs::exists(kPython)) {
    fmt::print(stderr, "{} is missing (the report needs Debian's python3-matplotlib)\n", kPython);
    return kExitFailure;
  }
  const std::string command =
      fmt::format("{} {} --run {} --pipeline {} --out {} 2>&1", kPython, ShellQuote(ReportScript()),
                  ShellQuote(s.out_dir), ShellQuote(c.source), ShellQuote(work));
  std::fflush(stdout);
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) {
    fmt::print(stderr, "cannot start {}\n", command);
    return kExitFailure;
  }
  std::array<char, 4096> buffer{};
  while (fgets(buffer.data(), static_cast<int>(buffer.size()), pipe) != nullptr) {
    fmt::print("  {}", buffer.data());
  }
  const int status = pclose(pipe);
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (code != 0) {
    fmt::print(stderr, "{} exited with {}\n", ReportScript(), code);
    return kExitFailure;
  }
  return 0;
}

}  // namespace

std::string FileDigest(const std::string& path) {
  return fs::path(path).filename().string() + " " + tuners::HashText(io::ReadTextFile(path));
}

std::string DirectoryDigest(const std::string& dir) {
  std::vector<std::string> lines;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return "";
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file() || e.path().filename() == "stage.json") continue;
    lines.push_back(fs::relative(e.path(), dir).string() + " " +
                    tuners::HashText(io::ReadTextFile(e.path().string())));
  }
  std::sort(lines.begin(), lines.end());
  std::string text;
  for (const std::string& l : lines) text += l + "\n";
  return text;
}

std::string NumericalOutcomesJson(const std::string& out_dir) {
  std::string s = "{";
  for (const char* stage : kNumericalOutcomeStages) {
    const fs::path file = fs::path(out_dir) / stage / kNumericalOutcomesFile;
    std::error_code ec;
    std::string text = "null";
    if (fs::is_regular_file(file, ec)) {
      text = io::ReadTextFile(file.string());
      while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
    }
    s += fmt::format("{}{}:{}", s.size() > 1 ? "," : "", JsonString(stage), text);
  }
  return s + "}";
}

std::string NumericalOutcomesSummary(const std::string& out_dir) {
  std::string lines;
  for (const char* stage : kNumericalOutcomeStages) {
    const fs::path file = fs::path(out_dir) / stage / kNumericalOutcomesFile;
    std::error_code ec;
    std::string summary = "not run";
    if (fs::is_regular_file(file, ec)) {
      try {
        summary = io::YamlNode::LoadFile(file.string()).Get("summary").AsString();
      } catch (const core::InputError& e) {
        summary = std::string("unreadable: ") + e.what();
      }
    }
    lines += fmt::format("  {}: {}\n", stage, summary);
  }
  return lines;
}

std::vector<PipelineStage> PipelineStages(const PipelineConfig& c, const PipelineSettings& s) {
  std::vector<PipelineStage> stages;
  stages.push_back({"identify",
                    [c] {
                      std::string text =
                          fmt::format("model {}\nmethod {}\ngear_ratio {}\n", c.model, c.method,
                                      c.gear_ratio ? io::FormatDouble(*c.gear_ratio) : "-");
                      for (const auto& l : c.logs) text += "log " + FileDigest(l) + "\n";
                      for (const auto& l : c.validation_logs)
                        text += "validate " + FileDigest(l) + "\n";
                      if (!c.spec.empty()) text += "spec " + FileDigest(c.spec) + "\n";
                      return text;
                    },
                    [c](const std::string& work) { return RunIdentifyStage(c, work); }});
  stages.push_back({"tune", [c, s] { return TuneInputs(c, s); },
                    [c, s](const std::string& work) { return RunTuneStage(c, s, work); }});
  stages.push_back({"verify", [c, s] { return VerifyInputs(c, s); },
                    [c, s](const std::string& work) { return RunVerifyStage(c, s, work); }});
  stages.push_back({"export", [c, s] { return ExportInputs(c, s); },
                    [c, s](const std::string& work) { return RunExportStage(c, s, work); }});
  stages.push_back({"report", [c, s] { return ReportInputs(c, s); },
                    [c, s](const std::string& work) { return RunReportStage(c, s, work); }});
  return stages;
}

}  // namespace ninatune::app
