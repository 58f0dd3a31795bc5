// Files for the Monte Carlo verification tests (`verify --samples`, also under MPI): the 2 kg
// rig with a covariance, and a short ramp-and-swing problem on it.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

#include "src/io/plant_file.h"
#include "tests/app/cli_runner.h"
#include "tests/rig_covariance.h"

namespace ninatune::testing {

// RigWithCovariance(fraction) (tests/rig_covariance.h), written to `dir`.
inline std::string RigWithCovariance(const std::filesystem::path& dir, double fraction) {
  const std::string path = (dir / "rig_cov.yaml").string();
  io::WritePlantFile(path, RigWithCovariance(fraction));
  return path;
}

// The ramp-and-swing shortened to 11 s (t_M1 = 10 s stays in the waving phase).
inline std::string ShortProblem(const std::filesystem::path& dir, const std::string& plant) {
  const std::string path = (dir / "problem.yaml").string();
  std::ofstream(path) << "tuning:\n"
                         "  plant: " << plant << "\n"
                         "  start_gains: " << SourcePath("configs/gains/rig_tuned.yaml") << "\n"
                         "  mode: continuous\n"
                         "  free:\n"
                         "    - {gain: K, subsystems: [load_1], bounds: [0.1, 100]}\n"
                         "  scenarios:\n"
                         "    - {file: " << SourcePath("configs/scenarios/section7_ramp_swing.yaml")
                      << ", duration: 11.0}\n"
                         "  objective:\n"
                         "    terms: {itae: {weight: 1, scale: 0.01}}\n"
                         "  theorem2: {margin: 0.1, window: 0.1, safety_factor: 1.2}\n";
  return path;
}

}  // namespace ninatune::testing
