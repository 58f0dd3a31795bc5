#include "src/io/yaml_reader.h"

#include <fmt/format.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>
#include <utility>

#include "src/core/check.h"
#include "src/core/input_error.h"
#include "src/io/text_file.h"

namespace ninatune::io {

struct YamlNode::Impl {
  YAML::Node node;
  std::string file;
  std::string key_path;
  int line = 0;
};

struct YamlNodeAccess {
  static YamlNode Make(const YAML::Node& node, std::string file, std::string key_path, int line) {
    auto impl = std::make_unique<YamlNode::Impl>();
    impl->node = node;
    impl->file = std::move(file);
    impl->key_path = std::move(key_path);
    impl->line = line;
    return YamlNode(std::move(impl));
  }
  static const YAML::Node& Node(const YamlNode& n) { return n.impl_->node; }
};

namespace {

// yaml-cpp marks are 0-based and -1 when unknown.
int LineOf(const YAML::Mark& mark, int fallback) {
  return mark.is_null() || mark.line < 0 ? fallback : mark.line + 1;
}

std::string ChildPath(const std::string& parent, std::string_view key) {
  return parent.empty() ? std::string(key) : fmt::format("{}.{}", parent, key);
}

std::string JoinQuoted(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& name : names) {
    if (!out.empty()) out += ", ";
    out += name;
  }
  return out;
}

// Plain (unquoted, untagged) scalars have the non-specific tag "?" in yaml-cpp; quoted ones "!".
bool IsPlainScalar(const YAML::Node& node) { return node.IsScalar() && node.Tag() == "?"; }

// YAML 1.2 core-schema floats plus what std::from_chars reads; nullopt if not a number.
std::optional<double> ParseNumber(std::string_view text) {
  std::string_view body = text;
  bool negative = false;
  if (!body.empty() && (body.front() == '+' || body.front() == '-')) {
    negative = body.front() == '-';
    body.remove_prefix(1);
  }
  if (body == ".inf" || body == ".Inf" || body == ".INF") {
    return negative ? -std::numeric_limits<double>::infinity()
                    : std::numeric_limits<double>::infinity();
  }
  if (text == ".nan" || text == ".NaN" || text == ".NAN") {
    return std::numeric_limits<double>::quiet_NaN();
  }
  if (body.empty() || body.front() == '+' || body.front() == '-') return std::nullopt;
  double value = 0.0;
  const auto [end, error] = std::from_chars(body.data(), body.data() + body.size(), value);
  if (end != body.data() + body.size()) return std::nullopt;
  if (error == std::errc::result_out_of_range) {
    // Beyond the range of a double (either way): read as infinity, which is then rejected as
    // non-finite, rather than silently rounded to zero or to the largest double.
    value = std::numeric_limits<double>::infinity();
  } else if (error != std::errc()) {
    return std::nullopt;
  }
  return negative ? -value : value;
}

template <typename Int>
std::optional<Int> ParseInteger(std::string_view text) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  if (text.empty()) return std::nullopt;
  Int value{};
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

std::string DescribeNode(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Undefined:
    case YAML::NodeType::Null:
      return "null (no value)";
    case YAML::NodeType::Sequence:
      return fmt::format("a list of {} entr{}", node.size(), node.size() == 1 ? "y" : "ies");
    case YAML::NodeType::Map:
      return "a map";
    case YAML::NodeType::Scalar:
      break;
  }
  const std::string& text = node.Scalar();
  if (!IsPlainScalar(node)) return fmt::format("the quoted string '{}'", text);
  if (ParseNumber(text)) return fmt::format("the number {}", text);
  return fmt::format("the string '{}'", text);
}

// Counts the nodes a walk visits, aliases expanded: yaml-cpp shares an aliased node, so
// loading an alias bomb (a: &a [x, x], b: &b [*a, *a], ...: 552 bytes, 2^30 nodes) is cheap,
// but every walk of the tree (this key check, emitting a carried block) expands it.
struct NodeBudget {
  std::size_t left;
  std::size_t limit;
  void Spend(const std::string& file, int line) {
    if (left-- == 0) {
      throw core::InputError(
          file, line, "",
          fmt::format("the document expands to more than {} YAML nodes (aliases '*' repeat the "
                      "node they name); {}",
                      limit, DescribeLimit(MaxYamlNodes())));
    }
  }
};

