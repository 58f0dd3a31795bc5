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
//     for every load subsystem: <name>.ref_dot, <name>.ref_ddot (the reference derivatives
//       handed to the controller, rad/s and rad/s^2)
//
// Numbers are written in the shortest form that reads back to the same double (fmt's "{}"):
// a sampled trace is replayed through the exported controller (tuners/c_controller_export.h),
// whose velocity differences and gear ratio amplify any rounding of the positions (10
// significant digits gave motor-torque differences of 1e-2 N m on the rig).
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
