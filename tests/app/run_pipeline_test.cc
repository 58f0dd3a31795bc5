// `ninatune run` end to end on a trimmed example: the first 4 s of the example
// estimation log and 3 s of the validation log, and the seconds-long tuning problem of
// configs/pipeline/rig_tune_quick.yaml (6 evaluations on one 11 s scenario).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <variant>

#include <nlohmann/json.hpp>

#include "src/core/hash.h"
#include "src/io/gains_file.h"
#include "src/io/plant_file.h"
#include "src/io/reference_csv.h"
#include "src/io/yaml_reader.h"
#include "tests/app/cli_runner.h"
#include "tests/file_text.h"

namespace ninatune {
namespace {

namespace fs = std::filesystem;
using testing::FreshDirectory;
using testing::RunNinatune;
using testing::SourcePath;

// Comment lines, the header and the first `rows` samples of `from`.
void WriteTrimmedLog(const std::string& from, const fs::path& to, int rows) {
  std::ifstream in(from);
  std::ofstream out(to);
  std::string line;
  int data = 0;
  bool header_seen = false;
  while (std::getline(in, line) && data < rows) {
    if (!line.empty() && line[0] == '#') {
      out << line << "\n";
    } else if (!header_seen) {
      header_seen = true;
      out << line << "\n";
    } else {
      out << line << "\n";
      ++data;
    }
  }
}

// A trimmed pipeline in `dir`: the short logs, then pipeline.yaml with the export `formats`
// (to change one input between runs).
fs::path WriteTrimmedPipeline(const fs::path& dir,
                              const std::string& formats = "[yaml, c-header]") {
  WriteTrimmedLog(SourcePath("configs/examples/rig_2kg_estimation.csv"), dir / "estimation.csv",
                  4000);
  WriteTrimmedLog(SourcePath("configs/examples/rig_2kg_validation.csv"), dir / "validation.csv",
                  3000);
  const fs::path pipeline = dir / "pipeline.yaml";
  std::ofstream(pipeline) << "pipeline:\n"
                          << "  identify:\n"
                          << "    model: rig\n"
                          << "    logs: [estimation.csv]\n"
                          << "    validate: [validation.csv]\n"
                          << "  tune:\n"
                          << "    problem: " << SourcePath("configs/pipeline/rig_tune_quick.yaml")
                          << "\n"
                          << "    max_evals: 6\n"
                          << "  verify: {}\n"
                          << "  export:\n"
                          << "    formats: " << formats << "\n";
  return pipeline;
}

int CountOccurrences(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t pos = text.find(what); pos != std::string::npos; pos = text.find(what, pos + 1))
    ++n;
  return n;
}

using ninatune::testing::ReadAll;

// One trimmed run shared by the tests of the suite (each run costs a few seconds).
class RunPipelineTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // A non-ASCII directory name: every file below must still be written and read back.
    dir_ = new fs::path(FreshDirectory("run_pipeline_\u00e9t\u00e9_\u6e2c\u8a66"));
    pipeline_ = new fs::path(WriteTrimmedPipeline(*dir_));
    out_ = new fs::path(*dir_ / "out");
    first_ = new testing::CliResult(
        RunNinatune("run " + pipeline_->string() + " --out " + out_->string() + " --quiet"));
  }
  static void TearDownTestSuite() {
    delete first_;
    delete out_;
    delete pipeline_;
    delete dir_;
  }
  static fs::path* dir_;
  static fs::path* pipeline_;
  static fs::path* out_;
  static testing::CliResult* first_;
};

fs::path* RunPipelineTest::dir_ = nullptr;
fs::path* RunPipelineTest::pipeline_ = nullptr;
fs::path* RunPipelineTest::out_ = nullptr;
testing::CliResult* RunPipelineTest::first_ = nullptr;

