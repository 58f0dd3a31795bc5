// Contract tests of the one packing per parameter set (STYLE.md habit 4, parameter_set.h):
// FromArray / ToArray are inverse, every field maps to its own member in the documented
// order, cast<U>() keeps every value, and Names() lists the fields in packing order without
// duplicates. The expected name lists are the plant-file and gains-file schemas (DESIGN.md
// section 9), so a reordering of a Fields() table breaks these tests on purpose.
#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <array>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "src/controllers/nina_law.h"
#include "src/models/flexible_joint_rig.h"
#include "src/models/rigid_axis.h"
#include "src/models/two_link_flexible_arm.h"

namespace ninatune::models {
namespace {

using controllers::NinaGains;
using Jet = ceres::Jet<double, 3>;

// Distinct, non-default values: 1.25, 2.5, 3.75, ... (exact in binary).
template <std::size_t N>
std::array<double, N> DistinctValues() {
  std::array<double, N> values{};
  for (std::size_t i = 0; i < N; ++i) values[i] = 1.25 * static_cast<double>(i + 1);
  return values;
}

// Round trip, Names() order and uniqueness, units present, cast to Jet and back.
template <template <typename> class Params>
void CheckPacking(const std::vector<std::string_view>& expected_names) {
  using P = Params<double>;
  constexpr std::size_t kSize = P::Size();
  ASSERT_EQ(kSize, expected_names.size());

  const auto names = P::Names();
  ASSERT_EQ(names.size(), kSize);
  for (std::size_t i = 0; i < kSize; ++i) EXPECT_EQ(names[i], expected_names[i]) << "index " << i;
  const std::set<std::string_view> unique(names.begin(), names.end());
  EXPECT_EQ(unique.size(), kSize) << "duplicate parameter names";
  for (const auto& field : P::Fields()) EXPECT_FALSE(field.unit.empty()) << field.name;

  const std::array<double, kSize> values = DistinctValues<kSize>();
  const P packed = P::FromArray(values.data());
  // Every field reads its own slot (member pointer i holds values[i]).
  const auto fields = P::Fields();
  for (std::size_t i = 0; i < kSize; ++i) {
    EXPECT_EQ(packed.*(fields[i].member), values[i]) << fields[i].name;
  }
  std::array<double, kSize> unpacked{};
  unpacked.fill(-1.0);
  packed.ToArray(unpacked.data());
  for (std::size_t i = 0; i < kSize; ++i) EXPECT_EQ(unpacked[i], values[i]) << names[i];

  // double -> Jet keeps the values, with zero derivative parts.
  const Params<Jet> as_jet = packed.template cast<Jet>();
  std::array<Jet, kSize> jet_values{};
  as_jet.ToArray(jet_values.data());
  for (std::size_t i = 0; i < kSize; ++i) {
    EXPECT_EQ(jet_values[i].a, values[i]) << names[i];
    EXPECT_TRUE(jet_values[i].v.isZero()) << names[i];
  }
  // double -> double is an exact copy.
  std::array<double, kSize> copied{};
  packed.template cast<double>().ToArray(copied.data());
  for (std::size_t i = 0; i < kSize; ++i) EXPECT_EQ(copied[i], values[i]) << names[i];

  // Jet FromArray/ToArray round trip keeps the derivative parts too.
  std::array<Jet, kSize> seeded{};
  for (std::size_t i = 0; i < kSize; ++i) seeded[i] = Jet(values[i], static_cast<int>(i % 3));
  std::array<Jet, kSize> seeded_back{};
  Params<Jet>::FromArray(seeded.data()).ToArray(seeded_back.data());
  for (std::size_t i = 0; i < kSize; ++i) {
    EXPECT_EQ(seeded_back[i].a, values[i]) << names[i];
    EXPECT_EQ(seeded_back[i].v, seeded[i].v) << names[i];
  }
}

TEST(TwoLinkParametersTest, PackingRoundTripsInTableOneOrder) {
  CheckPacking<TwoLinkParameters>({"m_1", "m_2", "l_1", "l_2", "d_1", "d_2", "J_1", "J_2",
                                   "f_d1", "f_d2", "k_s1", "k_s2", "k_d1", "k_d2"});
}

TEST(TwoLinkParametersTest, FromArrayFillsTheNamedMembers) {
  const auto v = DistinctValues<14>();
  const TwoLinkParameters<double> p = TwoLinkParameters<double>::FromArray(v.data());
  EXPECT_EQ(p.m_1, v[0]);
  EXPECT_EQ(p.m_2, v[1]);
  EXPECT_EQ(p.l_1, v[2]);
  EXPECT_EQ(p.l_2, v[3]);
  EXPECT_EQ(p.d_1, v[4]);
  EXPECT_EQ(p.d_2, v[5]);
  EXPECT_EQ(p.J_1, v[6]);
  EXPECT_EQ(p.J_2, v[7]);
  EXPECT_EQ(p.f_d1, v[8]);
  EXPECT_EQ(p.f_d2, v[9]);
  EXPECT_EQ(p.k_s1, v[10]);
  EXPECT_EQ(p.k_s2, v[11]);
  EXPECT_EQ(p.k_d1, v[12]);
  EXPECT_EQ(p.k_d2, v[13]);
}

TEST(TwoLinkParametersTest, DefaultsAreTableOne) {
  const TwoLinkParameters<double> p;
  EXPECT_EQ(p.m_1, 6.0);
  EXPECT_EQ(p.m_2, 4.0);
  EXPECT_EQ(p.l_1, 0.6);
  EXPECT_EQ(p.d_1, 0.3);
  EXPECT_EQ(p.d_2, 0.2);
  EXPECT_EQ(p.J_1, 2.2e-3);
  EXPECT_EQ(p.J_2, 6.4e-4);
  EXPECT_EQ(p.k_s1, 120.0);
  EXPECT_EQ(p.k_s2, 100.0);
  EXPECT_EQ(p.k_d2, 3.69e-2);
}

TEST(RigParametersTest, PackingRoundTripsInPlantFileOrder) {
  CheckPacking<RigParameters>(
      {"J_load", "b_load", "g_load", "k_s", "k_d", "J_motor", "b_motor", "tau_c_motor"});
}

TEST(RigParametersTest, FromArrayFillsTheNamedMembers) {
  const auto v = DistinctValues<8>();
  const RigParameters<double> p = RigParameters<double>::FromArray(v.data());
  EXPECT_EQ(p.J_load, v[0]);
  EXPECT_EQ(p.b_load, v[1]);
  EXPECT_EQ(p.g_load, v[2]);
  EXPECT_EQ(p.k_s, v[3]);
  EXPECT_EQ(p.k_d, v[4]);
  EXPECT_EQ(p.J_motor, v[5]);
  EXPECT_EQ(p.b_motor, v[6]);
  EXPECT_EQ(p.tau_c_motor, v[7]);
}

TEST(RigidAxisParametersTest, PackingRoundTripsInPlantFileOrder) {
  CheckPacking<RigidAxisParameters>({"M", "F_v", "F_c", "offset"});
  const auto v = DistinctValues<4>();
  const RigidAxisParameters<double> p = RigidAxisParameters<double>::FromArray(v.data());
  EXPECT_EQ(p.M, v[0]);
  EXPECT_EQ(p.F_v, v[1]);
  EXPECT_EQ(p.F_c, v[2]);
  EXPECT_EQ(p.offset, v[3]);
}

TEST(NinaGainsTest, PackingRoundTripsInGainsFileOrder) {
  CheckPacking<NinaGains>({"theta_s", "K", "A", "B", "Lambda"});
  const auto v = DistinctValues<5>();
  const NinaGains<double> g = NinaGains<double>::FromArray(v.data());
  EXPECT_EQ(g.theta_s, v[0]);
  EXPECT_EQ(g.K, v[1]);
  EXPECT_EQ(g.A, v[2]);
  EXPECT_EQ(g.B, v[3]);
  EXPECT_EQ(g.Lambda, v[4]);
}

// Names() and Size() are constexpr: schemas can be checked statically.
static_assert(NinaGains<double>::Names()[0] == "theta_s");
static_assert(NinaGains<double>::Names()[4] == "Lambda");
static_assert(TwoLinkParameters<double>::Size() == 14);
static_assert(RigParameters<double>::Size() == 8);
static_assert(RigidAxisParameters<double>::Size() == 4);

}  // namespace
}  // namespace ninatune::models
