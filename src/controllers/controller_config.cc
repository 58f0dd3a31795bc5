#include "src/controllers/controller_config.h"

namespace ninatune::controllers {

const char* ControllerTypeName(ControllerType type) {
  switch (type) {
    case ControllerType::kNina: return "nina";
    case ControllerType::kFtSmc: return "ftsmc";
    case ControllerType::kRbfn: return "rbfn";
  }
  return "unknown";
}

std::string SubsystemName(SubsystemSide side, int joint) {
  return (side == SubsystemSide::kMotor ? "motor_" : "load_") + std::to_string(joint + 1);
}

}  // namespace ninatune::controllers