TEST_F(RunPipelineTest, TrimmedExampleProducesEveryStagesFiles) {
  ASSERT_EQ(first_->exit_code, 0) << first_->output;
  const fs::path& out = *out_;
  for (const char* file :
       {"identify/plant.yaml", "identify/identify.json", "identify/validation_validation.csv",
        "tune/gains.yaml", "tune/history.jsonl", "tune/tune.json", "tune/trace_start.csv",
        "tune/trace_tuned.csv", "verify/verification.json", "export/gains.yaml",
        "export/ninatune_gains.h", "export/export.json", "report/index.html", "report/report.md",
        "report/convergence.png", "report/tracking.png", "report/torque.png",
        "report/correlation.png", "report/validation_validation.png"}) {
    EXPECT_TRUE(fs::is_regular_file(out / file)) << file << "\n" << first_->output;
  }
  for (const char* stage : {"identify", "tune", "verify", "export", "report"}) {
    EXPECT_TRUE(fs::is_regular_file(out / stage / "stage.json")) << stage;
    EXPECT_FALSE(fs::exists(out / (std::string(stage) + ".partial"))) << stage;
  }
  // The files agree with each other: the identified plant is the one identify.json lists,
  // the tuned gains are the ones tune.json records and the verification checked, the exports
  // are the tuned gains, and export.json's hashes are those of the files.
  const io::PlantFile plant = io::LoadPlantFile((out / "identify/plant.yaml").string());
  const nlohmann::json identify = nlohmann::json::parse(ReadAll(out / "identify/identify.json"));
  EXPECT_EQ(identify["model"], "rig");
  ASSERT_FALSE(identify["parameters"].empty());
  const models::FlexiblePlant model = io::FlexiblePlantOrThrow(plant, "plant");
  const auto* rig = std::get_if<models::FlexibleJointRig<double>>(&model);
  ASSERT_NE(rig, nullptr);
  for (const nlohmann::json& p : identify["parameters"]) {
    if (p["name"] == "k_s") {
      EXPECT_EQ(p["value"].get<double>(), rig->parameters().k_s);
    } else if (p["name"] == "k_d") {
      EXPECT_EQ(p["value"].get<double>(), rig->parameters().k_d);
    }
  }
  const io::GainsFile tuned = io::LoadGainsFile((out / "tune/gains.yaml").string());
  // Eq. (51)'s inverse map carries the identified stiffness and damping.
  ASSERT_EQ(tuned.controller.inverse_map.size(), 1u);
  EXPECT_EQ(tuned.controller.inverse_map[0].k_s, rig->parameters().k_s);
  EXPECT_EQ(tuned.controller.inverse_map[0].k_d, rig->parameters().k_d);
  const nlohmann::json tune = nlohmann::json::parse(ReadAll(out / "tune/tune.json"));
  EXPECT_EQ(tune["status"], "success");
  EXPECT_EQ(tune["search"]["max_evals"], 6);  // the pipeline's budget
  EXPECT_GE(tune["evaluations"].get<int>(), 1);
  EXPECT_LE(tune["evaluations"].get<int>(), 6);
  EXPECT_EQ(tune["tuned_gains_values"]["load_1"]["K"].get<double>(),
            tuned.controller.load[0].gains.K);
  EXPECT_EQ(tune["tuned_gains_values"]["motor_1"]["B"].get<double>(),
            tuned.controller.motor[0].gains.B);
  int history_lines = 0;
  std::istringstream history(ReadAll(out / "tune/history.jsonl"));
  for (std::string line; std::getline(history, line);)
    history_lines += line.find("\"eval\":") != std::string::npos;
  EXPECT_EQ(history_lines, tune["evaluations"].get<int>());
  const nlohmann::json verification =
      nlohmann::json::parse(ReadAll(out / "verify/verification.json"));
  EXPECT_TRUE(verification["holds"].get<bool>());
  ASSERT_EQ(verification["subsystems"].size(), 2u);
  EXPECT_EQ(verification["subsystems"][0]["name"], "load_1");
  EXPECT_EQ(verification["subsystems"][0]["K"].get<double>(), tuned.controller.load[0].gains.K);
  EXPECT_GT(verification["subsystems"][0]["K"].get<double>(),
            verification["subsystems"][0]["K_min"].get<double>());
  const io::GainsFile exported = io::LoadGainsFile((out / "export/gains.yaml").string());
  EXPECT_EQ(io::FormatGainsFile({exported.controller, "", ""}),
            io::FormatGainsFile({tuned.controller, "", ""}));
  EXPECT_NE(exported.provenance_yaml.find("source_hash"), std::string::npos);
  const nlohmann::json manifest = nlohmann::json::parse(ReadAll(out / "export/export.json"));
  ASSERT_EQ(manifest["files"].size(), 4u);  // yaml, c-header, the controller's .h and .c
  for (const nlohmann::json& f : manifest["files"]) {
    const std::string text = ReadAll(out / "export" / f["file"].get<std::string>());
    EXPECT_EQ(f["bytes"].get<std::size_t>(), text.size()) << f.dump();
    EXPECT_EQ(f["hash"], core::HashText(text)) << f.dump();
  }
  EXPECT_EQ(manifest["source_hash"], core::HashText(ReadAll(out / "tune/gains.yaml")));
  EXPECT_NE(ReadAll(out / "export/ninatune_gains.h").find("static const"), std::string::npos);
  // Sampled gains: the controller itself is exported too, and the report lists it beside them.
  EXPECT_NE(ReadAll(out / "export/ninatune_controller.h").find("#define NINA_SAMPLE_TIME 0.001"),
            std::string::npos);
  EXPECT_NE(ReadAll(out / "export/ninatune_controller.c").find("int nina_step("), std::string::npos);
  const std::string export_json = ReadAll(out / "export/export.json");
  EXPECT_NE(export_json.find("\"format\":\"c-controller\",\"file\":\"ninatune_controller.c\""),
            std::string::npos) << export_json;
  EXPECT_NE(ReadAll(out / "report/report.md").find("ninatune_controller.h"), std::string::npos);
  // The end of the output says where the gains and the report are.
  EXPECT_NE(first_->output.find("exported gains: " + (out / "export").string()), std::string::npos);
  EXPECT_NE(first_->output.find("report: " + (out / "report" / "index.html").string()),
            std::string::npos);
}

