// Fail-closed checks through the real CLI, the weak ones: a rerun without --resume, the tune
// lock, request lines that overflow or are too long, the exported bytes hashed, NUL bytes shown,
// Ctrl-C during run; and what ninatune writes under a Unicode path with extreme gains, it reads.
// Every case checks the exit code, what the message names, and that no output is claimed.
#include <gtest/gtest.h>
#include <sys/file.h>
#include <fcntl.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <string>

#include "src/core/hash.h"
#include "src/io/gains_file.h"
#include "src/io/metrics_json.h"
#include "src/io/trace_csv.h"
#include "tests/app/cli_runner.h"
#include "tests/app/fail_closed_helpers.h"
#include "tests/file_text.h"
#include "tuners/stability_block.h"
#include "tuners/tuning_problem.h"

namespace ninatune {
namespace {

namespace fs = std::filesystem;
using namespace testing::fail_closed;  // and the CLI runner (fail_closed_helpers.h)

// --- class 8: the weak ones ------------------------------------------------------------------

TEST(FailClosedWeakTest, RerunWithoutResumeKeepsTheHistoryAndASecondTuneIsLockedOut) {
  const fs::path d = FreshDirectory("rerun");
  Write(d / "p.yaml", TinyProblem());
  const std::string tune = "tune --problem " + Q(d / "p.yaml") + " --out " + Q(d / "g.yaml") +
                           " --quiet --threads 2";
  ASSERT_EQ(RunNinatune(tune).exit_code, 0);
  const fs::path history = d / "g.yaml.history.jsonl";
  const std::string kept = ReadAll(history);
  auto r = RunNinatune(tune);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--resume"), std::string::npos) << r.output;
  EXPECT_EQ(ReadAll(history), kept);
  EXPECT_EQ(RunNinatune(tune + " --force").exit_code, 0);
  EXPECT_FALSE(fs::exists(d / "g.yaml.lock"));  // released and removed
  // Another process holds the lock of this --out: refused, nothing touched.
  const int fd = ::open((d / "g.yaml.lock").c_str(), O_RDWR | O_CREAT, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX), 0);
  const std::string gains = ReadAll(d / "g.yaml");
  r = RunNinatune(tune + " --force");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("another ninatune process is writing this output"), std::string::npos)
      << r.output;
  EXPECT_EQ(ReadAll(d / "g.yaml"), gains);
  ::close(fd);
}

// The lock is of the file, not of the string, and covers the history: two tunes with other
// --out but one --history interleaved their evaluations in one checkpoint; `./g.yaml` or a
// symbolic link to g.yaml took another lock than g.yaml.
TEST(FailClosedWeakTest, TheTuneLockCoversTheHistoryAndEverySpellingOfTheOutput) {
  const fs::path d = FreshDirectory("lock_history");
  Write(d / "p.yaml", TinyProblem());
  Write(d / "g.yaml", "placeholder\n");
  fs::create_symlink(d / "g.yaml", d / "link.yaml");
  fs::create_directories(d / "sub");
  const auto held = [&](const fs::path& lock, const std::string& arguments, const std::string& option) {
    const int fd = ::open(lock.c_str(), O_RDWR | O_CREAT, 0644);
    ASSERT_GE(fd, 0);
    ASSERT_EQ(::flock(fd, LOCK_EX), 0);
    const auto r = RunNinatune("tune --problem " + Q(d / "p.yaml") + " --quiet --threads 1 " + arguments);
    ::close(fd);
    EXPECT_EQ(r.exit_code, 2) << arguments << "\n" << r.output;
    EXPECT_NE(r.output.find("'" + option + "': another ninatune process is writing this output"),
              std::string::npos) << arguments << "\n" << r.output;
  };
  held(d / "shared.jsonl.lock", "--out " + Q(d / "a.yaml") + " --history " + Q(d / "shared.jsonl"), "--history");
  held(d / "g.yaml.lock", "--out " + Q(d / "link.yaml") + " --force", "--out");
  held(d / "g.yaml.lock", "--out " + Q(d / "sub" / ".." / "g.yaml") + " --force", "--out");
  EXPECT_FALSE(fs::exists(d / "a.yaml"));
  EXPECT_FALSE(fs::exists(d / "shared.jsonl"));
  EXPECT_EQ(ReadAll(d / "g.yaml"), "placeholder\n");
}

