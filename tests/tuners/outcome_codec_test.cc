// The bytes the MPI executor moves between ranks: an outcome read back is the same outcome,
// bit for bit (the search must see the same numbers whichever rank simulated), and a broken
// message is an error, not garbage.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

#include "tuners/outcome_codec.h"

namespace ninatune::tuners {
namespace {

ScenarioOutcome Example() {
  ScenarioOutcome o;
  o.status = simulation::SimulationStatus::kDiverged;
  o.end_time = 0.1 + 0.2;  // not a short decimal
  o.cost = std::nextafter(1000.0, 2000.0);
  o.bounds = {{1.0 / 3.0, -0.0}, {std::numeric_limits<double>::denorm_min(), 7e300}};
  o.max_abs_xi_steady = {std::numeric_limits<double>::infinity(), 2.5};
  o.max_abs_error_deg = {std::numeric_limits<double>::quiet_NaN()};
  o.wall_seconds = 0.125;
  o.counters.steps = 1234567890123L;
  o.counters.rhs_evaluations = 2758574;
  o.counters.jacobian_evaluations = 22036;
  o.counters.linear_setups = 98765;
  o.counters.error_test_failures = 570809;
  o.counters.nonlinear_failures = 41;
  o.counters.restarts = 3;
  o.cancelled = true;
  return o;
}

std::uint64_t Bits(double v) { return std::bit_cast<std::uint64_t>(v); }

TEST(OutcomeCodecTest, RoundTripIsBitExact) {
  const ScenarioOutcome a = Example();
  ScenarioOutcome b;  // defaults, an empty outcome
  std::vector<std::uint8_t> bytes;
  EncodeOutcome(a, &bytes);
  EncodeText("rank 1: out of memory", &bytes);
  EncodeOutcome(b, &bytes);
  std::size_t at = 0;
  const ScenarioOutcome a2 = DecodeOutcome(bytes, &at);
  EXPECT_EQ(DecodeText(bytes, &at), "rank 1: out of memory");
  const ScenarioOutcome b2 = DecodeOutcome(bytes, &at);
  EXPECT_EQ(at, bytes.size());

  EXPECT_EQ(a2.status, a.status);
  EXPECT_EQ(a2.cancelled, true);
  EXPECT_EQ(Bits(a2.end_time), Bits(a.end_time));
  EXPECT_EQ(Bits(a2.cost), Bits(a.cost));
  ASSERT_EQ(a2.bounds.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(Bits(a2.bounds[i].steady), Bits(a.bounds[i].steady));
    EXPECT_EQ(Bits(a2.bounds[i].alternating), Bits(a.bounds[i].alternating));
  }
  ASSERT_EQ(a2.max_abs_xi_steady.size(), 2u);
  EXPECT_EQ(Bits(a2.max_abs_xi_steady[0]), Bits(a.max_abs_xi_steady[0]));
  ASSERT_EQ(a2.max_abs_error_deg.size(), 1u);
  EXPECT_EQ(Bits(a2.max_abs_error_deg[0]), Bits(a.max_abs_error_deg[0]));  // NaN payload too
  EXPECT_EQ(Bits(a2.wall_seconds), Bits(a.wall_seconds));
  EXPECT_EQ(a2.counters.steps, a.counters.steps);
  EXPECT_EQ(a2.counters.rhs_evaluations, a.counters.rhs_evaluations);
  EXPECT_EQ(a2.counters.jacobian_evaluations, a.counters.jacobian_evaluations);
  EXPECT_EQ(a2.counters.linear_setups, a.counters.linear_setups);
  EXPECT_EQ(a2.counters.error_test_failures, a.counters.error_test_failures);
  EXPECT_EQ(a2.counters.nonlinear_failures, a.counters.nonlinear_failures);
  EXPECT_EQ(a2.counters.restarts, a.counters.restarts);

  EXPECT_EQ(b2.status, simulation::SimulationStatus::kOk);
  EXPECT_FALSE(b2.cancelled);
  EXPECT_TRUE(b2.bounds.empty());
  EXPECT_TRUE(b2.max_abs_xi_steady.empty());
}

TEST(OutcomeCodecTest, TruncatedOrCorruptMessagesThrow) {
  std::vector<std::uint8_t> bytes;
  EncodeOutcome(Example(), &bytes);
  for (std::size_t cut = 0; cut < bytes.size(); ++cut) {
    const std::vector<std::uint8_t> head(bytes.begin(), bytes.begin() + cut);
    std::size_t at = 0;
    EXPECT_THROW(DecodeOutcome(head, &at), std::runtime_error) << "cut at " << cut;
  }
  std::vector<std::uint8_t> bad_status = bytes;
  bad_status[0] = 99;
  std::size_t at = 0;
  EXPECT_THROW(DecodeOutcome(bad_status, &at), std::runtime_error);
  // A vector length far beyond the message.
  std::vector<std::uint8_t> bad_length = bytes;
  bad_length[4 + 1 + 16] = 0xff;
  at = 0;
  EXPECT_THROW(DecodeOutcome(bad_length, &at), std::runtime_error);
}

}  // namespace
}  // namespace ninatune::tuners
