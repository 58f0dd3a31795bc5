// The exported C controller is the simulator's sampled-mode controller.
//
// The build runs `ninatune export --format c-controller` on the shipped rig gains
// (configs/gains/rig_tuned.yaml, gear ratio 50, symbols rig_*) and on the two-joint sampled
// gains (configs/gains/two_link_table2_sampled.yaml, symbols arm_*) and links both generated
// .c files into this binary (tests/CMakeLists.txt). Then:
//   replay       every shipped sampled scenario is simulated in sampled mode with the C++
//                controller, and the trace (output period = T_c, so one row per sample) is
//                replayed sample by sample through the C step, which must return the trace's
//                motor torques to 1e-9 relative over the whole run;
//   closed loop  the C step drives the simulated plant (SimulationOptions::
//                external_motor_torque) and the metrics equal those of the C++ loop.
// Velocities: scenarios with `velocity_source: difference` go through <p>_step (which forms
// the differences itself); the others hand the controller the true velocities, so they go
// through <p>_step_with_velocity with the trace's q_dot.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "arm/ninatune_controller.h"
#include "rig/ninatune_controller.h"
#include "src/io/gains_file.h"
#include "src/io/plant_file.h"
#include "src/io/scenario_file.h"
#include "src/metrics/tracking_metrics.h"
#include "src/simulation/simulator.h"
#include "tuners/tuning_problem.h"
#include "tuners/verification.h"

namespace ninatune::tuners {
namespace {

std::string Source(const std::string& relative) {
  return std::string(NINATUNE_SOURCE_DIR) + "/" + relative;
}

// One exported controller, through its prefixed C interface.
struct CController {
  int joints;
  double sample_time;
  std::size_t (*state_size)();
  void (*reset)(void*);
  int (*step)(void*, const double*, const double*, const double*, const double*, const double*,
              double*);
  int (*step_with_velocity)(void*, const double*, const double*, const double*, const double*,
                            const double*, const double*, const double*, double*);
  int ok;  // <P>_STEP_OK
};

const CController kRig{RIG_NUM_JOINTS, RIG_SAMPLE_TIME, rig_state_size, rig_reset, rig_step,
                       rig_step_with_velocity, RIG_STEP_OK};
const CController kArm{ARM_NUM_JOINTS, ARM_SAMPLE_TIME, arm_state_size, arm_reset, arm_step,
                       arm_step_with_velocity, ARM_STEP_OK};

// The measured signals of one sample, in the C interface's arrays.
struct Inputs {
  std::vector<double> q_load, q_motor, q_load_dot, q_motor_dot, ref, ref_dot, ref_ddot;
  explicit Inputs(int n)
      : q_load(n), q_motor(n), q_load_dot(n), q_motor_dot(n), ref(n), ref_dot(n), ref_ddot(n) {}
};

// A C controller with its own state buffer, stepped like the simulator steps its controller.
class CStepper {
 public:
  CStepper(const CController& c, bool difference_velocities)
      : c_(c), difference_(difference_velocities), state_(c.state_size() / sizeof(double)) {
    EXPECT_EQ(c.state_size() % sizeof(double), 0u);
    c_.reset(state_.data());
  }
  // Every step of a simulated run is accepted (no refusal holds a torque behind the test).
  void Step(const Inputs& in, double* tau) {
    const int status =
        difference_
            ? c_.step(state_.data(), in.q_load.data(), in.q_motor.data(), in.ref.data(),
                      in.ref_dot.data(), in.ref_ddot.data(), tau)
            : c_.step_with_velocity(state_.data(), in.q_load.data(), in.q_motor.data(),
                                    in.q_load_dot.data(), in.q_motor_dot.data(), in.ref.data(),
                                    in.ref_dot.data(), in.ref_ddot.data(), tau);
    if (status != c_.ok && refused_++ < 5) ADD_FAILURE() << "step refused: " << status;
  }

