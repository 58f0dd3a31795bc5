// The finiteness test of the shooting residuals (identification/output_error_residuals.h).
// Ceres 2.1's isfinite of a Jet reads its value only, so a residual whose derivatives had
// overflowed passed the segment's check, and Ceres then ended the solve on the Jacobian ("0 of
// 28935 residual evaluations not finite" on KUKA axis 3 A shifted): AllFinite tests both.
#include "identification/output_error_residuals.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace ninatune::identification {
namespace {

TEST(OutputErrorResidualsTest, AllFiniteSeesTheDerivativesThatCeresIsfiniteDoesNot) {
  using Jet = ceres::Jet<double, 3>;
  Jet overflowed(1.0e100, 1);
  overflowed.v[1] = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(ceres::isfinite(overflowed));  // the value only: why AllFinite exists
  EXPECT_FALSE(AllFinite(overflowed));
  Jet nan_derivative(2.0, 0);
  nan_derivative.v[2] = std::nan("");
  EXPECT_FALSE(AllFinite(nan_derivative));
  EXPECT_FALSE(AllFinite(Jet(std::numeric_limits<double>::infinity(), 0)));
  EXPECT_TRUE(AllFinite(Jet(1.0e300, 2)));
  EXPECT_TRUE(AllFinite(1.0e300));
  EXPECT_FALSE(AllFinite(std::nan("")));
  EXPECT_EQ(ValueOf(overflowed), 1.0e100);
  EXPECT_EQ(ValueOf(3.5), 3.5);
}

}  // namespace
}  // namespace ninatune::identification