[[noreturn]] void ThrowTooDeep(const std::string& file, int line) {
  throw core::InputError(
      file, line, "",
      fmt::format("the document nests deeper than {} levels of lists and maps (or an alias '*' "
                  "names a node that contains it)",
                  kMaxYamlDepth));
}

// Rejects repeated and non-scalar keys anywhere in the document, and cycles: yaml-cpp builds
// `a: &x [*x]` as a list that contains itself, so the walk is bounded by depth as well.
void CheckKeys(const YAML::Node& node, const std::string& file, const std::string& path,
               int depth, NodeBudget* budget) {
  budget->Spend(file, LineOf(node.Mark(), 0));
  if ((node.IsSequence() || node.IsMap()) && depth >= kMaxYamlDepth) {
    ThrowTooDeep(file, LineOf(node.Mark(), 0));
  }
  if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) {
      CheckKeys(node[i], file, fmt::format("{}[{}]", path, i), depth + 1, budget);
    }
  } else if (node.IsMap()) {
    std::set<std::string> seen;
    for (auto it = node.begin(); it != node.end(); ++it) {
      const int line = LineOf(it->first.Mark(), 0);
      if (!it->first.IsScalar()) {
        throw core::InputError(
            file, line, path,
            fmt::format("map keys must be plain names, found {}", DescribeNode(it->first)));
      }
      const std::string& key = it->first.Scalar();
      const std::string child = ChildPath(path, key);
      if (!seen.insert(key).second) {
        throw core::InputError(file, line, child,
                               "duplicate key (each key may appear only once in a map)");
      }
      CheckKeys(it->second, file, child, depth + 1, budget);
    }
  }
}

YamlNode FromDocuments(std::vector<YAML::Node> documents, const std::string& file) {
  if (documents.empty() || (documents.size() == 1 && documents[0].IsNull())) {
    throw core::InputError(file, 0, "", "the file is empty (expected a YAML document)");
  }
  if (documents.size() > 1) {
    throw core::InputError(
        file, LineOf(documents[1].Mark(), 0), "",
        fmt::format("expected one YAML document, found {} (separated by '---')", documents.size()));
  }
  const std::size_t limit = MaxYamlNodes().value;
  NodeBudget budget{limit, limit};
  CheckKeys(documents[0], file, "", 0, &budget);
  return YamlNodeAccess::Make(documents[0], file, "", LineOf(documents[0].Mark(), 1));
}

// yaml-cpp 0.7's LoadAll loops forever, allocating, on a stray flow entry at document level
// (",", "{a: 1}, b": jbeder/yaml-cpp#1040, fixed upstream by PR #1319 after 0.7): the parser
// reports an empty document without consuming the token, again and again. This handler walks
// the same events first and stops at the second document that starts where the previous one
// did, which no real stream does. Found by tests/fuzz/yaml_loaders_fuzzer.
//
// It also stops a document nested deeper than kMaxYamlDepth as the events arrive, before
// yaml-cpp's own recursion (its limit is 2000 frames) or the tree walks go that deep.
class StuckParserGuard : public YAML::EventHandler {
 public:
  explicit StuckParserGuard(std::string source_name) : source_name_(std::move(source_name)) {}

  // The mark of the document start that repeated, once the parser is stuck.
  const std::optional<YAML::Mark>& stuck_at() const { return stuck_at_; }

  // Events seen (nodes before alias expansion), to stop a huge document before it is built.
  std::size_t events() const { return events_; }

  void OnDocumentStart(const YAML::Mark& mark) override {
    if (previous_ && previous_->pos == mark.pos && events_since_start_ <= 1) stuck_at_ = mark;
    previous_ = mark;
    events_since_start_ = 0;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {
    ++events_since_start_;
    ++events_;
  }
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {
    ++events_since_start_;
    ++events_;
  }
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {
    ++events_since_start_;
    ++events_;
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    Enter(mark);
  }
  void OnSequenceEnd() override { --depth_; }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    Enter(mark);
  }
  void OnMapEnd() override { --depth_; }

 private:
  void Enter(const YAML::Mark& mark) {
    ++events_since_start_;
    ++events_;
    if (++depth_ > kMaxYamlDepth) ThrowTooDeep(source_name_, LineOf(mark, 0));
  }

  std::string source_name_;
  int depth_ = 0;
  std::optional<YAML::Mark> previous_;
  std::optional<YAML::Mark> stuck_at_;
  int events_since_start_ = 0;
  std::size_t events_ = 0;
};

