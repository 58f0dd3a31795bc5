// The tuner's portable generator: the reference splitmix64 sequence, and the ranges and
// moments of the values derived from it.
#include "tuners/split_mix64.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ninatune::tuners {
namespace {

TEST(SplitMix64Test, MatchesTheReferenceSequence) {
  // Vigna's splitmix64 from state 0: the first outputs of the published reference code.
  SplitMix64 rng{0};
  EXPECT_EQ(rng.Next(), 0xE220A8397B1DCDAFULL);
  EXPECT_EQ(rng.Next(), 0x6E789E6AA1B965F4ULL);
  EXPECT_EQ(rng.Next(), 0x06C45D188009454FULL);
}

TEST(SplitMix64Test, SameSeedSameValuesOtherSeedOtherValues) {
  SplitMix64 a{42}, b{42}, c{43};
  for (int i = 0; i < 100; ++i) {
    const std::uint64_t x = a.Next();
    EXPECT_EQ(x, b.Next());
    EXPECT_NE(x, c.Next());
  }
}

TEST(SplitMix64Test, DerivedValuesHaveTheirRangesAndMoments) {
  SplitMix64 rng{7};
  constexpr int kCount = 200000;
  double sum_u = 0.0, sum_n = 0.0, sum_n2 = 0.0;
  for (int i = 0; i < kCount; ++i) {
    const double u = rng.Uniform();
    ASSERT_GT(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum_u += u;
    ASSERT_LT(rng.Below(5), 5u);
    const double n = rng.Normal();
    ASSERT_TRUE(std::isfinite(n));
    sum_n += n;
    sum_n2 += n * n;
  }
  // Standard errors: 0.29/sqrt(N) = 6.5e-4 for the uniform mean, 2.2e-3 for the normal mean,
  // 3.2e-3 for its variance; the bounds are about 5 of them.
  EXPECT_NEAR(sum_u / kCount, 0.5, 3e-3);
  EXPECT_NEAR(sum_n / kCount, 0.0, 1e-2);
  EXPECT_NEAR(sum_n2 / kCount, 1.0, 1.6e-2);
}

}  // namespace
}  // namespace ninatune::tuners