// A number beyond a double in an evaluate request line (nlohmann's out_of_range, not a parse
// error) ended the whole stream with exit 1 and a raw library message.
TEST(FailClosedWeakTest, AnOverflowingNumberInARequestIsThatLinesErrorAndTheStreamGoesOn) {
  const auto r = RunCommand("printf '%s\\n%s\\n' '{\"gains\":{\"load_1.K\":1e999}}' '{}' | " +
                            std::string(NINATUNE_BINARY) + " evaluate --problem " +
                            SourcePath("configs/tune/rig.yaml") + " --stdin");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("{\"error\":\"problem " + SourcePath("configs/tune/rig.yaml") +
                          ": <stdin>:1: expected finite numbers; a number is outside the range of a double"),
            std::string::npos) << r.output;
  EXPECT_NE(r.output.find("<stdin>:2:"), std::string::npos) << r.output;
}

// A request line has the input limit: an endless line is refused when it passes the limit
// and skipped to its end, and the stream goes on (its memory is the limit, not the line).
TEST(FailClosedWeakTest, ARequestLineLongerThanTheInputLimitIsThatLinesErrorAndTheStreamGoesOn) {
  const auto r = RunCommand("{ head -c 3000000 /dev/zero | tr '\\0' ' '; printf '\\n{}\\n'; } | "
                            "NINATUNE_MAX_INPUT_MB=1 " + std::string(NINATUNE_BINARY) +
                            " evaluate --problem " + SourcePath("configs/tune/rig.yaml") + " --stdin");
  EXPECT_EQ(r.exit_code, 2) << r.output.substr(0, 2000);
  EXPECT_NE(r.output.find("<stdin>:1: the request line is too long; the limit is 1 MiB (set "
                          "NINATUNE_MAX_INPUT_MB="),
            std::string::npos) << r.output.substr(0, 2000);
  EXPECT_NE(r.output.find("<stdin>:2:"), std::string::npos) << r.output.substr(0, 2000);
}

