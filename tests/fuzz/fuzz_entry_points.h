// The entry points shared by the libFuzzer targets (tests/fuzz/*_fuzzer.cc) and their plain
// GoogleTest replay (tests/io/fuzz_regression_test.cc): each takes the raw bytes of one input,
// feeds them to a loader as text, and swallows core::InputError — the expected outcome of bad
// input. Anything else (another exception, a sanitizer report, a crash) escapes, which is what
// the fuzzer is looking for.
//
// Input kinds and how the bytes are read:
//   rig_log          first byte selects the reader (rig log with the default spec, rigid_axis
//                    log, or the plain NumericCsv table), the rest is the file text;
//   yaml_loaders     first byte selects the loader (plant, gains, scenario, tuning problem,
//                    compare config), the rest is the YAML text;
//   experiment_spec  the spec text; a spec that loads is then applied to a fixed small log,
//                    so the column mapping, scales and ranges are exercised too;
//   scenario         a scenario file; one that loads is written by FormatScenarioFile and
//                    must load again (a writer whose output its reader refuses is a bug);
//   tuning_problem   a tuning problem (time grids of its scenarios against sample_time);
//   export_input     a gains file as `export` reads it: parsed, its stability block checked
//                    against the gains (tuners/stability_block.h), exported in every format;
//                    the yaml export must load again with the same stability verdict.
// The tuning problem is parsed as if it were a file in configs/tune/ of the source tree, so
// that the relative plant/gains/scenario paths of the seed files resolve. The compare config
// has only a path-based loader: the bytes go to one temporary file per process.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <fstream>
#include <string>
#include <string_view>
#include <unistd.h>

#include "identification/experiment_log.h"
#include "identification/experiment_spec.h"
#include "src/core/input_error.h"
#include "src/io/compare_file.h"
#include "src/io/gains_file.h"
#include "src/io/plant_file.h"
#include "src/io/reference_csv.h"
#include "src/io/scenario_file.h"
#include "tuners/export_formats.h"
#include "tuners/stability_block.h"
#include "tuners/tuning_problem.h"

