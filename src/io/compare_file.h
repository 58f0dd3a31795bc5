// The comparison config of `ninatune compare` (paper Section 6: NINA vs FT-SMC vs RBFN):
//
//   compare:
//     name: section6
//     plant: ../plants/two_link_table1.yaml          # paths relative to this file
//     scenario: ../scenarios/section6_sinusoid.yaml
//     mode: continuous                                # or sampled (then sample_time, s)
//     integrator: {kind: rk4, rk4_step: 4.0e-6}       # or {kind: cvode, rtol: 1e-6, atol: 1e-8}
//     controllers:                                    # one run each, in this order
//       - {name: nina,  gains: ../gains/two_link_table2.yaml}
//       - {name: ftsmc, gains: ../gains/two_link_ftsmc.yaml}
//     sweep: {parameter: link_length_scale, values: [0.8, 1.0, 1.2]}   # optional
//     recovery_tolerance_deg: 0.01   # optional; disturbance recovery band (step studies)
//
// Every file named here must exist when the config is loaded; a missing one is an error at
// the line of its key (io::ReferencedFile).
//
// A sweep repeats every controller run with the scenario's plant perturbation `parameter`
// (load_scale, link_length_scale or stiffness_scale) set to each value, each value's runs in
// DIR/<controller>/<parameter>_<value> (SweepDirectoryName); two values that name one
// directory (0.8 twice, or 1 and 1.0000001: the name has six significant digits) are an
// error at the line of `values`.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "src/simulation/simulator.h"

namespace ninatune::io {

struct CompareRun {
  std::string name;        // directory name of its results: letters, digits, _ and -
  std::string gains_path;  // resolved
};

struct CompareSweep {
  std::string parameter;   // load_scale, link_length_scale or stiffness_scale
  std::vector<double> values;
};

struct CompareConfig {
  std::string name;
  std::string plant_path;     // resolved against the config file's directory
  std::string scenario_path;  // resolved
  simulation::SimulationOptions options;
  std::vector<CompareRun> controllers;
  std::optional<CompareSweep> sweep;
  double recovery_tolerance_deg = 0.01;
};

CompareConfig LoadCompareFile(const std::string& path);

// The directory of a sweep value's run under its controller's: "<parameter>_<value>", the
// value with {:g} (six significant digits), e.g. "stiffness_scale_0.8".
std::string SweepDirectoryName(const std::string& parameter, double value);

// Sets the perturbation named by a sweep on a scenario.
void ApplySweepValue(const std::string& parameter, double value, simulation::Scenario* scenario);

}  // namespace ninatune::io
