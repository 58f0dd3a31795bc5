// Every command's related outputs are replaced together (io::AtomicFileSet): a failure at
// the last file of `export --format c-controller` or `compare` leaves every file of the
// earlier run as it was, byte for byte, with no temporary; `run` waits while another
// ninatune holds its --out (io/directory_lock.h), and a run killed in a stage leaves no later
// stage marked current. The tests run as root, so a location is
// made unwritable by putting a directory where a file should go.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "src/io/directory_lock.h"
#include "tests/app/cli_runner.h"
#include "tests/file_text.h"

namespace ninatune::testing {
namespace {

namespace fs = std::filesystem;

// Every regular file under `dir` (relative name -> contents), and the count of temporaries.
struct Tree {
  std::map<std::string, std::string> files;
  int temporaries = 0;
};

Tree ReadTree(const fs::path& dir) {
  Tree tree;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    const std::string name = fs::relative(entry.path(), dir).string();
    if (name.find(".tmp.") != std::string::npos) ++tree.temporaries;
    if (entry.is_regular_file()) tree.files[name] = ReadAll(entry.path());
  }
  return tree;
}

std::string CControllerExport(const fs::path& out, const std::string& prefix) {
  return "export --gains " + SourcePath("configs/gains/rig_tuned.yaml") +
         " --format c-controller --gear-ratio 50 --symbol-prefix " + prefix + " --out " +
         out.string();
}

// The header cannot be written (a directory took its name): the earlier source stays as it
// was (before, the new source was written and then removed again: the earlier one was lost),
// exit 2 naming the header, no temporary.
TEST(OutputSetCommitTest, ACControllerExportWhoseHeaderFailsLeavesTheEarlierSource) {
  const fs::path dir = FreshDirectory("output_set_export");
  const fs::path out = dir / "c";
  const CliResult first = RunNinatune(CControllerExport(out, "nina"));
  ASSERT_EQ(first.exit_code, 0) << first.output;
  const std::string source = ReadAll(out / "ninatune_controller.c");
  ASSERT_NE(source.find("nina_step"), std::string::npos);
  fs::remove(out / "ninatune_controller.h");
  fs::create_directories(out / "ninatune_controller.h" / "inside");

  const CliResult second = RunNinatune(CControllerExport(out, "other"));
  EXPECT_EQ(second.exit_code, 2) << second.output;
  EXPECT_NE(second.output.find((out / "ninatune_controller.h").string()), std::string::npos)
      << second.output;
  EXPECT_NE(second.output.find("the path is a directory"), std::string::npos) << second.output;
  EXPECT_EQ(ReadAll(out / "ninatune_controller.c"), source);
  EXPECT_TRUE(fs::is_directory(out / "ninatune_controller.h" / "inside"));
  EXPECT_EQ(ReadTree(out).temporaries, 0);

  // With the directory gone, the pair is replaced together.
  fs::remove_all(out / "ninatune_controller.h");
  const CliResult third = RunNinatune(CControllerExport(out, "other"));
  ASSERT_EQ(third.exit_code, 0) << third.output;
  EXPECT_NE(ReadAll(out / "ninatune_controller.c").find("other_step"), std::string::npos);
  EXPECT_NE(ReadAll(out / "ninatune_controller.h").find("other_step"), std::string::npos);
  // And nothing else is left in the directory (the lock is of the directory itself).
  std::vector<std::string> entries;
  for (const auto& entry : fs::directory_iterator(out))
    entries.push_back(entry.path().filename().string());
  std::sort(entries.begin(), entries.end());
  EXPECT_EQ(entries, (std::vector<std::string>{"ninatune_controller.c", "ninatune_controller.h"}));
  fs::remove_all(dir);
}

// A 0.2 s two-link comparison of NINA and FT-SMC, its config at `config`, with `extra` lines
// (e.g. a sweep) at its end.
void WriteCompareConfig(const fs::path& config, const std::string& extra = "") {
  std::string scenario = ReadAll(SourcePath("configs/scenarios/section6_sinusoid.yaml"));
  for (const auto& [key, value] :
       std::vector<std::pair<std::string, std::string>>{{"duration", "0.2"},
                                                        {"steady_state_start", "0.1"},
                                                        {"estimation_steady_start", "0.1"}}) {
    const std::size_t at = scenario.find(key + ":");
    scenario.replace(at, scenario.find_first_of("#\n", at) - at, key + ": " + value + " ");
  }
  const fs::path scenario_path = config.parent_path() / "short.yaml";
  std::ofstream(scenario_path) << scenario;
  std::ofstream(config) << "compare:\n  name: short\n  plant: "
                        << SourcePath("configs/plants/two_link_table1.yaml")
                        << "\n  scenario: " << scenario_path.string()
                        << "\n  integrator: {kind: rk4, rk4_step: 4.0e-6}\n  controllers:\n"
                        << "    - {name: nina, gains: "
                        << SourcePath("configs/gains/two_link_table2.yaml")
                        << "}\n    - {name: ftsmc, gains: "
                        << SourcePath("configs/gains/two_link_ftsmc.yaml") << "}\n" << extra;
}

// A file where a controller's directory goes (DIR/ftsmc) is exit 2 naming it before the
// first simulation: nothing is written, not even the first controller's directory.
TEST(OutputSetCommitTest, ACompareWithAFileAtAControllersDirectoryFailsBeforeTheWork) {
  const fs::path dir = FreshDirectory("output_set_compare_file");
  const fs::path out = dir / "out";
  WriteCompareConfig(dir / "config.yaml");
  fs::create_directories(out);
  std::ofstream(out / "ftsmc") << "not a directory";
  const CliResult result = RunNinatune("compare --no-figures --config " +
                                       (dir / "config.yaml").string() + " --out " + out.string());
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find((out / "ftsmc").string()), std::string::npos) << result.output;
  EXPECT_EQ(result.output.find("compare: nina"), std::string::npos) << "simulated first";
  EXPECT_FALSE(fs::exists(out / "nina"));
  fs::remove_all(dir);
}

