// The synthetic rig whose logs the identification tests fit: gear ratio 50, the motor's
// Coulomb friction smoothed over 0.05 rad/s.
#pragma once

#include "src/models/flexible_joint_rig.h"

namespace ninatune::identification {

inline models::FlexibleJointRig<double> TruthRig() {
  models::RigParameters<double> p;
  p.J_load = 1.25;
  p.b_load = 0.08;
  p.g_load = 16.5;
  p.k_s = 850.0;
  p.k_d = 1.8;
  p.J_motor = 5.2e-4;
  p.b_motor = 3e-4;
  p.tau_c_motor = 0.012;
  return models::FlexibleJointRig<double>(p, {50.0, 0.05});
}

}  // namespace ninatune::identification
