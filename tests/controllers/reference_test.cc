// Tests of the load-side references (reference.h, DESIGN.md section 4): every kind's first
// three derivatives against central differences of the one below, the ramp-then-swing timing
// of the paper's Section 7.2, the breakpoints handed to the integrator, and the critically
// damped prefilter against its analytic step response.
#include "src/controllers/reference.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace ninatune::controllers {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

Reference Make(const ReferenceShape& shape, double duration = 20.0, double bandwidth = 0.0) {
  ReferenceSpec spec;
  spec.shape = shape;
  spec.prefilter_bandwidth = bandwidth;
  return Reference(spec, duration);
}

// d/dt of derivative i-1 by central differences equals derivative i, for i = 1, 2, 3
// (`max_order` limits the check, e.g. to 2 where the third derivative is not provided).
void ExpectDerivativesMatchCentralDifferences(const Reference& r, const std::vector<double>& times,
                                              double h, double tolerance, int max_order = 3) {
  for (double t : times) {
    const ReferenceSample at = r.At(t), plus = r.At(t + h), minus = r.At(t - h);
    for (int i = 1; i <= max_order; ++i) {
      const double fd = (plus[i - 1] - minus[i - 1]) / (2.0 * h);
      EXPECT_NEAR(at[i], fd, tolerance * (1.0 + std::abs(fd)))
          << "derivative " << i << " at t = " << t;
    }
  }
}

TEST(ReferenceTest, SinusoidValuesAndDerivatives) {
  // Section 6.2, joint 2: pi/6 (1 + cos 2t) = pi/6 + pi/6 sin(2t + pi/2).
  const SinusoidReference s{kPi / 6, kPi / 6, 2.0, kPi / 2};
  const Reference r = Make(s);
  for (double t : {0.0, 0.4, 1.7, 6.0}) {
    const ReferenceSample v = r.At(t);
    EXPECT_NEAR(v[0], kPi / 6 * (1.0 + std::cos(2.0 * t)), 1e-14);
    EXPECT_NEAR(v[1], -kPi / 3 * std::sin(2.0 * t), 1e-14);
    EXPECT_NEAR(v[2], -2.0 * kPi / 3 * std::cos(2.0 * t), 1e-14);
    EXPECT_NEAR(v[3], 4.0 * kPi / 3 * std::sin(2.0 * t), 1e-13);
  }
  ExpectDerivativesMatchCentralDifferences(r, {0.0, 0.3, 1.1, 2.5, 9.9}, 1e-5, 1e-8);
  EXPECT_TRUE(r.Breakpoints().empty());
}

TEST(ReferenceTest, MultisineDerivativesMatchCentralDifferences) {
  MultisineReference m;
  m.offset = 0.1;
  m.components = {{0.3, 0.5, 0.2}, {0.05, 3.0, -1.0}, {0.01, 7.5, 2.0}};
  const Reference r = Make(m);
  // Value by hand at t = 0.2: 0.1 + sum a_i sin(2 pi f_i t + phi_i).
  double expected = 0.1;
  for (const MultisineComponent& c : m.components) {
    expected += c.amplitude * std::sin(2.0 * kPi * c.frequency * 0.2 + c.phase);
  }
  EXPECT_NEAR(r.At(0.2)[0], expected, 1e-15);
  ExpectDerivativesMatchCentralDifferences(r, {0.0, 0.2, 0.77, 3.3}, 2e-6, 1e-7);
  EXPECT_TRUE(r.Breakpoints().empty());
}

// Section 7.2 as shipped: hang down until 3 s, 18 deg/s to 90 deg, swing 21.6 deg at 0.8 Hz.
RampSwingReference Section7() {
  RampSwingReference s;
  s.start = 0.0;
  s.ramp_start_time = 3.0;
  s.rate = 18.0 * kDeg;
  s.target = 90.0 * kDeg;
  s.amplitude = 21.6 * kDeg;
  s.frequency = 0.8;
  return s;
}

