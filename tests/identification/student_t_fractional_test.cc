// Student's t at a real number of degrees of freedom (identification/student_t.h), for the
// Satterthwaite degrees of freedom of the intervals over logs: against reference values
// (scipy.stats.t, printed to 16 digits; the quantiles agree to 1e-9 relative, the bisection
// on a distribution function good to about 1e-11) and against the closed form at integers.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "identification/student_t.h"

namespace ninatune::identification {
namespace {

TEST(StudentTFractionalTest, QuantilesMatchReferenceValues) {
  // Below 2 (an end-to-end fit's 1.179; scipy's t.ppf is off these by 1e-9 relative: the
  // references are mpmath's at 40 digits, the root of 1 - I_{x}(nu / 2, 1 / 2) / 2 = 0.975).
  EXPECT_NEAR(StudentTQuantileFractional(0.975, 1.179), 8.943054160304599, 1e-11);
  EXPECT_NEAR(StudentTQuantileFractional(0.975, 1.5), 6.016663104427932, 1e-11);
  EXPECT_NEAR(StudentTQuantileFractional(0.975, 1e6), 1.959966356814107, 1e-9);
  EXPECT_NEAR(StudentTQuantileFractional(0.975, 2.5), 3.5746548420118773, 1e-8);
  EXPECT_NEAR(StudentTQuantileFractional(0.975, 3.7), 2.8675207071912086, 1e-8);
  EXPECT_NEAR(StudentTQuantileFractional(0.975, 10.3), 2.219373375499725, 1e-8);
  EXPECT_NEAR(StudentTCdfFractional(2.0, 1.5), 0.8879058348219745, 1e-13);
  EXPECT_NEAR(StudentTCdfFractional(2.0, 3.7), 0.939091399047383, 1e-13);
  EXPECT_NEAR(StudentTCdfFractional(-2.0, 10.3), 1.0 - 0.9637202252511661, 1e-13);
}

TEST(StudentTFractionalTest, IntegersGiveTheClosedForm) {
  for (const int dof : {1, 2, 3, 5, 12, 40}) {
    for (const double t : {-7.0, -1.2, 0.0, 0.4, 2.5, 30.0}) {
      EXPECT_NEAR(StudentTCdfFractional(t, dof), StudentTCdf(t, dof), 1e-13) << t << " " << dof;
    }
    EXPECT_NEAR(StudentTQuantileFractional(0.975, dof), StudentTQuantile(0.975, dof),
                1e-9 * StudentTQuantile(0.975, dof))
        << dof;
  }
  EXPECT_TRUE(std::isnan(StudentTCdfFractional(std::nan(""), 2.5)));
  EXPECT_EQ(StudentTCdfFractional(INFINITY, 2.5), 1.0);
  EXPECT_EQ(StudentTCdfFractional(-INFINITY, 2.5), 0.0);
  EXPECT_THROW(StudentTQuantileFractional(0.975, 0.0), std::invalid_argument);
  EXPECT_THROW(StudentTQuantileFractional(0.975, INFINITY), std::invalid_argument);
  EXPECT_THROW(StudentTQuantileFractional(0.975, std::nan("")), std::invalid_argument);
  EXPECT_THROW(StudentTQuantileFractional(0.975, 1e15), std::invalid_argument);
  EXPECT_THROW(StudentTCdfFractional(1.0, -1.0), std::invalid_argument);
}

}  // namespace
}  // namespace ninatune::identification
