#include "src/models/plant.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace ninatune::models {
namespace {

template <typename Params>
std::vector<std::string> CheckSigns(const Params& p, std::initializer_list<std::string_view> positive,
                                    std::initializer_list<std::string_view> either_sign = {}) {
  std::vector<std::string> problems;
  for (const auto& field : Params::Fields()) {
    const double value = p.*(field.member);
    const bool must_be_positive =
        std::find(positive.begin(), positive.end(), field.name) != positive.end();
    const bool may_be_negative =
        std::find(either_sign.begin(), either_sign.end(), field.name) != either_sign.end();
    if (!std::isfinite(value)) {
      problems.push_back(fmt::format("{} must be finite, found {}", field.name, value));
    } else if (must_be_positive && !(value > 0.0)) {
      problems.push_back(fmt::format("{} must be > 0 {}, found {}", field.name, field.unit, value));
    } else if (value < 0.0 && !may_be_negative) {
      problems.push_back(fmt::format("{} must be >= 0 {}, found {}", field.name, field.unit, value));
    }
  }
  return problems;
}

}  // namespace

std::string CoulombVelocityProblem(double value, const std::string& written) {
  if (value >= kMinCoulombVelocity && value <= kMaxCoulombVelocity) return "";
  return fmt::format(
      "expected a number in [{}, {}] (rad/s on the motor shaft; m/s on a rigid axis), found {}: "
      "the width v_c of the Coulomb friction's tanh(v / v_c); below {} it is a step that makes "
      "the model stiff, above {} it is linear over every speed a drive reaches (viscous, not "
      "Coulomb, friction)",
      kMinCoulombVelocity, kMaxCoulombVelocity, written, kMinCoulombVelocity, kMaxCoulombVelocity);
}

std::string ModelName(const FlexiblePlant& plant) {
  return std::holds_alternative<TwoLinkFlexibleArm<double>>(plant) ? "two_link_flexible_arm"
                                                                    : "flexible_joint_rig";
}

std::vector<std::string> ValidityProblems(const TwoLinkParameters<double>& p) {
  return CheckSigns(p, {"m_1", "m_2", "l_1", "l_2", "d_1", "d_2", "J_1", "J_2", "k_s1", "k_s2"});
}

std::vector<std::string> ValidityProblems(const RigParameters<double>& p) {
  // g_load may be zero (a horizontal rig) or negative (g sin q about an encoder zero above
  // the pivot's horizontal: an arm axis, identification `gravity_sign: any`); damping k_d
  // must be > 0 because Eq. (51) divides by it.
  return CheckSigns(p, {"J_load", "k_s", "k_d", "J_motor"}, {"g_load"});
}

FlexiblePlant Perturb(const FlexiblePlant& plant, const PlantPerturbation& perturbation) {
  if (perturbation.IsNominal()) return plant;
  if (const auto* arm = std::get_if<TwoLinkFlexibleArm<double>>(&plant)) {
    TwoLinkParameters<double> p = arm->parameters();
    const double s = perturbation.link_length_scale;
    p.l_1 *= s;
    p.l_2 *= s;
    p.d_1 *= s;
    p.d_2 *= s;
    p.m_2 *= perturbation.load_scale;
    p.k_s1 *= perturbation.stiffness_scale;
    p.k_s2 *= perturbation.stiffness_scale;
    return TwoLinkFlexibleArm<double>(p, arm->link_inertia());
  }
  const auto& rig = std::get<FlexibleJointRig<double>>(plant);
  RigParameters<double> p = rig.parameters();
  p.J_load *= perturbation.load_scale;
  p.g_load *= perturbation.load_scale;
  p.k_s *= perturbation.stiffness_scale;
  return FlexibleJointRig<double>(p, rig.constants());
}

}  // namespace ninatune::models
