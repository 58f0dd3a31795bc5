// A flexible-joint plant without controller as an OdeSystem: constant motor torques and the
// scenario-free disturbance zero. Used to check the integrators against energy conservation
// and the analytic solution of the linearised joint, and by identification tools that drive
// the plant with recorded torques.
#pragma once

#include <functional>

#include "src/models/plant.h"
#include "src/simulation/ode_system.h"

namespace ninatune::simulation {

class OpenLoopPlant : public OdeSystem {
 public:
  // `motor_torque(t, joint)` gives the motor-shaft torque; empty means zero.
  explicit OpenLoopPlant(models::FlexiblePlant plant,
                         std::function<double(double, int)> motor_torque = {});
  int size() const override;
  int Derivative(double t, const double* x, double* x_dot) override;

 private:
  models::FlexiblePlant plant_;
  std::function<double(double, int)> motor_torque_;
};

}  // namespace ninatune::simulation
