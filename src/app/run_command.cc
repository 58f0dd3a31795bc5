// ninatune run PIPELINE.yaml [--out DIR] [--force] [--threads N] [--quiet]
//
// The whole chain in one command: identify -> plant file -> tune -> verify ->
// export -> report, on the settings of a pipeline file (src/app/pipeline_config.h), each
// stage writing DIR/<stage>/ (src/app/pipeline_stages.h). Default DIR: runs/<pipeline stem>.
//
// Skipping: every stage leaves DIR/<stage>/stage.json with the hash of its inputs (settings
// plus the content hash of every file it reads) and of its outputs. A rerun skips a stage
// whose input hash is unchanged and whose outputs are intact; --force reruns every stage.
// Since the inputs of a stage are the contents of the files the stages before it wrote, a
// stage that reruns and writes the same bytes does not invalidate what follows.
//
// Atomic stages: a stage runs into DIR/<stage>.partial/, renamed to DIR/<stage>/ when it
// succeeds. A stage that fails stops the chain with its exit code (2 bad input, 1 failure,
// 3 a violated bound) and a message naming the stage; its partial output stays in
// DIR/<stage>/ with `"status": "failed"` in stage.json (so a rerun runs it again), and the
// outputs of every later stage are removed, so nothing downstream is older than its inputs.
//
// What is replaced together: per stage. Each stage's files (identify: the plant, its
// traces, identify.json, numerical_outcomes.json; tune: the gains, both traces, tune.json,
// numerical_outcomes.json; verify: verification.json, numerical_outcomes.json; export: every
// exported file and export.json) are committed into the work directory at once
// (io::AtomicFileSet, pipeline_stages.cc), so a stage that throws half-way leaves none of
// them; only what the stage writes while it works (tune's history.jsonl, the report's
// pages) is not in the set. The manifest of a stage is its stage.json, written last, after
// the work directory became DIR/<stage>/: a directory without one, or with `"status":
// "failed"`, is not current (a rerun runs it; a reader must not trust it), and a failed
// stage removes every later stage's directory. Before a stage works (not when it is
// skipped), the stage.json of every later stage and DIR/summary.json are removed, durably, so
// a run killed during the stage leaves nothing downstream marked current against the outputs
// it was replacing; a later stage whose inputs turn out unchanged gets its stamp back, byte for
// byte, from the copy read when the run began. DIR/summary.json is written after the last
// stage. A stage that fails by its exit code still commits the files that say why (identify
// without plant.yaml, tune's gains that do not satisfy Theorem 2, verify's failed report),
// under a stage.json that says "failed".
//
// Two runs on one DIR: `run` holds DIR's lock (io/directory_lock.h: a flock on DIR itself)
// from before the first stage until the summary is written, so a second run on the same --out
// prints "waiting for another ninatune writing DIR" and starts when the first has finished
// (then skipping every stage the first left current). The lock covers the whole run, not
// each commit, because the stages of two runs would otherwise share DIR/<stage>.partial/ while
// they work, not only when they commit. Where the lock cannot be had (a DIR of mode 0333,
// writable but not readable; a file system without flock) a warning says so and the run
// goes on without this exclusion.
//
// Output location: DIR must be a directory that can be written, and no DIR/<stage> or
// DIR/<stage>.partial may be a file; both are checked before the first stage runs (exit 2,
// nothing written), so a long run is never lost to a bad --out at the end.
//
// The run summary: the last lines printed (also after a failed stage) list the numerical
// outcomes of identify, tune and verify (pipeline_stages.h: identification faults, failed
// simulations by kind, NLopt stops, failed verification scenarios), and DIR/summary.json
// carries the same: the exit code, every stage's status (ran, skipped, failed, not_run) and
// {"numerical_outcomes": {"identify": ..., "tune": ..., "verify": ...}} copied from the
// stages' numerical_outcomes.json (which each stage.json also embeds).
#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <vector>

