// The bad-input matrix's output locations (tests/BAD_INPUTS.md) through the real CLI: a
// read-only place, a file where a directory is expected and the other way round, a full file
// system, a write that fills the disk: exit 2 before any work and no partial file.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "tests/app/bad_input_helpers.h"
#include "tests/app/cli_runner.h"

namespace ninatune::testing {
namespace {

namespace fs = std::filesystem;

// --- output locations (simulate, compare, synth-log, export) ---------------------------------

// A rig excitation of `seconds` s (configs/excitation/chirp_validation.yaml, shortened).
std::string ShortExcitation(const fs::path& dir, double seconds) {
  return Write(dir / "excitation.yaml",
               Replace(ReadSource("configs/excitation/chirp_validation.yaml"), "duration: 10.0",
                       "duration: " + std::to_string(seconds)));
}

CliResult SimulateTo(const std::string& out) {
  return RunNinatune("simulate --plant " + SourcePath("configs/plants/two_link_table1.yaml") + " --gains " +
                     SourcePath("configs/gains/two_link_table2.yaml") + " --scenario " +
                     SourcePath("configs/scenarios/section6_sinusoid.yaml") + " --out " + out);
}
CliResult CompareTo(const std::string& out) {
  return RunNinatune("compare --no-figures --config " + SourcePath("configs/paper/section6.yaml") +
                     " --out " + out);
}
CliResult SynthLogTo(const fs::path& dir, const std::string& out) {
  return RunNinatune("synth-log --plant " + SourcePath("configs/plants/rig_2kg.yaml") + " --excitation " +
                     ShortExcitation(dir, 2.0) + " --out " + out);
}
// The paper's Table 2 gains carry no stability block: without --force, export refuses them
// (exit 3) after its checks; a bad --out must be exit 2, found before that.
CliResult ExportTo(const std::string& out, const std::string& extra = "") {
  return RunNinatune("export --gains " + SourcePath("configs/gains/two_link_table2.yaml") +
                     " --format yaml --out " + out + " " + extra);
}

// /proc is read-only for root too: nothing can be created in it.
TEST(BadInputOutputTest, ReadOnlyLocationsAreExitTwoBeforeAnyWork) {
  ASSERT_TRUE(fs::is_directory("/proc")) << "the tests expect a Linux /proc";
  const fs::path dir = FreshDirectory("bad_output_read_only");
  const std::string under_proc = "/proc/ninatune_out_" + std::to_string(getpid());
  // A directory to create under /proc, and /proc itself as the directory.
  const std::pair<std::string, std::string> cases[] = {
      {under_proc, "cannot create the directory"}, {"/proc", "the directory is not writable"}};
  for (const auto& [out, message] : cases) {
    const CliResult r = SimulateTo(out);
    ExpectExit2(r, {out + ": '--out': " + message}, under_proc);
    EXPECT_EQ(r.output.find("steps"), std::string::npos) << "simulated before checking --out:\n" << r.output;
    ExpectExit2(CompareTo(out), {out + ": '--out': " + message}, under_proc);
  }
  const std::string file = under_proc + ".csv";
  ExpectExit2(SynthLogTo(dir, file), {file, "'--out'", "the directory '/proc' is not writable"}, file);
  ExpectExit2(ExportTo("/proc/gains.yaml"), {"/proc/gains.yaml", "'--out'", "the directory '/proc' is not writable"},
              "/proc/gains.yaml");
  ExpectExit2(ExportTo("/proc/gains.yaml", "--force"), {"/proc/gains.yaml", "'--out'"}, "/proc/gains.yaml");
}

TEST(BadInputOutputTest, FilesWhereDirectoriesAreExpectedAndTheOtherWayRound) {
  const fs::path dir = FreshDirectory("bad_output_kinds");
  const std::string file = Write(dir / "results.csv", "keep\n");
  // simulate and compare write into a directory: a file there, or a file on the way there.
  ExpectExit2(SimulateTo(file), {file, "'--out'", "expected a directory, found a file"}, dir / "trace.csv");
  ExpectExit2(CompareTo(file), {file, "'--out'", "expected a directory, found a file"}, dir / "nina");
  const std::string under_file = file + "/run1";
  ExpectExit2(SimulateTo(under_file), {under_file, "'" + file + "' is a file, not a directory"}, under_file);
  ExpectExit2(CompareTo(under_file), {under_file, "is a file, not a directory"}, under_file);
  std::ifstream kept(file);
  std::string content;
  std::getline(kept, content);
  EXPECT_EQ(content, "keep");
  // synth-log and export write one file: a directory there, a missing directory, a file as
  // the directory, a FIFO (the atomic rename would replace it: think /dev/null as root).
  fs::create_directories(dir / "folder.csv");
  ExpectExit2(SynthLogTo(dir, (dir / "folder.csv").string()), {"folder.csv", "'--out'", "found a directory"},
              dir / "folder.csv" / "log.csv");
  EXPECT_TRUE(fs::is_directory(dir / "folder.csv"));
  ExpectExit2(ExportTo((dir / "folder.csv").string()), {"folder.csv", "'--out'", "found a directory"},
              dir / "folder.csv" / "gains.yaml");
  const std::string in_missing = (dir / "no_such_dir" / "log.csv").string();
  ExpectExit2(SynthLogTo(dir, in_missing), {in_missing, "'--out'", "does not exist"}, in_missing);
  ExpectExit2(ExportTo(in_missing), {in_missing, "'--out'", "does not exist"}, in_missing);
  const std::string under = file + "/log.csv";
  ExpectExit2(SynthLogTo(dir, under), {under, "'--out'", "is a file, not a directory"}, under);
  ExpectExit2(ExportTo(under, "--force"), {under, "'--out'", "is a file, not a directory"}, under);
  const fs::path fifo = dir / "pipe.yaml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  for (const CliResult& r : {SynthLogTo(dir, fifo.string()), ExportTo(fifo.string(), "--force")}) {
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("a FIFO"), std::string::npos) << r.output;
  }
  EXPECT_TRUE(fs::is_fifo(fifo)) << "the FIFO was replaced";
}

