// Degenerate but well-formed inputs to the identification steps: a spec that fixes every
// parameter, an excitation whose signal aliases at its sample time.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "identification/identify.h"
#include "identification/synthetic_log.h"
#include "tests/io/io_test_util.h"
#include "tests/identification/truth_rig.h"

namespace ninatune::identification {
namespace {

constexpr const char* kEveryParameterFixed =
    "    J_load: {initial: 1.25, fixed: true}\n    b_load: {initial: 0.08, fixed: true}\n"
    "    g_load: {initial: 16.5, fixed: true}\n    k_s: {initial: 850, fixed: true}\n"
    "    k_d: {initial: 1.8, fixed: true}\n    J_motor: {initial: 5.2e-4, fixed: true}\n"
    "    b_motor: {initial: 3e-4, fixed: true}\n    tau_c_motor: {initial: 0.012, fixed: true}\n"
    "    tau_sensor_offset: {initial: 0.15, fixed: true}\n"
    "    q_load_offset: {initial: 0, fixed: true}\n";

enum class TorqueSensor { kLogged, kAbsent };

std::string TruthLog(const io::testing::ScratchDir& dir,
                     TorqueSensor sensor = TorqueSensor::kLogged) {
  ExcitationSpec e;
  e.torque_sensor = sensor == TorqueSensor::kLogged;
  e.duration = 6.0;
  e.ramp_time = 1.0;
  e.substeps = 4;
  e.load_encoder_counts = 65536;
  e.motor_encoder_counts = 4096;
  e.torque_sensor_std = 0.05;
  e.torque_sensor_offset = 0.15;
  return dir.Write(sensor == TorqueSensor::kLogged ? "truth.csv" : "truth_no_sensor.csv",
                   SynthesizeRigLog(TruthRig(), e, 3));
}

// Every parameter fixed (a plant to check against a log): the equation error has no free
// column. It indexed the spectrum of an empty Gram matrix (SIGSEGV, first in the delay
// estimate that runs it); now the fixed values are its result.
TEST(DegenerateIdentificationTest, EveryParameterFixedGivesTheFixedValues) {
  const io::testing::ScratchDir dir;
  IdentifyOptions options;
  options.logs = {TruthLog(dir)};
  options.spec_path = dir.Write(
      "all_fixed.yaml",
      std::string("identification:\n  method: equation_error\n  parameters:\n") +
          kEveryParameterFixed);
  const IdentifyResult r = Identify(options);
  EXPECT_TRUE(r.faults.empty()) << FormatFaults(r.faults);
  const std::vector<double> fixed = {1.25, 0.08, 16.5, 850.0, 1.8, 5.2e-4,
                                     3e-4, 0.012, 0.15, 0.0,   0.0};
  ASSERT_EQ(r.parameters.size(), fixed.size());
  for (std::size_t j = 0; j < fixed.size(); ++j) {
    EXPECT_EQ(r.parameters[j].value, fixed[j]) << r.parameters[j].name;
    EXPECT_TRUE(r.parameters[j].fixed) << r.parameters[j].name;
  }
  EXPECT_TRUE(r.equation_error.rank_deficiencies.empty());
}

// The same spec under the output error (the default): nothing to fit. It crashed in the
// covariance of no free parameter; now exit 2 naming the key, before any work.
TEST(DegenerateIdentificationTest, EveryParameterFixedIsBadInputForTheOutputError) {
  const io::testing::ScratchDir dir;
  IdentifyOptions options;
  options.logs = {TruthLog(dir)};
  const std::string spec = dir.Write(
      "all_fixed_oe.yaml", std::string("identification:\n  parameters:\n") + kEveryParameterFixed);
  options.spec_path = spec;
  EXPECT_TRUE(io::testing::ThrowsInputError([&] { Identify(options); }, spec, 2,
                                            "identification.parameters",
                                            "the output error has nothing to fit"));
}

// A rig without a joint-torque sensor: the fit holds tau_sensor_offset itself, so a spec that
// fixes every other parameter leaves nothing to fit either. It passed the check above (which
// counted the spec's fixed parameters only) and crashed in the covariance step.
TEST(DegenerateIdentificationTest, EveryOtherParameterFixedWithoutTorqueSensorIsBadInput) {
  const io::testing::ScratchDir dir;
  std::string fixed = kEveryParameterFixed;
  const std::string offset_line = "    tau_sensor_offset: {initial: 0.15, fixed: true}\n";
  ASSERT_NE(fixed.find(offset_line), std::string::npos);
  fixed.erase(fixed.find(offset_line), offset_line.size());
  IdentifyOptions options;
  options.logs = {TruthLog(dir, TorqueSensor::kAbsent)};
  const std::string spec = dir.Write(
      "all_but_offset_fixed.yaml", std::string("identification:\n  parameters:\n") + fixed);
  options.spec_path = spec;
  EXPECT_TRUE(io::testing::ThrowsInputError([&] { Identify(options); }, spec, 2,
                                            "identification.parameters",
                                            "tau_sensor_offset is held"));
}

// An f_max at or above the Nyquist frequency of the sample time: named at f_max when the spec
// gives it, else at the sample time that makes the default 15 Hz alias. Before, a signal
// block without f_max failed "missing required key 'f_max'", and without a signal block the
// aliased excitation was simulated.
TEST(DegenerateExcitationTest, AnAliasedSignalIsNamedWhereItsFrequencyComesFrom) {
  EXPECT_TRUE(io::testing::ThrowsInputError(
      [] { ParseExcitationSpec("excitation:\n  sample_time: 0.04\n", "e.yaml"); }, "e.yaml", 2,
      "excitation.sample_time", "f_max (15 Hz, the default) below the Nyquist frequency 12.5 Hz"));
  EXPECT_TRUE(io::testing::ThrowsInputError(
      [] {
        ParseExcitationSpec("excitation:\n  sample_time: 0.04\n  signal: {type: chirp}\n", "e.yaml");
      },
      "e.yaml", 2, "excitation.sample_time", "the default"));
  EXPECT_TRUE(io::testing::ThrowsInputError(
      [] {
        ParseExcitationSpec("excitation:\n  signal: {type: chirp, f_min: 1, f_max: 500}\n", "e.yaml");
      },
      "e.yaml", 2, "excitation.signal.f_max", "f_max (500 Hz) below the Nyquist frequency 500 Hz"));
  EXPECT_EQ(ParseExcitationSpec("excitation:\n  sample_time: 0.02\n  signal: {type: chirp, f_max: 20}\n",
                                "e.yaml")
                .f_max,
            20.0);
}

// A log's `# coulomb_velocity:` line outside the accepted range is refused naming the log
// and the key, with the range (it reached the fit and was named only through its effect).
TEST(DegenerateIdentificationTest, AnExtremeCoulombVelocityInTheLogIsRefusedAtItsKey) {
  io::testing::ScratchDir dir;
  const std::string text = io::testing::ReadText(TruthLog(dir));
  const std::string line = "# coulomb_velocity: 0.05\n";
  ASSERT_NE(text.find(line), std::string::npos);
  for (const std::string value : {"1e-300", "1e300", "0", "nan"}) {
    std::string bad = text;
    bad.replace(bad.find(line), line.size(), "# coulomb_velocity: " + value + "\n");
    EXPECT_TRUE(io::testing::ThrowsInputError(
        [&] {
          const ExperimentLog log = ParseExperimentLog(bad, "cv.csv", ModelKind::kRig, {});
          ResolveConstants(ModelKind::kRig, {log}, {}, std::nullopt);
        },
        "cv.csv", 0, "coulomb_velocity", "in [1e-06, 1000]"))
        << value;
  }
}

// A log with many columns no signal maps to reads as the same log without them: the unmapped
// columns are checked but not kept, and the kept ones include every mapped signal.
TEST(DegenerateIdentificationTest, ManyUnmappedColumnsReadAsTheLogWithoutThem) {
  io::testing::ScratchDir dir;
  const std::string text = io::testing::ReadText(TruthLog(dir));
  const std::size_t header = text.find("t,q_load");
  ASSERT_NE(header, std::string::npos);
  std::string wide = text.substr(0, header);
  std::string extra_names, extra_cells;
  for (int k = 0; k < 500; ++k) extra_names += ",x" + std::to_string(k), extra_cells += ",0";
  for (std::size_t begin = header; begin < text.size();) {
    const std::size_t end = text.find('\n', begin);
    wide += text.substr(begin, end - begin) + (begin == header ? extra_names : extra_cells) + "\n";
    begin = end + 1;
  }
  const ExperimentLog narrow_log = ParseExperimentLog(text, "n.csv", ModelKind::kRig, {});
  const ExperimentLog wide_log = ParseExperimentLog(wide, "n.csv", ModelKind::kRig, {});
  EXPECT_EQ(wide_log.signals, narrow_log.signals);
  EXPECT_EQ(wide_log.metadata, narrow_log.metadata);
  EXPECT_EQ(wide_log.sample_time, narrow_log.sample_time);
}

}  // namespace
}  // namespace ninatune::identification
