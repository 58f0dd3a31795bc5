// The cascade of the paper's Figure 1 for a flexible-joint plant with n joints:
//
//   load side   the load law tracks alpha_r and outputs tau_alpha, the desired elastic
//               torque (a link-side torque, saturated at the load limit);
//   Eq. (51)    turns tau_alpha into the motor reference (beta_r, beta_r_dot), link side;
//   motor side  the motor law tracks eta * beta_r on the motor shaft (eta = gear ratio; 1 on
//               the two-link arm) and outputs the motor-shaft torque (saturated).
//
// Controller state layout: [load-law states | motor-law states | beta_r (n)]. In continuous
// mode the state is integrated with the plant; in sampled mode Advance() updates it once per
// period: adaptive estimates by forward Euler (what a digital controller runs), beta_r by
// the exact zero-order-hold solution of Eq. (51).
//
// Thread safety: immutable; Evaluate() and Advance() are const and keep no state.
#pragma once

#include <array>
#include <cassert>
#include <variant>
#include <vector>

#include "src/controllers/controller_config.h"
#include "src/controllers/ftsmc_side.h"
#include "src/controllers/nina_side.h"
#include "src/controllers/rbfn_side.h"
#include "src/core/check.h"
#include "src/models/flexible_joint_dynamics.h"

namespace ninatune::controllers {

// Load-side reference for every joint, as scalars of the evaluation type.
template <typename T>
struct LoadReference {
  models::JointVector<T> ref, ref_dot, ref_ddot;
};

template <typename T>
struct CascadeOutputs {
  SideResult<T> load;                 // tau_alpha in load.torque
  SideResult<T> motor;                // motor-shaft torque in motor.torque
  models::JointVector<T> beta_r;      // link side, rad
  models::JointVector<T> beta_r_dot;  // link side, rad/s
  models::JointVector<T> beta_input;  // c of Eq. (51): beta_r_dot = -(k_s/k_d) beta_r + c
};

// The law of one side: NINA or one of the baselines, all with the same interface
// (num_states, lambda, InitialState, Evaluate).
using SideLaw = std::variant<NinaSide, FtSmcSide, RbfnSide>;

class CascadeController {
 public:
  // `gear_ratio` per joint comes from the plant (a known hardware constant).
  CascadeController(const ControllerConfig& config, std::vector<double> gear_ratio)
      : config_(config),
        gear_ratio_(std::move(gear_ratio)),
        load_(MakeSide(config, SubsystemSide::kLoad)),
        motor_(MakeSide(config, SubsystemSide::kMotor)),
        load_states_(std::visit([](const auto& l) { return l.num_states(); }, load_)),
        motor_states_(std::visit([](const auto& l) { return l.num_states(); }, motor_)) {
    NINATUNE_CHECK(static_cast<int>(gear_ratio_.size()) == config.num_joints(),
                   "one gear ratio per joint");
    NINATUNE_CHECK(static_cast<int>(config.inverse_map.size()) == config.num_joints(),
                   "one inverse map per joint");
  }

  int num_joints() const { return config_.num_joints(); }
  int load_states() const { return load_states_; }
  int motor_states() const { return motor_states_; }
  int num_states() const { return load_states() + motor_states() + num_joints(); }
  int beta_offset() const { return load_states() + motor_states(); }
  // Lambda of the synthetic error of a subsystem (for the true nonlinearity F).
  double lambda(SubsystemSide side, int joint) const {
    return std::visit([joint](const auto& l) { return l.lambda(joint); },
                      side == SubsystemSide::kMotor ? motor_ : load_);
  }
  const ControllerConfig& config() const { return config_; }
  double gear_ratio(int joint) const { return gear_ratio_[joint]; }

  // Adaptive estimates from the config; beta_r(0) = alpha(0) + tau_alpha(0)/k_s.
  void InitialState(const LoadReference<double>& reference,
                    const models::FlexibleJointState<double>& measured, double* state) const {
    const SideSignals<double> load_in = LoadSignals(reference, measured);
    std::visit([&](const auto& l) { l.InitialState(load_in, state); }, load_);
    SideResult<double> load;
    std::visit([&](const auto& l) { l.Evaluate(load_in, state, &load, static_cast<double*>(nullptr)); },
               load_);
    const int n = num_joints();
    SideSignals<double> motor_in;
    motor_in.ref.resize(n);
    motor_in.ref_dot.resize(n);
    motor_in.ref_ddot.setZero(n);
    for (int j = 0; j < n; ++j) {
      const InverseMap& map = config_.inverse_map[j];
      const double beta_r = InitialMotorReference(map, measured.q[j], load.torque[j]);
      state[beta_offset() + j] = beta_r;
      const double input = MotorReferenceInput(map, load.torque[j], measured.q[j], measured.q_dot[j]);
      motor_in.ref[j] = gear_ratio_[j] * beta_r;
      motor_in.ref_dot[j] = gear_ratio_[j] * MotorReferenceRate(map, beta_r, input);
    }
    motor_in.position = measured.motor;
    motor_in.velocity = measured.motor_dot;
    std::visit([&](const auto& l) { l.InitialState(motor_in, state + load_states()); }, motor_);
  }

