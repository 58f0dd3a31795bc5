// The chi-square distribution (identification/chi_square.h) against reference values computed
// by mpmath at 40 digits, against the closed forms at 1 and 2 degrees of freedom, across the
// seams between its branches, and on every bad-input path.
//
// The reference values are the output, printed with repr, of this script run by
// /usr/bin/python3 (mpmath 1.2.1; scipy 1.10.1 only gives findroot its starting point). The
// doubles 7.3, 0.3, 0.95, 1 - 1e-9, ... are converted to mpf exactly, so the references belong
// to the very arguments the test passes.
//   import mpmath as mp
//   from scipy.stats import chi2
//   mp.mp.dps = 40
//   def Q(k, x): return mp.gammainc(mp.mpf(k) / 2, mp.mpf(x) / 2, mp.inf, regularized=True)
//   def P(k, x):  # mpmath's lower series gives up at k = 1e6; 1 - Q keeps 34 digits there
//       if k >= 1e6: return 1 - Q(k, x)
//       return mp.gammainc(mp.mpf(k) / 2, 0, mp.mpf(x) / 2, regularized=True)
//   def quantile(p, k):  # solved on the smaller tail, in log x
//       tail, target = (P, mp.mpf(p)) if p <= 0.5 else (Q, 1 - mp.mpf(p))
//       f = lambda u: mp.log(tail(k, mp.exp(u)) / target)
//       return mp.exp(mp.findroot(f, mp.log(chi2.ppf(p, k)), tol=1e-70))
//   for k in [1, 2, 2.5, 7.3, 12, 30, 200, 0.3, 1e6]:
//       print(k, [float(quantile(p, k)) for p in [0.5, 0.95, 0.99, 1e-6, 1 - 1e-9]])
//   for k in [1, 2, 2.5, 7.3, 12, 30, 200, 0.3]:
//       print(k, [float(P(k, x)) for x in [1e-300, 1e-3, 0.7, 3, 11.5, 40, 250]])
//   print(1e6, [float(P(1e6, x)) for x in [997000, 1e6, 1002002, 1006000]])
//   print([float(P(k, 5e-324)) for k in [1, 0.3]])
// A reference of 0.0 is a value below the smallest subnormal (P(200 / 2, 1e-3 / 2) = 8e-489):
// the function must give exactly 0 there.
#include "identification/chi_square.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <stdexcept>
#include <string>

