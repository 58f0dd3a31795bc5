// ninatune tune --problem P.yaml [--plant plant.yaml] --out gains.yaml [--threads N] [--seed S]
//               [--max-evals N] [--history H.jsonl] [--resume] [--force] [--quiet]
// ninatune tune --problem P.yaml --print-space
//
// After the search, the slowest safe sample rate of the result (tuners/sample_rate.h) goes
// into the stability block as `max_safe_sample_time` (for a sampled problem; a
// continuous-only problem writes null and the reason: `verify --sample-rate on` searches it).
// --print-space prints the free variables as JSON in the order `tune` searches them, named as
// in the history (tuners/search_space.h), and runs nothing: with `ninatune evaluate` the ask
// and tell of another optimiser.
//
// Searches the NINA gains of a tuning problem (tuners/tuning_problem.h) under the Theorem-2
// constraint (tuners/tuner.h), writes the gains file with its `stability` and `provenance`
// blocks and prints a before/after table against the start gains. The history (default
// <out>.history.jsonl) is the checkpoint: --resume replays it and continues. Exit 0 when the
// result satisfies Theorem 2 on the re-check; 1 when no feasible gains were found (the file
// is still written, marked `holds: false` / `status: infeasible`, so export refuses it).
// SIGINT / SIGTERM stop the search cleanly (src/app/interrupt.h): the running simulations
// finish, every finished evaluation is in the history, no gains file is written, the command
// prints the --resume command line and exits 130 (the shell's code for an interrupt).
// An existing history is never truncated silently: without --resume it is exit 2 unless
// --force. Two tunes on one --out exclude each other (output_lock.h); outputs equal to an
// input are refused (path_collision.h); history write errors are exit 1 naming the file.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "src/app/cli_checks.h"
#include "src/app/commands.h"
#include "src/app/evaluator.h"
#include "src/app/exit_codes.h"
#include "src/app/interrupt.h"
#include "src/app/output_directory.h"
#include "src/app/output_lock.h"
#include "src/app/path_collision.h"
#include "src/core/input_error.h"
#include "src/io/gains_file.h"
#include "tuners/batch_evaluator.h"
#include "tuners/sample_rate.h"
#include "tuners/search_space.h"
#include "tuners/tuner.h"
#include "tuners/tuning_problem.h"

