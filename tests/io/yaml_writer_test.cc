// The one YAML writer (src/io/yaml_writer.h): layout, scalar spelling, and that what it
// writes reads back through the strict reader as the same values.
#include "src/io/yaml_writer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "src/core/check.h"
#include "src/io/yaml_reader.h"

namespace ninatune::io {
namespace {

using Object = JsonValue::Object;

TEST(YamlWriterTest, WritesBlockMapsFlowValuesAndComments) {
  const JsonValue document(Object{
      {"controller",
       Object{{"type", "nina"},
              {"sample_time", JsonValue(0.001).Comment("s")},
              {"inverse_map", JsonValue(Object{{"k_s", 927.0}, {"k_d", 1.54}}).Flow()},
              {"subsystems", JsonValue(JsonValue::Array{
                                           JsonValue(Object{{"name", "load_1"}, {"K", 2.5}}).Flow(),
                                           JsonValue(Object{{"name", "motor_1"}, {"K", 0.1}}).Flow()})
                                 .Comment("per side")},
              {"empty", JsonValue::EmptyArray()}}}});
  EXPECT_EQ(FormatYaml(document),
            "controller:\n"
            "  type: nina\n"
            "  sample_time: 0.001  # s\n"
            "  inverse_map: {k_s: 927, k_d: 1.54}\n"
            "  subsystems:  # per side\n"
            "    - {name: load_1, K: 2.5}\n"
            "    - {name: motor_1, K: 0.1}\n"
            "  empty: []\n");
}

TEST(YamlWriterTest, SpellsScalarsAsTheReaderReadsThem) {
  const double inf = std::numeric_limits<double>::infinity();
  const JsonValue document(Object{{"whole", 6.0},
                                  {"real", JsonValue(6.0).Real()},
                                  {"tiny", 1e-20},
                                  {"count", 3},
                                  {"flag", false},
                                  {"none", JsonValue()},
                                  {"up", inf},
                                  {"down", -inf},
                                  {"quoted", JsonValue("abc").Quoted()},
                                  {"number_like", "1.5"},
                                  {"bool_like", "true"},
                                  {"colon", "a: b"},
                                  {"comma", JsonValue(std::vector<std::string>{"x, y", "z"}).Flow()},
                                  {"sentence", "free text, with commas (and parentheses)"}});
  EXPECT_EQ(FormatYaml(document),
            "whole: 6\n"
            "real: 6.0\n"
            "tiny: 1e-20\n"
            "count: 3\n"
            "flag: false\n"
            "none: null\n"
            "up: .inf\n"
            "down: -.inf\n"
            "quoted: 'abc'\n"
            "number_like: '1.5'\n"
            "bool_like: 'true'\n"
            "colon: 'a: b'\n"
            "comma: ['x, y', z]\n"
            "sentence: free text, with commas (and parentheses)\n");
}

TEST(YamlWriterTest, RoundTripsThroughTheStrictReader) {
  const double value = 0.1 + 0.2;  // needs 17 digits
  const JsonValue document(Object{
      {"list", JsonValue(JsonValue::Array{
                   JsonValue(Object{{"name", "it's"}, {"x", value}}),
                   JsonValue(std::vector<double>{1.0, -0.0, 2.5e300}).Flow()})},
      {"nested", Object{{"deep", Object{{"a", 1}}}, {"text", "#not a comment"}}}});
  const YamlNode root = YamlNode::Parse(FormatYaml(document), "written.yaml");
  const std::vector<YamlNode> list = root.Get("list").Elements();
  ASSERT_EQ(list.size(), 2u);
  EXPECT_EQ(list[0].GetString("name"), "it's");
  EXPECT_EQ(list[0].GetDouble("x"), value);
  const std::vector<double> numbers = list[1].AsDoubleList();
  ASSERT_EQ(numbers.size(), 3u);
  EXPECT_TRUE(std::signbit(numbers[1]));
  EXPECT_EQ(numbers[2], 2.5e300);
  EXPECT_EQ(root.Get("nested").Get("deep").Get("a").AsInt(), 1);
  EXPECT_EQ(root.Get("nested").GetString("text"), "#not a comment");
}

// A line break inside single quotes folds to a space (YAML 1.2, 7.3.2): a log named
// "new\nline.csv" came back as "new line.csv". Control characters go double-quoted.
TEST(YamlWriterTest, ControlCharactersReadBackAsTheSameBytes) {
  const std::vector<std::string> texts = {"new\nline.csv", "two\n\nbreaks", "tab\tinside",
                                          "end\r", std::string("nul\0x", 5), "\x01\x1f\x7f",
                                          "back\\slash \"q\" \n it's"};
  for (const std::string& text : texts) {
    const JsonValue document(Object{{"block", text}, {"flow", JsonValue(Object{{"n", text}}).Flow()},
                                    {"quoted", JsonValue(text).Quoted()}});
    const std::string written = FormatYaml(document);
    const YamlNode root = YamlNode::Parse(written, "written.yaml");
    EXPECT_EQ(root.GetString("block"), text) << written;
    EXPECT_EQ(root.Get("flow").GetString("n"), text) << written;
    EXPECT_EQ(root.GetString("quoted"), text) << written;
    EXPECT_EQ(YamlNode::Parse("n: " + QuoteYamlString(text) + "\n", "q.yaml").GetString("n"), text);
  }
}

// YAML is Unicode: a log path with a byte that is not UTF-8 made a plant file that Python's
// yaml.safe_load refused ("unacceptable character #x00ff"). Such bytes are written as U+FFFD,
// as the JSON writer does; valid UTF-8 (accents, CJK, emoji) is kept as it is.
TEST(YamlWriterTest, BytesThatAreNotUtf8AreWrittenAsTheReplacementCharacter) {
  const std::string replacement = "\xEF\xBF\xBD";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"a\xff" "b.csv", "a" + replacement + "b.csv"},
      {"cut\xE2\x82", "cut" + replacement + replacement},
      {"over\xC0\xAF", "over" + replacement + replacement},
      {"surrogate\xED\xA0\x80", "surrogate" + replacement + replacement + replacement},
      {"\xff: key", replacement + ": key"},
      {"\xC3\xA9\xE6\xB8\xAC\xF0\x9F\x98\x80 ok", "\xC3\xA9\xE6\xB8\xAC\xF0\x9F\x98\x80 ok"}};
  for (const auto& [text, expected] : cases) {
    const std::string written = FormatYaml(JsonValue(Object{{"log", text}, {text, 1}}));
    const YamlNode root = YamlNode::Parse(written, "written.yaml");
    EXPECT_EQ(root.GetString("log"), expected) << written;
    EXPECT_EQ(root.Get(expected).AsInt(), 1) << written;
  }
}

