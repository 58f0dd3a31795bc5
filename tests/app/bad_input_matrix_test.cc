// The bad-input matrix (tests/BAD_INPUTS.md) through the real CLI: every row not covered
// elsewhere gets exit code 2, one message naming the file, the line or row, and the key or
// column, no stack trace, and no output file (the output locations: bad_output_location_test.cc). Rows for defects that must be *accepted*
// (a byte-order mark, CRLF line ends, reordered columns) check that the input loads.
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

#include "src/io/plant_file.h"
#include "tests/app/bad_input_helpers.h"
#include "tests/app/cli_runner.h"

namespace ninatune::testing {
namespace {

namespace fs = std::filesystem;

// The first `rows` lines of the shipped 2 kg validation log (4 comment lines, the header on
// line 5, data from line 6), each line passed through `edit(line_number, line)`.
template <typename Edit>
std::string RigLog(int rows, Edit edit) {
  std::istringstream in(ReadSource("configs/examples/rig_2kg_validation.csv"));
  std::string line, out;
  for (int n = 1; n <= rows && std::getline(in, line); ++n) out += edit(n, line) + "\n";
  return out;
}
std::string RigLog(int rows) {
  return RigLog(rows, [](int, const std::string& l) { return l; });
}

// A shipped YAML config with its relative "../" paths made absolute, so it can live in a
// scratch directory.
std::string Config(const std::string& relative) {
  std::string text = ReadSource(relative);
  const std::string configs = SourcePath("configs") + "/";
  for (std::size_t at = text.find("../"); at != std::string::npos; at = text.find("../", at)) {
    text.replace(at, 3, configs);
    at += configs.size();
  }
  return text;
}

CliResult Identify(const fs::path& dir, const std::string& log, const std::string& extra = "") {
  return RunNinatune("identify --model rig --method equation_error --log " + log + " --out " +
                     (dir / "plant.yaml").string() + " " + extra);
}

// --- rig log ---------------------------------------------------------------------------------

TEST(BadInputRigLogTest, ByteOrderMarkCrlfAndReorderedColumnsAreAccepted) {
  const fs::path dir = FreshDirectory("bad_log_accepted");
  const std::string bom = Write(dir / "bom.csv", "\xEF\xBB\xBF" + RigLog(300));
  EXPECT_EQ(Identify(dir, bom).exit_code, 0);
  fs::remove(dir / "plant.yaml");
  const std::string crlf =
      Write(dir / "crlf.csv", RigLog(300, [](int, const std::string& l) { return l + "\r"; }));
  EXPECT_EQ(Identify(dir, crlf).exit_code, 0);
  fs::remove(dir / "plant.yaml");
  // Swap q_load and q_motor in the header and in every row: columns are found by name.
  const std::string reordered = Write(dir / "reordered.csv", RigLog(300, [](int n, const std::string& l) {
    if (n < 5) return l;
    std::vector<std::string> cells;
    std::istringstream row(l);
    for (std::string c; std::getline(row, c, ',');) cells.push_back(c);
    std::swap(cells[1], cells[2]);
    std::string out;
    for (const std::string& c : cells) out += (out.empty() ? "" : ",") + c;
    return out;
  }));
  const CliResult r = Identify(dir, reordered);
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

TEST(BadInputRigLogTest, OtherDelimitersAreNamedAtTheHeader) {
  const fs::path dir = FreshDirectory("bad_log_delimiters");
  auto swap_commas = [](char with) {
    return [with](int, std::string l) {
      for (char& c : l) if (c == ',') c = with;
      return l;
    };
  };
  ExpectExit2(Identify(dir, Write(dir / "semi.csv", RigLog(300, swap_commas(';')))),
              {"semi.csv:5:", "semicolons", "comma-separated"}, dir / "plant.yaml");
  ExpectExit2(Identify(dir, Write(dir / "tab.csv", RigLog(300, swap_commas('\t')))),
              {"tab.csv:5:", "tabs"}, dir / "plant.yaml");
}

TEST(BadInputRigLogTest, EmptyMissingDirectoryAndTruncatedFiles) {
  const fs::path dir = FreshDirectory("bad_log_files");
  ExpectExit2(Identify(dir, Write(dir / "empty.csv", "")), {"empty.csv", "empty"}, dir / "plant.yaml");
  ExpectExit2(Identify(dir, (dir / "absent.csv").string()), {"absent.csv", "does not exist"},
              dir / "plant.yaml");
  fs::create_directories(dir / "folder.csv");
  ExpectExit2(Identify(dir, (dir / "folder.csv").string()), {"folder.csv", "directory"},
              dir / "plant.yaml");
  // Cut in the middle of row 300 (the last line has 2 of its 5 cells).
  std::string text = RigLog(300);
  text.resize(text.size() - 1);
  text.resize(text.rfind('\n') + 1);
  std::string last = RigLog(300).substr(text.size());
  text += last.substr(0, last.find(',', last.find(',') + 1));
  ExpectExit2(Identify(dir, Write(dir / "cut.csv", text)), {"cut.csv:300:", "expected 5"},
              dir / "plant.yaml");
}

TEST(BadInputRigLogTest, BadCellsNameTheRowAndColumn) {
  const fs::path dir = FreshDirectory("bad_log_cells");
  auto cell = [](int row, int column, const std::string& value) {
    return [=](int n, const std::string& l) {
      if (n != row) return l;
      std::vector<std::string> cells;
      std::istringstream in(l);
      for (std::string c; std::getline(in, c, ',');) cells.push_back(c);
      cells[static_cast<std::size_t>(column)] = value;
      std::string out;
      for (const std::string& c : cells) out += (out.empty() ? "" : ",") + c;
      return out;
    };
  };
  const fs::path out = dir / "plant.yaml";
  ExpectExit2(Identify(dir, Write(dir / "inf.csv", RigLog(300, cell(200, 1, "inf")))),
              {"inf.csv:200:", "q_load", "finite"}, out);
  ExpectExit2(Identify(dir, Write(dir / "negnan.csv", RigLog(300, cell(210, 3, "-nan")))),
              {"negnan.csv:210:", "tau_motor"}, out);
  ExpectExit2(Identify(dir, Write(dir / "huge.csv", RigLog(300, cell(200, 2, "1e308")))),
              {"huge.csv:200:", "q_motor", "plausible range"}, out);
  ExpectExit2(Identify(dir, Write(dir / "overflow.csv", RigLog(300, cell(201, 2, "1e999")))),
              {"overflow.csv:201:", "q_motor"}, out);
  ExpectExit2(Identify(dir, Write(dir / "text.csv", RigLog(300, cell(100, 1, "abc")))),
              {"text.csv:100:", "q_load", "abc"}, out);
  ExpectExit2(Identify(dir, Write(dir / "blank.csv", RigLog(300, cell(101, 4, "")))),
              {"blank.csv:101:", "tau_load"}, out);
  ExpectExit2(Identify(dir, Write(dir / "comma.csv", RigLog(300, cell(102, 1, "0,5")))),
              {"comma.csv:102:", "expected 5"}, out);
}

TEST(BadInputRigLogTest, HeaderAndTimeDefects) {
  const fs::path dir = FreshDirectory("bad_log_header");
  const fs::path out = dir / "plant.yaml";
  auto header = [](const std::string& h) {
    return [h](int n, const std::string& l) { return n == 5 ? h : l; };
  };
  ExpectExit2(Identify(dir, Write(dir / "nomotor.csv", RigLog(300, header("t,q_load,q_mot,tau_motor,tau_load")))),
              {"nomotor.csv", "q_motor", "missing"}, out);
  ExpectExit2(Identify(dir, Write(dir / "dup.csv", RigLog(300, header("t,q_load,q_load,tau_motor,tau_load")))),
              {"dup.csv:5:", "q_load", "duplicate column"}, out);
  ExpectExit2(Identify(dir, Write(dir / "gap.csv", RigLog(300, header("t,q_load,,tau_motor,tau_load")))),
              {"gap.csv:5:", "empty column name"}, out);
  // Row 100 repeats the time stamp of row 99.
  std::string prev;
  const std::string repeated = RigLog(300, [&prev](int n, const std::string& l) {
    std::string r = l;
    if (n == 100) r = prev.substr(0, prev.find(',')) + l.substr(l.find(','));
    prev = l;
    return r;
  });
  ExpectExit2(Identify(dir, Write(dir / "repeat.csv", repeated)), {"repeat.csv:100:", "'t'", "increase strictly"}, out);
  ExpectExit2(Identify(dir, Write(dir / "short.csv", RigLog(40))), {"short.csv", "at least 50"}, out);
}

// --- experiment spec -------------------------------------------------------------------------

TEST(BadInputSpecTest, SpecDefectsNameFileLineAndKey) {
  const fs::path dir = FreshDirectory("bad_spec");
  const fs::path out = dir / "plant.yaml";
  const std::string log = Write(dir / "log.csv", RigLog(300));
  auto spec = [&](const std::string& name, const std::string& body) {
    return Identify(dir, log, "--spec " + Write(dir / name, "identification:\n  model: rig\n" + body));
  };
  ExpectExit2(spec("unknown.yaml", "  colour: red\n"), {"unknown.yaml:3:", "colour"}, out);
  ExpectExit2(spec("type.yaml", "  columns:\n    tau_motor: {column: tau_motor, scale: big}\n"),
              {"type.yaml:4:", "scale"}, out);
  ExpectExit2(spec("dupkey.yaml", "  max_jitter: 0.1\n  max_jitter: 0.2\n"),
              {"dupkey.yaml:4:", "max_jitter"}, out);
  ExpectExit2(spec("column.yaml", "  columns:\n    q_motor: {column: encoder_2}\n"),
              // Open (BAD_INPUTS.md): named at the log, not at the spec's line.
              {"log.csv", "encoder_2", "q_motor", "identification.columns"}, out);
  // Unit/scale mismatch: a column in mN m mapped with scale 1000 instead of 0.001.
  ExpectExit2(spec("scale.yaml", "  columns:\n    tau_motor: {column: tau_motor, scale: 1.0e6}\n"),
              {"log.csv:", "tau_motor", "plausible range"}, out);
  ExpectExit2(spec("range.yaml", "  ranges: {q_load: [10, -10]}\n"), {"range.yaml:3:", "q_load"}, out);
  ExpectExit2(spec("inf.yaml", "  max_jitter: .inf\n"), {"inf.yaml:3:", "max_jitter"}, out);
  ExpectExit2(Identify(dir, log, "--spec " + Write(dir / "empty.yaml", "")), {"empty.yaml"}, out);
  ExpectExit2(spec("bounds.yaml", "  parameters: {k_s: {lower: 5000, upper: 100}}\n"),
              {"bounds.yaml:3:", "identification.parameters.k_s", "lower < upper"}, out);
  ExpectExit2(spec("fixed.yaml", "  parameters: {J_load: {fixed: true}}\n"),
              {"fixed.yaml:3:", "identification.parameters.J_load", "initial"}, out);
  ExpectExit2(spec("scale0.yaml", "  columns:\n    tau_motor: {column: tau_motor, scale: 0}\n"),
              {"scale0.yaml:4:", "identification.columns.tau_motor.scale", "non-zero"}, out);
  ExpectExit2(spec("param.yaml", "  parameters: {J_lod: {initial: 1}}\n"),
              {"param.yaml:3:", "J_lod", "J_load"}, out);
  ExpectExit2(spec("signal.yaml", "  columns:\n    torque: {column: tau_motor}\n"),
              {"signal.yaml:4:", "torque", "tau_motor"}, out);
  ExpectExit2(spec("gear.yaml", "  constants: {gear_ratio: -50}\n"),
              {"gear.yaml:3:", "identification.constants.gear_ratio", "> 0"}, out);
  ExpectExit2(spec("conflict.yaml", "  constants: {gear_ratio: 100}\n"),
              {"conflict.yaml", "gear_ratio", "conflicts", "log.csv"}, out);
  ExpectExit2(spec("order.yaml", "  preprocessing: {order: 0}\n"),
              {"order.yaml:3:", "identification.preprocessing.order"}, out);
  ExpectExit2(spec("trim.yaml", "  preprocessing: {trim_start: 100}\n"),
              {"log.csv", "identification.preprocessing", "at least 50"}, out);
  ExpectExit2(Identify(dir, log, "--spec " + Write(dir / "model.yaml", "identification:\n  model: rigid_axis\n")),
              {"model.yaml:2:", "identification.model", "rigid_axis"}, out);
  ExpectExit2(spec("negative.yaml", "  parameters: {J_load: {initial: -1}}\n"),
              {"negative.yaml:3:", "'identification.parameters.J_load.initial'", "> 0", "found -1"}, out);
  ExpectExit2(spec("zero_bound.yaml", "  parameters:\n    k_s:\n      lower: 0\n"),
              {"zero_bound.yaml:5:", "'identification.parameters.k_s.lower'", "> 0", "found 0"}, out);
  ExpectExit2(spec("negative_friction.yaml", "  parameters: {b_motor: {initial: -1e-4, fixed: true}}\n"),
              {"negative_friction.yaml:3:", "'identification.parameters.b_motor.initial'", ">= 0"}, out);
  ExpectExit2(spec("outside.yaml", "  parameters: {k_s: {initial: 50, lower: 100, upper: 5000}}\n"),
              {"outside.yaml:3:", "'identification.parameters.k_s.initial'", "within [lower, upper] = [100, 5000]"},
              out);
}

// --- plant, gains, scenario (simulate) -------------------------------------------------------

CliResult Simulate(const std::string& plant, const std::string& gains, const std::string& scenario,
                   const fs::path& out) {
  return RunNinatune("simulate --plant " + plant + " --gains " + gains + " --scenario " + scenario +
                     " --out " + out.string());
}

TEST(BadInputYamlTest, PlantGainsAndScenarioDefectsExitTwoBeforeSimulating) {
  const fs::path dir = FreshDirectory("bad_yaml");
  const fs::path out = dir / "out";
  const std::string plant = SourcePath("configs/plants/two_link_table1.yaml");
  const std::string gains = SourcePath("configs/gains/two_link_table2.yaml");
  const std::string scenario = SourcePath("configs/scenarios/section6_sinusoid.yaml");
  const std::string plant_text = ReadSource("configs/plants/two_link_table1.yaml");
  ExpectExit2(Simulate(Write(dir / "tabs.yaml", Replace(plant_text, "  model:", "\tmodel:")), gains,
                       scenario, out),
              {"tabs.yaml:6:", "YAML syntax error"}, out);
  ExpectExit2(Simulate(Write(dir / "huge.yaml", Replace(plant_text, "m_1: 6.0", "m_1: 1e999")), gains,
                       scenario, out),
              {"huge.yaml:9:", "'plant.parameters.m_1'", "finite"}, out);
  ExpectExit2(Simulate(Write(dir / "quoted.yaml", Replace(plant_text, "m_1: 6.0", "m_1: '6.0'")), gains,
                       scenario, out),
              {"quoted.yaml:9:", "'plant.parameters.m_1'", "quoted string"}, out);
  ExpectExit2(Simulate(Write(dir / "empty.yaml", ""), gains, scenario, out), {"empty.yaml", "empty"}, out);
  fs::create_directories(dir / "folder.yaml");
  ExpectExit2(Simulate((dir / "folder.yaml").string(), gains, scenario, out),
              {"folder.yaml", "directory"}, out);
  const std::string gains_text = ReadSource("configs/gains/two_link_table2.yaml");
  ExpectExit2(Simulate(plant, Write(dir / "g_unknown.yaml", Replace(gains_text, "  type: nina", "  type: nina\n  colour: red")),
                       scenario, out),
              {"g_unknown.yaml:12:", "'controller.colour'", "unknown key"}, out);
  ExpectExit2(Simulate(plant, Write(dir / "g_type.yaml", Replace(gains_text, "  type: nina", "  type: [nina]")),
                       scenario, out),
              {"g_type.yaml:11:", "'controller.type'", "a list of 1 entry"}, out);
  const std::string scenario_text = ReadSource("configs/scenarios/section6_sinusoid.yaml");
  ExpectExit2(Simulate(plant, gains, Write(dir / "s_negative.yaml", Replace(scenario_text, "duration: 10.0", "duration: -1")),
                       out),
              {"s_negative.yaml:10:", "'scenario.duration'", "> 0"}, out);
  ExpectExit2(Simulate(plant, gains, Write(dir / "s_dup.yaml", Replace(scenario_text, "  duration: 10.0", "  duration: 10.0\n  duration: 2.0")),
                       out),
              {"s_dup.yaml:11:", "'scenario.duration'", "duplicate key"}, out);
  ExpectExit2(Simulate(plant, gains, Write(dir / "s_nan.yaml", Replace(scenario_text, "angular_frequency: 2.0, phase: 0.0", "angular_frequency: .nan, phase: 0.0")),
                       out),
              {"s_nan.yaml:16:", "'scenario.reference[0].angular_frequency'", "finite"}, out);
}

TEST(BadInputYamlTest, ByteOrderMarkAndCrlfPlantFilesLoad) {
  const std::string text = ReadSource("configs/plants/two_link_table1.yaml");
  std::string crlf;
  for (const char c : text) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  const io::PlantFile plain = io::ParsePlantFile(text, "plain.yaml");
  EXPECT_EQ(io::FormatPlantFile(io::ParsePlantFile("\xEF\xBB\xBF" + text, "bom.yaml")),
            io::FormatPlantFile(plain));
  EXPECT_EQ(io::FormatPlantFile(io::ParsePlantFile(crlf, "crlf.yaml")), io::FormatPlantFile(plain));
}

// --- tuning problem (tune) and compare config (compare) -----------------------------------

TEST(BadInputProblemTest, ProblemAndCompareDefectsExitTwo) {
  const fs::path dir = FreshDirectory("bad_problem");
  const std::string problem = Config("configs/tune/two_link.yaml");
  const fs::path gains_out = dir / "tuned.yaml";
  auto tune = [&](const std::string& name, const std::string& text) {
    return RunNinatune("tune --quiet --problem " + Write(dir / name, text) + " --out " + gains_out.string());
  };
  // A file named inside the problem: the problem's line and key, and the resolved path.
  ExpectExit2(tune("p_missing_plant.yaml", Replace(problem, "two_link_table1.yaml", "no_such_plant.yaml")),
              {"p_missing_plant.yaml:16:", "'tuning.plant'",
               "the file " + SourcePath("configs/plants/no_such_plant.yaml") + " does not exist"},
              gains_out);
  ExpectExit2(tune("p_missing_gains.yaml", Replace(problem, "two_link_table2.yaml", "no_such_gains.yaml")),
              {"p_missing_gains.yaml:17:", "'tuning.start_gains'",
               "the file " + SourcePath("configs/gains/no_such_gains.yaml") + " does not exist"},
              gains_out);
  ExpectExit2(tune("p_missing_scenario.yaml",
                   Replace(problem, "section6_step_impulse.yaml", "no_such_scenario.yaml")),
              {"p_missing_scenario.yaml:40:", "'tuning.scenarios[5].file'",
               "the file " + SourcePath("configs/scenarios/no_such_scenario.yaml") + " does not exist"},
              gains_out);
  ExpectExit2(tune("p_missing_scenario_plant.yaml",
                   Replace(problem, "name: step_impulse,",
                           "name: step_impulse, plant: sub/../plants/heavy.yaml,")),
              {"p_missing_scenario_plant.yaml:40:", "'tuning.scenarios[5].plant'",
               "the file " + (dir / "plants/heavy.yaml").string() + " does not exist"},
              gains_out);
  fs::create_directories(dir / "plant_folder.yaml");
  ExpectExit2(tune("p_plant_directory.yaml",
                   Replace(problem, SourcePath("configs/plants/two_link_table1.yaml"),
                           (dir / "plant_folder.yaml").string())),
              {"p_plant_directory.yaml:16:", "'tuning.plant'", "is a directory"}, gains_out);
  ExpectExit2(tune("p_type.yaml", Replace(problem, "max_evals: 120", "max_evals: many")),
              {"p_type.yaml:51:", "'tuning.search.max_evals'", "integer"}, gains_out);
  ExpectExit2(tune("p_empty.yaml", ""), {"p_empty.yaml", "empty"}, gains_out);

  const std::string compare = Config("configs/paper/section6.yaml");
  const fs::path compare_out = dir / "compare_out";
  auto run_compare = [&](const std::string& name, const std::string& text) {
    return RunNinatune("compare --no-figures --config " + Write(dir / name, text) + " --out " +
                       compare_out.string());
  };
  ExpectExit2(run_compare("c_mode.yaml", Replace(compare, "mode: continuous", "mode: discrete")),
              {"c_mode.yaml:12:", "'compare.mode'", "discrete"}, compare_out);
  ExpectExit2(run_compare("c_step.yaml", Replace(compare, "rk4_step: 4.0e-6", "rk4_step: -4.0e-6")),
              {"c_step.yaml:13:", "'compare.integrator.rk4_step'", "> 0"}, compare_out);
  ExpectExit2(run_compare("c_gains.yaml", Replace(compare, "two_link_ftsmc.yaml", "missing_gains.yaml")),
              {"c_gains.yaml:16:", "'compare.controllers[1].gains'",
               "the file " + SourcePath("configs/gains/missing_gains.yaml") + " does not exist"},
              compare_out);
  ExpectExit2(run_compare("c_plant.yaml", Replace(compare, "two_link_table1.yaml", "missing_plant.yaml")),
              {"c_plant.yaml:10:", "'compare.plant'",
               "the file " + SourcePath("configs/plants/missing_plant.yaml") + " does not exist"},
              compare_out);
  ExpectExit2(run_compare("c_scenario.yaml",
                          Replace(compare, SourcePath("configs/scenarios/section6_sinusoid.yaml"),
                                  "scenarios/sinusoid.yaml")),
              {"c_scenario.yaml:11:", "'compare.scenario'",
               "the file " + (dir / "scenarios/sinusoid.yaml").string() + " does not exist"},
              compare_out);
}

// --- pipeline file (run) ----------------------------------------------------------------------

// A valid pipeline file (the shape of configs/pipeline/rig_quick.yaml) with absolute paths:
//  1 pipeline:             5     validate: [LOG]        9   verify: {}
//  2   identify:           6   tune:                   10   export:
//  3     model: rig        7     problem: PROBLEM      11     formats: [yaml, json]
//  4     logs: [LOG]       8     max_evals: 6
std::string PipelineText() {
  const std::string log = SourcePath("configs/examples/rig_2kg_validation.csv");
  const std::string problem = SourcePath("configs/pipeline/rig_tune_quick.yaml");
  return "pipeline:\n  identify:\n    model: rig\n    logs: [" + log + "]\n    validate: [" + log +
         "]\n  tune:\n    problem: " + problem + "\n    max_evals: 6\n  verify: {}\n  export:\n"
         "    formats: [yaml, json]\n";
}

TEST(BadInputPipelineTest, FilesNamedInThePipelineAreCheckedAtTheirLine) {
  const fs::path dir = FreshDirectory("bad_pipeline_files");
  const fs::path out = dir / "out";
  const std::string text = PipelineText();
  const std::string log = SourcePath("configs/examples/rig_2kg_validation.csv");
  const std::string problem = SourcePath("configs/pipeline/rig_tune_quick.yaml");
  auto run = [&](const std::string& name, const std::string& body) {
    return RunNinatune("run " + Write(dir / name, body) + " --out " + out.string());
  };
  ExpectExit2(run("log.yaml", Replace(text, "logs: [" + log, "logs: [logs/est.csv")),
              {"log.yaml:4:", "'pipeline.identify.logs[0]'",
               "the file " + (dir / "logs/est.csv").string() + " does not exist"},
              out);
  ExpectExit2(run("second_log.yaml", Replace(text, "logs: [" + log, "logs: [" + log + ", ../absent.csv")),
              {"second_log.yaml:4:", "'pipeline.identify.logs[1]'",
               "the file " + (dir.parent_path() / "absent.csv").string() + " does not exist"},
              out);
  ExpectExit2(run("validate.yaml", Replace(text, "validate: [" + log, "validate: [held_out.csv")),
              {"validate.yaml:5:", "'pipeline.identify.validate[0]'", "held_out.csv does not exist"}, out);
  ExpectExit2(run("spec.yaml", Replace(text, "    model: rig\n", "    model: rig\n    spec: spec/rig.yaml\n")),
              {"spec.yaml:4:", "'pipeline.identify.spec'", (dir / "spec/rig.yaml").string() + " does not exist"},
              out);
  ExpectExit2(run("problem.yaml", Replace(text, "problem: " + problem, "problem: ./tune.yaml")),
              {"problem.yaml:7:", "'pipeline.tune.problem'", (dir / "tune.yaml").string() + " does not exist"},
              out);
  ExpectExit2(run("verify.yaml", Replace(text, "verify: {}", "verify: {problem: verify_set.yaml}")),
              {"verify.yaml:9:", "'pipeline.verify.problem'", "verify_set.yaml does not exist"}, out);
  fs::create_directories(dir / "logs.csv");
  ExpectExit2(run("folder.yaml", Replace(text, "logs: [" + log, "logs: [logs.csv")),
              {"folder.yaml:4:", "'pipeline.identify.logs[0]'", (dir / "logs.csv").string() + " is a directory"},
              out);
  // The pipeline file itself: missing, a directory, empty.
  ExpectExit2(RunNinatune("run " + (dir / "absent.yaml").string() + " --out " + out.string()),
              {"absent.yaml", "does not exist"}, out);
  fs::create_directories(dir / "pipeline_folder.yaml");
  ExpectExit2(RunNinatune("run " + (dir / "pipeline_folder.yaml").string() + " --out " + out.string()),
              {"pipeline_folder.yaml", "is a directory"}, out);
  ExpectExit2(run("empty.yaml", "# nothing here\n"), {"empty.yaml", "empty"}, out);
}

TEST(BadInputPipelineTest, KeysTypesAndValuesNameTheLine) {
  const fs::path dir = FreshDirectory("bad_pipeline_keys");
  const fs::path out = dir / "out";
  const std::string text = PipelineText();
  auto run = [&](const std::string& name, const std::string& body) {
    return RunNinatune("run " + Write(dir / name, body) + " --out " + out.string());
  };
  // Unknown keys, at the top and inside a stage, listing the allowed ones.
  ExpectExit2(run("top.yaml", "pipelines:\n" + text.substr(text.find('\n') + 1)),
              {"top.yaml:1:", "'pipelines'", "unknown key 'pipelines'", "allowed keys here: pipeline"}, out);
  ExpectExit2(run("stage.yaml", Replace(text, "  verify: {}", "  verfy: {}")),
              {"stage.yaml:9:", "'pipeline.verfy'", "unknown key 'verfy'", "identify, tune, verify, export"}, out);
  ExpectExit2(run("inner.yaml", Replace(text, "max_evals: 6", "max_eval: 6")),
              {"inner.yaml:8:", "'pipeline.tune.max_eval'", "unknown key", "max_evals"}, out);
  // Missing required keys: a stage, the logs, the problem.
  ExpectExit2(run("no_tune.yaml", text.substr(0, text.find("  tune:")) + "  verify: {}\n"),
              {"no_tune.yaml:1:", "'pipeline.tune'", "missing required key"}, out);
  ExpectExit2(run("no_logs.yaml",
                  Replace(text, "    logs: [" + SourcePath("configs/examples/rig_2kg_validation.csv") + "]\n", "")),
              {"no_logs.yaml:2:", "'pipeline.identify.logs'", "missing required key"}, out);
  ExpectExit2(run("problem_missing.yaml",
                  Replace(text, "    problem: " + SourcePath("configs/pipeline/rig_tune_quick.yaml") + "\n", "")),
              {"problem_missing.yaml:6:", "'pipeline.tune.problem'", "missing required key"}, out);
  // Wrong types.
  ExpectExit2(run("evals_type.yaml", Replace(text, "max_evals: 6", "max_evals: many")),
              {"evals_type.yaml:8:", "'pipeline.tune.max_evals'", "integer"}, out);
  ExpectExit2(run("logs_type.yaml", Replace(Replace(text, "    logs: [", "    logs: {a: "), "]\n    validate", "}\n    validate")),
              {"logs_type.yaml:4:", "'pipeline.identify.logs'", "list"}, out);
  ExpectExit2(run("seed_type.yaml", Replace(text, "max_evals: 6", "seed: -3")),
              {"seed_type.yaml:8:", "'pipeline.tune.seed'"}, out);
  // Bad values.
  ExpectExit2(run("model.yaml", Replace(text, "model: rig", "model: two_link")),
              {"model.yaml:3:", "'pipeline.identify.model'", "rig, rigid_axis"}, out);
  ExpectExit2(run("method.yaml", Replace(text, "    model: rig\n", "    model: rig\n    method: least_squares\n")),
              {"method.yaml:4:", "'pipeline.identify.method'", "output_error, equation_error"}, out);
  ExpectExit2(run("gear.yaml", Replace(text, "    model: rig\n", "    model: rig\n    gear_ratio: -50\n")),
              {"gear.yaml:4:", "'pipeline.identify.gear_ratio'", "> 0"}, out);
  ExpectExit2(run("evals_zero.yaml", Replace(text, "max_evals: 6", "max_evals: 0")),
              {"evals_zero.yaml:8:", "'pipeline.tune.max_evals'"}, out);
  ExpectExit2(run("sample_time.yaml", Replace(text, "verify: {}", "verify: {sample_time: -0.001}")),
              {"sample_time.yaml:9:", "'pipeline.verify.sample_time'", "> 0"}, out);
  ExpectExit2(run("sample_inf.yaml", Replace(text, "verify: {}", "verify: {sample_time: .inf}")),
              {"sample_inf.yaml:9:", "'pipeline.verify.sample_time'", "finite"}, out);
  ExpectExit2(run("format.yaml", Replace(text, "formats: [yaml, json]", "formats: [yaml, pdf]")),
              {"format.yaml:11:", "'pipeline.export.formats[1]'", "c-header"}, out);
  ExpectExit2(run("format_twice.yaml", Replace(text, "formats: [yaml, json]", "formats: [json, json]")),
              {"format_twice.yaml:11:", "'pipeline.export.formats[1]'", "listed twice"}, out);
  ExpectExit2(run("no_formats.yaml", Replace(text, "formats: [yaml, json]", "formats: []")),
              {"no_formats.yaml:11:", "'pipeline.export.formats'", "at least one"}, out);
  ExpectExit2(run("no_logs_listed.yaml",
                  Replace(text, "logs: [" + SourcePath("configs/examples/rig_2kg_validation.csv") + "]", "logs: []")),
              {"no_logs_listed.yaml:4:", "'pipeline.identify.logs'", "at least one"}, out);
  // YAML defects, as for every YAML kind.
  ExpectExit2(run("duplicate.yaml", Replace(text, "max_evals: 6", "max_evals: 6\n    max_evals: 7")),
              {"duplicate.yaml:9:", "'pipeline.tune.max_evals'", "duplicate key"}, out);
  ExpectExit2(run("syntax.yaml", Replace(text, "formats: [yaml, json]", "formats: [yaml, json")),
              {"syntax.yaml:", "YAML syntax error"}, out);
}

}  // namespace
}  // namespace ninatune::testing