  // Control outputs and controller-state derivatives (`state_dot` may be null).
  template <typename T>
  void Evaluate(const LoadReference<T>& reference, const models::FlexibleJointState<T>& measured,
                const T* state, CascadeOutputs<T>* out, T* state_dot) const {
    const int n = num_joints();
    const SideSignalsView<T> load_in{reference.ref, reference.ref_dot, reference.ref_ddot, measured.q,
                                     measured.q_dot};
    std::visit([&](const auto& l) { l.Evaluate(load_in, state, &out->load, state_dot); }, load_);
    out->beta_r.resize(n);
    out->beta_r_dot.resize(n);
    out->beta_input.resize(n);
    models::JointVector<T> motor_ref(n), motor_ref_dot(n);
    // The motor reference's acceleration is not available to a model-free motor law.
    const models::JointVector<T> motor_ref_ddot = models::JointVector<T>::Zero(n);
    for (int j = 0; j < n; ++j) {
      const InverseMap& map = config_.inverse_map[j];
      const T beta_r = state[beta_offset() + j];
      const T input = MotorReferenceInput(map, out->load.torque[j], measured.q[j], measured.q_dot[j]);
      out->beta_r[j] = beta_r;
      out->beta_input[j] = input;
      out->beta_r_dot[j] = MotorReferenceRate(map, beta_r, input);
      motor_ref[j] = T(gear_ratio_[j]) * beta_r;
      motor_ref_dot[j] = T(gear_ratio_[j]) * out->beta_r_dot[j];
      if (state_dot != nullptr) state_dot[beta_offset() + j] = out->beta_r_dot[j];
    }
    const SideSignalsView<T> motor_in{motor_ref, motor_ref_dot, motor_ref_ddot, measured.motor,
                                      measured.motor_dot};
    T* motor_dot = state_dot == nullptr ? nullptr : state_dot + load_states();
    std::visit([&](const auto& l) { l.Evaluate(motor_in, state + load_states(), &out->motor, motor_dot); },
               motor_);
  }

  // What Advance needs of a sample period T, computed once for a run of many periods.
  struct SamplePeriod {
    double period;
    std::vector<MotorReferenceStep> motor_reference;  // per joint
  };
  SamplePeriod MakeSamplePeriod(double period) const {
    SamplePeriod p{period, {}};
    for (const InverseMap& map : config_.inverse_map) p.motor_reference.emplace_back(map, period);
    return p;
  }

  // One sample period of a digital controller, given this sample's outputs and derivatives.
  void Advance(const CascadeOutputs<double>& out, const double* state_dot, double period,
               double* state) const {
    Advance(out, state_dot, MakeSamplePeriod(period), state);
  }
  // `sample` from this controller's MakeSamplePeriod.
  void Advance(const CascadeOutputs<double>& out, const double* state_dot, const SamplePeriod& sample,
               double* state) const {
    assert(static_cast<int>(sample.motor_reference.size()) == num_joints());
    const int offset = beta_offset();
    for (int i = 0; i < offset; ++i) state[i] += sample.period * state_dot[i];
    for (int j = 0; j < num_joints(); ++j) {
      double& beta_r = state[offset + j];
      beta_r = sample.motor_reference[j](beta_r, out.beta_input[j]);
    }
  }

 private:
  static SideLaw MakeSide(const ControllerConfig& c, SubsystemSide side) {
    const bool motor_side = side == SubsystemSide::kMotor;
    const std::vector<double>& limit = motor_side ? c.motor_torque_limit : c.load_torque_limit;
    switch (c.type) {
      case ControllerType::kFtSmc:
        return FtSmcSide(motor_side ? c.ftsmc_motor : c.ftsmc_load,
                         motor_side ? c.ftsmc_motor_options : c.ftsmc_load_options,
                         /*shaping_allowed=*/!motor_side, limit, c.conditional_integration);
      case ControllerType::kRbfn:
        return RbfnSide(motor_side ? c.rbfn_motor : c.rbfn_load,
                        motor_side ? c.rbfn_motor_options : c.rbfn_load_options, limit,
                        c.conditional_integration);
      case ControllerType::kNina:
        break;
    }
    return NinaSide(motor_side ? c.motor : c.load, limit, c.conditional_integration);
  }

  template <typename T>
  static SideSignals<T> LoadSignals(const LoadReference<T>& reference,
                                    const models::FlexibleJointState<T>& measured) {
    SideSignals<T> in;
    in.ref = reference.ref;
    in.ref_dot = reference.ref_dot;
    in.ref_ddot = reference.ref_ddot;
    in.position = measured.q;
    in.velocity = measured.q_dot;
    return in;
  }

  ControllerConfig config_;
  std::vector<double> gear_ratio_;
  SideLaw load_;
  SideLaw motor_;
  // The sides' num_states(), fixed at construction (read in every evaluation's loops).
  int load_states_;
  int motor_states_;
};

}  // namespace ninatune::controllers
