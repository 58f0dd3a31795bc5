#include "identification/experiment_log.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <string_view>

#include "src/core/input_error.h"
#include "src/io/reference_csv.h"
#include "src/io/text_file.h"
#include "src/io/yaml_reader.h"
#include "src/models/plant.h"

namespace ninatune::identification {
namespace {

constexpr std::size_t kMinimumSamples = 50;

// A log column (or a known constant) that must be there, or one that may be absent.
enum class Presence { kRequired, kOptional };

std::string Trim(const std::string& s) {
  const auto begin = s.find_first_not_of(" \t\r");
  if (begin == std::string::npos) return "";
  const auto end = s.find_last_not_of(" \t\r");
  return s.substr(begin, end - begin + 1);
}

// `# key: value` lines before the header (read from a view: the log's text is not copied).
std::map<std::string, std::string> ReadMetadata(std::string_view text) {
  std::map<std::string, std::string> metadata;
  for (std::size_t begin = 0; begin < text.size();) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string_view::npos) end = text.size();
    const std::string trimmed = Trim(std::string(text.substr(begin, end - begin)));
    begin = end + 1;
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
  if (signal == "q_load") return {-4.0 * std::numbers::pi, 4.0 * std::numbers::pi};
  if (signal == "q") return {-100.0, 100.0};
  if (signal == "q_motor") return {-1e4, 1e4};
  if (signal == "tau_motor") return {-1e3, 1e3};
  return {-1e5, 1e5};  // tau_load, tau (force)
}

// Rows that are neither empty nor comments, less the header: the data rows, counted before
// the conversion so that a log far too large is refused at once (a 2e6-row log took 11 s and
// 390 MB to convert before the limit was checked).
std::size_t CountDataRows(std::string_view text) {
  std::size_t rows = 0;
  std::size_t begin = 0;
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    std::size_t first = begin;
    while (first < end && (text[first] == ' ' || text[first] == '\t' || text[first] == '\r')) ++first;
    if (first < end && text[first] != '#') ++rows;
    begin = end + 1;
  }
  return rows > 0 ? rows - 1 : 0;
}

// The log's size against max_samples (the spec's key or --max-samples).
void CheckSampleLimit(std::size_t rows, const std::string& source_name, const ExperimentSpec& spec) {
  if (rows <= static_cast<std::size_t>(spec.max_samples)) return;
  const SpecKeyLocation limit = LocateSpecKey(spec, "max_samples");
  throw core::InputError(
      source_name, 0, limit.key,
      fmt::format("the log has {} samples, more than the limit of {} ({}{}; default "
                  "{}): identification needs far fewer (a 60 s log at 1 kHz has "
                  "60000, and the fit's time and memory grow with the rows); keep every "
                  "n-th row of the log, trim it, or raise the limit",
                  rows, spec.max_samples, limit.key,
                  limit.line > 0 ? fmt::format(" at {}:{}", limit.file, limit.line) : "",
                  ExperimentSpec{}.max_samples));
}

ColumnMapping ColumnFor(const ExperimentSpec& spec, const std::string& signal) {
  const auto it = spec.columns.find(signal);
  return it == spec.columns.end() ? ColumnMapping{signal, 1.0} : it->second;
}

// What to set when a signal's value is implausible: the unit its column may be in.
std::string RangeHint(const std::string& signal, const std::string& column) {
  if (signal == "q_load" || signal == "q_motor") {
    return fmt::format(
        "; if column '{}' is in degrees, set identification.columns.{}.scale: "
        "0.017453292519943295 (rad per degree){}",
        column, signal, signal == "q_motor" ? " times the gear ratio if it is link-side" : "");
  }
  if (signal == "tau_motor" || signal == "tau_load") {
    return fmt::format("; if column '{}' is not in N m (mN m, per mille of the rated "
                       "torque, or the torque on the other side of the gear), set "
                       "identification.columns.{}.scale",
                       column, signal);
  }
  return "";
}

// One model signal from its column, scaled and checked finite and within its plausible range;
// nothing when the column is absent and the signal optional.
std::optional<std::vector<double>> ReadSignal(const io::NumericCsv& csv, const std::string& source_name,
                                              ModelKind kind, const ExperimentSpec& spec,
                                              const std::string& signal, Presence presence) {
  const ColumnMapping mapping = ColumnFor(spec, signal);
  const int index = csv.ColumnIndex(mapping.column);
  if (index < 0) {
    if (presence == Presence::kOptional) return std::nullopt;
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
  const std::size_t rows = csv.num_rows();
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
                      "identification.ranges.{} in the spec if it is right){}",
                      signal, values[r], lo, hi, signal, signal, RangeHint(signal, mapping.column)));
    }
  }
  return values;
}

