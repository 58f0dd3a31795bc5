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
// Error control as CVODE's: the weighted RMS norm with weights 1/(rtol |x_i| + atol) (|x_i|
// the larger of the step's start and end), a step accepted when the norm is <= 1; the next
// step h (0.9 err^(-1/5)), clamped to [0.2 h, 5 h] (at most h after a rejection). Steps land
// exactly on every output time (AdvanceTo ignores t_stop beyond t_out: it never steps past
// t_out). A recoverable right-hand-side failure (non-finite) counts as a rejection and
// quarters the step; a fatal one ends the call.
//
// Counters: `steps` accepted steps, `error_test_failures` rejected ones, `rhs_evaluations`;
// no Jacobians or linear setups. Thread safety: one instance per simulation.
#pragma once

#include <array>
#include <vector>

#include "src/simulation/integrator.h"

namespace ninatune::simulation {

class DormandPrinceIntegrator : public Integrator {
 public:
  DormandPrinceIntegrator(OdeSystem* system, const IntegratorOptions& options, double t0,
                          const double* x0);

  IntegratorStatus AdvanceTo(double t_out, double t_stop, double* x) override;
  // Restarts at (t, x) after a discontinuity: the first stage is re-evaluated, the step
  // size is kept.
  void Restart(double t, const double* x) override;
  // Takes `x_dot` as the first stage at (t, x) (not counted among rhs_evaluations).
  void ProvideDerivative(const double* x_dot) override;
  SolverCounters counters() const override { return counters_; }
  std::string last_message() const override { return message_; }

 private:
  static constexpr int kStages = 7;
  // Steps from t_ to t_out (AdvanceTo without the copy-out).
  IntegratorStatus Step(double t_out, double t_stop);
  // One attempted step of size h from (t_, x_) to t_end (= t_ + h, or the output time a
  // landing step ends on); 0, or the right-hand side's failure flag.
  int Attempt(double h, double t_end);
  // Attempt for a state of N components (0: the size known at run time only).
  template <int N>
  int AttemptOfSize(double h, double t_end);
  double ErrorNorm() const;

  OdeSystem* system_;
  IntegratorOptions options_;
  double t_;
  double h_ = 0.0;            // the next step to try; 0: not yet chosen
  bool first_stage_valid_ = false;
  std::vector<double> x_, x_new_, error_, tmp_;
  std::array<std::vector<double>, kStages> k_;
  SolverCounters counters_;
  std::string message_;
};

}  // namespace ninatune::simulation
