// Classical fixed-step fourth-order Runge-Kutta, the paper's integrator (Section 6) and the
// independent cross-check of CVODE. The last step before an output time is shortened so
// that every output lands exactly. Stable for the adapted Table 2 motor loop only with
// h <= ~5 us (poles near -3.5e5 1/s).
#pragma once

#include <vector>

#include "src/simulation/integrator.h"

namespace ninatune::simulation {

class Rk4Integrator : public Integrator {
 public:
  Rk4Integrator(OdeSystem* system, double step, double t0, const double* x0);

  IntegratorStatus AdvanceTo(double t_out, double t_stop, double* x) override;
  void Restart(double t, const double* x) override;
  SolverCounters counters() const override { return counters_; }
  std::string last_message() const override { return message_; }

 private:
  OdeSystem* system_;
  double step_;
  double t_;
  std::vector<double> x_, k1_, k2_, k3_, k4_, tmp_;
  SolverCounters counters_;
  std::string message_;
};

}  // namespace ninatune::simulation