// Throws core::InputError where yaml-cpp would loop (see StuckParserGuard); other syntax
// errors surface as YAML::Exception, as from LoadAll.
void RejectInputsThatHangTheParser(const std::string& text, const std::string& source_name) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  StuckParserGuard guard(source_name);
  const InputLimit nodes = MaxYamlNodes();
  while (parser.HandleNextDocument(guard)) {
    if (guard.events() > nodes.value) {
      throw core::InputError(source_name, 0, "",
                             fmt::format("the document has more than {} YAML nodes; {}",
                                         nodes.value, DescribeLimit(nodes)));
    }
    if (guard.stuck_at()) {
      throw core::InputError(source_name, LineOf(*guard.stuck_at(), 0), "",
                             "YAML syntax error: unexpected ',' outside a flow collection "
                             "([...] or {...})");
    }
  }
}

}  // namespace

std::string NumberRule::Problem(double value) const {
  std::string expected = "a finite number";
  bool ok = std::isfinite(value);
  if (sign == Sign::kPositive) {
    expected = "a number > 0";
    ok = ok && value > 0.0;
  } else if (sign == Sign::kNonNegative) {
    expected = "a number >= 0";
    ok = ok && value >= 0.0;
  }
  if (min && max) {
    expected += fmt::format(" in [{}, {}]", FormatDouble(*min), FormatDouble(*max));
  } else if (min) {
    expected += fmt::format(" (at least {})", FormatDouble(*min));
  } else if (max) {
    expected += fmt::format(" (at most {})", FormatDouble(*max));
  }
  if (min) ok = ok && value >= *min;
  if (max) ok = ok && value <= *max;
  return ok ? std::string() : fmt::format("expected {}, found {}", expected, FormatDouble(value));
}

YamlNode::YamlNode(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
YamlNode::YamlNode(const YamlNode& other) : impl_(std::make_unique<Impl>(*other.impl_)) {}
YamlNode& YamlNode::operator=(const YamlNode& other) {
  if (this != &other) impl_ = std::make_unique<Impl>(*other.impl_);
  return *this;
}
YamlNode::YamlNode(YamlNode&&) noexcept = default;
YamlNode& YamlNode::operator=(YamlNode&&) noexcept = default;
YamlNode::~YamlNode() = default;

YamlNode YamlNode::LoadFile(const std::string& path) {
  const std::string text = ReadTextFile(path, MaxYamlBytes());
  if (text.empty()) throw core::InputError(path, 0, "", "the file is empty (expected a YAML document)");
  return Parse(text, path);
}

YamlNode YamlNode::Parse(const std::string& text, const std::string& source_name) {
  if (const InputLimit limit = MaxYamlBytes(); text.size() > limit.value) {
    throw core::InputError(source_name, 0, "",
                           fmt::format("the YAML document is too large: {} bytes; {}",
                                       text.size(), DescribeLimit(limit)));
  }
  std::vector<YAML::Node> documents;
  try {
    RejectInputsThatHangTheParser(text, source_name);
    documents = YAML::LoadAll(text);
  } catch (const YAML::Exception& e) {
    throw core::InputError(source_name, LineOf(e.mark, 0), "",
                           fmt::format("YAML syntax error: {}", e.msg));
  }
  return FromDocuments(std::move(documents), source_name);
}

const std::string& YamlNode::file() const { return impl_->file; }
const std::string& YamlNode::key_path() const { return impl_->key_path; }
int YamlNode::line() const { return impl_->line; }

YamlNode::Kind YamlNode::kind() const {
  switch (impl_->node.Type()) {
    case YAML::NodeType::Scalar:
      return Kind::kScalar;
    case YAML::NodeType::Sequence:
      return Kind::kList;
    case YAML::NodeType::Map:
      return Kind::kMap;
    default:
      return Kind::kNull;
  }
}

std::string YamlNode::Describe() const { return DescribeNode(impl_->node); }

void YamlNode::Fail(const std::string& message) const {
  throw core::InputError(impl_->file, impl_->line, impl_->key_path, message);
}

void YamlNode::ExpectMap() const {
  if (!IsMap()) Fail(fmt::format("expected a map of 'key: value' entries, found {}", Describe()));
}

void YamlNode::ExpectKeys(std::initializer_list<std::string_view> allowed) const {
  ExpectKeys(std::vector<std::string>(allowed.begin(), allowed.end()));
}

void YamlNode::ExpectKeys(const std::vector<std::string>& allowed) const {
  ExpectMap();
  for (const auto& [key, value] : Entries()) {
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      value.Fail(fmt::format("unknown key '{}'; allowed keys here: {}", key, JoinQuoted(allowed)));
    }
  }
}