namespace ninatune::identification {
namespace {

constexpr double kRelativeTolerance = 1e-12;  // the header's promise; measured 6e-14 at most

double RelativeError(double value, double reference) {
  return std::abs(value - reference) / std::abs(reference);
}

constexpr std::array<double, 5> kProbabilities = {0.5, 0.95, 0.99, 1e-6, 1.0 - 1e-9};

struct QuantileRow {
  double dof;
  std::array<double, 5> quantiles;  // at kProbabilities
};

constexpr QuantileRow kQuantiles[] = {
    {1.0,
     {0.4549364231195728, 3.8414588206941245, 6.634896601021214, 1.5707963267957189e-12,
      37.32489310651872}},
    {2.0,
     {1.3862943611198906, 5.99146454710798, 9.210340371976182, 2.0000010000006668e-06,
      41.446531730456684}},
    {2.5,
     {1.8738477677808791, 6.928076113452423, 10.311244391741495, 3.502823491430503e-05,
      43.2017189726696}},
    {7.3,
     {6.6452516438166445, 14.502546139547096, 18.96438737386464, 0.09521627344290136,
      56.61395788335835}},
    {12.0,
     {11.34032237742414, 21.026069817483062, 26.216967305535846, 0.6260629572946308,
      67.34920341415604}},
    {30.0,
     {29.336031516661585, 43.77297182574218, 50.892181311517085, 6.200293738343593,
      101.69675357883112}},
    {200.0,
     {199.33372983863097, 233.99426889232492, 249.4451229814416, 118.87264139624578,
      344.14207974000425}},
    {0.3,
     {0.012469611517980433, 1.651174872908938, 3.861186754833368, 1.2599925262770308e-40,
      32.93311324279759}},
    // The Stirling form of the prefactor (a >= 10) at a large dof.
    {1e6,
     {999999.3333334123, 1002327.310781219, 1003292.8936864126, 993292.0337373913,
      1008505.5094573307}},
};

constexpr std::array<double, 7> kCdfPoints = {1e-300, 1e-3, 0.7, 3.0, 11.5, 40.0, 250.0};

struct CdfRow {
  double dof;
  std::array<double, 7> cdf;  // at kCdfPoints
};

constexpr CdfRow kCdfs[] = {
    {1.0,
     {7.978845608028654e-151, 0.025227120630039613, 0.5972163057535244, 0.9167354833364496,
      0.9993040381007257, 0.9999999997460371, 1.0}},
    {2.0,
     {5e-301, 0.0004998750208307294, 0.29531191028128656, 0.7768698398515702, 0.9968172192034903,
      0.9999999979388464, 1.0}},
    {2.5,
     {0.0, 6.597217091898473e-05, 0.19653473636687993, 0.694150370554182, 0.9943503155544949,
      0.9999999951330572, 1.0}},
    {7.3,
     {0.0, 6.219400303483794e-14, 0.0011482152765379245, 0.09771108088521173, 0.8660326539823333,
      0.9999983206009172, 1.0}},
    {12.0,
     {0.0, 2.169209032785463e-23, 1.8932249513033281e-06, 0.004455980775247849, 0.5133773967717439,
      0.9999280911594716, 1.0}},
    {30.0,
     {0.0, 2.332635488014208e-62, 7.981985098972445e-20, 8.239722367590807e-11,
      0.0009284396841322252, 0.8951357188920154, 1.0}},
    {200.0,
     {0.0, 0.0, 1.933326726544194e-204, 9.866834733246701e-142, 3.349873860380573e-85,
      3.488878669689653e-37, 0.9906208683311739}},
    {0.3,
     {9.65928109435763e-46, 0.342701877673442, 0.8774290131521454, 0.9819719885387486,
      0.9998976098736418, 0.9999999999750466, 1.0}},
};

TEST(ChiSquareTest, QuantilesMatchMpmath) {
  for (const QuantileRow& row : kQuantiles) {
    for (size_t i = 0; i < kProbabilities.size(); ++i) {
      const double quantile = ChiSquareQuantile(kProbabilities[i], row.dof);
      EXPECT_LE(RelativeError(quantile, row.quantiles[i]), kRelativeTolerance)
          << "dof " << row.dof << ", probability " << kProbabilities[i] << ": " << quantile;
    }
  }
}

TEST(ChiSquareTest, QuantilesMatchTheTables) {
  EXPECT_LE(RelativeError(ChiSquareQuantile(0.95, 1.0), 3.841458820694124), kRelativeTolerance);
  EXPECT_LE(RelativeError(ChiSquareQuantile(0.95, 2.0), 5.991464547107979), kRelativeTolerance);
}

TEST(ChiSquareTest, CdfMatchesMpmath) {
  for (const CdfRow& row : kCdfs) {
    for (size_t i = 0; i < kCdfPoints.size(); ++i) {
      const double cdf = ChiSquareCdf(kCdfPoints[i], row.dof);
      if (row.cdf[i] == 0.0) {
        EXPECT_EQ(cdf, 0.0) << "dof " << row.dof << ", x " << kCdfPoints[i];
      } else {
        EXPECT_LE(RelativeError(cdf, row.cdf[i]), kRelativeTolerance)
            << "dof " << row.dof << ", x " << kCdfPoints[i] << ": " << cdf;
      }
    }
  }
}

TEST(ChiSquareTest, CdfMatchesMpmathAtALargeDof) {
  constexpr std::array<double, 4> kPoints = {997000.0, 1e6, 1002002.0, 1006000.0};
  constexpr std::array<double, 4> kReferences = {0.016878021126839674, 0.5001880631966055,
                                                 0.9214885468658517, 0.9999885549158171};
  for (size_t i = 0; i < kPoints.size(); ++i) {
    EXPECT_LE(RelativeError(ChiSquareCdf(kPoints[i], 1e6), kReferences[i]), kRelativeTolerance)
        << kPoints[i];
  }
}

// x / 2 of the smallest subnormal rounds to 0; log x - log 2 keeps the value.
TEST(ChiSquareTest, CdfAtTheSmallestSubnormalKeepsItsDigits) {
  const double x = std::numeric_limits<double>::denorm_min();
  EXPECT_LE(RelativeError(ChiSquareCdf(x, 1.0), 1.7735048886036274e-162), kRelativeTolerance);
  EXPECT_LE(RelativeError(ChiSquareCdf(x, 0.3), 3.083276715318143e-49), kRelativeTolerance);
}

TEST(ChiSquareTest, CdfAtTheEndsOfItsDomain) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const double dof : {0.3, 1.0, 2.0, 7.3, 200.0}) {
    EXPECT_EQ(ChiSquareCdf(0.0, dof), 0.0) << dof;
    EXPECT_EQ(ChiSquareCdf(-1.0, dof), 0.0) << dof;
    EXPECT_EQ(ChiSquareCdf(-kInf, dof), 0.0) << dof;
    EXPECT_EQ(ChiSquareCdf(kInf, dof), 1.0) << dof;
    EXPECT_EQ(ChiSquareCdf(1e300, dof), 1.0) << dof;
    EXPECT_TRUE(std::isnan(ChiSquareCdf(nan, dof))) << dof;
  }
  for (const double dof : {0.0, -1.0, nan, kInf, -kInf}) {
    EXPECT_TRUE(std::isnan(ChiSquareCdf(3.0, dof))) << dof;
    EXPECT_TRUE(std::isnan(ChiSquareCdf(0.0, dof))) << dof;
  }
}

