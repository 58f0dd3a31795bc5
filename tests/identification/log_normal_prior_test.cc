// Log-normal priors, `parameters: {<name>: {prior: {median: m, factor: f}}}`: log p ~
// N(log m, (log f)^2), for a scale whose order of magnitude is all one knows (only on a
// parameter that must be positive). The residual (log p - log m) / log f grows without bound
// as p -> 0, where a Gaussian prior's cost stays (mean / sigma)^2 / 2.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "identification/experiment_spec.h"
#include "identification/identify.h"
#include "identification/synthetic_log.h"
#include "src/io/plant_file.h"
#include "src/io/yaml_reader.h"
#include "tests/identification/truth_rig.h"
#include "tests/io/io_test_util.h"

namespace ninatune::identification {
namespace {

using io::testing::ThrowsInputError;

// A spec whose line 3 is `    <name>: <body>`.
ExperimentSpec Parse(const std::string& name, const std::string& body) {
  return ParseExperimentSpec(
      "identification:\n  parameters:\n    " + name + ": " + body + "\n  model: rig\n",
      "spec.yaml");
}

TEST(LogNormalPriorTest, IsReadAndEachBadKeyIsNamed) {
  const ExperimentSpec spec = Parse("k_d", "{prior: {median: 2000, factor: 7}}");
  const PriorSpec& prior = *spec.parameters.at("k_d").prior;
  EXPECT_EQ(prior.kind, PriorKind::kLogNormal);
  EXPECT_EQ(prior.median, 2000.0);
  EXPECT_EQ(prior.factor, 7.0);
  EXPECT_EQ(prior.Centre(), 2000.0);
  EXPECT_DOUBLE_EQ(prior.Sigma(), std::log(7.0));
  // The Gaussian form is read as before.
  EXPECT_EQ(Parse("k_d", "{prior: {mean: 2000, sigma: 500}}").parameters.at("k_d").prior->kind,
            PriorKind::kGaussian);
  const std::string key = "identification.parameters.k_d.prior";
  EXPECT_TRUE(ThrowsInputError([] { Parse("k_d", "{prior: {median: 2000}}"); }, "spec.yaml", 3, key,
                               "needs both 'median' (parameter units) and 'factor' (> 1)"));
  EXPECT_TRUE(ThrowsInputError([] { Parse("k_d", "{prior: {factor: 3}}"); }, "spec.yaml", 3, key,
                               "needs both 'median'"));
  EXPECT_TRUE(ThrowsInputError([] { Parse("k_d", "{prior: {median: 2000, factor: 1}}"); },
                               "spec.yaml", 3, key + ".factor", "expected a number > 1"));
  EXPECT_TRUE(ThrowsInputError([] { Parse("k_d", "{prior: {median: 2000, factor: 0.5}}"); },
                               "spec.yaml", 3, key + ".factor", "found 0.5"));
  EXPECT_TRUE(ThrowsInputError([] { Parse("k_d", "{prior: {median: 0, factor: 3}}"); }, "spec.yaml",
                               3, key + ".median", "> 0"));
  EXPECT_TRUE(ThrowsInputError([] { Parse("k_d", "{prior: {median: -5, factor: 3}}"); },
                               "spec.yaml", 3, key + ".median", "> 0"));
  EXPECT_TRUE(ThrowsInputError([] { Parse("k_d", "{prior: {median: 2000, factor: 3, sigma: 5}}"); },
                               "spec.yaml", 3, key + ".sigma",
                               "either Gaussian {mean, sigma} or log-normal"));
  EXPECT_TRUE(ThrowsInputError([] { Parse("k_d", "{prior: {mean: 2000, factor: 3}}"); },
                               "spec.yaml", 3, key + ".mean",
                               "does not go with 'median' or 'factor'"));
  EXPECT_TRUE(ThrowsInputError([] { Parse("k_d", "{prior: {median: 2000, factor: 3, x: 1}}"); },
                               "spec.yaml", 3, key + ".x", "unknown key 'x'"));
  // Only for a parameter that must be positive: b_load may be 0, an offset any sign.
  EXPECT_TRUE(ThrowsInputError([] { Parse("b_load", "{prior: {median: 0.1, factor: 3}}"); },
                               "spec.yaml", 3, "identification.parameters.b_load.prior.median",
                               "for a parameter that must be positive; b_load may be 0"));
  EXPECT_TRUE(ThrowsInputError(
      [] { Parse("q_load_offset", "{prior: {median: 0.1, factor: 3}}"); }, "spec.yaml", 3,
      "identification.parameters.q_load_offset.prior.median", "must be positive"));
  EXPECT_TRUE(ThrowsInputError(
      [] { Parse("k_d", "{initial: 1, fixed: true, prior: {median: 2000, factor: 3}}"); },
      "spec.yaml", 3, key, "fixed"));
}

const ParameterEstimate& Find(const std::vector<ParameterEstimate>& p, const std::string& name) {
  const auto it =
      std::find_if(p.begin(), p.end(), [&](const ParameterEstimate& e) { return e.name == name; });
  EXPECT_NE(it, p.end()) << name;
  return *it;
}

ExcitationSpec SensorDefects(double duration) {
  ExcitationSpec e;
  e.duration = duration;
  e.ramp_time = 0.5;
  e.load_encoder_counts = 65536;
  e.motor_encoder_counts = 4096;
  e.torque_sensor = false;
  return e;
}

// An informative log (the 2 kg rig, 4 s): a log-normal prior on k_s a factor 2 off its
// estimate with a factor of 1e6 (log f = 13.8) moves the estimate by a negligible fraction of
// its sigma, the posterior sigma is the data's, and the plant file records the prior.
TEST(LogNormalPriorTest, AHugeFactorChangesAnInformativeEstimateNegligiblyAndIsRecorded) {
  const io::testing::ScratchDir dir;
  IdentifyOptions options;
  options.logs = {
      dir.Write("informative.csv", SynthesizeRigLog(TruthRig(), SensorDefects(4.0), 7))};
  const IdentifyResult data = Identify(options);
  ASSERT_TRUE(data.faults.empty()) << FormatFaults(data.faults);
  const ParameterEstimate k = Find(data.parameters, "k_s");
  ASSERT_GT(k.sigma, 0.0);
  options.spec_path =
      dir.Write("wide.yaml", "identification:\n  parameters: {k_s: {prior: {median: " +
                                 std::to_string(2.0 * k.value) + ", factor: 1e6}}}\n");
  const IdentifyResult wide = Identify(options);
  ASSERT_TRUE(wide.faults.empty()) << FormatFaults(wide.faults);
  const ParameterEstimate& post = Find(wide.parameters, "k_s");
  // The prior's pull: sigma_log^2 / log(f)^2 of the log distance, 1.5e-4 sigma here.
  EXPECT_LT(std::abs(post.value - k.value), 1e-2 * k.sigma) << post.value << " " << k.value;
  EXPECT_NEAR(post.sigma / k.sigma, 1.0, 1e-2);
  const std::string path = dir.Write("wide_plant.yaml", "");
  io::WritePlantFile(path, wide.plant);
  const io::YamlNode y = io::YamlNode::Parse(io::LoadPlantFile(path).identification_yaml, path);
  const io::YamlNode prior = y.Get("priors").Get("k_s");
  EXPECT_EQ(prior.Get("kind").AsString(), "log_normal");
  EXPECT_NEAR(prior.Get("median").AsDouble() / (2.0 * k.value), 1.0, 1e-5);
  EXPECT_EQ(prior.Get("factor").AsDouble(), 1e6);
  EXPECT_NEAR(prior.Get("posterior_sigma").AsDouble(), post.sigma, 1e-6 * post.sigma);
  EXPECT_NEAR(prior.Get("posterior_sigma_log").AsDouble(), post.sigma / post.value, 1e-6);
  // In log units: the data's sigma of log k_s over log(1e6).
  EXPECT_NEAR(prior.Get("posterior_over_prior_sigma").AsDouble(),
              post.sigma / post.value / std::log(1e6), 1e-6);
  EXPECT_NE(FormatPriors(wide).find("prior k_s: log-normal, median"), std::string::npos)
      << FormatPriors(wide);
}

// A log that pushes k_d through zero: the motor encoder 10 ms late and the delay not undone
// (alignment: off), which the fit can only take as a negative joint damping (the KUKA
// recordings' equation error gave k_d -2.4e4). In z = log k_d a Gaussian prior's pull
// k_d (k_d - mean) / sigma^2 vanishes with k_d and its cost at zero is only 0.5 (mean / sigma)^2
// (here 0.5): the fit drives k_d to zero despite N(1.8, 1.8^2), a not_identifiable fault. A
// log-normal prior of the same scale (median 1.8, within a factor 3) costs
// 0.5 (log(k_d / 1.8) / log 3)^2, without bound at zero: it holds k_d (1.25 +- 0.2 here).
TEST(LogNormalPriorTest, HoldsAPositiveParameterThatAGaussianPriorOfTheSameScaleLetsGoToZero) {
  const io::testing::ScratchDir dir;
  ExcitationSpec e = SensorDefects(3.0);
  e.q_motor_delay = 0.01;
  IdentifyOptions options;
  options.logs = {dir.Write("late_motor.csv", SynthesizeRigLog(TruthRig(), e, 7))};
  auto k_d_fault = [](const IdentifyResult& r) {
    return std::any_of(r.faults.begin(), r.faults.end(), [](const IdentificationFault& f) {
      return f.kind == FaultKind::kNotIdentifiable &&
             std::find(f.parameters.begin(), f.parameters.end(), "k_d") != f.parameters.end();
    });
  };
  options.spec_path = dir.Write(
      "gaussian.yaml",
      "identification:\n  alignment: off\n  parameters: {k_d: {prior: {mean: 1.8, sigma: 1.8}}}\n");
  const IdentifyResult gaussian = Identify(options);
  EXPECT_TRUE(Find(gaussian.parameters, "k_d").at_zero) << Find(gaussian.parameters, "k_d").value;
  EXPECT_TRUE(k_d_fault(gaussian)) << FormatFaults(gaussian.faults);

  options.spec_path = dir.Write("log_normal.yaml",
                                "identification:\n  alignment: off\n  parameters: {k_d: {prior: "
                                "{median: 1.8, factor: 3}}}\n");
  const IdentifyResult log_normal = Identify(options);
  const ParameterEstimate& k_d = Find(log_normal.parameters, "k_d");
  EXPECT_FALSE(k_d.at_zero);
  EXPECT_FALSE(k_d_fault(log_normal)) << FormatFaults(log_normal.faults);
  EXPECT_GT(k_d.value, 0.5);
  EXPECT_LT(k_d.value, 1.8);
  EXPECT_GT(k_d.sigma, 0.0);
  // And the fit it reaches is the better one: the Gaussian's stalls at zero, where its pull
  // in log k_d has vanished.
  EXPECT_LT(log_normal.output_error.final_cost, gaussian.output_error.final_cost);
}

}  // namespace
}  // namespace ninatune::identification