#include "src/app/commands.h"
#include "src/app/exit_codes.h"
#include "src/app/output_directory.h"
#include "src/app/path_collision.h"
#include "src/app/pipeline_config.h"
#include "src/app/pipeline_stages.h"
#include "src/core/check.h"
#include "src/core/hash.h"
#include "src/core/input_error.h"
#include "src/io/atomic_file.h"
#include "src/io/directory_lock.h"
#include "src/io/json_value.h"
#include "src/io/text_file.h"
#include "src/io/yaml_reader.h"
#include "tuners/tuning_history.h"
#include "tuners/tuning_problem.h"

namespace ninatune::app {
namespace {

namespace fs = std::filesystem;
using io::JsonString;

constexpr const char* kStamp = "stage.json";

struct RunArguments {
  std::string pipeline, out;
  bool force = false;
  bool quiet = false;
  int threads = 0;
};

// What to do after stage `stage` failed with `code` (printed after the failure line). A
// rerun skips the stages that finished, so every advice ends in rerunning the pipeline.
std::string NextStep(const std::string& stage, int code, const std::string& pipeline) {
  const std::string rerun =
      fmt::format("then rerun `ninatune run {}` (finished stages are skipped)", pipeline);
  if (code == kExitInterrupted)
    return "rerun `ninatune run " + pipeline + "`: the tune stage resumes from its checkpoint";
  if (code == kExitBadInput) return "correct the input named above, " + rerun;
  if (stage == "identify") {
    return "see identify/numerical_outcomes.json for the fault; record a log with more excitation "
           "or "
           "set identify.method, " +
           rerun;
  }
  if (stage == "tune") {
    return "no gains satisfy Theorem 2: widen the free gains' bounds, raise tune.max_evals or "
           "lower the "
           "problem's theorem2.margin, " +
           rerun;
  }
  if (stage == "verify" && code == kExitVerificationFailed) {
    return "do not deploy these gains: a Theorem-2 bound is violated on the identified plant (the "
           "reasons "
           "above, verify/verification.json); retune with a larger theorem2.margin or budget, " +
           rerun;
  }
  return "see the message above, " + rerun;
}

// DIR/<stage>/stage.json's text, "" when there is none.
std::string ReadStamp(const fs::path& stage_dir) {
  std::error_code ec;
  if (!fs::is_regular_file(stage_dir / kStamp, ec)) return "";
  try {
    return io::ReadTextFile((stage_dir / kStamp).string());
  } catch (const std::exception&) {
    return "";
  }
}

// The inputs_hash of `stamp` (DIR/<stage>/stage.json's text, read before the run began) when
// it records a successful run and DIR/<stage> is intact; "" otherwise.
std::string RecordedInputsHash(const fs::path& stage_dir, const std::string& stamp) {
  if (stamp.empty()) return "";
  try {
    // The stamp is JSON, which the YAML reader reads as flow-style YAML.
    const io::YamlNode root = io::YamlNode::Parse(stamp, (stage_dir / kStamp).string());
    if (root.GetString("status") != "ok") return "";
    if (root.GetString("outputs_hash") != core::HashText(DirectoryDigest(stage_dir.string()))) {
      return "";
    }
    return root.GetString("inputs_hash");
  } catch (const core::InputError&) {
    return "";  // a damaged stamp: run the stage again
  }
}

// Every stage's stage.json as found when the run begins (see InvalidateLaterStages).
std::vector<std::string> ReadStamps(const fs::path& out, const std::vector<PipelineStage>& stages) {
  std::vector<std::string> stamps;
  for (const PipelineStage& stage : stages) stamps.push_back(ReadStamp(out / stage.name));
  return stamps;
}

// True when DIR/<stage> is current for `inputs_hash` by `stamp`, its stage.json as read when
// the run began; puts that stamp back, byte for byte, where InvalidateLaterStages removed it.
bool StageIsCurrent(const fs::path& stage_dir, const std::string& stamp,
                    const std::string& inputs_hash) {
  if (RecordedInputsHash(stage_dir, stamp) != inputs_hash) return false;
  // The stamp put back has the same bytes and a new mtime. Nothing reads the mtime: the skip
  // decision is the stamp's inputs_hash against the content hashes of the inputs, and its
  // outputs_hash against DirectoryDigest (content hashes; stage.json itself is left out of
  // the digest, so a later stage's inputs do not change either); the report prints the
  // stamp's "seconds", not a file time. So it is not preserved (utimensat).
  if (ReadStamp(stage_dir) != stamp) io::WriteFileAtomically((stage_dir / kStamp).string(), stamp);
  return true;
}

// Makes the directory entries removed in `dir` durable; best effort (a directory that cannot
// be opened is left to the file system's own write-back).
void SyncDirectory(const fs::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

// Before stage `running` works: removes the stage.json of every later stage and
// DIR/summary.json, durably, so that a run killed during the stage leaves no later stage
// marked "ok" against the outputs this stage is about to replace. The later stages' stamps
// were read before the run began: a later stage whose inputs turn out unchanged gets its
// stamp back, byte for byte, and is skipped.
void InvalidateLaterStages(const fs::path& out, const std::vector<PipelineStage>& stages,
                           std::size_t running) {
  for (std::size_t k = running + 1; k < stages.size(); ++k) {
    const fs::path dir = out / stages[k].name;
    if (::unlink((dir / kStamp).c_str()) == 0) SyncDirectory(dir);
  }
  ::unlink((out / "summary.json").c_str());
  SyncDirectory(out);
}

void WriteStamp(const fs::path& stage_dir, const std::string& stage, const std::string& status,
                const std::string& inputs, const std::string& inputs_hash, double seconds,
                const std::string& message) {
  const std::string outputs = DirectoryDigest(stage_dir.string());
  std::string outcomes;
  std::error_code ec;
  if (fs::is_regular_file(stage_dir / kNumericalOutcomesFile, ec)) {
    outcomes = io::ReadTextFile((stage_dir / kNumericalOutcomesFile).string());
    while (!outcomes.empty() && outcomes.back() == '\n') outcomes.pop_back();
    outcomes = ",\n \"numerical_outcomes\": " + outcomes;
  }
  io::WriteFileAtomically(
      (stage_dir / kStamp).string(),
      fmt::format("{{\"stage\": {}, \"status\": {}, \"toolkit_version\": {}, \"seconds\": {}, "
                  "\"inputs_hash\": {}, \"outputs_hash\": {}, \"message\": {},\n"
                  " \"inputs\": {},\n \"outputs\": {}{}}}\n",
                  JsonString(stage), JsonString(status), JsonString(NINATUNE_VERSION),
                  io::JsonNumber(seconds), JsonString(inputs_hash),
                  JsonString(core::HashText(outputs)), JsonString(message), JsonString(inputs),
                  JsonString(outputs), outcomes));
}

// Exit 2 before any work when a stage directory of DIR is taken by a file.
void CheckStageDirectories(const fs::path& out, const std::vector<PipelineStage>& stages) {
  for (const PipelineStage& stage : stages) {
    for (const fs::path& dir : {out / stage.name, out / (stage.name + ".partial")}) {
      std::error_code ec;
      if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) {
        throw core::InputError(dir.string(), 0, "--out",
                               fmt::format("expected the '{}' stage directory, found a file; move "
                                           "it away or choose another --out",
                                           stage.name));
      }
    }
  }
}

// DIR/summary.json and the printed numerical outcomes (see the file comment).
void WriteSummary(const fs::path& out, const std::string& pipeline,
                  const std::vector<PipelineStage>& stages,
                  const std::vector<std::string>& stage_status, int exit_code) {
  std::string list;
  for (std::size_t k = 0; k < stages.size(); ++k) {
    list += fmt::format("{}{{\"name\": {}, \"status\": {}}}", k ? ", " : "",
                        JsonString(stages[k].name), JsonString(stage_status[k]));
  }
  io::WriteFileAtomically(
      (out / "summary.json").string(),
      fmt::format("{{\"pipeline\": {}, \"toolkit_version\": {}, \"exit_code\": {}, "
                  "\"stages\": [{}],\n \"numerical_outcomes\": {}}}\n",
                  JsonString(pipeline), JsonString(NINATUNE_VERSION), exit_code, list,
                  NumericalOutcomesJson(out.string())));
  fmt::print("numerical outcomes (also in {}):\n{}", (out / "summary.json").string(),
             NumericalOutcomesSummary(out.string()));
}

// Removes DIR/<stage> for the stages after `failed`, when they are ninatune's: stamped now,
// or stamped when the run began (`stamps`; InvalidateLaterStages has removed the stamps of
// the stages after one that started, and their old outputs must not outlive its failure).
void RemoveDownstream(const fs::path& out, const std::vector<PipelineStage>& stages,
                      const std::vector<std::string>& stamps, std::size_t failed) {
  for (std::size_t k = failed + 1; k < stages.size(); ++k) {
    const fs::path dir = out / stages[k].name;
    std::error_code ec;
    if (!stamps[k].empty() || fs::is_regular_file(dir / kStamp, ec)) fs::remove_all(dir, ec);
    fs::remove_all(out / (stages[k].name + ".partial"), ec);
  }
}

double Since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Before any work: no input of the pipeline under DIR, no validation log among the logs.
void CheckPipelinePaths(const PipelineConfig& config, const std::string& pipeline,
                        const std::string& out_dir) {
  std::vector<NamedPath> inputs = {{"pipeline", pipeline}, {"pipeline.identify.spec", config.spec},
                                   {"pipeline.tune.problem", config.tune_problem},
                                   {"pipeline.verify.problem", config.verify_problem}};
  for (const std::string& log : config.logs) inputs.push_back({"pipeline.identify.logs", log});
  for (const std::string& log : config.validation_logs) {
    inputs.push_back({"pipeline.identify.validate", log});
  }
  CheckNoPathCollisions(inputs, {}, {{"--out", out_dir}});
  std::vector<NamedPath> estimation, validation;
  for (const std::string& log : config.logs) estimation.push_back({"pipeline.identify.logs", log});
  for (const std::string& log : config.validation_logs) {
    validation.push_back({"pipeline.identify.validate", log});
  }
  CheckIdentificationLogs(validation, estimation);
}

int RunPipeline(const RunArguments& args) {
  const auto wall_start = std::chrono::steady_clock::now();
  const PipelineConfig config = LoadPipelineConfig(args.pipeline);
  const std::string out_dir =
      args.out.empty() ? (fs::path("runs") / fs::path(args.pipeline).stem()).string() : args.out;
  CheckPipelinePaths(config, args.pipeline, out_dir);
  PrepareOutputDirectory(out_dir, "--out");
  // See the file comment. On a --out its user may write but not read (mode 0333) the lock
  // cannot be taken (the directory cannot be opened): DirectoryLock warns and the run goes
  // on unlocked, so two runs on such a DIR are not kept apart: they can share and remove
  // each other's DIR/<stage>.partial/ and interleave their stages' files.
  const io::DirectoryLock lock(out_dir, io::LockWait::kUntilHeld);
  const fs::path out(out_dir);
  PipelineSettings settings;
  settings.out_dir = out_dir;
  settings.threads = args.threads;
  settings.quiet = args.quiet;
  const std::vector<PipelineStage> stages = PipelineStages(config, settings);
  CheckStageDirectories(out, stages);
  std::vector<std::string> stage_status(stages.size(), "not_run");
  const std::vector<std::string> stamps = ReadStamps(out, stages);  // before any stage ran

  fmt::print("ninatune run {} -> {}{}\n", args.pipeline, out_dir, args.force ? " (--force)" : "");
  int ran = 0;
  for (std::size_t k = 0; k < stages.size(); ++k) {
    const PipelineStage& stage = stages[k];
    const fs::path stage_dir = out / stage.name;
    const fs::path work = out / (stage.name + ".partial");
    const auto start = std::chrono::steady_clock::now();
    fmt::print("[{}/{}] {}: ", k + 1, stages.size(), stage.name);
    std::fflush(stdout);

    int code = 0;
    std::string why, inputs, inputs_hash;
    bool started = false;
    try {
      inputs = stage.inputs();
      inputs_hash = core::HashText(inputs + "toolkit " + NINATUNE_VERSION);
      if (!args.force && StageIsCurrent(stage_dir, stamps[k], inputs_hash)) {
        fmt::print("inputs unchanged, skipped ({})\n", stage_dir.string());
        stage_status[k] = "skipped";
        continue;
      }
      InvalidateLaterStages(out, stages, k);  // before "running": a reader may rely on it
      fmt::print("running\n");
      std::fflush(stdout);
      std::error_code ec;
      fs::remove_all(work, ec);
      fs::create_directories(work);
      started = true;
      code = stage.run(work.string());
      if (code != 0) why = "see the messages above";
    } catch (const core::InputError& e) {
      code = kExitBadInput;
      why = e.what();
    } catch (const std::exception& e) {
      code = kExitFailure;
      why = e.what();
    }
    std::fflush(stdout);
    if (!started) fmt::print("\n");
    std::fflush(stdout);

    std::error_code ec;
    fs::remove_all(stage_dir, ec);
    if (started) {
      fs::rename(work, stage_dir, ec);
      if (ec) {
        code = kExitFailure;
        why = "cannot rename " + work.string() + " to " + stage_dir.string() + ": " + ec.message();
      }
    }
    if (code != 0) {
      fs::create_directories(stage_dir, ec);
      if (!ec) WriteStamp(stage_dir, stage.name, "failed", inputs, inputs_hash, Since(start), why);
      RemoveDownstream(out, stages, stamps, k);
      fmt::print(stderr, "ninatune run: stage '{}' failed (exit {}): {}\n", stage.name, code, why);
      fmt::print(stderr, "ninatune run: next: {}\n", NextStep(stage.name, code, args.pipeline));
      fmt::print(stderr,
                 "ninatune run: stopped after {} of {} stages; nothing downstream of "
                 "'{}' was written\n",
                 k, stages.size(), stage.name);
      stage_status[k] = "failed";
      std::fflush(stderr);
      WriteSummary(out, args.pipeline, stages, stage_status, code);
      return code;
    }
    WriteStamp(stage_dir, stage.name, "ok", inputs, inputs_hash, Since(start), "");
    stage_status[k] = "ran";
    ++ran;
    fmt::print("[{}/{}] {}: done in {:.1f} s -> {}\n", k + 1, stages.size(), stage.name,
               Since(start), stage_dir.string());
  }

  fmt::print("\npipeline done in {:.1f} s ({} stage(s) ran, {} skipped)\n", Since(wall_start), ran,
             stages.size() - ran);
  fmt::print("exported gains: {}\n", (out / "export").string());
  std::vector<std::string> exported;
  for (const auto& e : fs::directory_iterator(out / "export")) {
    if (e.path().filename() != kStamp && e.path().filename() != "export.json") {
      exported.push_back(e.path().string());
    }
  }
  std::sort(exported.begin(), exported.end());
  for (const std::string& path : exported) fmt::print("  {}\n", path);
  fmt::print("report: {}\n", (out / "report" / "index.html").string());
  WriteSummary(out, args.pipeline, stages, stage_status, 0);
  return 0;
}

CommandRunner RegisterRun(CLI::App& app) {
  auto args = std::make_shared<RunArguments>();
  CLI::App* cmd =
      app.add_subcommand("run", "Run the whole chain: identify, tune, verify, export, report");
  cmd->add_option("pipeline", args->pipeline,
                  "Pipeline file (YAML), e.g. configs/pipeline/rig.yaml")
      ->required();
  cmd->add_option("--out", args->out, "Output directory (default: runs/<pipeline name>)");
  cmd->add_flag("--force", args->force, "Rerun every stage, even when its inputs are unchanged");
  cmd->add_option("--threads", args->threads, "OpenMP threads (default: all)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--quiet", args->quiet, "No tuner progress lines");
  return [args] { return RunPipeline(*args); };
}

const CommandRegistration kRegistration{"run", &RegisterRun};

}  // namespace
}  // namespace ninatune::app
