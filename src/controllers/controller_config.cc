#include "src/controllers/controller_config.h"

namespace ninatune::controllers {

std::string SubsystemName(bool motor_side, int joint) {
  return (motor_side ? "motor_" : "load_") + std::to_string(joint + 1);
}

}  // namespace ninatune::controllers
