#include "src/io/gains_file.h"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>

#include "tests/io/io_test_util.h"

namespace ninatune::io {
namespace {

using controllers::ControllerConfig;
using controllers::NinaGains;
using controllers::NinaSubsystem;
using testing::ScratchDir;
using testing::SourcePath;
using testing::ThrowsInputError;

constexpr char kRigGains[] =
    "controller:\n"                                                                         // 1
    "  type: nina\n"                                                                        // 2
    "  sample_time: 0.001\n"                                                                // 3
    "  inverse_map: {k_s: 927.0, k_d: 1.54}\n"                                              // 4
    "  torque_limit: {motor: 6}\n"                                                          // 5
    "  subsystems:\n"                                                                       // 6
    "    - {name: load_1, theta_s: 1.125, K: 0.135, A: 1.8e-4, B: 1.25e5, Lambda: 26.5}\n"  // 7
    "    - {name: motor_1, theta_s: 0.03, K: 0.01, A: 1.0e-6, B: 1.0e5, Lambda: 200}\n";    // 8

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

GainsFile Parse(const std::string& text) { return ParseGainsFile(text, "gains.yaml"); }

NinaGains<double> Gains(double theta_s, double k, double a, double b, double lambda) {
  NinaGains<double> g;
  g.theta_s = theta_s;
  g.K = k;
  g.A = a;
  g.B = b;
  g.Lambda = lambda;
  return g;
}

void ExpectGains(const NinaSubsystem& s, const NinaGains<double>& expected) {
  for (const auto& field : NinaGains<double>::Fields()) {
    EXPECT_EQ(s.gains.*(field.member), expected.*(field.member)) << field.name;
  }
  EXPECT_EQ(s.w_hat0, 0.0);
  EXPECT_EQ(s.fs_hat0, 0.0);
}

uint64_t Bits(double v) { return std::bit_cast<std::uint64_t>(v); }

void ExpectSameSubsystem(const NinaSubsystem& a, const NinaSubsystem& b) {
  for (const auto& field : NinaGains<double>::Fields()) {
    EXPECT_EQ(Bits(a.gains.*(field.member)), Bits(b.gains.*(field.member))) << field.name;
  }
  EXPECT_EQ(Bits(a.w_hat0), Bits(b.w_hat0));
  EXPECT_EQ(Bits(a.fs_hat0), Bits(b.fs_hat0));
}

void ExpectSameConfig(const ControllerConfig& a, const ControllerConfig& b) {
  EXPECT_EQ(a.type, b.type);
  EXPECT_EQ(a.sample_time.has_value(), b.sample_time.has_value());
  if (a.sample_time && b.sample_time) {
    EXPECT_EQ(Bits(*a.sample_time), Bits(*b.sample_time));
  }
  ASSERT_EQ(a.inverse_map.size(), b.inverse_map.size());
  for (std::size_t j = 0; j < a.inverse_map.size(); ++j) {
    EXPECT_EQ(Bits(a.inverse_map[j].k_s), Bits(b.inverse_map[j].k_s));
    EXPECT_EQ(Bits(a.inverse_map[j].k_d), Bits(b.inverse_map[j].k_d));
  }
  EXPECT_EQ(a.load_torque_limit, b.load_torque_limit);
  EXPECT_EQ(a.motor_torque_limit, b.motor_torque_limit);
  EXPECT_EQ(a.conditional_integration, b.conditional_integration);
  ASSERT_EQ(a.load.size(), b.load.size());
  ASSERT_EQ(a.motor.size(), b.motor.size());
  for (std::size_t j = 0; j < a.load.size(); ++j) ExpectSameSubsystem(a.load[j], b.load[j]);
  for (std::size_t j = 0; j < a.motor.size(); ++j) ExpectSameSubsystem(a.motor[j], b.motor[j]);
}

TEST(GainsFileTest, ShippedTable2DefaultReadingFollowsTheNote) {
  const GainsFile file = LoadGainsFile(SourcePath("configs/gains/two_link_table2.yaml"));
  const ControllerConfig& c = file.controller;
  ASSERT_EQ(c.num_joints(), 2);
  EXPECT_FALSE(c.sample_time.has_value());
  EXPECT_TRUE(c.conditional_integration);
  for (int j = 0; j < 2; ++j) {
    ExpectGains(c.motor[j], Gains(0.3, 10, 0.3, 1000, 5));
    ExpectGains(c.load[j], Gains(6, 5, 1, 1000, 5));
  }
  EXPECT_EQ(c.inverse_map[0].k_s, 120.0);
  EXPECT_EQ(c.inverse_map[0].k_d, 6.79e-2);
  EXPECT_EQ(c.inverse_map[1].k_s, 100.0);
  EXPECT_EQ(c.inverse_map[1].k_d, 3.69e-2);
  EXPECT_EQ(c.load_torque_limit, (std::vector<double>{0, 0}));
  EXPECT_EQ(c.motor_torque_limit, (std::vector<double>{0, 0}));
}

TEST(GainsFileTest, ShippedTable2SwappedExchangesLoadAndMotor) {
  const ControllerConfig normal =
      LoadGainsFile(SourcePath("configs/gains/two_link_table2.yaml")).controller;
  ControllerConfig swapped =
      LoadGainsFile(SourcePath("configs/gains/two_link_table2_swapped.yaml")).controller;
  std::swap(swapped.load, swapped.motor);
  ExpectSameConfig(normal, swapped);
}

TEST(GainsFileTest, ShippedRigTable5) {
  const ControllerConfig c = LoadGainsFile(SourcePath("configs/gains/rig_table5.yaml")).controller;
  ASSERT_EQ(c.num_joints(), 1);
  ExpectGains(c.load[0], Gains(1.125, 0.135, 1.8e-4, 1.25e5, 26.5));
  ExpectGains(c.motor[0], Gains(0.03, 0.01, 1e-6, 1e5, 200));
  EXPECT_EQ(c.inverse_map[0].k_s, 927.0);
  EXPECT_EQ(c.inverse_map[0].k_d, 1.54);
  ASSERT_TRUE(c.sample_time.has_value());
  EXPECT_EQ(*c.sample_time, 0.001);
  EXPECT_EQ(c.motor_torque_limit, std::vector<double>{6.0});
  EXPECT_EQ(c.load_torque_limit, std::vector<double>{0.0});
  EXPECT_TRUE(c.conditional_integration);
}

TEST(GainsFileTest, RoundTripIsBitIdentical) {
  GainsFile file;
  ControllerConfig& c = file.controller;
  c.sample_time = 1.0 / 3000.0;
  c.inverse_map = {{927.0 + 1e-13, 1.54}, {100.0, 1.0 / 7.0}};
  c.load_torque_limit = {200.0, 150.5};
  c.motor_torque_limit = {6.0, 6.0};
  c.conditional_integration = false;
  c.load = {{Gains(6.000000000000001, 5, 1, 1000, 5), 0.25, -1.5},
            {Gains(0.1 + 0.2, 5, 0, 0, 5), 0, 0}};
  c.motor = {{Gains(0.3, 10, 0.3, 1e3, 5), 0, 0}, {Gains(0.3, 1e-300, 3e-7, 1.25e5, 200), 0, 2}};
  file.provenance_yaml = "tool: ninatune 0.1.0\nseed: 7\nconfig_sha256: abc123\n";
  file.stability_yaml = "load_1: {margin: 4.2}\nmotor_1: {margin: 0.5}\n";

  const std::string text = FormatGainsFile(file);
  SCOPED_TRACE(text);
  const GainsFile back = Parse(text);
  ExpectSameConfig(c, back.controller);
  EXPECT_EQ(Parse(FormatGainsFile(back)).provenance_yaml, back.provenance_yaml);
  EXPECT_EQ(Parse(FormatGainsFile(back)).stability_yaml, back.stability_yaml);
  EXPECT_TRUE(testing::Contains(back.provenance_yaml, "seed: 7"));
  EXPECT_TRUE(testing::Contains(back.stability_yaml, "margin: 4.2"));

  // Shipped files too, through the disk.
  ScratchDir dir;
  for (const char* name :
       {"two_link_table2.yaml", "two_link_table2_swapped.yaml", "rig_table5.yaml"}) {
    const GainsFile shipped = LoadGainsFile(SourcePath(std::string("configs/gains/") + name));
    WriteGainsFile(dir.File(name), shipped);
    ExpectSameConfig(shipped.controller, LoadGainsFile(dir.File(name)).controller);
  }
}

TEST(GainsFileTest, TorqueLimitsAreANumberOrOnePerJoint) {
  const std::string two_joints =
      "controller:\n  type: nina\n"
      "  inverse_map: [{k_s: 120, k_d: 0.0679}, {k_s: 100, k_d: 0.0369}]\n"
      "  torque_limit: {load: 50, motor: [6, 4]}\n"
      "  subsystems:\n"
      "    - {name: motor_2, theta_s: 0.3, K: 10, A: 0.3, B: 1000, Lambda: 5}\n"
      "    - {name: load_2, theta_s: 6, K: 5, A: 1, B: 1000, Lambda: 5}\n"
      "    - {name: load_1, theta_s: 6, K: 5, A: 1, B: 1000, Lambda: 5, F_hat0: 1.5, W_hat0: -2}\n"
      "    - {name: motor_1, theta_s: 0.3, K: 10, A: 0.3, B: 1000, Lambda: 5}\n";
  const ControllerConfig c = Parse(two_joints).controller;
  EXPECT_EQ(c.load_torque_limit, (std::vector<double>{50, 50}));
  EXPECT_EQ(c.motor_torque_limit, (std::vector<double>{6, 4}));
  EXPECT_EQ(c.load[0].fs_hat0, 1.5);
  EXPECT_EQ(c.load[0].w_hat0, -2.0);
  EXPECT_EQ(c.load[1].gains.theta_s, 6.0);
  EXPECT_EQ(c.motor[1].gains.theta_s, 0.3);
  EXPECT_TRUE(ThrowsInputError([&] { Parse(Replace(two_joints, "[6, 4]", "[6, 4, 2]")); },
                               "gains.yaml", 4, "controller.torque_limit.motor",
                               "expected a list of 2 numbers"));
  EXPECT_TRUE(ThrowsInputError([&] { Parse(Replace(two_joints, "load: 50", "load: -1")); },
                               "gains.yaml", 4, "controller.torque_limit.load",
                               "expected a number >= 0, found -1"));
  EXPECT_TRUE(ThrowsInputError([&] { Parse(Replace(two_joints, "motor: [6, 4]", "shaft: 6")); },
                               "gains.yaml", 4, "controller.torque_limit.shaft",
                               "unknown key 'shaft'; allowed keys here: load, motor"));
}

TEST(GainsFileTest, BadSubsystemNamesAreRejected) {
  for (const char* bad : {"load_0", "motor_x", "lod_1", "load_01", "load_", "Load_1"}) {
    SCOPED_TRACE(bad);
    EXPECT_TRUE(ThrowsInputError(
        [&] { Parse(Replace(kRigGains, "name: load_1", std::string("name: ") + bad)); },
        "gains.yaml", 7, "controller.subsystems[0].name",
        "expected a subsystem name load_<j> or motor_<j>"));
  }
}

TEST(GainsFileTest, DuplicateAndMissingSubsystemsAreRejected) {
  EXPECT_TRUE(ThrowsInputError([] { Parse(Replace(kRigGains, "name: motor_1", "name: load_1")); },
                               "gains.yaml", 8, "controller.subsystems[1].name",
                               "duplicate subsystem 'load_1' (first given on line 7)"));
  EXPECT_TRUE(ThrowsInputError([] { Parse(Replace(kRigGains, "name: motor_1", "name: motor_2")); },
                               "gains.yaml", 6, "controller.subsystems",
                               "missing subsystem 'motor_1'"));
  EXPECT_TRUE(ThrowsInputError(
      [] { Parse(Replace(kRigGains, "  subsystems:\n", "  subsystems: []\n  x:\n")); },
      "gains.yaml", 7, "controller.x", "unknown key 'x'"));
  EXPECT_TRUE(ThrowsInputError(
      [] {
        std::string text = kRigGains;
        Parse(text.substr(0, text.find("    - {name: load_1")) + "  \n");
      },
      "gains.yaml", 6, "controller.subsystems", "expected a list, found null"));
}

TEST(GainsFileTest, GainSignsAreChecked) {
  EXPECT_TRUE(ThrowsInputError([] { Parse(Replace(kRigGains, "theta_s: 0.03", "theta_s: 0")); },
                               "gains.yaml", 8, "controller.subsystems[1].theta_s",
                               "expected a number > 0, found 0"));
  EXPECT_TRUE(ThrowsInputError([] { Parse(Replace(kRigGains, "K: 0.135", "K: -0.135")); },
                               "gains.yaml", 7, "controller.subsystems[0].K",
                               "expected a number > 0"));
  EXPECT_TRUE(ThrowsInputError([] { Parse(Replace(kRigGains, "Lambda: 200", "Lambda: 0")); },
                               "gains.yaml", 8, "controller.subsystems[1].Lambda",
                               "expected a number > 0"));
  EXPECT_TRUE(ThrowsInputError([] { Parse(Replace(kRigGains, "A: 1.8e-4", "A: -1.8e-4")); },
                               "gains.yaml", 7, "controller.subsystems[0].A",
                               "expected a number >= 0, found -0.00018"));
  EXPECT_TRUE(ThrowsInputError([] { Parse(Replace(kRigGains, "B: 1.0e5", "B: -1")); }, "gains.yaml",
                               8, "controller.subsystems[1].B", "expected a number >= 0"));
  EXPECT_TRUE(ThrowsInputError([] { Parse(Replace(kRigGains, "B: 1.0e5", "B: .inf")); },
                               "gains.yaml", 8, "controller.subsystems[1].B",
                               "expected a finite number"));
  EXPECT_TRUE(ThrowsInputError([] { Parse(Replace(kRigGains, ", Lambda: 26.5", "")); },
                               "gains.yaml", 7, "controller.subsystems[0].Lambda",
                               "missing required key 'Lambda'"));
  EXPECT_TRUE(ThrowsInputError(
      [] { Parse(Replace(kRigGains, "Lambda: 26.5", "lambda: 26.5")); }, "gains.yaml", 7,
      "controller.subsystems[0].lambda",
      "unknown key 'lambda'; allowed keys here: name, theta_s, K, A, B, Lambda, F_hat0, W_hat0"));
  EXPECT_TRUE(
      ThrowsInputError([] { Parse(Replace(kRigGains, "Lambda: 26.5", "Lambda: 26.5, K: 1")); },
                       "gains.yaml", 7, "controller.subsystems[0].K", "duplicate key"));
}

TEST(GainsFileTest, InverseMapMustFitTheJoints) {
  EXPECT_TRUE(ThrowsInputError([] { Parse(Replace(kRigGains, "k_d: 1.54", "k_d: 0")); },
                               "gains.yaml", 4, "controller.inverse_map.k_d",
                               "expected a number > 0"));
  EXPECT_TRUE(ThrowsInputError([] { Parse(Replace(kRigGains, "k_s: 927.0", "k_s: -927")); },
                               "gains.yaml", 4, "controller.inverse_map.k_s",
                               "expected a number > 0"));
  EXPECT_TRUE(ThrowsInputError(
      [] {
        Parse(Replace(kRigGains, "{k_s: 927.0, k_d: 1.54}",
                      "[{k_s: 927.0, k_d: 1.54}, {k_s: 1, k_d: 1}]"));
      },
      "gains.yaml", 4, "controller.inverse_map",
      "expected 1 inverse map (one per joint), found a list of 2"));
  EXPECT_TRUE(ThrowsInputError(
      [] { Parse(Replace(kRigGains, "  inverse_map: {k_s: 927.0, k_d: 1.54}\n", "")); },
      "gains.yaml", 1, "controller.inverse_map", "missing required key"));
  const GainsFile list_of_one =
      Parse(Replace(kRigGains, "{k_s: 927.0, k_d: 1.54}", "[{k_s: 927.0, k_d: 1.54}]"));
  EXPECT_EQ(list_of_one.controller.inverse_map.size(), 1u);
}

TEST(GainsFileTest, TopLevelAndTypeAreChecked) {
  EXPECT_TRUE(ThrowsInputError(
      [] { Parse(std::string(kRigGains) + "stabilty: {}\n"); }, "gains.yaml", 9, "stabilty",
      "unknown key 'stabilty'; allowed keys here: controller, provenance, stability"));
  EXPECT_TRUE(ThrowsInputError([] { Parse(std::string(kRigGains) + "provenance: [1]\n"); },
                               "gains.yaml", 9, "provenance", "expected a map"));
  EXPECT_TRUE(ThrowsInputError([] { Parse(Replace(kRigGains, "type: nina", "type: pid")); },
                               "gains.yaml", 2, "controller.type", "expected one of nina, ftsmc, rbfn"));
  // NINA gains under another type name the first key that type does not know.
  EXPECT_TRUE(ThrowsInputError([] { Parse(Replace(kRigGains, "type: nina", "type: ftsmc")); },
                               "gains.yaml", 7, "controller.subsystems[0].theta_s",
                               "unknown key 'theta_s'"));
  EXPECT_TRUE(ThrowsInputError(
      [] { Parse(Replace(kRigGains, "sample_time: 0.001", "sample_time: -0.001")); }, "gains.yaml",
      3, "controller.sample_time", "expected a number > 0"));
  EXPECT_TRUE(ThrowsInputError(
      [] {
        Parse(Replace(kRigGains, "  subsystems:\n",
                      "  conditional_integration: on\n  subsystems:\n"));
      },
      "gains.yaml", 6, "controller.conditional_integration", "expected true or false"));
  ScratchDir dir;
  const std::string path = dir.path().string();
  EXPECT_TRUE(ThrowsInputError([&] { LoadGainsFile(path); }, path, 0, "", "is a directory"));
}

// The baselines' gains files (controller.type ftsmc | rbfn) round-trip bit for bit and keep
// their per-side options; a block of the other type is rejected.
TEST(GainsFileTest, BaselineGainsRoundTripAndKeepTheirOptions) {
  for (const char* name : {"two_link_ftsmc.yaml", "two_link_ftsmc_swapped.yaml", "two_link_rbfn.yaml",
                           "two_link_rbfn_swapped.yaml"}) {
    const GainsFile shipped = LoadGainsFile(SourcePath(std::string("configs/gains/") + name));
    const std::string text = FormatGainsFile(shipped);
    EXPECT_EQ(FormatGainsFile(Parse(text)), text) << name;
  }
  const ControllerConfig ft = LoadGainsFile(SourcePath("configs/gains/two_link_ftsmc.yaml")).controller;
  ASSERT_EQ(ft.type, controllers::ControllerType::kFtSmc);
  ASSERT_EQ(ft.ftsmc_motor.size(), 2u);
  EXPECT_EQ(ft.ftsmc_motor[0].k2, 1.1e4);
  EXPECT_EQ(ft.ftsmc_load[1].k1, 4.24);
  EXPECT_EQ(ft.ftsmc_load_options.boundary_layer, 0.0);
  const ControllerConfig rb = LoadGainsFile(SourcePath("configs/gains/two_link_rbfn.yaml")).controller;
  ASSERT_EQ(rb.type, controllers::ControllerType::kRbfn);
  EXPECT_EQ(rb.rbfn_motor_options.input_scale[1], 20.0);
  EXPECT_EQ(rb.rbfn_motor_options.ref_ddot_filter, 2e-3);
  EXPECT_EQ(rb.rbfn_load_options.kappa, 5e-4);
  EXPECT_EQ(rb.rbfn_load[0].K, 5.0);

  const std::string rbfn = FormatGainsFile(LoadGainsFile(SourcePath("configs/gains/two_link_rbfn.yaml")));
  EXPECT_TRUE(ThrowsInputError([&] { Parse(Replace(rbfn, "  rbfn:", "  ftsmc:")); }, "gains.yaml", 8,
                               "controller.ftsmc", "belongs to type ftsmc"));
  EXPECT_TRUE(ThrowsInputError([&] { Parse(Replace(rbfn, "units: 5", "units: 40")); }, "gains.yaml", 9,
                               "controller.rbfn.load.units", "expected an integer in [1, 16]"));
}

}  // namespace
}  // namespace ninatune::io

