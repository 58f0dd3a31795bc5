// Integrators of an OdeSystem: CVODE (BDF, dense direct solver; cvode_integrator.h), a
// fixed-step classical RK4 (rk4_integrator.h), the independent cross-check and the paper's
// own integrator, and for the sampled plant the embedded pairs Dormand-Prince 5(4)
// (dormand_prince_integrator.h) and RK4(3) (rk43_integrator.h).
// Each advances the state to an output time and restarts at a discontinuity.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "src/simulation/ode_system.h"
#include "src/simulation/trace.h"

namespace ninatune::simulation {

enum class IntegratorKind { kCvode, kRk4 };

// Sampled mode, with `kind` kCvode: how the plant is integrated between two samples. The
// plant under a held torque is smooth over the period; CVODE would restart every sample.
//   kAuto           from the plant's Jacobian eigenvalues at the initial state (spectral
//                   radius rho) and the sample time T_c: RK4(3) where one of its steps spans
//                   the period with room (rho T_c <= 0.75 (72 rtol)^(1/4), 0.069 at rtol
//                   1e-6; the rig at 1 kHz: 0.045), Dormand-Prince 5(4) up to rho T_c = 3
//                   (within its stability region), else CVODE (simulator.cc).
//   kCvode          CVODE, restarted at every sample.
//   kDormandPrince  Dormand-Prince 5(4) (dormand_prince_integrator.h), whatever the
//                   eigenvalues: 6 new evaluations a step.
//   kRk43           RK4(3) (rk43_integrator.h), whatever the eigenvalues: 4 new evaluations
//                   a step. On the rig it costs 0.43x the continuous run where
//                   Dormand-Prince costs 0.55x (reports/simulation_benchmark).
// The tolerances below apply to each.
enum class SampledPlantIntegrator { kAuto, kCvode, kDormandPrince, kRk43 };

// Where CVODE's serial vector, dense-matrix and dense-LU operations run:
//   kCompiled  the adapter's own copies (cvode_integrator.cc), compiled with ninatune: the
//              same floating-point operations in the same order, so the same bits, at about
//              a third of the instructions of the Section 6 run (Debian 12's libsundials is
//              built without optimisation; reports/simulation_benchmark).
//   kLibrary   the library's own, as shipped (for checking the above).
enum class CvodeKernels { kCompiled, kLibrary };

struct IntegratorOptions {
  IntegratorKind kind = IntegratorKind::kCvode;
  double relative_tolerance = 1e-6;
  double absolute_tolerance = 1e-8;
  long max_steps = 2'000'000;      // integrator steps over the whole simulation
  int max_order = 5;               // BDF order cap (5 is CVODE's maximum)
  // Use OdeSystem::Jacobian (exact, forward-mode autodiff) instead of CVODE's difference
  // quotients. Off by default: on the Section 6 run the two now cost the same (2.9k steps
  // each; tests/bench, BM_Section6Continuous_CVODE*; the exact one once took 3.6x
  // the steps, before the step-growth cap); it agrees with central differences to 1e-7
  // (tests/simulation/closed_loop_test.cc).
  bool analytic_jacobian = false;
  // Largest factor by which CVODE may grow the step from one step to the next (its default
  // is 10). 1.5 because of the closed loops whose motor loop is stiff and slaved to the load
  // side through a high gain (tuning candidates with a small motor theta_s and a large
  // adapted W_hat: eigenvalues near -1.9e6 1/s): there the order-1 error estimate misses the
  // motor-velocity error at the step h and sees it at 10 h, so every 10x attempt fails, falls
  // back to h, and the failure every other step keeps CVODE from ever raising the order
  // (1.14e6 steps, half of them failed, for one 10 s run). Growing by at most 1.5x a step
  // lets the order rise: 11.7k steps for that run; the Table 2 run is unchanged in cost
  // (BM_Section6Continuous_CVODE, tests/bench/section6_bench.cc).
  double max_step_growth = 1.5;
  // CVODE's coefficient of the Newton convergence test (CVodeSetNonlinConvCoef; CVODE's
  // default is 0.1): a step's Newton iteration stops when its estimated remaining error is
  // below this fraction of the local error tolerance. 0.01 because of the stiff motor
  // velocity of the continuous loop (eigenvalues -1e4 to -7e5 1/s as W_hat adapts): whatever
  // the iteration leaves in that stiff component, the next step's error estimate (corrector
  // minus an extrapolating predictor) sees multiplied by about |h lambda|, so at 0.1 the
  // residue alone failed the error test (Table 2 run: 96 % of its failures in the motor
  // velocities, none of them tied to the kinks of |xi|; reports/simulation_benchmark).
  double nonlinear_convergence_coefficient = 0.01;
  // Continuous mode: the absolute tolerance of each motor velocity is absolute_tolerance
  // times this times the gear ratio (motor-shaft units), 1e-6 rad/s on the two-link arm,
  // i.e. rtol times a 1 rad/s velocity. The motor velocity is the stiff state slaved to the
  // motor loop: an error in it decays at the loop's rate (|lambda| >= 1e4 1/s) and moves the
  // motor angle by about error / |lambda|, so 1e-8 rad/s there bought no accuracy in any
  // angle and cost steps (measured against runs at rtol 1e-11: the angles are as accurate as
  // with the scalar tolerance; SimulatorTest.ContinuousSettingsKeepTheAnglesAccurate).
  double motor_velocity_tolerance_scale = 100.0;
  // CVODE: keep a StepRecord of every accepted step (Integrator::TakeStepLog; the steps are
  // the same as without it). For diagnosis: memory grows with the steps.
  bool record_steps = false;
  CvodeKernels cvode_kernels = CvodeKernels::kCompiled;
  double rk4_step = 2e-6;          // s
  SampledPlantIntegrator sampled_plant = SampledPlantIntegrator::kAuto;
};

enum class IntegratorStatus { kOk, kSolverFailed, kRhsFailed, kRhsFatal, kTooMuchWork };

class Integrator {
 public:
  virtual ~Integrator() = default;
  // Advances the state from the current time to `t_out` without stepping past `t_stop`
  // (>= t_out); `x` receives the state at t_out.
  virtual IntegratorStatus AdvanceTo(double t_out, double t_stop, double* x) = 0;
  // Restarts at (t, x) after a discontinuity of the right-hand side.
  virtual void Restart(double t, const double* x) = 0;
  // The state derivative at the current time and state under the current right-hand side,
  // already evaluated by the caller: a one-step method takes it as its next step's first
  // stage instead of evaluating it again; the others ignore it. `x_dot` must be finite and
  // exactly what the system's Derivative() would return there.
  virtual void ProvideDerivative(const double* /*x_dot*/) {}
  virtual SolverCounters counters() const = 0;
  virtual std::string last_message() const = 0;
  // The steps recorded so far (IntegratorOptions::record_steps), moved out.
  virtual std::vector<StepRecord> TakeStepLog() { return {}; }
};

std::unique_ptr<Integrator> MakeIntegrator(OdeSystem* system, const IntegratorOptions& options,
                                           double t0, const double* x0);

}  // namespace ninatune::simulation
