// ninatune identify --model rig|rigid_axis --log A.csv [--log B.csv ...] [--spec S.yaml]
//                   [--validate C.csv ...] [--gear-ratio N] [--method output_error|equation_error]
//                   [--max-iterations N] [--segment-duration S] [--cutoff-hz F]
//                   [--decimation N] [--output-error-decimation N] [--min-fit-percent P]
//                   [--max-residual-rms R] [--max-samples N] [--starts N] [--start-seed S]
//                   [--threads N]
//                   --out plant.yaml [--report DIR]
//
// Identifies the plant from logs (identification/identify.h), writes the plant file
// (DESIGN.md section 9) and prints the parameter table and the fit per log. With --report,
// DIR/<log stem>_validation.csv holds measured and simulated channels of every validation
// (or, without --validate, estimation) log for reports/plot_identification.py.
//
// Exit codes (DESIGN.md section 9) and the numerical outcomes of identification/
// numerical_outcome.h:
//   0  identified. The plant file's identification block counts the numerical outcomes even
//      then: residual evaluations and how many were not finite (rejected trial steps), every
//      Ceres solve and how it ended, the covariance method.
//   2  bad input, the user's to fix. The logs, spec or options are wrong (core::InputError
//      naming file, line and key); the output location is unusable (--out a directory, its
//      directory a file or not writable, --report not a writable directory, a dangling link
//      on the way to either, one path given as both or one inside the other, a report trace
//      or <out>.rejected.yaml that is a directory, a name of one of them longer than the
//      file system holds (NAME_MAX, PATH_MAX): checked before the identification starts,
//      so a long fit is never lost at the end; missing directories are created only when a
//      file is written; the report traces and the plant are replaced together or not at
//      all (io::AtomicFileSet: each written to a temporary beside it, then all renamed), so
//      a write that fails after the fit anyway leaves every earlier trace and plant as it
//      was and removes the directories the run created; SIGINT, SIGTERM and SIGHUP wait
//      until the set was committed or removed); or the logs cannot
//      identify the parameters: no_excitation (no log moves) and not_identifiable (a zero or
//      collinear regressor / Jacobian column, the message names the parameters, the reason
//      and the remedy: fix one in the spec or record a log that excites it). Those two are
//      properties of the data, not of the solver: rerunning cannot help, a better log or a
//      fixed parameter does, which is what exit 2 tells a script.
//   1  the fit failed on data that could identify the plant: fit_failed, no_convergence,
//      non_finite_model (the model diverged in the shooting; the message gives how many
//      residual evaluations were not finite), covariance_failed, not_physical (estimates no
//      rig has), validation_rejected (the free-run fit of a position channel is below
//      min_fit_percent, or the output error's residual RMS in the data's noise levels is
//      above max_residual_rms: the plant is written beside --out as <out>.rejected.yaml,
//      clearly named, for inspection, never as --out).
// With any fault no plant file and no --report traces are written (a plant without a
// converged fit and a covariance would look valid and not be); the parameters the fit
// reached are printed with the faults, one line each: "ninatune identify: <kind>: <message>".
// Data faults win when both kinds occur.
#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iterator>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "identification/identify.h"
#include "identification/validation.h"
#include "src/app/cli_checks.h"
#include "src/app/commands.h"
#include "src/app/identify_outcome.h"
#include "src/app/output_directory.h"
#include "src/app/path_collision.h"
#include "src/core/input_error.h"
#include "src/io/atomic_file.h"
#include "src/io/directory_lock.h"
#include "src/io/plant_file.h"

