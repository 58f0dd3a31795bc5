// The interface between an ODE and the integrators (CVODE, RK4). Derivative() follows the
// SUNDIALS convention: 0 on success, > 0 for a recoverable failure (the integrator retries
// with a smaller step; used for non-finite values), < 0 for a fatal one (used when the
// wall-clock budget is spent). Not thread-safe: one system per simulation.
#pragma once

namespace ninatune::simulation {

class OdeSystem {
 public:
  virtual ~OdeSystem() = default;
  virtual int size() const = 0;
  virtual int Derivative(double t, const double* x, double* x_dot) = 0;
  // Dense Jacobian d x_dot / d x, column-major size() x size(); return false if the system
  // has none (the integrator then uses difference quotients).
  virtual bool HasJacobian() const { return false; }
  virtual int Jacobian(double /*t*/, const double* /*x*/, double* /*jacobian*/) { return -1; }
  // Per-state factors of the absolute tolerance (size() of them); false if every state takes
  // the scalar tolerance as it is.
  virtual bool AbsoluteToleranceScales(double* /*scales*/) const { return false; }
};

}  // namespace ninatune::simulation
