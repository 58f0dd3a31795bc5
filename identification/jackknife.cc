#include "identification/jackknife.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "identification/multi_start.h"
#include "identification/student_t.h"

namespace ninatune::identification {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
// Sample index where block j of `blocks` begins in a log of n samples.
std::size_t BlockBegin(std::size_t n, int blocks, int j) {
  return n * static_cast<std::size_t>(j) / static_cast<std::size_t>(blocks);
}

template <typename Log>
Log SliceSignals(const Log& log, std::size_t first, std::size_t last) {
  Log out = log;
  for (auto& [name, values] : out.signals) {
    if (last > values.size() || first >= last) {
      throw std::invalid_argument(
          fmt::format("SliceLog: samples [{}, {}) of {}'s {}", first, last, name, values.size()));
    }
    values = std::vector<double>(values.begin() + static_cast<std::ptrdiff_t>(first),
                                 values.begin() + static_cast<std::ptrdiff_t>(last));
  }
  return out;
}

// A fit's value below this fraction of the estimate is at zero (the fraction of the output
// error's at_zero rule, output_error.h, against the estimate instead of the start, on the
// value alone).
constexpr double kAtZero = 1e-6;

// The values a fit reports, as its z (log p where log-scaled).
double ToZ(double p, bool log_scaled) { return log_scaled ? std::log(p) : p; }
double FromZ(double z, bool log_scaled) { return log_scaled ? std::exp(z) : z; }

}  // namespace

std::vector<std::vector<std::pair<std::size_t, std::size_t>>> KeptRanges(
    const std::vector<std::size_t>& sizes, int blocks, int left_out,
    const std::vector<std::size_t>& min_samples) {
  if (blocks < 2 || left_out < 0 || left_out >= blocks || min_samples.size() != sizes.size()) {
    throw std::invalid_argument(fmt::format("KeptRanges: block {} of {}", left_out, blocks));
  }
  std::size_t total = 0;
  for (const std::size_t n : sizes) total += n;
  const std::size_t block_begin = BlockBegin(total, blocks, left_out);
  const std::size_t block_end = BlockBegin(total, blocks, left_out + 1);
  std::vector<std::vector<std::pair<std::size_t, std::size_t>>> kept(sizes.size());
  std::size_t offset = 0;
  for (std::size_t l = 0; l < sizes.size(); ++l) {
    const std::size_t n = sizes[l];
    const std::size_t begin = std::clamp(block_begin, offset, offset + n) - offset;
    const std::size_t end = std::clamp(block_end, offset, offset + n) - offset;
    offset += n;
    if (begin == end) {  // the block is in another log
      if (n > 0) kept[l].emplace_back(0, n);
      continue;
    }
    if (begin > 0 && begin >= min_samples[l]) kept[l].emplace_back(0, begin);
    if (end < n && n - end >= min_samples[l]) kept[l].emplace_back(end, n);
  }
  return kept;
}

ExperimentLog SliceLog(const ExperimentLog& log, std::size_t first, std::size_t last) {
  return SliceSignals(log, first, last);
}

PreprocessedLog SliceFiltered(const PreprocessedLog& filtered, std::size_t first, std::size_t last) {
  if (last < first + 2 * kPreprocessingEdge + 1) {
    throw std::invalid_argument(fmt::format("SliceFiltered: log samples [{}, {})", first, last));
  }
  return SliceSignals(filtered, first, last - 2 * kPreprocessingEdge);
}

std::pair<double, double> JackknifeInterval(double z_hat, const std::vector<double>& z, double t) {
  if (z.size() < 2) throw std::invalid_argument("JackknifeInterval: fewer than two fits");
  double squares = 0.0;
  for (const double v : z) squares += (v - z_hat) * (v - z_hat);
  const double k = static_cast<double>(z.size());
  const double half = t * std::sqrt((k - 1.0) / k * squares);
  return {z_hat - half, z_hat + half};
}

std::size_t JackknifeMinSamples(const ExperimentLog& log, const OutputErrorOptions& options) {
  // As the output error cuts its segments (output_error.cc BuildSegments): at least 10 steps.
  const int d = std::max(1, options.decimation);
  const long steps = std::max(10L, std::lround(options.segment_duration / (d * log.sample_time)));
  return static_cast<std::size_t>(steps * d + 1);
}

