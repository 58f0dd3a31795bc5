// The rig's `gravity_sign: non_negative | any` (identification/experiment_spec.h GravitySign):
// by default g_load >= 0 (the rig of DESIGN.md hangs at its encoder's zero) and fitted as
// log g_load; with `any` it takes either sign and is fitted linearly, as an offset (an arm
// axis whose gravity zero is not the encoder's: g_load = g cos q_h, below 0 when the link at
// q = 0 is above its pivot's horizontal; reports/kuka/README.md). The plant file takes g_load
// of either sign.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "identification/experiment_spec.h"
#include "identification/fit_gates.h"
#include "identification/identify.h"
#include "identification/synthetic_log.h"
#include "tests/identification/estimate_lookup.h"
#include "src/core/input_error.h"
#include "src/io/plant_file.h"
#include "src/io/yaml_reader.h"
#include "src/models/plant.h"
#include "tests/io/io_test_util.h"

namespace ninatune::identification {
namespace {

using io::testing::ThrowsInputError;

const ParameterInfo& GravityRow(GravitySign gravity) {
  const std::vector<ParameterInfo>& table = ParameterTable(ModelKind::kRig, gravity);
  const auto it = std::find_if(table.begin(), table.end(), [](const ParameterInfo& p) { return p.name == "g_load"; });
  EXPECT_NE(it, table.end());
  return *it;
}

TEST(GravitySignSpecTest, NonNegativeByDefaultAndAnyMakesGLoadAnOffset) {
  const ExperimentSpec base = ParseExperimentSpec("identification:\n  model: rig\n", "default.yaml");
  EXPECT_EQ(base.gravity_sign, GravitySign::kNonNegative);
  EXPECT_EQ(GravityRow(GravitySign::kNonNegative).sign, ParameterSign::kNonNegative);
  EXPECT_TRUE(GravityRow(GravitySign::kNonNegative).log_scaled);

  const ExperimentSpec any = ParseExperimentSpec(
      "identification:\n  gravity_sign: any\n  parameters: {g_load: {initial: -15, prior: {mean: -15, sigma: 5}}}\n",
      "any.yaml");
  EXPECT_EQ(any.gravity_sign, GravitySign::kAny);
  EXPECT_EQ(*any.parameters.at("g_load").initial, -15.0);
  const ParameterInfo& row = GravityRow(GravitySign::kAny);
  EXPECT_EQ(row.sign, ParameterSign::kAny);
  EXPECT_FALSE(row.log_scaled);
  EXPECT_EQ(row.start_floor, 0.0);
  EXPECT_EQ(RequiredSign(ModelKind::kRig, GravitySign::kAny, "g_load"), ParameterSign::kAny);
  // Every other row is the default table's.
  const std::vector<ParameterInfo>& a = ParameterTable(ModelKind::kRig, GravitySign::kAny);
  const std::vector<ParameterInfo>& d = ParameterTable(ModelKind::kRig, GravitySign::kNonNegative);
  ASSERT_EQ(a.size(), d.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].name, d[k].name);
    if (a[k].name == "g_load") continue;
    EXPECT_EQ(a[k].sign, d[k].sign) << a[k].name;
    EXPECT_EQ(a[k].log_scaled, d[k].log_scaled) << a[k].name;
    EXPECT_EQ(a[k].start_floor, d[k].start_floor) << a[k].name;
  }
}

TEST(GravitySignSpecTest, ALogNormalPriorNeedsAPositiveGLoad) {
  // A log-normal prior is for positive parameters; with `any` g_load is not one.
  EXPECT_TRUE(ThrowsInputError(
      [] {
        ParseExperimentSpec(
            "identification:\n  gravity_sign: any\n  parameters:\n    g_load: {prior: {median: 100, factor: 3}}\n",
            "any.yaml");
      },
      "any.yaml", 4, "identification.parameters.g_load.prior.median", "g_load may be 0 or negative"));
}

TEST(GravitySignPlantTest, APlantTakesGLoadOfEitherSignButFinite) {
  models::RigParameters<double> p;
  p.g_load = -16.5;
  EXPECT_TRUE(models::ValidityProblems(p).empty());
  p.g_load = std::nan("");
  ASSERT_EQ(models::ValidityProblems(p).size(), 1u);
  EXPECT_NE(models::ValidityProblems(p).front().find("g_load must be finite"), std::string::npos);
}