// A controller name too long for the file system (300 characters: its directory cannot be
// created) is exit 2 naming the key before the first simulation, and nothing is created
// (before, the simulation ran, then creating the directory failed with exit 1 and left an
// empty --out behind).
TEST(OutputSetCommitTest, ACompareWithAControllerNameTooLongFailsBeforeTheWork) {
  const fs::path dir = FreshDirectory("output_set_compare_long_name");
  const fs::path out = dir / "out";
  WriteCompareConfig(dir / "config.yaml");
  std::string config = ReadAll(dir / "config.yaml");
  const std::string name(300, 'n');
  config.replace(config.find("name: ftsmc"), 11, "name: " + name);
  std::ofstream(dir / "config.yaml") << config;
  const CliResult result = RunNinatune("compare --no-figures --config " +
                                       (dir / "config.yaml").string() + " --out " + out.string());
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find("compare.controllers.name"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("NAME_MAX"), std::string::npos) << result.output;
  EXPECT_EQ(result.output.find("compare: nina"), std::string::npos) << "simulated first";
  EXPECT_FALSE(fs::exists(out)) << result.output;
  fs::remove_all(dir);
}

// The path limit decided by a run's longer file name: an --out 4067 bytes long leaves room for
// DIR/nina/trace.csv's temporary but not for DIR/nina/metrics.json's, which is exit 2 naming
// the key before the work (the check on trace.csv alone let it fail after the simulations,
// exit 1); 10 bytes longer, --out itself breaks the limit, and the message names --out.
TEST(OutputSetCommitTest, ARunDirectoryPathTooLongForItsLongerFileFailsBeforeTheWork) {
  const fs::path dir = FreshDirectory("output_set_compare_long_path");
  WriteCompareConfig(dir / "config.yaml");
  auto out_of_length = [&](std::size_t length) {
    std::string path = dir.string();
    while (path.size() + 201 < length) path += "/" + std::string(200, 'p');
    path += "/" + std::string(length - path.size() - 1, 'q');
    return path;
  };
  for (const auto& [length, key] : {std::pair<std::size_t, std::string>{4067, "compare.controllers.name"},
                                    std::pair<std::size_t, std::string>{4077, "--out"}}) {
    const std::string out = out_of_length(length);
    ASSERT_EQ(out.size(), length);
    const CliResult result =
        RunNinatune("compare --no-figures --config " + (dir / "config.yaml").string() + " --out " + out);
    EXPECT_EQ(result.exit_code, 2) << result.output;
    EXPECT_NE(result.output.find("'" + key + "'"), std::string::npos) << result.output;
    EXPECT_NE(result.output.find("PATH_MAX"), std::string::npos) << result.output;
    EXPECT_EQ(result.output.find("compare: nina"), std::string::npos) << "simulated first";
  }
  EXPECT_FALSE(fs::exists(dir / std::string(200, 'p')));
  fs::remove_all(dir);
}

