// The 2 kg rig plant file with a diagonal covariance, for the covariance-sampling and Monte
// Carlo verification tests: 1-sigma = `fraction` of J_load, g_load, k_s, k_d and J_motor (the
// zero-valued friction parameters get no spread).
#pragma once

#include <string>
#include <variant>
#include <vector>

#include "src/io/plant_file.h"

namespace ninatune::testing {

inline io::PlantFile RigWithCovariance(double fraction) {
  io::PlantFile file =
      io::LoadPlantFile(std::string(NINATUNE_SOURCE_DIR) + "/configs/plants/rig_2kg.yaml");
  const auto& rig = std::get<models::FlexibleJointRig<double>>(file.model);
  std::vector<double> nominal(rig.parameters().Size());
  rig.parameters().ToArray(nominal.data());
  file.covariance.assign(nominal.size(), std::vector<double>(nominal.size(), 0.0));
  for (const int i : {0, 2, 3, 4, 5}) {
    file.covariance[i][i] = fraction * fraction * nominal[i] * nominal[i];
  }
  return file;
}

}  // namespace ninatune::testing
