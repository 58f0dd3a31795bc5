#include "src/simulation/closed_loop.h"

#include <algorithm>
#include <cmath>
#include <unsupported/Eigen/AutoDiff>

#include "src/core/check.h"

namespace ninatune::simulation {
namespace {

using models::FlexibleJointState;
using models::JointVector;

// Forward-mode scalars with one direction (time derivatives along the trajectory) and with
// one derivative per state (the Jacobian). Both are fixed-size: Eigen's AutoDiffScalar mixes
// a constant (empty derivative) and a variable correctly only with fixed-size derivatives.
// Unused trailing derivatives of the Jacobian vector cost a little arithmetic per
// Jacobian, which is negligible against CVODE's per-step work.
using TimeDual = Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>;
using JacobianVector = Eigen::Matrix<double, kMaxClosedLoopStates, 1>;
using JacobianDual = Eigen::AutoDiffScalar<JacobianVector>;

template <typename T>
controllers::LoadReference<T> Promote(const controllers::LoadReference<double>& r) {
  controllers::LoadReference<T> out;
  out.ref = r.ref.cast<T>();
  out.ref_dot = r.ref_dot.cast<T>();
  out.ref_ddot = r.ref_ddot.cast<T>();
  return out;
}

// The full continuous-mode right-hand side for a model and scalar type.
// `terms` (may be null) receives the plant's terms at x under the controller's torque.
template <typename Model, typename T>
void LoopDerivative(const Model& model, const controllers::CascadeController& controller,
                    const controllers::LoadReference<T>& reference,
                    const JointVector<T>& disturbance, const T* x, T* x_dot,
                    controllers::CascadeOutputs<T>* outputs,
                    models::FlexibleJointTerms<T>* terms = nullptr) {
  const int n = model.num_joints();
  const FlexibleJointState<T> s = FlexibleJointState<T>::FromArray(n, x);
  controller.Evaluate(reference, s, x + 4 * n, outputs, x_dot + 4 * n);
  models::FlexibleJointDerivative(model, x, outputs->motor.torque, disturbance, x_dot, terms);
}

template <typename F>
decltype(auto) VisitPlant(const models::FlexiblePlant& plant, F&& f) {
  return std::visit(std::forward<F>(f), plant);
}

std::vector<double> GearRatios(const models::FlexiblePlant& plant) {
  return VisitPlant(plant, [](const auto& model) {
    std::vector<double> ratios;
    for (int j = 0; j < model.num_joints(); ++j) ratios.push_back(model.Motor(j).gear_ratio);
    return ratios;
  });
}

double ValueOf(double v) { return v; }
template <typename D>
double ValueOf(const Eigen::AutoDiffScalar<D>& v) { return v.value(); }

}  // namespace

ClosedLoop::ClosedLoop(const models::FlexiblePlant& plant,
                       const controllers::ControllerConfig& controller, const Scenario& scenario)
    : plant_(plant),
      controller_(controller, GearRatios(plant)),
      scenario_(scenario),
      num_joints_(models::NumJoints(plant)) {
  NINATUNE_CHECK(controller.num_joints() == num_joints_, "controller and plant joint counts differ");
  NINATUNE_CHECK(static_cast<int>(scenario.reference.size()) == num_joints_,
                 "one reference per joint");
  NINATUNE_CHECK(state_size() <= kMaxClosedLoopStates, "closed-loop state too large");
  for (const controllers::ReferenceSpec& spec : scenario.reference) {
    references_.emplace_back(spec, scenario.duration);
  }
  for (int j = 0; j < num_joints_; ++j) {
    const controllers::InverseMap& map = controller_.config().inverse_map[j];
    joints_.push_back({
        .load_lambda = controller_.lambda(controllers::SubsystemSide::kLoad, j),
        .motor_lambda = controller_.lambda(controllers::SubsystemSide::kMotor, j),
        .gear_ratio = controller_.gear_ratio(j),
        .motor_inertia = VisitPlant(plant_, [j](const auto& model) { return ValueOf(model.Motor(j).inertia); }),
        .beta_r_rate = -map.k_s / map.k_d,
    });
  }
}

controllers::LoadReference<double> ClosedLoop::ReferenceAt(double t) const {
  controllers::LoadReference<double> r;
  r.ref.resize(num_joints_);
  r.ref_dot.resize(num_joints_);
  r.ref_ddot.resize(num_joints_);
  for (int j = 0; j < num_joints_; ++j) {
    const controllers::ReferenceSample s = references_[j].At(t);
    r.ref[j] = s[0];
    r.ref_dot[j] = s[1];
    r.ref_ddot[j] = s[2];
  }
  return r;
}

JointVector<double> ClosedLoop::DisturbanceAt(double t) const {
  JointVector<double> d = JointVector<double>::Zero(num_joints_);
  for (const Disturbance& dist : scenario_.disturbances) {
    if (t >= dist.start && t < dist.stop) d[dist.joint] += dist.magnitude;
  }
  return d;
}

std::vector<double> ClosedLoop::Breakpoints() const {
  std::vector<double> times;
  for (const Disturbance& d : scenario_.disturbances) {
    times.push_back(d.start);
    times.push_back(d.stop);
  }
  for (const controllers::Reference& r : references_) {
    const std::vector<double> b = r.Breakpoints();
    times.insert(times.end(), b.begin(), b.end());
  }
  std::erase_if(times, [&](double t) { return !(t > 0.0 && t < scenario_.duration); });
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  return times;
}

std::vector<double> ClosedLoop::InitialState() const {
  const int n = num_joints_;
  const InitialCondition& init = scenario_.initial;
  auto pick = [n](const std::vector<double>& v, const std::vector<double>& fallback) {
    std::vector<double> out(n, 0.0);
    for (int j = 0; j < n; ++j) {
      if (j < static_cast<int>(v.size())) out[j] = v[j];
      else if (j < static_cast<int>(fallback.size())) out[j] = fallback[j];
    }
    return out;
  };
  const std::vector<double> q = pick(init.q, {});
  const std::vector<double> q_dot = pick(init.q_dot, {});
  const std::vector<double> theta = pick(init.motor, q);
  const std::vector<double> theta_dot = pick(init.motor_dot, q_dot);
  std::vector<double> x(state_size(), 0.0);
  for (int j = 0; j < n; ++j) {
    const double eta = controller_.gear_ratio(j);
    x[j] = q[j];
    x[n + j] = eta * theta[j];
    x[2 * n + j] = q_dot[j];
    x[3 * n + j] = eta * theta_dot[j];
  }
  const FlexibleJointState<double> s = FlexibleJointState<double>::FromArray(n, x.data());
  controller_.InitialState(ReferenceAt(0.0), s, x.data() + plant_state_size());
  return x;
}

void ClosedLoop::Derivative(double /*t*/, const double* x, double* x_dot, double input_time) const {
  const controllers::LoadReference<double> reference = ReferenceAt(input_time);
  const JointVector<double> disturbance = DisturbanceAt(input_time);
  controllers::CascadeOutputs<double> outputs;
  VisitPlant(plant_, [&](const auto& model) {
    LoopDerivative(model, controller_, reference, disturbance, x, x_dot, &outputs);
  });
}

void ClosedLoop::Jacobian(double /*t*/, const double* x, double* jacobian, double input_time) const {
  const double t = input_time;
  const int size = state_size();
  std::array<JacobianDual, kMaxClosedLoopStates> xs, dx;
  for (int i = 0; i < size; ++i) {
    xs[i] = JacobianDual(x[i]);
    xs[i].derivatives().setZero();
    xs[i].derivatives()[i] = 1.0;
  }
  const auto reference = Promote<JacobianDual>(ReferenceAt(t));
  const JointVector<JacobianDual> disturbance = DisturbanceAt(t).cast<JacobianDual>();
  controllers::CascadeOutputs<JacobianDual> outputs;
  VisitPlant(plant_, [&](const auto& model) {
    const auto model_ad = model.template cast<JacobianDual>();
    LoopDerivative(model_ad, controller_, reference, disturbance, xs.data(), dx.data(), &outputs);
  });
  for (int row = 0; row < size; ++row) {
    const JacobianVector& d = dx[row].derivatives();
    for (int col = 0; col < size; ++col) {
      jacobian[col * size + row] = d[col];
    }
  }
}

void ClosedLoop::PlantDerivative(double input_time, const double* plant_x,
                                 const JointVector<double>& motor_torque, double* x_dot,
                                 models::FlexibleJointTerms<double>* terms) const {
  const JointVector<double> disturbance = DisturbanceAt(input_time);
  VisitPlant(plant_, [&](const auto& model) {
    models::FlexibleJointDerivative(model, plant_x, motor_torque, disturbance, x_dot, terms);
  });
}

void ClosedLoop::ObserveContinuous(double t, const double* x, Observation* obs) const {
  const int n = num_joints_;
  const int size = state_size();
  // Pass 1 (double): state derivative, outputs and the plant's terms, as Derivative computes
  // them (what the trace records is what the integrator saw).
  std::array<double, kMaxClosedLoopStates> x_dot{};
  const controllers::LoadReference<double> reference_now = ReferenceAt(t);
  const JointVector<double> disturbance = DisturbanceAt(t);
  controllers::CascadeOutputs<double> out;
  models::FlexibleJointTerms<double> terms;
  VisitPlant(plant_, [&](const auto& model) {
    LoopDerivative(model, controller_, reference_now, disturbance, x, x_dot.data(), &out, &terms);
  });
  // Pass 2 (dual along x_dot): tau_alpha_dot for beta_r_ddot.
  std::array<TimeDual, kMaxClosedLoopStates> xs{};
  for (int i = 0; i < size; ++i) {
    xs[i] = TimeDual(x[i]);
    xs[i].derivatives()[0] = x_dot[i];
  }
  controllers::LoadReference<TimeDual> reference;
  reference.ref.resize(n);
  reference.ref_dot.resize(n);
  reference.ref_ddot.resize(n);
  for (int j = 0; j < n; ++j) {
    const controllers::ReferenceSample s = references_[j].At(t);
    reference.ref[j] = TimeDual(s[0]);
    reference.ref[j].derivatives()[0] = s[1];
    reference.ref_dot[j] = TimeDual(s[1]);
    reference.ref_dot[j].derivatives()[0] = s[2];
    reference.ref_ddot[j] = TimeDual(s[2]);
    reference.ref_ddot[j].derivatives()[0] = s[3];
  }
  const FlexibleJointState<TimeDual> s = FlexibleJointState<TimeDual>::FromArray(n, xs.data());
  controllers::CascadeOutputs<TimeDual> dual;
  controller_.Evaluate(reference, s, xs.data() + plant_state_size(), &dual,
                       static_cast<TimeDual*>(nullptr));
  JointVector<double> beta_r_ddot(n);
  for (int j = 0; j < n; ++j) {
    const controllers::InverseMap& map = controller_.config().inverse_map[j];
    const double tau_alpha_dot = dual.load.torque[j].derivatives()[0];
    // c = (tau_alpha + k_s alpha)/k_d + alpha_dot, so c_dot = (tau_alpha_dot + k_s alpha_dot)/k_d
    // + alpha_ddot.
    const double input_dot = (tau_alpha_dot + map.k_s * x[2 * n + j]) / map.k_d + x_dot[2 * n + j];
    beta_r_ddot[j] = -map.k_s / map.k_d * out.beta_r_dot[j] + input_dot;
  }
  Observe(x, out, beta_r_ddot, reference_now, disturbance, terms, obs);
}

JointVector<double> LoadSideNonlinearity(const JointVector<double>& tau, const models::JointMatrix<double>& mass,
                                         const models::JointMatrix<double>& mass_dot,
                                         const JointVector<double>& xi_dot, const JointVector<double>& xi) {
  if (tau.size() == 1) {
    JointVector<double> f(1);
    f[0] = tau[0] + mass(0, 0) * xi_dot[0] + 0.5 * mass_dot(0, 0) * xi[0];
    return f;
  }
  return tau + mass * xi_dot + 0.5 * mass_dot * xi;
}

void ClosedLoop::ObserveSampled(double t, const double* plant_x, const controllers::LoadReference<double>& reference,
                                const controllers::CascadeOutputs<double>& outputs,
                                const models::FlexibleJointTerms<double>& terms, Observation* obs) const {
  JointVector<double> beta_r_ddot(num_joints_);
  for (int j = 0; j < num_joints_; ++j) beta_r_ddot[j] = joints_[j].beta_r_rate * outputs.beta_r_dot[j];
  Observe(plant_x, outputs, beta_r_ddot, reference, DisturbanceAt(t), terms, obs);
}

void ClosedLoop::Observe(const double* plant_x, const controllers::CascadeOutputs<double>& out,
                         const JointVector<double>& beta_r_ddot,
                         const controllers::LoadReference<double>& reference,
                         const JointVector<double>& disturbance,
                         const models::FlexibleJointTerms<double>& terms, Observation* record) const {
  const int n = num_joints_;
  const double* q = plant_x;  // the flat layout [q, qm, q_dot, qm_dot]
  const double* motor_q = plant_x + n;
  const double* q_dot = plant_x + 2 * n;
  const double* motor_dot = plant_x + 3 * n;
  // Load side, as vectors over the joints (M couples them).
  JointVector<double> xi_load(n), xi_dot_load(n);
  for (int j = 0; j < n; ++j) {
    const double lambda = joints_[j].load_lambda;
    const double e = reference.ref[j] - q[j];
    const double e_dot = reference.ref_dot[j] - q_dot[j];
    xi_load[j] = lambda * e + e_dot;
    xi_dot_load[j] = lambda * e_dot + reference.ref_ddot[j] - terms.q_ddot[j];
  }
  const JointVector<double> f_load =
      LoadSideNonlinearity(out.load.torque, terms.mass, terms.mass_dot, xi_dot_load, xi_load);

  Observation& obs = *record;
  obs.subsystems.resize(2 * n);
  obs.max_load_error = 0.0;
  obs.max_motor_error = 0.0;
  // Copied joint by joint in the loop below: as one-joint assign() calls they were two
  // library memcpy calls per record.
  obs.elastic_torque.resize(n);
  obs.disturbance.resize(n);
  for (int j = 0; j < n; ++j) {
    obs.elastic_torque[j] = terms.elastic_torque[j];
    obs.disturbance[j] = disturbance[j];
    SubsystemObservation& load = obs.subsystems[2 * j];
    load.ref = reference.ref[j];
    load.ref_dot = reference.ref_dot[j];
    load.ref_ddot = reference.ref_ddot[j];
    load.q = q[j];
    load.q_dot = q_dot[j];
    load.e = load.ref - load.q;
    load.xi = xi_load[j];
    load.tau = out.load.torque[j];
    load.F = f_load[j];
    load.F_hat = out.load.f_hat[j];
    load.W_hat = out.load.w_hat[j];
    load.Fs_hat = out.load.fs_hat[j];
    load.saturated = out.load.saturation[j] != 0;

    const double eta = joints_[j].gear_ratio;
    const double lambda = joints_[j].motor_lambda;
    SubsystemObservation& motor = obs.subsystems[2 * j + 1];
    motor.ref = eta * out.beta_r[j];
    motor.ref_dot = eta * out.beta_r_dot[j];
    motor.ref_ddot = eta * beta_r_ddot[j];
    motor.q = motor_q[j];
    motor.q_dot = motor_dot[j];
    motor.e = motor.ref - motor.q;
    const double e_dot = motor.ref_dot - motor.q_dot;
    motor.xi = lambda * motor.e + e_dot;
    const double xi_dot = lambda * e_dot + eta * beta_r_ddot[j] - terms.motor_ddot[j];
    const double inertia = joints_[j].motor_inertia;
    motor.tau = out.motor.torque[j];
    motor.F = motor.tau + inertia * xi_dot;
    motor.F_hat = out.motor.f_hat[j];
    motor.W_hat = out.motor.w_hat[j];
    motor.Fs_hat = out.motor.fs_hat[j];
    motor.saturated = out.motor.saturation[j] != 0;

    obs.max_load_error = std::max(obs.max_load_error, std::abs(load.e));
    obs.max_motor_error = std::max(obs.max_motor_error, std::abs(motor.e) / eta);
  }
}

}  // namespace ninatune::simulation
