#include "src/simulation/open_loop_plant.h"

#include <cmath>

namespace ninatune::simulation {

OpenLoopPlant::OpenLoopPlant(models::FlexiblePlant plant, std::function<double(double, int)> motor_torque)
    : plant_(std::move(plant)), motor_torque_(std::move(motor_torque)) {}

int OpenLoopPlant::size() const { return 4 * models::NumJoints(plant_); }

int OpenLoopPlant::Derivative(double t, const double* x, double* x_dot) {
  const int n = models::NumJoints(plant_);
  models::JointVector<double> torque = models::JointVector<double>::Zero(n);
  if (motor_torque_) {
    for (int j = 0; j < n; ++j) torque[j] = motor_torque_(t, j);
  }
  const models::JointVector<double> disturbance = models::JointVector<double>::Zero(n);
  std::visit([&](const auto& model) { models::FlexibleJointDerivative(model, x, torque, disturbance, x_dot); },
             plant_);
  for (int i = 0; i < size(); ++i) {
    if (!std::isfinite(x_dot[i])) return 1;
  }
  return 0;
}

}  // namespace ninatune::simulation
