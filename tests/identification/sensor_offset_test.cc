// The load encoder's zero offset as an identified sensor parameter:
// `q_load_offset` in the spec's parameter table, in the equation error (as the constant spring
// torque k_s q_load_offset), in the output error (measured q_load = state + offset), in the
// validation simulation, and in the plant file as plant.identification.sensor_offsets.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "identification/equation_error.h"
#include "identification/experiment_log.h"
#include "identification/experiment_spec.h"
#include "identification/identify.h"
#include "identification/preprocessing.h"
#include "identification/synthetic_log.h"
#include "src/io/plant_file.h"
#include "src/io/yaml_reader.h"
#include "tests/io/io_test_util.h"

namespace ninatune::identification {
namespace {

constexpr double kOffset = 0.0012;  // rad, the synthetic defect

std::string TruthPath() {
  return std::string(NINATUNE_SOURCE_DIR) + "/configs/identification/rig_2kg_truth.yaml";
}

models::FlexibleJointRig<double> Truth() {
  return std::get<models::FlexibleJointRig<double>>(io::LoadPlantFile(TruthPath()).model);
}

// The defect generator's sensors (16/12-bit encoders, no torque sensor) with the offset.
enum class Signal { kMultisine, kChirp };

ExcitationSpec Defects(double duration, Signal signal, double q_load_delay) {
  ExcitationSpec e;
  e.duration = duration;
  e.chirp = signal == Signal::kChirp;
  if (e.chirp) e.f_max = 12.0;
  e.load_encoder_counts = 65536;
  e.motor_encoder_counts = 4096;
  e.torque_sensor = false;
  e.q_load_offset = kOffset;
  e.q_load_delay = q_load_delay;
  return e;
}

const ParameterEstimate& Find(const std::vector<ParameterEstimate>& p, const std::string& name) {
  const auto it = std::find_if(p.begin(), p.end(), [&](const ParameterEstimate& e) { return e.name == name; });
  EXPECT_NE(it, p.end()) << name;
  return *it;
}

TEST(SensorOffsetContractTest, TheSpecNamesTheLoadEncoderOffsetWithEitherSign) {
  const std::vector<std::string> names = ParameterNames(ModelKind::kRig);
  ASSERT_EQ(names.size(), 11u);
  EXPECT_EQ(names[8], "tau_sensor_offset");  // the old order is kept (plant covariance)
  EXPECT_EQ(names[9], "q_load_offset");
  EXPECT_EQ(RequiredSign(ModelKind::kRig, GravitySign::kNonNegative, "q_load_offset"), ParameterSign::kAny);
  const ExperimentSpec spec = ParseExperimentSpec(
      "identification:\n  parameters: {q_load_offset: {initial: -0.002, lower: -0.01, upper: 0.01}}\n",
      "spec.yaml");
  EXPECT_EQ(*spec.parameters.at("q_load_offset").initial, -0.002);
}

// Before the offset was a parameter the equation error had no constant torque: a 1.2 mrad
// zero offset is a constant spring torque k_s x 1.2e-3 = 1.0 N m that the link row cannot
// explain. Now the regression has the column and gives the offset.
TEST(SensorOffsetEquationErrorTest, RecoversTheOffsetFromTheConstantSpringTorque) {
  const ExperimentLog log = ParseExperimentLog(SynthesizeRigLog(Truth(), Defects(10.0, Signal::kMultisine, 0.0), 3),
                                               "offset.csv", ModelKind::kRig, ExperimentSpec{});
  const KnownConstants constants = ResolveConstants(ModelKind::kRig, {log}, ExperimentSpec{}, 50.0);
  const PreprocessedLog f = Preprocess(log, ModelKind::kRig, PreprocessingSpec{}, constants);
  const EquationErrorResult ee = FitEquationError({f}, ModelKind::kRig, constants, TorqueSensorRows::kUse, {}, GravitySign::kNonNegative);
  ASSERT_TRUE(ee.estimated[9]);
  EXPECT_NEAR(ee.values[9], kOffset, 0.1 * kOffset);
  // Fixed: exactly the given value, folded into the deflection.
  const EquationErrorResult fixed =
      FitEquationError({f}, ModelKind::kRig, constants, TorqueSensorRows::kUse, {{"q_load_offset", kOffset}},
                       GravitySign::kNonNegative);
  EXPECT_FALSE(fixed.estimated[9]);
  EXPECT_EQ(fixed.values[9], kOffset);
  EXPECT_NEAR(fixed.values[3] / Truth().parameters().k_s, 1.0, 0.05);
}

// The synthetic defect log (load encoder 2.7 ms late, zero offset 1.2 mrad, no
// torque sensor) with default settings: the delay is found within 0.2 ms, the offset within
// 2 %, and the done-when recoveries hold. (Before the offset was a parameter, the 20 s log of
// reports/identification_defects gave J_load +9 %, k_s +12 % and a q_load delay of 1.55 ms.)
// Its interval is not asserted: the residual delay error (+0.1 ms) is a model mismatch that
// the white-residual covariance does not see (0.9e-6 rad of 1.2e-3, sigma 0.7e-6).
TEST(SensorOffsetIdentifyTest, DefaultSettingsRecoverTheOffsetOnTheDefectLog) {
  const io::testing::ScratchDir dir;
  IdentifyOptions options;
  options.logs = {dir.Write("defect_est.csv", SynthesizeRigLog(Truth(), Defects(10.0, Signal::kMultisine, 0.0027), 3))};
  options.validation_logs = {dir.Write("defect_val.csv", SynthesizeRigLog(Truth(), Defects(10.0, Signal::kChirp, 0.0027), 4))};
  const IdentifyResult r = Identify(options);
  ASSERT_TRUE(r.faults.empty()) << FormatFaults(r.faults);
  ASSERT_FALSE(r.delays.empty());
  EXPECT_NEAR(r.delays[0].seconds, 0.0027, 2e-4) << r.delays[0].channel;
  const ParameterEstimate& off = Find(r.parameters, "q_load_offset");
  EXPECT_FALSE(off.fixed);
  EXPECT_TRUE(off.identifiable);
  EXPECT_NEAR(off.value, kOffset, 0.02 * kOffset);
  const models::RigParameters<double> truth = Truth().parameters();
  EXPECT_NEAR(Find(r.parameters, "J_load").value / truth.J_load, 1.0, 0.02);
  EXPECT_NEAR(Find(r.parameters, "g_load").value / truth.g_load, 1.0, 0.02);
  EXPECT_NEAR(Find(r.parameters, "k_s").value / truth.k_s, 1.0, 0.02);
  EXPECT_NEAR(Find(r.parameters, "J_motor").value / truth.J_motor, 1.0, 0.03);
  EXPECT_NEAR(Find(r.parameters, "k_d").value / truth.k_d, 1.0, 0.10);
  for (const ChannelValidation& c : r.validation.at(0).channels) EXPECT_GE(c.fit_percent, 95.0) << c.name;
}

// With the offset the only defect, every free parameter's 95 % interval covers its truth
// (before, the unmodelled 1 N m constant spring torque pulled g_load and the link states).
TEST(SensorOffsetIdentifyTest, IntervalsCoverTheTruthWhenTheOffsetIsTheOnlyDefect) {
  const io::testing::ScratchDir dir;
  IdentifyOptions options;
  options.logs = {dir.Write("offset_est.csv", SynthesizeRigLog(Truth(), Defects(10.0, Signal::kMultisine, 0.0), 3))};
  const IdentifyResult r = Identify(options);
  ASSERT_TRUE(r.faults.empty()) << FormatFaults(r.faults);
  const models::RigParameters<double> t = Truth().parameters();
  const std::map<std::string, double> truth = {
      {"J_load", t.J_load}, {"b_load", t.b_load},   {"g_load", t.g_load},
      {"k_s", t.k_s},       {"k_d", t.k_d},         {"J_motor", t.J_motor},
      {"b_motor", t.b_motor}, {"tau_c_motor", t.tau_c_motor}, {"q_load_offset", kOffset}};
  for (const auto& [name, value] : truth) {
    const ParameterEstimate& e = Find(r.parameters, name);
    EXPECT_TRUE(e.identifiable) << name;
    EXPECT_LE(e.lower95, value) << name << " " << e.value;
    EXPECT_GE(e.upper95, value) << name << " " << e.value;
  }
}

// The plant file contract: plant.identification.sensor_offsets {q_load (rad), tau_load (N m)}
// with their sigma and whether each was estimated, written through WritePlantFile and read
// back by LoadPlantFile (what simulate and tune load); a fixed offset is exactly the spec's.
TEST(SensorOffsetPlantFileTest, OffsetsAreWrittenAndReadBack) {
  const io::testing::ScratchDir dir;
  IdentifyOptions options;
  options.logs = {dir.Write("plant_est.csv", SynthesizeRigLog(Truth(), Defects(4.0, Signal::kMultisine, 0.0), 5))};
  options.output_error = false;
  options.spec_path = dir.Write("fixed.yaml",
                                "identification:\n  parameters: {q_load_offset: {initial: 0.0012, fixed: true}}\n");
  const IdentifyResult r = Identify(options);
  ASSERT_TRUE(r.faults.empty()) << FormatFaults(r.faults);
  EXPECT_EQ(Find(r.parameters, "q_load_offset").value, kOffset);
  const std::string path = dir.Write("plant.yaml", "");
  io::WritePlantFile(path, r.plant);
  const io::PlantFile back = io::LoadPlantFile(path);
  const io::YamlNode doc = io::YamlNode::Parse(back.identification_yaml, path);
  const io::YamlNode offsets = doc.Get("sensor_offsets");
  EXPECT_EQ(offsets.Get("q_load").AsDouble(), kOffset);
  EXPECT_TRUE(std::isfinite(offsets.Get("tau_load").AsDouble()));
  EXPECT_EQ(doc.Get("sensor_offsets_sigma").Get("q_load").AsDouble(), 0.0);
  EXPECT_FALSE(doc.Get("sensor_offsets_estimated").Get("q_load").AsBool());
  EXPECT_FALSE(doc.Get("sensor_offsets_estimated").Get("tau_load").AsBool());  // no sensor
  // An old plant file (no sensor_offsets) still loads.
  EXPECT_NO_THROW(io::LoadPlantFile(TruthPath()));
}

}  // namespace
}  // namespace ninatune::identification
