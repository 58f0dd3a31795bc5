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

#include "identification/identification_record.h"
#include "identification/identify.h"
#include "identification/validation.h"
#include "src/app/evaluator.h"
#include "src/app/exit_codes.h"
#include "src/app/identify_outcome.h"
#include "src/app/interrupt.h"
#include "src/core/hash.h"
#include "src/core/input_error.h"
#include "src/io/atomic_file.h"
#include "src/io/gains_file.h"
#include "src/io/json_value.h"
#include "src/io/plant_file.h"
#include "src/io/text_file.h"
#include "src/io/trace_csv.h"
#include "src/io/yaml_reader.h"
#include "src/simulation/simulator.h"
#include "tuners/batch_evaluator.h"
#include "tuners/c_controller_export.h"
#include "tuners/export_formats.h"
#include "tuners/result_json.h"
#include "tuners/tuner.h"
#include "tuners/tuning_problem.h"
#include "tuners/verification.h"

namespace ninatune::app {
namespace {

namespace fs = std::filesystem;
// The saved history of an interrupted tune stage, in the run's directory.
constexpr const char* kTuneCheckpoint = "tune.checkpoint.jsonl";

constexpr const char* kPython = "/usr/bin/python3";  // Debian's, with matplotlib

std::string Path(const std::string& dir, const std::string& name) {
  return (fs::path(dir) / name).string();
}

// One JSON file of a stage: the value on one line, then a newline.
std::string JsonText(const io::JsonValue& value) { return io::FormatJson(value) + "\n"; }

// A stage's files, as (name in the work directory, contents), in the order committed.
using StageFiles = std::vector<std::pair<std::string, std::string>>;

// An empty StageFiles with room for a stage's files. The reserve also keeps GCC 12 from a
// false -Warray-bounds on the first emplace_back.
StageFiles NewStageFiles() {
  StageFiles files;
  files.reserve(8);
  return files;
}

// Replaces a stage's files in its work directory together (pipeline_stages.h): fsynced
// temporaries first, renamed when all were written. No lock of the work directory is taken:
// `run` holds the lock of DIR itself for the whole pipeline (run_command.cc), and since every
// `run` takes DIR's lock before it writes the stage directories inside it, no other run writes
// this one meanwhile (a flock is of one directory, not of those inside it, so this relies on
// no other command writing DIR/<stage>.partial). Where DIR's lock could not be taken (DIR
// of mode 0333, or no flock: `run` warned) there is no such exclusion, here either. SIGINT,
// SIGTERM and SIGHUP wait until the files are committed or discarded.
void CommitStageFiles(const std::string& work, const StageFiles& files) {
  const io::DeferredTerminationSignals deferred;
  io::AtomicFileSet set(io::CommitLock::kNone);
  for (const auto& [name, text] : files) set.Stage(Path(work, name), text);
  set.Commit();
}

// ---------------------------------------------------------------------------------------
// identify

int RunIdentifyStage(const PipelineConfig& c, const std::string& work) {
  identification::IdentifyOptions options;
  options.model = ModelKindFromName(c.model);
  options.logs = c.logs;
  options.validation_logs = c.validation_logs;
  if (!c.spec.empty()) options.spec_path = c.spec;
  options.gear_ratio = c.gear_ratio;
  if (!c.method.empty()) options.output_error = c.method == "output_error";

  const identification::IdentifyResult r = identification::Identify(options);
  for (const std::string& w : r.warnings) fmt::print(stderr, "  warning: {}\n", w);
  StageFiles files = NewStageFiles();
  files.emplace_back(kNumericalOutcomesFile, JsonText(identification::IdentifyOutcomesJson(r)));
  const int code = IdentifyExitCode(r);
  if (code == 0) files.emplace_back("plant.yaml", io::FormatPlantFile(r.plant));
  if (r.rejected_plant) {  // for inspection only; tune reads plant.yaml, which is absent
    files.emplace_back("plant.rejected.yaml", io::FormatPlantFile(*r.rejected_plant));
  }

  std::vector<std::string> csvs;
  const auto& shown = r.validation.empty() ? r.estimation_fit : r.validation;
  for (const auto& v : shown) {
    const std::string name = fs::path(v.source).stem().string() + "_validation.csv";
    files.emplace_back(name, identification::ValidationCsv(v));
    csvs.push_back(name);
  }
  io::JsonValue logs = io::JsonValue::EmptyArray();
  for (const std::string& l : c.logs)
    logs.Append(identification::IdentifyLogJson("estimation", l, options.model, r.spec));
  for (const std::string& l : c.validation_logs) {
    logs.Append(identification::IdentifyLogJson("validation", l, options.model, r.spec));
  }
  files.emplace_back("identify.json", JsonText(identification::IdentifyRecordJson(
                                          c.model, r, std::move(logs), csvs)));
  CommitStageFiles(work, files);

  if (!r.parameters.empty()) fmt::print("{}", identification::FormatParameterTable(r.parameters));
  for (const auto& v : r.validation) {
    fmt::print("  validation {}:", fs::path(v.source).filename().string());
    for (const auto& ch : v.channels) {
      fmt::print(" {} fit {} %", ch.name, identification::FitPercentText(ch.fit_percent));
    }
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

std::string TraceText(const tuners::TuningProblem& problem,
                      const controllers::ControllerConfig& gains) {
  const tuners::TuningScenario& s = problem.set.scenarios.front();
  const simulation::SimulationResult r =
      simulation::Simulate(s.plant, gains, s.scenario, tuners::SimulationOptionsOf(problem.runs));
  return io::FormatTraceCsv(r.trace);
}

std::string TunePlant(const PipelineSettings& s) {
  return Path(Path(s.out_dir, "identify"), "plant.yaml");
}

// The problem on the identified plant. Its start gains take the plant's k_s, k_d into the
// inverse map of Eq. (51) when the problem says so (tuners/tuning_problem.h,
// start_inverse_map: plant, the default), as `ninatune tune --plant` does with the same file.
tuners::TuningProblem PipelineTuningProblem(const PipelineConfig& c, const PipelineSettings& s) {
  return tuners::LoadTuningProblem(c.tune_problem, TunePlant(s));
}

std::string TuneInputs(const PipelineConfig& c, const PipelineSettings& s) {
  const tuners::TuningProblem problem = PipelineTuningProblem(c, s);
  const auto& map = problem.decision.start_gains.controller.inverse_map;
  return fmt::format("inverse_map {} {}\nproblem {}\nproblem_hash {}\nmax_evals {}\nseed {}\n",
                     map.empty() ? "-" : io::FormatDouble(map[0].k_s),
                     map.empty() ? "-" : io::FormatDouble(map[0].k_d), c.tune_problem,
                     tuners::ProblemHash(problem), c.max_evals ? *c.max_evals : -1,
                     c.seed ? std::to_string(*c.seed) : std::string("-"));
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
             tuners::Dimension(problem.decision), problem.set.scenarios.size(),
             c.max_evals ? *c.max_evals : problem.search.max_evals, evaluator->threads());
  std::fflush(stdout);
  const tuners::TuneResult r = TuneWithCheckpoint(problem, Path(s.out_dir, kTuneCheckpoint),
                                                  &options, *evaluator);
  if (r.status == tuners::TuneStatus::kInterrupted) return kExitInterrupted;

  StageFiles files = NewStageFiles();
  files.emplace_back(
      "gains.yaml",
      io::FormatGainsFile(tuners::TunedGainsFile(
          problem, r, tuners::TunedSampleRateYaml(problem, r, *evaluator), NINATUNE_VERSION)));
  files.emplace_back("trace_start.csv", TraceText(problem, r.start_controller));
  files.emplace_back("trace_tuned.csv", TraceText(problem, r.best_controller));
  files.emplace_back("tune.json",
                     JsonText(tuners::TuneRecordJson(
                         problem, r, c.max_evals ? *c.max_evals : problem.search.max_evals,
                         evaluator->threads())));
  files.emplace_back(kNumericalOutcomesFile, JsonText(tuners::TuneOutcomesJson(r)));
  CommitStageFiles(work, files);

  fmt::print("  {} evaluations, {} simulations in {:.1f} s, stop: {}; cost {:.6g} -> {:.6g}\n",
             r.evaluations, r.simulations, r.wall_seconds, tuners::StopReasonName(r.stop_reason),
             r.start_evaluation.cost, r.best_evaluation.cost);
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

tuners::VerificationSet VerifySet(const PipelineConfig& c, const PipelineSettings& s) {
  return c.verify_problem.empty()
             ? tuners::DefaultVerificationSet(TunePlant(s))
             : tuners::VerificationSetOf(tuners::LoadTuningProblem(c.verify_problem, TunePlant(s)));
}

std::string VerifyInputs(const PipelineConfig& c, const PipelineSettings& s) {
  const tuners::VerificationSet set = VerifySet(c, s);
  return fmt::format("{}\n{}\nproblem {} {}\nsample_time {}\n", FileDigest(GainsPath(s)),
                     FileDigest(TunePlant(s)), set.source, core::HashText(set.source_text),
                     c.sample_time ? io::FormatDouble(*c.sample_time) : std::string("-"));
}

int RunVerifyStage(const PipelineConfig& c, const PipelineSettings& s, const std::string& work) {
  const io::GainsFile gains = io::LoadGainsFile(GainsPath(s));
  const tuners::VerificationSet set = VerifySet(c, s);
  const auto evaluator = MakeEvaluator(s.threads);
  tuners::VerificationReport r =
      tuners::VerifyGains(set, gains.controller, c.sample_time, *evaluator);
  // As `verify` does by default: searched when a deployment T_c is known.
  r.sample_rate = tuners::SearchSampleRate(set, gains.controller, c.sample_time, r,
                                           tuners::SampleRateSearch::kAuto, *evaluator);
  StageFiles files = NewStageFiles();
  files.emplace_back("verification.json", tuners::VerificationJson(r));
  files.emplace_back(kNumericalOutcomesFile, JsonText(tuners::VerifyOutcomesJson(r)));
  CommitStageFiles(work, files);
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
    return kExitVerificationFailed;
  }
  return 0;
}

// ---------------------------------------------------------------------------------------
// export

std::string ExportFileName(tuners::ExportFormat format) {
  switch (format) {
    case tuners::ExportFormat::kYaml:
      break;
    case tuners::ExportFormat::kJson:
      return "gains.json";
    case tuners::ExportFormat::kCHeader:
      return "ninatune_gains.h";
    case tuners::ExportFormat::kRos2:
      return "gains_ros2.yaml";
  }
  return "gains.yaml";
}

std::vector<std::string_view> ExportFormatNames(const PipelineConfig& c) {
  std::vector<std::string_view> names;
  for (const tuners::ExportFormat format : c.export_formats) {
    names.push_back(tuners::ExportFormatName(format));
  }
  return names;
}

// The plant enters through its gear ratios (the c-controller export).
std::string ExportInputs(const PipelineConfig& c, const PipelineSettings& s) {
  return fmt::format("{}\n{}\n{}\nformats {}\nversion {}\n", FileDigest(GainsPath(s)),
                     FileDigest(Path(Path(s.out_dir, "verify"), "verification.json")),
                     FileDigest(TunePlant(s)), fmt::join(ExportFormatNames(c), ","),
                     NINATUNE_VERSION);
}

// export.json's record of one written file: {"format", "file", "hash", "bytes"}.
io::JsonValue ExportedFileJson(std::string_view format, const std::string& name,
                               const std::string& text) {
  return io::JsonValue::Object{
      {"format", format}, {"file", name}, {"hash", core::HashText(text)}, {"bytes", text.size()}};
}

// Gains with a deployment period are also exported as the controller itself (C99 step
// function, tuners/c_controller_export.h), with the identified plant's gear ratios.
void ExportCController(const io::GainsFile& gains, const tuners::ExportInfo& info,
                       const PipelineSettings& s, StageFiles* written, io::JsonValue* files) {
  if (!gains.controller.sample_time || gains.controller.type != controllers::ControllerType::kNina) return;
  tuners::CControllerOptions options;
  options.gear_ratio = models::GearRatiosOf(
      io::FlexiblePlantOrThrow(io::LoadPlantFile(TunePlant(s)), TunePlant(s)));
  const tuners::CControllerFiles c = tuners::FormatCController(gains, options, info);
  for (const auto& [name, text] : {std::pair{tuners::kCControllerHeaderName, &c.header},
                                   std::pair{tuners::kCControllerSourceName, &c.source}}) {
    written->emplace_back(name, *text);
    files->Append(ExportedFileJson(tuners::kCControllerFormatName, name, *text));
  }
}

int RunExportStage(const PipelineConfig& c, const PipelineSettings& s, const std::string& work) {
  const std::string gains_path = GainsPath(s);
  const io::GainsFile gains = io::LoadGainsFile(gains_path);
  tuners::ExportInfo info;
  info.source_path = gains_path;
  info.source_hash = core::HashText(io::ReadTextFile(gains_path));
  info.toolkit_version = NINATUNE_VERSION;
  info.verification = "verified by `ninatune run` against " + TunePlant(s) + ": holds";
  io::JsonValue files = io::JsonValue::EmptyArray();
  StageFiles written = NewStageFiles();
  std::vector<std::string_view> formats;  // of `written`, for the lines printed
  for (const tuners::ExportFormat format : c.export_formats) {
    const std::string name = ExportFileName(format);
    const std::string text = tuners::FormatExport(gains, format, info);
    files.Append(ExportedFileJson(tuners::ExportFormatName(format), name, text));
    written.emplace_back(name, text);
    formats.push_back(tuners::ExportFormatName(format));
  }
  ExportCController(gains, info, s, &written, &files);
  formats.resize(written.size(), tuners::kCControllerFormatName);
  StageFiles committed = written;
  committed.emplace_back("export.json",
                         JsonText(io::JsonValue::Object{{"source", info.source_path},
                                                        {"source_hash", info.source_hash},
                                                        {"verification", info.verification},
                                                        {"toolkit_version", info.toolkit_version},
                                                        {"files", std::move(files)}}));
  CommitStageFiles(work, committed);
  for (std::size_t i = 0; i < written.size(); ++i) {
    fmt::print("  {} -> {}\n", formats[i], Path(Path(s.out_dir, "export"), written[i].first));
  }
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
  return fs::path(path).filename().string() + " " + core::HashText(io::ReadTextFile(path));
}

std::string DirectoryDigest(const std::string& dir) {
  std::vector<std::string> lines;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return "";
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file() || e.path().filename() == "stage.json") continue;
    lines.push_back(fs::relative(e.path(), dir).string() + " " +
                    core::HashText(io::ReadTextFile(e.path().string())));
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
    s += fmt::format("{}{}:{}", s.size() > 1 ? "," : "", io::JsonString(stage), text);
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