// A sweep's run directories are checked before the work like the controllers' own: a file
// at the last value's directory of the last controller (DIR/ftsmc/stiffness_scale_1.2), a
// directory at the first value's trace.csv, two values that name one directory are each
// exit 2 naming the path (or the key) before the first simulation, and nothing is created.
TEST(OutputSetCommitTest, ASweepWhoseLaterRunDirectoryIsTakenFailsBeforeTheWork) {
  const fs::path dir = FreshDirectory("output_set_compare_sweep");
  const fs::path out = dir / "out";
  const std::string command =
      "compare --no-figures --config " + (dir / "config.yaml").string() + " --out " + out.string();
  WriteCompareConfig(dir / "config.yaml",
                     "  sweep: {parameter: stiffness_scale, values: [0.8, 1.2]}\n");
  fs::create_directories(out / "ftsmc");
  std::ofstream(out / "ftsmc" / "stiffness_scale_1.2") << "not a directory";
  const CliResult file = RunNinatune(command);
  EXPECT_EQ(file.exit_code, 2) << file.output;
  EXPECT_NE(file.output.find((out / "ftsmc" / "stiffness_scale_1.2").string()), std::string::npos)
      << file.output;
  EXPECT_EQ(file.output.find("compare: nina"), std::string::npos) << "simulated first";
  EXPECT_FALSE(fs::exists(out / "nina"));

  fs::remove_all(out);
  fs::create_directories(out / "nina" / "stiffness_scale_0.8" / "trace.csv");
  const CliResult trace = RunNinatune(command);
  EXPECT_EQ(trace.exit_code, 2) << trace.output;
  EXPECT_NE(trace.output.find((out / "nina" / "stiffness_scale_0.8" / "trace.csv").string()),
            std::string::npos)
      << trace.output;
  EXPECT_EQ(trace.output.find("compare: nina"), std::string::npos) << "simulated first";

  fs::remove_all(out);
  WriteCompareConfig(dir / "config.yaml",
                     "  sweep: {parameter: stiffness_scale, values: [1, 1.0000001]}\n");
  const CliResult same = RunNinatune(command);
  EXPECT_EQ(same.exit_code, 2) << same.output;
  EXPECT_NE(same.output.find("compare.sweep.values"), std::string::npos) << same.output;
  EXPECT_NE(same.output.find("stiffness_scale_1'"), std::string::npos) << same.output;
  EXPECT_NE(same.output.find("the values 1 and 1.0000001"), std::string::npos) << same.output;
  EXPECT_NE(same.output.find("six significant digits"), std::string::npos) << same.output;
  EXPECT_FALSE(fs::exists(out));

  WriteCompareConfig(dir / "config.yaml",
                     "  sweep: {parameter: stiffness_scale, values: [0.8, 0.8]}\n");
  const CliResult twice = RunNinatune(command);
  EXPECT_EQ(twice.exit_code, 2) << twice.output;
  EXPECT_NE(twice.output.find("the values 0.8 and 0.8"), std::string::npos) << twice.output;
  EXPECT_NE(twice.output.find("the same value twice"), std::string::npos) << twice.output;
  EXPECT_EQ(twice.output.find("six significant digits"), std::string::npos) << twice.output;
  EXPECT_FALSE(fs::exists(out));
  fs::remove_all(dir);
}

