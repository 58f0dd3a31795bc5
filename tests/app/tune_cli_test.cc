// `ninatune tune` as a process: killed with SIGKILL at any point (inside the LHS batch, inside
// NLopt's stages, during the final re-check) it resumes from its checkpoint to the same gains
// file, byte for byte; SIGINT stops it cleanly (exit 130, no gains file, the checkpoint kept)
// and it prints the command that resumes. Also: an unusable --out fails before any work.
#include <gtest/gtest.h>
#include <signal.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "tests/app/cli_runner.h"
#include "tests/tuners/tuner_test_util.h"
#include "tests/file_text.h"

extern char** environ;

namespace ninatune::testing {
namespace {

namespace fs = std::filesystem;

using ninatune::testing::ReadAll;

using ninatune::testing::CompleteLines;

// The tiny two-link problem of the tuner tests on 4 s scenarios, so that one evaluation takes
// long enough (tens of milliseconds) for a kill to land between two history lines.
std::string WriteProblem(const fs::path& dir) {
  std::string text = tuners::testing::TinyProblemText(
      tuners::testing::Source("configs/gains/two_link_table2.yaml"), 14);
  for (std::size_t at = text.find("duration: 1.0"); at != std::string::npos;
       at = text.find("duration: 1.0", at + 1)) {
    text.replace(at, 13, "duration: 4.0");
  }
  return tuners::testing::WriteText(dir / "problem.yaml", text);
}

class TuneProcess {
 public:
  explicit TuneProcess(const std::vector<std::string>& args, const fs::path& log) {
    std::vector<std::string> all = {NINATUNE_BINARY, "tune"};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
    EXPECT_EQ(posix_spawn(&pid_, argv[0], &actions, nullptr, argv.data(), environ), 0);
    posix_spawn_file_actions_destroy(&actions);
  }

  // Waits until `path` has at least `lines` complete lines; false if the process ended first.
  bool WaitForLines(const fs::path& path, long lines) {
    while (CompleteLines(path) < lines) {
      int status = 0;
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        status_ = status;
        done_ = true;
        return false;
      }
      std::this_thread::sleep_for(std::chrono::microseconds(500));
    }
    return true;
  }

  int Wait() {
    if (!done_) waitpid(pid_, &status_, 0);
    done_ = true;
    return status_;
  }

  void Signal(int sig) { kill(pid_, sig); }

 private:
  pid_t pid_ = -1;
  int status_ = 0;
  bool done_ = false;
};

class TuneProcessTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = FreshDirectory("tune_cli");
    problem_ = WriteProblem(dir_);
    const CliResult ref = RunNinatune("tune --problem " + problem_ + " --out " +
                                      (dir_ / "ref.yaml").string() + " --threads 1 --quiet");
    ASSERT_EQ(ref.exit_code, 0) << ref.output;
    reference_ = ReadAll(dir_ / "ref.yaml");
    reference_lines_ = CompleteLines(dir_ / "ref.yaml.history.jsonl");
  }

  std::vector<std::string> Args(const std::string& name) const {
    return {"--problem", problem_, "--out", (dir_ / (name + ".yaml")).string(), "--threads", "1",
            "--quiet"};
  }

  fs::path dir_;
  std::string problem_;
  std::string reference_;
  long reference_lines_ = 0;
};

TEST_F(TuneProcessTest, KilledAtAnyPointResumesToTheSameGains) {
  ASSERT_GT(reference_lines_, 10);
  // Header written (inside the start / LHS batch), inside ISRES, inside COBYLA, and with every
  // evaluation written (the final re-check, before the gains file exists).
  for (const long at : {1L, 6L, reference_lines_ - 2, reference_lines_}) {
    SCOPED_TRACE("killed once the history had " + std::to_string(at) + " lines");
    const std::string name = "kill" + std::to_string(at);
    const fs::path out = dir_ / (name + ".yaml");
    const fs::path history = dir_ / (name + ".yaml.history.jsonl");
    TuneProcess run(Args(name), dir_ / (name + ".log"));
    ASSERT_TRUE(run.WaitForLines(history, at)) << "the run ended before the kill";
    run.Signal(SIGKILL);
    const int status = run.Wait();
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
    EXPECT_FALSE(fs::exists(out)) << "a killed run left a gains file";
    const CliResult resumed = RunNinatune("tune --problem " + problem_ + " --out " +
                                          out.string() + " --threads 1 --quiet --resume");
    ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
    EXPECT_EQ(ReadAll(out), reference_);
    EXPECT_EQ(CompleteLines(history), reference_lines_);
  }
}

TEST_F(TuneProcessTest, SigintStopsCleanlyKeepsTheCheckpointAndSaysHowToResume) {
  const fs::path out = dir_ / "int.yaml";
  const fs::path history = dir_ / "int.yaml.history.jsonl";
  TuneProcess run(Args("int"), dir_ / "int.log");
  ASSERT_TRUE(run.WaitForLines(history, 6)) << "the run ended before the signal";
  run.Signal(SIGINT);
  const int status = run.Wait();
  ASSERT_TRUE(WIFEXITED(status)) << "SIGINT must end the run through its own exit path";
  EXPECT_EQ(WEXITSTATUS(status), 130);
  EXPECT_FALSE(fs::exists(out));
  const std::string log = ReadAll(dir_ / "int.log");
  EXPECT_NE(log.find("stopped by signal 2"), std::string::npos) << log;
  EXPECT_NE(log.find("no gains file written"), std::string::npos) << log;
  // The printed resume command line, run as printed, finishes the same search.
  const std::string marker = "continue with:\n  ninatune tune ";
  const std::size_t at = log.find(marker);
  ASSERT_NE(at, std::string::npos) << log;
  const std::string resume_args =
      log.substr(at + marker.size(), log.find('\n', at + marker.size()) - at - marker.size());
  EXPECT_NE(resume_args.find("--resume"), std::string::npos);
  EXPECT_NE(resume_args.find("--history " + history.string()), std::string::npos);
  const std::string text = ReadAll(history);
  EXPECT_EQ(text.back(), '\n') << "the checkpoint ends inside a line";
  const CliResult resumed = RunNinatune("tune " + resume_args + " --quiet");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_EQ(ReadAll(out), reference_);
}

TEST(TuneOutputTest, UnusableOutputFailsBeforeAnyWork) {
  const fs::path dir = FreshDirectory("tune_out");
  const std::string problem = WriteProblem(dir);
  // A directory where the gains file should go.
  const CliResult to_dir = RunNinatune("tune --problem " + problem + " --out " + dir.string());
  EXPECT_EQ(to_dir.exit_code, 2) << to_dir.output;
  EXPECT_NE(to_dir.output.find("'--out': expected a regular file to write, found a directory"),
            std::string::npos)
      << to_dir.output;
  // A read-only file system (read-only for root too).
  const CliResult read_only =
      RunNinatune("tune --problem " + problem + " --out /proc/gains.yaml");
  EXPECT_EQ(read_only.exit_code, 2) << read_only.output;
  EXPECT_NE(read_only.output.find("'--out': the directory '/proc' is not writable"),
            std::string::npos)
      << read_only.output;
  EXPECT_EQ(read_only.output.find(" evals "), std::string::npos) << "the search started";
  // A file where a directory should be.
  const CliResult under_file = RunNinatune("tune --problem " + problem + " --out " + problem +
                                           "/gains.yaml");
  EXPECT_EQ(under_file.exit_code, 2) << under_file.output;
  EXPECT_NE(under_file.output.find("problem.yaml' is a file, not a directory"), std::string::npos)
      << under_file.output;
}

}  // namespace
}  // namespace ninatune::testing
