#include "identification/experiment_log.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "src/core/input_error.h"
#include "src/io/reference_csv.h"
#include "src/io/text_file.h"

namespace ninatune::identification {
namespace {

constexpr std::size_t kMinimumSamples = 50;

std::string Trim(const std::string& s) {
  const auto begin = s.find_first_not_of(" \t\r");
  if (begin == std::string::npos) return "";
  const auto end = s.find_last_not_of(" \t\r");
  return s.substr(begin, end - begin + 1);
}

// `# key: value` lines before the header.
std::map<std::string, std::string> ReadMetadata(const std::string& text) {
  std::map<std::string, std::string> metadata;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    const std::string trimmed = Trim(line);
    if (trimmed.empty()) continue;
    if (trimmed[0] != '#') break;
    const std::string body = Trim(trimmed.substr(1));
    const auto colon = body.find(':');
    if (colon == std::string::npos || colon == 0) continue;
    const std::string key = Trim(body.substr(0, colon));
    if (key.find(' ') != std::string::npos) continue;  // prose, not metadata
    metadata[key] = Trim(body.substr(colon + 1));
  }
  return metadata;
}

std::pair<double, double> DefaultRange(const std::string& signal) {
  if (signal == "t") return {-1e9, 1e9};
  if (signal == "q_load" || signal == "q") return {-100.0, 100.0};
  if (signal == "q_motor") return {-1e4, 1e4};
  if (signal == "tau_motor") return {-1e3, 1e3};
  return {-1e5, 1e5};  // tau_load, tau (force)
}

}  // namespace

ExperimentLog ParseExperimentLog(const std::string& text, const std::string& source_name,
                                 ModelKind kind, const ExperimentSpec& spec) {
  const io::NumericCsv csv = io::ParseNumericCsv(text, source_name, /*allow_non_finite=*/true);
  ExperimentLog log;
  log.source = source_name;
  log.metadata = ReadMetadata(std::string(io::StripUtf8Bom(text)));
  const std::size_t rows = csv.num_rows();

  auto column_for = [&](const std::string& signal) {
    const auto it = spec.columns.find(signal);
    return it == spec.columns.end() ? ColumnMapping{signal, 1.0} : it->second;
  };
  auto load_signal = [&](const std::string& signal, bool required) {
    const ColumnMapping mapping = column_for(signal);
    const int index = csv.ColumnIndex(mapping.column);
    if (index < 0) {
      if (!required) return;
      std::string have;
      for (const std::string& c : csv.columns) have += (have.empty() ? "" : ", ") + c;
      throw core::InputError(
          source_name, 0, mapping.column,
          fmt::format("required column '{}' (model signal '{}' of the {} model) is missing; the "
                      "header has: {}; map other names in the spec's identification.columns",
                      mapping.column, signal, ModelKindName(kind), have));
    }
    const std::vector<double>& raw = csv.data[static_cast<std::size_t>(index)];
    const auto [lo, hi] = spec.ranges.count(signal) ? spec.ranges.at(signal) : DefaultRange(signal);
    std::vector<double> values(rows);
    for (std::size_t r = 0; r < rows; ++r) {
      if (!std::isfinite(raw[r])) {
        throw core::InputError(source_name, csv.row_lines[r], mapping.column,
                               fmt::format("expected a finite number, found {}", raw[r]));
      }
      values[r] = mapping.scale * raw[r];
      if (values[r] < lo || values[r] > hi) {
        throw core::InputError(
            source_name, csv.row_lines[r], mapping.column,
            fmt::format("{} = {} is outside the plausible range [{}, {}] of '{}' (set "
                        "identification.ranges.{} in the spec if it is right)",
                        signal, values[r], lo, hi, signal, signal));
      }
    }
    log.signals[signal] = std::move(values);
  };
  for (const std::string& s : RequiredSignals(kind)) load_signal(s, true);
  for (const std::string& s : OptionalSignals(kind)) load_signal(s, false);

  if (rows < kMinimumSamples) {
    throw core::InputError(source_name, 0, "",
                           fmt::format("expected at least {} samples, found {}", kMinimumSamples, rows));
  }
  const std::string time_column = column_for("t").column;
  const std::vector<double>& t = log.signals["t"];
  std::vector<double> dt(rows - 1);
  for (std::size_t r = 1; r < rows; ++r) {
    dt[r - 1] = t[r] - t[r - 1];
    if (!(dt[r - 1] > 0.0)) {
      throw core::InputError(source_name, csv.row_lines[r], time_column,
                             fmt::format("time must increase strictly: {} follows {} (line {})",
                                         t[r], t[r - 1], csv.row_lines[r - 1]));
    }
  }
  std::vector<double> sorted = dt;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  log.sample_time = sorted[sorted.size() / 2];
  for (std::size_t r = 1; r < rows; ++r) {
    const double jitter = std::abs(dt[r - 1] - log.sample_time) / log.sample_time;
    log.max_jitter = std::max(log.max_jitter, jitter);
    if (jitter > spec.max_jitter) {
      throw core::InputError(
          source_name, csv.row_lines[r], time_column,
          fmt::format("sampling is not uniform: step {} s against the median {} s ({:.1f} % off, "
                      "allowed {:.1f} %: identification.max_jitter)",
                      dt[r - 1], log.sample_time, 100.0 * jitter, 100.0 * spec.max_jitter));
    }
  }

  // Trimming (recorded by the caller from the spec).
  const double t_begin = t.front() + spec.preprocessing.trim_start;
  const double t_end = t.back() - spec.preprocessing.trim_end;
  std::size_t first = 0, last = rows;
  while (first < rows && t[first] < t_begin) ++first;
  while (last > first && t[last - 1] > t_end) --last;
  if (last - first < kMinimumSamples) {
    throw core::InputError(source_name, 0, "identification.preprocessing",
                           fmt::format("after trimming {} s at the start and {} s at the end, "
                                       "{} samples are left; expected at least {}",
                                       spec.preprocessing.trim_start, spec.preprocessing.trim_end,
                                       last - first, kMinimumSamples));
  }
  if (first > 0 || last < rows) {
    for (auto& [name, values] : log.signals) {
      values = std::vector<double>(values.begin() + static_cast<long>(first),
                                   values.begin() + static_cast<long>(last));
    }
  }
  return log;
}

