// Loading and checking one experiment log (DESIGN.md sections 6 and 9).
//
// A log is a CSV file: `#` comment lines before the header, of which `# key: value` lines are
// metadata (`# gear_ratio: 50`); a header row; numeric rows. The experiment spec maps its
// columns onto the model's signals (default: the signal's own name, scale 1).
//
// Checks, each failure a core::InputError naming the file, the 1-based line (row) and the
// column: required columns present; every cell finite; time strictly increasing; sampling
// uniform to within `max_jitter` of the median period; every signal inside its plausible
// range (a link angle beyond two turns is taken for degrees: the message says which scale to
// set); a sampling period between 1 us and 50 ms (a time column in ms is the usual cause);
// at least 50 samples after trimming.
//
// Known constants (gear ratio, Coulomb velocity) come from three places: the log's metadata,
// the spec's `constants`, the command line. Two places that disagree are an error naming
// both; a constant the model needs and nobody gives is an error saying where to give it.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "identification/experiment_spec.h"

namespace ninatune::identification {

struct ExperimentLog {
  std::string source;                                   // file name
  std::map<std::string, std::string> metadata;          // `# key: value` lines
  std::map<std::string, std::vector<double>> signals;   // model signal -> samples (SI)
  double sample_time = 0.0;                             // s, median period
  double max_jitter = 0.0;                              // largest |dt - median| / median
  bool has(const std::string& signal) const { return signals.count(signal) > 0; }
  const std::vector<double>& at(const std::string& signal) const { return signals.at(signal); }
  std::size_t size() const { return signals.at("t").size(); }
};

ExperimentLog LoadExperimentLog(const std::string& path, ModelKind kind, const ExperimentSpec& spec);
ExperimentLog ParseExperimentLog(const std::string& text, const std::string& source_name,
                                 ModelKind kind, const ExperimentSpec& spec);

struct KnownConstants {
  double gear_ratio = 1.0;        // eta (rig only)
  double coulomb_velocity = 0.05; // v_c of tanh(v / v_c)
  std::map<std::string, std::string> origin;  // constant -> where it came from
};

// Unit and frame checks before any fit; each failure is a core::InputError naming the log,
// the column and the spec key to change. Rig: the slope of q_motor against q_load must be
// near the gear ratio (a slope near 1 means q_motor is in link-side units, near 1/eta^2 or
// eta^2 a gear ratio applied twice or missing, near 57.3 or 1/57.3 one encoder in degrees,
// negative a reversed encoder, anything else a wrong gear ratio).
void CheckUnitsAndFrame(ModelKind kind, const ExperimentLog& log, const KnownConstants& constants,
                        const ExperimentSpec& spec);

// Resolves the constants from the logs' metadata, the spec and the command line.
KnownConstants ResolveConstants(ModelKind kind, const std::vector<ExperimentLog>& logs,
                                const ExperimentSpec& spec,
                                std::optional<double> command_line_gear_ratio);

}  // namespace ninatune::identification
