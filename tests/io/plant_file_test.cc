#include "src/io/plant_file.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cstdint>

#include "tests/io/io_test_util.h"

namespace ninatune::io {
namespace {

using testing::ScratchDir;
using testing::SourcePath;
using testing::ThrowsInputError;

constexpr char kRigText[] =
    "plant:\n"                       // 1
    "  model: flexible_joint_rig\n"  // 2
    "  gear_ratio: 50\n"             // 3
    "  parameters:\n"                // 4
    "    J_load: 1.09\n"             // 5
    "    b_load: 0.0\n"              // 6
    "    g_load: 15.12\n"            // 7
    "    k_s: 927.0\n"               // 8
    "    k_d: 1.54\n"                // 9
    "    J_motor: 4.65e-4\n"         // 10
    "    b_motor: 0.0\n"             // 11
    "    tau_c_motor: 0.0\n";        // 12

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

PlantFile Parse(const std::string& text) { return ParsePlantFile(text, "plant.yaml"); }

template <typename Params>
void ExpectBitIdentical(const Params& a, const Params& b) {
  for (const auto& field : Params::Fields()) {
    EXPECT_EQ(std::bit_cast<std::uint64_t>(a.*(field.member)),
              std::bit_cast<std::uint64_t>(b.*(field.member)))
        << field.name;
  }
}

void ExpectSamePlantFile(const PlantFile& a, const PlantFile& b) {
  ASSERT_EQ(a.model.index(), b.model.index());
  if (const auto* arm = std::get_if<models::TwoLinkFlexibleArm<double>>(&a.model)) {
    const auto& other = std::get<models::TwoLinkFlexibleArm<double>>(b.model);
    ExpectBitIdentical(arm->parameters(), other.parameters());
    EXPECT_EQ(arm->link_inertia(), other.link_inertia());
  } else if (const auto* rig = std::get_if<models::FlexibleJointRig<double>>(&a.model)) {
    const auto& other = std::get<models::FlexibleJointRig<double>>(b.model);
    ExpectBitIdentical(rig->parameters(), other.parameters());
    EXPECT_EQ(rig->constants().gear_ratio, other.constants().gear_ratio);
    EXPECT_EQ(rig->constants().coulomb_velocity, other.constants().coulomb_velocity);
  } else {
    const auto& axis = std::get<models::RigidAxis<double>>(a.model);
    const auto& other = std::get<models::RigidAxis<double>>(b.model);
    ExpectBitIdentical(axis.parameters(), other.parameters());
    EXPECT_EQ(axis.coulomb_velocity(), other.coulomb_velocity());
  }
  EXPECT_EQ(a.uncertainty, b.uncertainty);
  EXPECT_EQ(a.covariance, b.covariance);
  EXPECT_EQ(a.identification_yaml, b.identification_yaml);
}

TEST(PlantFileTest, ShippedTwoLinkTable1LoadsWithTable1Values) {
  const std::string path = SourcePath("configs/plants/two_link_table1.yaml");
  const PlantFile plant = LoadPlantFile(path);
  const auto& arm = std::get<models::TwoLinkFlexibleArm<double>>(plant.model);
  const models::TwoLinkParameters<double>& p = arm.parameters();
  EXPECT_EQ(arm.link_inertia(), models::LinkInertia::kPointMass);
  EXPECT_EQ(p.m_1, 6.0);
  EXPECT_EQ(p.m_2, 4.0);
  EXPECT_EQ(p.l_1, 0.6);
  EXPECT_EQ(p.l_2, 0.4);
  EXPECT_EQ(p.d_1, 0.3);
  EXPECT_EQ(p.d_2, 0.2);
  EXPECT_EQ(p.J_1, 2.2e-3);
  EXPECT_EQ(p.J_2, 6.4e-4);
  EXPECT_EQ(p.f_d1, 0.088);
  EXPECT_EQ(p.f_d2, 0.057);
  EXPECT_EQ(p.k_s1, 120.0);
  EXPECT_EQ(p.k_s2, 100.0);
  EXPECT_EQ(p.k_d1, 6.79e-2);
  EXPECT_EQ(p.k_d2, 3.69e-2);
  EXPECT_EQ(models::NumJoints(FlexiblePlantOrThrow(plant, path)), 2);
}

TEST(PlantFileTest, ShippedRigConfigsLoadWithTable5Values) {
  for (const auto& [file, j_load, g_load] :
       {std::tuple<const char*, double, double>{"configs/plants/rig_2kg.yaml", 1.090, 15.12},
        {"configs/plants/rig_4kg.yaml", 1.840, 24.08}}) {
    SCOPED_TRACE(file);
    const PlantFile plant = LoadPlantFile(SourcePath(file));
    const auto& rig = std::get<models::FlexibleJointRig<double>>(plant.model);
    const models::RigParameters<double>& p = rig.parameters();
    EXPECT_EQ(p.J_load, j_load);
    EXPECT_EQ(p.g_load, g_load);
    EXPECT_EQ(p.k_s, 927.0);
    EXPECT_EQ(p.k_d, 1.54);
    EXPECT_EQ(p.J_motor, 4.65e-4);
    EXPECT_EQ(p.b_load, 0.0);
    EXPECT_EQ(p.b_motor, 0.0);
    EXPECT_EQ(p.tau_c_motor, 0.0);
    EXPECT_EQ(rig.constants().gear_ratio, 50.0);
    EXPECT_EQ(rig.constants().coulomb_velocity, models::RigConstants().coulomb_velocity);
    EXPECT_TRUE(plant.uncertainty.empty());
    EXPECT_TRUE(plant.covariance.empty());
  }
}

TEST(PlantFileTest, RoundTripIsBitIdenticalForEveryModel) {
  models::TwoLinkParameters<double> arm;
  arm.m_1 = 6.000000000000001;
  arm.k_d2 = 1.0 / 3.0;
  arm.J_2 = 6.4e-4 * (1.0 + 1e-15);
  models::RigParameters<double> rig;
  rig.J_load = 0.1 + 0.2;
  rig.tau_c_motor = 1e-300;
  rig.b_load = 0.0;
  models::RigidAxisParameters<double> axis;
  axis.M = 95.1089;
  axis.offset = -3.7e-2;
  axis.F_c = 20.39;

  PlantFile with_extras;
  with_extras.model = models::FlexibleJointRig<double>(rig, models::RigConstants{50.0, 0.0123});
  with_extras.uncertainty = {{"J_load", 0.004}, {"k_s", 1.0 / 7.0}, {"tau_c_motor", 0.0}};
  with_extras.covariance.assign(8, std::vector<double>(8, 0.0));
  for (std::size_t i = 0; i < 8; ++i) {
    for (std::size_t j = 0; j < 8; ++j) {
      with_extras.covariance[i][j] =
          1e-6 / (1.0 + static_cast<double>(i + j)) + (i == j ? 1e-3 : 0.0);
    }
  }
  with_extras.identification_yaml =
      "method: output_error\nlogs: [run1.csv, run2.csv]\nfit_percent: {q_load: 93.25}\n";

  std::vector<PlantFile> plants(4);
  plants[0].model = models::TwoLinkFlexibleArm<double>(arm, models::LinkInertia::kUniformRod);
  plants[1].model = models::TwoLinkFlexibleArm<double>(arm, models::LinkInertia::kPointMass);
  plants[2] = with_extras;
  plants[3].model = models::RigidAxis<double>(axis, 2e-3);
  for (const PlantFile& plant : plants) {
    const std::string text = FormatPlantFile(plant);
    SCOPED_TRACE(text);
    const PlantFile back = Parse(text);
    if (plant.identification_yaml.empty()) {
      ExpectSamePlantFile(plant, back);
    } else {
      // The carried block comes back re-emitted; after one pass it is stable.
      EXPECT_EQ(Parse(FormatPlantFile(back)).identification_yaml, back.identification_yaml);
      PlantFile expected = plant;
      expected.identification_yaml = back.identification_yaml;
      ExpectSamePlantFile(expected, back);
    }
  }
}

TEST(PlantFileTest, WriteThenLoadFromDiskGivesTheSamePlant) {
  ScratchDir dir;
  const PlantFile shipped = LoadPlantFile(SourcePath("configs/plants/rig_4kg.yaml"));
  const std::string path = dir.File("plant.yaml");
  WritePlantFile(path, shipped);
  ExpectSamePlantFile(shipped, LoadPlantFile(path));
  EXPECT_EQ(dir.Entries(), std::vector<std::string>{"plant.yaml"});
}

// A plant that identify rejected (its <out>.rejected.yaml) is kept for inspection and is no
// result: reading it is refused at its `rejected` key, which comes first (before the model), and
// its header says so. `tune --plant x.rejected.yaml` used to tune gains on it and exit 0. Its
// identification block counts its validation_rejected faults, as identify writes it: without
// the key it is refused at that count, and with the count set to 0 as well it reads (the
// deliberate way to use it anyway, which the message gives).
TEST(PlantFileTest, ARejectedPlantIsRefusedAtItsRejectedKey) {
  PlantFile rejected = Parse(kRigText);
  rejected.identification_yaml = "numerical_outcomes:\n  faults: {validation_rejected: 2}\n";
  rejected.rejected = {
      "validation_rejected: the identified plant's free-run fit is below "
      "min_fit_percent 50 %: q_load 12 %",
      "validation_rejected: the residual RMS is 621.5 noise sigmas"};
  const std::string text = FormatPlantFile(rejected);
  EXPECT_EQ(text.rfind("# Plant model REJECTED by identify", 0), 0u) << text;
  EXPECT_TRUE(ThrowsInputError([&] { Parse(text); }, "plant.yaml", 5, "plant.rejected",
                               "this plant was rejected by identify (2 fault(s)) and is kept "
                               "for inspection only"))
      << text;
  EXPECT_TRUE(
      ThrowsInputError([&] { Parse(text); }, "plant.yaml", 5, "plant.rejected",
                       "delete this key and set "
                       "identification.numerical_outcomes.faults.validation_rejected to 0"));
  const std::size_t at = text.find("  rejected:\n");
  ASSERT_NE(at, std::string::npos) << text;
  std::string unmarked = text;
  unmarked.erase(at, text.find("  model:") - at);
  const std::size_t count_at = unmarked.find("validation_rejected: 2");
  ASSERT_NE(count_at, std::string::npos) << unmarked;
  const int count_line =
      1 + static_cast<int>(std::count(unmarked.begin(), unmarked.begin() + count_at, '\n'));
  EXPECT_TRUE(ThrowsInputError([&] { Parse(unmarked); }, "plant.yaml", count_line,
                               "plant.identification.numerical_outcomes.faults.validation_rejected",
                               "it is a rejected plant"))
      << unmarked;
  const PlantFile kept =
      Parse(Replace(unmarked, "validation_rejected: 2", "validation_rejected: 0"));
  ExpectSamePlantFile(PlantFile{kept.model, kept.uncertainty, kept.covariance, "", {}},
                      Parse(kRigText));
  // Any value of the key is refused.
  EXPECT_TRUE(
      ThrowsInputError([] { Parse(Replace(kRigText, "plant:\n", "plant:\n  rejected: false\n")); },
                       "plant.yaml", 2, "plant.rejected", "rejected by identify"));
}

// A rejected plant written before `plant.rejected` existed is known by its identification
// block's count of validation_rejected faults (no result has one): refused at that count; a
// count of 0 (every result's) reads.
TEST(PlantFileTest, AnUnmarkedRejectedPlantIsRefusedByItsFaultCount) {
  const std::string block =
      "  identification:\n"                                           // 13
      "    numerical_outcomes:\n"                                     // 14
      "      faults: {fit_failed: 0, validation_rejected: COUNT}\n";  // 15
  const std::string rejected = std::string(kRigText) + Replace(block, "COUNT", "2");
  EXPECT_TRUE(ThrowsInputError(
      [&] { Parse(rejected); }, "plant.yaml", 15,
      "plant.identification.numerical_outcomes.faults.validation_rejected",
      "this plant records identify's validation_rejected fault(s): it is a rejected plant"));
  const PlantFile result = Parse(std::string(kRigText) + Replace(block, "COUNT", "0"));
  EXPECT_NE(result.identification_yaml.find("validation_rejected: 0"), std::string::npos);
}

TEST(PlantFileTest, MissingParameterIsNamedWithTheModelsList) {
  EXPECT_TRUE(ThrowsInputError([] { Parse(Replace(kRigText, "    k_d: 1.54\n", "")); },
                               "plant.yaml", 4, "plant.parameters.k_d", "missing parameter 'k_d'"));
}

TEST(PlantFileTest, NegativeInertiaIsRejectedAtItsLine) {
  EXPECT_TRUE(ThrowsInputError(
      [] { Parse(Replace(kRigText, "J_motor: 4.65e-4", "J_motor: -1e-4")); }, "plant.yaml", 10,
      "plant.parameters.J_motor", "J_motor must be > 0 kg m^2, found -0.0001"));
  EXPECT_TRUE(ThrowsInputError([] { Parse(Replace(kRigText, "b_load: 0.0", "b_load: -0.5")); },
                               "plant.yaml", 6, "plant.parameters.b_load", "must be >= 0"));
}

TEST(PlantFileTest, NonFiniteAndWronglyTypedParametersAreRejected) {
  EXPECT_TRUE(ThrowsInputError([] { Parse(Replace(kRigText, "k_s: 927.0", "k_s: .nan")); },
                               "plant.yaml", 8, "plant.parameters.k_s",
                               "expected a finite number"));
  EXPECT_TRUE(ThrowsInputError([] { Parse(Replace(kRigText, "k_s: 927.0", "k_s: -.inf")); },
                               "plant.yaml", 8, "plant.parameters.k_s",
                               "expected a finite number"));
  EXPECT_TRUE(ThrowsInputError([] { Parse(Replace(kRigText, "k_s: 927.0", "k_s: stiff")); },
                               "plant.yaml", 8, "plant.parameters.k_s",
                               "expected a number, found the string 'stiff'"));
  EXPECT_TRUE(ThrowsInputError(
      [] { Parse(Replace(kRigText, "  parameters:\n", "  parameters: [1, 2]\n  unused:\n")); },
      "plant.yaml", 5, "plant.unused", "unknown key 'unused'"));
}

TEST(PlantFileTest, UnknownKeysAreRejectedWithTheAllowedOnes) {
  EXPECT_TRUE(ThrowsInputError(
      [] { Parse(Replace(kRigText, "    k_s: 927.0\n", "    k_s: 927.0\n    k_x: 1\n")); },
      "plant.yaml", 9, "plant.parameters.k_x",
      "unknown key 'k_x'; allowed keys here: J_load, b_load"));
  EXPECT_TRUE(ThrowsInputError(
      [] {
        Parse(Replace(kRigText, "  gear_ratio: 50\n",
                      "  gear_ratio: 50\n  link_inertia: uniform_rod\n"));
      },
      "plant.yaml", 4, "plant.link_inertia", "unknown key 'link_inertia'"));
  EXPECT_TRUE(ThrowsInputError([] { Parse(std::string(kRigText) + "extra: 1\n"); }, "plant.yaml",
                               13, "extra", "allowed keys here: plant"));
  EXPECT_TRUE(ThrowsInputError(
      [] { Parse(Replace(kRigText, "flexible_joint_rig", "flexible_rig")); }, "plant.yaml", 2,
      "plant.model", "expected one of two_link_flexible_arm, flexible_joint_rig, rigid_axis"));
}

TEST(PlantFileTest, DuplicateParameterIsRejected) {
  EXPECT_TRUE(ThrowsInputError(
      [] { Parse(Replace(kRigText, "    k_d: 1.54\n", "    k_d: 1.54\n    k_s: 900\n")); },
      "plant.yaml", 10, "plant.parameters.k_s", "duplicate key"));
}

TEST(PlantFileTest, RigNeedsAPositiveGearRatio) {
  EXPECT_TRUE(ThrowsInputError([] { Parse(Replace(kRigText, "  gear_ratio: 50\n", "")); },
                               "plant.yaml", 1, "plant.gear_ratio", "missing required key"));
  EXPECT_TRUE(ThrowsInputError([] { Parse(Replace(kRigText, "gear_ratio: 50", "gear_ratio: 0")); },
                               "plant.yaml", 3, "plant.gear_ratio", "expected a number > 0"));
}

TEST(PlantFileTest, UncertaintyMustNameParametersAndBeNonNegative) {
  const std::string base = std::string(kRigText) + "  uncertainty:\n    J_load: 0.004\n";
  EXPECT_EQ(Parse(base).uncertainty.at("J_load"), 0.004);
  EXPECT_TRUE(ThrowsInputError([&] { Parse(base + "    J_lod: 1\n"); }, "plant.yaml", 15,
                               "plant.uncertainty.J_lod", "unknown key 'J_lod'"));
  EXPECT_TRUE(ThrowsInputError([&] { Parse(base + "    k_s: -1\n"); }, "plant.yaml", 15,
                               "plant.uncertainty.k_s", "expected a number >= 0"));
}

TEST(PlantFileTest, CovarianceMustBeSquareSymmetricWithNonNegativeDiagonal) {
  const std::string base = std::string(kRigText) + "  covariance:\n";  // rows from line 14
  std::string rows;
  for (int i = 0; i < 8; ++i) {
    std::string row;
    for (int j = 0; j < 8; ++j) row += (j ? ", " : "") + std::string(i == j ? "1" : "0");
    rows += "    - [" + row + "]\n";
  }
  EXPECT_EQ(Parse(base + rows).covariance.size(), 8u);
  EXPECT_TRUE(ThrowsInputError([&] { Parse(base + rows.substr(0, rows.rfind("    - "))); },
                               "plant.yaml", 13, "plant.covariance", "expected 8 rows"));
  EXPECT_TRUE(ThrowsInputError([&] { Parse(base + Replace(rows, "[1, 0, 0", "[1, 0, 0, 0")); },
                               "plant.yaml", 14, "plant.covariance[0]",
                               "expected a list of 8 numbers, found a list of 9"));
  EXPECT_TRUE(ThrowsInputError([&] { Parse(base + Replace(rows, "[0, 1, 0", "[0.5, 1, 0")); },
                               "plant.yaml", 15, "plant.covariance[1][0]", "must be symmetric"));
  EXPECT_TRUE(ThrowsInputError([&] { Parse(base + Replace(rows, "[1, 0, 0", "[-1, 0, 0")); },
                               "plant.yaml", 14, "plant.covariance[0][0]",
                               "the variance of J_load must be >= 0"));
}

TEST(PlantFileTest, TwoLinkOptionsAndRigidAxis) {
  const PlantFile shipped = LoadPlantFile(SourcePath("configs/plants/two_link_table1.yaml"));
  std::string text = FormatPlantFile(shipped);
  text = Replace(text, "link_inertia: point_mass", "link_inertia: uniform_rod");
  EXPECT_EQ(std::get<models::TwoLinkFlexibleArm<double>>(Parse(text).model).link_inertia(),
            models::LinkInertia::kUniformRod);
  EXPECT_TRUE(ThrowsInputError([&] { Parse(Replace(text, "uniform_rod", "rod")); }, "plant.yaml", 4,
                               "plant.link_inertia", "expected one of point_mass, uniform_rod"));

  const std::string axis_text =
      "plant:\n  model: rigid_axis\n  parameters: {M: 95.1, F_v: 203.5, F_c: 20.4, offset: -3.2}\n";
  const PlantFile axis = Parse(axis_text);
  EXPECT_EQ(std::get<models::RigidAxis<double>>(axis.model).parameters().M, 95.1);
  EXPECT_EQ(PlantModelName(axis.model), "rigid_axis");
  EXPECT_TRUE(ThrowsInputError([&] { Parse(Replace(axis_text, "M: 95.1", "M: 0")); }, "plant.yaml",
                               3, "plant.parameters.M", "M must be > 0"));
  EXPECT_TRUE(ThrowsInputError([&] { FlexiblePlantOrThrow(axis, "axis.yaml"); }, "axis.yaml", 0,
                               "plant.model", "expected a flexible-joint plant"));
}

TEST(PlantFileTest, MissingFileAndBrokenDocumentsAreInputErrors) {
  ScratchDir dir;
  const std::string missing = dir.File("missing.yaml");
  EXPECT_TRUE(ThrowsInputError([&] { LoadPlantFile(missing); }, missing, 0, "", "does not exist"));
  const std::string empty = dir.Write("empty.yaml", "");
  EXPECT_TRUE(ThrowsInputError([&] { LoadPlantFile(empty); }, empty, 0, "", "empty"));
  const std::string scalar = dir.Write("scalar.yaml", "just text\n");
  EXPECT_TRUE(ThrowsInputError([&] { LoadPlantFile(scalar); }, scalar, 1, "", "expected a map"));
  const std::string no_plant = dir.Write("null.yaml", "plant:\n");
  EXPECT_TRUE(ThrowsInputError([&] { LoadPlantFile(no_plant); }, no_plant, 1, "plant",
                               "expected a map of 'key: value' entries, found null"));
}

// An extreme coulomb_velocity in a plant file is refused at its key with the accepted range
// (it was read and made the simulation stiff, or the Coulomb friction linear).
TEST(PlantFileTest, AnExtremeCoulombVelocityIsRefusedAtItsKeyWithTheRange) {
  for (const std::string value : {"0", "-1", "1e-300", "1e300", ".nan"}) {
    EXPECT_TRUE(ThrowsInputError(
        [&] { Parse(Replace(kRigText, "  gear_ratio: 50\n", "  gear_ratio: 50\n  coulomb_velocity: " + value + "\n")); },
        "plant.yaml", 4, "plant.coulomb_velocity", "expected a number in [1e-06, 1000]"))
        << value;
  }
  const std::string axis =
      "plant:\n  model: rigid_axis\n  coulomb_velocity: 1e300\n  parameters: {M: 95, F_v: 200, "
      "F_c: 20, offset: 0}\n";
  EXPECT_TRUE(ThrowsInputError([&] { Parse(axis); }, "plant.yaml", 3, "plant.coulomb_velocity",
                               "expected a number in [1e-06, 1000]"));
  const PlantFile rig = Parse(
      Replace(kRigText, "  gear_ratio: 50\n", "  gear_ratio: 50\n  coulomb_velocity: 0.02\n"));
  EXPECT_EQ(std::get<models::FlexibleJointRig<double>>(rig.model).constants().coulomb_velocity,
            0.02);
}

}  // namespace
}  // namespace ninatune::io