 private:
  const CController& c_;
  bool difference_;
  std::vector<double> state_;
  long refused_ = 0;
};

struct Case {
  std::string name;
  models::FlexiblePlant plant;
  simulation::Scenario scenario;
};

bool DifferenceVelocities(const simulation::Scenario& s) {
  return s.noise.velocity_source == simulation::MeasurementNoise::VelocitySource::kDifference;
}

simulation::SimulationResult SimulateSampled(const Case& c, const io::GainsFile& gains,
                                             const simulation::SimulationOptions& extra = {}) {
  simulation::SimulationOptions options = extra;
  options.mode = simulation::ControlMode::kSampled;
  options.sample_time = *gains.controller.sample_time;
  simulation::Scenario scenario = c.scenario;
  scenario.output_period = options.sample_time;  // one trace row per sample
  return simulation::Simulate(c.plant, gains.controller, scenario, options);
}

Case FromFile(const std::string& name, const std::string& plant, const std::string& scenario,
              double duration = 0.0) {
  Case c{name, io::FlexiblePlantOrThrow(io::LoadPlantFile(Source(plant)), plant),
         io::LoadScenarioFile(Source(scenario))};
  if (duration > 0.0) c.scenario.duration = duration;
  return c;
}

// The rig: the tuning problem's scenario set (the 2 kg and 4 kg swings, the disturbed swing),
// the verification set of each plant, and the encoder-only swing at both loads.
std::vector<Case> RigCases() {
  std::vector<Case> cases;
  for (const TuningScenario& s : LoadTuningProblem(Source("configs/tune/rig.yaml")).set.scenarios) {
    cases.push_back({"tune/" + s.name, s.plant, s.scenario});
  }
  for (const char* load : {"2kg", "4kg"}) {
    const std::string plant = std::string("configs/plants/rig_") + load + ".yaml";
    for (const TuningScenario& s : DefaultVerificationSet(Source(plant)).scenarios) {
      cases.push_back({std::string("verify/") + load + "/" + s.name, s.plant, s.scenario});
    }
    cases.push_back(FromFile(std::string("encoders/") + load, plant,
                             "configs/scenarios/section7_ramp_swing_encoders.yaml"));
  }
  return cases;
}

// The two-link arm at 10 kHz: the Section 6.2 sinusoid (with true and with differenced
// velocities) and the Section 6.3 step with its disturbance pulse, cut to 5 s (the pulse
// is at 4-6 s) to keep the suite fast.
std::vector<Case> ArmCases() {
  const char* plant = "configs/plants/two_link_table1.yaml";
  std::vector<Case> cases = {
      FromFile("sinusoid", plant, "configs/scenarios/section6_sinusoid.yaml", 5.0),
      FromFile("step_impulse", plant, "configs/scenarios/section6_step_impulse.yaml", 5.0)};
  Case encoders = cases.front();
  encoders.name = "sinusoid/encoders";
  encoders.scenario.noise.velocity_source = simulation::MeasurementNoise::VelocitySource::kDifference;
  cases.push_back(encoders);
  return cases;
}

struct ReplayCount {
  long samples = 0;
  long bitwise_equal = 0;
  long saturated = 0;  // samples with the load or the motor output at its limit
};

// Replays the trace through the C step; every torque must match to 1e-9 relative.
ReplayCount Replay(const CController& c, const simulation::Trace& trace, bool difference,
                   const std::string& label) {
  const int n = c.joints;
  CStepper stepper(c, difference);
  Inputs in(n);
  std::vector<double> tau(n);
  ReplayCount count;
  long reported = 0;
  for (std::size_t k = 0; k < trace.time.size(); ++k) {
    for (int j = 0; j < n; ++j) {
      const simulation::SubsystemTrace& load = trace.subsystems[2 * j];
      const simulation::SubsystemTrace& motor = trace.subsystems[2 * j + 1];
      in.q_load[j] = load.q[k];
      in.q_motor[j] = motor.q[k];
      in.q_load_dot[j] = load.q_dot[k];
      in.q_motor_dot[j] = motor.q_dot[k];
      in.ref[j] = load.ref[k];
      in.ref_dot[j] = load.ref_dot[k];
      in.ref_ddot[j] = load.ref_ddot[k];
    }
    stepper.Step(in, tau.data());
    for (int j = 0; j < n; ++j) {
      const simulation::SubsystemTrace& motor = trace.subsystems[2 * j + 1];
      const double expected = motor.tau[k];
      ++count.samples;
      if (tau[j] == expected) ++count.bitwise_equal;
      if (motor.saturated[k] != 0 || trace.subsystems[2 * j].saturated[k] != 0) ++count.saturated;
      if (!(std::abs(tau[j] - expected) <= 1e-9 * std::abs(expected)) && reported++ < 5) {
        ADD_FAILURE() << label << ": t = " << trace.time[k] << " s, " << motor.name << ": C "
                      << tau[j] << " N m, C++ " << expected << " N m";
      }
    }
  }
  EXPECT_EQ(reported, 0) << label << ": " << reported << " torques differ";
  return count;
}

void ReplayAll(const CController& c, const io::GainsFile& gains, const std::vector<Case>& cases,
               bool expect_saturation) {
  ASSERT_EQ(c.joints, gains.controller.num_joints());
  ASSERT_EQ(c.sample_time, *gains.controller.sample_time);
  long saturated = 0;
  for (const Case& k : cases) {
    // The shipped gains run every shipped scenario to its end: the comparison covers the
    // whole run, not the prefix before a divergence.
    const simulation::SimulationResult r = SimulateSampled(k, gains);
    ASSERT_GT(r.trace.time.size(), 1000u) << k.name << ": " << r.message;
    EXPECT_EQ(r.status, simulation::SimulationStatus::kOk) << k.name << ": " << r.message;
    const ReplayCount count = Replay(c, r.trace, DifferenceVelocities(k.scenario), k.name);
    saturated += count.saturated;
    std::printf("%-44s %-8s %7ld torques, %7ld bitwise equal, %5ld at the limit\n", k.name.c_str(),
                simulation::StatusName(r.status), count.samples, count.bitwise_equal,
                count.saturated);
  }
  // The comparison covers the limit and conditional integration, not only the free law.
  if (expect_saturation) {
    EXPECT_GT(saturated, 0);
  }
}

TEST(CControllerReplayTest, RigGainsGiveTheSimulatorsTorquesOnEveryShippedRigScenario) {
  const io::GainsFile gains = io::LoadGainsFile(Source("configs/gains/rig_tuned.yaml"));
  ReplayAll(kRig, gains, RigCases(), /*expect_saturation=*/true);
}

TEST(CControllerReplayTest, TwoJointGainsGiveTheSimulatorsTorques) {
  const io::GainsFile gains = io::LoadGainsFile(Source("configs/gains/two_link_table2_sampled.yaml"));
  ReplayAll(kArm, gains, ArmCases(), /*expect_saturation=*/true);
}

// The C step closes the loop: the plant is held at its torques, and the run's metrics are
// those of `simulate --mode sampled` with the C++ controller.
void ExpectSameMetrics(const CController& c, const io::GainsFile& gains, const Case& k) {
  const simulation::SimulationResult reference = SimulateSampled(k, gains);
  CStepper stepper(c, DifferenceVelocities(k.scenario));
  Inputs in(c.joints);
  simulation::SimulationOptions with_c;
  with_c.external_motor_torque = [&](double, const models::FlexibleJointState<double>& measured,
                                     const controllers::LoadReference<double>& ref,
                                     models::JointVector<double>* torque) {
    for (int j = 0; j < c.joints; ++j) {
      in.q_load[j] = measured.q[j];
      in.q_motor[j] = measured.motor[j];
      in.q_load_dot[j] = measured.q_dot[j];
      in.q_motor_dot[j] = measured.motor_dot[j];
      in.ref[j] = ref.ref[j];
      in.ref_dot[j] = ref.ref_dot[j];
      in.ref_ddot[j] = ref.ref_ddot[j];
    }
    stepper.Step(in, torque->data());
  };
  const simulation::SimulationResult closed = SimulateSampled(k, gains, with_c);
  ASSERT_EQ(reference.status, simulation::SimulationStatus::kOk) << k.name;
  ASSERT_EQ(closed.status, simulation::SimulationStatus::kOk) << k.name << ": " << closed.message;
  ASSERT_EQ(closed.trace.time.size(), reference.trace.time.size());
  metrics::MetricsOptions mo;
  mo.steady_state_start = k.scenario.steady_state_start;
  mo.estimation_steady_start = k.scenario.estimation_steady_start;
  const metrics::TraceMetrics a = metrics::ComputeTraceMetrics(reference.trace, mo, "nina", k.name, "ok");
  const metrics::TraceMetrics b = metrics::ComputeTraceMetrics(closed.trace, mo, "nina", k.name, "ok");
  const auto near = [](double x, double y) { return std::abs(x - y) <= 1e-9 * std::abs(y) + 1e-300; };
  for (const auto& [name, m] : a.subsystems) {
    const metrics::SubsystemMetrics& n = b.subsystems.at(name);
    const std::pair<const char*, std::pair<double, double>> values[] = {
        {"ssp_lo", {n.ssp_deg.first, m.ssp_deg.first}}, {"ssp_hi", {n.ssp_deg.second, m.ssp_deg.second}},
        {"ctp", {n.ctp_s, m.ctp_s}}, {"rms_deg", {n.rms_deg, m.rms_deg}},
        {"max_abs_deg", {n.max_abs_deg, m.max_abs_deg}}, {"iae", {n.iae, m.iae}},
        {"ise", {n.ise, m.ise}}, {"itae", {n.itae, m.itae}}, {"peak_tau", {n.peak_tau, m.peak_tau}},
        {"tau_tv_per_s", {n.tau_tv_per_s, m.tau_tv_per_s}}, {"saturated_s", {n.saturated_s, m.saturated_s}},
        {"sse_lo", {n.sse.first, m.sse.first}}, {"sse_hi", {n.sse.second, m.sse.second}}};
    for (const auto& [what, v] : values) {
      EXPECT_TRUE(near(v.first, v.second) || v.first == v.second)
          << k.name << " " << name << "." << what << ": C loop " << v.first << ", C++ loop " << v.second;
    }
  }
  // And the trajectory itself.
  for (std::size_t i = 0; i < reference.trace.subsystems.size(); ++i) {
    const simulation::SubsystemTrace& x = reference.trace.subsystems[i];
    const simulation::SubsystemTrace& y = closed.trace.subsystems[i];
    for (std::size_t s = 0; s < x.q.size(); s += 97) {
      ASSERT_TRUE(near(y.q[s], x.q[s]) || y.q[s] == x.q[s]) << k.name << " " << x.name << " t = " << reference.trace.time[s];
    }
  }
}

TEST(CControllerClosedLoopTest, CStepInTheLoopReproducesTheSampledMetrics) {
  const io::GainsFile rig = io::LoadGainsFile(Source("configs/gains/rig_tuned.yaml"));
  ExpectSameMetrics(kRig, rig, FromFile("swing_2kg", "configs/plants/rig_2kg.yaml",
                                        "configs/scenarios/section7_ramp_swing.yaml"));
  ExpectSameMetrics(kRig, rig, FromFile("swing_4kg", "configs/plants/rig_4kg.yaml",
                                        "configs/scenarios/section7_ramp_swing.yaml"));
  ExpectSameMetrics(kRig, rig, FromFile("swing_2kg_encoders", "configs/plants/rig_2kg.yaml",
                                        "configs/scenarios/section7_ramp_swing_encoders.yaml"));
  const io::GainsFile arm = io::LoadGainsFile(Source("configs/gains/two_link_table2_sampled.yaml"));
  ExpectSameMetrics(kArm, arm, ArmCases()[1]);
}

}  // namespace
}  // namespace ninatune::tuners
