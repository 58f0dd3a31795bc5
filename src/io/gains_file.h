// The gains file (DESIGN.md section 9): written by `tune`, read by `simulate`, `verify`,
// `export`.
//
//   controller:
//     type: nina                                # required; the only type so far
//     sample_time: 0.001                        # optional, s, > 0; absent = continuous-only gains
//     inverse_map: {k_s: 927.0, k_d: 1.54}      # Eq. (51); one map (1 joint) or a list, per joint
//     torque_limit: {load: 200, motor: 6}       # optional, N m, >= 0; a number applies to every
//                                               # joint, a list gives one per joint; 0 or absent
//                                               # = no limit (load: on tau_alpha, link side;
//                                               # motor: at the motor shaft)
//     conditional_integration: true             # optional, default true (not in the paper)
//     subsystems:                               # load_j and motor_j for every joint j = 1..n
//       - {name: load_1, theta_s: 1.125, K: 0.135, A: 1.8e-4, B: 1.25e5, Lambda: 26.5}
//       - {name: motor_1, theta_s: 0.03, K: 0.01, A: 1.0e-6, B: 1.0e5, Lambda: 200}
//   provenance: {...}   # optional map, carried through verbatim (tool version, hashes, seed)
//   stability: {...}    # optional map, carried through verbatim (Theorem-2 margins; bound to
//                       # the gains by its gains_hash, see tuners/stability_block.h)
//
// Gains are NinaGains<double>::Fields() (theta_s, K, Lambda > 0; A, B >= 0). A subsystem may
// also give its initial adaptive estimates: `W_hat0` (W_hat(0), N m) and `F_hat0`, the initial
// steady part F_hat_s(0) (N m; F_hat = F_hat_s + W_hat sigma(xi) equals F_hat_s at xi = 0).
// The number of joints is the largest j among the names; every joint needs both subsystems.
// ParseGainsFile(FormatGainsFile(g)) == g bit for bit.
#pragma once

#include <string>

#include "src/controllers/controller_config.h"

namespace ninatune::io {

struct GainsFile {
  controllers::ControllerConfig controller;
  std::string provenance_yaml;  // the `provenance` map as YAML; "" if absent
  std::string stability_yaml;   // the `stability` map as YAML; "" if absent
};

// Reads and validates a gains file. Throws core::InputError naming file, line and key.
GainsFile LoadGainsFile(const std::string& path);
// Same, from text; `source_name` stands for the file name in messages.
GainsFile ParseGainsFile(const std::string& text, const std::string& source_name);

// The file's text (subsystems in the order load_1, motor_1, load_2, ...; torque limits as one
// number when equal for all joints; F_hat0/W_hat0 only when non-zero).
std::string FormatGainsFile(const GainsFile& gains);
// FormatGainsFile, written atomically (io/atomic_file.h).
void WriteGainsFile(const std::string& path, const GainsFile& gains);

}  // namespace ninatune::io