TEST(YamlWriterTest, NestsCarriedBlocksAndWritesMapsInLists) {
  const JsonValue document(Object{
      {"provenance", JsonValue::CarriedYaml("tool: ninatune tune\nseed: 1\n")},
      {"runs", JsonValue(JsonValue::Array{JsonValue(Object{{"a", 1}, {"b", Object{{"c", 2}}}})})}});
  EXPECT_EQ(FormatYaml(document),
            "provenance:\n"
            "  tool: ninatune tune\n"
            "  seed: 1\n"
            "runs:\n"
            "  - a: 1\n"
            "    b:\n"
            "      c: 2\n");
}

TEST(YamlWriterTest, RejectsWhatYamlCannotHold) {
  EXPECT_THROW(FormatYaml(JsonValue(1.0)), core::InvariantError);
  const JsonValue commented_in_flow(
      Object{{"m", JsonValue(Object{{"a", JsonValue(1).Comment("no")}}).Flow()}});
  EXPECT_THROW(FormatYaml(commented_in_flow), core::InvariantError);
  EXPECT_THROW(FormatJson(JsonValue::CarriedYaml("a: 1\n")), core::InvariantError);
  EXPECT_THROW(FormatYaml(JsonValue(Object{{"p", JsonValue::CarriedYaml("- not a map\n")}})),
               core::InvariantError);
}

TEST(YamlWriterTest, PlainScalarRuleFollowsTheContext) {
  EXPECT_TRUE(IsPlainYamlScalar("load_1", YamlContext::kFlow));
  EXPECT_TRUE(IsPlainYamlScalar("a, b", YamlContext::kBlock));
  EXPECT_FALSE(IsPlainYamlScalar("a, b", YamlContext::kFlow));
  EXPECT_FALSE(IsPlainYamlScalar("", YamlContext::kBlock));
  EXPECT_FALSE(IsPlainYamlScalar("-x", YamlContext::kBlock));
  EXPECT_FALSE(IsPlainYamlScalar("null", YamlContext::kBlock));
  EXPECT_FALSE(IsPlainYamlScalar("1e5", YamlContext::kBlock));
  EXPECT_FALSE(IsPlainYamlScalar("two\nlines", YamlContext::kBlock));
  EXPECT_FALSE(IsPlainYamlScalar("x #y", YamlContext::kBlock));
}

}  // namespace
}  // namespace ninatune::io
