// The bad-input matrix (tests/BAD_INPUTS.md) through the real CLI: every row not covered
// elsewhere gets exit code 2, one message naming the file, the line or row, and the key or
// column, no stack trace, and no output file. Rows for defects that must be *accepted*
// (a byte-order mark, CRLF line ends, reordered columns) check that the input loads.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "src/io/plant_file.h"
#include "tests/app/cli_runner.h"

namespace ninatune::testing {
namespace {

namespace fs = std::filesystem;

std::string ReadSource(const std::string& relative) {
  std::ifstream in(SourcePath(relative), std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string Write(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
  return path.string();
}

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

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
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

void ExpectExit2(const CliResult& r, const std::vector<std::string>& parts, const fs::path& output) {
  EXPECT_EQ(r.exit_code, 2) << r.output;
  for (const std::string& part : parts) EXPECT_NE(r.output.find(part), std::string::npos) << part << "\n" << r.output;
  EXPECT_NE(r.output.find("error"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("terminate called"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(output)) << output;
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
              {"model.yaml", "identification.model", "rigid_axis"}, out);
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
  ExpectExit2(tune("p_missing_plant.yaml", Replace(problem, "two_link_table1.yaml", "no_such_plant.yaml")),
              {"no_such_plant.yaml", "does not exist"}, gains_out);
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
              // Open (BAD_INPUTS.md): the config's line is not named.
              {"missing_gains.yaml", "does not exist"}, compare_out);
}

}  // namespace
}  // namespace ninatune::testing
