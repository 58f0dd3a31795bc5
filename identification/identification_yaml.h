// The `identification` block of the plant file (DESIGN.md section 9): the provenance of an
// identification (method, logs, spec, constants, preprocessing, channel delays, both fits'
// values, noise levels, uncertainty method, correlation, sensor offsets, priors, validation
// fits, numerical outcomes, warnings), from the result of Identify: one field table that
// builds an io::JsonValue document, written by the one YAML writer (src/io/yaml_writer.h).
//
// Thread safety: pure function.
#pragma once

#include <string>

#include "identification/identify.h"
#include "src/io/json_value.h"

namespace ninatune::identification {

// `log_sample_time`: the first estimation log's sample period (the HAC bandwidth in s).
io::JsonValue IdentificationBlock(const IdentifyOptions& options, const IdentifyResult& result,
                                  double log_sample_time);
// The output error's uncertainty record (`uncertainty:`): the method, the HAC bandwidth
// (`step`: the fit's sample period) and for hac_and_logs the record over the logs.
io::JsonValue UncertaintyBlock(const OutputErrorResult& oe, double step);
// The block as YAML text (io::FormatYaml of IdentificationBlock).
std::string IdentificationYaml(const IdentifyOptions& options, const IdentifyResult& result,
                               double log_sample_time);

}  // namespace ninatune::identification
