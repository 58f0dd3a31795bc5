#include "tuners/tuning_history.h"

#include <fmt/format.h>

#include <charconv>
#include <cmath>

#include "src/core/input_error.h"
#include "src/io/json_value.h"
#include "src/io/text_file.h"
#include "src/io/yaml_reader.h"

namespace ninatune::tuners {
namespace {

// A number the resumed run replays (cost, constraints, scenario costs): JSON has no
// infinity, and null would not read back, so a non-finite value is written as Python's json
// writes it (Infinity, -Infinity, NaN), which Python's json and the reader below read back.
std::string ReplayedNumber(double value) {
  if (std::isfinite(value)) return io::FormatDouble(value);
  if (std::isnan(value)) return "NaN";
  return value > 0.0 ? "Infinity" : "-Infinity";
}

std::string NumberList(const std::vector<double>& values,
                       std::string (*format)(double) = &io::JsonNumber) {
  std::string out = "[";
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) out += ",";
    out += format(values[i]);
  }
  return out + "]";
}

// A minimal reader for the lines this file writes: finds "key": and parses what follows.
class LineReader {
 public:
  LineReader(const std::string& line, const std::string& file, int line_number)
      : line_(line), file_(file), line_number_(line_number) {}

  std::size_t ValueStart(const std::string& key) const {
    const std::string needle = "\"" + key + "\":";
    const std::size_t at = line_.find(needle);
    if (at == std::string::npos) Fail(key, "missing");
    return at + needle.size();
  }
  double Number(const std::string& key) const {
    std::size_t pos = ValueStart(key);
    return ParseNumber(key, &pos);
  }
  bool Bool(const std::string& key) const {
    const std::size_t pos = ValueStart(key);
    if (line_.compare(pos, 4, "true") == 0) return true;
    if (line_.compare(pos, 5, "false") == 0) return false;
    Fail(key, "expected true or false");
  }
  std::string String(const std::string& key) const {
    std::size_t pos = ValueStart(key);
    if (line_[pos] != '"') Fail(key, "expected a string");
    const std::size_t end = line_.find('"', pos + 1);
    if (end == std::string::npos) Fail(key, "unterminated string");
    return line_.substr(pos + 1, end - pos - 1);
  }
  // A whole number as written (a seed up to 2^64 - 1 does not survive a trip through double).
  std::uint64_t Unsigned(const std::string& key) const {
    const std::size_t pos = ValueStart(key);
    std::uint64_t value = 0;
    const char* begin = line_.data() + pos;
    const auto [ptr, ec] = std::from_chars(begin, line_.data() + line_.size(), value);
    if (ec != std::errc() || ptr == begin) Fail(key, "expected a whole number");
    return value;
  }
  std::vector<double> Numbers(const std::string& key) const {
    std::size_t pos = ValueStart(key);
    if (line_[pos] != '[') Fail(key, "expected a list");
    ++pos;
    std::vector<double> out;
    if (line_[pos] == ']') return out;
    for (;;) {
      out.push_back(ParseNumber(key, &pos));
      if (line_[pos] == ',') {
        ++pos;
      } else if (line_[pos] == ']') {
        return out;
      } else {
        Fail(key, "expected ',' or ']'");
      }
    }
  }

 private:
  double ParseNumber(const std::string& key, std::size_t* pos) const {
    double value = 0.0;
    const char* begin = line_.data() + *pos;
    const auto [ptr, ec] = std::from_chars(begin, line_.data() + line_.size(), value);
    if (ec != std::errc()) Fail(key, "expected a number");
    *pos += static_cast<std::size_t>(ptr - begin);
    return value;
  }
  [[noreturn]] void Fail(const std::string& key, const std::string& what) const {
    throw core::InputError(file_, line_number_, key, what + " in the tuning history");
  }

  const std::string& line_;
  const std::string& file_;
  int line_number_;
};

// The per-simulation work keys of an evaluation line (in scenario order), after the others:
// the counters with a history key (kSolverCounterFields order), then "wall_seconds".
std::string WorkCounters(const std::vector<ScenarioOutcome>& outcomes) {
  std::string out;
  for (const SolverCounterField& field : kSolverCounterFields) {
    if (field.history_key == nullptr) continue;
    out += fmt::format(",\"{}\":[", field.history_key);
    for (std::size_t i = 0; i < outcomes.size(); ++i) {
      out += fmt::format("{}{}", i > 0 ? "," : "", outcomes[i].counters.*field.member);
    }
    out += "]";
  }
  std::vector<double> wall;
  for (const ScenarioOutcome& o : outcomes) wall.push_back(o.wall_seconds);
  return out + fmt::format(",\"wall_seconds\":{}", NumberList(wall));
}

}  // namespace