// A comparison that fails at its commit (a directory at DIR/compare.json) into a new DIR leaves
// no DIR/<controller> directory it created, only what was there before.
TEST(OutputSetCommitTest, ACompareThatFailsRemovesTheDirectoriesItCreated) {
  const fs::path dir = FreshDirectory("output_set_compare_dirs");
  const fs::path out = dir / "out";
  WriteCompareConfig(dir / "config.yaml");
  fs::create_directories(out / "compare.json" / "inside");
  const CliResult result = RunNinatune("compare --no-figures --config " +
                                       (dir / "config.yaml").string() + " --out " + out.string());
  EXPECT_EQ(result.exit_code, 2) << result.output;
  std::vector<std::string> entries;
  for (const auto& entry : fs::directory_iterator(out)) {
    entries.push_back(entry.path().filename().string());
  }
  EXPECT_EQ(entries, std::vector<std::string>{"compare.json"});
  fs::remove_all(dir);
}

// compare's last file (the manifest compare.json) cannot be written: every table, trace and
// metrics file of the earlier comparison stays as it was (before, the tables and traces were
// already replaced by the second comparison's), exit 2, no temporary.
TEST(OutputSetCommitTest, ACompareWhoseManifestFailsLeavesEveryEarlierFile) {
  const fs::path dir = FreshDirectory("output_set_compare");
  const fs::path out = dir / "out";
  WriteCompareConfig(dir / "first.yaml");
  WriteCompareConfig(dir / "second.yaml");  // the tables name their config: other bytes
  const CliResult first = RunNinatune("compare --no-figures --config " +
                                      (dir / "first.yaml").string() + " --out " + out.string());
  ASSERT_EQ(first.exit_code, 0) << first.output;
  // No hidden entry in DIR or a controller's directory (no lock file, no temporary).
  for (const auto& entry : fs::recursive_directory_iterator(out)) {
    EXPECT_NE(entry.path().filename().string().front(), '.') << entry.path();
  }
  fs::remove(out / "compare.json");
  fs::create_directories(out / "compare.json" / "inside");
  const Tree before = ReadTree(out);
  ASSERT_TRUE(before.files.count("table3.md"));
  ASSERT_TRUE(before.files.count("nina/trace.csv"));

  const CliResult second = RunNinatune("compare --no-figures --config " +
                                       (dir / "second.yaml").string() + " --out " + out.string());
  EXPECT_EQ(second.exit_code, 2) << second.output;
  EXPECT_NE(second.output.find((out / "compare.json").string()), std::string::npos)
      << second.output;
  const Tree after = ReadTree(out);
  EXPECT_EQ(after.temporaries, 0);
  ASSERT_EQ(after.files.size(), before.files.size());
  for (const auto& [name, text] : before.files) {
    EXPECT_TRUE(after.files.count(name) && after.files.at(name) == text) << name << " changed";
  }

  fs::remove_all(out / "compare.json");
  const CliResult third = RunNinatune("compare --no-figures --config " +
                                      (dir / "second.yaml").string() + " --out " + out.string());
  ASSERT_EQ(third.exit_code, 0) << third.output;
  EXPECT_NE(ReadAll(out / "table3.md").find("second.yaml"), std::string::npos);
  EXPECT_EQ(ReadAll(out / "nina" / "trace.csv"), before.files.at("nina/trace.csv"));
  fs::remove_all(dir);
}

