// Export of NINA gains as the controller itself: a dependency-free C99 step
// function (libm and memcpy only, no allocation, no mutable globals) that is the same
// digital controller as the simulator's sampled mode (src/simulation/simulator.h), written as
// two files, ninatune_controller.h and ninatune_controller.c.
//
// What the generated step computes, once per sample period T_c (cascade_controller.h):
//   load law    Eq. (7), (18), (36) on the link angle: tau_alpha, saturated at the load limit;
//   Eq. (51)    the motor reference beta_r (link side), updated by its exact zero-order-hold
//               solution; beta_r(0) = alpha(0) + tau_alpha(0)/k_s on the first call;
//   motor law   on the motor shaft, tracking eta beta_r with rate eta beta_r_dot; its output,
//               saturated at the motor limit, is the motor-shaft torque to hold;
//   then the adaptive estimates advance by forward Euler, with conditional integration while
//   saturated (DESIGN.md section 3) if the gains have it on.
// Velocities: `<p>_step` takes positions only and forms backward differences over T_c (zero
// on the first call: the rig starts at rest), which is the simulator's sampled mode with the
// scenario's `noise: {velocity_source: difference}`; `<p>_step_with_velocity` takes measured
// velocities, which is the simulator's default (`velocity_source: state`). The arithmetic is
// written in the same order as the C++ controller, so both give the same doubles (tested to
// 1e-9 relative by tests/tuners/c_controller_replay_test.cc).
// What the simulator never sees: a NaN or infinite measurement or reference, or a result that
// overflows, makes the step return a non-zero <P>_STEP_* code and hold the last torques with
// the state untouched (the next accepted step differences over the whole gap), instead of
// giving out NaN and keeping it in the estimates forever. The caller's state buffer is copied
// with memcpy, so it needs no alignment (tests/tuners/c_controller_driver.c checks both).
//
// The gear ratio per joint is not part of a gains file (it is a plant constant), so the caller
// passes it (from the plant file or the command line). `symbol_prefix` renames the public
// symbols (`nina_step` -> `<prefix>_step`, `NINA_NUM_JOINTS` -> `<PREFIX>_NUM_JOINTS`) so that
// two exported controllers can live in one binary; the default gives the `nina_` names.
// Thread safety: pure functions.
#pragma once

#include <string>
#include <vector>

#include "src/io/gains_file.h"
#include "tuners/export_formats.h"

namespace ninatune::tuners {

inline constexpr const char* kCControllerHeaderName = "ninatune_controller.h";
inline constexpr const char* kCControllerSourceName = "ninatune_controller.c";

struct CControllerOptions {
  std::vector<double> gear_ratio;       // eta per joint (1 on the two-link arm)
  std::string symbol_prefix = "nina";   // a C identifier: [a-z][a-z0-9_]*
};

struct CControllerFiles {
  std::string header;  // ninatune_controller.h
  std::string source;  // ninatune_controller.c
};

// Throws core::InputError (naming info.source_path and the key) for gains that have no
// verified discretisation (no controller.sample_time), gains of another law than NINA, a
// gear ratio list that does not match the joints, or a prefix that is not a C identifier.
CControllerFiles FormatCController(const io::GainsFile& gains, const CControllerOptions& options,
                                   const ExportInfo& info);

}  // namespace ninatune::tuners
