#include "src/io/yaml_reader.h"
#include "src/io/yaml_writer.h"

#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <numbers>
#include <random>

#include "tests/io/io_test_util.h"

namespace ninatune::io {
namespace {

using testing::ScratchDir;
using testing::ThrowsInputError;

YamlNode Parse(const std::string& text) { return YamlNode::Parse(text, "test.yaml"); }

TEST(YamlReaderTest, MissingFileNamesThePath) {
  ScratchDir dir;
  const std::string path = dir.File("absent.yaml");
  EXPECT_TRUE(ThrowsInputError([&] { YamlNode::LoadFile(path); }, path, 0, "", "does not exist"));
}

TEST(YamlReaderTest, DirectoryInsteadOfFileIsRejected) {
  ScratchDir dir;
  const std::string path = dir.path().string();
  EXPECT_TRUE(ThrowsInputError([&] { YamlNode::LoadFile(path); }, path, 0, "", "is a directory"));
}

TEST(YamlReaderTest, EmptyAndCommentOnlyFilesAreRejected) {
  ScratchDir dir;
  const std::string empty = dir.Write("empty.yaml", "");
  const std::string comments = dir.Write("comments.yaml", "# nothing here\n\n");
  EXPECT_TRUE(ThrowsInputError([&] { YamlNode::LoadFile(empty); }, empty, 0, "", "empty"));
  EXPECT_TRUE(ThrowsInputError([&] { YamlNode::LoadFile(comments); }, comments, 0, "", "empty"));
}

TEST(YamlReaderTest, SyntaxErrorReportsFileAndLine) {
  ScratchDir dir;
  const std::string path = dir.Write("bad.yaml", "a: 1\nb: [1, 2\nc: 3\n");
  EXPECT_TRUE(
      ThrowsInputError([&] { YamlNode::LoadFile(path); }, path, 3, "", "YAML syntax error"));
}

TEST(YamlReaderTest, DuplicateKeyIsRejectedAtItsSecondLine) {
  EXPECT_TRUE(
      ThrowsInputError([] { Parse("a: 1\nb: 2\na: 3\n"); }, "test.yaml", 3, "a", "duplicate key"));
  EXPECT_TRUE(ThrowsInputError([] { Parse("top:\n  list:\n    - {x: 1, x: 2}\n"); }, "test.yaml", 3,
                               "top.list[0].x", "duplicate key"));
}

TEST(YamlReaderTest, NonScalarKeysAndSeveralDocumentsAreRejected) {
  EXPECT_TRUE(ThrowsInputError([] { Parse("? [a, b]\n: 1\n"); }, "test.yaml", 1, "",
                               "map keys must be plain names"));
  EXPECT_TRUE(ThrowsInputError([] { Parse("a: 1\n---\nb: 2\n"); }, "test.yaml", 3, "",
                               "expected one YAML document, found 2"));
}

// An alias inside the node it names makes a cycle (yaml-cpp builds it); deep nesting makes a
// walk as deep. Either is refused at a stated depth, not followed until the stack runs out
// (the scenario fuzzer's stack overflow under AddressSanitizer).
TEST(YamlReaderTest, CyclicAliasIsRejectedNotFollowed) {
  for (const char* text : {"a: &x [*x]\n", "a: &x {b: *x}\n", "- &x [1, [2, *x]]\n"}) {
    SCOPED_TRACE(text);
    EXPECT_TRUE(ThrowsInputError([&] { Parse(text); }, "test.yaml", 1, "", "nests deeper than"));
  }
}

TEST(YamlReaderTest, NestingDepthIsLimitedAndNamed) {
  const auto nested = [](int depth) {
    return "a: " + std::string(static_cast<std::size_t>(depth), '[') + "1" +
           std::string(static_cast<std::size_t>(depth), ']') + "\n";
  };
  EXPECT_NO_THROW(Parse(nested(kMaxYamlDepth - 2)));
  EXPECT_TRUE(ThrowsInputError([&] { Parse(nested(kMaxYamlDepth + 1)); }, "test.yaml", 1, "",
                               "nests deeper than"));
  EXPECT_TRUE(ThrowsInputError([&] { Parse(nested(100000)); }, "test.yaml", 1, "",
                               "nests deeper than"));
}

TEST(YamlReaderTest, UnknownKeyIsNamedWithTheAllowedKeys) {
  const YamlNode root = Parse("plant:\n  model: x\n  colour: red\n");
  const YamlNode plant = root.Get("plant");
  EXPECT_TRUE(ThrowsInputError(
      [&] {
        plant.ExpectKeys({"model", "parameters"});
      },
      "test.yaml", 3, "plant.colour",
      "unknown key 'colour'; allowed keys here: model, parameters"));
  EXPECT_NO_THROW(plant.ExpectKeys({"model", "colour"}));
}

TEST(YamlReaderTest, MissingKeyIsReportedAtTheMapWithItsPath) {
  const YamlNode root = Parse("# comment\nplant:\n  model: x\n");
  const YamlNode plant = root.Get("plant");
  EXPECT_EQ(plant.line(), 2);
  EXPECT_EQ(plant.key_path(), "plant");
  EXPECT_TRUE(ThrowsInputError([&] { plant.Get("parameters"); }, "test.yaml", 2, "plant.parameters",
                               "missing required key 'parameters'"));
  EXPECT_FALSE(plant.Has("parameters"));
  EXPECT_TRUE(plant.Has("model"));
}

TEST(YamlReaderTest, ListIndicesAppearInTheKeyPath) {
  const YamlNode root = Parse("s:\n  - {K: 1}\n  - {K: 2}\n  - {K: -3}\n");
  const std::vector<YamlNode> entries = root.Get("s").Elements();
  ASSERT_EQ(entries.size(), 3u);
  EXPECT_EQ(entries[1].GetDouble("K"), 2.0);
  EXPECT_TRUE(ThrowsInputError([&] { entries[2].GetDouble("K", NumberRule::Positive()); },
                               "test.yaml", 4, "s[2].K", "expected a number > 0, found -3"));
}

TEST(YamlReaderTest, NumbersMustBePlainFiniteScalars) {
  const YamlNode root = Parse(
      "quoted: '1.5'\ninf: .inf\nnan: .nan\nhuge: 1e999\ntext: abc\nnothing:\nlist: [1]\n"
      "plus: +2.5\nexp: -3e-2\nhex: 0x10\n");
  EXPECT_TRUE(ThrowsInputError([&] { root.GetDouble("quoted"); }, "test.yaml", 1, "quoted",
                               "expected a number, found the quoted string '1.5'"));
  EXPECT_TRUE(ThrowsInputError([&] { root.GetDouble("inf"); }, "test.yaml", 2, "inf",
                               "expected a finite number"));
  EXPECT_TRUE(ThrowsInputError([&] { root.GetDouble("nan"); }, "test.yaml", 3, "nan",
                               "expected a finite number"));
  EXPECT_TRUE(ThrowsInputError([&] { root.GetDouble("huge"); }, "test.yaml", 4, "huge",
                               "expected a finite number"));
  EXPECT_TRUE(ThrowsInputError([&] { root.GetDouble("text"); }, "test.yaml", 5, "text",
                               "expected a number, found the string 'abc'"));
  EXPECT_TRUE(ThrowsInputError([&] { root.GetDouble("nothing"); }, "test.yaml", 6, "nothing",
                               "expected a number, found null"));
  EXPECT_TRUE(ThrowsInputError([&] { root.GetDouble("list"); }, "test.yaml", 7, "list",
                               "expected a number, found a list of 1 entry"));
  EXPECT_EQ(root.GetDouble("plus"), 2.5);
  EXPECT_EQ(root.GetDouble("exp"), -3e-2);
  EXPECT_TRUE(ThrowsInputError([&] { root.GetDouble("hex"); }, "test.yaml", 10, "hex",
                               "expected a number"));
}

TEST(YamlReaderTest, NumberRulesSayWhatWasExpected) {
  const YamlNode root = Parse("zero: 0\nneg: -1\nbig: 7\n");
  EXPECT_TRUE(ThrowsInputError([&] { root.GetDouble("zero", NumberRule::Positive()); }, "test.yaml",
                               1, "zero", "expected a number > 0, found 0"));
  EXPECT_EQ(root.GetDouble("zero", NumberRule::NonNegative()), 0.0);
  EXPECT_TRUE(ThrowsInputError([&] { root.GetDouble("neg", NumberRule::NonNegative()); },
                               "test.yaml", 2, "neg", "expected a number >= 0, found -1"));
  EXPECT_TRUE(ThrowsInputError([&] { root.GetDouble("big", NumberRule::Between(0, 5)); },
                               "test.yaml", 3, "big", "in [0, 5], found 7"));
  EXPECT_EQ(root.GetDoubleOr("absent", 4.5), 4.5);
  EXPECT_FALSE(root.FindDouble("absent").has_value());
}

// Integers are decimal, as on the command line: a leading zero is not octal, and hex or
// octal prefixes (yaml-cpp's own conversion reads 010 as 8 and 0x10 as 16) are refused.
TEST(YamlReaderTest, IntegersAreDecimalOnly) {
  const YamlNode root = Parse("lead: 010\nhex: 0x10\noct: 0o10\n");
  EXPECT_EQ(root.Get("lead").AsInt(), 10);
  EXPECT_EQ(root.Get("lead").AsUint64(), 10u);
  EXPECT_TRUE(ThrowsInputError([&] { root.Get("hex").AsInt(); }, "test.yaml", 2, "hex",
                               "expected an integer, found the string '0x10'"));
  EXPECT_TRUE(ThrowsInputError([&] { root.Get("oct").AsUint64(); }, "test.yaml", 3, "oct",
                               "expected a non-negative integer, found the string '0o10'"));
}

TEST(YamlReaderTest, IntegersBooleansStringsAndChoices) {
  const YamlNode root = Parse(
      "n: 12\nfrac: 1.5\nneg: -3\nseed: 18446744073709551615\nyes_word: yes\nflag: false\n"
      "name: 'quoted: text'\nkind: rod\n");
  EXPECT_EQ(root.Get("n").AsInt(), 12);
  EXPECT_TRUE(ThrowsInputError([&] { root.Get("frac").AsInt(); }, "test.yaml", 2, "frac",
                               "expected an integer, found the number 1.5"));
  EXPECT_TRUE(ThrowsInputError([&] { root.Get("neg").AsInt(0); }, "test.yaml", 3, "neg",
                               "expected an integer in [0, "));
  EXPECT_EQ(root.Get("seed").AsUint64(), std::numeric_limits<std::uint64_t>::max());
  EXPECT_TRUE(ThrowsInputError([&] { root.Get("neg").AsUint64(); }, "test.yaml", 3, "neg",
                               "expected a non-negative integer"));
  EXPECT_TRUE(ThrowsInputError([&] { root.Get("yes_word").AsBool(); }, "test.yaml", 5, "yes_word",
                               "expected true or false, found the string 'yes'"));
  EXPECT_FALSE(root.GetBoolOr("flag", true));
  EXPECT_TRUE(root.GetBoolOr("absent", true));
  EXPECT_EQ(root.GetString("name"), "quoted: text");
  EXPECT_TRUE(ThrowsInputError(
      [&] {
        root.Get("kind").AsChoice({"point_mass", "uniform_rod"});
      },
      "test.yaml", 8, "kind", "expected one of point_mass, uniform_rod, found the string 'rod'"));
}

TEST(YamlReaderTest, DoubleListsCheckLengthAndEntries) {
  const YamlNode root = Parse("v: [1, 2.5, -3]\nbad:\n  - 1\n  - x\n");
  EXPECT_EQ(root.Get("v").AsDoubleList(), (std::vector<double>{1, 2.5, -3}));
  EXPECT_TRUE(ThrowsInputError([&] { root.Get("v").AsDoubleList(NumberRule::Any(), 2); },
                               "test.yaml", 1, "v",
                               "expected a list of 2 numbers, found a list of 3"));
  EXPECT_TRUE(ThrowsInputError([&] { root.Get("v").AsDoubleList(NumberRule::NonNegative()); },
                               "test.yaml", 1, "v[2]", "expected a number >= 0, found -3"));
  EXPECT_TRUE(ThrowsInputError([&] { root.Get("bad").AsDoubleList(); }, "test.yaml", 4, "bad[1]",
                               "expected a number, found the string 'x'"));
}

TEST(YamlReaderTest, FormatDoubleRoundTripsBitForBit) {
  std::mt19937_64 random(20240601);
  std::vector<double> values = {0.0,
                                -0.0,
                                1.0,
                                0.1,
                                1e-300,
                                5e-324,
                                1.7976931348623157e308,
                                927.0,
                                6.79e-2,
                                std::numbers::pi / 6};
  for (int i = 0; i < 2000; ++i) {
    const double v = std::bit_cast<double>(random());
    if (std::isfinite(v)) values.push_back(v);
  }
  for (const double v : values) {
    const std::string text = FormatDouble(v);
    const YamlNode node = Parse("x: " + text + "\n");
    EXPECT_EQ(std::bit_cast<std::uint64_t>(node.GetDouble("x")), std::bit_cast<std::uint64_t>(v))
        << text;
  }
  EXPECT_EQ(FormatDouble(std::numeric_limits<double>::infinity()), ".inf");
  EXPECT_EQ(FormatDouble(std::numeric_limits<double>::quiet_NaN()), ".nan");
}

// FormatReal: the same double back, always with a decimal point (a real to readers that type
// scalars by their spelling), and the shortest text otherwise.
TEST(YamlReaderTest, FormatRealSpellsEveryNumberAsARealAndRoundTrips) {
  std::mt19937_64 random(20240602);
  std::vector<double> values = {
      0.0, -0.0, 1.0, 6.0, -12.0, 1e20, 5e-324, 1e-300, 0.1, 927.0, 1.7976931348623157e308, 1e-5};
  for (int i = 0; i < 2000; ++i) {
    const double v = std::bit_cast<double>(random());
    if (std::isfinite(v)) values.push_back(v);
  }
  for (const double v : values) {
    const std::string text = FormatReal(v);
    EXPECT_NE(text.find('.'), std::string::npos) << text;
    const YamlNode node = Parse("x: " + text + "\n");
    EXPECT_EQ(std::bit_cast<std::uint64_t>(node.GetDouble("x")), std::bit_cast<std::uint64_t>(v))
        << text;
  }
  EXPECT_EQ(FormatReal(0.0), "0.0");
  EXPECT_EQ(FormatReal(-0.0), "-0.0");
  EXPECT_EQ(FormatReal(6.0), "6.0");
  EXPECT_EQ(FormatReal(1e20), "1.0e+20");
  EXPECT_EQ(FormatReal(5e-324), "5.0e-324");
  EXPECT_EQ(FormatReal(0.25), "0.25");
  EXPECT_EQ(FormatReal(1.5e-7), "1.5e-07");
  EXPECT_EQ(FormatReal(std::numeric_limits<double>::infinity()), ".inf");
  EXPECT_EQ(FormatReal(-std::numeric_limits<double>::infinity()), "-.inf");
}

TEST(YamlReaderTest, CarriedThroughBlocksReparseWhenNested) {
  const YamlNode root = Parse(
      "identification:\n  logs: [run1.csv, 'run 2.csv']\n  fit:\n    q_load: 93.5\n"
      "  note: |\n    two lines\n    of text\n");
  const std::string text = root.Get("identification").ToYamlText();
  CheckYamlMapText(text, "test");
  const YamlNode again = Parse("outer:\n  identification:\n" + IndentYaml(text, 4));
  const YamlNode block = again.Get("outer").Get("identification");
  EXPECT_EQ(block.ToYamlText(), text);
  EXPECT_EQ(block.Get("fit").GetDouble("q_load"), 93.5);
  EXPECT_EQ(block.GetString("note"), "two lines\nof text\n");
  EXPECT_EQ(QuoteYamlString("it's"), "'it''s'");
  EXPECT_EQ(Parse("n: " + QuoteYamlString("it's: #1") + "\n").GetString("n"), "it's: #1");
}

// A file named inside a config is resolved against the config's directory and, when it is
// missing or a directory, reported at the config's line and key with the resolved path.
TEST(YamlReaderTest, ReferencedFilesAreResolvedAndCheckedWhereTheyAreNamed) {
  ScratchDir dir;
  std::filesystem::create_directories(dir.path() / "configs" / "plants");
  std::filesystem::create_directories(dir.path() / "configs" / "tune");
  const std::string plant = dir.Write("configs/plants/p.yaml", "plant: {}\n");
  const std::string config = dir.Write(
      "configs/tune/problem.yaml",
      "tuning:\n  plant: ../plants/p.yaml\n  gains: ../gains/absent.yaml\n  folder: ../plants\n"
      "  absolute: " + plant + "\n  empty: ''\n");
  const YamlNode root = YamlNode::Parse(testing::ReadText(config), config);
  const YamlNode t = root.Get("tuning");
  EXPECT_EQ(ReferencedFile(t.Get("plant"), "a plant file"), plant);
  EXPECT_EQ(ReferencedFile(t.Get("absolute"), "a plant file"), plant);
  const std::string absent = dir.File("configs/gains/absent.yaml");
  EXPECT_TRUE(ThrowsInputError([&] { ReferencedFile(t.Get("gains"), "a gains file"); }, config, 3,
                               "tuning.gains",
                               "expected a gains file; the file " + absent + " does not exist"));
  EXPECT_TRUE(ThrowsInputError([&] { ReferencedFile(t.Get("folder"), "a plant file"); }, config, 4,
                               "tuning.folder", dir.File("configs/plants") + " is a directory"));
  EXPECT_TRUE(ThrowsInputError([&] { ReferencedFile(t.Get("empty"), "a plant file"); }, config, 6,
                               "tuning.empty", "empty path"));
}

}  // namespace
}  // namespace ninatune::io