TEST(ReferenceTest, RampSwingSwitchesFiveSecondsAfterTheRampStarts) {
  const RampSwingReference s = Section7();
  // 90 deg at 18 deg/s takes 5 s.
  EXPECT_NEAR(s.SwitchTime(), 8.0, 1e-12);
  const Reference r = Make(s);
  EXPECT_EQ(r.At(0.0)[0], 0.0);
  EXPECT_EQ(r.At(2.999)[0], 0.0);
  EXPECT_NEAR(r.At(5.5)[0], 2.5 * 18.0 * kDeg, 1e-14);  // 45 deg half way
  EXPECT_NEAR(r.At(5.5)[1], 18.0 * kDeg, 1e-15);
  EXPECT_NEAR(r.At(8.0 - 1e-9)[0], 90.0 * kDeg, 1e-8);
  EXPECT_NEAR(r.At(8.0)[0], 90.0 * kDeg, 1e-12);         // continuous at the switch
  // Swing: 90 deg + 21.6 deg sin(2 pi 0.8 (t - 8)); a quarter period (0.3125 s) later, the top.
  EXPECT_NEAR(r.At(8.3125)[0], 111.6 * kDeg, 1e-12);
  EXPECT_NEAR(r.At(8.3125)[1], 0.0, 1e-12);
  const std::vector<double> breakpoints = r.Breakpoints();
  ASSERT_EQ(breakpoints.size(), 2u);
  EXPECT_EQ(breakpoints[0], 3.0);
  EXPECT_NEAR(breakpoints[1], 8.0, 1e-12);
}

TEST(ReferenceTest, RampSwingVelocityJumpsAtTheRampStartAndTheSwitch) {
  const RampSwingReference s = Section7();
  const Reference r = Make(s);
  const double t_switch = s.SwitchTime();
  // At the ramp start: 0 -> 18 deg/s.
  EXPECT_EQ(r.At(3.0 - 1e-9)[1], 0.0);
  EXPECT_NEAR(r.At(3.0 + 1e-9)[1], 18.0 * kDeg, 1e-15);
  // At the switch: 18 deg/s -> the swing's peak rate 2 pi f A = 2 pi (0.8)(21.6 deg/s)
  // = 108.57 deg/s, a jump of 90.57 deg/s.
  const double before = r.At(t_switch - 1e-9)[1];
  const double after = r.At(t_switch + 1e-9)[1];
  EXPECT_NEAR(before, 18.0 * kDeg, 1e-15);
  EXPECT_NEAR(after, 2.0 * kPi * 0.8 * 21.6 * kDeg, 1e-8);
  EXPECT_NEAR(after - before, (2.0 * kPi * 0.8 * 21.6 - 18.0) * kDeg, 1e-8);
}

TEST(ReferenceTest, RampSwingDerivativesMatchCentralDifferencesAwayFromKinks) {
  const Reference r = Make(Section7());
  ExpectDerivativesMatchCentralDifferences(r, {1.0, 4.0, 6.5, 7.9, 8.1, 10.0, 12.34}, 1e-5, 1e-7);
}

TEST(ReferenceTest, RampSwingRampsDownWhenTheTargetIsBelowTheStart) {
  RampSwingReference s = Section7();
  s.start = 90.0 * kDeg;
  s.target = 0.0;
  s.rate = 18.0 * kDeg;  // the sign follows target - start
  const Reference r = Make(s);
  EXPECT_NEAR(s.SwitchTime(), 8.0, 1e-12);
  EXPECT_NEAR(r.At(5.5)[1], -18.0 * kDeg, 1e-15);
  EXPECT_NEAR(r.At(5.5)[0], 45.0 * kDeg, 1e-14);
}