namespace ninatune::app {
namespace {

struct IdentifyArguments {
  std::string model = "rig";
  std::vector<std::string> logs, validate;
  std::string spec, out, report, method;
  double gear_ratio = 0.0;
  std::optional<int> max_iterations, decimation, output_error_decimation, max_samples, starts,
      start_seed, jackknife_blocks;
  int threads = 0;
  std::optional<double> segment_duration, cutoff_hz, min_fit_percent, max_residual_rms;
};

// <out> without its .yaml/.yml extension + ".rejected.yaml".
std::string RejectedPath(const std::string& out) {
  std::filesystem::path path(out);
  const std::string ext = path.extension().string();
  if (ext == ".yaml" || ext == ".yml") path.replace_extension();
  return path.string() + ".rejected.yaml";
}

void PrintFits(const char* title, const std::vector<identification::ValidationResult>& results) {
  for (const auto& v : results) {
    fmt::print("{} {}{}:", title, v.source,
               v.horizon > 0.0 ? fmt::format(" (free runs over {:.3g} s windows)", v.horizon) : "");
    for (const auto& c : v.channels) {
      fmt::print("  {} fit {} %, RMSE {:.4g}, residual {}", c.name,
                 identification::FitPercentText(c.fit_percent), c.rmse,
                 !c.whiteness_measured ? "whiteness not measured (a diverged or constant residual)"
                 : c.white             ? "white"
                                       : fmt::format("not white ({}/20 lags)", c.lags_outside));
    }
    fmt::print("\n");
  }
}

// The nearest existing entry on the way to `dir` ("." for a relative path with no existing
// part); what is there when it is not a directory is refused by the caller. A symbolic link
// counts as existing even when its target is missing (fs::exists follows it and walked past a
// dangling link, which create_directories then failed on after the plant was written).
std::filesystem::path NearestExisting(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  for (fs::path up = dir; !up.empty(); up = up.parent_path()) {
    if (fs::exists(fs::symlink_status(up, ec))) return up;
    if (up == up.parent_path()) break;
  }
  return ".";
}

// Checks before the work starts that the directory `dir` exists and can be written, or that
// it can be created: its nearest existing ancestor is a writable directory. Creates nothing,
// so a failed identification leaves no empty directories behind (CreateOutputDirectory
// makes them when a result is written).
void CheckOutputDirectory(const std::string& dir, const std::string& path,
                          const std::string& option) {
  namespace fs = std::filesystem;
  const fs::path existing = NearestExisting(dir);
  std::error_code ec;
  if (!fs::exists(fs::status(existing, ec))) {
    throw core::InputError(path, 0, option,
                           fmt::format("cannot create the directory: '{}' is a symbolic link "
                                       "to a missing target", existing.string()));
  }
  if (existing != fs::path(dir) && !fs::is_directory(existing, ec)) {
    throw core::InputError(path, 0, option,
                           fmt::format("cannot create the directory: '{}' is a file, not a "
                                       "directory", existing.string()));
  }
  PrepareOutputDirectory(existing.string(), option);  // exists: checks, creates nothing
}

// --out names a file whose directory exists and can be written, or can be created.
void CheckOutputFileLocation(const std::string& path, const std::string& option) {
  namespace fs = std::filesystem;
  io::CheckTargetName(path, option);
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    throw core::InputError(path, 0, option, "expected a file to write, found a directory");
  }
  const fs::path parent = fs::path(path).parent_path();
  CheckOutputDirectory(parent.empty() ? "." : parent.string(), path, option);
}

// A file to be written: a name too long for the file system is refused now, before the fit,
// and, when its directory exists already, a directory, FIFO or device in its place too.
void CheckPlacedOutputFile(const std::string& path, const std::string& option) {
  io::CheckTargetName(path, option);
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  std::error_code ec;
  if (std::filesystem::is_directory(parent.empty() ? "." : parent, ec)) CheckOutputFile(path, option);
}

// The directories one identify run creates: Discard removes those still empty (deepest
// first, rmdir through io::RemoveEmptyDirectories: one that holds anything, or a file that
// took a directory's name meanwhile, stays), so a write that fails after the fit (a full
// disk, a path taken meanwhile) leaves no empty directories. The files themselves are
// replaced together or not at all (io::AtomicFileSet): a failure before the commit leaves
// every earlier file as it was.
//
// Not io::CreatedDirectories: that one creates below one existing root, under the root's
// lock, so that two compares into one DIR never remove a run directory the other is about to
// write into. identify's --out and --report may be created from different existing
// ancestors (any directory up to /), so there is no one directory to lock; they are created
// with PrepareOutputDirectory's checks and messages (exit 2) instead. What is given up: a
// second ninatune writing into a directory this run created, at the same moment this run
// fails, may find it removed before it stages its file (its write then fails; nothing that
// was there is lost).
class CreatedDirectories {
 public:
  // Creates the directory of the file `path` (checked before by CheckOutputFileLocation).
  void DirectoryOf(const std::string& path, const std::string& option) {
    const std::filesystem::path parent = std::filesystem::path(path).parent_path();
    Directory(parent.empty() ? "." : parent.string(), option);
  }
  void Directory(const std::string& dir, const std::string& option) {
    std::error_code ec;
    for (std::filesystem::path up = dir; !up.empty() && !std::filesystem::exists(up, ec);
         up = up.parent_path()) {
      directories_.push_back(up);
      if (up == up.parent_path()) break;
    }
    PrepareOutputDirectory(dir, option);
  }
  void Discard() {
    // Deepest first, by components of the absolute path (two spellings of one tree agree).
    auto depth = [](const std::filesystem::path& p) {
      std::error_code absolute_ec;
      const std::filesystem::path a = std::filesystem::absolute(p, absolute_ec).lexically_normal();
      return std::distance(a.begin(), a.end());
    };
    std::sort(directories_.begin(), directories_.end(),
              [&](const auto& a, const auto& b) { return depth(a) > depth(b); });
    std::vector<std::string> deepest_first;
    for (const std::filesystem::path& dir : directories_) deepest_first.push_back(dir.string());
    io::RemoveEmptyDirectories(deepest_first);
  }

