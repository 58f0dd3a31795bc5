// The closed loop of one scenario: a (perturbed) flexible-joint plant, the NINA cascade and
// the scenario's references and disturbances. An immutable description (STYLE.md habit 2):
// integrator memory and trajectories live in the simulator, so one ClosedLoop may serve
// several simulations and threads.
//
// Continuous-mode state: x = [plant (4n: q, qm, q_dot, qm_dot) | controller states].
//
// The true lumped nonlinearity of each subsystem (paper Eq. (11)), needed for the estimation
// errors F_tilde = F - F_hat, is evaluated from the simulated state and accelerations as
//
//   F = tau + M xi_dot + (1/2) M_dot xi,   xi_dot = Lambda e_dot + r_ddot - q_ddot,
//
// with M, M_dot the link-side mass matrix (motor side: M = J_motor, M_dot = 0) and q_ddot the
// model's acceleration (exact, not differentiated numerically). On the motor side r = eta beta_r
// and beta_r_ddot is d/dt of Eq. (51): -(k_s/k_d) beta_r_dot + (tau_alpha_dot + k_s alpha_dot)/k_d
// + alpha_ddot, where tau_alpha_dot is the exact time derivative of the load law along the
// trajectory (forward-mode autodiff in the direction x_dot). A sampled controller holds
// tau_alpha over a period, so there beta_r_ddot = -(k_s/k_d) beta_r_dot (the zero-order-hold
// solution of Eq. (51)).
#pragma once

#include <array>
#include <vector>

#include "src/controllers/cascade_controller.h"
#include "src/controllers/reference.h"
#include "src/models/plant.h"
#include "src/simulation/scenario.h"

namespace ninatune::simulation {

// Largest closed-loop state (plant + controller) the analytic Jacobian supports.
inline constexpr int kMaxClosedLoopStates = 48;

// What the trace records of one subsystem at one time.
struct SubsystemObservation {
  double ref = 0, ref_dot = 0, ref_ddot = 0, q = 0, q_dot = 0, e = 0, xi = 0, tau = 0;
  double F = 0, F_hat = 0, W_hat = 0, Fs_hat = 0;
  bool saturated = false;
};

struct Observation {
  // Order: load_1, motor_1, load_2, motor_2, ...
  std::vector<SubsystemObservation> subsystems;
  std::vector<double> elastic_torque;  // per joint
  std::vector<double> disturbance;     // per joint
  double max_load_error = 0.0;   // max_j |e_load_j|, rad
  double max_motor_error = 0.0;  // max_j |e_motor_j| / eta_j, rad (link side)
};

// The load side's true nonlinearity F = tau + M xi_dot + (1/2) M_dot xi over the joints, as
// Eigen evaluates the products (its order of the terms and of the factor 1/2, signed zeros
// included, which hand-written sums do not reproduce for two joints). For one joint each
// product is one multiplication, (0.5 M_dot) xi the second one, so the scalar expression
// it takes there is Eigen's to the bit (subnormals and signed zeros too; closed_loop.cc is
// compiled without floating-point contraction, src/CMakeLists.txt, which this relies on),
// without the cost of Eigen's expression evaluation at every record.
models::JointVector<double> LoadSideNonlinearity(const models::JointVector<double>& tau,
                                                 const models::JointMatrix<double>& mass,
                                                 const models::JointMatrix<double>& mass_dot,
                                                 const models::JointVector<double>& xi_dot,
                                                 const models::JointVector<double>& xi);

class ClosedLoop {
 public:
  // `plant` is used as given: apply the scenario's perturbation before (models::Perturb).
  ClosedLoop(const models::FlexiblePlant& plant, const controllers::ControllerConfig& controller,
             const Scenario& scenario);

  int num_joints() const { return num_joints_; }
  int plant_state_size() const { return 4 * num_joints_; }
  int state_size() const { return plant_state_size() + controller_.num_states(); }
  const controllers::CascadeController& controller() const { return controller_; }
  const Scenario& scenario() const { return scenario_; }
  // The (perturbed) plant the loop simulates.
  const models::FlexiblePlant& plant() const { return plant_; }

  // Plant at the scenario's initial condition, controller initialised from it.
  std::vector<double> InitialState() const;

  // Times in (0, duration) where a disturbance or reference is discontinuous, sorted.
  std::vector<double> Breakpoints() const;

  controllers::LoadReference<double> ReferenceAt(double t) const;
  models::JointVector<double> DisturbanceAt(double t) const;

  // Continuous mode: derivative and dense Jacobian (column-major) of the full state.
  // References and disturbances are taken at `input_time` (default t): an integrator step
  // that ends on a discontinuity passes a time just before it, so the segment before a
  // breakpoint never sees the value after it.
  void Derivative(double t, const double* x, double* x_dot) const { Derivative(t, x, x_dot, t); }
  void Derivative(double t, const double* x, double* x_dot, double input_time) const;
  void Jacobian(double t, const double* x, double* jacobian, double input_time) const;
  void Jacobian(double t, const double* x, double* jacobian) const { Jacobian(t, x, jacobian, t); }

  // Plant alone under held motor torques (sampled mode); `terms` may be null. The
  // disturbance is taken at `input_time`.
  void PlantDerivative(double input_time, const double* plant_x,
                       const models::JointVector<double>& motor_torque, double* x_dot,
                       models::FlexibleJointTerms<double>* terms) const;

  // Continuous mode: what the trace records at (t, x), into `obs` (whose storage is reused
  // from one record to the next).
  void ObserveContinuous(double t, const double* x, Observation* obs) const;
  // Sampled mode: the record at a sample instant, given the load reference at t, the
  // controller's outputs for this sample (computed from measured signals), the true plant
  // state and the plant's terms there under outputs.motor.torque (what PlantDerivative(t,
  // plant_x, outputs.motor.torque, ...) gives).
  void ObserveSampled(double t, const double* plant_x, const controllers::LoadReference<double>& reference,
                      const controllers::CascadeOutputs<double>& outputs,
                      const models::FlexibleJointTerms<double>& terms, Observation* obs) const;

 private:
  // The record from the controller's outputs, the reference and disturbance at t and
  // the plant's terms under the outputs' motor torque.
  void Observe(const double* plant_x, const controllers::CascadeOutputs<double>& out,
               const models::JointVector<double>& beta_r_ddot,
               const controllers::LoadReference<double>& reference,
               const models::JointVector<double>& disturbance,
               const models::FlexibleJointTerms<double>& terms, Observation* obs) const;

  // What a record reads of each joint's controller and plant, looked up once (through the
  // variants of the side laws and of the plant) instead of at every record.
  struct JointConstants {
    double load_lambda;
    double motor_lambda;
    double gear_ratio;
    double motor_inertia;
    double beta_r_rate;  // -k_s/k_d of the controller's inverse map, 1/s
  };

  models::FlexiblePlant plant_;
  controllers::CascadeController controller_;
  Scenario scenario_;
  int num_joints_;
  std::vector<controllers::Reference> references_;
  std::vector<JointConstants> joints_;
};

}  // namespace ninatune::simulation
