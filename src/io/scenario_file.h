// The scenario file: what a simulation is asked to do (DESIGN.md section 4), as YAML. Units
// are SI, angles in radians (link side; the rig's reference is the link angle).
//
//   scenario:
//     name: section6_sinusoid       # optional; default: the file name without extension
//     duration: 10.0                # s, > 0
//     output_period: 0.001          # optional, s, in (0, duration]; default 1e-3
//     steady_state_start: 4.0       # optional t_M1, s, in [0, duration]; default 4
//     estimation_steady_start: 4.0  # optional t_M2, s, in [0, duration]; default 4
//     reference:                    # one entry per joint, in joint order
//       - {type: sinusoid, amplitude: .., angular_frequency: ..}   # + offset, phase (0)
//       - {type: step, final: ..}                                  # + initial (0), time (0)
//       - {type: ramp_swing, rate: .., target: ..}   # + start, ramp_start_time, amplitude,
//                                                    #   frequency (Hz) (all 0 by default)
//       - {type: multisine, components: [{amplitude: .., frequency: ..}]}  # + offset, phase
//       - {type: csv, file: ref.csv, column: r}      # column default r; see reference_csv.h
//       - {type: table, time: [..], value: [..]}     # the samples inline
//       # any entry: prefilter_bandwidth (rad/s, >= 0; 0 = none, the default)
//     initial_state: {q: [..], q_dot: [..], motor: [..], motor_dot: [..]}  # optional lists,
//                                   # per joint (motor angles on the link side); see scenario.h
//     disturbances:                 # optional; link-side torque on `joint` (from 1 in the file)
//       - {joint: 1, magnitude: 10.0, start: 4.0, stop: 6.0}   # start default 0; no stop = step
//     perturbation: {load_scale: 1, link_length_scale: 1, stiffness_scale: 1}   # optional, > 0
//     noise:                        # optional; sampled mode only
//       {load_position_std: 0, motor_position_std: 0, load_velocity_std: 0,
//        motor_velocity_std: 0,                       # >= 0
//        load_encoder_counts: 0, motor_encoder_counts: 0,   # counts/rev, >= 0 (0 = exact)
//        velocity_source: state,                      # or difference
//        seed: 1}                                     # unsigned 64-bit
//
// A `csv` file is found relative to the scenario file's directory (unless absolute). The file
// alone does not know the plant: CheckScenarioFitsPlant checks the joint counts once the plant
// is known.
#pragma once

#include <string>

#include "src/models/plant.h"
#include "src/simulation/scenario.h"

namespace ninatune::io {

// Reads and validates a scenario file. Throws core::InputError naming file, line and key.
simulation::Scenario LoadScenarioFile(const std::string& path);
// Same, from text; `source_name` stands for the file (csv references are found next to it).
simulation::Scenario ParseScenarioFile(const std::string& text, const std::string& source_name);

// The scenario as a file that reads back to the same values (bit for bit). A table or csv
// reference is written inline as `type: table`; a default prefilter, noise or perturbation is
// left out.
std::string FormatScenarioFile(const simulation::Scenario& scenario);
// FormatScenarioFile, written atomically (io/atomic_file.h).
void WriteScenarioFile(const std::string& path, const simulation::Scenario& scenario);

// Checks what the file alone cannot: one reference per joint, disturbance joints in range,
// initial-state lists empty or one entry per joint. Throws core::InputError naming `file` and
// the key (line 0: the Scenario no longer knows its lines).
void CheckScenarioFitsPlant(const simulation::Scenario& scenario, int num_joints,
                            const std::string& file);
// Also: the rig (one joint, no link length) must keep link_length_scale = 1.
void CheckScenarioFitsPlant(const simulation::Scenario& scenario,
                            const models::FlexiblePlant& plant, const std::string& file);

}  // namespace ninatune::io
