// Strict schema reading of YAML files (STYLE.md habits 6 and 13): every config ninatune loads
// goes through YamlNode, so every bad input ends in one core::InputError that names the file,
// the 1-based line, the key path (`controller.subsystems[2].K`, list indices from 0) and what
// was expected versus what was found.
//
// What "strict" means here:
//   - a file that is missing, a directory, unreadable, empty (or only comments), holds more
//     than one document, or does not parse is an error;
//   - a map may not repeat a key (yaml-cpp 0.7 keeps both entries silently; the loader walks
//     the whole document once and rejects the second one), and keys must be plain strings;
//   - numbers are plain scalars (`1.5`, `-2e-3`, `+4`); a quoted "1.5" is a string, not a
//     number; `.inf`/`.nan` and anything that overflows are rejected (every number must be
//     finite); integers must be written without a fraction or exponent;
//   - booleans are `true`/`false` (also `True`, `TRUE`, `False`, `FALSE`), not yes/no/on/off;
//   - unknown keys are rejected by ExpectKeys, which lists the allowed ones;
//   - an explicit null (`key:` with nothing after it, or `~`) is not "absent": it is a value
//     of the wrong type wherever one is expected;
//   - lists and maps nest at most kMaxYamlDepth deep, and an alias may not name a node that
//     contains it (a cycle).
//
// yaml-cpp stays inside yaml_reader.cc (STYLE.md habit 1): YamlNode is an opaque handle.
// Thread safety: a YamlNode is an immutable view; copies share the parsed document, which is
// never modified, so distinct threads may read distinct copies (yaml-cpp itself does not
// promise concurrent reads of one node, so do not share one YamlNode object across threads).
#pragma once

#include <cstdint>
#include <initializer_list>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace ninatune::io {

// The deepest nesting of lists and maps a document may have; ninatune's own files use 6.
inline constexpr int kMaxYamlDepth = 64;

// What a number must satisfy besides being finite. Bounds are inclusive.
struct NumberRule {
  enum class Sign { kAny, kPositive, kNonNegative };
  Sign sign = Sign::kAny;
  std::optional<double> min;
  std::optional<double> max;

  static NumberRule Any() { return {}; }
  static NumberRule Positive() { return {Sign::kPositive, std::nullopt, std::nullopt}; }
  static NumberRule NonNegative() { return {Sign::kNonNegative, std::nullopt, std::nullopt}; }
  static NumberRule Between(double lo, double hi) { return {Sign::kAny, lo, hi}; }

  // Empty when `value` satisfies the rule, else e.g. "expected a number > 0, found -1".
  std::string Problem(double value) const;
};

class YamlNode {
 public:
  enum class Kind { kNull, kScalar, kList, kMap };

  // Loads the single YAML document in `path`. Throws core::InputError (see the file comment).
  static YamlNode LoadFile(const std::string& path);
  // Parses `text` as if it were the file `source_name` (for tests and in-memory documents).
  static YamlNode Parse(const std::string& text, const std::string& source_name);

  YamlNode(const YamlNode&);
  YamlNode& operator=(const YamlNode&);
  YamlNode(YamlNode&&) noexcept;
  YamlNode& operator=(YamlNode&&) noexcept;
  ~YamlNode();

  const std::string& file() const;
  // Dotted key path from the document root ("" for the root itself).
  const std::string& key_path() const;
  // 1-based line of this node (of its key, for a map value); 0 when unknown.
  int line() const;

  Kind kind() const;
  bool IsNull() const { return kind() == Kind::kNull; }
  bool IsScalar() const { return kind() == Kind::kScalar; }
  bool IsList() const { return kind() == Kind::kList; }
  bool IsMap() const { return kind() == Kind::kMap; }
  // For messages: "a map", "a list of 3 entries", "the number 4", "the string 'abc'", "null".
  std::string Describe() const;

  // Throws core::InputError at this node: "<file>:<line>: '<key_path>': <message>".
  [[noreturn]] void Fail(const std::string& message) const;