// Independent of mpmath: P(1/2, y) = erf(sqrt(y)) and P(1, y) = 1 - e^-y, on both branches.
TEST(ChiSquareTest, CdfMatchesTheClosedFormsAtOneAndTwoDof) {
  for (const double x : {1e-20, 1e-8, 0.01, 0.3, 0.99, 1.0, 2.5, 3.0, 3.1, 4.0, 9.0, 20.0, 60.0}) {
    EXPECT_LE(RelativeError(ChiSquareCdf(x, 1.0), std::erf(std::sqrt(0.5 * x))), kRelativeTolerance)
        << x;
    EXPECT_LE(RelativeError(ChiSquareCdf(x, 2.0), -std::expm1(-0.5 * x)), kRelativeTolerance) << x;
  }
}

// The series stops at y = a + 1 (x = dof + 2) and the Stirling prefactor starts at a = 10
// (dof = 20): on either side of a seam the function moves by its slope times an ulp, so what
// differs is the two branches' rounding (measured 8e-15 at most, at dof 5000: it grows like
// sqrt(dof) with the number of terms).
TEST(ChiSquareTest, BranchesMeetWithoutAJump) {
  constexpr double kSeamTolerance = 1e-13;
  for (const double dof : {0.3, 2.5, 7.3, 30.0, 200.0, 5000.0}) {
    const double seam = dof + 2.0;
    const double below = ChiSquareCdf(std::nextafter(seam, 0.0), dof);
    EXPECT_LE(RelativeError(below, ChiSquareCdf(seam, dof)), kSeamTolerance) << dof;
  }
  const double dof_below = std::nextafter(20.0, 0.0);
  for (const double x : {2.0, 10.0, 19.0, 21.0, 22.0, 35.0, 60.0}) {
    EXPECT_LE(RelativeError(ChiSquareCdf(x, dof_below), ChiSquareCdf(x, 20.0)), kSeamTolerance)
        << x;
  }
}

// The message names the argument and the value found.
void ExpectInvalidArgument(double probability, double dof, const std::string& expected) {
  try {
    ChiSquareQuantile(probability, dof);
    ADD_FAILURE() << "no throw for probability " << probability << ", dof " << dof;
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find(expected), std::string::npos) << error.what();
  }
}

TEST(ChiSquareTest, QuantileRejectsBadArguments) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  ExpectInvalidArgument(0.0, 3.0, "probability must be in (0, 1), got 0");
  ExpectInvalidArgument(1.0, 3.0, "probability must be in (0, 1), got 1");
  ExpectInvalidArgument(nan, 3.0, "probability must be in (0, 1), got nan");
  ExpectInvalidArgument(-0.25, 3.0, "probability must be in (0, 1), got -0.25");
  ExpectInvalidArgument(0.5, 0.0, "dof must be finite and > 0, got 0");
  ExpectInvalidArgument(0.5, -1.0, "dof must be finite and > 0, got -1");
  ExpectInvalidArgument(0.5, nan, "dof must be finite and > 0, got nan");
  ExpectInvalidArgument(0.5, kInf, "dof must be finite and > 0, got inf");
}

// Never a silently wrong number: a quantile below the normal doubles (x ~ 1e-600 here) and a
// dof whose series would need more than the term cap both throw.
TEST(ChiSquareTest, UnrepresentableOrUnreachableResultsThrow) {
  EXPECT_THROW(ChiSquareQuantile(1e-3, 0.01), std::underflow_error);
  EXPECT_THROW(ChiSquareCdf(1e9, 1e9), std::runtime_error);
}

}  // namespace
}  // namespace ninatune::identification
