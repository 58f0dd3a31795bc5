// Fail closed: well-formed but wrong inputs, colliding paths, degenerate numbers,
// resource limits and write errors, through the real executable. Every case checks the exit
// code, what the message names, and that no input was modified and no output claimed.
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

// The shipped rig gains' load_1 K, A, B and gains_hash as the file writes them (the tests
// below edit that text), read from the file so that a re-tune does not break the tests.
struct ShippedRigText {
  std::string k, a, b, hash;
};
const ShippedRigText& RigText() {
  static const ShippedRigText text = [] {
    const std::string file = ReadAll(kRigTuned);
    std::smatch m;
    ShippedRigText t;
    const std::regex load(R"(\{name: load_1, theta_s: [^,]+, K: ([^,]+), A: ([^,]+), B: ([^,]+), Lambda)");
    if (std::regex_search(file, m, load)) t = {m[1], m[2], m[3], ""};
    const std::regex hash(R"(gains_hash: '([0-9a-f]+)')");
    if (std::regex_search(file, m, hash)) t.hash = m[1];
    return t;
  }();
  return text;
}
std::string LoadKAndA(const std::string& k) { return "K: " + k + ", A: " + RigText().a; }

// A `run` pipeline file on the rig with these identify logs and validation logs (YAML list
// bodies) and the quick tuning problem.
std::string PipelineWithLogs(const std::string& logs, const std::string& validate) {
  return "pipeline:\n  identify:\n    model: rig\n    logs: [" + logs + "]\n" +
         (validate.empty() ? "" : "    validate: [" + validate + "]\n") +
         "  tune:\n    problem: " + SourcePath("configs/pipeline/rig_tune_quick.yaml") +
         "\n  verify: {}\n  export:\n    formats: [yaml]\n";
}

// --- class 1: the stability block is bound to its gains ----------------------------------

TEST(FailClosedStabilityTest, ShippedTunedGainsCarryABoundBlock) {
  for (const std::string name : {"rig_tuned", "two_link_tuned"}) {
    const io::GainsFile g = io::LoadGainsFile(SourcePath("configs/gains/" + name + ".yaml"));
    const tuners::StabilityBlockCheck c = tuners::CheckStabilityBlock(g, name);
    EXPECT_TRUE(c.Valid()) << name << (c.changes.empty() ? "" : c.changes[0])
                           << (c.violations.empty() ? "" : c.violations[0]);
  }
}

TEST(FailClosedStabilityTest, KLoweredByHandIsRefusedNamingTheGainAndBothValues) {
  const fs::path dir = FreshDirectory("stale_k");
  Write(dir / "g.yaml", Replace(ReadAll(kRigTuned), LoadKAndA(RigText().k), LoadKAndA("1e-6")));
  const auto r = RunNinatune("export --gains " + Q(dir / "g.yaml") + " --format c-header --out " +
                             Q(dir / "g.h"));
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("load_1.K: " + RigText().k + " in the stability block, 1e-06 in the file"),
            std::string::npos) << r.output;
  EXPECT_NE(r.output.find("Theorem 2 (37) fails"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "g.h"));
  // --force exports, and says so.
  const auto forced = RunNinatune("export --gains " + Q(dir / "g.yaml") +
                                  " --format json --out " + Q(dir / "g.json") + " --force");
  EXPECT_EQ(forced.exit_code, 0) << forced.output;
  EXPECT_NE(ReadAll(dir / "g.json").find("(forced)"), std::string::npos);
}

