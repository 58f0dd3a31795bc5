// Channel delays: synth-log injects delays, encoder offsets and drops the torque
// sensor; identify estimates the delays by default (identification/alignment.h), undoes
// them before fitting and records them in the plant file.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "identification/alignment.h"
#include "identification/experiment_log.h"
#include "identification/identify.h"
#include "identification/preprocessing.h"
#include "identification/synthetic_log.h"
#include "src/io/plant_file.h"
#include "tests/io/io_test_util.h"

namespace ninatune::identification {
namespace {

// The 2 kg truth rig (configs/identification/rig_2kg_truth.yaml).
models::FlexibleJointRig<double> Truth() {
  return std::get<models::FlexibleJointRig<double>>(
      io::LoadPlantFile(std::string(NINATUNE_SOURCE_DIR) + "/configs/identification/rig_2kg_truth.yaml")
          .model);
}

enum class Signal { kMultisine, kChirp };

ExcitationSpec Defects(double duration, Signal signal) {
  ExcitationSpec e;
  e.duration = duration;
  e.chirp = signal == Signal::kChirp;
  if (e.chirp) e.f_max = 12.0;
  e.load_encoder_counts = 65536;
  e.motor_encoder_counts = 4096;
  e.torque_sensor = false;
  return e;
}

ExperimentLog Parse(const std::string& text) {
  return ParseExperimentLog(text, "log.csv", ModelKind::kRig, ExperimentSpec{});
}

TEST(AlignmentSynthLogTest, InjectsDelaysOffsetsAndDropsTheSensor) {
  ExcitationSpec e;
  e.duration = 4.0;
  const ExperimentLog plain = Parse(SynthesizeRigLog(Truth(), e, 1));
  e.q_load_delay = 0.002;  // two samples: a substep instant, so the angle is exact
  e.q_load_offset = 0.0012;
  e.tau_motor_delay = 0.003;
  e.torque_sensor = false;
  const ExperimentLog defect = Parse(SynthesizeRigLog(Truth(), e, 1));
  EXPECT_TRUE(plain.has("tau_load"));
  EXPECT_FALSE(defect.has("tau_load"));
  // The encoders do not feed back the load angle, so the motion is the same; the channels
  // are the plain ones, 2 and 3 samples late, plus the offset.
  for (std::size_t k = 3; k < plain.size(); k += 97) {
    EXPECT_NEAR(defect.at("q_load")[k], plain.at("q_load")[k - 2] + 0.0012, 1e-7) << k;
    EXPECT_EQ(defect.at("q_motor")[k], plain.at("q_motor")[k]) << k;
    EXPECT_EQ(defect.at("tau_motor")[k], plain.at("tau_motor")[k - 3]) << k;
  }
}

// A torque delay of a fraction of a period: the log holds each command ceil(d / h) periods
// late and the motor applies it ceil(d / h) h - d after it was computed, so the logged channel
// lags the applied torque by d. Before, the log of a 2.7 ms delay was the 3 ms one byte for
// byte (the delay acted in whole periods only).
TEST(AlignmentSynthLogTest, AFractionalTorqueDelayDelaysTheLogAgainstTheAppliedTorque) {
  ExcitationSpec e;
  e.duration = 3.0;
  e.tau_motor_delay = 0.003;
  const ExperimentLog whole = Parse(SynthesizeRigLog(Truth(), e, 1));
  e.tau_motor_delay = 0.0027;
  const ExperimentLog fraction = Parse(SynthesizeRigLog(Truth(), e, 1));
  double motion = 0.0;
  for (std::size_t k = 0; k < whole.size(); ++k) {
    motion = std::max(motion, std::abs(fraction.at("q_motor")[k] - whole.at("q_motor")[k]));
  }
  EXPECT_GT(motion, 1e-4);  // the 0.3 ms latency of the applied torque moves the motor
}

// The unmodelled effects of synth-log: off, the log is the plain one byte for byte (the
// phases come from their own random stream); the load-encoder ripple changes only q_load
// (the controller runs on q_motor) by at most its amplitude plus a quantum; cogging and link
// Coulomb friction change the motion; the keys are checked at their line.
TEST(AlignmentSynthLogTest, InjectsUnmodelledEffects) {
  ExcitationSpec e;
  e.duration = 3.0;
  e.load_encoder_counts = 65536;
  const std::string plain_text = SynthesizeRigLog(Truth(), e, 1);
  ExcitationSpec zero = e;
  zero.cogging_periods = 48;
  EXPECT_EQ(SynthesizeRigLog(Truth(), zero, 1), plain_text);
  const ExperimentLog plain = Parse(plain_text);
  ExcitationSpec ripple = e;
  ripple.q_load_ripple = 5e-5;
  const ExperimentLog rippled = Parse(SynthesizeRigLog(Truth(), ripple, 1));
  const double quantum = 2.0 * M_PI / 65536;
  double largest = 0.0;
  for (std::size_t k = 0; k < plain.size(); ++k) {
    EXPECT_EQ(rippled.at("q_motor")[k], plain.at("q_motor")[k]) << k;
    largest = std::max(largest, std::abs(rippled.at("q_load")[k] - plain.at("q_load")[k]));
  }
  EXPECT_GT(largest, 0.0);
  EXPECT_LE(largest, 5e-5 + quantum + 1e-12);
  for (const auto& [amplitude, coulomb] : {std::pair{0.002, 0.0}, std::pair{0.0, 0.05}}) {
    ExcitationSpec u = e;
    u.cogging_amplitude = amplitude;
    u.load_coulomb = coulomb;
    const ExperimentLog moved = Parse(SynthesizeRigLog(Truth(), u, 1));
    double motor = 0.0;
    for (std::size_t k = 0; k < plain.size(); ++k) {
      motor = std::max(motor, std::abs(moved.at("q_motor")[k] - plain.at("q_motor")[k]));
    }
    EXPECT_GT(motor, 0.0) << amplitude << " " << coulomb;
  }
  const ExcitationSpec parsed = ParseExcitationSpec(
      "excitation:\n  unmodelled: {load_coulomb: 0.02, cogging_amplitude: 0.001, cogging_periods: 48,\n"
      "               q_load_ripple: 2.0e-5, q_load_ripple_periods: 512}\n", "e.yaml");
  EXPECT_EQ(parsed.load_coulomb, 0.02);
  EXPECT_EQ(parsed.cogging_amplitude, 0.001);
  EXPECT_EQ(parsed.cogging_periods, 48);
  EXPECT_EQ(parsed.q_load_ripple, 2.0e-5);
  EXPECT_EQ(parsed.q_load_ripple_periods, 512);
  EXPECT_TRUE(io::testing::ThrowsInputError(
      [] { ParseExcitationSpec("excitation:\n  unmodelled: {stribeck: 1}\n", "e.yaml"); }, "e.yaml", 2,
      "excitation.unmodelled.stribeck", "allowed keys here: load_coulomb"));
  EXPECT_TRUE(io::testing::ThrowsInputError(
      [] { ParseExcitationSpec("excitation:\n  unmodelled: {load_coulomb: -1}\n", "e.yaml"); }, "e.yaml", 2,
      "excitation.unmodelled.load_coulomb", ">= 0"));
}

// Sub-sample delays on 10 s logs with the sensor defects (no torque sensor, 16/12-bit
// encoders), within the 0.2 ms required. Before, the torque delay came out 0.28 ms late on
// every log: the equation error's Coulomb column was tanh of the filtered velocity, not the
// filtered tanh the filtered torque holds (preprocessing.h); and synth-log's 2.7 ms torque
// delay was 3 ms (whole periods), so no estimate could have found 2.7.
TEST(AlignmentTest, EstimatesSubSampleTorqueAndEncoderDelays) {
  struct Case {
    double q_load, tau_motor;
  };
  for (const Case c : {Case{0.0, 0.0027}, Case{0.001, 0.0013}}) {
    ExcitationSpec e = Defects(10.0, Signal::kMultisine);
    e.q_load_delay = c.q_load;
    e.tau_motor_delay = c.tau_motor;
    const std::vector<ExperimentLog> logs = {Parse(SynthesizeRigLog(Truth(), e, 3))};
    const KnownConstants constants = ResolveConstants(ModelKind::kRig, logs, ExperimentSpec{}, std::nullopt);
    PreprocessingSpec pre;
    pre.cutoff_hz = Preprocess(logs.front(), ModelKind::kRig, pre, constants).cutoff_hz;
    const std::vector<ChannelDelay> d = EstimateDelays(ModelKind::kRig, logs, constants, pre, {}, GravitySign::kNonNegative);
    ASSERT_EQ(d.size(), 2u);
    EXPECT_EQ(d[0].channel, "q_load");
    EXPECT_NEAR(d[0].estimated, c.q_load, 2e-4) << c.tau_motor;
    EXPECT_EQ(d[1].channel, "tau_motor");
    EXPECT_NEAR(d[1].estimated, c.tau_motor, 2e-4) << c.tau_motor;
    EXPECT_TRUE(d[1].applied);
  }
}

TEST(AlignmentTest, AdvanceUndoesAWholeSampleDelayExactly) {
  ExperimentLog log;
  log.sample_time = 1e-3;
  std::vector<double> t(100), q(100);
  for (int i = 0; i < 100; ++i) t[i] = i * 1e-3, q[i] = std::sin(0.05 * i);
  log.signals = {{"t", t}, {"q_load", q}};
  const ExperimentLog out = AdvanceChannels(log, {ChannelDelay{"q_load", 0.003, 0.0, "spec", 0.003, true, false, ""}});
  for (int i = 0; i < 97; ++i) EXPECT_DOUBLE_EQ(out.at("q_load")[i], q[i + 3]);
  EXPECT_DOUBLE_EQ(out.at("q_load")[99], q[99]);  // the end is held
}

// The acceptance case: a log with the link encoder 2.7 ms late and no torque sensor;
// default settings find the delay within 0.2 ms and recover J_load, g_load, k_s within 2 %,
// J_motor within 3 %, k_d within 10 %, with a free-run fit >= 95 % on a held-out chirp log
// with the same defect. (b_load is not asserted: a q_load delay d and b_load trade at
// k_s d = b_load, see reports/identification_defects/README.md.)
TEST(AlignmentIdentifyTest, DefaultSettingsFindTheLoadEncoderDelay) {
  const io::testing::ScratchDir dir;
  ExcitationSpec e = Defects(10.0, Signal::kMultisine);
  e.q_load_delay = 0.0027;
  ExcitationSpec v = Defects(10.0, Signal::kChirp);
  v.q_load_delay = 0.0027;
  IdentifyOptions options;
  options.logs = {dir.Write("delay_est.csv", SynthesizeRigLog(Truth(), e, 3))};
  options.validation_logs = {dir.Write("delay_val.csv", SynthesizeRigLog(Truth(), v, 4))};
  const IdentifyResult r = Identify(options);
  ASSERT_TRUE(r.faults.empty()) << FormatFaults(r.faults);
  ASSERT_EQ(r.delays.size(), 2u);
  EXPECT_EQ(r.delays[0].channel, "q_load");
  EXPECT_EQ(r.delays[0].origin, "estimated");
  EXPECT_NEAR(r.delays[0].seconds, 0.0027, 2e-4);
  EXPECT_NEAR(r.delays[1].estimated, 0.0, 5e-4) << "tau_motor";  // below half a sample: 0
  EXPECT_EQ(r.delays[1].seconds, 0.0) << "tau_motor";
  const models::RigParameters<double> truth = Truth().parameters();
  EXPECT_NEAR(r.parameters[0].value / truth.J_load, 1.0, 0.02);
  EXPECT_NEAR(r.parameters[2].value / truth.g_load, 1.0, 0.02);
  EXPECT_NEAR(r.parameters[3].value / truth.k_s, 1.0, 0.02);
  EXPECT_NEAR(r.parameters[4].value / truth.k_d, 1.0, 0.10);
  EXPECT_NEAR(r.parameters[5].value / truth.J_motor, 1.0, 0.03);
  for (const ChannelValidation& c : r.validation.at(0).channels) EXPECT_GE(c.fit_percent, 95.0) << c.name;
  EXPECT_NE(r.plant.identification_yaml.find("channel_delays: {q_load: "), std::string::npos);
  EXPECT_NE(r.plant.identification_yaml.find("alignment: estimated"), std::string::npos);
}

TEST(AlignmentIdentifyTest, OffAndGivenDelaysAreUsedAsSaid) {
  const io::testing::ScratchDir dir;
  ExcitationSpec e = Defects(4.0, Signal::kMultisine);
  e.q_load_delay = 0.0027;
  IdentifyOptions options;
  options.logs = {dir.Write("delay_given.csv", SynthesizeRigLog(Truth(), e, 5))};
  options.output_error = false;
  options.spec_path = dir.Write("given.yaml", "identification:\n  alignment: {q_load: 0.0027}\n");
  IdentifyResult r = Identify(options);
  ASSERT_EQ(r.delays.size(), 2u);
  EXPECT_EQ(r.delays[0].seconds, 0.0027);
  EXPECT_EQ(r.delays[0].origin, "spec");
  EXPECT_EQ(r.delays[1].seconds, 0.0);
  options.spec_path = dir.Write("off.yaml", "identification:\n  alignment: off\n");
  r = Identify(options);
  ASSERT_EQ(r.delays.size(), 2u);
  EXPECT_EQ(r.delays[0].seconds, 0.0);
  EXPECT_EQ(r.delays[0].origin, "off");
}

}  // namespace
}  // namespace ninatune::identification
