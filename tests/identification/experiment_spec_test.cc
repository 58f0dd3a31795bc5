// Tests of identification/experiment_spec: the `parameters` block's values against the sign
// each model parameter must have, bounds and `initial` within them, every error at the
// file, line and key of the offending value; every step of the reader (limits, alignment,
// signals, preprocessing, method, parameters) with its keys and its errors.
#include "identification/experiment_spec.h"

#include <gtest/gtest.h>

#include <map>
#include <string>
#include <utility>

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

// The spec's rules are the plant file's: with `gravity_sign: any` a value the spec refuses as
// `initial` is one models::ValidityProblems refuses in a plant, and the other way round; by
// default the spec is stricter for g_load alone (>= 0: the rig that hangs at its encoder's
// zero), and its message names the switch.
TEST(ExperimentSpecTest, SignRulesAgreeWithThePlantValidityRules) {
  for (const auto& field : models::RigParameters<double>::Fields()) {
    const std::string name(field.name);
    for (const double value : {0.0, -1.0}) {
      models::RigParameters<double> p;
      p.*(field.member) = value;
      const bool plant_refuses = !models::ValidityProblems(p).empty();
      for (const bool any : {true, false}) {
        bool spec_refuses = false;
        try {
          Parse(any ? "rig\n  gravity_sign: any" : "rig", name, "{initial: " + io::FormatDouble(value) + "}");
        } catch (const core::InputError&) {
          spec_refuses = true;
        }
        const bool stricter = !any && name == "g_load" && value < 0.0;
        EXPECT_EQ(spec_refuses, plant_refuses || stricter) << name << " = " << value << (any ? " (any)" : "");
      }
    }
  }
  EXPECT_TRUE(ThrowsInputError([] { Parse("rig", "g_load", "{initial: -1}"); }, "spec.yaml", 3,
                               "identification.parameters.g_load.initial", "gravity_sign: any"));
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

// `starts: {count, factor, seed}`: the output error from several starts (multi_start.h);
// absent, one start. Each bad value is an input error at its line and key.
TEST(ExperimentSpecTest, StartsAreReadAndChecked) {
  const StartsSpec none = ParseExperimentSpec("identification: {}\n", "spec.yaml").starts;
  EXPECT_EQ(none.count, 1);
  const StartsSpec s =
      ParseExperimentSpec("identification:\n  starts: {count: 8, factor: 3.5, seed: 11}\n", "spec.yaml")
          .starts;
  EXPECT_EQ(s.count, 8);
  EXPECT_EQ(s.factor, 3.5);
  EXPECT_EQ(s.seed, 11);
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"{count: 0}", ".count"},      {"{count: 2.5}", ".count"},    {"{factor: 1}", ".factor"},
      {"{factor: 0.5}", ".factor"},  {"{factor: .nan}", ".factor"}, {"{factor: 1e9}", ".factor"},
      {"{seed: -1}", ".seed"},       {"{draws: 3}", ".draws"},      {"8", ""}};
  for (const auto& entry : bad) {  // not a structured binding: clang 14 cannot capture one
    const std::string& value = entry.first;
    EXPECT_TRUE(ThrowsInputError(
        [&] { ParseExperimentSpec("identification:\n  starts: " + value + "\n", "spec.yaml"); },
        "spec.yaml", 2, "identification.starts" + entry.second, ""))
        << value;
  }
  // With the equation error as the spec's method it is read (--method output_error may
  // override that); identify refuses it if the equation error is the method in the end.
  EXPECT_EQ(ParseExperimentSpec("identification:\n  method: equation_error\n  starts: {count: 4}\n",
                                "spec.yaml").starts.count, 4);
}

