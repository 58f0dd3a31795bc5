// A controller description as the gains file states it (DESIGN.md section 9): which law,
// its gains per subsystem, the inverse map of Eq. (51), torque limits, the deployment period.
// Immutable once loaded; simulations keep their own state.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "src/controllers/ftsmc_side.h"
#include "src/controllers/motor_reference.h"
#include "src/controllers/nina_law.h"
#include "src/controllers/rbfn_side.h"

namespace ninatune::controllers {

// NINA (the paper's law) and the two reconstructed baselines of the paper's Section 6
// (ftsmc_side.h, rbfn_side.h).
enum class ControllerType { kNina, kFtSmc, kRbfn };

// "nina", "ftsmc", "rbfn" (the gains file's controller.type).
const char* ControllerTypeName(ControllerType type);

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
  // NINA gains (type kNina), per joint: load_1, load_2, ... and motor_1, motor_2, ...
  std::vector<NinaSubsystem> load;
  std::vector<NinaSubsystem> motor;
  // FT-SMC gains and options (type kFtSmc), per joint and per side.
  std::vector<FtSmcGains<double>> ftsmc_load, ftsmc_motor;
  FtSmcOptions ftsmc_load_options, ftsmc_motor_options;
  // RBFN gains and options (type kRbfn).
  std::vector<RbfnJointGains> rbfn_load, rbfn_motor;
  RbfnOptions rbfn_load_options;
  RbfnOptions rbfn_motor_options = MotorRbfnDefaults();

  int num_joints() const { return static_cast<int>(inverse_map.size()); }

  // baselines.md section 3.3: motor-side input scales and a 2 ms dirty derivative of r_dot.
  static RbfnOptions MotorRbfnDefaults() {
    RbfnOptions o;
    o.input_scale = {3.0, 20.0, 1.5, 3.0};
    o.ref_ddot_filter = 2e-3;
    return o;
  }
};

// The two subsystems of a joint's cascade: the link side (load_j, the load's position loop)
// and the motor side (motor_j, the motor's tracking of the reference beta_r).
enum class SubsystemSide { kLoad, kMotor };
// Both, in the order the gains file and every per-subsystem list give them (load_j, motor_j).
inline constexpr std::array<SubsystemSide, 2> kSubsystemSides = {SubsystemSide::kLoad,
                                                                 SubsystemSide::kMotor};

// "load_1", "motor_2", ... (joint index from 0 here, from 1 in the name).
std::string SubsystemName(SubsystemSide side, int joint);

}  // namespace ninatune::controllers
