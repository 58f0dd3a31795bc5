// What the logs can and cannot show, and the plant-file records of it (issue 12): the spring
// against the load encoder's resolution (a deflection below the encoder's smallest step is a
// not_identifiable fault for k_s and k_d before any fit, unless priors decide them), the
// directions that a prior decides, and the identification block's `sensor_offsets`,
// `priors` and `not_identifiable` entries.
#pragma once

#include <string>
#include <vector>

#include "identification/identify.h"

namespace ninatune::identification {

// plant.identification.sensor_offsets {q_load (rad), tau_load (N m)}, sensor_offsets_sigma
// and sensor_offsets_estimated (a fixed or unseen offset: false, sigma 0). Rig parameters.
std::string SensorOffsetsYaml(const std::vector<ParameterEstimate>& parameters);

// plant.identification.priors (per parameter with a prior: mean, sigma, the posterior sigma
// and posterior / prior sigma) and not_identifiable (the parameters the data alone do not
// see, which their prior decides; [] when none).
std::string PriorsYaml(const ExperimentSpec& spec, const IdentifyResult& r);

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