// `uncertainty` chooses the output error's intervals: hac_and_logs (the default), hac or
// white; anything else is an input error at its line naming the choices. `decimation_filter`
// likewise.
TEST(ExperimentSpecTest, UncertaintyAndDecimationFilterAreChoices) {
  EXPECT_EQ(ParseExperimentSpec("identification: {}\n", "spec.yaml").uncertainty,
            UncertaintyMethod::kHacAndLogs);
  EXPECT_EQ(
      ParseExperimentSpec("identification:\n  uncertainty: hac_and_logs\n", "spec.yaml").uncertainty,
      UncertaintyMethod::kHacAndLogs);
  EXPECT_EQ(ParseExperimentSpec("identification:\n  uncertainty: white\n", "spec.yaml").uncertainty,
            UncertaintyMethod::kWhite);
  EXPECT_EQ(ParseExperimentSpec("identification:\n  uncertainty: hac\n", "spec.yaml").uncertainty,
            UncertaintyMethod::kHac);
  EXPECT_TRUE(ThrowsInputError(
      [] { ParseExperimentSpec("identification:\n  uncertainty: bootstrap\n", "spec.yaml"); },
      "spec.yaml", 2, "identification.uncertainty", "hac_and_logs, hac, white"));
  EXPECT_TRUE(ThrowsInputError(
      [] { ParseExperimentSpec("identification:\n  uncertainty: logs\n", "spec.yaml"); },
      "spec.yaml", 2, "identification.uncertainty", "hac_and_logs, hac, white"));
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

namespace ninatune::identification {
namespace {

// Every key the spec reader knows, each read by its step (limits, alignment, signals,
// preprocessing, method, parameters): a value that differs from the default arrives.
TEST(ExperimentSpecStepTest, EveryStepReadsItsKeys) {
  const ExperimentSpec spec = ParseExperimentSpec(
      "identification:\n"
      "  model: rig\n"
      "  validation_horizon: 0.5\n"
      "  uncertainty: white\n"
      "  min_fit_percent: 80\n"
      "  max_residual_rms: 25\n"
      "  max_iterations: 77\n"
      "  alignment: {q_load: 0.0027, tau_motor: -0.001}\n"
      "  load_bias: estimate\n"
      "  constants: {gear_ratio: 50, coulomb_velocity: 0.02}\n"
      "  columns: {q_motor: {column: enc_m, scale: -1}}\n"
      "  ranges: {q_load: [-2, 3]}\n"
      "  max_jitter: 0.2\n"
      "  preprocessing: {cutoff_hz: 40, order: 6, decimation: 5, decimation_filter: chebyshev,\n"
      "                  trim_start: 0.25, trim_end: 0.5}\n"
      "  method: output_error\n"
      "  segment_duration: 0.3\n"
      "  output_error_decimation: 2\n"
      "  loss: {type: cauchy, scale: 2}\n"
      "  parameters: {k_s: {initial: 900, lower: 100, upper: 5000,\n"
      "                    prior: {mean: 850, sigma: 85}},\n"
      "               tau_load_bias: {initial: 1.5}, b_load: {initial: 0, fixed: true}}\n",
      "all.yaml");
  EXPECT_EQ(spec.source, "all.yaml");
  EXPECT_EQ(spec.model, ModelKind::kRig);
  EXPECT_EQ(spec.validation_horizon, 0.5);
  EXPECT_EQ(spec.validation_horizon_line, 3);
  EXPECT_EQ(spec.uncertainty, UncertaintyMethod::kWhite);
  EXPECT_EQ(spec.min_fit_percent, 80.0);
  EXPECT_EQ(spec.max_residual_rms, 25.0);
  EXPECT_EQ(spec.max_iterations, 77);
  EXPECT_EQ(spec.alignment, AlignmentMode::kGiven);
  EXPECT_EQ(spec.given_delays,
            (std::map<std::string, double>{{"q_load", 0.0027}, {"tau_motor", -0.001}}));
  EXPECT_EQ(spec.load_bias, LoadBias::kEstimate);
  EXPECT_EQ(spec.constants,
            (std::map<std::string, double>{{"gear_ratio", 50.0}, {"coulomb_velocity", 0.02}}));
  ASSERT_EQ(spec.columns.count("q_motor"), 1u);
  EXPECT_EQ(spec.columns.at("q_motor").column, "enc_m");
  EXPECT_EQ(spec.columns.at("q_motor").scale, -1.0);
  EXPECT_EQ(spec.ranges.at("q_load"), (std::pair<double, double>{-2.0, 3.0}));
  EXPECT_EQ(spec.max_jitter, 0.2);
  EXPECT_EQ(spec.preprocessing.cutoff_hz, 40.0);
  EXPECT_EQ(spec.preprocessing.order, 6);
  EXPECT_EQ(spec.preprocessing.decimation, 5);
  EXPECT_EQ(spec.preprocessing.decimation_filter, DecimationFilter::kChebyshev);
  EXPECT_EQ(spec.preprocessing.trim_start, 0.25);
  EXPECT_EQ(spec.preprocessing.trim_end, 0.5);
  EXPECT_TRUE(spec.output_error);
  EXPECT_EQ(spec.segment_duration, 0.3);
  EXPECT_EQ(spec.output_error_decimation, 2);
  EXPECT_EQ(spec.loss, LossKind::kCauchy);
  EXPECT_EQ(spec.loss_scale, 2.0);
  const ParameterSpec& k_s = spec.parameters.at("k_s");
  EXPECT_EQ(k_s.initial, 900.0);
  EXPECT_EQ(k_s.lower, 100.0);
  EXPECT_EQ(k_s.upper, 5000.0);
  ASSERT_TRUE(k_s.prior.has_value());
  EXPECT_EQ(k_s.prior->mean, 850.0);
  EXPECT_EQ(k_s.prior->sigma, 85.0);
  EXPECT_FALSE(k_s.fixed);
  EXPECT_EQ(spec.parameters.at("tau_load_bias").initial, 1.5);
  EXPECT_TRUE(spec.parameters.at("b_load").fixed);
  EXPECT_EQ(spec.parameters.at("b_load").initial, 0.0);
  // The scalar alignments and the equation error.
  EXPECT_EQ(ParseExperimentSpec("identification: {alignment: off}\n", "s.yaml").alignment,
            AlignmentMode::kOff);
  EXPECT_EQ(ParseExperimentSpec("identification: {alignment: auto}\n", "s.yaml").alignment,
            AlignmentMode::kAuto);
  EXPECT_FALSE(
      ParseExperimentSpec("identification: {method: equation_error}\n", "s.yaml").output_error);
  EXPECT_EQ(ParseExperimentSpec("identification: {loss: {type: huber}}\n", "s.yaml").loss,
            LossKind::kHuber);
}

// Each step's own checks name the file, the line and the key of the value they refuse.
TEST(ExperimentSpecStepTest, EachStepNamesTheKeyOfTheValueItRefuses) {
  const auto parse = [](const std::string& body) {
    return [body] { ParseExperimentSpec("identification:\n" + body, "bad.yaml"); };
  };
  const std::string id = "identification.";
  // Limits.
  EXPECT_TRUE(
      ThrowsInputError(parse("  max_iterations: 0\n"), "bad.yaml", 2, id + "max_iterations", "1"));
  EXPECT_TRUE(ThrowsInputError(parse("  min_fit_percent: 101\n"), "bad.yaml", 2,
                               id + "min_fit_percent", "100"));
  EXPECT_TRUE(ThrowsInputError(parse("  validation_horizon: 0\n"), "bad.yaml", 2,
                               id + "validation_horizon", "> 0"));
  // max_residual_rms: a number of noise sigmas, at least 1 (a fit at its noise is near 1).
  for (const std::string bad : {".nan", "0", "-1", "0.5", "1e300", ".inf", "many", "[20]"}) {
    EXPECT_TRUE(ThrowsInputError(parse("  max_residual_rms: " + bad + "\n"), "bad.yaml", 2,
                                 id + "max_residual_rms", ""))
        << bad;
  }
  EXPECT_TRUE(ThrowsInputError(parse("  max_residual_rms: 0.5\n"), "bad.yaml", 2,
                               id + "max_residual_rms", "found 0.5"));
  // Alignment: given delays for the rig only, within +-1 s, of known channels.
  EXPECT_TRUE(ThrowsInputError(parse("  model: rigid_axis\n  alignment: {q_load: 0.001}\n"),
                               "bad.yaml", 3, id + "alignment", "rig model only"));
  EXPECT_TRUE(ThrowsInputError(parse("  alignment: {q_load: 2}\n"), "bad.yaml", 2,
                               id + "alignment.q_load", "found 2"));
  EXPECT_TRUE(ThrowsInputError(parse("  alignment: {q_motor: 0.001}\n"), "bad.yaml", 2,
                               id + "alignment.q_motor", "unknown key 'q_motor'"));
  EXPECT_TRUE(
      ThrowsInputError(parse("  alignment: late\n"), "bad.yaml", 2, id + "alignment", "auto"));
  EXPECT_TRUE(ThrowsInputError(parse("  model: rigid_axis\n  load_bias: estimate\n"), "bad.yaml", 3,
                               id + "load_bias", "rig model only"));
  EXPECT_TRUE(ThrowsInputError(parse("  model: rigid_axis\n  gravity_sign: any\n"), "bad.yaml", 3,
                               id + "gravity_sign", "rig model's only"));
  EXPECT_TRUE(ThrowsInputError(parse("  gravity_sign: negative\n"), "bad.yaml", 2, id + "gravity_sign",
                               "non_negative"));
  // Signals: the columns and ranges of the model's own signals, a non-zero scale.
  EXPECT_TRUE(ThrowsInputError(parse("  columns: {q_load: {column: enc, scale: 0}}\n"), "bad.yaml",
                               2, id + "columns.q_load.scale", "non-zero scale"));
  EXPECT_TRUE(ThrowsInputError(parse("  model: rigid_axis\n  columns: {q_load: {column: enc}}\n"),
                               "bad.yaml", 3, id + "columns.q_load", "unknown key 'q_load'"));
  EXPECT_TRUE(ThrowsInputError(parse("  ranges: {tau_motor: [5, 5]}\n"), "bad.yaml", 2,
                               id + "ranges.tau_motor", "lower < upper"));
  EXPECT_TRUE(ThrowsInputError(parse("  constants: {gear_ratio: -50}\n"), "bad.yaml", 2,
                               id + "constants.gear_ratio", "> 0"));
  // Preprocessing.
  EXPECT_TRUE(ThrowsInputError(parse("  preprocessing: {order: 3}\n"), "bad.yaml", 2,
                               id + "preprocessing.order", "even order"));
  EXPECT_TRUE(ThrowsInputError(parse("  preprocessing: {decimation: 0}\n"), "bad.yaml", 2,
                               id + "preprocessing.decimation", "1"));
  EXPECT_TRUE(ThrowsInputError(parse("  preprocessing: {trim_end: -1}\n"), "bad.yaml", 2,
                               id + "preprocessing.trim_end", ">= 0"));
  // Method.
  EXPECT_TRUE(ThrowsInputError(parse("  method: least_squares\n"), "bad.yaml", 2, id + "method",
                               "output_error"));
  EXPECT_TRUE(ThrowsInputError(parse("  loss: {type: tukey}\n"), "bad.yaml", 2, id + "loss.type",
                               "cauchy"));
  EXPECT_TRUE(ThrowsInputError(parse("  output_error_decimation: 101\n"), "bad.yaml", 2,
                               id + "output_error_decimation", "100"));
  // Parameters: the rules across the spec.
  EXPECT_TRUE(ThrowsInputError(parse("  parameters: {k_s: {fixed: true}}\n"), "bad.yaml", 2,
                               id + "parameters.k_s", "needs an 'initial'"));
  EXPECT_TRUE(ThrowsInputError(parse("  parameters: {tau_load_bias: {initial: 1}}\n"), "bad.yaml",
                               2, id + "parameters.tau_load_bias", "load_bias: estimate"));
  EXPECT_TRUE(ThrowsInputError(parse("  parameters: {M: {initial: 1}}\n"), "bad.yaml", 2,
                               id + "parameters.M", "unknown key 'M'"));
}

// An extreme coulomb_velocity was read and reported only through its effect (1e-300: the
// sub-step limit; 1e300: tau_c_motor not identifiable). It is refused at its key, with the
// accepted range.
TEST(ExperimentSpecTest, AnExtremeCoulombVelocityIsRefusedAtItsKeyWithTheRange) {
  const std::string key = "identification.constants.coulomb_velocity";
  for (const std::string value : {"0", "-0.05", "1e-300", "1e300", ".nan", "9e-7", "1001"}) {
    EXPECT_TRUE(ThrowsInputError(
        [&] {
          ParseExperimentSpec("identification:\n  constants: {coulomb_velocity: " + value + "}\n",
                              "cv.yaml");
        },
        "cv.yaml", 2, key, "expected a number in [1e-06, 1000]"))
        << value;
  }
  for (const double accepted : {1e-6, 0.05, 1e3}) {
    const ExperimentSpec spec = ParseExperimentSpec(
        "identification:\n  constants: {coulomb_velocity: " + io::FormatDouble(accepted) + "}\n",
        "cv.yaml");
    EXPECT_EQ(spec.constants.at("coulomb_velocity"), accepted);
  }
}

}  // namespace
}  // namespace ninatune::identification