// Every file the run writes that is data (not a figure or a page) reads back through
// ninatune's own readers: YAML through io::YamlNode (plants and gains through their loaders),
// CSV through io::ReadNumericCsv, JSON and JSON lines through nlohmann-json (the JSON library
// of src/io), the C header through the compiler; and the identified plant and the exported
// gains go through `ninatune verify` again.
TEST_F(RunPipelineTest, EveryDataFileItWritesReadsBackThroughNinatunesReaders) {
  ASSERT_EQ(first_->exit_code, 0) << first_->output;
  const fs::path& out = *out_;
  int read = 0;
  for (const auto& entry : fs::recursive_directory_iterator(out)) {
    if (!entry.is_regular_file()) continue;
    const fs::path& p = entry.path();
    const std::string ext = p.extension().string();
    SCOPED_TRACE(p.string());
    if (ext == ".yaml") {
      EXPECT_NO_THROW(io::YamlNode::LoadFile(p.string()));
    } else if (ext == ".csv") {
      EXPECT_NO_THROW(io::ReadNumericCsv(p.string()));
    } else if (ext == ".json") {
      EXPECT_TRUE(nlohmann::json::accept(ReadAll(p)));
    } else if (ext == ".jsonl") {
      std::istringstream lines(ReadAll(p));
      for (std::string line; std::getline(lines, line);) {
        EXPECT_TRUE(nlohmann::json::accept(line)) << line;
      }
    } else if (ext == ".h" || ext == ".c") {
      const auto cc = testing::RunCommand("cc -std=c99 -Wall -Wextra -Werror -pedantic -fsyntax-only -x c " +
                                          p.string());
      EXPECT_EQ(cc.exit_code, 0) << cc.output;
    } else {
      continue;  // figures, pages, the report's markdown
    }
    ++read;
  }
  EXPECT_GE(read, 15);
  EXPECT_NO_THROW(io::LoadPlantFile((out / "identify/plant.yaml").string()));
  EXPECT_NO_THROW(io::LoadGainsFile((out / "tune/gains.yaml").string()));
  EXPECT_NO_THROW(io::LoadGainsFile((out / "export/gains.yaml").string()));
  const auto verify = RunNinatune("verify --plant " + (out / "identify/plant.yaml").string() +
                                  " --gains " + (out / "export/gains.yaml").string() + " --threads 2");
  EXPECT_EQ(verify.exit_code, 0) << verify.output;
}

