// A rigid-axis log whose velocity never changes sign, shared by the identification and prior
// tests: sign(q_dot) is then the constant column of the force offset, so F_c and the offset
// are collinear, exactly in the equation error and to 1e-9 in the output error
// (tanh(q_dot / v_c) = 1). q = v t + a sin(w t) with v > a w; M = 2, F_v = 5, F_c = 1.5,
// offset 0.3; 3 s at 1 ms.
#pragma once

#include <cmath>
#include <cstdio>
#include <random>
#include <string>

namespace ninatune::identification::testing {

// `encoder_noise_std` (rad): Gaussian noise on q, seeded (deterministic); 0 = none.
inline std::string OneWayRigidAxisLog(double encoder_noise_std = 0.0) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> noise(0.0, encoder_noise_std > 0.0 ? encoder_noise_std : 1.0);
  const double mass = 2.0, viscous = 5.0, coulomb = 1.5, offset = 0.3;
  const double v = 0.2, a = 0.01, w = 2.0 * M_PI * 1.5;
  std::string text = "# coulomb_velocity: 0.001\nt,q,tau\n";
  for (int i = 0; i < 3000; ++i) {
    const double t = i * 1e-3;
    const double q = v * t + a * std::sin(w * t), qd = v + a * w * std::cos(w * t);
    const double qdd = -a * w * w * std::sin(w * t);
    char row[128];
    std::snprintf(row, sizeof row, "%.6f,%.9f,%.9f\n", t,
                  q + (encoder_noise_std > 0.0 ? noise(rng) : 0.0),
                  mass * qdd + viscous * qd + coulomb * (qd > 0 ? 1.0 : -1.0) + offset);
    text += row;
  }
  return text;
}

}  // namespace ninatune::identification::testing
