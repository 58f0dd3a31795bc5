// The `identification` block of the plant file (DESIGN.md section 9): the provenance of an
// identification (method, logs, spec, constants, preprocessing, channel delays, both fits'
// values, noise levels, uncertainty method, correlation, sensor offsets, priors, validation
// fits, numerical outcomes, warnings) as YAML text, from the result of Identify.
//
// Thread safety: pure function.
#pragma once

#include <string>

#include "identification/identify.h"

namespace ninatune::identification {

// `log_sample_time`: the first estimation log's sample period (the HAC bandwidth in s).
std::string IdentificationYaml(const IdentifyOptions& options, const IdentifyResult& result,
                               double log_sample_time);

}  // namespace ninatune::identification