// The sampling period (the median step) of the time signal, checked strictly increasing, of a
// plausible size and uniform within max_jitter; sets log->sample_time and log->max_jitter.
void CheckSampling(const io::NumericCsv& csv, const std::string& source_name, const ExperimentSpec& spec,
                   ExperimentLog* log) {
  const ColumnMapping time = ColumnFor(spec, "t");
  const std::vector<double>& t = log->signals.at("t");
  const std::size_t rows = t.size();
  std::vector<double> dt(rows - 1);
  for (std::size_t r = 1; r < rows; ++r) {
    dt[r - 1] = t[r] - t[r - 1];
    if (!(dt[r - 1] > 0.0)) {
      throw core::InputError(source_name, csv.row_lines[r], time.column,
                             fmt::format("time must increase strictly: {} follows {} (line {})",
                                         t[r], t[r - 1], csv.row_lines[r - 1]));
    }
  }
  std::vector<double> sorted = dt;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  log->sample_time = sorted[sorted.size() / 2];
  if (!(log->sample_time >= 1e-6 && log->sample_time <= 0.05)) {
    const std::string remedy =
        time.scale == 1.0
            ? fmt::format("if column '{}' is in ms, set identification.columns.t.scale: 0.001 in "
                          "the spec", time.column)
            : fmt::format("the spec scales column '{}' by identification.columns.t.scale: {} "
                          "(seconds = scale x column); check that factor against the column's "
                          "unit", time.column, io::FormatDouble(time.scale));
    throw core::InputError(
        source_name, 0, time.column,
        fmt::format("the median sampling period is {} s after scaling, not a plausible period "
                    "for a joint (1 us to 50 ms); {}",
                    io::FormatDouble(log->sample_time), remedy));
  }
  for (std::size_t r = 1; r < rows; ++r) {
    const double jitter = std::abs(dt[r - 1] - log->sample_time) / log->sample_time;
    log->max_jitter = std::max(log->max_jitter, jitter);
    if (jitter > spec.max_jitter) {
      throw core::InputError(
          source_name, csv.row_lines[r], time.column,
          fmt::format("sampling is not uniform: step {} s against the median {} s ({:.1f} % off, "
                      "allowed {:.1f} %: identification.max_jitter)",
                      dt[r - 1], log->sample_time, 100.0 * jitter, 100.0 * spec.max_jitter));
    }
  }
}

// The spec's trimming (recorded by the caller), leaving at least kMinimumSamples.
void TrimLog(const std::string& source_name, const ExperimentSpec& spec, ExperimentLog* log) {
  const std::vector<double>& t = log->signals.at("t");
  const std::size_t rows = t.size();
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
    for (auto& [name, values] : log->signals) {
      values = std::vector<double>(values.begin() + static_cast<long>(first),
                                   values.begin() + static_cast<long>(last));
    }
  }
}

}  // namespace

ExperimentLog ParseExperimentLog(const std::string& text, const std::string& source_name,
                                 ModelKind kind, const ExperimentSpec& spec) {
  CheckSampleLimit(CountDataRows(io::StripUtf8Bom(text)), source_name, spec);
  // Only the columns the model's signals map to are kept: the memory follows them, not the
  // width of the log (20,000 unmapped columns of 2000 rows took 568 MB when all were kept).
  std::vector<std::string> used;
  for (const auto& signals : {RequiredSignals(kind), OptionalSignals(kind)}) {
    for (const std::string& s : signals) used.push_back(ColumnFor(spec, s).column);
  }
  const io::NumericCsv csv =
      io::ParseNumericCsv(text, source_name, /*allow_non_finite=*/true, used);
  ExperimentLog log;
  log.source = source_name;
  log.metadata = ReadMetadata(io::StripUtf8Bom(text));
  for (const std::string& s : RequiredSignals(kind)) {
    log.signals[s] = *ReadSignal(csv, source_name, kind, spec, s, Presence::kRequired);
  }
  for (const std::string& s : OptionalSignals(kind)) {
    if (auto values = ReadSignal(csv, source_name, kind, spec, s, Presence::kOptional)) {
      log.signals[s] = std::move(*values);
    }
  }
  if (csv.num_rows() < kMinimumSamples) {
    throw core::InputError(source_name, 0, "",
                           fmt::format("expected at least {} samples, found {}", kMinimumSamples,
                                       csv.num_rows()));
  }
  CheckSampling(csv, source_name, spec, &log);
  TrimLog(source_name, spec, &log);
  return log;
}

ExperimentLog LoadExperimentLog(const std::string& path, ModelKind kind, const ExperimentSpec& spec) {
  return ParseExperimentLog(io::ReadTextFile(path), path, kind, spec);
}