bool YamlNode::Has(std::string_view key) const { return Find(key).has_value(); }

std::optional<YamlNode> YamlNode::Find(std::string_view key) const {
  ExpectMap();
  for (auto it = impl_->node.begin(); it != impl_->node.end(); ++it) {
    if (it->first.Scalar() == key) {
      return YamlNodeAccess::Make(it->second, impl_->file, ChildPath(impl_->key_path, key),
                                  LineOf(it->first.Mark(), impl_->line));
    }
  }
  return std::nullopt;
}

YamlNode YamlNode::Get(std::string_view key) const {
  std::optional<YamlNode> child = Find(key);
  if (!child) {
    throw core::InputError(impl_->file, impl_->line, ChildPath(impl_->key_path, key),
                           fmt::format("missing required key '{}'", key));
  }
  return std::move(*child);
}

std::vector<std::string> YamlNode::Keys() const {
  std::vector<std::string> keys;
  for (const auto& entry : Entries()) keys.push_back(entry.first);
  return keys;
}

std::vector<std::pair<std::string, YamlNode>> YamlNode::Entries() const {
  ExpectMap();
  std::vector<std::pair<std::string, YamlNode>> entries;
  for (auto it = impl_->node.begin(); it != impl_->node.end(); ++it) {
    const std::string& key = it->first.Scalar();
    entries.emplace_back(
        key, YamlNodeAccess::Make(it->second, impl_->file, ChildPath(impl_->key_path, key),
                                  LineOf(it->first.Mark(), impl_->line)));
  }
  return entries;
}

void YamlNode::ExpectList() const {
  if (!IsList()) Fail(fmt::format("expected a list, found {}", Describe()));
}

std::vector<YamlNode> YamlNode::Elements() const {
  ExpectList();
  std::vector<YamlNode> elements;
  const YAML::Node& node = impl_->node;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const YAML::Node element = node[i];
    elements.push_back(YamlNodeAccess::Make(element, impl_->file,
                                            fmt::format("{}[{}]", impl_->key_path, i),
                                            LineOf(element.Mark(), impl_->line)));
  }
  return elements;
}

double YamlNode::AsDouble(const NumberRule& rule) const {
  const YAML::Node& node = impl_->node;
  std::optional<double> value;
  if (IsPlainScalar(node)) value = ParseNumber(node.Scalar());
  if (!value) Fail(fmt::format("expected a number, found {}", Describe()));
  if (!std::isfinite(*value)) {
    Fail(fmt::format("expected a finite number (within the range of a double), found {}",
                     node.Scalar()));
  }
  const std::string problem = rule.Problem(*value);
  if (!problem.empty()) Fail(problem);
  return *value;
}

int YamlNode::AsInt(int min, int max) const {
  const YAML::Node& node = impl_->node;
  std::optional<std::int64_t> value;
  if (IsPlainScalar(node)) value = ParseInteger<std::int64_t>(node.Scalar());
  if (!value) Fail(fmt::format("expected an integer, found {}", Describe()));
  if (*value < min || *value > max) {
    Fail(fmt::format("expected an integer in [{}, {}], found {}", min, max, *value));
  }
  return static_cast<int>(*value);
}

std::uint64_t YamlNode::AsUint64() const {
  const YAML::Node& node = impl_->node;
  std::optional<std::uint64_t> value;
  if (IsPlainScalar(node)) value = ParseInteger<std::uint64_t>(node.Scalar());
  if (!value) Fail(fmt::format("expected a non-negative integer, found {}", Describe()));
  return *value;
}

bool YamlNode::AsBool() const {
  const YAML::Node& node = impl_->node;
  if (IsPlainScalar(node)) {
    const std::string& text = node.Scalar();
    if (text == "true" || text == "True" || text == "TRUE") return true;
    if (text == "false" || text == "False" || text == "FALSE") return false;
  }
  Fail(fmt::format("expected true or false, found {}", Describe()));
}