// The 2 kg rig with its gravity torque negated (a link above its pivot's horizontal at the
// encoder's zero, held by the spring: k_s 850 N m/rad against |g_load| 16.5 N m) and a
// constant link torque of 2 N m, logged as the KUKA axes are (16/12-bit encoders, no torque
// sensor).
models::FlexibleJointRig<double> InvertedTruth() {
  const auto rig = std::get<models::FlexibleJointRig<double>>(
      io::LoadPlantFile(std::string(NINATUNE_SOURCE_DIR) + "/configs/identification/rig_2kg_truth.yaml").model);
  models::RigParameters<double> p = rig.parameters();
  p.g_load = -p.g_load;
  return models::FlexibleJointRig<double>(p, rig.constants());
}

std::string InvertedLog(std::uint64_t seed) {
  ExcitationSpec e;
  e.duration = 10.0;
  e.load_encoder_counts = 65536;
  e.motor_encoder_counts = 4096;
  e.torque_sensor = false;
  e.load_bias = 2.0;
  return SynthesizeRigLog(InvertedTruth(), e, seed);
}

TEST(GravitySignIdentifyTest, RecoversANegativeGravityTorqueThatTheDefaultHoldsAtZero) {
  const io::testing::ScratchDir dir;
  const models::RigParameters<double> t = InvertedTruth().parameters();
  IdentifyOptions options;
  options.logs = {dir.Write("inverted.csv", InvertedLog(11))};
  options.spec_path = dir.Write("default.yaml", "identification:\n  load_bias: estimate\n");
  const IdentifyResult r0 = Identify(options);
  // Measured (seed 11): the default holds g_load at zero (2e-148) and the rest takes the
  // torque: J_load +237 %, k_s +88 %, J_motor +53 %, k_d driven to 0 (a not_identifiable fault).
  const ParameterEstimate& g0 = FindEstimate(r0.parameters, "g_load");
  EXPECT_TRUE(g0.at_zero);
  EXPECT_GT(std::abs(RelativeError(r0, "J_load", t.J_load)), 0.5);
  EXPECT_FALSE(r0.faults.empty());

  // One free run over the whole log diverges (the plant is unstable without its controller):
  // the validation is rejected with the reason and the remedy.
  options.spec_path = dir.Write("any.yaml", "identification:\n  load_bias: estimate\n  gravity_sign: any\n");
  const IdentifyResult whole = Identify(options);
  ASSERT_FALSE(whole.faults.empty());
  EXPECT_EQ(whole.faults.front().kind, FaultKind::kValidationRejected);
  EXPECT_NE(whole.faults.front().message.find("validation_horizon: <s>"), std::string::npos)
      << whole.faults.front().message;
  options.spec_path = dir.Write(
      "windows.yaml", "identification:\n  load_bias: estimate\n  gravity_sign: any\n  validation_horizon: 0.5\n");
  const IdentifyResult r = Identify(options);
  // Measured: g_load -16.4996 [-16.5017, -16.4976] (truth -16.5), J_load, k_s within 1e-4,
  // J_motor +0.02 %, k_d +0.07 %.
  ASSERT_TRUE(r.faults.empty()) << FormatFaults(r.faults);
  const ParameterEstimate& g = FindEstimate(r.parameters, "g_load");
  EXPECT_NEAR(RelativeError(r, "g_load", t.g_load), 0.0, 0.02);
  EXPECT_LE(g.lower95, t.g_load);
  EXPECT_GE(g.upper95, t.g_load);
  EXPECT_FALSE(g.at_zero);
  EXPECT_NEAR(RelativeError(r, "J_load", t.J_load), 0.0, 0.02);
  EXPECT_NEAR(RelativeError(r, "k_s", t.k_s), 0.0, 0.02);
  EXPECT_NEAR(RelativeError(r, "J_motor", t.J_motor), 0.0, 0.03);
  EXPECT_NEAR(RelativeError(r, "k_d", t.k_d), 0.0, 0.10);
  // The plant file holds the negative value, and loads again.
  const io::PlantFile loaded_file = io::ParsePlantFile(io::FormatPlantFile(r.plant), "plant.yaml");
  const auto loaded = std::get<models::FlexibleJointRig<double>>(loaded_file.model);
  EXPECT_EQ(loaded.parameters().g_load, g.value);
  const io::YamlNode doc = io::YamlNode::Parse(r.plant.identification_yaml, "plant");
  EXPECT_EQ(doc.Get("gravity_sign").AsString(), "any");
}

