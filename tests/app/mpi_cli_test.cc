// `mpirun -np 2 ninatune tune|verify`: two ranks give the same bytes as one process;
// a rank killed mid-run ends the job with the checkpoint intact and the resume command
// printed, and the run resumes with any number of processes; bad input is still exit 2.
// Skipped, with the reason, when the build has no MPI or mpirun is not installed.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <variant>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "tests/app/cli_runner.h"
#include "tests/app/monte_carlo_files.h"
#include "tests/tuners/tuner_test_util.h"
#include "tests/file_text.h"

namespace ninatune::testing {
namespace {

namespace fs = std::filesystem;

using ninatune::testing::ReadAll;
using ninatune::testing::WithoutWallTimes;

using ninatune::testing::CompleteLines;

// Local ranks only (shared memory), as root where CI runs, more ranks than cores allowed.
// In the ASan build, LeakSanitizer is off for the MPI processes only: Open MPI keeps
// allocations alive until exit in components it has unloaded by then (and built without
// frame pointers), so the reports can be neither attributed nor suppressed by library.
// Every other ASan check stays on, and the same tuner code is leak checked by the
// single-process tests.
std::string Mpirun(int ranks) {
  return "ASAN_OPTIONS=\"${ASAN_OPTIONS}:detect_leaks=0\" mpirun --allow-run-as-root "
         "--oversubscribe --mca btl self,vader -np " +
         std::to_string(ranks) + " ";
}

bool HaveMpirun() { return std::system("command -v mpirun > /dev/null 2>&1") == 0; }

#define SKIP_WITHOUT_MPI()                                                         \
  do {                                                                             \
    if (!kBuiltWithMpi) GTEST_SKIP() << "built without MPI (NINATUNE_MPI=OFF)";    \
    if (!HaveMpirun()) GTEST_SKIP() << "mpirun is not installed (openmpi-bin)";    \
  } while (false)

#ifdef NINATUNE_HAVE_MPI
constexpr bool kBuiltWithMpi = true;
#else
constexpr bool kBuiltWithMpi = false;
#endif

// The tuner tests' tiny two-link problem with three scenarios (so two ranks split unevenly)
// of `duration` seconds.
std::string WriteProblem(const fs::path& dir, const std::string& duration, int max_evals) {
  std::string text = tuners::testing::TinyProblemText(
      tuners::testing::Source("configs/gains/two_link_table2.yaml"), max_evals);
  const std::string soft = "    - {file: " +
                           tuners::testing::Source("configs/scenarios/section6_sinusoid.yaml") +
                           ", name: soft, duration: 1.0, stiffness_scale: 0.8}\n";
  text.insert(text.find("  objective:"), soft);
  for (std::size_t at = text.find("duration: 1.0"); at != std::string::npos;
       at = text.find("duration: 1.0", at + 1)) {
    text.replace(at, 13, "duration: " + duration);
  }
  return tuners::testing::WriteText(dir / "problem.yaml", text);
}

TEST(MpiTuneTest, TwoRanksWriteTheSameGainsAndHistoryAsOneProcess) {
  SKIP_WITHOUT_MPI();
  const fs::path dir = FreshDirectory("mpi_tune");
  const std::string problem = WriteProblem(dir, "1.0", 14);
  const std::string one = (dir / "one.yaml").string(), two = (dir / "two.yaml").string();
  const CliResult single =
      RunNinatune("tune --problem " + problem + " --out " + one + " --threads 2 --quiet");
  ASSERT_EQ(single.exit_code, 0) << single.output;
  const CliResult ranks = RunCommand(Mpirun(2) + NINATUNE_BINARY + " tune --problem " + problem +
                                     " --out " + two + " --threads 1");
  ASSERT_EQ(ranks.exit_code, 0) << ranks.output;
  EXPECT_NE(ranks.output.find("at 2 process(es) x 1 thread(s)"), std::string::npos)
      << ranks.output;
  // Rank 0 alone prints: one results table, one progress summary.
  const std::size_t table = ranks.output.find("Theorem 2 ");
  ASSERT_NE(table, std::string::npos);
  EXPECT_EQ(ranks.output.find("Theorem 2 ", table + 1), std::string::npos) << ranks.output;
  EXPECT_EQ(ReadAll(two), ReadAll(one));
  EXPECT_EQ(WithoutWallTimes(ReadAll(two + ".history.jsonl")),
            WithoutWallTimes(ReadAll(one + ".history.jsonl")));
  // Two threads per rank: each rank takes two jobs at a time from the shared counter.
  const std::string four = (dir / "four.yaml").string();
  const CliResult wide = RunCommand(Mpirun(2) + NINATUNE_BINARY + " tune --problem " + problem +
                                    " --out " + four + " --threads 2 --quiet");
  ASSERT_EQ(wide.exit_code, 0) << wide.output;
  EXPECT_EQ(ReadAll(four), ReadAll(one));
  EXPECT_EQ(WithoutWallTimes(ReadAll(four + ".history.jsonl")),
            WithoutWallTimes(ReadAll(one + ".history.jsonl")));
}


// The pid of the process of MPI rank `rank` whose command line contains `marker`, or -1.
pid_t FindRank(int rank, const std::string& marker) {
  for (const fs::directory_entry& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    const std::string cmdline = ReadAll(e.path() / "cmdline");
    if (cmdline.find(marker) == std::string::npos || cmdline.find("mpirun") != std::string::npos) {
      continue;
    }
    const std::string env = ReadAll(e.path() / "environ");
    const std::string want = "OMPI_COMM_WORLD_RANK=" + std::to_string(rank) + '\0';
    if (env.find(want) != std::string::npos) return static_cast<pid_t>(std::stol(name));
  }
  return -1;
}

TEST(MpiTuneTest, KilledRankEndsTheJobKeepsTheCheckpointAndAnyRankCountResumes) {
  SKIP_WITHOUT_MPI();
  const fs::path dir = FreshDirectory("mpi_kill");
  const std::string problem = WriteProblem(dir, "4.0", 14);
  const std::string ref = (dir / "ref.yaml").string();
  const CliResult reference =
      RunNinatune("tune --problem " + problem + " --out " + ref + " --threads 1 --quiet");
  ASSERT_EQ(reference.exit_code, 0) << reference.output;

  // Two ranks; rank 1 is killed once a few evaluations are in the checkpoint.
  const fs::path out = dir / "killed.yaml";
  const fs::path history = dir / "killed.yaml.history.jsonl";
  const fs::path log = dir / "killed.log";
  const std::string command = Mpirun(2) + NINATUNE_BINARY + " tune --problem " + problem +
                              " --out " + out.string() + " --threads 1 --quiet > " +
                              log.string() + " 2>&1";
  int job_status = 0;
  std::thread job([&] { job_status = std::system(command.c_str()); });
  pid_t victim = -1;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (std::chrono::steady_clock::now() < deadline &&
         (victim < 0 || CompleteLines(history) < 5)) {
    if (victim < 0) victim = FindRank(1, out.string());
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ASSERT_GT(victim, 0) << "rank 1 not found";
  const long lines_at_kill = CompleteLines(history);
  ASSERT_GE(lines_at_kill, 5) << ReadAll(log);
  kill(victim, SIGKILL);
  job.join();
  ASSERT_TRUE(WIFEXITED(job_status));
  EXPECT_NE(WEXITSTATUS(job_status), 0) << "a job that lost a rank must not succeed";
  EXPECT_FALSE(fs::exists(out)) << "a gains file from a broken job";
  const std::string text = ReadAll(log);
  EXPECT_NE(text.find("exited on signal 9"), std::string::npos) << text;
  EXPECT_NE(text.find("keeps every finished evaluation; continue with:"), std::string::npos)
      << text;
  const std::string history_text = ReadAll(history);
  ASSERT_FALSE(history_text.empty());
  EXPECT_EQ(history_text.back(), '\n') << "the checkpoint ends inside a line";
  EXPECT_GE(CompleteLines(history), lines_at_kill);

  // Resumed by a single process: the same gains as the run that was never broken.
  const CliResult resumed = RunNinatune("tune --problem " + problem + " --out " + out.string() +
                                        " --threads 1 --quiet --resume");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_EQ(ReadAll(out), ReadAll(ref));
}

TEST(MpiTuneTest, TwoRanksResumeASingleProcessCheckpoint) {
  SKIP_WITHOUT_MPI();
  const fs::path dir = FreshDirectory("mpi_resume");
  const std::string problem = WriteProblem(dir, "1.0", 14);
  const std::string ref = (dir / "ref.yaml").string(), out = (dir / "part.yaml").string();
  ASSERT_EQ(RunNinatune("tune --problem " + problem + " --out " + ref + " --quiet").exit_code, 0);
  // A single-process run stopped by its budget after 6 evaluations, then continued by two
  // ranks with the problem's own budget.
  ASSERT_EQ(RunNinatune("tune --problem " + problem + " --out " + out + " --quiet --max-evals 6")
                .exit_code,
            0);
  const CliResult run = RunCommand(Mpirun(2) + NINATUNE_BINARY + " tune --problem " +
                                          problem + " --out " + out + " --quiet --resume");
  const std::string& output = run.output;
  const int code = run.exit_code;
  ASSERT_EQ(code, 0) << output;
  EXPECT_NE(output.find("(6 replayed)"), std::string::npos) << output;
  EXPECT_EQ(ReadAll(out), ReadAll(ref));
}

TEST(MpiVerifyTest, TwoRanksGiveTheSameMonteCarloVerdictsAsOneProcess) {
  SKIP_WITHOUT_MPI();
  const fs::path dir = FreshDirectory("mpi_verify");
  const std::string plant = RigWithCovariance(dir, 0.05);
  const std::string args = "verify --plant " + plant + " --gains " +
                           SourcePath("configs/gains/rig_tuned.yaml") + " --problem " +
                           ShortProblem(dir, plant) + " --samples 7 --seed 5 --sample-time 0.001";
  const CliResult single =
      RunNinatune(args + " --threads 2 --json " + (dir / "one.json").string());
  const CliResult ranks = RunCommand(Mpirun(2) + NINATUNE_BINARY + " " + args + " --threads 1 --json " +
                                     (dir / "two.json").string());
  ASSERT_TRUE(single.exit_code == 0 || single.exit_code == 3) << single.output;
  EXPECT_EQ(ranks.exit_code, single.exit_code) << ranks.output;
  const std::string json = ReadAll(dir / "one.json");
  ASSERT_NE(json.find("\"monte_carlo\""), std::string::npos) << json;
  EXPECT_EQ(ReadAll(dir / "two.json"), json);
  // The results, printed once (by rank 0): the Monte Carlo summary and the verdict line
  // (progress lines, also rank 0's, may start with "verify: " too on a slow machine).
  const std::string verdict = single.exit_code == 0 ? "verify: every condition holds"
                                                    : "verify: FAILED";
  for (const std::string& line : {std::string("Monte Carlo: 7 plant(s)"), verdict}) {
    const std::size_t at = ranks.output.find(line);
    ASSERT_NE(at, std::string::npos) << line << "\n" << ranks.output;
    EXPECT_EQ(ranks.output.find(line, at + 1), std::string::npos) << line << "\n" << ranks.output;
  }
}

TEST(MpiOtherCommandsTest, RunOnRankZeroOnly) {
  SKIP_WITHOUT_MPI();
  const fs::path dir = FreshDirectory("mpi_simulate");
  const CliResult run = RunCommand(Mpirun(2) + NINATUNE_BINARY + " simulate --plant " +
                   SourcePath("configs/plants/two_link_table1.yaml") + " --gains " +
                   SourcePath("configs/gains/two_link_table2.yaml") + " --scenario " +
                   SourcePath("configs/scenarios/section6_sinusoid.yaml") + " --out " +
                   (dir / "sim").string());
  const std::string& output = run.output;
  const int code = run.exit_code;
  EXPECT_EQ(code, 0) << output;
  const std::size_t wrote = output.find("wrote ");
  ASSERT_NE(wrote, std::string::npos) << output;
  EXPECT_EQ(output.find("wrote ", wrote + 1), std::string::npos) << "ran on more than one rank";
  // The files are those of the same command without MPI, byte for byte.
  const CliResult alone =
      RunNinatune("simulate --plant " + SourcePath("configs/plants/two_link_table1.yaml") +
                  " --gains " + SourcePath("configs/gains/two_link_table2.yaml") + " --scenario " +
                  SourcePath("configs/scenarios/section6_sinusoid.yaml") + " --out " +
                  (dir / "alone").string());
  ASSERT_EQ(alone.exit_code, 0) << alone.output;
  for (const char* file : {"metrics.json", "trace.csv"}) {
    const std::string text = ReadAll(dir / "sim" / file);
    EXPECT_FALSE(text.empty()) << file;
    EXPECT_EQ(text, ReadAll(dir / "alone" / file)) << file;
  }
  EXPECT_NE(ReadAll(dir / "sim" / "metrics.json").find("\"status\": \"ok\""), std::string::npos);
}

TEST(MpiTuneTest, BadInputIsStillExitTwoWithTheFileNamed) {
  SKIP_WITHOUT_MPI();
  const fs::path dir = FreshDirectory("mpi_bad");
  const CliResult run = RunCommand(Mpirun(2) + NINATUNE_BINARY + " tune --problem " +
                                          (dir / "absent.yaml").string() + " --out " +
                                          (dir / "g.yaml").string());
  const std::string& output = run.output;
  const int code = run.exit_code;
  EXPECT_EQ(code, 2) << output;
  EXPECT_NE(output.find("absent.yaml: cannot read the file: it does not exist"),
            std::string::npos)
      << output;
  EXPECT_FALSE(fs::exists(dir / "g.yaml"));
}

}  // namespace
}  // namespace ninatune::testing
