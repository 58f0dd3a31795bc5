// Dormand-Prince 5(4): the explicit embedded Runge-Kutta pair (Dormand & Prince 1980; Hairer,
// Norsett & Wanner, "Solving ODEs I", II.5, Table 5.2), fifth-order solution, fourth-order
// error estimate, with step-size control. The integrator of the plant between two samples of
// the sampled loop (simulator.h), where the plant runs under a held torque: smooth over the
// period, and for the shipped plants not stiff at the sample rates they are controlled at.
//
// Why not CVODE there: the held torque jumps at every sample, so CVODE must restart each
// period (CVodeReInit: order 1, a tiny first step, a fresh Jacobian; 87.6k steps and 20k
// Jacobians for the rig's 20 s run at 1 kHz). A one-step method has no history to lose: a
// restart keeps its step size (the warm start), and only the first stage is re-evaluated.
//
// Step-size control, landing on output times, rejections and the handling of a non-finite
// right-hand side: embedded_runge_kutta.h (the estimate's order q = 4). Seven stages, the
// last first same as last: 6 new evaluations a step.
//
// Thread safety: one instance per simulation.
#pragma once

#include "src/simulation/embedded_runge_kutta.h"

namespace ninatune::simulation {

class DormandPrinceIntegrator : public EmbeddedPairOfSize<DormandPrinceIntegrator> {
 public:
  static constexpr int kStages = 7;
  DormandPrinceIntegrator(OdeSystem* system, const IntegratorOptions& options, double t0,
                          const double* x0);

 private:
  friend class EmbeddedPairOfSize<DormandPrinceIntegrator>;
  // The attempted step (EmbeddedRungeKuttaIntegrator::Attempt) for a state of N components
  // (0: the size known at run time only).
  template <int N>
  int AttemptOfSize(double h, double t_end);
};

}  // namespace ninatune::simulation
