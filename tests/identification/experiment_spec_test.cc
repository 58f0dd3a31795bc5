// Tests of identification/experiment_spec: the `parameters` block's values against the sign
// each model parameter must have, bounds and `initial` within them, every error at the
// file, line and key of the offending value.
#include "identification/experiment_spec.h"

#include <gtest/gtest.h>

#include <string>

#include "src/io/yaml_reader.h"
#include "src/models/flexible_joint_rig.h"
#include "src/models/plant.h"
#include "tests/io/io_test_util.h"

namespace ninatune::identification {
namespace {

using io::testing::ThrowsInputError;

// A spec whose line 3 is `    <name>: <body>` (lines: identification, parameters, the entry).
std::string ParameterSpecText(const std::string& model, const std::string& name,
                              const std::string& body) {
  return "identification:\n  parameters:\n    " + name + ": " + body + "\n  model: " + model + "\n";
}

ExperimentSpec Parse(const std::string& model, const std::string& name, const std::string& body) {
  return ParseExperimentSpec(ParameterSpecText(model, name, body), "spec.yaml");
}

TEST(ExperimentSpecTest, NonPositiveValuesOfPositiveParametersAreRejectedAtTheirLine) {
  const std::string key = "identification.parameters.J_load";
  EXPECT_TRUE(ThrowsInputError([] { Parse("rig", "J_load", "{initial: -1}"); }, "spec.yaml", 3,
                               key + ".initial", "expected a number > 0"));
  EXPECT_TRUE(ThrowsInputError([] { Parse("rig", "J_load", "{initial: 0}"); }, "spec.yaml", 3,
                               key + ".initial", "J_load must be positive"));
  EXPECT_TRUE(ThrowsInputError([] { Parse("rig", "k_s", "{lower: -100, upper: 5000}"); },
                               "spec.yaml", 3, "identification.parameters.k_s.lower", "found -100"));
  EXPECT_TRUE(ThrowsInputError([] { Parse("rig", "J_motor", "{upper: 0}"); }, "spec.yaml", 3,
                               "identification.parameters.J_motor.upper", "> 0"));
  EXPECT_TRUE(ThrowsInputError([] { Parse("rig", "k_d", "{initial: -1.5, fixed: true}"); },
                               "spec.yaml", 3, "identification.parameters.k_d.initial", "k_d"));
  EXPECT_TRUE(ThrowsInputError([] { Parse("rigid_axis", "M", "{initial: -2}"); }, "spec.yaml", 3,
                               "identification.parameters.M.initial", "M must be positive"));
  // Block style: the line is the value's own line, not the parameter's.
  EXPECT_TRUE(ThrowsInputError(
      [] {
        ParseExperimentSpec("identification:\n  parameters:\n    k_s:\n      lower: 100\n"
                            "      initial: 0\n",
                            "block.yaml");
      },
      "block.yaml", 5, "identification.parameters.k_s.initial", "> 0"));
}

TEST(ExperimentSpecTest, NonNegativeParametersMayBeZeroButNotNegative) {
  EXPECT_EQ(Parse("rig", "b_load", "{initial: 0, fixed: true}").parameters.at("b_load").initial, 0.0);
  EXPECT_EQ(Parse("rig", "g_load", "{lower: 0, upper: 30}").parameters.at("g_load").lower, 0.0);
  EXPECT_TRUE(ThrowsInputError([] { Parse("rig", "b_motor", "{initial: -1e-4}"); }, "spec.yaml", 3,
                               "identification.parameters.b_motor.initial", "expected a number >= 0"));
  EXPECT_TRUE(ThrowsInputError([] { Parse("rigid_axis", "F_c", "{lower: -1}"); }, "spec.yaml", 3,
                               "identification.parameters.F_c.lower", "not negative"));
  // [.., 0] leaves only 0: that is a fixed parameter, said so.
  EXPECT_TRUE(ThrowsInputError([] { Parse("rig", "tau_c_motor", "{upper: 0}"); }, "spec.yaml", 3,
                               "identification.parameters.tau_c_motor.upper", "fixed: true"));
}

TEST(ExperimentSpecTest, OffsetsTakeEitherSign) {
  EXPECT_EQ(Parse("rig", "tau_sensor_offset", "{initial: -0.2, lower: -1, upper: 1}")
                .parameters.at("tau_sensor_offset")
                .initial,
            -0.2);
  EXPECT_EQ(Parse("rigid_axis", "offset", "{initial: -3, upper: -1}").parameters.at("offset").upper,
            -1.0);
}

// The spec's rules are the plant file's: a value the spec refuses as `initial` is one
// models::ValidityProblems refuses in a plant, and the other way round.
TEST(ExperimentSpecTest, SignRulesAgreeWithThePlantValidityRules) {
  for (const auto& field : models::RigParameters<double>::Fields()) {
    const std::string name(field.name);
    for (const double value : {0.0, -1.0}) {
      models::RigParameters<double> p;
      p.*(field.member) = value;
      const bool plant_refuses = !models::ValidityProblems(p).empty();
      bool spec_refuses = false;
      try {
        Parse("rig", name, "{initial: " + io::FormatDouble(value) + "}");
      } catch (const core::InputError&) {
        spec_refuses = true;
      }
      EXPECT_EQ(spec_refuses, plant_refuses) << name << " = " << value;
    }
  }
}

TEST(ExperimentSpecTest, BoundsMustBeOrderedAndHoldTheInitialValue) {
  EXPECT_TRUE(ThrowsInputError([] { Parse("rig", "k_s", "{lower: 5000, upper: 100}"); }, "spec.yaml",
                               3, "identification.parameters.k_s", "expected lower < upper"));
  EXPECT_TRUE(ThrowsInputError([] { Parse("rig", "k_s", "{lower: 900, upper: 900}"); }, "spec.yaml",
                               3, "identification.parameters.k_s", "lower < upper"));
  EXPECT_TRUE(ThrowsInputError([] { Parse("rig", "k_s", "{initial: 50, lower: 100, upper: 5000}"); },
                               "spec.yaml", 3, "identification.parameters.k_s.initial",
                               "within [lower, upper] = [100, 5000], found 50"));
  EXPECT_TRUE(ThrowsInputError([] { Parse("rig", "J_load", "{initial: 3, upper: 2}"); }, "spec.yaml",
                               3, "identification.parameters.J_load.initial", "[-inf, 2], found 3"));
  const ExperimentSpec ok = Parse("rig", "k_s", "{initial: 900, lower: 100, upper: 5000}");
  EXPECT_EQ(ok.parameters.at("k_s").initial, 900.0);
  EXPECT_EQ(ok.parameters.at("k_s").upper, 5000.0);
}

}  // namespace
}  // namespace ninatune::identification