// `run` and the single commands cannot drift apart: `identify`, `tune --plant` and `verify`
// on the same inputs write the same bytes as the run's stages (the tuning problem puts the
// identified k_s, k_d into Eq. (51) for both: tuners/tuning_problem.h, start_inverse_map).
TEST_F(RunPipelineTest, SingleCommandsWriteTheStagesBytesFromTheSameInputs) {
  ASSERT_EQ(first_->exit_code, 0) << first_->output;
  const fs::path& out = *out_;
  const fs::path single = FreshDirectory("run_pipeline_single");
  const std::string plant = (out / "identify/plant.yaml").string();
  const auto identify = RunNinatune(
      "identify --model rig --log " + (*dir_ / "estimation.csv").string() + " --validate " +
      (*dir_ / "validation.csv").string() + " --out " + (single / "plant.yaml").string());
  ASSERT_EQ(identify.exit_code, 0) << identify.output;
  EXPECT_EQ(ReadAll(single / "plant.yaml"), ReadAll(out / "identify/plant.yaml"));
  const auto tune = RunNinatune(
      "tune --quiet --problem " + SourcePath("configs/pipeline/rig_tune_quick.yaml") + " --plant " +
      plant + " --max-evals 6 --threads 1 --out " + (single / "gains.yaml").string());
  ASSERT_EQ(tune.exit_code, 0) << tune.output;
  EXPECT_EQ(ReadAll(single / "gains.yaml"), ReadAll(out / "tune/gains.yaml"));
  EXPECT_EQ(testing::WithoutWallTimes(ReadAll(single / "gains.yaml.history.jsonl")),
            testing::WithoutWallTimes(ReadAll(out / "tune/history.jsonl")));
  const auto verify =
      RunNinatune("verify --plant " + plant + " --gains " + (out / "tune/gains.yaml").string() +
                  " --threads 1 --json " + (single / "verification.json").string());
  ASSERT_EQ(verify.exit_code, 0) << verify.output;
  EXPECT_EQ(ReadAll(single / "verification.json"), ReadAll(out / "verify/verification.json"));
}

TEST_F(RunPipelineTest, UnchangedRerunSkipsEveryStageAndForceRerunsAll) {
  ASSERT_EQ(first_->exit_code, 0) << first_->output;
  const fs::path gains = *out_ / "tune" / "gains.yaml";
  const auto written = fs::last_write_time(gains);
  const testing::CliResult again =
      RunNinatune("run " + pipeline_->string() + " --out " + out_->string() + " --quiet");
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(CountOccurrences(again.output, "inputs unchanged, skipped"), 5) << again.output;
  EXPECT_NE(again.output.find("0 stage(s) ran, 5 skipped"), std::string::npos) << again.output;
  EXPECT_EQ(fs::last_write_time(gains), written);

  const testing::CliResult forced =
      RunNinatune("run " + pipeline_->string() + " --out " + out_->string() + " --quiet --force");
  ASSERT_EQ(forced.exit_code, 0) << forced.output;
  EXPECT_EQ(CountOccurrences(forced.output, "skipped ("), 0) << forced.output;
  EXPECT_NE(forced.output.find("5 stage(s) ran, 0 skipped"), std::string::npos) << forced.output;
}

