#include "src/simulation/simulator.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstring>
#include <fmt/format.h>
#include <limits>
#include <memory>
#include <random>
#include <type_traits>
#include <variant>
#include <Eigen/Eigenvalues>

#include "src/core/input_error.h"
#include "src/simulation/closed_loop.h"
#include "src/simulation/dormand_prince_integrator.h"
#include "src/simulation/rk43_integrator.h"
#include "src/simulation/sampled_sensor.h"
#include "src/simulation/trace_recorder.h"

namespace ninatune::simulation {
namespace {

using models::FlexibleJointState;
using models::JointVector;

class Stopwatch {
 public:
  double Seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

// Shared by both ODE systems: the wall-clock budget (checked every 64 RHS calls) and the
// detection of non-finite derivatives (a recoverable failure, so CVODE retries smaller).
class GuardedSystem : public OdeSystem {
 public:
  GuardedSystem(const Stopwatch& clock, double budget) : clock_(clock), budget_(budget) {}
  bool budget_spent() const { return budget_spent_; }
  bool saw_non_finite() const { return saw_non_finite_; }
  // The end of the current integration segment (the next discontinuity, or infinity).
  void SetSegmentEnd(double t_end) { segment_end_ = t_end; }

 protected:
  // Time at which references and disturbances are read: t itself, but just before the end
  // of the segment when a step lands on it (its left limit).
  double InputTime(double t) const {
    return t < segment_end_ ? t : std::nextafter(segment_end_, -std::numeric_limits<double>::infinity());
  }

  // `n` = size(), which a caller that knows it at compile time passes as a constant.
  int Guard(const double* x_dot, int n) {
    if (budget_ > 0.0 && (++calls_ & 63) == 0 && clock_.Seconds() > budget_) {
      budget_spent_ = true;
      return -1;
    }
    for (int i = 0; i < n; ++i) {
      if (!std::isfinite(x_dot[i])) {
        saw_non_finite_ = true;
        return 1;
      }
    }
    return 0;
  }

 private:
  const Stopwatch& clock_;
  double budget_;
  long calls_ = 0;
  bool budget_spent_ = false;
  bool saw_non_finite_ = false;
  double segment_end_ = std::numeric_limits<double>::infinity();
};

class ContinuousSystem : public GuardedSystem {
 public:
  ContinuousSystem(const ClosedLoop& loop, const Stopwatch& clock, double budget,
                   double motor_velocity_tolerance_scale)
      : GuardedSystem(clock, budget),
        loop_(loop),
        motor_velocity_tolerance_scale_(motor_velocity_tolerance_scale) {}
  int size() const override { return loop_.state_size(); }
  int Derivative(double t, const double* x, double* x_dot) override {
    loop_.Derivative(t, x, x_dot, InputTime(t));
    return Guard(x_dot, size());
  }
  bool HasJacobian() const override { return true; }
  int Jacobian(double t, const double* x, double* jacobian) override {
    loop_.Jacobian(t, x, jacobian, InputTime(t));
    const int n = size() * size();
    for (int i = 0; i < n; ++i) {
      if (!std::isfinite(jacobian[i])) return 1;
    }
    return 0;
  }
  // IntegratorOptions::motor_velocity_tolerance_scale on the motor velocities (plant state
  // 3n + j, motor-shaft units), 1 elsewhere.
  bool AbsoluteToleranceScales(double* scales) const override {
    const int n = loop_.num_joints();
    std::fill(scales, scales + size(), 1.0);
    for (int j = 0; j < n; ++j) {
      scales[3 * n + j] = motor_velocity_tolerance_scale_ * loop_.controller().gear_ratio(j);
    }
    return true;
  }

