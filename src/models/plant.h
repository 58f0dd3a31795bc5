// The closed-loop plants ninatune simulates, as one value type, and the plant perturbations
// a scenario may apply (paper Section 6.3: link lengths, joint stiffness; loads).
#pragma once

#include <string>
#include <variant>
#include <vector>

#include "src/models/flexible_joint_rig.h"
#include "src/models/two_link_flexible_arm.h"

namespace ninatune::models {

using FlexiblePlant = std::variant<TwoLinkFlexibleArm<double>, FlexibleJointRig<double>>;

inline int NumJoints(const FlexiblePlant& plant) {
  return std::visit([](const auto& model) { return model.num_joints(); }, plant);
}

// The gear ratio eta of every joint (motor-shaft angle / link-side motor angle; 1: direct).
inline std::vector<double> GearRatiosOf(const FlexiblePlant& plant) {
  return std::visit(
      [](const auto& model) {
        std::vector<double> ratios;
        for (int j = 0; j < model.num_joints(); ++j) ratios.push_back(model.Motor(j).gear_ratio);
        return ratios;
      },
      plant);
}

// Name used in plant files: two_link_flexible_arm or flexible_joint_rig.
std::string ModelName(const FlexiblePlant& plant);

// Scale factors applied to a plant before a simulation (1 = nominal).
struct PlantPerturbation {
  double load_scale = 1.0;         // rig: J_load and g_load; arm: m_2 (the payload link)
  double link_length_scale = 1.0;  // arm: l_1, l_2, d_1, d_2 (rig: must stay 1)
  double stiffness_scale = 1.0;    // k_s of every joint

  bool IsNominal() const {
    return load_scale == 1.0 && link_length_scale == 1.0 && stiffness_scale == 1.0;
  }
};

FlexiblePlant Perturb(const FlexiblePlant& plant, const PlantPerturbation& perturbation);

// Physical-validity problems of a parameter set (empty when valid): inertias, masses,
// lengths and stiffness must be positive and finite; frictions and dampings non-negative.
std::vector<std::string> ValidityProblems(const TwoLinkParameters<double>& p);
std::vector<std::string> ValidityProblems(const RigParameters<double>& p);

}  // namespace ninatune::models