TEST_F(RunPipelineTest, ChangedExportSettingRerunsOnlyExportAndReport) {
  ASSERT_EQ(first_->exit_code, 0) << first_->output;
  const fs::path dir = FreshDirectory("run_pipeline_changed");
  fs::copy(*out_, dir / "out", fs::copy_options::recursive);
  const fs::path pipeline = WriteTrimmedPipeline(dir, "[yaml, json]");
  // Same log contents and problem: identify, tune and verify stay as they are.
  const testing::CliResult r =
      RunNinatune("run " + pipeline.string() + " --out " + (dir / "out").string() + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("identify: inputs unchanged"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("tune: inputs unchanged"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("export: running"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("report: running"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::is_regular_file(dir / "out/export/gains.json"));
  EXPECT_FALSE(fs::exists(dir / "out/export/ninatune_gains.h"));
}

TEST_F(RunPipelineTest, ReportReferencesOnlyFilesThatExist) {
  ASSERT_EQ(first_->exit_code, 0) << first_->output;
  const fs::path report = *out_ / "report";
  const std::string page = ReadAll(report / "index.html");
  const std::regex reference(R"re((?:src|href)="([^"]+)")re");
  std::set<std::string> images;
  int count = 0;
  for (auto it = std::sregex_iterator(page.begin(), page.end(), reference);
       it != std::sregex_iterator(); ++it) {
    const std::string target = (*it)[1];
    ASSERT_EQ(target.find("://"), std::string::npos) << "not self-contained: " << target;
    EXPECT_TRUE(fs::is_regular_file(report / target)) << target;
    if (target.ends_with(".png")) images.insert(target);
    ++count;
  }
  EXPECT_GE(images.size(), 5u);
  EXPECT_GT(count, 5);
  // Every PNG beside the page is shown by it, and the Markdown twin shows the same figures.
  const std::string markdown = ReadAll(report / "report.md");
  for (const auto& e : fs::directory_iterator(report)) {
    if (e.path().extension() != ".png") continue;
    const std::string name = e.path().filename().string();
    EXPECT_EQ(images.count(name), 1u) << name;
    EXPECT_NE(markdown.find("](" + name + ")"), std::string::npos) << name;
  }
  for (const char* section :
       {"Logs and their checks", "95 % interval", "Correlation matrix", "fit %", "Tuning problem",
        "Convergence", "Before and after", "Theorem 2", "Sampled mode", "provenance",
        "Numerical outcomes"}) {
    EXPECT_NE(page.find(section), std::string::npos) << section;
    EXPECT_NE(markdown.find(section), std::string::npos) << section;
  }
}

// The numerical outcomes of every stage reach the printed run summary, DIR/summary.json,
// the stage stamps and the report, with the same counts.
TEST_F(RunPipelineTest, NumericalOutcomesAreInTheSummaryTheStampsAndTheReport) {
  ASSERT_EQ(first_->exit_code, 0) << first_->output;
  const fs::path& out = *out_;
  const std::string summary = ReadAll(out / "summary.json");
  EXPECT_NE(summary.find("\"exit_code\": 0"), std::string::npos) << summary;
  for (const char* stage : {"identify", "tune", "verify"}) {
    std::string outcomes = ReadAll(out / stage / "numerical_outcomes.json");
    ASSERT_FALSE(outcomes.empty()) << stage;
    outcomes.pop_back();  // the newline
    EXPECT_NE(summary.find(outcomes), std::string::npos) << stage << "\n" << summary;
    EXPECT_NE(ReadAll(out / stage / "stage.json").find("\"numerical_outcomes\": " + outcomes),
              std::string::npos) << stage;
    // The one-line summary is printed under "numerical outcomes".
    const std::smatch line = [&] {
      std::smatch m;
      std::regex_search(outcomes, m, std::regex("\"summary\":\"([^\"]*)\""));
      return m;
    }();
    ASSERT_EQ(line.size(), 2u) << outcomes;
    EXPECT_NE(first_->output.find(std::string("  ") + stage + ": " + line[1].str()),
              std::string::npos) << first_->output;
  }
  EXPECT_NE(first_->output.find("numerical outcomes (also in " + (out / "summary.json").string()),
            std::string::npos) << first_->output;
  // Tuning: failures by kind with every SimulationStatus but ok, and the NLopt stops counted
  // as tuners::CountOptimizerStops counts the stage list of tune.json's provenance.
  const std::string tune = ReadAll(out / "tune" / "numerical_outcomes.json");
  for (const char* kind : {"diverged", "solver_failed", "non_finite", "budget_exceeded"}) {
    EXPECT_NE(tune.find(std::string("\"") + kind + "\":"), std::string::npos) << kind << tune;
  }
  std::smatch stops;
  ASSERT_TRUE(std::regex_search(tune, stops, std::regex("\"optimizer_stop_list\":\\[([^\\]]*)\\]")))
      << tune;
  std::smatch counted;
  ASSERT_TRUE(std::regex_search(tune, counted, std::regex("\"optimizer_stops\":\\{([^}]*)\\}")));
  int total = 0;
  const std::string counts = counted[1].str();
  const std::regex number(":([0-9]+)");
  for (auto it = std::sregex_iterator(counts.begin(), counts.end(), number);
       it != std::sregex_iterator(); ++it) {
    total += std::stoi((*it)[1]);
  }
  // One count per NLopt stage; the list holds one JSON string per stage.
  EXPECT_EQ(total, CountOccurrences(stops[1].str(), "\"") / 2) << tune;
  // Identification: every fault kind counted (none here), the solves and the covariance.
  const std::string ident = ReadAll(out / "identify" / "numerical_outcomes.json");
  for (const char* kind : {"no_excitation", "not_identifiable", "fit_failed", "no_convergence",
                           "non_finite_model", "covariance_failed"}) {
    EXPECT_NE(ident.find(std::string("\"") + kind + "\":0"), std::string::npos) << kind << ident;
  }
  EXPECT_NE(ident.find("\"non_finite_evaluations\":"), std::string::npos) << ident;
  // Every solve with its costs and its weights (the data's levels; no re-solve here).
  EXPECT_NE(ident.find("{\"stage\":\"short segments\",\"termination\":\"converged\","),
            std::string::npos)
      << ident;
  EXPECT_NE(ident.find("\"initial_cost\":"), std::string::npos) << ident;
  EXPECT_NE(ident.find("\"weights\":\"data_noise\"}"), std::string::npos) << ident;
  // Verification: the failed scenario simulations (and their kinds).
  const std::string verify = ReadAll(out / "verify" / "numerical_outcomes.json");
  EXPECT_NE(verify.find("\"failed_scenarios\":["), std::string::npos) << verify;
  EXPECT_NE(verify.find("\"failures\":{\"diverged\":"), std::string::npos) << verify;  // enum order
  // The report has the section, in both forms.
  for (const char* file : {"report/index.html", "report/report.md"}) {
    const std::string page = ReadAll(out / file);
    EXPECT_NE(page.find("Numerical outcomes"), std::string::npos) << file;
    EXPECT_NE(page.find("NLopt stage stop"), std::string::npos) << file;
    EXPECT_NE(page.find("failed verification simulations"), std::string::npos) << file;
    EXPECT_NE(page.find("identification fault"), std::string::npos) << file;
  }
}

// A log without motion stops the run at identify with exit 2; the summary still counts the
// fault, and the stages after it are "not_run".
TEST(RunPipelineFailureTest, LogWithoutMotionStopsAtIdentifyAndTheSummaryCountsTheFault) {
  const fs::path dir = FreshDirectory("run_pipeline_still");
  const fs::path pipeline = WriteTrimmedPipeline(dir);
  {
    std::ofstream log(dir / "estimation.csv");
    log << "# gear_ratio: 50\nt,q_load,q_motor,tau_motor,tau_load\n";
    for (int i = 0; i < 400; ++i) log << i * 1e-3 << ",0,0,0,0.1\n";
  }
  const fs::path out = dir / "out";
  const testing::CliResult r =
      RunNinatune("run " + pipeline.string() + " --out " + out.string() + " --quiet");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("stage 'identify' failed (exit 2)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("no_excitation: no parameter can be identified"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("  identify: 1 fault(s), 1 no_excitation"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("  tune: not run"), std::string::npos) << r.output;
  EXPECT_NE(
      r.output.find("ninatune run: next: correct the input named above, then rerun `ninatune run " +
                    pipeline.string() + "`"),
      std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(out / "identify" / "plant.yaml"));
  const std::string summary = ReadAll(out / "summary.json");
  EXPECT_NE(summary.find("\"exit_code\": 2"), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"no_excitation\":1"), std::string::npos) << summary;
  EXPECT_NE(summary.find("{\"name\": \"identify\", \"status\": \"failed\"}"), std::string::npos)
      << summary;
  EXPECT_NE(summary.find("{\"name\": \"tune\", \"status\": \"not_run\"}"), std::string::npos);
  EXPECT_NE(summary.find("\"tune\":null"), std::string::npos) << summary;
  for (const char* stage : {"tune", "verify", "export", "report"}) {
    EXPECT_FALSE(fs::exists(out / stage)) << stage;
  }
}

// The output location is checked before the first stage: exit 2, and nothing written.
TEST(RunPipelineFailureTest, UnusableOutputLocationExitsTwoBeforeAnyStage) {
  const fs::path dir = FreshDirectory("run_pipeline_out");
  const fs::path pipeline = WriteTrimmedPipeline(dir);
  testing::CliResult r = RunNinatune("run " + pipeline.string() + " --out /proc/ninatune_run");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("/proc/ninatune_run"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("[1/5]"), std::string::npos) << r.output;
  std::ofstream(dir / "plain_file") << "x\n";
  r = RunNinatune("run " + pipeline.string() + " --out " + (dir / "plain_file").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("expected a directory"), std::string::npos) << r.output;
  // A file where a stage directory should be is not deleted to make room.
  fs::create_directories(dir / "out");
  std::ofstream(dir / "out" / "tune") << "my notes\n";
  r = RunNinatune("run " + pipeline.string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("expected the 'tune' stage directory, found a file"), std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("[1/5]"), std::string::npos) << r.output;
  EXPECT_EQ(ReadAll(dir / "out" / "tune"), "my notes\n");
  EXPECT_FALSE(fs::exists(dir / "out" / "identify"));
}

TEST(RunPipelineFailureTest, BrokenLogStopsAtIdentifyWithExit2AndWritesNothingDownstream) {
  const fs::path dir = FreshDirectory("run_pipeline_broken");
  const fs::path pipeline = WriteTrimmedPipeline(dir);
  {
    // Time goes backwards in row 3 of the estimation log.
    std::ofstream(dir / "estimation.csv") << "# gear_ratio: 50\n"
                                          << "t,q_load,q_motor,tau_motor,tau_load\n"
                                          << "0,0,0,0,0\n0.001,0,0,0,0\n0.0005,0,0,0,0\n";
  }
  const fs::path out = dir / "out";
  const testing::CliResult r =
      RunNinatune("run " + pipeline.string() + " --out " + out.string() + " --quiet");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("stage 'identify' failed (exit 2)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("estimation.csv"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out / "identify" / "plant.yaml"));
  for (const char* stage : {"tune", "verify", "export", "report"}) {
    EXPECT_FALSE(fs::exists(out / stage)) << stage;
  }
}

TEST(RunPipelineFailureTest, BadPipelineFileIsExit2NamingTheKey) {
  const fs::path dir = FreshDirectory("run_pipeline_bad_file");
  std::ofstream(dir / "pipeline.yaml") << "pipeline:\n  identify: {logs: [missing.csv]}\n"
                                          "  tune: {problem: x.yaml}\n";
  const testing::CliResult r =
      RunNinatune("run " + (dir / "pipeline.yaml").string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("missing.csv"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out" / "identify"));
}

}  // namespace
}  // namespace ninatune