TEST(ReferenceTest, StepHoldsAndJumpsAtItsTime) {
  const Reference r = Make(StepReference{0.1, 0.7, 1.5});
  EXPECT_EQ(r.At(0.0)[0], 0.1);
  EXPECT_EQ(r.At(1.4999)[0], 0.1);
  EXPECT_EQ(r.At(1.5)[0], 0.7);
  EXPECT_EQ(r.At(3.0)[0], 0.7);
  for (int i = 1; i < 4; ++i) EXPECT_EQ(r.At(2.0)[i], 0.0);
  ASSERT_EQ(r.Breakpoints().size(), 1u);
  EXPECT_EQ(r.Breakpoints()[0], 1.5);
}

TEST(ReferenceTest, TableDerivativesAreCentralDifferencesOfTheSamples) {
  // r = t^2 sampled on a non-uniform grid.
  TableReference table;
  table.source = "inline";
  table.time = {0.0, 0.5, 1.0, 2.0, 3.0};
  table.value = {0.0, 0.25, 1.0, 4.0, 9.0};
  const Reference r = Make(table);
  // r_dot at the samples: one-sided at the ends, central inside:
  //   (0.25 - 0)/0.5 = 0.5, (1 - 0)/1 = 1, (4 - 0.25)/1.5 = 2.5, (9 - 1)/2 = 4, (9 - 4)/1 = 5
  const std::vector<double> d1 = {0.5, 1.0, 2.5, 4.0, 5.0};
  for (std::size_t k = 0; k < table.time.size(); ++k) {
    EXPECT_NEAR(r.At(table.time[k])[0], table.value[k], 1e-15) << "k = " << k;
    EXPECT_NEAR(r.At(table.time[k])[1], d1[k], 1e-14) << "k = " << k;
  }
  // r_ddot: central differences of r_dot, e.g. at t = 1: (4 - 1)/(2 - 0.5) = 2.
  EXPECT_NEAR(r.At(1.0)[2], 2.0, 1e-14);
  EXPECT_NEAR(r.At(0.5)[2], (2.5 - 0.5) / 1.0, 1e-14);
  // Linear interpolation between samples, values and derivatives alike.
  EXPECT_NEAR(r.At(1.5)[0], 2.5, 1e-15);
  EXPECT_NEAR(r.At(1.5)[1], 3.25, 1e-14);
  // Clamped outside the table.
  EXPECT_EQ(r.At(-1.0)[0], 0.0);
  EXPECT_EQ(r.At(10.0)[0], 9.0);
  EXPECT_TRUE(r.Breakpoints().empty());
}

TEST(ReferenceTest, FinelySampledTableMatchesTheSampledFunction) {
  // sin(t) at 1 ms: the derivative columns approach cos and -sin to O(h^2).
  TableReference table;
  for (int k = 0; k <= 3000; ++k) {
    table.time.push_back(1e-3 * k);
    table.value.push_back(std::sin(1e-3 * k));
  }
  const Reference r = Make(table, 3.0);
  for (double t : {0.5, 1.2345, 2.0007}) {
    EXPECT_NEAR(r.At(t)[0], std::sin(t), 2e-7) << t;
    EXPECT_NEAR(r.At(t)[1], std::cos(t), 1e-6) << t;
    EXPECT_NEAR(r.At(t)[2], -std::sin(t), 1e-5) << t;
  }
  // And the first derivative is consistent with the interpolated value.
  ExpectDerivativesMatchCentralDifferences(r, {0.5105, 1.7005}, 4e-4, 1e-5, 1);
}

// Critically damped second-order response to a unit step at t_s, tau = t - t_s:
//   r_f = 1 - (1 + w tau) e^{-w tau},  r_f' = w^2 tau e^{-w tau},  r_f'' = w^2 (1 - w tau) e^{-w tau}
ReferenceSample CriticallyDampedStep(double w, double tau) {
  if (tau <= 0.0) return {0.0, 0.0, 0.0, 0.0};
  const double e = std::exp(-w * tau);
  return {1.0 - (1.0 + w * tau) * e, w * w * tau * e, w * w * (1.0 - w * tau) * e,
          w * w * w * (w * tau - 2.0) * e};
}

