// The metrics file (DESIGN.md section 9), written by `simulate` as DIR/metrics.json and by
// `compare` as DIR/<controller>/metrics.json:
//
//   {"controller": "nina", "scenario": "section6_sinusoid", "status": "ok",
//    "subsystems": {"load_1": {"ssp_deg": [lo, hi], "ctp_s": .., "sse": [lo, hi], "cte_s": ..,
//                              "rms_deg": .., "max_abs_deg": .., "iae": .., "ise": .., "itae": ..,
//                              "peak_tau": .., "tau_tv_per_s": .., "saturated_s": ..},
//                   "motor_1": {...}, ...}}
//
// Key order is fixed: the top-level keys as above, subsystems in the order load_1, motor_1,
// load_2, motor_2, ... (other names after them, alphabetically), metric keys as above.
// Numbers are written as the shortest decimal that reads back exactly; a non-finite metric
// (a diverged run) is written as null and read back as NaN.
#pragma once

#include <string>

#include "src/metrics/tracking_metrics.h"

namespace ninatune::io {

// The JSON text (2-space indented, ending in a newline).
std::string FormatMetricsJson(const metrics::TraceMetrics& metrics);
// FormatMetricsJson, written atomically (io/atomic_file.h).
void WriteMetricsJson(const std::string& path, const metrics::TraceMetrics& metrics);

// Reads a metrics file back (strict: every key above, nothing else). Throws core::InputError
// naming the file, the line and the key.
metrics::TraceMetrics ReadMetricsJson(const std::string& path);
// Same, from text; `source_name` stands for the file name in messages.
metrics::TraceMetrics ParseMetricsJson(const std::string& text, const std::string& source_name);

}  // namespace ninatune::io
