// The rig's constant link torque tau_load_bias (the KUKA axes): the spec switch
// `load_bias: off | estimate` (default off: held at exactly 0), the parameter in the
// equation error (a constant column of the link rows), in the output error and the
// validation simulation (a link-side disturbance -tau_load_bias), and in the plant file
// (plant.identification.load_bias). The synthetic log carries the constant torque through
// synth-log's `unmodelled: {load_bias}`.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "identification/experiment_spec.h"
#include "identification/identify.h"
#include "identification/synthetic_log.h"
#include "tests/identification/estimate_lookup.h"
#include "src/core/input_error.h"
#include "src/io/plant_file.h"
#include "src/io/yaml_reader.h"
#include "tests/io/io_test_util.h"

namespace ninatune::identification {
namespace {

constexpr double kBias = 2.0;  // N m at the link, against g_load = 16.5 N m

models::FlexibleJointRig<double> Truth() {
  return std::get<models::FlexibleJointRig<double>>(
      io::LoadPlantFile(std::string(NINATUNE_SOURCE_DIR) + "/configs/identification/rig_2kg_truth.yaml").model);
}

// 16/12-bit encoders, no torque sensor (as the KUKA logs), the constant link torque.
std::string BiasedLog(double duration, std::uint64_t seed) {
  ExcitationSpec e;
  e.duration = duration;
  e.load_encoder_counts = 65536;
  e.motor_encoder_counts = 4096;
  e.torque_sensor = false;
  e.load_bias = kBias;
  return SynthesizeRigLog(Truth(), e, seed);
}

TEST(LoadBiasSpecTest, OffHoldsItAtZeroAndEstimateFreesIt) {
  ExperimentSpec off = ParseExperimentSpec("identification:\n  model: rig\n", "off.yaml");
  EXPECT_EQ(off.load_bias, LoadBias::kOff);
  HoldSwitchedOffParameters(ModelKind::kRig, &off);
  ASSERT_EQ(off.parameters.count("tau_load_bias"), 1u);
  EXPECT_TRUE(off.parameters.at("tau_load_bias").fixed);
  EXPECT_EQ(*off.parameters.at("tau_load_bias").initial, 0.0);

  ExperimentSpec on = ParseExperimentSpec("identification:\n  model: rig\n  load_bias: estimate\n", "on.yaml");
  EXPECT_EQ(on.load_bias, LoadBias::kEstimate);
  HoldSwitchedOffParameters(ModelKind::kRig, &on);
  EXPECT_EQ(on.parameters.count("tau_load_bias"), 0u);
  EXPECT_EQ(RequiredSign(ModelKind::kRig, GravitySign::kNonNegative, "tau_load_bias"), ParameterSign::kAny);
  EXPECT_EQ(ParameterNames(ModelKind::kRig).back(), "tau_load_bias");
}

TEST(LoadBiasSpecTest, BadSwitchesNameTheKey) {
  auto message = [](const std::string& text) {
    try {
      ParseExperimentSpec(text, "bad.yaml");
    } catch (const core::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string held = message("identification:\n  parameters: {tau_load_bias: {initial: 1}}\n");
  EXPECT_NE(held.find("load_bias: estimate"), std::string::npos) << held;
  const std::string rigid = message("identification:\n  model: rigid_axis\n  load_bias: estimate\n");
  EXPECT_NE(rigid.find("rig model only"), std::string::npos) << rigid;
  const std::string value = message("identification:\n  load_bias: yes\n");
  EXPECT_NE(value.find("load_bias"), std::string::npos) << value;
}

// A constant link torque of 2 N m that the default model has no term for biases g_load (it
// takes the constant as part of g_load sin q around the set point of 0.6 rad); with
// `load_bias: estimate` the fit recovers the done-when figures and the torque.
TEST(LoadBiasIdentifyTest, RecoversAConstantLinkTorqueThatTheDefaultModelCannotTake) {
  const io::testing::ScratchDir dir;
  const std::string log = dir.Write("bias.csv", BiasedLog(10.0, 11));
  IdentifyOptions without;
  without.logs = {log};
  const IdentifyResult r0 = Identify(without);
  const models::RigParameters<double> t = Truth().parameters();
  // Measured (seed 11): g_load +21 %, J_load +9.5 %, k_s +7 %, b_load and k_d driven to 0
  // (a not_physical fault).
  EXPECT_GT(std::abs(RelativeError(r0, "g_load", t.g_load)), 0.10);
  EXPECT_GT(std::abs(RelativeError(r0, "J_load", t.J_load)), 0.02);
  EXPECT_FALSE(r0.faults.empty());

  IdentifyOptions with = without;
  with.spec_path = dir.Write("estimate.yaml", "identification:\n  load_bias: estimate\n");
  const IdentifyResult r = Identify(with);
  ASSERT_TRUE(r.faults.empty()) << FormatFaults(r.faults);
  EXPECT_NEAR(RelativeError(r, "J_load", t.J_load), 0.0, 0.02);
  EXPECT_NEAR(RelativeError(r, "g_load", t.g_load), 0.0, 0.02);
  EXPECT_NEAR(RelativeError(r, "k_s", t.k_s), 0.0, 0.02);
  EXPECT_NEAR(RelativeError(r, "J_motor", t.J_motor), 0.0, 0.03);
  EXPECT_NEAR(RelativeError(r, "k_d", t.k_d), 0.0, 0.10);
  const ParameterEstimate& bias = FindEstimate(r.parameters, "tau_load_bias");
  EXPECT_NEAR(bias.value, kBias, 0.02 * kBias);
  EXPECT_LE(bias.lower95, kBias);
  EXPECT_GE(bias.upper95, kBias);
  ASSERT_FALSE(r.validation.empty() && r.estimation_fit.empty());
  for (const ChannelValidation& c : r.estimation_fit.front().channels) {
    if (c.name != "tau_load") {
      EXPECT_GE(c.fit_percent, 95.0) << c.name;
    }
  }
  // The plant file records it.
  const io::YamlNode doc = io::YamlNode::Parse(r.plant.identification_yaml, "plant");
  EXPECT_NEAR(doc.Get("load_bias").Get("value").AsDouble(), bias.value, 1e-9 * std::abs(kBias));
  EXPECT_TRUE(doc.Get("load_bias").Get("estimated").AsBool());
}

// Default (`load_bias: off`): exactly 0 and fixed, whatever the data.
TEST(LoadBiasIdentifyTest, OffIsExactlyZero) {
  const io::testing::ScratchDir dir;
  IdentifyOptions options;
  options.logs = {dir.Write("off.csv", BiasedLog(3.0, 12))};
  options.output_error = false;
  const IdentifyResult r = Identify(options);
  const ParameterEstimate& bias = FindEstimate(r.parameters, "tau_load_bias");
  EXPECT_TRUE(bias.fixed);
  EXPECT_EQ(bias.value, 0.0);
}

}  // namespace
}  // namespace ninatune::identification