void CheckUnitsAndFrame(ModelKind kind, const ExperimentLog& log, const KnownConstants& constants,
                        const ExperimentSpec& spec) {
  if (kind != ModelKind::kRig) return;
  const std::vector<double>& q = log.at("q_load");
  const std::vector<double>& m = log.at("q_motor");
  const std::size_t n = q.size();
  double mq = 0.0, mm = 0.0;
  for (std::size_t i = 0; i < n; ++i) mq += q[i], mm += m[i];
  mq /= n, mm /= n;
  double sqq = 0.0, sqm = 0.0, smm = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    sqq += (q[i] - mq) * (q[i] - mq);
    sqm += (q[i] - mq) * (m[i] - mm);
    smm += (m[i] - mm) * (m[i] - mm);
  }
  // Too little link motion to compare (the excitation checks say so later), or a link that
  // does not follow the motor closely (a soft joint, a clamped link): the spring, not the
  // units, sets the ratio then.
  if (!(std::sqrt(sqq / n) > 1e-4) || !(smm > 0.0)) return;
  if (sqm * sqm / (sqq * smm) < 0.9) return;
  const double eta = constants.gear_ratio;
  const double ratio = sqm / sqq / eta;  // 1 when q_motor / eta follows q_load
  if (ratio > 0.8 && ratio < 1.25) return;
  auto near = [&](double target) { return ratio > 0.95 * target && ratio < 1.05 * target; };
  auto scale_of = [&](const std::string& signal) {
    const auto it = spec.columns.find(signal);
    return it == spec.columns.end() ? 1.0 : it->second.scale;
  };
  const std::string motor_column =
      spec.columns.count("q_motor") ? spec.columns.at("q_motor").column : "q_motor";
  std::string why;
  constexpr double kDeg = 180.0 / std::numbers::pi;
  if (near(kDeg) || near(1.0 / kDeg)) {
    why = fmt::format("one encoder is in degrees and the other in radians: set "
                      "identification.columns.{}.scale: 0.017453292519943295",
                      near(kDeg) ? "q_motor" : "q_load");
  } else if (near(1.0 / eta)) {
    why = fmt::format("q_motor looks like a link-side angle (motor angle / gear ratio): set "
                      "identification.columns.q_motor.scale: {} (the gear ratio)",
                      io::FormatDouble(scale_of("q_motor") * eta));
  } else if (near(eta)) {
    why = "q_load looks like a motor-side angle, or the gear ratio is applied twice: check "
          "identification.columns.q_load.scale and identification.constants.gear_ratio";
  } else if (ratio < 0.0) {
    why = fmt::format("the encoders count in opposite directions: set "
                      "identification.columns.q_motor.scale: {} (or q_load's)",
                      io::FormatDouble(-scale_of("q_motor")));
  } else {
    why = fmt::format("the data say a gear ratio of about {:.4g}: check "
                      "identification.constants.gear_ratio (or the '# gear_ratio' line, "
                      "--gear-ratio) and the scales in identification.columns",
                      ratio * eta);
  }
  throw core::InputError(
      log.source, 0, motor_column,
      fmt::format("q_motor / gear_ratio does not follow q_load: their ratio is {:.4g} (gear "
                  "ratio {} from {}), expected about 1; {}",
                  ratio, io::FormatDouble(eta), constants.origin.count("gear_ratio")
                                                   ? constants.origin.at("gear_ratio")
                                                   : std::string("default"),
                  why));
}

KnownConstants ResolveConstants(ModelKind kind, const std::vector<ExperimentLog>& logs,
                                const ExperimentSpec& spec,
                                std::optional<double> command_line_gear_ratio) {
  KnownConstants constants;
  auto resolve = [&](const std::string& key, std::optional<double> command_line,
                     const std::string& flag, Presence presence, double fallback) {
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
        if (used != it->second.size()) throw std::exception();
      } catch (const std::exception&) {
        v = std::nan("");
      }
      if (key == "coulomb_velocity") {
        if (const std::string problem = models::CoulombVelocityProblem(v, it->second);
            !problem.empty()) {
          throw core::InputError(log.source, 0, key,
                                 fmt::format("metadata '# {}: {}': {}", key, it->second, problem));
        }
      } else if (!(v > 0.0) || !std::isfinite(v)) {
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
      if (presence == Presence::kRequired) {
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
    constants.gear_ratio =
        resolve("gear_ratio", command_line_gear_ratio, "--gear-ratio", Presence::kRequired, 1.0);
    constants.coulomb_velocity =
        resolve("coulomb_velocity", std::nullopt, "", Presence::kOptional, 0.05);
  } else {
    if (command_line_gear_ratio) {
      throw core::InputError("--gear-ratio", 0, "gear_ratio",
                             "the rigid_axis model has no gear ratio");
    }
    constants.gear_ratio = 1.0;
    constants.coulomb_velocity =
        resolve("coulomb_velocity", std::nullopt, "", Presence::kOptional, 1e-3);
  }
  return constants;
}

}  // namespace ninatune::identification