 private:
  std::vector<std::filesystem::path> directories_;
};

// Runs `write` with the run's CreatedDirectories and an io::AtomicFileSet to stage its files
// in, then commits them. When `write` or the commit throws, the temporaries are removed
// (the set goes first) and then the directories the run created, before the error
// propagates: every file that was there before stays as it was. A rename failing during the
// commit (see io/atomic_file.h) leaves the files renamed before it new and the others old,
// and the error names both. SIGINT, SIGTERM and SIGHUP are deferred meanwhile
// (io::DeferredTerminationSignals) and take effect once the files are committed or the
// temporaries and directories removed: a signal never leaves temporaries or half the set.
template <typename Write>
void WriteOrDiscard(Write write) {
  const io::DeferredTerminationSignals deferred;  // goes last, after the cleanup
  CreatedDirectories created;
  try {
    io::AtomicFileSet files;
    write(&created, &files);
    files.Commit();
  } catch (const std::exception& e) {
    created.Discard();
    // A deferred signal ends the process as the guard goes, before main() could print why
    // the write failed (which files a failed commit already replaced): printed here.
    if (deferred.pending()) fmt::print(stderr, "ninatune identify: error: {}\n", e.what());
    throw;
  } catch (...) {
    created.Discard();
    throw;
  }
}

// The validation trace of `log` in the --report directory.
std::string ReportPath(const std::string& report, const std::string& log) {
  return (std::filesystem::path(report) /
          (std::filesystem::path(log).stem().string() + "_validation.csv"))
      .string();
}

// The --report traces and their paths, in the order written.
std::vector<std::pair<std::string, std::string>> ReportTraces(
    const IdentifyArguments& args, const identification::IdentifyResult& result) {
  const auto& shown = result.validation.empty() ? result.estimation_fit : result.validation;
  std::vector<std::pair<std::string, std::string>> traces;
  for (const auto& v : shown) {
    traces.emplace_back(ReportPath(args.report, v.source), identification::ValidationCsv(v));
  }
  return traces;
}

// Writes the --report traces and the plant, all or none (WriteOrDiscard), then prints the
// fits.
void WriteOutputs(const IdentifyArguments& args, const identification::IdentifyResult& result) {
  std::vector<std::pair<std::string, std::string>> traces;
  if (!args.report.empty()) traces = ReportTraces(args, result);
  WriteOrDiscard([&](CreatedDirectories* created, io::AtomicFileSet* files) {
    // Every directory first, then the files.
    created->DirectoryOf(args.out, "--out");
    if (!args.report.empty()) created->Directory(args.report, "--report");
    for (const auto& [path, text] : traces) files->Stage(path, text);
    files->Stage(args.out, io::FormatPlantFile(result.plant));
  });
  for (const auto& trace : traces) fmt::print("wrote {}\n", trace.first);
  PrintFits("fit on estimation log", result.estimation_fit);
  PrintFits("fit on validation log", result.validation);
}

int RunIdentify(const IdentifyArguments& args) {
  identification::IdentifyOptions options;
  options.model = ModelKindFromName(args.model);
  options.logs = args.logs;
  options.validation_logs = args.validate;
  if (!args.spec.empty()) options.spec_path = args.spec;
  if (args.gear_ratio > 0.0) options.gear_ratio = args.gear_ratio;
  if (!args.method.empty()) options.output_error = args.method == "output_error";
  options.output_error_max_iterations = args.max_iterations;
  options.decimation = args.decimation;
  options.output_error_decimation = args.output_error_decimation;
  options.segment_duration = args.segment_duration;
  options.cutoff_hz = args.cutoff_hz;
  options.min_fit_percent = args.min_fit_percent;
  options.max_residual_rms = args.max_residual_rms;
  options.max_samples = args.max_samples;
  options.starts = args.starts;
  options.start_seed = args.start_seed;
  options.jackknife_blocks = args.jackknife_blocks;
  options.start_threads = args.threads;
  {
    std::vector<NamedPath> inputs = {{"--spec", args.spec}};
    for (const std::string& log : args.logs) inputs.push_back({"--log", log});
    for (const std::string& log : args.validate) inputs.push_back({"--validate", log});
    std::vector<NamedPath> outputs = {{"--out", args.out}, {"--out", RejectedPath(args.out)}};
    if (!args.report.empty()) {
      for (const std::string& log : args.validate.empty() ? args.logs : args.validate) {
        outputs.push_back({"--report", ReportPath(args.report, log)});
      }
    }
    CheckNoPathCollisions(inputs, outputs);
    std::vector<NamedPath> estimation, validation;
    for (const std::string& log : args.logs) estimation.push_back({"--log", log});
    for (const std::string& log : args.validate) validation.push_back({"--validate", log});
    CheckIdentificationLogs(validation, estimation);
  }
  CheckOutputFileLocation(args.out, "--out");
  CheckPlacedOutputFile(RejectedPath(args.out), "--out");
  if (!args.report.empty()) {
    CheckOutputDirectory(args.report, args.report, "--report");
    for (const std::string& log : args.validate.empty() ? args.logs : args.validate) {
      CheckPlacedOutputFile(ReportPath(args.report, log), "--report");
    }
  }

  const identification::IdentifyResult result = identification::Identify(options);
  for (const std::string& w : result.warnings) fmt::print(stderr, "warning: {}\n", w);

  fmt::print("model {}, {} log(s), method {}\n", args.model, args.logs.size(),
             result.output_error_used ? "output error (multiple shooting)" : "equation error");
  if (result.output_error_used && !result.output_error.parameters.empty()) {
    const auto& oe = result.output_error;
    // The status is the fit's own (a cost of 0 or not finite, or a solve without a usable
    // solution, is `failed`, never `converged`); the costs are each solve's under its own
    // weights (numerical outcomes, below), which do not compare across a re-weighting.
    fmt::print("output error: {} after {} iterations, {} segments\n",
               identification::FitStatusName(oe.status), oe.iterations, oe.num_segments);
    if (oe.status != identification::FitStatus::kFailed) {
      fmt::print("output error: residual RMS {:.4g} noise sigmas over {} output residuals (the "
                 "data's noise levels; max_residual_rms {:.6g})\n",
                 oe.residual_rms_sigma, oe.measurement_residuals,
                 result.spec.max_residual_rms);
    }
    // The sub-step count was printed with its h lambda before the solve (stderr) and is in
    // the plant file as rk4_substeps: not repeated here.
  }
  if (!result.delays.empty()) {
    std::string line;
    for (const auto& d : result.delays) {
      line += fmt::format("  {} {:.3f} ms", d.channel, 1e3 * d.seconds);
      if (d.origin == "estimated") {
        if (d.applied) {
          line += fmt::format(" (sigma {:.2g} ms, {})", 1e3 * d.sigma, d.method);
        } else {
          line += fmt::format(" (estimate {:.3f} ms, {}: not applied)", 1e3 * d.estimated,
                              d.at_limit ? "at the search limit" : "below half a sample");
        }
      }
    }
    fmt::print("channel delays against q_motor ({}, positive = lags):{}\n",
               result.delays.front().origin, line);
  }
  if (!result.parameters.empty()) {
    fmt::print("{}", identification::FormatParameterTable(result.parameters));
    fmt::print("{}", identification::FormatPriors(result));
    fmt::print("{}", identification::FormatLogsNotEstimable(result));
    fmt::print("{}", identification::FormatStarts(result));
    fmt::print("{}", identification::FormatJackknife(result));
  }
  PrintNumericalOutcomes(stdout, result);
  if (const int code = IdentifyExitCode(result); code != 0) {
    std::fflush(stdout);
    PrintFaults(result, "ninatune identify: ");
    fmt::print(stderr, "ninatune identify: {} not written\n", args.out);
    if (result.rejected_plant) {
      PrintFits("fit on estimation log", result.estimation_fit);
      PrintFits("fit on validation log", result.validation);
      const std::string rejected = RejectedPath(args.out);
      WriteOrDiscard([&](CreatedDirectories* created, io::AtomicFileSet* files) {
        created->DirectoryOf(rejected, "--out");
        files->Stage(rejected, io::FormatPlantFile(*result.rejected_plant));
      });
      fmt::print(stderr, "ninatune identify: the rejected plant is in {} (for inspection; not "
                         "a result)\n", rejected);
    }
    return code;
  }
  WriteOutputs(args, result);
  fmt::print("wrote {} ({:.2f} s)\n", args.out, result.seconds);
  return 0;
}

CommandRunner RegisterIdentify(CLI::App& app) {
  auto args = std::make_shared<IdentifyArguments>();
  CLI::App* cmd = app.add_subcommand("identify", "Identify the plant from recorded logs");
  cmd->add_option("--model", args->model, "rig or rigid_axis")
      ->check(CLI::IsMember({"rig", "rigid_axis"}))
      ->capture_default_str();
  cmd->add_option("--log", args->logs, "Estimation log (CSV); repeat for several")->required();
  cmd->add_option("--validate", args->validate, "Held-out validation log (CSV); repeatable");
  cmd->add_option("--spec", args->spec, "Experiment spec (YAML)");
  cmd->add_option("--gear-ratio", args->gear_ratio, "Gear ratio eta (if not in logs or spec)")
      ->check(FinitePositive());
  cmd->add_option("--method", args->method, "output_error or equation_error (default: the spec's)")
      ->check(CLI::IsMember({"output_error", "equation_error"}));
  cmd->add_option("--out", args->out, "Plant file to write (YAML)")->required();
  cmd->add_option("--report", args->report, "Directory for validation traces (CSV)");
  cmd->add_option("--max-iterations", args->max_iterations,
                  "Output error: iterations per Ceres solve (spec max_iterations, default 50)")
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--segment-duration", args->segment_duration,
                  "Output error: shooting segment length, s (spec segment_duration)")
      ->check(FinitePositive());
  cmd->add_option("--cutoff-hz", args->cutoff_hz,
                  "Low-pass cut-off, Hz (spec preprocessing.cutoff_hz; default: from the data)")
      ->check(FinitePositive());
  cmd->add_option("--decimation", args->decimation,
                  "Equation error: keep one sample in N (spec preprocessing.decimation)")
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--output-error-decimation", args->output_error_decimation,
                  "Output error: RK4 step in log samples (spec output_error_decimation)")
      ->check(CLI::Range(1, 100));
  cmd->add_option("--min-fit-percent", args->min_fit_percent,
                  "Reject a plant whose free-run validation fit is below this (spec "
                  "min_fit_percent, default 50)")
      ->check(FiniteInRange(-1e9, 100.0));
  cmd->add_option("--max-residual-rms", args->max_residual_rms,
                  "Reject an output-error plant whose residual RMS in the data's noise levels "
                  "is above this (spec max_residual_rms, default 300)")
      ->check(FiniteInRange(1.0, 1e6));
  cmd->add_option("--max-samples", args->max_samples,
                  "Refuse a log with more rows than this (spec max_samples, default 200000)")
      ->check(CLI::Range(50, 1000000000));
  cmd->add_option("--starts", args->starts,
                  "Output error: fit from this many starts and widen the intervals to the "
                  "minima the data do not reject (spec starts.count, default 1)")
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--start-seed", args->start_seed,
                  "Output error: the seed of the starts' draws (spec starts.seed, default 1)")
      ->check(CLI::Range(0, 2147483647));
  cmd->add_option("--jackknife", args->jackknife_blocks,
                  "Output error: widen the intervals to the jackknife's over this many blocks "
                  "of the logs, one fit without each (spec jackknife.blocks; default off)")
      ->check(CLI::Range(2, 50));
  cmd->add_option("--threads", args->threads,
                  "Starts (and jackknife fits) fitted at once, one Ceres thread each (0: one per "
                  "core; no effect with one start and no jackknife); the plant file is the same "
                  "at any count")
      ->check(CLI::Range(0, 1024));
  return [args] { return RunIdentify(*args); };
}

const CommandRegistration kRegistration{"identify", &RegisterIdentify};

}  // namespace
}  // namespace ninatune::app
