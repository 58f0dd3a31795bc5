// The tuning history as `tune --resume` reads it back (tuners/tuning_history.h): through the
// one bounded reader (io::ReadTextFile, NINATUNE_MAX_INPUT_MB), every defect named by file,
// line and key, and a written history read back value for value.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include "src/core/input_error.h"
#include "tests/app/cli_runner.h"
#include "tuners/tuning_history.h"

namespace ninatune::tuners {
namespace {

namespace fs = std::filesystem;

const HistoryHeader kHeader{"abc123", 7, 2, 10};

void Write(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// The message of the core::InputError that reading `path` throws ("" when none is thrown).
std::string ReadError(const fs::path& path, const HistoryHeader& header = kHeader) {
  try {
    ReadHistory(path.string(), header);
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

CandidateEvaluation Evaluation(double cost, bool feasible) {
  CandidateEvaluation e;
  e.cost = cost;
  e.feasible = feasible;
  e.constraints = {-0.5, 1e-300, std::numeric_limits<double>::infinity()};
  e.scenario_costs = {cost};
  e.failures = {0, 1, 0, 0, 0};
  e.outcomes.resize(1);
  return e;
}

TEST(TuningHistoryTest, WrittenLinesReadBackValueForValue) {
  const fs::path dir = testing::FreshDirectory("history_roundtrip");
  // Extreme but valid decision values and costs: the shortest round-trip decimal of each.
  const std::vector<double> x0 = {-0.0, 300.0};
  const std::vector<double> x1 = {-307.5, 1e-300};
  const std::string text = FormatHistoryHeader(kHeader) +
                           FormatHistoryLine(0, "start", x0, {"load_1.K", "load_1.B"},
                                             Evaluation(1e300, true), 1) +
                           FormatHistoryLine(1, "lhs", x1, {"load_1.K", "load_1.B"},
                                             Evaluation(5e-324, false), 3) +
                           FormatHistoryLine(2, "lhs", x1, {"load_1.K", "load_1.B"},
                                             Evaluation(-std::numeric_limits<double>::infinity(), false), 3);
  Write(dir / "h.jsonl", text);
  std::size_t complete = 0;
  const std::vector<RecordedEvaluation> back = ReadHistory((dir / "h.jsonl").string(), kHeader, &complete);
  ASSERT_EQ(back.size(), 3u);
  EXPECT_EQ(complete, text.size());
  EXPECT_EQ(back[0].x, x0);
  EXPECT_TRUE(std::signbit(back[0].x[0]));
  EXPECT_EQ(back[0].cost, 1e300);
  EXPECT_TRUE(back[0].feasible);
  EXPECT_EQ(back[1].x, x1);
  EXPECT_EQ(back[1].cost, 5e-324);
  EXPECT_FALSE(back[1].feasible);
  // An overflowing constraint (a tiny K against a huge K_min) and cost replay exactly.
  EXPECT_EQ(back[1].constraints,
            (std::vector<double>{-0.5, 1e-300, std::numeric_limits<double>::infinity()}));
  EXPECT_EQ(back[1].failures[1], 1);
  EXPECT_EQ(back[1].simulations, 3);
  EXPECT_EQ(back[2].cost, -std::numeric_limits<double>::infinity());
}

// The seed was read back through a double: a history of seed 2^64 - 1 (or any seed above
// 2^53) could not be resumed ("written with another seed"), and the cast was undefined.
TEST(TuningHistoryTest, EverySeedReadsBack) {
  const fs::path dir = testing::FreshDirectory("history_seed");
  for (const std::uint64_t seed : {std::uint64_t{0}, (std::uint64_t{1} << 53) + 1,
                                   std::numeric_limits<std::uint64_t>::max()}) {
    const HistoryHeader header{"abc123", seed, 2, 10};
    Write(dir / "h.jsonl", FormatHistoryHeader(header));
    EXPECT_EQ(ReadError(dir / "h.jsonl", header), "") << seed;
    EXPECT_NE(ReadError(dir / "h.jsonl", {"abc123", seed - 1, 2, 10}), "") << seed;
  }
}

TEST(TuningHistoryTest, AHistoryAboveTheInputLimitIsRefusedByItsSizeNamingTheVariable) {
  const fs::path dir = testing::FreshDirectory("history_limit");
  std::string text = FormatHistoryHeader(kHeader);
  // 2 MiB of well-formed evaluation lines: only the size is wrong.
  const std::string line = FormatHistoryLine(0, "lhs", {0.5, 0.5}, {"a", "b"}, Evaluation(1, true), 1);
  for (int i = 0; text.size() < (std::size_t{2} << 20); ++i) {
    text += FormatHistoryLine(i, "lhs", {0.5, 0.5}, {"a", "b"}, Evaluation(1, true), 1);
  }
  Write(dir / "big.jsonl", text);
  ::setenv("NINATUNE_MAX_INPUT_MB", "1", 1);
  const std::string message = ReadError(dir / "big.jsonl");
  ::unsetenv("NINATUNE_MAX_INPUT_MB");
  EXPECT_NE(message.find((dir / "big.jsonl").string()), std::string::npos) << message;
  EXPECT_NE(message.find("--resume"), std::string::npos) << message;
  EXPECT_NE(message.find("the limit is 1 MiB (set NINATUNE_MAX_INPUT_MB"), std::string::npos)
      << message;
  EXPECT_FALSE(line.empty());
  // Under the default limit the same file reads.
  EXPECT_EQ(ReadError(dir / "big.jsonl"), "");
}

TEST(TuningHistoryTest, DefectsNameTheFileLineAndKey) {
  const fs::path dir = testing::FreshDirectory("history_defects");
  const std::string header = FormatHistoryHeader(kHeader);
  const std::string good = FormatHistoryLine(0, "start", {0.5, 0.5}, {"a", "b"}, Evaluation(1, true), 1);
  struct Case {
    std::string name, text, expected;
  };
  const std::vector<Case> cases = {
      {"missing.jsonl", "", "does not exist"},
      {"empty.jsonl", "", "empty history"},
      {"other.jsonl", FormatHistoryHeader({"zzz", 7, 2, 10}), ":1: 'problem_hash': "},
      {"seed.jsonl", FormatHistoryHeader({"abc123", 8, 2, 10}), ":1: 'seed': "},
      {"text.jsonl", header + "{\"eval\":0,\"x\":[0.5,oops]}\n", ":2: 'x': expected a number"},
      {"cost.jsonl", header + std::string(good).replace(good.find("\"cost\":1"), 8, "\"cost\":\"1\""),
       ":2: 'cost': expected a number"},
      // A decision vector of another length than the problem's is no point of this search.
      {"dimension.jsonl",
       header + FormatHistoryLine(0, "start", {0.5, 0.5, 0.5}, {"a", "b", "c"}, Evaluation(1, true), 1),
       ":2: 'x': expected 2 values (the problem's decision variables), found 3"},
      {"order.jsonl", header + FormatHistoryLine(1, "start", {0.5, 0.5}, {"a", "b"}, Evaluation(1, true), 1),
       ":2: 'eval': expected evaluation 0, found 1"},
      {"directory.jsonl", "", "is a directory"},
  };
  for (const Case& c : cases) {
    if (c.name == "directory.jsonl") {
      fs::create_directories(dir / c.name);
    } else if (c.name != "missing.jsonl") {
      Write(dir / c.name, c.text);
    }
    const std::string message = ReadError(dir / c.name);
    EXPECT_NE(message.find((dir / c.name).string()), std::string::npos) << c.name << ": " << message;
    EXPECT_NE(message.find(c.expected), std::string::npos) << c.name << ": " << message;
  }
}

}  // namespace
}  // namespace ninatune::tuners