TEST(FailClosedStabilityTest, BRaisedToDblMaxIsRefusedThoughTheInequalityWouldHold) {
  const fs::path dir = FreshDirectory("stale_b");
  Write(dir / "g.yaml", Replace(ReadAll(kRigTuned), "B: " + RigText().b + ", Lambda",
                                "B: 1.7976931348623157e308, Lambda"));
  const auto r = RunNinatune("export --gains " + Q(dir / "g.yaml") + " --format yaml --out " +
                             Q(dir / "out.yaml"));
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("load_1.B: " + RigText().b + " in the stability block, "
                          "1.7976931348623157e+308 in the file"),
            std::string::npos) << r.output;
  EXPECT_NE(r.output.find("gains_hash"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out.yaml"));
}

TEST(FailClosedStabilityTest, BlockWithoutHashOrWithAChangedLimitIsRefused) {
  const fs::path dir = FreshDirectory("stale_hash");
  const std::string text = ReadAll(kRigTuned);
  Write(dir / "nohash.yaml", Replace(text, "  gains_hash: '" + RigText().hash + "'\n", ""));
  auto r = RunNinatune("export --gains " + Q(dir / "nohash.yaml") + " --format json --out " +
                       Q(dir / "a.json"));
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("no gains_hash"), std::string::npos) << r.output;
  // A changed torque limit is no gain of a subsystem; the hash still catches it.
  Write(dir / "limit.yaml", Replace(text, "torque_limit: {motor: 6}", "torque_limit: {motor: 600}"));
  r = RunNinatune("export --gains " + Q(dir / "limit.yaml") + " --format json --out " +
                  Q(dir / "b.json"));
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("torque_limit"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "a.json") || fs::exists(dir / "b.json"));
}

TEST(FailClosedStabilityTest, VerifyFailsOnAStaleBlockEvenWhenTheFreshCheckHolds) {
  const fs::path dir = FreshDirectory("stale_verify");
  // K raised: the gains themselves are still safe, but the block no longer describes them.
  Write(dir / "g.yaml", Replace(ReadAll(kRigTuned), LoadKAndA(RigText().k), LoadKAndA("5")));
  const auto r = RunNinatune("verify --plant " + kRigPlant + " --gains " + Q(dir / "g.yaml") +
                             " --json " + Q(dir / "v.json") + " --threads 2");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("is stale: changed load_1.K: " + RigText().k +
                          " in the stability block, 5 in the file"),
            std::string::npos) << r.output;
  EXPECT_NE(ReadAll(dir / "v.json").find("\"holds\":false"), std::string::npos);
}

