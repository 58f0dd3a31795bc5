// The trace file (DESIGN.md section 9), written by `simulate` as DIR/trace.csv: SI units,
// motor-shaft units for the rig's motor subsystems, one row per output time. Columns:
//
//   t
//   for every subsystem, in trace order (load_1, motor_1, load_2, ...):
//     <name>.ref, <name>.q, <name>.e, <name>.xi, <name>.tau, <name>.F, <name>.F_hat
//   then the extra columns, each only when the trace recorded it:
//     for every subsystem: <name>.W_hat, <name>.Fs_hat, <name>.saturated (0 or 1)
//     tau_e_<j>  (elastic torque of joint j, from 1, link side)
//     dist_<j>   (disturbance torque of joint j, link side)
//
// Numbers use "%.10g" (10 significant digits: a trace is for plots and metrics, not for
// bit-exact reloads).
#pragma once

#include <string>
#include <vector>

#include "src/io/reference_csv.h"
#include "src/simulation/trace.h"

namespace ninatune::io {

// The header of FormatTraceCsv(trace), in order.
std::vector<std::string> TraceColumnNames(const simulation::Trace& trace);

// The CSV text. Every recorded series must have one value per time (core::InvariantError
// otherwise).
std::string FormatTraceCsv(const simulation::Trace& trace);
// FormatTraceCsv, written atomically (io/atomic_file.h).
void WriteTraceCsv(const std::string& path, const simulation::Trace& trace);

// Reads a trace file back as columns (any numeric CSV, see reference_csv.h; nan and inf are
// accepted, since a trace may record a diverging run up to its end).
NumericCsv ReadTraceCsv(const std::string& path);

}  // namespace ninatune::io
