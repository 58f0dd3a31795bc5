#include "identification/identifiability.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "src/io/yaml_reader.h"

namespace ninatune::identification {

DeflectionStats Deflection(const std::vector<ExperimentLog>& logs,
                           const std::vector<PreprocessedLog>& filtered, double gear_ratio) {
  double sum = 0.0, sum2 = 0.0, count = 0.0;
  DeflectionStats stats;
  for (const PreprocessedLog& f : filtered) {
    const std::vector<double>& q = f.at("q_load");
    const std::vector<double>& m = f.at("q_motor");
    for (std::size_t i = 0; i < q.size(); ++i) {
      const double d = m[i] / gear_ratio - q[i];
      sum += d, sum2 += d * d, count += 1.0;
    }
  }
  for (const ExperimentLog& log : logs) {
    const std::vector<double>& q = log.at("q_load");
    for (std::size_t i = 1; i < q.size(); ++i) {
      const double step = std::abs(q[i] - q[i - 1]);
      if (step > 0.0) stats.encoder_step = std::min(stats.encoder_step, step);
    }
  }
  if (count > 0.0) stats.rms = std::sqrt(std::max(sum2 / count - (sum / count) * (sum / count), 0.0));
  return stats;
}

namespace {

std::string DeflectionNote(const std::vector<ExperimentLog>& logs,
                           const std::vector<PreprocessedLog>& filtered, double gear_ratio) {
  const DeflectionStats d = Deflection(logs, filtered, gear_ratio);
  return fmt::format("; the spring deflection q_motor/eta - q_load varies by RMS {:.2g} rad, {:.3g} "
                     "times the load encoder's smallest step ({:.2g} rad)",
                     d.rms, d.rms / d.encoder_step, d.encoder_step);
}

}  // namespace

// A spring deflection below the load encoder's step: k_s and k_d are not seen. Without a
// prior (or a fixed value) on each, a not_identifiable fault before any fit; with them, the
// priors decide and the plant file lists them.
void CheckSpringVisible(const std::vector<ExperimentLog>& logs,
                        const std::vector<PreprocessedLog>& filtered, IdentifyResult* r) {
  const DeflectionStats d = Deflection(logs, filtered, r->constants.gear_ratio);
  // A load encoder that never moves is the equation error's zero columns, named there.
  if (!std::isfinite(d.encoder_step) || !(d.rms < d.encoder_step)) return;
  RankDeficiency unseen, decided;
  const std::string reason = fmt::format(
      "the spring deflection q_motor/eta - q_load (RMS {:.2g} rad about its mean) is below the "
      "load encoder's resolution ({:.2g} rad, its smallest step in the log)",
      d.rms, d.encoder_step);
  for (const char* name : {"k_s", "k_d"}) {
    const auto it = r->spec.parameters.find(name);
    if (it != r->spec.parameters.end() && it->second.fixed) continue;
    const bool prior = it != r->spec.parameters.end() && it->second.prior.has_value();
    (prior ? decided : unseen).parameters.push_back(name);
  }
  if (!unseen.parameters.empty()) {
    unseen.reason = reason;
    r->faults.push_back(NotIdentifiableFault(unseen, logs.size()));
  } else if (!decided.parameters.empty()) {
    decided.reason = reason + "; the prior decides " + (decided.parameters.size() == 1 ? "it" : "them");
    r->spring_decided_by_prior = decided;
  }
}

void AddDeflectionNotes(const std::vector<ExperimentLog>& logs,
                        const std::vector<PreprocessedLog>& filtered, double gear_ratio,
                        std::vector<RankDeficiency>* deficiencies) {
  for (RankDeficiency& d : *deficiencies) {
    const bool spring = std::any_of(d.parameters.begin(), d.parameters.end(), [](const std::string& n) {
      return n == "k_s" || n == "k_d";
    });
    if (spring) d.reason += DeflectionNote(logs, filtered, gear_ratio);
  }
}

}  // namespace ninatune::identification
