// The tuner: problem-file validation, determinism at 1 and 2 threads, resume, and the
// Theorem-2 constraint on an infeasible start.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <sstream>
#include <variant>

#include "src/core/input_error.h"
#include "src/io/gains_file.h"
#include "tests/tuners/tuner_test_util.h"
#include "tuners/batch_evaluator.h"
#include "tuners/objective.h"
#include "tuners/tuner.h"
#include "tuners/tuning_history.h"
#include "tuners/tuning_problem.h"
#include "tests/file_text.h"

namespace ninatune::tuners {
namespace {

using testing::Source;
using testing::TempDir;
using testing::TinyProblemText;
using testing::WriteText;

using ninatune::testing::ReadAll;
using ninatune::testing::WithoutWallTimes;

std::string Table2() { return Source("configs/gains/two_link_table2.yaml"); }

using testing::GainsText;

std::string ProblemError(const std::string& text) {
  try {
    ParseTuningProblem(text, "problem.yaml");
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

TEST(TuneProblemTest, ParsesTheTinyProblem) {
  const TuningProblem p = ParseTuningProblem(TinyProblemText(Table2(), 10), "problem.yaml");
  ASSERT_EQ(Dimension(p.decision), 2);
  EXPECT_EQ(p.set.scenarios.size(), 2u);
  EXPECT_EQ(p.set.scenarios[1].name, "stiff");
  EXPECT_EQ(p.set.scenarios[1].scenario.perturbation.stiffness_scale, 1.2);
  EXPECT_EQ(p.set.scenarios[0].scenario.duration, 1.0);
  EXPECT_EQ(p.set.scenarios[0].scenario.steady_state_start, 0.5);  // t_M1 moved inside the run
  // Start: Table 2's K = 5, Lambda = 5 in log10.
  const std::vector<double> x0 = StartDecision(p.decision);
  EXPECT_DOUBLE_EQ(x0[0], std::log10(5.0));
  const controllers::ControllerConfig c = ApplyDecision(p, {1.0, 0.5});
  EXPECT_DOUBLE_EQ(c.load[0].gains.K, 10.0);
  EXPECT_DOUBLE_EQ(c.load[1].gains.K, 10.0);  // tied
  EXPECT_DOUBLE_EQ(c.load[1].gains.Lambda, std::pow(10.0, 0.5));
  EXPECT_DOUBLE_EQ(c.motor[0].gains.K, 10.0);  // fixed at Table 2
}

// The problem is composed of its parts, each read from its own keys: the objective holds the
// `theorem2` block too, the run settings the mode and the simulation block, and the settings
// every scenario is evaluated under are those two parts.
TEST(TuneProblemTest, EachPartHoldsItsOwnKeys) {
  const std::string text = Replace(TinyProblemText(Table2(), 10), "  mode: continuous\n",
                                   "  mode: continuous\n  sample_time: 0.002\n"
                                   "  simulation: {budget: 30}\n");
  const TuningProblem p = ParseTuningProblem(text, "problem.yaml");
  EXPECT_EQ(p.files.source, "problem.yaml");
  EXPECT_EQ(p.files.text, text);
  EXPECT_EQ(p.decision.free.size(), 2u);
  EXPECT_EQ(p.decision.free[1].gain, "Lambda");
  EXPECT_EQ(p.decision.start_gains.controller.num_joints(), 2);
  EXPECT_TRUE(std::holds_alternative<models::TwoLinkFlexibleArm<double>>(p.set.plant));
  EXPECT_EQ(p.runs.mode, simulation::ControlMode::kContinuous);
  EXPECT_EQ(p.runs.sample_time, 0.002);
  EXPECT_EQ(p.runs.budget, 30.0);
  EXPECT_EQ(p.objective.itae.weight, 1.0);
  EXPECT_EQ(p.objective.chattering.scale, 100.0);
  EXPECT_EQ(p.objective.theorem2_margin, 0.1);
  EXPECT_EQ(p.objective.theorem2.safety_factor, 1.2);
  EXPECT_EQ(p.search.seed, 3u);
  const EvaluationSettings settings = EvaluationSettingsOf(p);
  EXPECT_EQ(settings.simulation.mode, simulation::ControlMode::kContinuous);
  EXPECT_EQ(settings.simulation.sample_time, 0.002);
  EXPECT_EQ(settings.simulation.wall_clock_budget, 30.0);
  EXPECT_EQ(settings.objective.theorem2.safety_factor, 1.2);
  EXPECT_EQ(settings.objective.chattering.weight, 0.01);
  // The one sample time reaches the candidates as their controller period.
  EXPECT_EQ(ApplyDecision(p, StartDecision(p.decision)).sample_time, 0.002);
}

TEST(TuneProblemTest, EveryBadInputNamesTheKey) {
  const std::string good = TinyProblemText(Table2(), 10);
  EXPECT_NE(ProblemError(Replace(good, "bounds: [1, 50]", "bounds: [50, 1]")).find("lower < upper"),
            std::string::npos);
  EXPECT_NE(ProblemError(Replace(good, "bounds: [1, 50]", "bounds: [0, 50]")).find("bounds"),
            std::string::npos);
  EXPECT_NE(ProblemError(Replace(good, "{gain: K,", "{gain: Kp,")).find("unknown gain 'Kp'"),
            std::string::npos);
  EXPECT_NE(ProblemError(Replace(good, "[load_1, load_2], bounds: [1, 50]",
                                 "[load_1, load_3], bounds: [1, 50]"))
                .find("unknown subsystem 'load_3'"),
            std::string::npos);
  EXPECT_NE(ProblemError(Replace(good, "{gain: Lambda, subsystems: [load_1, load_2]",
                                 "{gain: K, subsystems: [load_1]"))
                .find("listed twice"),
            std::string::npos);
  const std::size_t s0 = good.find("  scenarios:\n");
  const std::size_t s1 = good.find("  objective:");
  const std::string no_scenarios = good.substr(0, s0) + "  scenarios: []\n" + good.substr(s1);
  EXPECT_NE(ProblemError(no_scenarios).find("at least one scenario"), std::string::npos);
  EXPECT_NE(ProblemError(Replace(good, "mode: continuous", "mode: sampled")).find("sample_time"),
            std::string::npos);
  EXPECT_NE(ProblemError(Replace(good, "mode: continuous", "mode: continuous\n  colour: red"))
                .find("colour"),
            std::string::npos);
  EXPECT_NE(ProblemError(Replace(good, "{itae: {weight: 1, scale: 0.01}, chattering: {weight: 0.01, scale: 100}}",
                                 "{itae: {weight: 0}}"))
                .find("weight > 0"),
            std::string::npos);
  // The error names the file and the line.
  EXPECT_NE(ProblemError(Replace(good, "bounds: [1, 50]", "bounds: [50, 1]")).find("problem.yaml:"),
            std::string::npos);
}

// The `simulation:` section reaches the integrator options, the continuous-mode CVODE
// settings included; a non-positive value names its key.
TEST(TuneProblemTest, SimulationSectionSetsTheIntegratorOptions) {
  const std::string good = TinyProblemText(Table2(), 10);
  const std::string with_settings =
      Replace(good, "mode: continuous",
              "mode: continuous\n  simulation: {rtol: 1e-7, newton_coefficient: 0.1, motor_velocity_atol_scale: 1}");
  const TuningProblem p = ParseTuningProblem(with_settings, "problem.yaml");
  EXPECT_EQ(p.runs.integrator.relative_tolerance, 1e-7);
  EXPECT_EQ(p.runs.integrator.nonlinear_convergence_coefficient, 0.1);
  EXPECT_EQ(p.runs.integrator.motor_velocity_tolerance_scale, 1.0);
  const TuningProblem defaults = ParseTuningProblem(good, "problem.yaml");
  EXPECT_EQ(defaults.runs.integrator.nonlinear_convergence_coefficient,
            simulation::IntegratorOptions{}.nonlinear_convergence_coefficient);
  EXPECT_EQ(defaults.runs.integrator.motor_velocity_tolerance_scale,
            simulation::IntegratorOptions{}.motor_velocity_tolerance_scale);
  for (const std::string bad : {"newton_coefficient: 0", "newton_coefficient: -1", "motor_velocity_atol_scale: 0",
                                "motor_velocity_atol_scale: .nan"}) {
    const std::string error =
        ProblemError(Replace(good, "mode: continuous", "mode: continuous\n  simulation: {" + bad + "}"));
    EXPECT_NE(error.find(bad.substr(0, bad.find(':'))), std::string::npos) << bad << ": " << error;
  }
}

// Eq. (51)'s k_s, k_d in the start gains: the nominal plant's by default (so `tune --plant`
// on an identified plant and the tune stage of `run` tune the same problem), the start gains
// file's with `start_inverse_map: start_gains`; anything else names the key.
TEST(TuneProblemTest, StartInverseMapComesFromThePlantUnlessTheProblemKeepsTheGains) {
  const auto dir = TempDir("inverse_map");
  std::ifstream in(Source("configs/plants/two_link_table1.yaml"));
  const std::string plant_text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string stiffer = testing::WriteText(
      dir / "stiffer.yaml", Replace(Replace(plant_text, "k_s1: 120.0", "k_s1: 150.0"), "k_d2: 3.69e-2",
                                    "k_d2: 4.5e-2"));
  const std::string good = Replace(TinyProblemText(Table2(), 10),
                                   Source("configs/plants/two_link_table1.yaml"), stiffer);
  const TuningProblem from_plant = ParseTuningProblem(good, "problem.yaml");
  EXPECT_EQ(from_plant.decision.inverse_map_source, InverseMapSource::kPlant);
  ASSERT_EQ(from_plant.decision.start_gains.controller.inverse_map.size(), 2u);
  EXPECT_EQ(from_plant.decision.start_gains.controller.inverse_map[0].k_s, 150.0);
  EXPECT_EQ(from_plant.decision.start_gains.controller.inverse_map[1].k_d, 4.5e-2);
  EXPECT_EQ(from_plant.decision.start_gains.controller.inverse_map[1].k_s, 100.0);

  const TuningProblem kept = ParseTuningProblem(
      Replace(good, "  mode: continuous\n", "  mode: continuous\n  start_inverse_map: start_gains\n"),
      "problem.yaml");
  EXPECT_EQ(kept.decision.inverse_map_source, InverseMapSource::kStartGains);
  EXPECT_EQ(kept.decision.start_gains.controller.inverse_map[0].k_s, 120.0);  // Table 2's, as written
  EXPECT_EQ(kept.decision.start_gains.controller.inverse_map[1].k_d, 3.69e-2);

  const std::string error = ProblemError(
      Replace(good, "  mode: continuous\n", "  mode: continuous\n  start_inverse_map: identified\n"));
  EXPECT_NE(error.find("start_inverse_map"), std::string::npos) << error;
  EXPECT_NE(error.find("identified"), std::string::npos) << error;
}

TEST(TuneProblemTest, SearchStrategyKeys) {
  const std::string good = TinyProblemText(Table2(), 10);
  const std::string local = "local: {evals: 4, starts: 1}";
  const TuningProblem p = ParseTuningProblem(
      Replace(Replace(good, local,
                      "local: {algorithm: bobyqa, evals: 4, starts: 1, constraints: penalty, "
                      "restarts: 2, step: 0.05}"),
              "global: {evals: 4, population: 4}", "global: {algorithm: crs2_lm, evals: 4}"),
      "problem.yaml");
  EXPECT_EQ(p.search.global_algorithm, GlobalAlgorithm::kCrs2Lm);
  EXPECT_EQ(p.search.local_algorithm, LocalAlgorithm::kBobyqa);
  EXPECT_EQ(p.search.local_constraints, LocalConstraints::kPenalty);
  EXPECT_EQ(p.search.local_restarts, 2);
  EXPECT_EQ(p.search.local_step, 0.05);
  EXPECT_NE(ProblemError(Replace(good, local, "local: {constraints: soft}"))
                .find("expected one of native, penalty"),
            std::string::npos);
  EXPECT_NE(ProblemError(Replace(good, local, "local: {step: 2}")).find("search.local.step"),
            std::string::npos);
  EXPECT_NE(ProblemError(Replace(good, local, "local: {restarts: -1}")).find("restarts"),
            std::string::npos);
  EXPECT_NE(ProblemError(Replace(good, "global: {evals: 4, population: 4}",
                                 "global: {algorithm: cmaes, sigma: 0}"))
                .find("search.global.sigma"),
            std::string::npos);
  const TuningProblem cma = ParseTuningProblem(
      Replace(good, "global: {evals: 4, population: 4}",
              "global: {algorithm: cmaes, sigma_of: shortest, resamples: 30}"),
      "problem.yaml");
  EXPECT_EQ(cma.search.global_sigma_of, SigmaOf::kShortest);
  EXPECT_EQ(cma.search.global_resamples, 30);
  EXPECT_EQ(p.search.global_sigma_of, SigmaOf::kEach);
  EXPECT_EQ(p.search.global_resamples, 0);
  EXPECT_NE(ProblemError(Replace(good, "global: {evals: 4, population: 4}",
                                 "global: {algorithm: cmaes, sigma_of: longest}"))
                .find("expected one of each, shortest"),
            std::string::npos);
  EXPECT_EQ(p.search.local_step_of, LocalStepOf::kRange);
  EXPECT_NE(ProblemError(Replace(good, local, "local: {step_of: sigma}"))
                .find("expected one of range, cmaes"),
            std::string::npos);
  EXPECT_NE(ProblemError(Replace(good, "global: {evals: 4, population: 4}",
                                 "global: {resamples: -1}"))
                .find("resamples"),
            std::string::npos);
  EXPECT_NE(ProblemError(Replace(good, "global: {evals: 4, population: 4}",
                                 "global: {algorithm: de}"))
                .find("expected one of isres, cmaes, crs2_lm, esch, none"),
            std::string::npos);
}

// Every word the problem file accepts for a search choice is parsed into its enum once, and
// that enum writes the same word back (the history's stages, the provenance and tune.json
// name the choices through these *Name functions).
TEST(TuneProblemTest, SearchChoicesParseToEnumsThatWriteTheirWordsBack) {
  const std::string good = TinyProblemText(Table2(), 10);
  const std::string global = "global: {evals: 4, population: 4}";
  const std::string local = "local: {evals: 4, starts: 1}";
  const auto parse = [&](const std::string& g, const std::string& l) {
    return ParseTuningProblem(Replace(Replace(good, global, g), local, l), "problem.yaml").search;
  };
  for (const std::string_view name : kGlobalAlgorithmNames) {
    const SearchSpec s = parse("global: {algorithm: " + std::string(name) + ", evals: 4}", local);
    EXPECT_EQ(GlobalAlgorithmName(s.global_algorithm), name);
  }
  for (const std::string_view name : kLocalAlgorithmNames) {
    const SearchSpec s = parse(global, "local: {algorithm: " + std::string(name) + "}");
    EXPECT_EQ(LocalAlgorithmName(s.local_algorithm), name);
  }
  for (const std::string_view name : kLocalConstraintsNames) {
    const SearchSpec s = parse(global, "local: {constraints: " + std::string(name) + "}");
    EXPECT_EQ(LocalConstraintsName(s.local_constraints), name);
  }
  for (const std::string_view name : kSigmaOfNames) {
    const SearchSpec s = parse("global: {algorithm: cmaes, sigma_of: " + std::string(name) + "}",
                               local);
    EXPECT_EQ(SigmaOfName(s.global_sigma_of), name);
  }
  for (const std::string_view name : kLocalStepOfNames) {
    const SearchSpec s = parse(global, "local: {step_of: " + std::string(name) + "}");
    EXPECT_EQ(LocalStepOfName(s.local_step_of), name);
  }
  for (const std::string_view name : kCmaesStartNames) {
    const SearchSpec s =
        parse("global: {algorithm: cmaes, from: " + std::string(name) + "}", local);
    EXPECT_EQ(CmaesStartName(s.global_from), name);
  }
  const SearchSpec s = parse("global: {algorithm: esch, from: centre}",
                             "local: {algorithm: neldermead, constraints: penalty}");
  EXPECT_EQ(s.global_algorithm, GlobalAlgorithm::kEsch);
  EXPECT_EQ(s.global_from, CmaesStart::kCentre);
  EXPECT_EQ(s.local_algorithm, LocalAlgorithm::kNelderMead);
  EXPECT_EQ(s.local_constraints, LocalConstraints::kPenalty);
}

// The number the bound-only stages minimise: feasible points by their cost, every
// infeasible one above every feasible one (feasible costs stay below the failure penalty),
// the smaller violation first.
TEST(TuneSearchTest, PenalisedCostRanksInfeasibleBelowFeasible) {
  EXPECT_EQ(PenalisedCost(2.5, true, 0.3, 1000.0), 2.5);
  EXPECT_EQ(PenalisedCost(2.5, false, -0.1, 1000.0), 1002.5);  // a failed run, bound holds
  EXPECT_EQ(PenalisedCost(2.5, false, 0.5, 1000.0), 1502.5);
  EXPECT_LT(PenalisedCost(0.1, false, 0.2, 1000.0), PenalisedCost(0.1, false, 0.3, 1000.0));
  EXPECT_GT(PenalisedCost(0.0, false, 0.0, 1000.0), PenalisedCost(999.0, true, 0.0, 1000.0));
}

TEST(TuneDeterminismTest, SameBytesAtOneAndTwoThreads) {
  const auto dir = TempDir("determinism");
  const TuningProblem p = ParseTuningProblem(TinyProblemText(Table2(), 10), "problem.yaml");
  TuneOptions o1;
  o1.history_path = (dir / "h1.jsonl").string();
  auto e1 = MakeOpenMpEvaluator(1);
  const TuneResult r1 = Tune(p, o1, *e1);
  TuneOptions o2;
  o2.history_path = (dir / "h2.jsonl").string();
  auto e2 = MakeOpenMpEvaluator(2);
  const TuneResult r2 = Tune(p, o2, *e2);
  EXPECT_GT(r1.evaluations, 5);
  EXPECT_LE(r1.evaluations, 10);
  EXPECT_TRUE(r1.stop_reason == StopReason::kMaxEvals ||
              r1.stop_reason == StopReason::kStagesDone)
      << StopReasonName(r1.stop_reason);
  EXPECT_EQ(GainsText(p, r1), GainsText(p, r2));
  // Every byte but the wall times (the work counters included) is the same at 1 and 2 threads.
  EXPECT_EQ(WithoutWallTimes(ReadAll(o1.history_path)), WithoutWallTimes(ReadAll(o2.history_path)));
  // One history line per evaluation, plus the header.
  const std::string h = ReadAll(o1.history_path);
  EXPECT_EQ(std::count(h.begin(), h.end(), '\n'), r1.evaluations + 1);
  // Every evaluation line ends with the work of each of its two simulations.
  const std::string line1 = h.substr(h.find('\n') + 1, h.find('\n', h.find('\n') + 1) - h.find('\n'));
  const std::regex work(
      R"("margin":\[[^\]]*\],"steps":\[[1-9][0-9]*,[1-9][0-9]*\],"error_test_failures":\[[0-9]+,[0-9]+\],)"
      R"("jacobians":\[[1-9][0-9]*,[1-9][0-9]*\],"rhs":\[[1-9][0-9]*,[1-9][0-9]*\],)"
      R"("nonlinear_failures":\[[0-9]+,[0-9]+\],"wall_seconds":\[[0-9.e-]+,[0-9.e-]+\]\}\n$)");
  EXPECT_TRUE(std::regex_search(line1, work)) << line1;
  // A different seed explores differently.
  TuneOptions o3;
  o3.seed = 99;
  const TuneResult r3 = Tune(p, o3, *e1);
  EXPECT_NE(r3.best_x, r1.best_x);
}

TEST(TuneDeterminismTest, CmaEsAndRestartsGiveTheSameBytesAtOneAndTwoThreads) {
  const auto dir = TempDir("determinism_cmaes");
  const TuningProblem p = ParseTuningProblem(
      Replace(Replace(TinyProblemText(Table2(), 24), "global: {evals: 4, population: 4}",
                      "global: {algorithm: cmaes, evals: 16, population: 4, from: centre, "
                      "restarts: 2, stall: 1}"),
              "local: {evals: 4, starts: 1}",
              "local: {evals: 2, starts: 1, restarts: 1, step_of: cmaes}"),
      "problem.yaml");
  TuneOptions o1;
  o1.history_path = (dir / "h1.jsonl").string();
  auto e1 = MakeOpenMpEvaluator(1);
  const TuneResult r1 = Tune(p, o1, *e1);
  TuneOptions o2;
  o2.history_path = (dir / "h2.jsonl").string();
  auto e2 = MakeOpenMpEvaluator(2);
  const TuneResult r2 = Tune(p, o2, *e2);
  EXPECT_NE(ReadAll(o1.history_path).find("\"stage\":\"cmaes\""), std::string::npos);
  EXPECT_NE(ReadAll(o1.history_path).find("\"stage\":\"cmaes_restart\""), std::string::npos);
  EXPECT_EQ(GainsText(p, r1), GainsText(p, r2));
  EXPECT_EQ(WithoutWallTimes(ReadAll(o1.history_path)), WithoutWallTimes(ReadAll(o2.history_path)));
}

// A CMA-ES run that stalls restarts from its best point (`global.restarts`, `stall`; here
// after one generation without improvement): the history names the restarted run's points,
// the stalled run's stop says so, and the result is still the best feasible point evaluated,
// never worse than the start.
TEST(TuneSearchTest, CmaEsRestartsOnAStallAndTheResultIsTheBestEvaluatedPoint) {
  const auto dir = TempDir("cmaes_restart");
  const int max_evals = 1 + 3 + 24;
  const TuningProblem p = ParseTuningProblem(
      Replace(Replace(TinyProblemText(Table2(), max_evals), "global: {evals: 4, population: 4}",
                      "global: {algorithm: cmaes, evals: 24, population: 4, from: centre, "
                      "restarts: 2, stall: 1, growth: 1}"),
              "local: {evals: 4, starts: 1}", "local: {algorithm: none}"),
      "problem.yaml");
  EXPECT_EQ(p.search.global_restarts, 2);
  EXPECT_EQ(p.search.global_stall, 1);
  TuneOptions options;
  options.history_path = (dir / "h.jsonl").string();
  auto evaluator = MakeOpenMpEvaluator(2);
  const TuneResult r = Tune(p, options, *evaluator);
  const std::string h = ReadAll(options.history_path);
  EXPECT_NE(h.find("\"stage\":\"cmaes_restart\""), std::string::npos);
  ASSERT_GE(r.optimizer_stops.size(), 2u);
  EXPECT_EQ(OptimizerStopText(r.optimizer_stops.front()), "cmaes: stalled");
  EXPECT_EQ(OptimizerStopText(r.optimizer_stops.back()), "cmaes_restart: maxeval_reached");
  const std::vector<RecordedEvaluation> history =
      ReadHistory(options.history_path, {r.problem_hash, r.seed, Dimension(p.decision), max_evals});
  ASSERT_EQ(static_cast<int>(history.size()), max_evals);
  double best = INFINITY;
  for (const RecordedEvaluation& e : history) {
    if (e.feasible) best = std::min(best, e.cost);
  }
  ASSERT_EQ(r.status, TuneStatus::kSuccess) << r.message;
  EXPECT_EQ(r.best_evaluation.cost, best);
  EXPECT_LE(r.best_evaluation.cost, r.start_evaluation.cost);
  const std::string text = TinyProblemText(Table2(), max_evals);
  for (const char* bad :
       {"stall: 0", "restarts: -1", "growth: 0", "growth: 17", "growth: 1000000000"}) {
    const std::string error =
        ProblemError(Replace(text, "global: {evals: 4, population: 4}",
                             std::string("global: {algorithm: cmaes, evals: 4, ") + bad + "}"));
    EXPECT_NE(error.find(std::string(bad).substr(0, std::string(bad).find(':'))), std::string::npos)
        << bad << ": " << error;
    EXPECT_NE(error.find("problem.yaml:"), std::string::npos) << bad << ": " << error;
  }
  EXPECT_NE(ProblemError(Replace(text, "global: {evals: 4, population: 4}",
                                 "global: {algorithm: cmaes, evals: 4, growth: 17}"))
                .find("[1, 16]"),
            std::string::npos);
  // The restart keys belong to CMA-ES: with another global algorithm they are refused.
  for (const char* key : {"restarts: 1", "stall: 5", "growth: 2"}) {
    const std::string error =
        ProblemError(Replace(text, "global: {evals: 4, population: 4}",
                             std::string("global: {algorithm: isres, evals: 4, ") + key + "}"));
    EXPECT_NE(error.find(std::string(key).substr(0, std::string(key).find(':'))),
              std::string::npos) << key << ": " << error;
    EXPECT_NE(error.find("cmaes"), std::string::npos) << key << ": " << error;
  }
}

TEST(TuneResumeTest, InterruptedRunResumesToTheSameGains) {
  const auto dir = TempDir("resume");
  const TuningProblem p = ParseTuningProblem(TinyProblemText(Table2(), 12), "problem.yaml");
  auto evaluator = MakeOpenMpEvaluator(2);
  TuneOptions full;
  full.history_path = (dir / "full.jsonl").string();
  const TuneResult uninterrupted = Tune(p, full, *evaluator);

  // "Killed" after 7 evaluations, in the middle of writing the eighth line.
  TuneOptions part;
  part.history_path = (dir / "part.jsonl").string();
  part.max_evals = 7;
  const TuneResult first = Tune(p, part, *evaluator);
  EXPECT_EQ(first.evaluations, 7);
  { std::ofstream(part.history_path, std::ios::app) << "{\"eval\":7,\"stage\":\"is"; }

  TuneOptions resume;
  resume.history_path = part.history_path;
  resume.resume = true;
  const TuneResult resumed = Tune(p, resume, *evaluator);
  EXPECT_EQ(resumed.replayed, 7);
  EXPECT_EQ(resumed.evaluations, uninterrupted.evaluations);
  EXPECT_EQ(resumed.best_x, uninterrupted.best_x);
  EXPECT_EQ(GainsText(p, resumed), GainsText(p, uninterrupted));
  // The torn line was cut off before the resumed run appended: after the header (which
  // records the first run's --max-evals) the checkpoint is the uninterrupted run's, byte for
  // byte.
  const std::string resumed_history = WithoutWallTimes(ReadAll(resume.history_path));
  const std::string full_history = WithoutWallTimes(ReadAll(full.history_path));
  EXPECT_EQ(resumed_history.substr(resumed_history.find('\n')),
            full_history.substr(full_history.find('\n')));

  // Resuming another problem's history is refused.
  const TuningProblem other = ParseTuningProblem(TinyProblemText(Table2(), 12, "[2, 50]"), "problem.yaml");
  EXPECT_THROW(Tune(other, resume, *evaluator), core::InputError);
  TuneOptions no_history;
  no_history.resume = true;
  EXPECT_THROW(Tune(p, no_history, *evaluator), core::InputError);
}

std::string GainsWithLoadLeakage(const std::filesystem::path& dir, double a) {
  io::GainsFile g = io::LoadGainsFile(Table2());
  for (auto& s : g.controller.load) s.gains.A = a;
  const std::string path = (dir / "start.yaml").string();
  io::WriteGainsFile(path, g);
  return path;
}

TEST(TuneConstraintTest, ViolatingStartEndsFeasibleOrReportsFailure) {
  // A = 5 on the load side puts K_min above Table 2's K = 5. Raising K or B moves the loop's
  // own nonlinearity (W_s, F_s) too, so whether 10 evaluations reach feasibility is the
  // search's business; the contract is that the result is never a success unless the
  // re-check holds for every subsystem.
  const auto dir = TempDir("violating_start");
  const TuningProblem p = ParseTuningProblem(
      TinyProblemText(GainsWithLoadLeakage(dir, 5.0), 10, "[1, 1000]"), "problem.yaml");
  auto evaluator = MakeOpenMpEvaluator(2);
  const TuneResult r = Tune(p, TuneOptions{}, *evaluator);
  EXPECT_FALSE(r.start_evaluation.feasible);
  EXPECT_FALSE(r.start_evaluation.theorem2[0].holds);  // load_1
  bool all_hold = r.best_evaluation.feasible;
  for (const Theorem2Check& c : r.best_evaluation.theorem2) {
    all_hold = all_hold && c.holds && c.k > (1.0 + p.objective.theorem2_margin) * c.k_min;
  }
  if (r.status == TuneStatus::kSuccess) {
    EXPECT_TRUE(all_hold);
  } else {
    EXPECT_FALSE(all_hold);
    EXPECT_FALSE(r.message.empty());
  }
}

TEST(TuneConstraintTest, UnreachableBoundIsReportedAsFailure) {
  // A = 1e4: K_min is in the thousands, the K bounds stop at 50: nothing is feasible.
  const auto dir = TempDir("unreachable");
  const TuningProblem p = ParseTuningProblem(
      TinyProblemText(GainsWithLoadLeakage(dir, 1e4), 6), "problem.yaml");
  auto evaluator = MakeOpenMpEvaluator(2);
  const TuneResult r = Tune(p, TuneOptions{}, *evaluator);
  EXPECT_EQ(r.status, TuneStatus::kInfeasible);
  EXPECT_FALSE(r.best_evaluation.feasible);
  EXPECT_FALSE(r.message.empty());
  const std::string stability = StabilityYaml(r.best_controller, r.best_evaluation, 0.1);
  EXPECT_NE(stability.find("holds: false"), std::string::npos);
}

}  // namespace
}  // namespace ninatune::tuners