std::string FormatHistoryHeader(const HistoryHeader& h) {
  return fmt::format(
      "{{\"ninatune_history\":1,\"problem_hash\":{},\"seed\":{},\"dimension\":{},"
      "\"max_evals\":{}}}\n",
      io::JsonString(h.problem_hash), h.seed, h.dimension, h.max_evals);
}

std::string FormatHistoryLine(int index, const std::string& stage, const std::vector<double>& x,
                              const std::vector<std::string>& gain_labels,
                              const CandidateEvaluation& e, long simulations) {
  std::string gains = "{";
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (i > 0) gains += ",";
    gains += io::JsonString(gain_labels[i]) + ":" + io::JsonNumber(std::pow(10.0, x[i]));
  }
  gains += "}";
  std::string status = "[";
  std::vector<double> k_min, margin;
  for (std::size_t i = 0; i < e.outcomes.size(); ++i) {
    if (i > 0) status += ",";
    status += io::JsonString(simulation::StatusName(e.outcomes[i].status));
  }
  status += "]";
  for (const Theorem2Check& c : e.theorem2) {
    k_min.push_back(c.k_min);
    margin.push_back(c.margin);
  }
  std::vector<double> failures(e.failures.begin(), e.failures.end());
  return fmt::format(
      "{{\"eval\":{},\"stage\":{},\"x\":{},\"gains\":{},\"cost\":{},\"feasible\":{},"
      "\"constraints\":{},\"scenario_costs\":{},\"failures\":{},\"simulations\":{},"
      "\"status\":{},\"k_min\":{},\"margin\":{}{}}}\n",
      index, io::JsonString(stage), NumberList(x), gains, ReplayedNumber(e.cost),
      e.feasible ? "true" : "false", NumberList(e.constraints, &ReplayedNumber),
      NumberList(e.scenario_costs, &ReplayedNumber), NumberList(failures), simulations, status,
      NumberList(k_min), NumberList(margin), WorkCounters(e.outcomes));
}

std::vector<RecordedEvaluation> ReadHistory(const std::string& path,
                                            const HistoryHeader& expected,
                                            std::size_t* complete_bytes) {
  // The one bounded reader (src/io/text_file.h): a history above NINATUNE_MAX_INPUT_MB is
  // refused by its size before it is read, naming the limit and how to raise it.
  std::string text;
  try {
    text = io::ReadTextFile(path);
  } catch (const core::InputError& e) {
    std::string what = e.what();
    if (what.rfind(path + ": ", 0) == 0) what.erase(0, path.size() + 2);
    throw core::InputError(path, 0, "--resume",
                           fmt::format("cannot resume from this tuning history: {}", what));
  }
  std::vector<RecordedEvaluation> out;
  std::size_t begin = 0;
  int line_number = 0;
  while (begin < text.size()) {
    const std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) break;  // truncated last line: ignored
    const std::string line = text.substr(begin, end - begin);
    begin = end + 1;
    ++line_number;
    const LineReader r(line, path, line_number);
    if (line_number == 1) {
      if (r.String("problem_hash") != expected.problem_hash) {
        throw core::InputError(path, 1, "problem_hash",
                               "the history belongs to another problem file (or plant); cannot resume");
      }
      if (r.Unsigned("seed") != expected.seed ||
          static_cast<int>(r.Number("dimension")) != expected.dimension) {
        throw core::InputError(path, 1, "seed", "the history was written with another seed; cannot resume");
      }
      continue;
    }
    RecordedEvaluation e;
    e.index = static_cast<int>(r.Number("eval"));
    e.x = r.Numbers("x");
    if (static_cast<int>(e.x.size()) != expected.dimension) {
      throw core::InputError(path, line_number, "x",
                             fmt::format("expected {} values (the problem's decision variables), "
                                         "found {}",
                                         expected.dimension, e.x.size()));
    }
    e.cost = r.Number("cost");
    e.feasible = r.Bool("feasible");
    e.constraints = r.Numbers("constraints");
    e.scenario_costs = r.Numbers("scenario_costs");
    const std::vector<double> f = r.Numbers("failures");
    for (std::size_t k = 0; k < f.size() && k < e.failures.size(); ++k) {
      e.failures[k] = static_cast<long>(f[k]);
    }
    e.simulations = static_cast<long>(r.Number("simulations"));
    if (e.index != static_cast<int>(out.size())) {
      throw core::InputError(path, line_number, "eval",
                             fmt::format("expected evaluation {}, found {}", out.size(), e.index));
    }
    out.push_back(std::move(e));
  }
  if (line_number == 0) throw core::InputError(path, 0, "", "empty history: nothing to resume");
  if (complete_bytes != nullptr) *complete_bytes = begin;
  return out;
}

}  // namespace ninatune::tuners
