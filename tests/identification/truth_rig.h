// The synthetic rig whose logs the identification tests fit: gear ratio 50, the motor's
// Coulomb friction smoothed over 0.05 rad/s.
#pragma once

#include "identification/synthetic_log.h"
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

// 3 s at 1 kHz under the estimation multisine (0.5 s ramp, 4 generator substeps a sample)
// with real sensors: 16-bit load and 12-bit motor encoders, torque sensor sigma 0.05 N m.
inline ExcitationSpec RealSensorExcitation() {
  ExcitationSpec e;
  e.duration = 3.0;
  e.ramp_time = 0.5;
  e.substeps = 4;
  e.load_encoder_counts = 65536;
  e.motor_encoder_counts = 4096;
  e.torque_sensor_std = 0.05;
  return e;
}

}  // namespace ninatune::identification