TEST(FailClosedStabilityTest, TuneWritesABlockThatExportAcceptsAndReadsBack) {
  const fs::path dir = FreshDirectory("tune_bound");
  Write(dir / "p.yaml", TinyProblem());
  const auto t = RunNinatune("tune --problem " + Q(dir / "p.yaml") + " --out " +
                             Q(dir / "g.yaml") + " --quiet --threads 2");
  ASSERT_EQ(t.exit_code, 0) << t.output;
  const io::GainsFile g = io::LoadGainsFile((dir / "g.yaml").string());
  EXPECT_NE(g.stability_yaml.find("gains_hash"), std::string::npos) << g.stability_yaml;
  EXPECT_NE(g.stability_yaml.find(tuners::ControllerHash(g.controller)), std::string::npos)
      << g.stability_yaml;
  EXPECT_TRUE(tuners::CheckStabilityBlock(g, "g.yaml").Valid());
  // yaml export -> read back by ninatune's reader -> exported again (the block still binds).
  auto r = RunNinatune("export --gains " + Q(dir / "g.yaml") + " --format yaml --out " +
                       Q(dir / "e.yaml"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = RunNinatune("export --gains " + Q(dir / "e.yaml") + " --format json --out " +
                  Q(dir / "e.json"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

// --- class 2: no output is an input ---------------------------------------------------------

struct Collision {
  std::string arguments;
  std::vector<fs::path> inputs;  // must keep their bytes
  std::string message;
};

TEST(FailClosedPathTest, NoSubcommandWritesOverAnInput) {
  const fs::path d = FreshDirectory("collide");
  const std::string log = SourcePath("configs/examples/rig_2kg_estimation.csv");
  fs::copy_file(log, d / "log.csv");
  fs::create_hard_link(d / "log.csv", d / "hard.csv");
  fs::copy_file(kRigPlant, d / "plant.yaml");
  fs::copy_file(kRigTuned, d / "gains.yaml");
  fs::create_symlink(d / "gains.yaml", d / "link.yaml");
  fs::create_directories(d / "sub");
  Write(d / "problem.yaml", TinyProblem());
  // A tuning problem whose plant is the --out target (protected though named only inside it).
  fs::copy_file(kArm, d / "arm.yaml");
  Write(d / "problem_arm.yaml", Replace(TinyProblem(), kArm, (d / "arm.yaml").string()));
  fs::create_directories(d / "sim");
  fs::copy_file(kTable2, d / "sim" / "trace.csv");
  fs::create_directories(d / "cmp" / "nina");
  fs::copy_file(kTable2, d / "cmp" / "nina" / "g.yaml");
  Write(d / "compare.yaml", "compare:\n  name: c\n  plant: " + kArm + "\n  scenario: " + kSinusoid +
                                "\n  controllers:\n    - {name: nina, gains: cmp/nina/g.yaml}\n");
  Write(d / "pipe.yaml", PipelineWithLogs((d / "log.csv").string(), ""));
  const std::string excitation = SourcePath("configs/excitation/chirp_validation.yaml");
  const std::vector<Collision> cases = {
      {"identify --log " + Q(d / "log.csv") + " --out " + Q(d / "log.csv"), {d / "log.csv"}, "--log"},
      {"identify --log " + Q(d / "log.csv") + " --out " + Q(d / "hard.csv"), {d / "log.csv"}, "--log"},
      {"synth-log --plant " + Q(d / "plant.yaml") + " --excitation " + excitation + " --out " +
           Q(d / "sub" / ".." / "plant.yaml"),
       {d / "plant.yaml"}, "--plant"},
      {"simulate --plant " + kArm + " --gains " + Q(d / "sim" / "trace.csv") + " --scenario " +
           kSinusoid + " --out " + Q(d / "sim"),
       {d / "sim" / "trace.csv"}, "--gains"},
      {"compare --config " + Q(d / "compare.yaml") + " --out " + Q(d / "cmp") + " --no-figures",
       {d / "cmp" / "nina" / "g.yaml"}, "inside the output directory"},
      {"tune --problem " + Q(d / "problem.yaml") + " --out " + Q(d / "problem.yaml"),
       {d / "problem.yaml"}, "--problem"},
      {"tune --problem " + Q(d / "problem_arm.yaml") + " --out " + Q(d / "arm.yaml"),
       {d / "arm.yaml"}, "an input file"},
      {"tune --problem " + Q(d / "problem.yaml") + " --out " + Q(d / "h.yaml") + " --history " +
           Q(d / "h.yaml"),
       {}, "--history"},
      {"verify --plant " + kRigPlant + " --gains " + Q(d / "gains.yaml") + " --json " +
           Q(d / "link.yaml"),
       {d / "gains.yaml"}, "--json"},
      {"export --gains " + Q(d / "gains.yaml") + " --format yaml --out " + Q(d / "." / "gains.yaml"),
       {d / "gains.yaml"}, "--out"},
      {"run " + Q(d / "pipe.yaml") + " --out " + Q(d), {d / "pipe.yaml", d / "log.csv"},
       "inside the output directory"},
  };
  std::map<fs::path, std::string> before;
  for (const auto& c : cases) {
    for (const fs::path& p : c.inputs) before[p] = ReadAll(p);
  }
  for (const Collision& c : cases) {
    const auto r = RunNinatune(c.arguments);
    EXPECT_EQ(r.exit_code, 2) << c.arguments << "\n" << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.arguments << "\n" << r.output;
    for (const fs::path& p : c.inputs) EXPECT_EQ(ReadAll(p), before[p]) << p << " changed by " << c.arguments;
  }
  EXPECT_FALSE(fs::exists(d / "h.yaml"));
  EXPECT_FALSE(fs::exists(d / "identify"));
  // The estimation log as its own validation log (here through a hard link): the fit of
  // 99.97 % was reported as a validation. Refused before any work.
  const auto r = RunNinatune("identify --model rig --log " + Q(d / "log.csv") + " --validate " +
                             Q(d / "hard.csv") + " --out " + Q(d / "p.yaml"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("'--validate': the same file as --log"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(d / "p.yaml"));
  // The same through run's pipeline file: refused before the identify stage starts.
  Write(d / "pipe_validate.yaml",
        PipelineWithLogs((d / "log.csv").string(), (d / "hard.csv").string()));
  const auto run = RunNinatune("run " + Q(d / "pipe_validate.yaml") + " --out " + Q(d / "run_out"));
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("'pipeline.identify.validate': the same file as pipeline.identify.logs"),
            std::string::npos)
      << run.output;
  EXPECT_FALSE(fs::exists(d / "run_out" / "identify"));
}

// One recording given twice, as the same file or as a copy: it counted twice (its information
// doubled, every interval narrower by sqrt(2)), exit 0. And a copy as the validation log.
// Refused before any work, naming the second of the two.
TEST(FailClosedPathTest, ALogGivenTwiceOrAsItsOwnValidationCopyIsRefused) {
  const fs::path d = FreshDirectory("twice");
  fs::copy_file(SourcePath("configs/examples/rig_2kg_estimation.csv"), d / "log.csv");
  fs::copy_file(d / "log.csv", d / "copy.csv");
  fs::create_symlink(d / "log.csv", d / "link.csv");
  fs::create_hard_link(d / "log.csv", d / "hard.csv");
  struct Twice {
    std::string logs, message;
  };
  const std::vector<Twice> twice = {
      {"--log " + Q(d / "log.csv") + " --log " + Q(d / "log.csv"),
       "'--log': the same file as --log"},
      {"--log " + Q(d / "log.csv") + " --log " + Q(d / "link.csv"),
       "'--log': the same file as --log"},
      {"--log " + Q(d / "hard.csv") + " --log " + Q(d / "." / "log.csv"),
       "'--log': the same file as --log"},
      {"--log " + Q(d / "log.csv") + " --log " + Q(d / "copy.csv"),
       "'--log': the same bytes as --log"},
      {"--log " + Q(d / "log.csv") + " --validate " + Q(d / "copy.csv"),
       "'--validate': the same bytes as --log"},
  };
  for (const Twice& t : twice) {
    const auto again = RunNinatune("identify --model rig " + t.logs + " --out " + Q(d / "p.yaml"));
    EXPECT_EQ(again.exit_code, 2) << t.logs << "\n" << again.output;
    EXPECT_NE(again.output.find(t.message), std::string::npos) << again.output;
    EXPECT_FALSE(fs::exists(d / "p.yaml"));
  }
  EXPECT_NE(RunNinatune("identify --model rig " + twice[1].logs + " --out " + Q(d / "p.yaml"))
                .output.find("a recording given twice counts twice"),
            std::string::npos);
  // A file of the same size that differs in one byte is another file: past this check (here
  // to the loader, which names the row the changed byte broke), as are two empty files.
  std::string text = ReadAll(d / "log.csv");
  const std::size_t last_digit = text.find_last_of("0123456789");
  ASSERT_NE(last_digit, std::string::npos);
  text[last_digit] = 'x';
  Write(d / "changed.csv", text);
  Write(d / "empty_a.csv", "");
  Write(d / "empty_b.csv", "");
  const std::vector<Twice> past_the_check = {
      {"--log " + Q(d / "log.csv") + " --log " + Q(d / "changed.csv"), "changed.csv:"},
      {"--log " + Q(d / "empty_a.csv") + " --log " + Q(d / "empty_b.csv"),
       "empty_a.csv: the file is empty"},
  };
  for (const Twice& t : past_the_check) {
    const auto past = RunNinatune("identify --model rig " + t.logs + " --out " + Q(d / "p.yaml"));
    EXPECT_EQ(past.exit_code, 2) << past.output;
    EXPECT_EQ(past.output.find("the same bytes"), std::string::npos) << past.output;
    EXPECT_NE(past.output.find(t.message), std::string::npos) << past.output;
    EXPECT_FALSE(fs::exists(d / "p.yaml"));
  }
  Write(d / "pipe_twice.yaml",
        PipelineWithLogs((d / "log.csv").string() + ", " + (d / "copy.csv").string(), ""));
  const auto run_twice =
      RunNinatune("run " + Q(d / "pipe_twice.yaml") + " --out " + Q(d / "run_out"));
  EXPECT_EQ(run_twice.exit_code, 2) << run_twice.output;
  EXPECT_NE(
      run_twice.output.find("'pipeline.identify.logs': the same bytes as pipeline.identify.logs"),
      std::string::npos)
      << run_twice.output;
  EXPECT_FALSE(fs::exists(d / "run_out" / "identify"));
}

// --- class 3: degenerate durations, periods and steps --------------------------------------

TEST(FailClosedTimeGridTest, DegenerateNumbersAreExitTwoNamingTheKeyOrFlag) {
  const fs::path d = FreshDirectory("grid");
  Write(d / "tiny_period.yaml", Replace(ReadAll(kSinusoid), "output_period: 0.001", "output_period: 5e-324"));
  Write(d / "fine_period.yaml", Replace(ReadAll(kSinusoid), "output_period: 0.001", "output_period: 1e-12"));
  Write(d / "slow.yaml", TinyProblem("  sample_time: 5\n", 2.0));
  const std::string sim = "simulate --plant " + kArm + " --gains " + kTable2 + " --out " + Q(d / "o");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {sim + " --scenario " + kSinusoid + " --mode sampled --sample-time nan", "--sample-time"},
      {sim + " --scenario " + kSinusoid + " --mode sampled --sample-time 1e-300", "NINATUNE_MAX_STEPS"},
      {sim + " --scenario " + kSinusoid + " --mode sampled --sample-time 100", "shorter than the 10 s"},
      {sim + " --scenario " + kSinusoid + " --integrator rk4 --rk4-step 1e-300", "'--rk4-step'"},
      {sim + " --scenario " + kSinusoid + " --budget nan", "--budget"},
      {sim + " --scenario " + kSinusoid + " --rtol inf", "--rtol"},
      {sim + " --scenario " + Q(d / "tiny_period.yaml"), "'scenario.output_period'"},
      {sim + " --scenario " + Q(d / "fine_period.yaml"), "NINATUNE_MAX_SAMPLES"},
      {"tune --problem " + Q(d / "slow.yaml") + " --out " + Q(d / "g.yaml"), "'tuning.sample_time'"},
      {"verify --plant " + kRigPlant + " --gains " + kRigTuned + " --sample-time 50",
       "shorter than the 20 s"},
      {"verify --plant " + kRigPlant + " --gains " + kRigTuned + " --samples 1000000000",
       "NINATUNE_MAX_MC_SAMPLES"},
      {"identify --model rig --log " + SourcePath("configs/examples/rig_2kg_estimation.csv") +
           " --out " + Q(d / "p.yaml") + " --cutoff-hz nan", "--cutoff-hz"},
      {"identify --model rig --log " + SourcePath("configs/examples/rig_2kg_estimation.csv") +
           " --out " + Q(d / "p.yaml") + " --min-fit-percent nan", "--min-fit-percent"},
      // CLI11 read -1 and 2^64 as the seed 2^64 - 1 and ran on with it.
      {"tune --problem " + Q(d / "slow.yaml") + " --out " + Q(d / "g.yaml") + " --seed -1", "--seed"},
      {"tune --problem " + Q(d / "slow.yaml") + " --out " + Q(d / "g.yaml") +
           " --seed 18446744073709551616", "expected a whole number in [0, 18446744073709551615]"},
      {"verify --plant " + kRigPlant + " --gains " + kRigTuned + " --samples 2 --seed -5", "--seed"},
      {"synth-log --plant " + kRigPlant + " --excitation " +
           SourcePath("configs/excitation/chirp_validation.yaml") + " --out " + Q(d / "log.csv") +
           " --seed 1e3", "--seed"},
      // libgomp crashed (SIGSEGV) on this one.
      {"verify --plant " + kRigPlant + " --gains " + kRigTuned + " --threads 100000",
       "expected at most 1024 threads"},
  };
  for (const auto& [arguments, key] : cases) {
    const auto r = RunNinatune(arguments);
    EXPECT_EQ(r.exit_code, 2) << arguments << "\n" << r.output;
    EXPECT_NE(r.output.find(key), std::string::npos) << arguments << "\n" << r.output;
    EXPECT_EQ(r.output.find("status ok"), std::string::npos) << arguments;
  }
  EXPECT_FALSE(fs::exists(d / "o"));
  EXPECT_FALSE(fs::exists(d / "g.yaml"));
  EXPECT_FALSE(fs::exists(d / "p.yaml"));
  EXPECT_FALSE(fs::exists(d / "log.csv"));
}

// --- class 4: limits before allocating; pipes read to the end ------------------------------

TEST(FailClosedLimitTest, YamlAliasBombIsRejectedQuicklyNamingTheLimit) {
  const fs::path d = FreshDirectory("bomb");
  std::string bomb = "a0: &a0 [x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i <= 9; ++i) {
    const std::string p = "*a" + std::to_string(i - 1);
    bomb += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [" + p;
    for (int k = 0; k < 8; ++k) bomb += "," + p;
    bomb += "]\n";
  }
  ASSERT_LT(bomb.size(), 600u);
  Write(d / "bomb.yaml", bomb);
  // 9^10 nodes once expanded; `timeout` turns a hang into a failure instead of a stuck suite.
  const auto r = RunCommand("timeout 20 " + std::string(NINATUNE_BINARY) + " simulate --plant " +
                            Q(d / "bomb.yaml") + " --gains " + kTable2 + " --scenario " +
                            kSinusoid + " --out " + Q(d / "o"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("NINATUNE_MAX_YAML_NODES"), std::string::npos) << r.output;
}

TEST(FailClosedLimitTest, FileSizeLimitsAreCheckedBeforeReadingAndNameTheVariable) {
  const fs::path d = FreshDirectory("size");
  Write(d / "big.yaml", "# " + std::string(5 << 20, 'x') + "\nplant: 1\n");
  auto r = RunNinatune("simulate --plant " + Q(d / "big.yaml") + " --gains " + kTable2 +
                       " --scenario " + kSinusoid + " --out " + Q(d / "o"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("NINATUNE_MAX_YAML_MB"), std::string::npos) << r.output;
  Write(d / "log.csv", std::string(3 << 20, '#'));
  r = RunCommand("NINATUNE_MAX_INPUT_MB=2 " + std::string(NINATUNE_BINARY) + " identify --log " +
                 Q(d / "log.csv") + " --out " + Q(d / "p.yaml"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("the limit is 2 MiB (set NINATUNE_MAX_INPUT_MB"), std::string::npos)
      << r.output;
  // A pipe has no size: it is read to its end (and bounded the same way).
  r = RunCommand("cat " + kRigTuned + " | " + std::string(NINATUNE_BINARY) +
                 " export --gains /dev/stdin --format json --out " + Q(d / "g.json"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(ReadAll(d / "g.json").find("\"load_1\""), std::string::npos);
  r = RunCommand("head -c 3000000 /dev/zero | NINATUNE_MAX_YAML_MB=1 " + std::string(NINATUNE_BINARY) +
                 " export --gains /dev/stdin --format json --out " + Q(d / "z.json"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("more than 1048576 bytes"), std::string::npos) << r.output;
}

TEST(FailClosedLimitTest, StepAndWorkLimitsAreCheckedBeforeAnyWorkNamingTheLimit) {
  const fs::path d = FreshDirectory("work_limits");
  const auto excitation = [&](const std::string& name, const std::string& body) {
    Write(d / name, "excitation:\n" + body);
    return "synth-log --plant " + kRigPlant + " --excitation " + Q(d / name) + " --out " + Q(d / "log.csv");
  };
  const std::string sim = "simulate --plant " + kArm + " --gains " + kTable2 + " --scenario " +
                          kSinusoid + " --out " + Q(d / "o");
  const std::vector<std::pair<std::string, std::string>> cases = {
      // 2e6 samples (within the sample limit) at 1000 RK4 substeps each: 2e9 steps.
      {excitation("substeps.yaml", "  duration: 2000\n  sample_time: 0.001\n  substeps: 1000\n"),
       "'excitation.substeps': the RK4 substep (sample_time / substeps) 1e-06 s over 2000 s gives "
       "2e+09 steps; the limit is 100000000 steps"},
      // 1e5 samples times 10,000 tones, twice: 2e9 sines.
      {excitation("tones.yaml", "  duration: 100\n  signal: {type: multisine, amplitude: 0.3, f_min: 0.2, "
                                "f_max: 15, num_tones: 10000}\n"),
       "'excitation.signal.num_tones': 10000 tones over 1e+05 samples are 2e+09 sine evaluations"},
      // A 1 s encoder delay at 1e-7 s substeps kept 1e7 plant states (the whole run, before).
      {excitation("delay.yaml", "  duration: 5\n  sample_time: 0.00001\n  substeps: 100\n"
                                "  sensors: {q_load_delay: 1.0}\n"),
       "'excitation.sensors.q_load_delay': an encoder delay of 1 s at RK4 substeps of 1e-07 s keeps 1e+07 "
       "plant states; the limit is 2000000 samples"},
      {sim + " --max-steps 1000000000", "'--max-steps': expected at most 100000000 steps"},
      // Sampled mode restarts the plant integrator at every sample: 1e7 samples cannot fit 2e6 steps.
      {sim + " --mode sampled --sample-time 1e-6",
       "'--sample-time': sampled mode restarts the plant integrator at each of the 1e+07 samples"},
  };
  for (const auto& [arguments, message] : cases) {
    const auto r = RunCommand("timeout 20 " + std::string(NINATUNE_BINARY) + " " + arguments);
    EXPECT_EQ(r.exit_code, 2) << arguments << "\n" << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << arguments << "\n" << r.output;
  }
  EXPECT_FALSE(fs::exists(d / "log.csv"));
  EXPECT_FALSE(fs::exists(d / "o"));
  // A compare config may not lift the CVODE limit past NINATUNE_MAX_STEPS either.
  Write(d / "compare.yaml", "compare:\n  name: c\n  plant: " + kArm + "\n  scenario: " + kSinusoid +
                                "\n  integrator: {kind: cvode, max_steps: 2000000000}\n  controllers:\n"
                                "    - {name: nina, gains: " + kTable2 + "}\n");
  const auto r = RunNinatune("compare --config " + Q(d / "compare.yaml") + " --out " + Q(d / "c") + " --no-figures");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("compare.yaml:5: 'compare.integrator.max_steps': expected at most 100000000 steps"),
            std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(d / "c"));
}

TEST(FailClosedLimitTest, ARunThatReachesTheCvodeStepLimitIsExitOneNamingTheFlag) {
  const fs::path d = FreshDirectory("cvode_limit");
  const auto r = RunNinatune("simulate --plant " + kArm + " --gains " + kTable2 + " --scenario " + kSinusoid +
                             " --out " + Q(d / "o") + " --max-steps 200");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("status solver_failed"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("the integrator step limit of the run, --max-steps 200"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("status ok"), std::string::npos) << r.output;
}

// A fixed-step RK4 too coarse for the experiment's closed loop grows without bound: synth-log
// wrote logs of NaN (a stiff excitation controller) or of 1e290 rad (a huge unmodelled
// friction) and exited 0. Now it is exit 1, naming the cause, and nothing is written.
TEST(FailClosedLimitTest, ASynthLogWhoseSimulationDivergesIsExitOneAndWritesNoLog) {
  const fs::path d = FreshDirectory("synth_diverges");
  const std::map<std::string, std::string> excitations = {
      {"stiff_controller", "excitation:\n  duration: 2.0\n  controller: {kp: 1.0e9, kd: 0.05}\n"},
      {"huge_friction", "excitation:\n  duration: 2.0\n  unmodelled: {load_coulomb: 1.0e300}\n"}};
  for (const auto& [name, text] : excitations) {
    const fs::path spec = d / (name + ".yaml");
    std::ofstream(spec) << text;
    const auto r = RunNinatune("synth-log --plant " + kRigPlant + " --excitation " + Q(spec) +
                               " --out " + Q(d / (name + ".csv")));
    EXPECT_EQ(r.exit_code, 1) << name << ": " << r.output;
    EXPECT_NE(r.output.find(name + ".yaml: the experiment's simulation diverged by t = "), std::string::npos)
        << name << ": " << r.output;
    EXPECT_NE(r.output.find("raise excitation.substeps"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(d / (name + ".csv"))) << name;
  }
}

// --- class 5: write errors -------------------------------------------------------------------

TEST(FailClosedWriteTest, HistoryToDevFullIsExitOneAndNothingClaimsItWasWritten) {
  const fs::path d = FreshDirectory("full");
  Write(d / "p.yaml", TinyProblem());
  const auto r = RunNinatune("tune --problem " + Q(d / "p.yaml") + " --out " + Q(d / "g.yaml") +
                             " --history /dev/full --quiet");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("/dev/full: cannot write the tuning history"), std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("wrote"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(d / "g.yaml"));
}

}  // namespace
}  // namespace ninatune