 private:
  const ClosedLoop& loop_;
  double motor_velocity_tolerance_scale_;
};

// The plant alone under the held motor torques of one sample period.
class HeldTorqueSystem : public GuardedSystem {
 public:
  HeldTorqueSystem(const ClosedLoop& loop, const Stopwatch& clock, double budget)
      : GuardedSystem(clock, budget), loop_(loop), torque_(JointVector<double>::Zero(loop.num_joints())) {}
  int size() const override { return loop_.plant_state_size(); }
  void Hold(const JointVector<double>& torque) {
    // One joint by hand: Eigen copies a vector of a run-time size with a library memcpy call.
    if (torque.size() == 1) {
      torque_.resize(1);
      torque_[0] = torque[0];
    } else {
      torque_ = torque;
    }
  }
  // The plant's derivative and terms at (t, x) under `torque` (what ClosedLoop::
  // PlantDerivative gives, to the bit) from the system's last evaluation, when that was at
  // the same state, and only the motor side depends on the torque: the record at a sample
  // is made at the state on which the period's last stage was evaluated. False (nothing
  // written) where that does not hold.
  virtual bool DerivativeFromLastEvaluation(const double* /*x*/, const JointVector<double>& /*torque*/,
                                            double* /*x_dot*/, models::FlexibleJointTerms<double>* /*terms*/) {
    return false;
  }

 protected:
  const ClosedLoop& loop_;
  JointVector<double> torque_;
};

// ... of one model type, whose right-hand side it calls directly: what
// ClosedLoop::PlantDerivative computes, without the dispatch over the plant variant at
// every evaluation, and without looking the disturbance up when the scenario has none.
template <typename Model>
class HeldTorqueSystemOf final : public HeldTorqueSystem {
 public:
  HeldTorqueSystemOf(const ClosedLoop& loop, const Model& model, const Stopwatch& clock, double budget)
      : HeldTorqueSystem(loop, clock, budget),
        model_(model),
        undisturbed_(loop.scenario().disturbances.empty()),
        zero_(JointVector<double>::Zero(loop.num_joints())) {}
  // Flattened: the model's functions inlined here (GCC kept the scalar evaluation out of line,
  // a call with its prologue and its result through memory, four times a sample period).
  [[gnu::flatten]] int Derivative(double t, const double* x, double* x_dot) override {
    if constexpr (models::ScalarJointModel<Model>) {
      if (undisturbed_) {
        // The terms kept for DerivativeFromLastEvaluation; x copied first (x_dot may be x).
        std::memcpy(last_x_.data(), x, sizeof last_x_);
        last_ = models::EvaluateScalarJoint(model_, x, torque_[0], zero_[0]);
        models::ScalarJointStateDerivative(x, last_, x_dot);
        has_last_ = true;
        return Guard(x_dot, kScalarStates);
      }
    }
    if (undisturbed_) {
      models::FlexibleJointDerivative(model_, x, torque_, zero_, x_dot);
    } else {
      models::FlexibleJointDerivative(model_, x, torque_, loop_.DisturbanceAt(InputTime(t)), x_dot);
    }
    return Guard(x_dot, 4 * Model::num_joints());
  }

  // For a ScalarJointModel without disturbances: the time does not enter, and the link side
  // (the bias with its sine, the elastic torque, q_ddot) does not depend on the torque.
  bool DerivativeFromLastEvaluation(const double* x, const JointVector<double>& torque, double* x_dot,
                                    models::FlexibleJointTerms<double>* terms) override {
    if constexpr (models::ScalarJointModel<Model>) {
      // The same bits in give the same bits out (NaNs included).
      if (!has_last_ || std::memcmp(last_x_.data(), x, sizeof last_x_) != 0) return false;
      const models::ScalarJointTerms<double> now = models::WithMotorTorque(model_, x, last_, torque[0]);
      models::ScalarJointStateDerivative(x, now, x_dot);
      models::SetJointSpaceTerms(model_, now, terms);
      return true;
    } else {
      return HeldTorqueSystem::DerivativeFromLastEvaluation(x, torque, x_dot, terms);
    }
  }

 private:
  static constexpr int kScalarStates = 4;

