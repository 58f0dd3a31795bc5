// `ninatune tune --print-space` and `ninatune evaluate` (tuners/search_space.h): the ask/tell
// boundary for other optimisers. The contract: the names are the history's, the answer for a
// point is bit for bit the cost, constraints and scenario costs `tune` recorded for it, at
// any thread count; bad requests get an error object naming the problem and the stream goes
// on.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "tests/app/cli_runner.h"
#include "tests/file_text.h"
#include "tests/tuners/tuner_test_util.h"

namespace ninatune::testing {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// The raw JSON text of `"key":<value>` in a line this codebase writes (a number, a list or an
// object without nested braces): compared as text, so equal means bit for bit.
std::string Field(const std::string& line, const std::string& key) {
  const std::string needle = "\"" + key + "\":";
  const std::size_t at = line.find(needle);
  if (at == std::string::npos) return "<missing " + key + ">";
  std::size_t begin = at + needle.size(), end = begin;
  const char open = line[begin];
  if (open == '[' || open == '{') {
    end = line.find(open == '[' ? ']' : '}', begin) + 1;
  } else {
    end = line.find_first_of(",}", begin);
  }
  return line.substr(begin, end - begin);
}

struct TinyRun {
  std::string problem;
  std::string history;
};

// A tiny two-link problem (two free gains, two 1 s scenarios), tuned with 6 evaluations.
const TinyRun& Tuned() {
  static const TinyRun run = [] {
    const fs::path dir = FreshDirectory("evaluate");
    TinyRun r;
    r.problem = tuners::testing::WriteText(
        dir / "problem.yaml",
        tuners::testing::TinyProblemText(SourcePath("configs/gains/two_link_table2.yaml"), 6));
    r.history = (dir / "tuned.yaml.history.jsonl").string();  // tune's default
    const CliResult tune = RunNinatune("tune --problem " + r.problem + " --out " +
                                       (dir / "tuned.yaml").string() + " --threads 2 --quiet");
    EXPECT_EQ(tune.exit_code, 0) << tune.output;
    return r;
  }();
  return run;
}

// The history's evaluation lines as `evaluate --stdin` requests.
std::string RequestsFromHistory(const std::string& history) {
  std::string requests;
  const std::vector<std::string> lines = Lines(ReadAll(history));
  for (std::size_t i = 1; i < lines.size(); ++i) {
    requests += "{\"gains\": " + Field(lines[i], "gains") + "}\n";
  }
  return requests;
}

CliResult EvaluateStdin(const std::string& problem, const std::string& requests, int threads) {
  const fs::path input = FreshDirectory("evaluate_input") / "requests.jsonl";
  tuners::testing::WriteText(input, requests);
  return RunCommand(std::string(NINATUNE_BINARY) + " evaluate --problem " + problem +
                    " --stdin --threads " + std::to_string(threads) + " < " + input.string() +
                    " 2>/dev/null");
}

TEST(TunePrintSpaceTest, NamesBoundsAndOrderAreTheHistorys) {
  const TinyRun& run = Tuned();
  const CliResult space = RunNinatune("tune --problem " + run.problem + " --print-space");
  ASSERT_EQ(space.exit_code, 0) << space.output;
  // No --out needed, nothing written: exactly the two free variables, tied names joined.
  const std::regex entry(
      R"re(\{"name": "([^"]+)", "lower": ([^,]+), "upper": ([^,]+), "log": true\})re");
  std::vector<std::string> names;
  std::vector<std::pair<std::string, std::string>> bounds;
  for (std::sregex_iterator it(space.output.begin(), space.output.end(), entry), end; it != end;
       ++it) {
    names.push_back((*it)[1]);
    bounds.emplace_back((*it)[2], (*it)[3]);
  }
  ASSERT_EQ(names, (std::vector<std::string>{"load_1+load_2.K", "load_1+load_2.Lambda"}));
  EXPECT_EQ(bounds[0], (std::pair<std::string, std::string>{"1", "50"}));
  EXPECT_EQ(bounds[1], (std::pair<std::string, std::string>{"1", "30"}));
  // The history's "gains" keys, in the same order.
  const std::string first = Lines(ReadAll(run.history)).at(1);
  const std::string gains = Field(first, "gains");
  std::vector<std::string> history_names;
  const std::regex key("\"([^\"]+)\":");
  for (std::sregex_iterator it(gains.begin(), gains.end(), key), end; it != end; ++it) {
    history_names.push_back((*it)[1]);
  }
  EXPECT_EQ(history_names, names);
}

TEST(EvaluateCliTest, AnswersAreTheCostsTuneRecordedBitForBit) {
  const TinyRun& run = Tuned();
  const std::vector<std::string> history = Lines(ReadAll(run.history));
  ASSERT_GE(history.size(), 5u);  // header + evaluations
  const CliResult one = EvaluateStdin(run.problem, RequestsFromHistory(run.history), 1);
  ASSERT_EQ(one.exit_code, 0) << one.output;
  const std::vector<std::string> answers = Lines(one.output);
  ASSERT_EQ(answers.size(), history.size() - 1);
  for (std::size_t i = 0; i < answers.size(); ++i) {
    const std::string& h = history[i + 1];
    EXPECT_EQ(Field(answers[i], "cost"), Field(h, "cost")) << "evaluation " << i;
    EXPECT_EQ(Field(answers[i], "feasible"), Field(h, "feasible")) << "evaluation " << i;
    EXPECT_EQ(Field(answers[i], "constraints"), Field(h, "constraints")) << "evaluation " << i;
    EXPECT_EQ(Field(answers[i], "scenario_costs"), Field(h, "scenario_costs")) << i;
    EXPECT_EQ(Field(answers[i], "simulations"), Field(h, "simulations")) << i;
  }
  // The same bytes at two threads.
  const CliResult two = EvaluateStdin(run.problem, RequestsFromHistory(run.history), 2);
  EXPECT_EQ(two.output, one.output);
}

TEST(EvaluateCliTest, BadLinesGetAnErrorObjectAndTheStreamGoesOn) {
  const TinyRun& run = Tuned();
  const std::string good = Lines(RequestsFromHistory(run.history)).at(0);
  const std::string requests =
      "not json\n" +                                                             // 1
      good + "\n" +                                                              // 2
      "{\"gains\": {\"load_1+load_2.K\": 5}}\n" +                                // 3 missing
      "{\"gains\": {\"load_1+load_2.K\": 5, \"load_1+load_2.Lambda\": 5, \"load_1.A\": 1}}\n" +
      "{\"gains\": {\"load_1.K\": 5, \"load_1+load_2.Lambda\": 5}}\n" +          // 5 tied
      "{\"gains\": {\"load_1+load_2.K\": -5, \"load_1+load_2.Lambda\": 5}}\n" +  // 6 <= 0
      "{\"gain\": {}}\n" +                                                       // 7 key
      "{\"gains\": {\"load_1+load_2.K\": 5, \"load_1+load_2.K\": 6}}\n" +        // 8 twice
      "{\"gains\": {\"load_1+load_2.K\": \"5\", \"load_1+load_2.Lambda\": 5}}\n" +  // 9
      "\n" +                                                                     // 10 empty
      good + "\n";                                                               // 11
  const CliResult r = EvaluateStdin(run.problem, requests, 2);
  EXPECT_EQ(r.exit_code, 2);  // bad input was seen
  const std::vector<std::string> answers = Lines(r.output);
  ASSERT_EQ(answers.size(), 11u) << r.output;
  const std::string cost = Field(Lines(ReadAll(run.history)).at(1), "cost");
  EXPECT_EQ(Field(answers[1], "cost"), cost);
  EXPECT_EQ(Field(answers[10], "cost"), cost);
  const std::vector<std::pair<int, std::string>> expected = {
      {0, "<stdin>:1: not a JSON object"},
      {2, "<stdin>:3: 'gains': missing free variable(s): load_1+load_2.Lambda"},
      {3, "<stdin>:4: 'gains.load_1.A': unknown name: fixed by the problem at the start gains' "
          "value 1"},
      {4, "<stdin>:5: 'gains.load_1.K': unknown name: tied with other subsystems: name it "
          "'load_1+load_2.K'"},
      {5, "<stdin>:6: 'gains.load_1+load_2.K': expected a gain > 0, found -5"},
      {6, "<stdin>:7: 'gain': unknown key"},
      {7, "<stdin>:8: 'gains.load_1+load_2.K': given twice"},
      {8, "<stdin>:9: 'gains.load_1+load_2.K': expected a number, found \\\"5\\\""},
      {9, "<stdin>:10: not a JSON object"},
  };
  for (const auto& [i, text] : expected) {
    EXPECT_EQ(answers[i].rfind("{\"error\":\"problem " + run.problem + ": ", 0), 0u) << answers[i];
    EXPECT_NE(answers[i].find(text), std::string::npos) << answers[i] << "\nexpected: " << text;
    EXPECT_EQ(answers[i].find("\"cost\""), std::string::npos) << answers[i];
  }
}

TEST(EvaluateCliTest, GainsFileIsEvaluatedAsTuneDoes) {
  const TinyRun& run = Tuned();
  const fs::path dir = fs::path(run.history).parent_path();
  // The tuned file: its cost is the one in its provenance (the re-check of the best point).
  const CliResult tuned = RunNinatune("evaluate --problem " + run.problem + " --gains " +
                                      (dir / "tuned.yaml").string() + " --threads 2");
  ASSERT_EQ(tuned.exit_code, 0) << tuned.output;
  const std::string objective = [&] {
    const std::string text = ReadAll((dir / "tuned.yaml").string());
    const std::size_t at = text.find("\n  objective: ") + 14;
    return text.substr(at, text.find('\n', at) - at);
  }();
  EXPECT_EQ(Field(tuned.output, "cost"), objective);
  EXPECT_EQ(Field(tuned.output, "in_bounds"), "true");
  // A continuous-only problem: the stability block says the slowest rate was not searched.
  EXPECT_NE(ReadAll((dir / "tuned.yaml").string())
                .find("  max_safe_sample_time: null  # continuous-only problem: not searched"),
            std::string::npos);
  // A gain the problem keeps fixed must match the start gains.
  std::string text = ReadAll((dir / "tuned.yaml").string());
  const std::string changed = std::regex_replace(text, std::regex("theta_s: 6\\b"), "theta_s: 7",
                                                 std::regex_constants::format_first_only);
  ASSERT_NE(changed, text);
  tuners::testing::WriteText(dir / "fixed_changed.yaml", changed);
  const CliResult fixed = RunNinatune("evaluate --problem " + run.problem + " --gains " +
                                      (dir / "fixed_changed.yaml").string());
  EXPECT_EQ(fixed.exit_code, 2);
  EXPECT_NE(fixed.output.find("fixed_changed.yaml: 'load_1.theta_s': the problem keeps this "
                              "gain fixed at 6"),
            std::string::npos)
      << fixed.output;
  EXPECT_EQ(fixed.output.find("\"cost\""), std::string::npos);
  // Neither or both of --gains and --stdin.
  EXPECT_EQ(RunNinatune("evaluate --problem " + run.problem).exit_code, 2);
}

TEST(VerifySampleRateCliTest, JsonCarriesTheSlowestSafeSamplePeriod) {
  // The rig's tuned gains run at 1 kHz: verify searches the slowest safe rate by default.
  const fs::path dir = FreshDirectory("verify_rate");
  const std::string json = (dir / "v.json").string();
  const CliResult r = RunNinatune("verify --plant " + SourcePath("configs/plants/rig_2kg.yaml") +
                                  " --gains " + SourcePath("configs/gains/rig_tuned.yaml") +
                                  " --threads 2 --json " + json);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("max safe T_c = "), std::string::npos) << r.output;
  const std::string text = ReadAll(json);
  const std::string value = Field(text, "max_safe_sample_time");
  ASSERT_NE(value, "null") << text;
  EXPECT_GE(std::stod(value), 1e-3);  // verify's own check holds at the gains' 1 ms
  EXPECT_NE(text.find("\"max_safe_sample_time_search\":{\"known\":true"), std::string::npos);
  // Off on request: no key.
  const CliResult off = RunNinatune("verify --plant " + SourcePath("configs/plants/rig_2kg.yaml") +
                                    " --gains " + SourcePath("configs/gains/rig_tuned.yaml") +
                                    " --sample-rate off --json " + json);
  ASSERT_EQ(off.exit_code, 0) << off.output;
  EXPECT_EQ(ReadAll(json).find("max_safe_sample_time"), std::string::npos);
  EXPECT_EQ(RunNinatune("verify --plant x --gains y --sample-rate sometimes").exit_code, 2);
}

}  // namespace
}  // namespace ninatune::testing