// Export hashed the gains file a second time after verifying: a file edited meanwhile gave a
// source_hash of other bytes than the gains exported, and a pipe (read empty the second time)
// the hash of nothing.
TEST(FailClosedWeakTest, ExportHashesTheBytesItExportedNotASecondRead) {
  const fs::path d = FreshDirectory("export_hash");
  const std::string hash = core::HashText(ReadAll(kRigTuned));
  const auto r = RunCommand("cat " + kRigTuned + " | " + std::string(NINATUNE_BINARY) +
                            " export --gains /dev/stdin --format yaml --out " + Q(d / "g.yaml"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(ReadAll(d / "g.yaml").find("source_hash: '" + hash + "'"), std::string::npos)
      << hash << "\n" << ReadAll(d / "g.yaml");
}

TEST(FailClosedWeakTest, NulBytesInAnInputAreShownEscapedNotCutOff) {
  const fs::path d = FreshDirectory("nul");
  std::string log = ReadAll(SourcePath("configs/examples/rig_2kg_estimation.csv"));
  const std::size_t row = log.find('\n', log.find("\n0") + 1);  // some data row
  log.insert(row + 1, std::string("1\0002,3,4,5,6\n", 12));
  Write(d / "nul.csv", log);
  const auto r = RunNinatune("identify --log " + Q(d / "nul.csv") + " --out " + Q(d / "p.yaml"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("\\0"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find('\0'), std::string::npos);
  EXPECT_FALSE(fs::exists(d / "p.yaml"));
}

TEST(FailClosedWeakTest, CtrlCDuringRunKeepsTheTuningEvaluations) {
  const fs::path d = FreshDirectory("run_interrupt");
  // Starts `run`, waits for the tune stage (and `wait_for` in its log), lets it evaluate for
  // `seconds`, sends SIGINT to that process (by its id) and prints its exit code. The whole
  // rig tuning takes about 20 s at one thread: the first run is stopped after 4 s, the resumed
  // one half a second after it says so, well before either could finish.
  const auto interrupted = [&](const std::string& log, const std::string& wait_for,
                               const std::string& seconds) {
    return RunCommand(
        std::string(NINATUNE_BINARY) + " run " + SourcePath("configs/pipeline/rig.yaml") +
        " --out " + Q(d / "out") + " --threads 1 --quiet > " + Q(d / log) + " 2>&1 & pid=$!; i=0; " +
        "while ! grep -q '" + wait_for + "' " + Q(d / log) + " && [ $i -lt 6000 ]; do sleep 0.05; " +
        "i=$((i+1)); done; sleep " + seconds + "; kill -INT $pid; wait $pid; echo exit=$?");
  };
  const auto first = interrupted("first.log", "tune: running", "4");
  EXPECT_NE(first.output.find("exit=130"), std::string::npos) << first.output << ReadAll(d / "first.log");
  const fs::path checkpoint = d / "out" / "tune.checkpoint.jsonl";
  ASSERT_TRUE(fs::exists(checkpoint)) << ReadAll(d / "first.log");
  const long kept = testing::CompleteLines(checkpoint) - 1;  // less the header
  EXPECT_GE(kept, 1) << ReadAll(checkpoint);
  const auto second = interrupted("second.log", "resuming from the checkpoint", "0.5");
  EXPECT_NE(second.output.find("exit=130"), std::string::npos) << second.output;
  EXPECT_NE(ReadAll(d / "second.log").find("resuming from the checkpoint"), std::string::npos);
  EXPECT_GE(testing::CompleteLines(checkpoint) - 1, kept);
}

// --- class 6: what ninatune writes, ninatune reads ------------------------------------------

TEST(FailClosedReadBackTest, OutputsUnderAUnicodePathWithExtremeGainsReadBack) {
  const fs::path d = FreshDirectory("readback") / "r\u00e9sultats \u2014 \U0001F600";
  fs::create_directories(d);
  // Extreme but valid gains: tiny and huge adaptation gains, a tiny filter corner.
  io::GainsFile g = io::LoadGainsFile(kTable2);
  g.controller.load[0].gains.A = 5e-324;
  g.controller.load[0].gains.B = 1.7976931348623157e308;
  g.controller.motor[1].gains.theta_s = 1e-300;
  g.controller.load[1].fs_hat0 = -0.0;
  io::WriteGainsFile((d / "g\u00e4ins.yaml").string(), g);
  Write(d / "short.yaml",
        Replace(Replace(Replace(ReadAll(kSinusoid), "duration: 10.0", "duration: 0.2"),
                        "steady_state_start: 4.0", "steady_state_start: 0.1"),
                "estimation_steady_start: 4.0", "estimation_steady_start: 0.1"));
  auto r = RunNinatune("simulate --plant " + kArm + " --gains " + Q(d / "g\u00e4ins.yaml") +
                       " --scenario " + Q(d / "short.yaml") + " --out " + Q(d / "sim"));
  // B * sigma * xi overflows at once: exit 1, the run marked non_finite, and both files of
  // the failed run still read back (a trace with its header and no rows).
  EXPECT_EQ(r.exit_code, 1) << r.output;
  const io::NumericCsv trace = io::ReadTraceCsv((d / "sim" / "trace.csv").string());
  EXPECT_EQ(trace.columns.front(), "t");
  EXPECT_EQ(io::ReadMetricsJson((d / "sim" / "metrics.json").string()).status, "non_finite");
  // The gains file reads back bit for bit; its yaml export reads back as the same controller.
  const io::GainsFile back = io::LoadGainsFile((d / "g\u00e4ins.yaml").string());
  EXPECT_EQ(io::FormatGainsFile(back), io::FormatGainsFile(g));
  r = RunNinatune("export --gains " + Q(d / "g\u00e4ins.yaml") + " --format yaml --out " +
                  Q(d / "\u00e9xport.yaml") + " --force");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const io::GainsFile exported = io::LoadGainsFile((d / "\u00e9xport.yaml").string());
  EXPECT_EQ(io::FormatGainsFile({exported.controller, "", ""}),
            io::FormatGainsFile({g.controller, "", ""}));
  // A tuned file and its history under the same path: read back by ninatune (resume).
  Write(d / "p.yaml", TinyProblem());
  const std::string tune = "tune --problem " + Q(d / "p.yaml") + " --out " + Q(d / "t\u00fcned.yaml") +
                           " --quiet --threads 2";
  ASSERT_EQ(RunNinatune(tune).exit_code, 0);
  EXPECT_NO_THROW(io::LoadGainsFile((d / "t\u00fcned.yaml").string()));
  r = RunNinatune(tune + " --resume");
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

}  // namespace
}  // namespace ninatune