  const Model& model_;
  bool undisturbed_;               // no disturbance: DisturbanceAt is zero at every time
  JointVector<double> zero_;
  bool has_last_ = false;          // last_x_, last_ hold the last evaluation
  std::array<double, kScalarStates> last_x_{};
  models::ScalarJointTerms<double> last_{};
};

std::unique_ptr<HeldTorqueSystem> MakeHeldTorqueSystem(const ClosedLoop& loop, const Stopwatch& clock,
                                                       double budget) {
  return std::visit(
      [&](const auto& model) -> std::unique_ptr<HeldTorqueSystem> {
        using Model = std::decay_t<decltype(model)>;
        return std::make_unique<HeldTorqueSystemOf<Model>>(loop, model, clock, budget);
      },
      loop.plant());
}

void ValidateOptions(const SimulationOptions& o, const Scenario& s) {
  auto positive = [](double v, const char* key) {
    if (!(v > 0.0) || !std::isfinite(v)) {
      throw core::InputError("", 0, key, fmt::format("expected a positive finite number, found {}", v));
    }
  };
  positive(s.duration, "scenario.duration");
  positive(s.output_period, "scenario.output_period");
  positive(o.integrator.relative_tolerance, "relative_tolerance");
  positive(o.integrator.absolute_tolerance, "absolute_tolerance");
  positive(o.divergence_bound, "divergence_bound");
  positive(o.integrator.nonlinear_convergence_coefficient, "nonlinear_convergence_coefficient");
  positive(o.integrator.motor_velocity_tolerance_scale, "motor_velocity_tolerance_scale");
  if (o.integrator.kind == IntegratorKind::kRk4) positive(o.integrator.rk4_step, "rk4_step");
  if (o.mode == ControlMode::kSampled) positive(o.sample_time, "sample_time");
}

bool AllFinite(const Observation& obs) {
  // 0 v is a zero for a finite v and NaN for an infinite or NaN one, so the sum is a zero
  // exactly when every value is finite: no branch per value.
  double zeros = 0.0;
  for (const SubsystemObservation& o : obs.subsystems) {
    for (double v : {o.ref, o.ref_dot, o.q, o.q_dot, o.e, o.xi, o.tau, o.F, o.F_hat}) zeros += 0.0 * v;
  }
  return zeros == 0.0;
}

// Ends the run when the record shows a failure; returns true if the run goes on.
bool Accept(double t, const Observation& obs, const SimulationOptions& options,
            SimulationResult* result) {
  if (!AllFinite(obs)) {
    result->status = SimulationStatus::kNonFinite;
    result->message = fmt::format("non-finite signal at t = {:.6g} s", t);
    return false;
  }
  const double worst = std::max(obs.max_load_error, obs.max_motor_error);
  if (worst > options.divergence_bound) {
    result->status = SimulationStatus::kDiverged;
    result->message = fmt::format(
        "tracking error {:.4g} rad exceeds the divergence bound {:.4g} rad at t = {:.6g} s",
        worst, options.divergence_bound, t);
    return false;
  }
  return true;
}

// Maps an integrator failure onto the simulation's status.
void Fail(IntegratorStatus status, const GuardedSystem& system, const Integrator& integrator,
          SimulationResult* result) {
  if (system.budget_spent()) {
    result->status = SimulationStatus::kBudgetExceeded;
    result->message = "wall-clock budget exceeded";
  } else if (status == IntegratorStatus::kRhsFailed || system.saw_non_finite()) {
    result->status = SimulationStatus::kNonFinite;
    result->message = "non-finite state derivative: " + integrator.last_message();
  } else {
    result->status = SimulationStatus::kSolverFailed;
    result->message = integrator.last_message();
  }
}

bool OverBudget(const Stopwatch& clock, const SimulationOptions& options, SimulationResult* result) {
  if (options.wall_clock_budget > 0.0 && clock.Seconds() > options.wall_clock_budget) {
    result->status = SimulationStatus::kBudgetExceeded;
    result->message = fmt::format("wall-clock budget of {:.3g} s exceeded", options.wall_clock_budget);
    return true;
  }
  return false;
}

// `result->counters` are the integrator's, as of the last output.
bool OverStepLimit(const SimulationOptions& options, SimulationResult* result) {
  if (options.integrator.kind == IntegratorKind::kCvode &&
      result->counters.steps > options.integrator.max_steps) {
    result->status = SimulationStatus::kSolverFailed;
    result->message = fmt::format("more than {} integrator steps", options.integrator.max_steps);
    return true;
  }
  return false;
}

// Advances to t_end, stopping and restarting the solver at every breakpoint on the way
// (a breakpoint at t_end itself included). Without a breakpoint ahead, the solver may step
// past t_end up to `horizon` and interpolate back (a stop time at every output would cost
// 3-7x the steps).
IntegratorStatus AdvanceAcross(Integrator& integrator, GuardedSystem& system,
                               const std::vector<double>& breakpoints, std::size_t* next,
                               double t_end, double horizon, double* x) {
  constexpr double kSameTime = 1e-12;  // s
  auto segment_end = [&] {
    return *next < breakpoints.size() ? breakpoints[*next] : std::numeric_limits<double>::infinity();
  };
  while (*next < breakpoints.size() && breakpoints[*next] < t_end - kSameTime) {
    const double t_break = breakpoints[(*next)++];
    system.SetSegmentEnd(t_break);
    const IntegratorStatus status = integrator.AdvanceTo(t_break, t_break, x);
    if (status != IntegratorStatus::kOk) return status;
    system.SetSegmentEnd(segment_end());
    integrator.Restart(t_break, x);
  }
  system.SetSegmentEnd(segment_end());
  const bool break_at_end = *next < breakpoints.size() && breakpoints[*next] <= t_end + kSameTime;
  const double t_stop =
      *next < breakpoints.size() ? std::max(breakpoints[*next], t_end) : std::max(horizon, t_end);
  const IntegratorStatus status = integrator.AdvanceTo(t_end, break_at_end ? t_end : t_stop, x);
  if (status == IntegratorStatus::kOk && break_at_end) {
    ++*next;
    system.SetSegmentEnd(segment_end());
    integrator.Restart(t_end, x);
  }
  return status;
}

// The continuous run from the initial state `x` to the end or the first failure.
void IntegrateContinuous(const ClosedLoop& loop, const SimulationOptions& options, const Stopwatch& clock,
                         ContinuousSystem& system, Integrator& integrator, std::vector<double>& x,
                         TraceRecorder* recorder, SimulationResult* result) {
  const Scenario& scenario = loop.scenario();
  const std::vector<double> breakpoints = loop.Breakpoints();
  std::size_t next_breakpoint = 0;

  const long outputs = std::lround(std::ceil(scenario.duration / scenario.output_period - 1e-9));
  recorder->Reserve(static_cast<std::size_t>(outputs) + 1);
  Observation obs;
  loop.ObserveContinuous(0.0, x.data(), &obs);
  if (!Accept(0.0, obs, options, result)) return;
  recorder->Record(0.0, obs);
  for (long k = 1; k <= outputs; ++k) {
    const double t_out = std::min(static_cast<double>(k) * scenario.output_period, scenario.duration);
    const IntegratorStatus status = AdvanceAcross(integrator, system, breakpoints, &next_breakpoint, t_out,
                                                  scenario.duration, x.data());
    result->counters = integrator.counters();
    if (status != IntegratorStatus::kOk) {
      Fail(status, system, integrator, result);
      return;
    }
    result->end_time = t_out;
    loop.ObserveContinuous(t_out, x.data(), &obs);
    if (!Accept(t_out, obs, options, result)) return;
    recorder->Record(t_out, obs);
    if (OverBudget(clock, options, result) || OverStepLimit(options, result)) return;
  }
}

void RunContinuous(const ClosedLoop& loop, const SimulationOptions& options, const Stopwatch& clock,
                   TraceRecorder* recorder, SimulationResult* result) {
  std::vector<double> x = loop.InitialState();
  ContinuousSystem system(loop, clock, options.wall_clock_budget,
                          options.integrator.motor_velocity_tolerance_scale);
  std::unique_ptr<Integrator> integrator = MakeIntegrator(&system, options.integrator, 0.0, x.data());
  IntegrateContinuous(loop, options, clock, system, *integrator, x, recorder, result);
  result->step_log = integrator->TakeStepLog();
}

// Largest |lambda| T_c at which the sampled plant goes to Dormand-Prince 5(4): its stability
// region reaches about 3.3 along the negative real axis and 3.3 along the imaginary one, so
// within 3 a whole period is one stable step and the step is limited by accuracy alone.
constexpr double kExplicitSpectralLimit = 3.0;

// Largest |lambda| T_c at which the sampled plant goes to RK4(3), a choice of cost: about
// one step a period, 4 new evaluations a step against Dormand-Prince's 6. Its estimate of a
// mode z = h lambda is about |z|^4 / 72 of the state (rk43_integrator.h), accepted while
// that is <= rtol: z <= (72 rtol)^(1/4). Three quarters of that bound keep the estimate at a
// third of the tolerance or below (0.75^4), so few periods need a second step (0.069 at
// rtol 1e-6; the rig at 1 kHz is at 0.045: 20,012 steps for 20,000 periods; the two-link arm
// at 0.1 ms: 112,845 for 100,000, still 541k evaluations against Dormand-Prince's 690k).
// Never beyond kRk4StableStep, inside RK4's stability interval (2.785 on the negative real
// axis), however loose the tolerance. Above it, up to kExplicitSpectralLimit, Dormand-Prince.
constexpr double kRk4StableStep = 2.5;
double Rk43SpectralLimit(double relative_tolerance) {
  return std::min(0.75 * std::pow(72.0 * relative_tolerance, 0.25), kRk4StableStep);
}

// Spectral radius of the plant's Jacobian d x_dot / d x at `x` under the held torque
// (central differences, step sqrt(eps) relative).
double PlantSpectralRadius(HeldTorqueSystem& system, const double* x) {
  const int n = system.size();
  Eigen::MatrixXd jacobian(n, n);
  std::vector<double> probe(x, x + n), plus(n), minus(n);
  for (int j = 0; j < n; ++j) {
    const double h = 1.5e-8 * std::max(1.0, std::abs(x[j]));
    probe[j] = x[j] + h;
    system.Derivative(0.0, probe.data(), plus.data());
    probe[j] = x[j] - h;
    system.Derivative(0.0, probe.data(), minus.data());
    probe[j] = x[j];
    for (int i = 0; i < n; ++i) jacobian(i, j) = (plus[i] - minus[i]) / (2.0 * h);
  }
  if (!jacobian.allFinite()) return std::numeric_limits<double>::infinity();
  return jacobian.eigenvalues().cwiseAbs().maxCoeff();
}

// The plant integrator of the sampled loop (IntegratorOptions::sampled_plant).
std::unique_ptr<Integrator> MakeSampledPlantIntegrator(HeldTorqueSystem& system,
                                                       const SimulationOptions& options,
                                                       const double* plant_x) {
  const IntegratorOptions& o = options.integrator;
  // With `kind` kRk4 the fixed-step RK4 of MakeIntegrator, whatever sampled_plant says.
  SampledPlantIntegrator method =
      o.kind == IntegratorKind::kCvode ? o.sampled_plant : SampledPlantIntegrator::kCvode;
  if (method == SampledPlantIntegrator::kAuto) {
    const double z = PlantSpectralRadius(system, plant_x) * options.sample_time;
    method = z <= Rk43SpectralLimit(o.relative_tolerance) ? SampledPlantIntegrator::kRk43
             : z <= kExplicitSpectralLimit                 ? SampledPlantIntegrator::kDormandPrince
                                                           : SampledPlantIntegrator::kCvode;
  }
  switch (method) {
    case SampledPlantIntegrator::kRk43: return std::make_unique<Rk43Integrator>(&system, o, 0.0, plant_x);
    case SampledPlantIntegrator::kDormandPrince:
      return std::make_unique<DormandPrinceIntegrator>(&system, o, 0.0, plant_x);
    default: return MakeIntegrator(&system, o, 0.0, plant_x);
  }
}

void RunSampled(const ClosedLoop& loop, const SimulationOptions& options, const Stopwatch& clock,
                TraceRecorder* recorder, SimulationResult* result) {
  const Scenario& scenario = loop.scenario();
  const controllers::CascadeController& controller = loop.controller();
  const double period = options.sample_time;
  const controllers::CascadeController::SamplePeriod sample_period = controller.MakeSamplePeriod(period);
  const std::vector<double> initial = loop.InitialState();
  const int plant_size = loop.plant_state_size();
  std::vector<double> plant_x(initial.begin(), initial.begin() + plant_size);
  std::vector<double> state(initial.begin() + plant_size, initial.end());
  std::vector<double> state_dot(state.size(), 0.0);
  const std::unique_ptr<HeldTorqueSystem> held = MakeHeldTorqueSystem(loop, clock, options.wall_clock_budget);
  HeldTorqueSystem& system = *held;
  std::unique_ptr<Integrator> integrator = MakeSampledPlantIntegrator(system, options, plant_x.data());
  // The step log (IntegratorOptions::record_steps) on every way out of the loop.
  struct TakeStepLogAtExit {
    Integrator& integrator;
    SimulationResult* result;
    ~TakeStepLogAtExit() { result->step_log = integrator.TakeStepLog(); }
  } take_step_log{*integrator, result};
  const std::vector<double> breakpoints = loop.Breakpoints();
  std::size_t next_breakpoint = 0;
  Sensor sensor(scenario.noise, loop.num_joints(), period);
  const long stride = std::max(1L, std::lround(scenario.output_period / period));
  const long samples = static_cast<long>(std::floor(scenario.duration / period + 1e-9));
  recorder->Reserve(static_cast<std::size_t>(samples / stride) + 1);

  Observation obs;
  models::FlexibleJointTerms<double> terms;
  std::vector<double> plant_dot(plant_size);
  FlexibleJointState<double> measured;
  long until_record = 0;  // samples until the next record
  for (long k = 0; k <= samples; ++k) {
    const double t = static_cast<double>(k) * period;
    sensor.Measure(plant_x.data(), &measured);
    const controllers::LoadReference<double> reference = loop.ReferenceAt(t);
    controllers::CascadeOutputs<double> outputs;
    controller.Evaluate(reference, measured, state.data(), &outputs, state_dot.data());
    if (options.external_motor_torque) {
      options.external_motor_torque(t, measured, reference, &outputs.motor.torque);
    }
    // k % stride == 0, counted down instead of a 64-bit division every sample.
    const bool observed = until_record == 0;
    until_record = observed ? stride - 1 : until_record - 1;
    if (observed) {
      if (!system.DerivativeFromLastEvaluation(plant_x.data(), outputs.motor.torque, plant_dot.data(), &terms)) {
        loop.PlantDerivative(t, plant_x.data(), outputs.motor.torque, plant_dot.data(), &terms);
      }
      loop.ObserveSampled(t, plant_x.data(), reference, outputs, terms, &obs);
      if (!Accept(t, obs, options, result)) return;
      recorder->Record(t, obs);
    }
    result->end_time = t;
    if (k == samples) break;
    system.Hold(outputs.motor.torque);
    if (k > 0) integrator->Restart(t, plant_x.data());
    // The record's plant derivative is the period's first stage: the same state, held
    // torque and input time (t lies before the segment's end; the breakpoint at t, if any,
    // was passed at the end of the last period). Accept() has seen it finite: the lumped
    // nonlinearities F are made of its accelerations.
    if (observed) integrator->ProvideDerivative(plant_dot.data());
    // The held torque changes at the next sample, so the solver must not step past it.
    const double t_next = static_cast<double>(k + 1) * period;
    const IntegratorStatus status = AdvanceAcross(*integrator, system, breakpoints, &next_breakpoint,
                                                  t_next, t_next, plant_x.data());
    result->counters = integrator->counters();
    if (status != IntegratorStatus::kOk) {
      Fail(status, system, *integrator, result);
      return;
    }
    controller.Advance(outputs, state_dot.data(), sample_period, state.data());
    if (OverBudget(clock, options, result) || OverStepLimit(options, result)) return;
  }
}

}  // namespace

const char* StatusName(SimulationStatus status) {
  switch (status) {
    case SimulationStatus::kOk: return "ok";
    case SimulationStatus::kDiverged: return "diverged";
    case SimulationStatus::kSolverFailed: return "solver_failed";
    case SimulationStatus::kNonFinite: return "non_finite";
    case SimulationStatus::kBudgetExceeded: return "budget_exceeded";
  }
  return "unknown";
}

SimulationResult Simulate(const models::FlexiblePlant& plant,
                          const controllers::ControllerConfig& controller,
                          const Scenario& scenario, const SimulationOptions& options) {
  ValidateOptions(options, scenario);
  const Stopwatch clock;
  const ClosedLoop loop(models::Perturb(plant, scenario.perturbation), controller, scenario);
  TraceRecorder recorder(loop.num_joints(), options.record_trace);
  SimulationResult result;
  if (options.mode == ControlMode::kContinuous) {
    RunContinuous(loop, options, clock, &recorder, &result);
  } else {
    RunSampled(loop, options, clock, &recorder, &result);
  }
  result.trace = recorder.Take();
  result.wall_seconds = clock.Seconds();
  return result;
}

}  // namespace ninatune::simulation