  // --- maps --------------------------------------------------------------------------------
  void ExpectMap() const;
  // ExpectMap, then reject any key not in `allowed` (naming the key and listing `allowed`).
  void ExpectKeys(std::initializer_list<std::string_view> allowed) const;
  void ExpectKeys(const std::vector<std::string>& allowed) const;
  bool Has(std::string_view key) const;
  // The value under `key`; a missing key is an error at this map's line.
  YamlNode Get(std::string_view key) const;
  std::optional<YamlNode> Find(std::string_view key) const;
  // Keys in file order.
  std::vector<std::string> Keys() const;
  // Key/value pairs in file order.
  std::vector<std::pair<std::string, YamlNode>> Entries() const;

  // --- lists -------------------------------------------------------------------------------
  void ExpectList() const;
  std::vector<YamlNode> Elements() const;  // ExpectList, then the elements in order

  // --- scalars -----------------------------------------------------------------------------
  double AsDouble(const NumberRule& rule = {}) const;
  int AsInt(int min = std::numeric_limits<int>::min(),
            int max = std::numeric_limits<int>::max()) const;
  std::uint64_t AsUint64() const;
  bool AsBool() const;
  std::string AsString() const;  // any scalar, as written (quoted or not); not null
  // One of `choices`; otherwise an error listing them.
  std::string AsChoice(std::initializer_list<std::string_view> choices) const {
    return std::string(choices.begin()[AsChoiceIndex({choices.begin(), choices.size()})]);
  }
  // The same, as the index of the match in `choices` (an enum's table of names, so the file's
  // word is turned into the enum once, here).
  std::size_t AsChoiceIndex(std::span<const std::string_view> choices) const;
  // A list of numbers; `size`, when given, is the required length.
  std::vector<double> AsDoubleList(const NumberRule& rule = {},
                                   std::optional<std::size_t> size = std::nullopt) const;

  // --- shorthands on maps: Get(key).AsX(...) and Find(key) with a fallback ---------------------
  double GetDouble(std::string_view key, const NumberRule& rule = {}) const;
  double GetDoubleOr(std::string_view key, double fallback, const NumberRule& rule = {}) const;
  std::optional<double> FindDouble(std::string_view key, const NumberRule& rule = {}) const;
  std::string GetString(std::string_view key) const;
  std::string GetStringOr(std::string_view key, const std::string& fallback) const;
  bool GetBoolOr(std::string_view key, bool fallback) const;

  // This node re-emitted as YAML text (block style, unless the file used flow style), for
  // blocks that ninatune carries through without interpreting (provenance, identification).
  std::string ToYamlText() const;

 private:
  struct Impl;
  friend struct YamlNodeAccess;  // yaml_reader.cc builds nodes from yaml-cpp values
  explicit YamlNode(std::unique_ptr<Impl> impl);

  std::unique_ptr<Impl> impl_;
};

// The path of a file that a config names at `node` (a string, relative to the directory of
// the config file `node.file()` unless absolute), resolved and normalised. Checks it at once,
// so that a missing file is reported where it is named, not only at its own path:
//   "<config>:<line>: '<key>': expected <what>; the file <resolved> does not exist"
// (also when it is a directory). `what` reads like "a plant file".
std::string ReferencedFile(const YamlNode& node, std::string_view what);

// Number formatting shared by the YAML writers: the shortest text that reads back as the same
// double (std::from_chars of FormatDouble(x) == x, bit for bit); `.inf`, `-.inf`, `.nan` for
// non-finite values (which the reader then rejects).
std::string FormatDouble(double value);

// FormatDouble, always spelled as a real: a finite value whose shortest text has neither a
// decimal point nor an exponent gets ".0" (0 -> 0.0, 6 -> 6.0), and an exponent gets a
// mantissa with a point (1e+20 -> 1.0e+20). The value reads back bit for bit, and a reader
// that types plain scalars by their spelling (ROS 2's parameter parser, YAML 1.1) sees a
// double, never an integer.
std::string FormatReal(double value);

// Indents every non-empty line of `text` by `spaces` (to nest a carried-through YAML block).
std::string IndentYaml(const std::string& text, int spaces);

// Checks that `text` is empty or one YAML map (for the carried-through blocks before they are
// written); throws core::InvariantError otherwise, since that text comes from code.
void CheckYamlMapText(const std::string& text, const std::string& what);

}  // namespace ninatune::io