JackknifeResult RunJackknife(ModelKind kind, const std::vector<ExperimentLog>& logs,
                             const std::vector<PreprocessedLog>& filtered,
                             const KnownConstants& constants, const std::vector<ParameterStart>& start,
                             OutputErrorOptions options, int blocks, int threads) {
  JackknifeResult out;
  out.blocks = blocks;
  out.t_quantile = StudentTQuantile(0.975, blocks - 1);
  out.outcomes.resize(static_cast<std::size_t>(blocks));
  out.values.resize(static_cast<std::size_t>(blocks));
  options.compute_covariance = false;
  options.num_threads = 1;
  out.status.assign(static_cast<std::size_t>(blocks), FitStatus::kFailed);
  ForEachStart(
      static_cast<std::size_t>(blocks), threads,
      [&](std::size_t j) {
        std::vector<std::size_t> sizes, shortest;
        for (const ExperimentLog& log : logs) {
          sizes.push_back(log.size());
          shortest.push_back(JackknifeMinSamples(log, options));
        }
        const auto kept = KeptRanges(sizes, blocks, static_cast<int>(j), shortest);
        std::vector<ExperimentLog> parts;
        std::vector<PreprocessedLog> parts_filtered;
        for (std::size_t l = 0; l < logs.size(); ++l) {
          for (const auto& [first, last] : kept[l]) {
            parts.push_back(SliceLog(logs[l], first, last));
            parts_filtered.push_back(SliceFiltered(filtered[l], first, last));
          }
        }
        if (parts.empty()) {
          out.outcomes[j] = "no part of the logs is left without this block";
          return "failed";
        }
        const OutputErrorResult fit = FitOutputError(kind, parts, parts_filtered, constants, start, options);
        out.status[j] = fit.status;
        for (const ParameterEstimate& e : fit.parameters) out.values[j].push_back(e.value);
        out.outcomes[j] = fit.status == FitStatus::kConverged
                              ? "converged"
                              : fmt::format("{}: {}", FitStatusName(fit.status), fit.message);
        return FitStatusName(fit.status);
      },
      "jackknife fit");
  out.complete = std::all_of(out.status.begin(), out.status.end(),
                             [](FitStatus s) { return s == FitStatus::kConverged; });
  return out;
}

void WidenToJackknife(const std::vector<ParameterInfo>& table, JackknifeResult* jackknife,
                      std::vector<ParameterEstimate>* estimates,
                      std::vector<std::vector<double>>* covariance) {
  jackknife->lower95.assign(estimates->size(), kNan);
  jackknife->upper95.assign(estimates->size(), kNan);
  if (!jackknife->complete) return;
  for (std::size_t k = 0; k < estimates->size(); ++k) {
    ParameterEstimate& e = (*estimates)[k];
    if (e.fixed || !e.identifiable || e.at_zero || !std::isfinite(e.sigma)) continue;
    // In log p, unless a fit drove the parameter to zero (log p then says nothing): in p, the
    // lower end clipped at 0, and sigma at least the jackknife's half-width / 1.96 in p.
    const bool log_scaled = table[k].log_scaled;
    const bool in_log = log_scaled && std::none_of(jackknife->values.begin(), jackknife->values.end(),
                                                   [&](const std::vector<double>& fit) {
                                                     return fit[k] < kAtZero * e.value;
                                                   });
    std::vector<double> z;
    for (const std::vector<double>& fit : jackknife->values) z.push_back(ToZ(fit[k], in_log));
    const auto [lower_z, upper_z] = JackknifeInterval(ToZ(e.value, in_log), z, jackknife->t_quantile);
    const double lower = log_scaled && !in_log ? std::max(lower_z, 0.0) : FromZ(lower_z, in_log);
    const double upper = FromZ(upper_z, in_log);
    if (!(std::isfinite(lower) && std::isfinite(upper))) {
      jackknife->unbounded.push_back(e.name);
      continue;
    }
    jackknife->lower95[k] = lower;
    jackknife->upper95[k] = upper;
    if (!in_log && log_scaled) jackknife->in_p.push_back(e.name);
    const double min_sigma = !in_log && log_scaled ? (upper_z - e.value) / 1.96 : 0.0;
    if (!(lower < e.lower95) && !(upper > e.upper95) && !(min_sigma > e.sigma)) continue;
    jackknife->widened.push_back(e.name);
    jackknife->widening.push_back(WidenInterval(lower, upper, log_scaled, k, &e, covariance, min_sigma));
    jackknife->widened_lower.push_back(e.lower95);
    jackknife->widened_upper.push_back(e.upper95);
  }
}

std::vector<std::string> UndeterminedWarnings(const std::vector<ParameterInfo>& table,
                                              const JackknifeResult& jackknife,
                                              const std::vector<ParameterEstimate>& estimates) {
  std::vector<std::string> out;
  for (std::size_t k = 0; k < jackknife.lower95.size() && k < estimates.size() && k < table.size(); ++k) {
    const double lower = jackknife.lower95[k], upper = jackknife.upper95[k];
    // A parameter whose sign is the question (drawn_signed: g_load under gravity_sign: any,
    // whether its gravity pulls the link towards q = 0 or away).
    if (table[k].drawn_signed && lower <= 0.0 && upper >= 0.0) {
      out.push_back(fmt::format(
          "the jackknife's fits do not agree on the sign of {}: its jackknife interval "
          "[{:.3g}, {:.3g}] holds 0; the log's blocks do not determine whether the link's "
          "gravity pulls it towards q = 0 or away",
          estimates[k].name, lower, upper));
      continue;
    }
    if (!table[k].log_scaled || !std::isfinite(lower) || !(upper > kUndetermined * lower)) continue;
    out.push_back(fmt::format(
        "the jackknife's fits do not agree on {}: its jackknife interval [{:.3g}, {:.3g}] {}; "
        "the log's blocks do not determine it",
        estimates[k].name, lower, upper,
        lower > 0.0 ? fmt::format("spans more than a factor {:g}", kUndetermined)
                    : std::string("reaches 0 (a fit without a block drove it there)")));
  }
  return out;
}

}  // namespace ninatune::identification
