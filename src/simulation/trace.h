// The time series a simulation records (DESIGN.md section 4) at the scenario's output period.
// One SubsystemTrace per subsystem (load_1, motor_1, load_2, ...). Units are SI; the rig's
// motor subsystems are in motor-shaft units.
#pragma once

#include <string>
#include <vector>

namespace ninatune::simulation {

struct SubsystemTrace {
  std::string name;      // load_1, motor_1, ...
  bool motor_side = false;
  int joint = 0;         // 0-based
  std::vector<double> ref;      // reference, rad
  std::vector<double> ref_dot;  // rad/s
  std::vector<double> ref_ddot; // rad/s^2 (load side: what the controller is handed)
  std::vector<double> q;        // measured position (true state), rad
  std::vector<double> q_dot;    // rad/s
  std::vector<double> e;        // ref - q, rad
  std::vector<double> xi;       // Lambda e + e_dot, rad/s
  std::vector<double> tau;      // law output after saturation, N m (load: tau_alpha)
  std::vector<double> F;        // true lumped nonlinearity, N m
  std::vector<double> F_hat;    // its estimate, N m
  std::vector<double> W_hat;    // NINA alternating-part weight, N m
  std::vector<double> Fs_hat;   // NINA steady-part estimate, N m
  std::vector<unsigned char> saturated;  // 1 while the output is clipped
};

struct Trace {
  std::vector<double> time;  // s
  std::vector<SubsystemTrace> subsystems;
  std::vector<std::vector<double>> elastic_torque;  // per joint, N m (link side)
  std::vector<std::vector<double>> disturbance;     // per joint, N m (link side)

  const SubsystemTrace* Find(const std::string& name) const {
    for (const SubsystemTrace& s : subsystems) {
      if (s.name == name) return &s;
    }
    return nullptr;
  }
};

enum class SimulationStatus { kOk, kDiverged, kSolverFailed, kNonFinite, kBudgetExceeded };

// "ok", "diverged", "solver_failed", "non_finite", "budget_exceeded" (the metrics file's
// `status`).
const char* StatusName(SimulationStatus status);

// Work counters of the integrator, summed over restarts.
struct SolverCounters {
  long steps = 0;
  // Right-hand sides the integrator evaluated itself: in the sampled loop a first stage
  // handed over from the trace record (Integrator::ProvideDerivative) is not counted.
  long rhs_evaluations = 0;
  long jacobian_evaluations = 0;
  long linear_setups = 0;
  long error_test_failures = 0;
  long nonlinear_failures = 0;
  long restarts = 0;
};

// One accepted CVODE step (IntegratorOptions::record_steps): where it ended, its size and
// order, how many error-test failures it took to get there, and the state whose weighted
// local-error estimate |e_i| / (rtol |x_i| + atol_i) was the largest (CVodeGetEstLocalErrors,
// CVodeGetErrWeights).
struct StepRecord {
  double t = 0.0;     // s, end of the step
  double h = 0.0;     // s
  int order = 0;
  long error_test_failures = 0;  // failed attempts before this step was accepted
  int dominant_state = 0;        // index into the integrated state
  double dominant_weighted_error = 0.0;
};

struct SimulationResult {
  SimulationStatus status = SimulationStatus::kOk;
  std::string message;       // why a simulation ended early; empty when ok
  double end_time = 0.0;     // s, last time reached
  Trace trace;               // up to end_time
  SolverCounters counters;
  std::vector<StepRecord> step_log;  // with IntegratorOptions::record_steps (CVODE), else empty
  double wall_seconds = 0.0;
};

}  // namespace ninatune::simulation