// A pipeline file for the run tests: the quick tune problem with `max_evals` evaluations.
void WritePipeline(const fs::path& path, int max_evals,
                   const std::string& log = SourcePath("configs/examples/rig_2kg_estimation.csv")) {
  std::ofstream(path) << "pipeline:\n  identify:\n    model: rig\n    logs: [" << log
                      << "]\n  tune:\n    problem: "
                      << SourcePath("configs/pipeline/rig_tune_quick.yaml")
                      << "\n    max_evals: " << max_evals << "\n  verify: {}\n"
                      << "  export:\n    formats: [yaml]\n";
}

// While another process holds the lock of a run's --out, `run` says so and waits before its
// first stage (nothing written under DIR); a SIGTERM then ends it as before.
TEST(OutputSetCommitTest, ARunWaitsWhileAnotherNinatuneHoldsItsOutputDirectory) {
  const fs::path dir = FreshDirectory("output_set_run_lock");
  const fs::path out = dir / "out";
  fs::create_directories(out);
  WritePipeline(dir / "pipeline.yaml", 6);
  const io::DirectoryLock held(out.string(), io::LockWait::kUntilHeld);
  ASSERT_EQ(held.state(), io::DirectoryLock::State::kHeld);
  const fs::path log = dir / "run.log";
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const std::string command = std::string(NINATUNE_BINARY) + " run " +
                                (dir / "pipeline.yaml").string() + " --quiet --out " +
                                out.string() + " > " + log.string() + " 2>&1";
    ::execl("/bin/sh", "sh", "-c", ("exec " + command).c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  std::string text;
  for (int i = 0; i < 200 && text.find("waiting for another ninatune") == std::string::npos; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    text = ReadAll(log);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_NE(text.find("waiting for another ninatune writing " + out.string()), std::string::npos)
      << text;
  EXPECT_TRUE(fs::is_empty(out)) << "written while waiting (or a lock file created)";
  ASSERT_EQ(::kill(child, SIGTERM), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM) << status;
  fs::remove_all(dir);
}

// A run killed (SIGKILL) while a stage works leaves no later stage marked current against
// the earlier outputs: the stage.json of every stage after it and summary.json were removed
// before the stage began (a rerun runs them again; a reader finds no "ok" to trust). A run
// whose inputs did not change reruns nothing and leaves every file as it was.
TEST(OutputSetCommitTest, ARunKilledInAStageLeavesNoLaterStageMarkedCurrent) {
  const fs::path dir = FreshDirectory("output_set_run_killed");
  const fs::path out = dir / "out";
  const fs::path pipeline = dir / "pipeline.yaml";
  WritePipeline(pipeline, 6);
  const std::string run = "run " + pipeline.string() + " --quiet --out " + out.string();
  const CliResult first = RunNinatune(run);
  ASSERT_EQ(first.exit_code, 0) << first.output;
  const Tree before = ReadTree(out);
  const CliResult again = RunNinatune(run);
  ASSERT_EQ(again.exit_code, 0) << again.output;
  const Tree unchanged = ReadTree(out);
  ASSERT_EQ(unchanged.files.size(), before.files.size());
  for (const auto& [name, text] : before.files) {  // the summary says "skipped" now
    if (name != "summary.json") {
      EXPECT_TRUE(unchanged.files.at(name) == text) << name << " changed";
    }
  }

  WritePipeline(pipeline, 4000);  // tune's inputs changed: it runs again, for a while
  const fs::path log = dir / "run.log";
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const std::string command =
        std::string(NINATUNE_BINARY) + " " + run + " > " + log.string() + " 2>&1";
    ::execl("/bin/sh", "sh", "-c", ("exec " + command).c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  std::string text;
  for (int i = 0; i < 600 && text.find("tune: running") == std::string::npos; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    text = ReadAll(log);
  }
  ASSERT_EQ(::kill(child, SIGKILL), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_NE(text.find("tune: running"), std::string::npos) << text;
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run ended before it was killed:\n" << ReadAll(log);
  EXPECT_TRUE(fs::exists(out / "identify" / "stage.json")) << "identify was skipped, still current";
  for (const char* later : {"verify", "export", "report"}) {
    EXPECT_FALSE(fs::exists(out / later / "stage.json")) << later << " still marked current";
  }
  EXPECT_FALSE(fs::exists(out / "summary.json"));
  fs::remove_all(dir);
}

// A stage that fails after a complete run into the same DIR removes every later stage's
// directory: their stamps were removed before it started, and their old outputs (the
// exported gains among them) must not stay beside its failure.
TEST(OutputSetCommitTest, AStageThatFailsInAnEarlierRunsDirectoryLeavesNoLaterStage) {
  const fs::path dir = FreshDirectory("output_set_run_failed_later");
  const fs::path out = dir / "out";
  const fs::path log = dir / "log.csv";
  fs::copy_file(SourcePath("configs/examples/rig_2kg_estimation.csv"), log);
  WritePipeline(dir / "pipeline.yaml", 6, log.string());
  const std::string run = "run " + (dir / "pipeline.yaml").string() + " --quiet --out " + out.string();
  const CliResult first = RunNinatune(run);
  ASSERT_EQ(first.exit_code, 0) << first.output;
  ASSERT_TRUE(fs::exists(out / "export"));
  std::ofstream(log) << "time,q_load\n0,x\n";  // identify now fails at its input
  const CliResult failed = RunNinatune(run);
  EXPECT_NE(failed.exit_code, 0) << failed.output;
  EXPECT_TRUE(fs::exists(out / "identify" / "stage.json"));  // the failed stage's own record
  for (const char* later : {"tune", "verify", "export", "report"}) {
    EXPECT_FALSE(fs::exists(out / later)) << later << " left from the earlier run:\n" << failed.output;
  }
  fs::remove_all(dir);
}

// A stage that runs again with the same outputs leaves the later stages current: each is
// skipped and gets its stamp back byte for byte, so the next run skips them too.
TEST(OutputSetCommitTest, LaterStagesSkippedAfterAnEarlierOneRanAgainKeepTheirStamps) {
  const fs::path dir = FreshDirectory("output_set_run_stamp_back");
  const fs::path out = dir / "out";
  WritePipeline(dir / "pipeline.yaml", 6);
  const std::string run = "run " + (dir / "pipeline.yaml").string() + " --out " + out.string();
  const CliResult first = RunNinatune(run + " --quiet");
  ASSERT_EQ(first.exit_code, 0) << first.output;
  const Tree before = ReadTree(out);
  fs::remove(out / "identify" / "stage.json");  // identify runs again, with the same plant
  const CliResult again = RunNinatune(run);
  ASSERT_EQ(again.exit_code, 0) << again.output;
  for (const char* later : {"tune", "verify", "export"}) {
    EXPECT_NE(again.output.find(std::string(later) + ": inputs unchanged, skipped"), std::string::npos)
        << later << ":\n" << again.output;
    const std::string stamp = std::string(later) + "/stage.json";
    ASSERT_TRUE(fs::exists(out / stamp)) << stamp;
    EXPECT_TRUE(ReadTree(out).files.at(stamp) == before.files.at(stamp)) << stamp << " changed";
  }
  const CliResult third = RunNinatune(run);
  ASSERT_EQ(third.exit_code, 0) << third.output;
  for (const char* stage : {"identify", "tune", "verify", "export", "report"}) {
    EXPECT_NE(third.output.find(std::string(stage) + ": inputs unchanged, skipped"), std::string::npos)
        << stage << ":\n" << third.output;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ninatune::testing
