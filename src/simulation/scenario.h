// A scenario is data (DESIGN.md section 4): what the closed loop is asked to do, under which
// disturbances, perturbations and measurement imperfections. Loaded from YAML by
// io/scenario_file.h; immutable during a simulation.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "src/controllers/reference.h"
#include "src/models/plant.h"

namespace ninatune::simulation {

// A link-side disturbance torque `magnitude` on `joint` for start <= t < stop: a pulse
// ("impulse" in the paper's Section 6.3, 10 N m from 4 s to 6 s) or, with stop = inf, a step.
struct Disturbance {
  int joint = 0;            // 0-based
  double magnitude = 0.0;   // N m
  double start = 0.0;       // s
  double stop = std::numeric_limits<double>::infinity();  // s
};

// Measurement imperfections of a sampled controller (ignored in continuous mode).
struct MeasurementNoise {
  double load_position_std = 0.0;   // rad
  double motor_position_std = 0.0;  // rad (motor shaft)
  double load_velocity_std = 0.0;   // rad/s
  double motor_velocity_std = 0.0;  // rad/s (motor shaft)
  int load_encoder_counts = 0;      // counts per revolution; 0 = no quantisation
  int motor_encoder_counts = 0;     // counts per revolution of the motor shaft
  // Velocity the controller sees: the true velocity (plus noise), or the backward
  // difference of consecutive measured positions (what an encoder-only rig has).
  enum class VelocitySource { kState, kDifference } velocity_source = VelocitySource::kState;
  std::uint64_t seed = 1;

  bool IsClean() const {
    return load_position_std == 0.0 && motor_position_std == 0.0 && load_velocity_std == 0.0 &&
           motor_velocity_std == 0.0 && load_encoder_counts == 0 && motor_encoder_counts == 0 &&
           velocity_source == VelocitySource::kState;
  }
};

struct InitialCondition {
  std::vector<double> q;      // rad, per joint (empty: zeros)
  std::vector<double> q_dot;  // rad/s, per joint (empty: zeros)
  // Motor angles on the link side (theta = qm / eta), per joint; empty: equal to q (no
  // spring deflection).
  std::vector<double> motor;
  std::vector<double> motor_dot;  // link side, rad/s; empty: equal to q_dot
};

struct Scenario {
  std::string name = "scenario";
  double duration = 10.0;        // s
  double output_period = 1e-3;   // s, trace resolution
  std::vector<controllers::ReferenceSpec> reference;  // per joint
  InitialCondition initial;
  std::vector<Disturbance> disturbances;
  models::PlantPerturbation perturbation;
  MeasurementNoise noise;
  // Metric windows (DESIGN.md section 5): SSP/CTP after t_M1, SSE/CTE after t_M2.
  double steady_state_start = 4.0;       // t_M1, s
  double estimation_steady_start = 4.0;  // t_M2, s
};

}  // namespace ninatune::simulation
