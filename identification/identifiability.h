// What the logs can and cannot show: the spring against the load encoder's resolution (a
// deflection below the encoder's smallest step is a not_identifiable fault for k_s and k_d
// before any fit, unless priors decide them) and the directions that a prior decides. The
// plant file's records of it (`sensor_offsets`, `priors`, `not_identifiable`) are written by
// identification_yaml.h.
#pragma once

#include <string>
#include <vector>

#include "identification/identify.h"

namespace ninatune::identification {

// The spring deflection q_motor/eta - q_load of the (filtered) logs: its RMS about the mean
// and the load encoder's resolution (the smallest non-zero step of the raw q_load).
struct DeflectionStats {
  double rms = 0.0;
  double encoder_step = INFINITY;
};
DeflectionStats Deflection(const std::vector<ExperimentLog>& logs,
                           const std::vector<PreprocessedLog>& filtered, double gear_ratio);

// A deflection RMS below the encoder step: a not_identifiable fault for k_s and k_d (those
// neither fixed nor with a prior) in r->faults, or, when priors decide every one of them,
// r->spring_decided_by_prior. A load encoder that never moves is left to the zero-column test.
void CheckSpringVisible(const std::vector<ExperimentLog>& logs,
                        const std::vector<PreprocessedLog>& filtered, IdentifyResult* r);

// Appends the deflection's numbers to the reason of every deficiency that involves k_s or k_d.
void AddDeflectionNotes(const std::vector<ExperimentLog>& logs,
                        const std::vector<PreprocessedLog>& filtered, double gear_ratio,
                        std::vector<RankDeficiency>* deficiencies);

}  // namespace ninatune::identification