std::string YamlNode::AsString() const {
  if (!IsScalar()) Fail(fmt::format("expected a string, found {}", Describe()));
  return impl_->node.Scalar();
}

std::size_t YamlNode::AsChoiceIndex(std::span<const std::string_view> choices) const {
  const std::vector<std::string> names(choices.begin(), choices.end());
  const auto it = IsScalar() ? std::find(names.begin(), names.end(), impl_->node.Scalar())
                             : names.end();
  if (it != names.end()) return static_cast<std::size_t>(it - names.begin());
  Fail(fmt::format("expected one of {}, found {}", JoinQuoted(names), Describe()));
}

std::vector<double> YamlNode::AsDoubleList(const NumberRule& rule,
                                           std::optional<std::size_t> size) const {
  if (!IsList()) Fail(fmt::format("expected a list of numbers, found {}", Describe()));
  if (size && impl_->node.size() != *size) {
    Fail(fmt::format("expected a list of {} number{}, found {}", *size, *size == 1 ? "" : "s",
                     Describe()));
  }
  std::vector<double> values;
  for (const YamlNode& element : Elements()) values.push_back(element.AsDouble(rule));
  return values;
}

double YamlNode::GetDouble(std::string_view key, const NumberRule& rule) const {
  return Get(key).AsDouble(rule);
}

double YamlNode::GetDoubleOr(std::string_view key, double fallback, const NumberRule& rule) const {
  return FindDouble(key, rule).value_or(fallback);
}

std::optional<double> YamlNode::FindDouble(std::string_view key, const NumberRule& rule) const {
  const std::optional<YamlNode> child = Find(key);
  if (!child) return std::nullopt;
  return child->AsDouble(rule);
}

std::string YamlNode::GetString(std::string_view key) const { return Get(key).AsString(); }

std::string YamlNode::GetStringOr(std::string_view key, const std::string& fallback) const {
  const std::optional<YamlNode> child = Find(key);
  return child ? child->AsString() : fallback;
}

bool YamlNode::GetBoolOr(std::string_view key, bool fallback) const {
  const std::optional<YamlNode> child = Find(key);
  return child ? child->AsBool() : fallback;
}

std::string YamlNode::ToYamlText() const {
  YAML::Emitter emitter;
  emitter << impl_->node;
  return emitter.c_str();
}

std::string ReferencedFile(const YamlNode& node, std::string_view what) {
  namespace fs = std::filesystem;
  const std::string written = node.AsString();
  if (written.empty()) node.Fail(fmt::format("expected {}, found an empty path", what));
  fs::path path(written);
  if (!path.is_absolute()) path = fs::path(node.file()).parent_path() / path;
  const std::string resolved = path.lexically_normal().string();
  std::error_code error;
  const fs::file_status status = fs::status(resolved, error);
  if (!fs::exists(status)) {
    node.Fail(fmt::format("expected {}; the file {} does not exist", what, resolved));
  }
  if (fs::is_directory(status)) {
    node.Fail(fmt::format("expected {}; {} is a directory, not a file", what, resolved));
  }
  return resolved;
}

std::string FormatDouble(double value) {
  if (std::isnan(value)) return ".nan";
  if (std::isinf(value)) return value > 0 ? ".inf" : "-.inf";
  return fmt::format("{}", value);
}

std::string FormatReal(double value) {
  std::string text = FormatDouble(value);
  if (!std::isfinite(value) || text.find('.') != std::string::npos) return text;
  const std::size_t exponent = text.find_first_of("eE");
  text.insert(exponent == std::string::npos ? text.size() : exponent, ".0");
  return text;
}

std::string IndentYaml(const std::string& text, int spaces) {
  const std::string pad(static_cast<std::size_t>(spaces), ' ');
  std::string out;
  std::size_t begin = 0;
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    const std::string_view line(text.data() + begin, end - begin);
    if (!line.empty()) out += pad;
    out += line;
    out += '\n';
    begin = end + 1;
  }
  return out;
}

void CheckYamlMapText(const std::string& text, const std::string& what) {
  if (text.empty()) return;
  bool is_map = false;
  try {
    is_map = YAML::Load(text).IsMap();
  } catch (const YAML::Exception& e) {
    NINATUNE_CHECK(false, fmt::format("{} is not valid YAML: {}", what, e.what()));
  }
  NINATUNE_CHECK(is_map, fmt::format("{} must be a YAML map, found: {}", what, text));
}

}  // namespace ninatune::io