ExperimentLog LoadExperimentLog(const std::string& path, ModelKind kind, const ExperimentSpec& spec) {
  return ParseExperimentLog(io::ReadTextFile(path), path, kind, spec);
}

KnownConstants ResolveConstants(ModelKind kind, const std::vector<ExperimentLog>& logs,
                                const ExperimentSpec& spec,
                                std::optional<double> command_line_gear_ratio) {
  KnownConstants constants;
  auto resolve = [&](const std::string& key, std::optional<double> command_line,
                     const std::string& flag, bool required, double fallback) {
    std::optional<double> value;
    std::string origin;
    auto offer = [&](double v, const std::string& where) {
      if (value && std::abs(*value - v) > 1e-12 * std::max(std::abs(v), 1.0)) {
        throw core::InputError(where, 0, key,
                               fmt::format("{} = {} here conflicts with {} = {} from {}", key, v,
                                           key, *value, origin));
      }
      if (!value) {
        value = v;
        origin = where;
      }
    };
    for (const ExperimentLog& log : logs) {
      const auto it = log.metadata.find(key);
      if (it == log.metadata.end()) continue;
      double v = 0.0;
      try {
        std::size_t used = 0;
        v = std::stod(it->second, &used);
        if (used != it->second.size() || !(v > 0.0) || !std::isfinite(v)) throw std::exception();
      } catch (const std::exception&) {
        throw core::InputError(log.source, 0, key,
                               fmt::format("metadata '# {}: {}' is not a positive number", key,
                                           it->second));
      }
      offer(v, log.source + " (metadata)");
    }
    if (spec.constants.count(key)) {
      offer(spec.constants.at(key), spec.source + " (identification.constants)");
    }
    if (command_line) offer(*command_line, flag);
    if (!value) {
      if (required) {
        throw core::InputError(
            logs.empty() ? "" : logs.front().source, 0, key,
            fmt::format("the {} is not known: give it as a '# {}: <value>' line in the log, as "
                        "identification.constants.{} in the spec, or with {}",
                        key, key, key, flag.empty() ? "the spec" : flag));
      }
      value = fallback;
      origin = "default";
    }
    constants.origin[key] = origin;
    return *value;
  };
  if (kind == ModelKind::kRig) {
    constants.gear_ratio = resolve("gear_ratio", command_line_gear_ratio, "--gear-ratio", true, 1.0);
    constants.coulomb_velocity = resolve("coulomb_velocity", std::nullopt, "", false, 0.05);
  } else {
    if (command_line_gear_ratio) {
      throw core::InputError("--gear-ratio", 0, "gear_ratio",
                             "the rigid_axis model has no gear ratio");
    }
    constants.gear_ratio = 1.0;
    constants.coulomb_velocity = resolve("coulomb_velocity", std::nullopt, "", false, 1e-3);
  }
  return constants;
}

}  // namespace ninatune::identification