// The prefilter table is integrated by RK4 on a fixed 0.1 ms grid that does not split its
// steps at the raw reference's discontinuities: the last stage of the step that ends at the
// step time already sees the new value, so the filtered response leads the analytic one by
// about h/6 = 17 us, an error of up to max|r_f'| h/6 = (w/e) h/6 = 6e-5 for w = 10 rad/s.
// This test holds the implementation to that first-order accuracy (1e-4); the 1e-6 test
// below is disabled until the integration splits its steps at the breakpoints (see the
// report that came with these tests).
constexpr double kBandwidth = 10.0;  // rad/s
constexpr double kStepTime = 0.5;    // s

TEST(ReferenceTest, PrefilteredStepFollowsTheCriticallyDampedResponse) {
  const Reference r = Make(StepReference{0.0, 1.0, kStepTime}, 3.0, kBandwidth);
  for (double t : {0.0, 0.25, 0.4999, 0.5123, 0.6, 0.73, 1.0, 1.4142, 2.0, 2.9}) {
    const ReferenceSample expected = CriticallyDampedStep(kBandwidth, t - kStepTime);
    const ReferenceSample got = r.At(t);
    EXPECT_NEAR(got[0], expected[0], 1e-4) << "t = " << t;
    EXPECT_NEAR(got[1], expected[1], 3e-3) << "t = " << t;
  }
  // Overshoot-free (critically damped), settling at the final value.
  for (double t = 0.0; t < 3.0; t += 0.01) EXPECT_LE(r.At(t)[0], 1.0 + 1e-12) << "t = " << t;
  EXPECT_NEAR(r.At(2.9)[0], 1.0, 1e-6);
  // The filtered reference is continuous: the step is no longer a breakpoint.
  EXPECT_TRUE(r.Breakpoints().empty());
}

// The prefilter's RK4 steps split at the raw reference's jumps, so a step is filtered to
// RK4 accuracy, not shifted by a fraction of the grid.
TEST(ReferenceTest, PrefilteredStepMatchesTheAnalyticResponseToOneMicroradian) {
  const Reference r = Make(StepReference{0.0, 1.0, kStepTime}, 3.0, kBandwidth);
  for (double t : {0.0, 0.25, 0.5, 0.5123, 0.6, 0.73, 1.0, 1.4142, 2.0, 2.9}) {
    const ReferenceSample expected = CriticallyDampedStep(kBandwidth, t - kStepTime);
    EXPECT_NEAR(r.At(t)[0], expected[0], 1e-6) << "t = " << t;
    EXPECT_NEAR(r.At(t)[1], expected[1], 1e-5) << "t = " << t;
  }
}

// A step at t = 0 (the Section 6.3 scenario) must be filtered too: the filter starts from
// the value before the step, not from r(0) = final.
TEST(ReferenceTest, PrefilterSmoothsAStepAtTimeZero) {
  const Reference r = Make(StepReference{0.0, 1.0, 0.0}, 3.0, kBandwidth);
  for (double t : {0.0, 0.05, 0.1, 0.3, 1.0}) {
    EXPECT_NEAR(r.At(t)[0], CriticallyDampedStep(kBandwidth, t)[0], 1e-4) << "t = " << t;
  }
}

TEST(ReferenceTest, PrefilterPassesASlowSinusoidWithTheFilterLag) {
  // Through H(s) = w^2 / (s + w)^2 a sinusoid of frequency W << w keeps its amplitude up to
  // 1 / (1 + W^2/w^2) and lags by 2 atan(W / w); checked after the transient (5 / w).
  constexpr double w = 50.0, W = 2.0;
  const Reference r = Make(SinusoidReference{0.0, 1.0, W, 0.0}, 4.0, w);
  const double gain = 1.0 / (1.0 + (W / w) * (W / w));
  const double lag = 2.0 * std::atan(W / w);
  for (double t : {1.0, 2.2, 3.5}) {
    EXPECT_NEAR(r.At(t)[0], gain * std::sin(W * t - lag), 1e-6) << "t = " << t;
  }
}

}  // namespace
}  // namespace ninatune::controllers
