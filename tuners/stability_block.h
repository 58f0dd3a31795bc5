// Binding of a gains file's `stability` block to the exact gains it was computed for.
//
// `tune` writes the block from its Theorem-2 re-check (tuner.h StabilityYaml). A gains file
// edited by hand afterwards (a K lowered below its K_min, a B raised to DBL_MAX) would keep a
// block that no longer describes its gains. So the block carries
//
//   gains_hash: '<16 hex digits>'    # HashText of the controller block alone
//   computed_for:                    # the NINA gains the block was computed for
//     load_1: {theta_s: ..., K: ..., A: ..., B: ..., Lambda: ...}
//
// The hash covers the whole `controller` block as FormatGainsFile writes it (every gain,
// initial estimate, inverse map, torque limit, sample_time, conditional_integration) and
// nothing of the stability or provenance blocks, so keys added to the stability block later do
// not change it. CheckStabilityBlock then (1) compares the hash and names every gain that
// differs from `computed_for` (old vs new value), and (2) re-evaluates the Theorem-2
// inequality (37) K > (1 + m) A (W_s^2 + F_s^2) / (4 B) from the block's own W_s, F_s and
// required margin m against the file's gains. `export` (without --plant) and `verify` refuse
// a block that fails either (exit 3).
//
// Thread safety: pure functions.
#pragma once

#include <string>
#include <vector>

#include "src/controllers/controller_config.h"
#include "src/io/gains_file.h"
#include "src/io/json_value.h"

namespace ninatune::tuners {

// HashText of FormatGainsFile of the controller alone.
std::string ControllerHash(const controllers::ControllerConfig& controller);

// Sets the `gains_hash` and `computed_for` entries of the stability block `block` (a map).
void AddStabilityBinding(const controllers::ControllerConfig& controller, io::JsonValue* block);

struct StabilityBlockCheck {
  bool has_block = false;
  bool claims_holds = false;             // the block's `holds`
  std::vector<std::string> changes;      // "load_1.K: 4.89 in the stability block, 1e-06 in the file"
  std::vector<std::string> violations;   // the inequality fails for the file's gains
  bool has_hash = false;                 // false: an unbound block (older ninatune, by hand)
  // True when the block is present, says holds, carries the matching gains_hash and the
  // inequality holds for the file's gains.
  bool Valid() const {
    return has_block && claims_holds && has_hash && changes.empty() && violations.empty();
  }
};

// Reads `gains.stability_yaml` (`source` names the file in messages). Throws core::InputError
// when the block is malformed (a subsystem entry without W_s, ...).
StabilityBlockCheck CheckStabilityBlock(const io::GainsFile& gains, const std::string& source);

}  // namespace ninatune::tuners
