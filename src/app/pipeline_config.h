// The pipeline file of `ninatune run`: which logs to identify from, which tuning
// problem to solve on the identified plant, how to verify and what to export.
//
//   pipeline:
//     identify:
//       model: rig                          # rig | rigid_axis
//       logs: [../examples/rig_2kg_estimation.csv]      # estimation logs (at least one)
//       validate: [../examples/rig_2kg_validation.csv]  # held-out logs (optional)
//       spec: ../identification/rig.yaml    # optional experiment spec
//       method: output_error                # optional: output_error | equation_error
//       gear_ratio: 50                      # optional, if not in the logs or the spec
//     tune:
//       problem: rig_tune.yaml              # its `plant` is replaced by identify/plant.yaml
//       max_evals: 200                      # optional budget override
//       seed: 1                             # optional seed override
//     verify:
//       problem: rig_tune.yaml              # optional: its scenario set (default: the
//                                           # plant's default set, as `ninatune verify`)
//       sample_time: 0.001                  # optional T_c (default: the gains')
//     export:
//       formats: [yaml, json, c-header, ros2]
//
// Paths are relative to the pipeline file. Unknown keys, missing files and bad values are
// core::InputError naming the file, line and key (exit 2), before any stage runs.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tuners/export_formats.h"

namespace ninatune::app {

struct PipelineConfig {
  std::string source;  // the pipeline file
  // identify
  std::string model = "rig";
  std::vector<std::string> logs, validation_logs;  // resolved paths
  std::string spec;                                // "" = none
  std::string method;                              // "" = the spec's
  std::optional<double> gear_ratio;
  // tune
  std::string tune_problem;
  std::optional<int> max_evals;
  std::optional<std::uint64_t> seed;
  // verify
  std::string verify_problem;  // "" = the plant's default set
  std::optional<double> sample_time;
  // export
  std::vector<tuners::ExportFormat> export_formats;
};

PipelineConfig LoadPipelineConfig(const std::string& path);

}  // namespace ninatune::app
