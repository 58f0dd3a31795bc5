// A controller description as the gains file states it (DESIGN.md section 9): which law,
// its gains per subsystem, the inverse map of Eq. (51), torque limits, the deployment period.
// Immutable once loaded; simulations keep their own state.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "src/controllers/motor_reference.h"
#include "src/controllers/nina_law.h"

namespace ninatune::controllers {

enum class ControllerType { kNina };

// Gains and initial adaptive estimates of one subsystem (load_j or motor_j).
struct NinaSubsystem {
  NinaGains<double> gains;
  double w_hat0 = 0.0;   // W_hat(0), N m
  double fs_hat0 = 0.0;  // F_hat_s(0), N m
};

struct ControllerConfig {
  ControllerType type = ControllerType::kNina;
  // Deployment period T_c (s) of a digital controller; empty for continuous-only gains.
  std::optional<double> sample_time;
  std::vector<InverseMap> inverse_map;     // per joint
  std::vector<double> load_torque_limit;   // per joint, N m on tau_alpha; 0 = no limit
  std::vector<double> motor_torque_limit;  // per joint, N m at the motor shaft; 0 = no limit
  // Conditional integration while saturated (DESIGN.md section 3; not in the paper).
  bool conditional_integration = true;
  std::vector<NinaSubsystem> load;   // per joint: load_1, load_2, ...
  std::vector<NinaSubsystem> motor;  // per joint: motor_1, motor_2, ...

  int num_joints() const { return static_cast<int>(load.size()); }
};

// "load_1", "motor_2", ... (joint index from 0 here, from 1 in the name).
std::string SubsystemName(bool motor_side, int joint);

}  // namespace ninatune::controllers