namespace ninatune::app {
namespace {

struct TuneArguments {
  std::string problem, plant, out, history;
  int threads = 0;
  std::uint64_t seed = 0;
  bool has_seed = false;
  int max_evals = 0;
  bool resume = false;
  bool force = false;
  bool quiet = false;
  bool print_space = false;
};

// The command line that continues this run from its checkpoint.
std::string ResumeCommand(const TuneArguments& args, const std::string& history) {
  std::string line = "ninatune tune --problem " + args.problem;
  if (!args.plant.empty()) line += " --plant " + args.plant;
  line += " --out " + args.out + " --history " + history;
  if (args.has_seed) line += fmt::format(" --seed {}", args.seed);
  if (args.max_evals > 0) line += fmt::format(" --max-evals {}", args.max_evals);
  if (args.threads > 0) line += fmt::format(" --threads {}", args.threads);
  return line + " --resume";
}

void PrintTable(const tuners::TuningProblem& problem, const tuners::TuneResult& r) {
  fmt::print("{:<22} {:>14} {:>14}\n", "gain", "start", "tuned");
  for (const std::string& name : tuners::SubsystemNames(r.start_controller)) {
    const auto* a = tuners::FindGains(r.start_controller, name);
    const auto* b = tuners::FindGains(r.best_controller, name);
    for (const auto& f : controllers::NinaGains<double>::Fields()) {
      fmt::print("{:<22} {:>14.6g} {:>14.6g}\n", fmt::format("{}.{}", name, f.name),
                 a->*(f.member), b->*(f.member));
    }
  }
  fmt::print("\n{:<22} {:>14} {:>14}\n", "objective", "start", "tuned");
  fmt::print("{:<22} {:>14.6g} {:>14.6g}\n", "aggregate", r.start_evaluation.cost,
             r.best_evaluation.cost);
  for (std::size_t s = 0; s < problem.set.scenarios.size(); ++s) {
    const auto& so = r.start_evaluation.outcomes[s];
    const auto& bo = r.best_evaluation.outcomes[s];
    fmt::print("{:<22} {:>14} {:>14}\n", problem.set.scenarios[s].name,
               fmt::format("{:.6g}{}", so.cost,
                           so.status == simulation::SimulationStatus::kOk
                               ? ""
                               : std::string(" ") + simulation::StatusName(so.status)),
               fmt::format("{:.6g}{}", bo.cost,
                           bo.status == simulation::SimulationStatus::kOk
                               ? ""
                               : std::string(" ") + simulation::StatusName(bo.status)));
    for (std::size_t k = 0; k < bo.max_abs_error_deg.size(); ++k) {
      const std::string name = tuners::SubsystemNames(r.best_controller)[k];
      if (name.rfind("load_", 0) != 0) continue;
      fmt::print("{:<22} {:>14.4g} {:>14.4g}\n", "  max|e| " + name + " deg",
                 so.max_abs_error_deg[k], bo.max_abs_error_deg[k]);
    }
  }
  fmt::print("\n{:<10} {:>12} {:>12} {:>12} {:>12} {:>12} {:>12} {:>6}\n", "Theorem 2", "K",
             "K_min", "margin G", "W_s", "F_s", "|xi| bound", "holds");
  const auto names = tuners::SubsystemNames(r.best_controller);
  for (std::size_t k = 0; k < names.size(); ++k) {
    const tuners::Theorem2Check& c = r.best_evaluation.theorem2[k];
    fmt::print("{:<10} {:>12.5g} {:>12.5g} {:>12.5g} {:>12.5g} {:>12.5g} {:>12.5g} {:>6}\n",
               names[k], c.k, c.k_min, c.margin, c.bounds.alternating, c.bounds.steady,
               c.ultimate_xi_bound, c.holds ? "yes" : "NO");
  }
}

int RunTune(const TuneArguments& args) {
  if (args.print_space) {
    const tuners::TuningProblem problem = tuners::LoadTuningProblem(args.problem, args.plant);
    std::fputs(tuners::SearchSpaceJson(problem).c_str(), stdout);
    return 0;
  }
  if (args.out.empty()) throw core::InputError("", 0, "--out", "required (the gains file to write)");
  // Fail before the search, not after it, when the output cannot be written.
  CheckOutputFile(args.out, "--out");
  const tuners::TuningProblem problem = tuners::LoadTuningProblem(args.problem, args.plant);
  tuners::TuneOptions options;
  if (args.has_seed) options.seed = args.seed;
  if (args.max_evals > 0) options.max_evals = args.max_evals;
  options.history_path = args.history.empty() ? args.out + ".history.jsonl" : args.history;
  options.resume = args.resume;
  CheckNoPathCollisions({{"--problem", args.problem}, {"--plant", args.plant}},
                        {{"--out", args.out},
                         {"--history", options.history_path},
                         {"the lock of --out", args.out + ".lock"},
                         {"the lock of --history", options.history_path + ".lock"}});
  // One tune per output at a time, and one per history: two tunes with other --out but one
  // --history would interleave their evaluations in one checkpoint.
  std::optional<OutputLock> lock, history_lock;
  if (IsOutputProcess()) {
    lock.emplace(args.out, "--out");
    history_lock.emplace(options.history_path, "--history");
  }
  std::error_code ec;
  // Only the output process writes the history (the others see it appear as it is written).
  if (IsOutputProcess() && !args.resume && !args.force &&
      std::filesystem::file_size(options.history_path, ec) > 0 && !ec) {
    throw core::InputError(
        options.history_path, 0, "--history",
        "the history of an earlier run exists and a new run would truncate it; pass --resume to "
        "continue that run, --force to start over (the old history is lost), or another "
        "--history");
  }
  options.progress_stream = args.quiet || !IsOutputProcess() ? nullptr : stderr;
  const auto evaluator = MakeEvaluator(args.threads);
  options.write_history = IsOutputProcess();
  const InterruptGuard interrupt(
      IsOutputProcess() ? fmt::format("ninatune: the checkpoint {} keeps every finished "
                                      "evaluation; continue with:\n  {}\n",
                                      options.history_path, ResumeCommand(args, options.history_path))
                        : std::string());
  options.stop = interrupt.flag();
  const tuners::TuneResult result = tuners::Tune(problem, options, *evaluator);
  if (result.status == tuners::TuneStatus::kInterrupted) {
    if (IsOutputProcess()) {
      fmt::print(stderr,
                 "ninatune: tune stopped by signal {}: {}; no gains file written.\n"
                 "The checkpoint {} keeps every finished evaluation; continue with:\n"
                 "  {}\n",
                 interrupt.signal_number(), result.message, options.history_path,
                 ResumeCommand(args, options.history_path));
    }
    return kExitInterrupted;
  }
  // Every process runs the sample-rate search (its simulations are split over them).
  const std::string rate_yaml = tuners::TunedSampleRateYaml(problem, result, *evaluator);
  if (!IsOutputProcess()) return result.status == tuners::TuneStatus::kSuccess ? 0 : 1;

  io::WriteGainsFile(args.out,
                     tuners::TunedGainsFile(problem, result, rate_yaml, NINATUNE_VERSION));

  fmt::print("tuned {} ({} decision variables, {} scenarios): {} evaluations ({} replayed), "
             "{} simulations in {:.1f} s, stop: {}, seed {}\n",
             args.problem, tuners::Dimension(problem.decision), problem.set.scenarios.size(),
             result.evaluations, result.replayed, result.simulations, result.wall_seconds,
             tuners::StopReasonName(result.stop_reason), result.seed);
  const int live = result.evaluations - result.replayed;
  fmt::print("search: {:.3f} s, {:.3f} evaluations/s at {} process(es) x {} thread(s)\n",
             result.search_seconds,
             result.search_seconds > 0.0 ? live / result.search_seconds : 0.0,
             evaluator->processes(), evaluator->threads());
  PrintTable(problem, result);
  fmt::print("\nstability: {}", rate_yaml);
  fmt::print("wrote {} (history {})\n", args.out, options.history_path);
  if (result.status != tuners::TuneStatus::kSuccess) {
    fmt::print(stderr, "ninatune: tune FAILED: {}; {} is marked infeasible\n", result.message,
               args.out);
    return kExitFailure;
  }
  return 0;
}

CommandRunner RegisterTune(CLI::App& app) {
  auto args = std::make_shared<TuneArguments>();
  CLI::App* cmd = app.add_subcommand("tune", "Tune NINA gains under the Theorem-2 bound");
  cmd->add_option("--problem", args->problem, "Tuning problem file (YAML)")->required();
  cmd->add_option("--plant", args->plant, "Plant file (YAML); default: the problem's");
  cmd->add_option("--out", args->out, "Gains file to write (YAML); required unless --print-space");
  cmd->add_flag("--print-space", args->print_space,
                "Print the free variables (JSON) in search order and exit");
  cmd->add_option("--threads", args->threads, "OpenMP threads (default: all)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option_function<std::uint64_t>(
      "--seed", [args](const std::uint64_t& s) { args->seed = s; args->has_seed = true; },
      "Seed (default: the problem's)")
      ->check(UnsignedInteger());
  cmd->add_option("--max-evals", args->max_evals, "Evaluation budget (default: the problem's)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--history", args->history,
                  "JSON-lines history and checkpoint (default: <out>.history.jsonl)");
  cmd->add_flag("--resume", args->resume, "Replay the history, then continue");
  cmd->add_flag("--force", args->force, "Start over even if the history of an earlier run exists");
  cmd->add_flag("--quiet", args->quiet, "No progress lines");
  return [args] { return RunTune(*args); };
}

const CommandRegistration kRegistration{"tune", &RegisterTune};

}  // namespace
}  // namespace ninatune::app