// Runs the shell script `script` in a private mount namespace (`unshare -m`), where it can
// mount a small tmpfs at $MNT that vanishes with the process: a real full file system, also
// for root. The script sees NINATUNE (the executable) and MNT.
CliResult RunInMountNamespace(const fs::path& dir, const std::string& script) {
  fs::create_directories(dir / "mnt");
  const std::string file = Write(dir / "script.sh", "set -u\nNINATUNE='" + std::string(NINATUNE_BINARY) +
                                                        "'\nMNT='" + (dir / "mnt").string() + "'\n" + script);
  CliResult result;
  FILE* pipe = popen(("unshare -m sh " + file + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return result;
  std::array<char, 4096> buffer{};
  while (fgets(buffer.data(), static_cast<int>(buffer.size()), pipe) != nullptr) result.output += buffer.data();
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

// Skips unless a tmpfs can be mounted in a private mount namespace (root with CAP_SYS_ADMIN;
// CI containers often lack it).
#define SKIP_UNLESS_TMPFS_CAN_BE_MOUNTED(dir)                                                 \
  do {                                                                                      \
    const CliResult probe = RunInMountNamespace(dir, "mount -t tmpfs -o size=16k tmpfs \"$MNT\"\n"); \
    if (probe.exit_code != 0) {                                                             \
      GTEST_SKIP() << "cannot mount a tmpfs in a private mount namespace (needs unshare and " \
                      "CAP_SYS_ADMIN), so no full file system to write to: "                \
                   << probe.output;                                                         \
    }                                                                                       \
  } while (false)

// The text after "entries:" in a script's output: what the command left in the directory.
std::string EntriesLeft(const std::string& output) {
  const std::size_t at = output.find("entries:\n");
  return at == std::string::npos ? "<no listing>" : output.substr(at + 9);
}

TEST(BadInputOutputTest, FullFileSystemIsExitTwoBeforeAnyWork) {
  const fs::path dir = FreshDirectory("bad_output_full");
  SKIP_UNLESS_TMPFS_CAN_BE_MOUNTED(dir);
  const std::string plant = SourcePath("configs/plants/two_link_table1.yaml");
  const std::string gains = SourcePath("configs/gains/two_link_table2.yaml");
  const std::string scenario = SourcePath("configs/scenarios/section6_sinusoid.yaml");
  const std::string rig = SourcePath("configs/plants/rig_2kg.yaml");
  const std::string excitation = ShortExcitation(dir, 2.0);
  // Fill the 64 kB file system, then run each command into it.
  const CliResult r = RunInMountNamespace(
      dir, "mount -t tmpfs -o size=64k tmpfs \"$MNT\" || exit 99\n"
           "head -c 1000000 /dev/zero > \"$MNT/fill\" 2>/dev/null\n"
           "\"$NINATUNE\" simulate --plant " + plant + " --gains " + gains + " --scenario " + scenario +
           " --out \"$MNT/sim\"; echo \"simulate exit=$?\"\n"
           "\"$NINATUNE\" compare --no-figures --config " + SourcePath("configs/paper/section6.yaml") +
           " --out \"$MNT/cmp\"; echo \"compare exit=$?\"\n"
           "\"$NINATUNE\" synth-log --plant " + rig + " --excitation " + excitation +
           " --out \"$MNT/log.csv\"; echo \"synth-log exit=$?\"\n"
           "\"$NINATUNE\" export --force --gains " + gains + " --format yaml --out \"$MNT/gains.yaml\";"
           " echo \"export exit=$?\"\n"
           "rm \"$MNT/fill\"; echo entries:; ls -A \"$MNT\"\n");
  for (const char* command : {"simulate", "compare", "synth-log", "export"}) {
    EXPECT_NE(r.output.find(std::string(command) + " exit=2"), std::string::npos) << command << "\n" << r.output;
  }
  EXPECT_NE(r.output.find("'--out': the file system of"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("is full"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("steps"), std::string::npos) << "simulated before checking --out:\n" << r.output;
  EXPECT_EQ(EntriesLeft(r.output), "") << r.output;
}

// The file system fills up during the write: exit 1, a message naming the file and the
// cause, and no partial or temporary file left behind.
TEST(BadInputOutputTest, WriteThatFillsTheDiskLeavesNoPartialFile) {
  const fs::path dir = FreshDirectory("bad_output_fills");
  SKIP_UNLESS_TMPFS_CAN_BE_MOUNTED(dir);
  const std::string excitation = ShortExcitation(dir, 3.0);  // a log of about 200 kB
  // 64 kB free: the checks pass, trace.csv (megabytes) and the log do not fit.
  const CliResult r = RunInMountNamespace(
      dir, "mount -t tmpfs -o size=64k tmpfs \"$MNT\" || exit 99\n"
           "\"$NINATUNE\" simulate --plant " + SourcePath("configs/plants/two_link_table1.yaml") + " --gains " +
           SourcePath("configs/gains/two_link_table2.yaml") + " --scenario " +
           SourcePath("configs/scenarios/section6_sinusoid.yaml") +
           " --out \"$MNT/sim\"; echo \"simulate exit=$?\"\n"
           "\"$NINATUNE\" synth-log --plant " + SourcePath("configs/plants/rig_2kg.yaml") + " --excitation " +
           excitation + " --out \"$MNT/log.csv\"; echo \"synth-log exit=$?\"\n"
           "echo entries:; ls -A \"$MNT\" \"$MNT/sim\"\n");
  EXPECT_NE(r.output.find("simulate exit=1"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("synth-log exit=1"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("sim/trace.csv: cannot write the file"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("log.csv: cannot write the file"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("No space left on device (the file system is full"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("terminate called"), std::string::npos) << r.output;
  // Only the (empty) output directory of simulate: no trace.csv, no log.csv, no .tmp files.
  const std::string left = EntriesLeft(r.output);
  EXPECT_EQ(left, (dir / "mnt").string() + ":\nsim\n\n" + (dir / "mnt").string() + "/sim:\n") << r.output;
}

}  // namespace
}  // namespace ninatune::testing
