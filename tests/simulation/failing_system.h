// A one-state test system, x' = -x, whose right-hand side returns `code` once t > 0.1
// (CVODE's convention: < 0 fatal, > 0 recoverable): what every integrator must report.
#pragma once

#include "src/simulation/integrator.h"

namespace ninatune::simulation::testing {

class FailingAfterTenthSecond : public OdeSystem {
 public:
  explicit FailingAfterTenthSecond(int code) : code_(code) {}
  int size() const override { return 1; }
  int Derivative(double t, const double* x, double* x_dot) override {
    x_dot[0] = -x[0];
    return t > 0.1 ? code_ : 0;
  }

 private:
  int code_;
};

}  // namespace ninatune::simulation::testing