namespace ninatune::fuzz {

inline std::string SourceDir() { return NINATUNE_SOURCE_DIR; }

// A small valid rig log (60 samples at 1 kHz), for applying fuzzed specs.
inline const std::string& FixedRigLog() {
  static const std::string text = [] {
    std::string out = "# gear_ratio: 50\n# coulomb_velocity: 0.05\nt,q_load,q_motor,tau_motor,tau_load\n";
    for (int i = 0; i < 60; ++i) {
      const double t = 0.001 * i;
      out += std::to_string(t) + "," + std::to_string(0.1 * t) + "," + std::to_string(5.0 * t) +
             "," + std::to_string(0.01 * i) + "," + std::to_string(0.02 * i) + "\n";
    }
    return out;
  }();
  return text;
}

inline void RunRigLog(std::string_view bytes) {
  if (bytes.empty()) return;
  const unsigned selector = static_cast<unsigned char>(bytes[0]) % 3;
  const std::string text(bytes.substr(1));
  try {
    if (selector == 0) {
      identification::ParseExperimentLog(text, "fuzz_log.csv", identification::ModelKind::kRig,
                                         identification::ExperimentSpec{});
    } else if (selector == 1) {
      identification::ParseExperimentLog(text, "fuzz_log.csv",
                                         identification::ModelKind::kRigidAxis,
                                         identification::ExperimentSpec{});
    } else {
      io::ParseNumericCsv(text, "fuzz_table.csv", /*allow_non_finite=*/(bytes.size() % 2) == 0);
    }
  } catch (const core::InputError&) {
  }
}

inline std::string CompareTempPath() {
  static const std::string path =
      (std::filesystem::temp_directory_path() /
       ("ninatune_fuzz_compare_" + std::to_string(::getpid()) + ".yaml"))
          .string();
  return path;
}

inline void RunYamlLoaders(std::string_view bytes) {
  if (bytes.empty()) return;
  const unsigned selector = static_cast<unsigned char>(bytes[0]) % 5;
  const std::string text(bytes.substr(1));
  try {
    switch (selector) {
      case 0:
        io::ParsePlantFile(text, "fuzz_plant.yaml");
        break;
      case 1:
        io::ParseGainsFile(text, "fuzz_gains.yaml");
        break;
      case 2:
        io::ParseScenarioFile(text, "fuzz_scenario.yaml");
        break;
      case 3:
        tuners::ParseTuningProblem(text, SourceDir() + "/configs/tune/fuzz_problem.yaml");
        break;
      default: {
        const std::string path = CompareTempPath();
        {
          std::ofstream out(path, std::ios::binary | std::ios::trunc);
          out.write(text.data(), static_cast<std::streamsize>(text.size()));
        }
        io::LoadCompareFile(path);
        break;
      }
    }
  } catch (const core::InputError&) {
  }
}

inline void RunExperimentSpec(std::string_view bytes) {
  const std::string text(bytes);
  try {
    const identification::ExperimentSpec spec =
        identification::ParseExperimentSpec(text, "fuzz_spec.yaml");
    const identification::ModelKind kind =
        spec.model.value_or(identification::ModelKind::kRig);
    identification::ParseExperimentLog(FixedRigLog(), "fuzz_log.csv", kind, spec);
  } catch (const core::InputError&) {
  }
}

// A writer's output that its own reader refuses: escapes as a non-InputError (a finding).
[[noreturn]] inline void ReadBackFailed(const std::string& what, const core::InputError& e) {
  throw std::logic_error(what + " does not read back: " + e.what());
}

inline void RunScenario(std::string_view bytes) {
  simulation::Scenario scenario;
  try {
    scenario = io::ParseScenarioFile(std::string(bytes),
                                     SourceDir() + "/configs/scenarios/fuzz_scenario.yaml");
  } catch (const core::InputError&) {
    return;
  }
  try {
    io::ParseScenarioFile(io::FormatScenarioFile(scenario),
                          SourceDir() + "/configs/scenarios/fuzz_written.yaml");
  } catch (const core::InputError& e) {
    ReadBackFailed("FormatScenarioFile", e);
  }
}

inline void RunTuningProblem(std::string_view bytes) {
  try {
    tuners::ParseTuningProblem(std::string(bytes), SourceDir() + "/configs/tune/fuzz_problem.yaml");
  } catch (const core::InputError&) {
  }
}

inline void RunExportInput(std::string_view bytes) {
  io::GainsFile gains;
  bool valid = false;
  try {
    gains = io::ParseGainsFile(std::string(bytes), "fuzz_gains.yaml");
    valid = tuners::CheckStabilityBlock(gains, "fuzz_gains.yaml").Valid();
  } catch (const core::InputError&) {
    return;
  }
  if (gains.controller.type != controllers::ControllerType::kNina) return;  // export is NINA's
  const tuners::ExportInfo info{"fuzz_gains.yaml", "0000000000000000", "fuzz", "fuzz"};
  for (const tuners::ExportFormat format :
       {tuners::ExportFormat::kJson, tuners::ExportFormat::kCHeader, tuners::ExportFormat::kRos2}) {
    tuners::FormatExport(gains, format, info);
  }
  const std::string yaml = tuners::FormatExport(gains, tuners::ExportFormat::kYaml, info);
  try {
    const io::GainsFile back = io::ParseGainsFile(yaml, "fuzz_export.yaml");
    if (tuners::CheckStabilityBlock(back, "fuzz_export.yaml").Valid() != valid) {
      throw std::logic_error("the yaml export changed the stability verdict");
    }
  } catch (const core::InputError& e) {
    ReadBackFailed("the yaml export", e);
  }
}

}  // namespace ninatune::fuzz