// The hint of a free run that fails (validation_rejected, or a non-finite simulation): only
// for g_load < 0 validated in one run over the whole log.
TEST(GravitySignIdentifyTest, TheUnstableFreeRunHintIsForANegativeGravityWithoutWindows) {
  IdentifyResult r;
  ParameterEstimate g;
  g.name = "g_load";
  g.value = -16.5;
  r.parameters = {g};
  EXPECT_NE(UnstableFreeRunHint(r).find("g_load is -16.5 < 0, so the free-running rig is unstable"),
            std::string::npos)
      << UnstableFreeRunHint(r);
  r.spec.validation_horizon = 0.5;
  EXPECT_EQ(UnstableFreeRunHint(r), "");
  r.spec.validation_horizon = 0.0;
  r.parameters[0].value = 16.5;
  EXPECT_EQ(UnstableFreeRunHint(r), "");
  r.parameters[0].name = "M";  // the rigid axis has no g_load
  r.parameters[0].value = -1.0;
  EXPECT_EQ(UnstableFreeRunHint(r), "");
}

// The default's plant file carries no gravity_sign (its files stay as they were).
TEST(GravitySignIdentifyTest, TheDefaultWritesNoGravitySign) {
  const io::testing::ScratchDir dir;
  const auto rig = std::get<models::FlexibleJointRig<double>>(
      io::LoadPlantFile(std::string(NINATUNE_SOURCE_DIR) + "/configs/identification/rig_2kg_truth.yaml").model);
  ExcitationSpec e;
  e.duration = 4.0;
  IdentifyOptions options;
  options.logs = {dir.Write("hanging.csv", SynthesizeRigLog(rig, e, 5))};
  const IdentifyResult r = Identify(options);
  ASSERT_TRUE(r.faults.empty()) << FormatFaults(r.faults);
  const io::YamlNode doc = io::YamlNode::Parse(r.plant.identification_yaml, "plant");
  EXPECT_TRUE(doc.Find("load_bias").has_value());  // the block is the rig's
  EXPECT_FALSE(doc.Find("gravity_sign").has_value());
}

// The several starts and the jackknife under `any`: g_load keeps its sign in every refit
// (a refit in log g_load could not hold a negative value) and its interval is finite and
// below 0.
TEST(GravitySignIdentifyTest, StartsAndTheJackknifeKeepANegativeGravity) {
  const io::testing::ScratchDir dir;
  const models::RigParameters<double> t = InvertedTruth().parameters();
  IdentifyOptions options;
  options.logs = {dir.Write("inverted.csv", InvertedLog(11))};
  options.spec_path = dir.Write("any.yaml",
                                "identification:\n  load_bias: estimate\n  gravity_sign: any\n"
                                "  validation_horizon: 0.5\n  starts: {count: 3}\n  jackknife: {blocks: 3}\n");
  const IdentifyResult r = Identify(options);
  ASSERT_TRUE(r.faults.empty()) << FormatFaults(r.faults);
  ASSERT_TRUE(r.starts.has_value());
  ASSERT_TRUE(r.jackknife.has_value());
  const ParameterEstimate& g = FindEstimate(r.parameters, "g_load");
  EXPECT_NEAR(RelativeError(r, "g_load", t.g_load), 0.0, 0.02);
  EXPECT_TRUE(std::isfinite(g.lower95) && std::isfinite(g.upper95));
  EXPECT_LE(g.lower95, t.g_load);
  EXPECT_GE(g.upper95, t.g_load);
  EXPECT_LT(g.upper95, 0.0);
  const auto k = static_cast<std::size_t>(2);  // g_load's row
  ASSERT_EQ(r.parameters[k].name, "g_load");
  for (const std::vector<double>& fit : r.jackknife->values) EXPECT_LT(fit[k], 0.0);
}

// A spec without `model:` is read as the rig's; its rig-only keys are refused once --model
// says otherwise, before any log is read.
TEST(GravitySignIdentifyTest, TheRigOnlyKeysAreRefusedForTheRigidAxis) {
  const io::testing::ScratchDir dir;
  for (const std::string key : {"gravity_sign: any", "load_bias: estimate"}) {
    IdentifyOptions options;
    options.model = ModelKind::kRigidAxis;
    options.logs = {dir.File("never_read.csv")};
    options.spec_path =
        dir.Write("rig_keys.yaml", "identification:\n  max_jitter: 0.1\n  " + key + "\n");
    try {
      Identify(options);
      ADD_FAILURE() << key;
    } catch (const core::InputError& e) {
      const std::string name = key.substr(0, key.find(':'));
      EXPECT_NE(std::string(e.what()).find("identification." + name), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("rig model only"), std::string::npos) << e.what();
      EXPECT_EQ(e.line(), 3) << e.what();  // the key's own line
    }
  }
}

}  // namespace
}  // namespace ninatune::identification
