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

// The accepted range of a Coulomb velocity v_c, the width of the smooth sign tanh(v / v_c) of
// the Coulomb friction (rad/s on a rig's motor shaft, m/s on a rigid axis; defaults 0.05 and
// 1e-3). Below 1e-6 the transition is narrower than any logged velocity resolves (one count
// of a 24-bit encoder in a 1 ms sample is 4e-4 rad/s), so it is a step, and its slope
// F_c / v_c makes the model stiff (at 1e-300 the RK4 sub-steps exceeded any limit). Above
// 1e3 it is linear over every speed a drive reaches (10,000 rpm is 1047 rad/s), so the
// Coulomb term turns into viscous friction and tau_c cannot be told from b (at 1e300 no
// output depended on it).
inline constexpr double kMinCoulombVelocity = 1e-6;
inline constexpr double kMaxCoulombVelocity = 1e3;

// Empty when `value` is a Coulomb velocity in that range; else "expected a number in
// [1e-06, 1000] ..., found <written>" with the reason. `written` is the value as given (a
// NaN or a word included).
std::string CoulombVelocityProblem(double value, const std::string& written);

// Physical-validity problems of a parameter set (empty when valid): inertias, masses,
// lengths and stiffness must be positive and finite; frictions and dampings non-negative;
// the rig's gravity torque g_load finite, of either sign.
std::vector<std::string> ValidityProblems(const TwoLinkParameters<double>& p);
std::vector<std::string> ValidityProblems(const RigParameters<double>& p);

}  // namespace ninatune::models
