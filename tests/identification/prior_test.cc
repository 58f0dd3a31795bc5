// Priors (MAP): `parameters: {<name>: {prior: {mean, sigma}}}` adds the residual
// (p - mean) / sigma to the output error. The posterior is checked against the exact linear-
// Gaussian answer; a prior decides a direction the log cannot show (listed in
// plant.identification.not_identifiable, with posterior / prior sigma in `priors`), and a
// parameter the log cannot show without a prior stays a not_identifiable fault that names
// both remedies.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "identification/identify.h"
#include "identification/synthetic_log.h"
#include "src/core/input_error.h"
#include "src/io/plant_file.h"
#include "src/io/yaml_reader.h"
#include "tests/identification/one_way_axis_log.h"
#include "tests/io/io_test_util.h"

namespace ninatune::identification {
namespace {

const ParameterEstimate& Find(const std::vector<ParameterEstimate>& p, const std::string& name) {
  const auto it = std::find_if(p.begin(), p.end(), [&](const ParameterEstimate& e) { return e.name == name; });
  EXPECT_NE(it, p.end()) << name;
  return *it;
}

models::FlexibleJointRig<double> Truth() {
  return std::get<models::FlexibleJointRig<double>>(
      io::LoadPlantFile(std::string(NINATUNE_SOURCE_DIR) + "/configs/identification/rig_2kg_truth.yaml")
          .model);
}

std::string RigLog(const io::testing::ScratchDir& dir, const std::string& name) {
  ExcitationSpec e;
  e.duration = 4.0;
  e.ramp_time = 0.5;
  e.load_encoder_counts = 65536;
  e.motor_encoder_counts = 4096;
  e.torque_sensor = false;
  return dir.Write(name, SynthesizeRigLog(Truth(), e, 7));
}

// With a Gaussian prior N(m, s^2) on one coordinate of a (locally) Gaussian likelihood with
// marginal N(p, sigma^2), the posterior marginal is exactly sigma_post^2 = sigma^2 s^2 /
// (sigma^2 + s^2) and mean p + sigma^2 / (sigma^2 + s^2) (m - p) (Sherman-Morrison on the
// information matrix). With s = sigma and m = p + 2 sigma: sigma / sqrt(2) and p + sigma.
TEST(PriorTest, PosteriorIsTheLinearGaussianOne) {
  const io::testing::ScratchDir dir;
  IdentifyOptions options;
  options.logs = {RigLog(dir, "map.csv")};
  const IdentifyResult data = Identify(options);
  ASSERT_TRUE(data.faults.empty()) << FormatFaults(data.faults);
  const ParameterEstimate k = Find(data.parameters, "k_s");
  ASSERT_GT(k.sigma, 0.0);
  char spec[256];
  std::snprintf(spec, sizeof spec, "identification:\n  parameters: {k_s: {prior: {mean: %.17g, sigma: %.17g}}}\n",
                k.value + 2.0 * k.sigma, k.sigma);
  options.spec_path = dir.Write("map.yaml", spec);
  const IdentifyResult map = Identify(options);
  ASSERT_TRUE(map.faults.empty()) << FormatFaults(map.faults);
  const ParameterEstimate& post = Find(map.parameters, "k_s");
  EXPECT_NEAR(post.sigma / (k.sigma / std::sqrt(2.0)), 1.0, 0.05);
  EXPECT_NEAR((post.value - k.value) / k.sigma, 1.0, 0.2);
  // Written and read back as simulate and tune read it (the identification block is
  // carried verbatim).
  const std::string path = dir.Write("map_plant.yaml", "");
  io::WritePlantFile(path, map.plant);
  const io::YamlNode y = io::YamlNode::Parse(io::LoadPlantFile(path).identification_yaml, path);
  const io::YamlNode prior = y.Get("priors").Get("k_s");
  EXPECT_EQ(prior.Get("sigma").AsDouble(), k.sigma);
  EXPECT_NEAR(prior.Get("posterior_over_prior_sigma").AsDouble(), 1.0 / std::sqrt(2.0), 0.05);
  // (With s = sigma the data and the prior carry the same information on k_s: whether it is
  // listed as decided by the prior, the rule of output_error.h, is the noise's call here;
  // the next test asserts both sides of the rule.)
  EXPECT_NE(FormatPriors(map).find("prior k_s"), std::string::npos);
}

bool DecidedByPrior(const IdentifyResult& r, const std::string& name) {
  for (const RankDeficiency& d : r.output_error.decided_by_prior) {
    if (std::find(d.parameters.begin(), d.parameters.end(), name) != d.parameters.end()) return true;
  }
  return false;
}

// A prior ten times narrower than what the log says about k_s (the data's information on it
// 0.01 of the prior's) decides it: listed in decided_by_prior, with the numbers, and in the
// plant file's not_identifiable; a prior ten times wider (the data's information 100 times
// the prior's) does not.
TEST(PriorTest, APriorThatOutweighsTheDataIsListedAsDecidingTheParameter) {
  const io::testing::ScratchDir dir;
  IdentifyOptions options;
  options.logs = {RigLog(dir, "decide.csv")};
  const IdentifyResult data = Identify(options);
  ASSERT_TRUE(data.faults.empty()) << FormatFaults(data.faults);
  const ParameterEstimate k = Find(data.parameters, "k_s");
  ASSERT_GT(k.sigma, 0.0);
  for (const double width : {0.1, 10.0}) {
    char spec[256];
    std::snprintf(spec, sizeof spec, "identification:\n  parameters: {k_s: {prior: {mean: %.17g, sigma: %.17g}}}\n",
                  k.value, width * k.sigma);
    options.spec_path = dir.Write("decide.yaml", spec);
    const IdentifyResult r = Identify(options);
    ASSERT_TRUE(r.faults.empty()) << FormatFaults(r.faults);
    const std::string path = dir.Write("decide_plant.yaml", "");
    io::WritePlantFile(path, r.plant);
    const io::YamlNode y = io::YamlNode::Parse(io::LoadPlantFile(path).identification_yaml, path);
    if (width < 1.0) {
      ASSERT_TRUE(DecidedByPrior(r, "k_s")) << "prior sigma " << width << " of the data's";
      EXPECT_FALSE(y.Get("not_identifiable").Elements().empty());
      bool numbers = false;
      for (const RankDeficiency& d : r.output_error.decided_by_prior) {
        numbers = numbers || d.reason.find("of its prior's (posterior variance") != std::string::npos;
      }
      EXPECT_TRUE(numbers);
    } else {
      EXPECT_FALSE(DecidedByPrior(r, "k_s")) << "prior sigma " << width << " of the data's";
      EXPECT_TRUE(y.Get("not_identifiable").Elements().empty());  // the data see k_s
    }
  }
}

// A rigid axis whose velocity never changes sign: F_c and the force offset are collinear
// (one_way_axis_log.h). Without a prior: a not_identifiable fault naming the log, a prior
// and fixing as remedies. With a prior on F_c: a plant, F_c and offset listed as decided by
// the prior, F_c's posterior that of its prior, and M from the data.
// With encoder noise (1e-5 rad, deterministic). On a much cleaner log (1e-6 rad) the data's
// information along the seen directions is so large that this prior falls below the rank
// test's resolution (1e-8 of the largest eigenvalue) and the fault stays.
TEST(PriorTest, APriorDecidesWhatTheLogCannotShow) {
  const io::testing::ScratchDir dir;
  IdentifyOptions options;
  options.model = ModelKind::kRigidAxis;
  options.logs = {dir.Write("oneway.csv", testing::OneWayRigidAxisLog(1e-5))};
  const IdentifyResult none = Identify(options);
  ASSERT_EQ(none.faults.size(), 1u) << FormatFaults(none.faults);
  EXPECT_EQ(none.faults[0].kind, FaultKind::kNotIdentifiable);
  EXPECT_TRUE(IsDataFault(none.faults[0].kind));  // exit 2
  EXPECT_NE(none.faults[0].message.find("record a log that excites them"), std::string::npos)
      << none.faults[0].message;
  EXPECT_NE(none.faults[0].message.find("{F_c: {prior: {mean: <value>, sigma: <value>}}}"),
            std::string::npos)
      << none.faults[0].message;

  options.spec_path = dir.Write("oneway_prior.yaml",
                                "identification:\n  model: rigid_axis\n  parameters: {F_c: {prior: {mean: 1.4, sigma: 0.1}}}\n");
  const IdentifyResult r = Identify(options);
  ASSERT_TRUE(r.faults.empty()) << FormatFaults(r.faults);
  const ParameterEstimate& f_c = Find(r.parameters, "F_c");
  const ParameterEstimate& off = Find(r.parameters, "offset");
  EXPECT_NEAR(f_c.value, 1.4, 1e-3);           // the data say nothing about F_c alone
  EXPECT_NEAR(f_c.sigma / 0.1, 1.0, 1e-2);     // so the posterior is the prior
  EXPECT_TRUE(std::isfinite(off.sigma));
  EXPECT_NEAR(Find(r.parameters, "M").value, 2.0, 0.01);
  ASSERT_EQ(r.output_error.decided_by_prior.size(), 1u);
  const io::YamlNode y = io::YamlNode::Parse(r.plant.identification_yaml, "plant");
  const std::vector<io::YamlNode> listed = y.Get("not_identifiable").Elements();
  ASSERT_EQ(listed.size(), 2u);
  EXPECT_EQ(listed[0].Get("parameter").AsString(), "F_c");
  EXPECT_EQ(listed[1].Get("parameter").AsString(), "offset");
  EXPECT_EQ(listed[0].Get("decided_by").AsString(), "prior");
  EXPECT_NEAR(y.Get("priors").Get("F_c").Get("posterior_over_prior_sigma").AsDouble(), 1.0, 1e-2);
  EXPECT_TRUE(std::any_of(r.warnings.begin(), r.warnings.end(), [](const std::string& w) {
    return w.find("the prior on F_c decides it") != std::string::npos;
  }));
}

TEST(PriorTest, TheEquationErrorRefusesAPriorNamingTheKey) {
  const io::testing::ScratchDir dir;
  IdentifyOptions options;
  options.logs = {RigLog(dir, "ee_prior.csv")};
  options.output_error = false;
  const std::string key = "identification.parameters.k_s.prior";
  const std::string message = "a prior acts in the output error only";
  options.spec_path = dir.Write("ee_prior.yaml",
                                "identification:\n  parameters: {k_s: {prior: {mean: 900, sigma: 90}}}\n");
  EXPECT_TRUE(io::testing::ThrowsInputError([&] { Identify(options); }, *options.spec_path, 2, key,
                                            message));
  // At the prior's own line, not its parameter's or the parameters' key.
  options.spec_path = dir.Write("ee_prior_block.yaml",
                                "identification:\n  parameters:\n    k_s:\n      initial: 900\n"
                                "      prior: {mean: 900, sigma: 90}\n");
  EXPECT_TRUE(io::testing::ThrowsInputError([&] { Identify(options); }, *options.spec_path, 5, key,
                                            message));
}

// The equation error's least squares ignored a bound: k_s 850 with `{lower: 100, upper: 200}`,
// exit 0. Refused like a prior, at the bound's key and line.
TEST(PriorTest, TheEquationErrorRefusesBoundsNamingTheKey) {
  const io::testing::ScratchDir dir;
  IdentifyOptions options;
  options.logs = {RigLog(dir, "ee_bounds.csv")};
  options.output_error = false;
  const std::string message = "bounds act in the output error only";
  auto refused = [&](const std::string& file, const std::string& text, int line,
                     const std::string& key) {
    options.spec_path = dir.Write(file, text);
    return io::testing::ThrowsInputError([&] { Identify(options); }, *options.spec_path, line,
                                         "identification.parameters." + key, message);
  };
  for (const std::string bound : {"lower: 100", "upper: 200"}) {
    EXPECT_TRUE(refused("ee_bounds.yaml", "identification:\n  parameters: {k_s: {" + bound + "}}\n",
                        2, "k_s." + bound.substr(0, 5)));
  }
  // A fixed parameter's bounds hold its value already: no refusal.
  options.spec_path = dir.Write(
      "ee_fixed.yaml", "identification:\n  parameters: {k_s: {initial: 850, fixed: true, lower: 100, upper: 5000}}\n");
  EXPECT_NO_THROW(Identify(options));
  // Nor does a friction's lower bound of 0, which the active set holds; a negative lower bound
  // on a parameter of either sign (the sensor offset) is refused. (A negative one on a friction
  // is refused when the spec is read.)
  options.spec_path = dir.Write(
      "ee_zero.yaml",
      "identification:\n  parameters:\n    b_load: {lower: 0}\n    b_motor: {lower: 0}\n");
  EXPECT_NO_THROW(Identify(options));
  EXPECT_TRUE(refused("ee_offset.yaml",
                      "identification:\n  parameters:\n    b_load: {lower: 0}\n    "
                      "tau_sensor_offset: {lower: -1}\n",
                      4, "tau_sensor_offset.lower"));
  // Block style: the bound's own line (4), not its parameter's (3); and beside a lower bound of 0
  // that is held anyway, the refused bound is the upper one.
  EXPECT_TRUE(refused("ee_block.yaml",
                      "identification:\n  parameters:\n    k_s:\n      lower: 100\n", 4,
                      "k_s.lower"));
  EXPECT_TRUE(
      refused("ee_block_zero.yaml",
              "identification:\n  parameters:\n    b_load:\n      lower: 0\n      upper: 1\n", 5,
              "b_load.upper"));
}

}  // namespace
}  // namespace ninatune::identification

