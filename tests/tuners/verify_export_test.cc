// `ninatune verify` and `ninatune export` through the executable, and the export formats
// reading back to the same doubles.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>

#include "src/core/input_error.h"
#include "src/io/gains_file.h"
#include "src/io/yaml_reader.h"
#include "src/io/yaml_writer.h"
#include "tests/tuners/ros2_parameter_types.h"
#include "tests/tuners/tuner_test_util.h"
#include "tuners/export_formats.h"
#include "tuners/stability_block.h"
#include "tests/file_text.h"

namespace ninatune::tuners {
namespace {

using testing::Source;
using testing::TempDir;

struct ShellRun {
  int exit_code = -1;
  std::string output;
};

ShellRun Shell(const std::string& command) {
  ShellRun r;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return r;
  std::array<char, 4096> buffer{};
  while (fgets(buffer.data(), static_cast<int>(buffer.size()), pipe) != nullptr) r.output += buffer.data();
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

ShellRun Ninatune(const std::string& args) { return Shell(std::string(NINATUNE_BINARY) + " " + args); }

using ninatune::testing::ReadAll;

std::string Table2() { return Source("configs/gains/two_link_table2.yaml"); }
std::string Arm() { return Source("configs/plants/two_link_table1.yaml"); }

// Table 2 with awkward doubles, a stability block that holds, and a provenance block.
io::GainsFile AwkwardGains() {
  io::GainsFile g = io::LoadGainsFile(Table2());
  g.controller.sample_time = 1e-4 / 3.0;
  g.controller.load[0].gains.K = 0.1 + 0.2;
  g.controller.load[1].gains.A = 1.0 / 3.0;
  g.controller.motor[0].gains.B = 1234.5678901234567;
  g.controller.motor[1].gains.theta_s = 2.0 / 7.0;
  g.controller.motor[1].fs_hat0 = -1e-300;
  g.controller.load_torque_limit = {0.0, 123.456};
  g.controller.motor_torque_limit = {6.0, 6.0};
  // A block bound to these gains (tuners/stability_block.h) whose W_s, F_s leave K_min = 0.
  io::JsonValue block(io::JsonValue::Object{{"theorem", 2}, {"holds", true}});
  AddStabilityBinding(g.controller, &block);
  io::JsonValue subsystems = io::JsonValue::EmptyArray();
  for (const std::string& name : SubsystemNames(g.controller)) {
    subsystems.Append(io::JsonValue(io::JsonValue::Object{{"name", name}, {"W_s", 0}, {"F_s", 0}}).Flow());
  }
  block.Set("subsystems", std::move(subsystems));
  g.stability_yaml = io::FormatYaml(block);
  g.provenance_yaml = "tool: test\nseed: 7\n";
  return g;
}

void ExpectSameController(const controllers::ControllerConfig& a,
                          const std::vector<std::array<double, 7>>& subsystems,
                          const std::string& what) {
  ASSERT_EQ(subsystems.size(), 2u * a.num_joints()) << what;
  for (int j = 0; j < a.num_joints(); ++j) {
    for (int side = 0; side < 2; ++side) {
      const controllers::NinaSubsystem& s = side == 0 ? a.load[j] : a.motor[j];
      const std::array<double, 7>& r = subsystems[2 * j + side];
      EXPECT_EQ(r[0], s.gains.theta_s) << what;
      EXPECT_EQ(r[1], s.gains.K) << what;
      EXPECT_EQ(r[2], s.gains.A) << what;
      EXPECT_EQ(r[3], s.gains.B) << what;
      EXPECT_EQ(r[4], s.gains.Lambda) << what;
      EXPECT_EQ(r[5], s.w_hat0) << what;
      EXPECT_EQ(r[6], s.fs_hat0) << what;
    }
  }
}

ExportInfo Info() { return {"awkward.yaml", "0123456789abcdef", "test", "stability block: holds"}; }

// One table names the formats: every name parses to its format and back, and the message of
// an unknown one lists them all.
TEST(ExportFormatTest, EveryFormatNameParsesToItsFormatAndBack) {
  for (std::size_t i = 0; i < kExportFormatNames.size(); ++i) {
    const auto format = static_cast<ExportFormat>(i);
    EXPECT_EQ(ParseExportFormat(std::string(kExportFormatNames[i])), format);
    EXPECT_EQ(ExportFormatName(format), kExportFormatNames[i]);
  }
  EXPECT_EQ(ChoiceList(kExportFormatNames), "yaml, json, c-header or ros2");
  try {
    ParseExportFormat(std::string(kCControllerFormatName));
    ADD_FAILURE() << "c-controller is not a single-file format";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("expected yaml, json, c-header or ros2, found 'c-controller'"),
              std::string::npos)
        << e.what();
  }
}

TEST(ExportFormatTest, YamlReadsBackBitForBit) {
  const io::GainsFile g = AwkwardGains();
  const io::GainsFile back =
      io::ParseGainsFile(FormatExport(g, ExportFormat::kYaml, Info()), "export.yaml");
  EXPECT_EQ(io::FormatGainsFile({back.controller, "", ""}), io::FormatGainsFile({g.controller, "", ""}));
  EXPECT_EQ(*back.controller.sample_time, *g.controller.sample_time);
  EXPECT_NE(back.provenance_yaml.find("source_hash"), std::string::npos);
  EXPECT_NE(back.provenance_yaml.find("seed: 7"), std::string::npos);
}

TEST(ExportFormatTest, JsonReadsBackBitForBit) {
  const io::GainsFile g = AwkwardGains();
  const nlohmann::json j = nlohmann::json::parse(FormatExport(g, ExportFormat::kJson, Info()));
  std::vector<std::array<double, 7>> subs;
  for (const auto& s : j["controller"]["subsystems"]) {
    subs.push_back({s["theta_s"].get<double>(), s["K"].get<double>(), s["A"].get<double>(),
                    s["B"].get<double>(), s["Lambda"].get<double>(), s["W_hat0"].get<double>(),
                    s["F_hat0"].get<double>()});
  }
  ExpectSameController(g.controller, subs, "json");
  EXPECT_EQ(j["controller"]["sample_time"].get<double>(), *g.controller.sample_time);
  EXPECT_EQ(j["controller"]["torque_limit"]["load"][1].get<double>(), 123.456);
  EXPECT_EQ(j["controller"]["inverse_map"]["k_d"][0].get<double>(), 6.79e-2);
  EXPECT_EQ(j["provenance"]["tuning"]["seed"].get<double>(), 7.0);
  // A carried whole number (a seed, a count) stays an integer; the gains are doubles.
  EXPECT_TRUE(j["provenance"]["tuning"]["seed"].is_number_integer());
  EXPECT_TRUE(j["controller"]["subsystems"][0]["K"].is_number_float());
  EXPECT_TRUE(j["stability"]["holds"].get<bool>());
}

TEST(ExportFormatTest, Ros2ReadsBackBitForBit) {
  const io::GainsFile g = AwkwardGains();
  const io::YamlNode root = io::YamlNode::Parse(FormatExport(g, ExportFormat::kRos2, Info()), "ros2.yaml");
  const io::YamlNode p = root.Get("nina_controller").Get("ros__parameters");
  std::vector<std::array<double, 7>> subs;
  for (const io::YamlNode& name : p.Get("subsystems").Elements()) {
    const io::YamlNode s = p.Get(name.AsString());
    subs.push_back({s.GetDouble("theta_s"), s.GetDouble("K"), s.GetDouble("A"), s.GetDouble("B"),
                    s.GetDouble("Lambda"), s.GetDouble("W_hat0"), s.GetDouble("F_hat0")});
  }
  ExpectSameController(g.controller, subs, "ros2");
  EXPECT_EQ(p.GetDouble("sample_time"), *g.controller.sample_time);
  EXPECT_EQ(p.Get("torque_limit").Get("load").AsDoubleList()[1], 123.456);
  EXPECT_EQ(p.Get("provenance").GetString("source_hash"), "0123456789abcdef");
}

// ROS 2 types parameters by their spelling: every real of the export must read as a double
// (0.0, [6.0], 1.0e-05), not as an integer, also when its value is a whole number; and it
// still reads back to the same double.
TEST(ExportFormatTest, Ros2WritesEveryRealAsADouble) {
  for (const bool with_period : {true, false}) {
    io::GainsFile g = AwkwardGains();
    if (!with_period) g.controller.sample_time.reset();  // exported as sample_time: 0.0
    g.controller.load[0].gains.K = 2.0;
    g.controller.motor[0].w_hat0 = 0.0;
    g.controller.inverse_map[0].k_s = 1e20;
    g.stability_yaml += "max_safe_sample_time: 1e-05\n";
    const std::string text = FormatExport(g, ExportFormat::kRos2, Info());
    const io::YamlNode p =
        io::YamlNode::Parse(text, "ros2.yaml").Get("nina_controller").Get("ros__parameters");
    EXPECT_EQ(::ninatune::testing::RealsNotSpelledAsReals(p), std::vector<std::string>{}) << text;
    EXPECT_EQ(p.Get("sample_time").AsString(), with_period ? io::FormatDouble(1e-4 / 3.0) : "0.0");
    EXPECT_EQ(p.Get("torque_limit").Get("load").Elements()[0].AsString(), "0.0");
    EXPECT_EQ(p.Get("torque_limit").Get("motor").Elements()[1].AsString(), "6.0");
    EXPECT_EQ(p.Get("load_1").Get("K").AsString(), "2.0");
    EXPECT_EQ(p.Get("inverse_map").Get("k_s").Elements()[0].AsString(), "1.0e+20");
    EXPECT_EQ(p.Get("provenance").Get("max_safe_sample_time").AsString(), "1.0e-05");
    // The spelling changes the type, never the value.
    EXPECT_EQ(p.Get("inverse_map").Get("k_s").AsDoubleList()[0], 1e20);
    EXPECT_EQ(p.Get("provenance").GetDouble("max_safe_sample_time"), 1e-5);
    EXPECT_EQ(p.Get("motor_2").GetDouble("F_hat0"), -1e-300);
    EXPECT_EQ(::ninatune::testing::Ros2ScalarType(p.Get("conditional_integration").AsString()),
              ::ninatune::testing::Ros2Type::kBool);
  }
}

// The type rules themselves: integers stay integers, so the check above can fail.
TEST(ExportFormatTest, Ros2TypeRulesTellIntegersFromDoubles) {
  using ::ninatune::testing::IsRealSpelling;
  using ::ninatune::testing::Ros2ScalarType;
  using ::ninatune::testing::Ros2Type;
  EXPECT_EQ(Ros2ScalarType("0"), Ros2Type::kInteger);
  EXPECT_EQ(Ros2ScalarType("6"), Ros2Type::kInteger);
  EXPECT_EQ(Ros2ScalarType("-12"), Ros2Type::kInteger);
  EXPECT_EQ(Ros2ScalarType("0.0"), Ros2Type::kDouble);
  EXPECT_EQ(Ros2ScalarType("1e-05"), Ros2Type::kDouble);
  EXPECT_EQ(Ros2ScalarType(".inf"), Ros2Type::kDouble);
  EXPECT_EQ(Ros2ScalarType("true"), Ros2Type::kBool);
  EXPECT_EQ(Ros2ScalarType("load_1"), Ros2Type::kString);
  EXPECT_FALSE(IsRealSpelling("6"));
  EXPECT_FALSE(IsRealSpelling("1e-05"));  // a YAML 1.1 reader takes it for a string
  EXPECT_TRUE(IsRealSpelling("1.0e-05"));
  EXPECT_TRUE(IsRealSpelling("-0.0"));
  EXPECT_TRUE(IsRealSpelling("-.inf"));
}

TEST(ExportFormatTest, CHeaderCompilesAsC99AndCxxAndReadsBack) {
  const auto dir = TempDir("c_header");
  const io::GainsFile g = AwkwardGains();
  std::ofstream(dir / "nina_gains.h") << FormatExport(g, ExportFormat::kCHeader, Info());
  // Prints every double as a C99 hex float (exact) for the comparison below.
  const std::string program =
      "#include <stdio.h>\n#include \"nina_gains.h\"\n"
      "int main(void) {\n"
      "  const NinaGainsConfig* c = NinaGains();\n  int i;\n"
      "  printf(\"%a %d\\n\", c->sample_time, c->has_sample_time);\n"
      "  for (i = 0; i < NINA_GAINS_NUM_SUBSYSTEMS; ++i) {\n"
      "    const NinaSubsystemGains* s = &c->subsystems[i];\n"
      "    printf(\"%s %a %a %a %a %a %a %a\\n\", s->name, s->theta_s, s->K, s->A, s->B,\n"
      "           s->Lambda, s->W_hat0, s->F_hat0);\n  }\n"
      "  printf(\"%a %a\\n\", c->load_torque_limit[1], c->k_d[0]);\n  return 0;\n}\n";
  std::ofstream(dir / "main.c") << program;
  std::ofstream(dir / "main.cc") << program;
  const std::string d = dir.string();
  const ShellRun c99 = Shell("cc -std=c99 -Wall -Wextra -Werror -pedantic -o " + d + "/c99 " + d + "/main.c");
  ASSERT_EQ(c99.exit_code, 0) << c99.output;
  const ShellRun cxx = Shell("c++ -std=c++17 -Wall -Wextra -Werror -pedantic -o " + d + "/cxx " + d + "/main.cc");
  ASSERT_EQ(cxx.exit_code, 0) << cxx.output;
  const ShellRun out = Shell(d + "/c99");
  ASSERT_EQ(out.exit_code, 0);
  EXPECT_EQ(out.output, Shell(d + "/cxx").output);
  std::istringstream in(out.output);
  std::string token;
  in >> token;
  EXPECT_EQ(std::strtod(token.c_str(), nullptr), *g.controller.sample_time);
  in >> token;
  std::vector<std::array<double, 7>> subs;
  for (int k = 0; k < 4; ++k) {
    std::string name;
    in >> name;
    std::array<double, 7> v{};
    for (double& x : v) {
      in >> token;
      x = std::strtod(token.c_str(), nullptr);
    }
    subs.push_back(v);
  }
  ExpectSameController(g.controller, subs, "c-header");
  in >> token;
  EXPECT_EQ(std::strtod(token.c_str(), nullptr), 123.456);
  in >> token;
  EXPECT_EQ(std::strtod(token.c_str(), nullptr), 6.79e-2);
}

TEST(ExportCliTest, RefusesUnverifiedGainsUnlessForced) {
  const auto dir = TempDir("export_cli");
  const std::string out = (dir / "out.json").string();
  // Table 2 has no stability block: refused (3), nothing written.
  ShellRun r = Ninatune("export --gains " + Table2() + " --format json --out " + out);
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("no `stability` block"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(out));
  r = Ninatune("export --gains " + Table2() + " --format json --out " + out + " --force");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(ReadAll(out).find("(forced)"), std::string::npos);
  // A stability block that says the bound fails: refused.
  io::GainsFile bad = io::LoadGainsFile(Table2());
  bad.stability_yaml = "theorem: 2\nholds: false\n";
  io::WriteGainsFile((dir / "bad.yaml").string(), bad);
  r = Ninatune("export --gains " + (dir / "bad.yaml").string() + " --format yaml --out " + out);
  EXPECT_EQ(r.exit_code, 3) << r.output;
  // Bad format name: usage error.
  r = Ninatune("export --gains " + Table2() + " --format xml --out " + out);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  // All four formats from a file that holds.
  io::WriteGainsFile((dir / "good.yaml").string(), AwkwardGains());
  for (const std::string f : {"yaml", "json", "c-header", "ros2"}) {
    // (Not good.yaml: exporting over its own input is refused, see tests/BAD_INPUTS.md.)
    r = Ninatune("export --gains " + (dir / "good.yaml").string() + " --format " + f + " --out " +
                 (dir / ("exported." + f)).string());
    EXPECT_EQ(r.exit_code, 0) << f << r.output;
    EXPECT_NE(ReadAll((dir / ("exported." + f)).string()).find("source_hash"), std::string::npos) << f;
  }
}

// The json, c-header and ros2 layouts hold NINA gains: FT-SMC and RBFN gains exit 2 naming
// controller.type (they crashed the export before), and nothing is written; yaml carries them.
TEST(ExportCliTest, NonNinaGainsExitWith2ExceptAsYaml) {
  const auto dir = TempDir("export_non_nina");
  for (const std::string gains : {"configs/gains/two_link_ftsmc.yaml", "configs/gains/two_link_rbfn.yaml"}) {
    const std::string source = Source(gains);
    // With or without --force: the format cannot hold the gains (exit 2), which is not the
    // refusal of unverified gains (exit 3) that --force overrides.
    for (const std::string f : {"json", "c-header", "ros2"}) {
      for (const std::string force : {" --force", ""}) {
        const std::string out = (dir / ("out." + f)).string();
        const ShellRun r = Ninatune("export --gains " + source + " --format " + f + " --out " + out + force);
        EXPECT_EQ(r.exit_code, 2) << gains << " " << f << force << r.output;
        EXPECT_NE(r.output.find("'controller.type': the " + f + " export is for NINA gains"),
                  std::string::npos)
            << r.output;
        EXPECT_FALSE(std::filesystem::exists(out)) << f;
      }
    }
    const std::string out = (dir / "out.yaml").string();
    const ShellRun r = Ninatune("export --gains " + source + " --format yaml --out " + out + " --force");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(io::LoadGainsFile(out).controller.type, io::LoadGainsFile(source).controller.type);
  }
}

// Theorem 2 bounds NINA's gains: verify, export --plant and tune with FT-SMC or RBFN gains
// were SIGSEGV (the Theorem-2 check dereferenced the missing NINA gains). Now exit 2 naming
// the file and controller.type, before any simulation, nothing written.
TEST(VerifyCliTest, NonNinaGainsExitWith2InVerifyExportAndTune) {
  const auto dir = TempDir("verify_non_nina");
  for (const std::string name : {"ftsmc", "rbfn"}) {
    const std::string gains = Source("configs/gains/two_link_" + name + ".yaml");
    const std::string type = "found '" + name + "'";
    ShellRun r = Ninatune("verify --plant " + Arm() + " --gains " + gains);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(gains + ": 'controller.type'"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(type), std::string::npos) << r.output;
    const std::string out = (dir / "out.json").string();
    r = Ninatune("export --gains " + gains + " --format yaml --out " + out + " --plant " + Arm());
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(gains + ": 'controller.type'"), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(out));
    std::string problem = ReadAll(Source("configs/tune/two_link.yaml"));
    for (const std::string key : {"plant: ../plants/", "start_gains: ../gains/two_link_table2.yaml", "file: ../"}) {
      std::string with = key;
      with.replace(with.find(".."), 2, Source("configs"));
      if (key.find("start_gains") != std::string::npos) with = "start_gains: " + gains;
      for (std::size_t at = problem.find(key); at != std::string::npos; at = problem.find(key, at + with.size())) {
        problem.replace(at, key.size(), with);
      }
    }
    const std::string problem_path = (dir / "problem.yaml").string();
    std::ofstream(problem_path) << problem;
    const std::string tuned = (dir / "tuned.yaml").string();
    r = Ninatune("tune --problem " + problem_path + " --out " + tuned + " --max-evals 2 --threads 1 --quiet");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("'tuning.start_gains'"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(type), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(tuned));
  }
}

TEST(VerifyCliTest, GainsBuiltToViolateTheBoundExitWith3) {
  const auto dir = TempDir("verify_violate");
  io::GainsFile g = io::LoadGainsFile(Table2());
  for (auto& s : g.controller.load) s.gains.A = 1e4;  // K_min far above K = 5
  io::WriteGainsFile((dir / "violating.yaml").string(), g);
  const ShellRun r = Ninatune("verify --plant " + Arm() + " --gains " + (dir / "violating.yaml").string() +
                         " --json " + (dir / "r.json").string());
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("Theorem 2 fails"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("sampled check: skipped"), std::string::npos) << r.output;
  const nlohmann::json j = nlohmann::json::parse(ReadAll((dir / "r.json").string()));
  EXPECT_FALSE(j["holds"].get<bool>());
  EXPECT_FALSE(j["subsystems"][0]["holds"].get<bool>());
}

TEST(VerifyCliTest, Table2HoldsContinuousButDivergesSampledAtOneMillisecond) {
  const ShellRun ok = Ninatune("verify --plant " + Arm() + " --gains " + Table2());
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
  EXPECT_NE(ok.output.find("every condition holds"), std::string::npos);
  // DESIGN.md section 3: T_c < 2 J / K, about 0.13 ms for joint 2; at 1 ms the loop diverges.
  const ShellRun sampled = Ninatune("verify --plant " + Arm() + " --gains " + Table2() + " --sample-time 0.001");
  EXPECT_EQ(sampled.exit_code, 3) << sampled.output;
  EXPECT_NE(sampled.output.find("sampled T_c = 0.001 s"), std::string::npos) << sampled.output;
  EXPECT_NE(sampled.output.find("diverged"), std::string::npos) << sampled.output;
}

TEST(TuneCliTest, WritesTheSameGainsFileAtOneAndTwoThreads) {
  const auto dir = TempDir("tune_cli");
  const std::string problem =
      testing::WriteText(dir / "problem.yaml", testing::TinyProblemText(Table2(), 6));
  std::string files[2];
  for (int threads = 1; threads <= 2; ++threads) {
    const std::string out = (dir / ("gains" + std::to_string(threads) + ".yaml")).string();
    const ShellRun r = Ninatune("tune --quiet --problem " + problem + " --out " + out +
                                " --threads " + std::to_string(threads));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("Theorem 2"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("aggregate"), std::string::npos) << r.output;
    files[threads - 1] = ReadAll(out);
    EXPECT_TRUE(std::filesystem::exists(out + ".history.jsonl"));
  }
  EXPECT_EQ(files[0], files[1]);
  const io::GainsFile g = io::ParseGainsFile(files[0], "gains.yaml");
  EXPECT_NE(g.stability_yaml.find("K_min"), std::string::npos);
  EXPECT_NE(g.provenance_yaml.find("problem_hash"), std::string::npos);
  EXPECT_NE(g.provenance_yaml.find("seed: 3"), std::string::npos);
  // Bad input: exit 2 with the key named.
  const std::string bad = testing::WriteText(
      dir / "bad.yaml", testing::TinyProblemText(Table2(), 6, "[50, 1]"));
  const ShellRun r = Ninatune("tune --quiet --problem " + bad + " --out " + (dir / "x.yaml").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("bounds"), std::string::npos) << r.output;
  const ShellRun no_dir = Ninatune("tune --quiet --problem " + problem + " --out /nonexistent/g.yaml");
  EXPECT_EQ(no_dir.exit_code, 2) << no_dir.output;
}

TEST(VerifyCliTest, BadInputExitsWith2) {
  const ShellRun r = Ninatune("verify --plant /nonexistent.yaml --gains " + Table2());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  const ShellRun joints = Ninatune("verify --plant " + Source("configs/plants/rig_2kg.yaml") +
                              " --gains " + Table2());
  EXPECT_EQ(joints.exit_code, 2) << joints.output;
}

}  // namespace
}  // namespace ninatune::tuners