namespace ninatune::identification {
namespace {

// Priors (MAP): `prior: {mean, sigma}` per parameter, in parameter units; the
// mean obeys the parameter's sign rule, sigma > 0; a fixed parameter has no prior (the
// value is given, not believed); the equation error has no prior residual.
TEST(ExperimentSpecPriorTest, PriorsAreReadAndCheckedAtTheirKey) {
  const ExperimentSpec spec = Parse("rig", "k_s", "{prior: {mean: 4.6e6, sigma: 2.3e6}}");
  ASSERT_TRUE(spec.parameters.at("k_s").prior.has_value());
  EXPECT_EQ(spec.parameters.at("k_s").prior->mean, 4.6e6);
  EXPECT_EQ(spec.parameters.at("k_s").prior->sigma, 2.3e6);
  EXPECT_FALSE(Parse("rig", "k_s", "{initial: 900}").parameters.at("k_s").prior.has_value());
  const std::string key = "identification.parameters.k_s.prior";
  EXPECT_TRUE(ThrowsInputError([] { Parse("rig", "k_s", "{prior: {mean: 900, sigma: 0}}"); },
                               "spec.yaml", 3, key + ".sigma", "> 0"));
  EXPECT_TRUE(ThrowsInputError([] { Parse("rig", "k_s", "{prior: {mean: -900, sigma: 10}}"); },
                               "spec.yaml", 3, key + ".mean", "k_s must be positive"));
  EXPECT_TRUE(ThrowsInputError([] { Parse("rig", "k_s", "{prior: {mean: 900}}"); }, "spec.yaml",
                               3, key, "sigma"));
  EXPECT_TRUE(ThrowsInputError([] { Parse("rig", "k_s", "{prior: {mean: 900, sigma: 9, x: 1}}"); },
                               "spec.yaml", 3, key + ".x", "unknown key 'x'"));
  EXPECT_TRUE(ThrowsInputError(
      [] { Parse("rig", "k_s", "{initial: 900, fixed: true, prior: {mean: 900, sigma: 90}}"); },
      "spec.yaml", 3, key, "fixed"));
  EXPECT_TRUE(ThrowsInputError(
      [] {
        ParseExperimentSpec("identification:\n  parameters:\n    k_s: {prior: {mean: 900, sigma: 90}}\n"
                            "  method: equation_error\n", "spec.yaml");
      },
      "spec.yaml", 3, key, "output_error"));
  // Either sign for an offset.
  EXPECT_EQ(Parse("rig", "q_load_offset", "{prior: {mean: -1e-3, sigma: 1e-3}}")
                .parameters.at("q_load_offset").prior->mean, -1e-3);
}

// `uncertainty` chooses the output error's intervals: hac (the default) or white; anything
// else is an input error at its line naming the choices. `decimation_filter` likewise.
TEST(ExperimentSpecTest, UncertaintyAndDecimationFilterAreChoices) {
  EXPECT_EQ(ParseExperimentSpec("identification: {}\n", "spec.yaml").uncertainty, UncertaintyMethod::kHac);
  EXPECT_EQ(ParseExperimentSpec("identification:\n  uncertainty: white\n", "spec.yaml").uncertainty,
            UncertaintyMethod::kWhite);
  EXPECT_EQ(ParseExperimentSpec("identification:\n  uncertainty: hac\n", "spec.yaml").uncertainty,
            UncertaintyMethod::kHac);
  EXPECT_TRUE(ThrowsInputError(
      [] { ParseExperimentSpec("identification:\n  uncertainty: bootstrap\n", "spec.yaml"); },
      "spec.yaml", 2, "identification.uncertainty", "hac"));
  EXPECT_EQ(ParseExperimentSpec("identification: {}\n", "spec.yaml").preprocessing.decimation_filter,
            DecimationFilter::kNone);
  EXPECT_EQ(ParseExperimentSpec("identification:\n  preprocessing: {decimation: 10, decimation_filter: chebyshev}\n",
                                "spec.yaml").preprocessing.decimation_filter,
            DecimationFilter::kChebyshev);
  EXPECT_TRUE(ThrowsInputError(
      [] { ParseExperimentSpec("identification:\n  preprocessing: {decimation_filter: fir}\n", "spec.yaml"); },
      "spec.yaml", 2, "identification.preprocessing.decimation_filter", "chebyshev"));
}

}  // namespace
}  // namespace ninatune::identification
