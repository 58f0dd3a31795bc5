// Tiny tuning problems for the tuner tests: the two-link arm of the paper's Section 6 on
// 1 s scenarios, a handful of evaluations (tests are fast; speed is for benchmarks).
#pragma once

#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <string>

#include "src/io/gains_file.h"
#include "tuners/tuner.h"

namespace ninatune::tuners::testing {

// The tuned gains file as `tune` writes it (the provenance holds no times, so equal results
// give equal bytes).
inline std::string GainsText(const TuningProblem& problem, const TuneResult& r) {
  io::GainsFile g;
  g.controller = r.best_controller;
  g.stability_yaml = StabilityYaml(r.best_controller, r.best_evaluation, problem.objective.theorem2_margin);
  g.provenance_yaml = ProvenanceYaml(problem, r, "test");
  return io::FormatGainsFile(g);
}

inline std::string Source(const std::string& relative) {
  return std::string(NINATUNE_SOURCE_DIR) + "/" + relative;
}

inline std::filesystem::path TempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("ninatune_tuners_" + name + "_" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::string WriteText(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path) << text;
  return path.string();
}

// A two-link problem: the load-side K and Lambda (tied over both joints) free, two 1 s
// scenarios (nominal and stiffness +20 %). `extra_search` is appended to the search map.
inline std::string TinyProblemText(const std::string& start_gains, int max_evals,
                                   const std::string& k_bounds = "[1, 50]") {
  return "tuning:\n"
         "  plant: " + Source("configs/plants/two_link_table1.yaml") + "\n"
         "  start_gains: " + start_gains + "\n"
         "  mode: continuous\n"
         "  free:\n"
         "    - {gain: K, subsystems: [load_1, load_2], bounds: " + k_bounds + "}\n"
         "    - {gain: Lambda, subsystems: [load_1, load_2], bounds: [1, 30]}\n"
         "  scenarios:\n"
         "    - {file: " + Source("configs/scenarios/section6_sinusoid.yaml") + ", duration: 1.0}\n"
         "    - {file: " + Source("configs/scenarios/section6_sinusoid.yaml") +
         ", name: stiff, duration: 1.0, stiffness_scale: 1.2}\n"
         "  objective:\n"
         "    terms: {itae: {weight: 1, scale: 0.01}, chattering: {weight: 0.01, scale: 100}}\n"
         "  theorem2: {margin: 0.1, window: 0.1, safety_factor: 1.2}\n"
         "  search: {seed: 3, max_evals: " + std::to_string(max_evals) +
         ", lhs_points: 3, global: {evals: 4, population: 4}, local: {evals: 4, starts: 1}}\n";
}

}  // namespace ninatune::tuners::testing