namespace ninatune::identification {
namespace {

// A joint so stiff (k_s 1e8 N m/rad) that the deflection (~1e-7 rad) is far below the 16-bit
// load encoder's step (9.6e-5 rad): the fit cannot see the spring, and the fault says so with
// the numbers (the deflection's RMS against the encoder's step).
TEST(NotIdentifiableTest, AnInvisibleSpringNamesTheDeflectionAgainstTheEncoderStep) {
  const io::testing::ScratchDir dir;
  models::RigParameters<double> p = Truth().parameters();
  p.k_s = 1e8;
  p.k_d = 2e3;
  ExcitationSpec e;
  e.duration = 3.0;
  e.ramp_time = 0.5;
  e.load_encoder_counts = 65536;
  e.motor_encoder_counts = 4096;
  e.torque_sensor = false;
  IdentifyOptions options;
  options.logs = {dir.Write("stiff.csv", SynthesizeRigLog(models::FlexibleJointRig<double>(p, {50.0, 0.05}), e, 9))};
  const IdentifyResult r = Identify(options);
  std::string all = FormatFaults(r.faults);
  for (const std::string& w : r.warnings) all += w + "\n";
  const auto it = std::find_if(r.faults.begin(), r.faults.end(),
                               [](const IdentificationFault& f) { return f.kind == FaultKind::kNotIdentifiable; });
  ASSERT_NE(it, r.faults.end()) << all;
  EXPECT_EQ(r.faults.size(), 1u) << all;  // before any fit
  EXPECT_EQ(it->parameters, (std::vector<std::string>{"k_s", "k_d"}));
  EXPECT_NE(it->message.find("k_s, k_d are not identifiable from this log: the spring deflection "
                             "q_motor/eta - q_load (RMS "),
            std::string::npos)
      << it->message;
  EXPECT_NE(it->message.find("is below the load encoder's resolution (9.6e-05 rad"), std::string::npos)
      << it->message;
  EXPECT_NE(it->message.find("give one of them a prior"), std::string::npos) << it->message;
  EXPECT_EQ(r.output_error.residual_evaluations, 0);

  // With priors on both the fit runs, and k_s and k_d are listed as decided by their priors.
  options.spec_path = dir.Write("stiff.yaml",
                                "identification:\n  parameters: {k_s: {prior: {mean: 1e8, sigma: 3e7}}, "
                                "k_d: {prior: {mean: 2e3, sigma: 1e3}}}\n");
  const IdentifyResult with = Identify(options);
  ASSERT_TRUE(with.spring_decided_by_prior.has_value());
  EXPECT_EQ(with.spring_decided_by_prior->parameters, (std::vector<std::string>{"k_s", "k_d"}));
  ASSERT_FALSE(with.output_error.decided_by_prior.empty());
  EXPECT_EQ(with.output_error.decided_by_prior.front().parameters, (std::vector<std::string>{"k_s", "k_d"}));
}

}  // namespace
}  // namespace ninatune::identification
