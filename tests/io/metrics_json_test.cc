#include "src/io/metrics_json.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include "tests/io/io_test_util.h"

namespace ninatune::io {
namespace {

using metrics::SubsystemMetrics;
using metrics::TraceMetrics;
using testing::Contains;
using testing::ScratchDir;
using testing::ThrowsInputError;

SubsystemMetrics Sample(double base) {
  SubsystemMetrics m;
  m.ssp_deg = {-0.07 * base, 0.08 * base};
  m.ctp_s = 1.75 * base;
  m.sse = {-0.08, 0.16 * base};
  m.cte_s = 0.7;
  m.rms_deg = 1.0 / 3.0;
  m.max_abs_deg = 0.1 + 0.2;
  m.iae = 1e-7;
  m.ise = 2e-300;
  m.itae = 5.5;
  m.peak_tau = 120.25;
  m.tau_tv_per_s = 1e6 / 7.0;
  m.saturated_s = 0.0;
  return m;
}

TraceMetrics Metrics() {
  TraceMetrics t;
  t.controller = "nina";
  t.scenario = "section6_sinusoid";
  t.status = "ok";
  t.subsystems = {{"motor_2", Sample(4)},
                  {"load_2", Sample(3)},
                  {"motor_1", Sample(2)},
                  {"load_1", Sample(1)},
                  {"load_10", Sample(5)}};
  return t;
}

void ExpectSameBits(double a, double b) {
  if (std::isnan(a)) {
    EXPECT_TRUE(std::isnan(b));
  } else {
    EXPECT_EQ(std::bit_cast<std::uint64_t>(a), std::bit_cast<std::uint64_t>(b));
  }
}

void ExpectSame(const SubsystemMetrics& a, const SubsystemMetrics& b) {
  ExpectSameBits(a.ssp_deg.first, b.ssp_deg.first);
  ExpectSameBits(a.ssp_deg.second, b.ssp_deg.second);
  ExpectSameBits(a.ctp_s, b.ctp_s);
  ExpectSameBits(a.sse.first, b.sse.first);
  ExpectSameBits(a.sse.second, b.sse.second);
  ExpectSameBits(a.cte_s, b.cte_s);
  ExpectSameBits(a.rms_deg, b.rms_deg);
  ExpectSameBits(a.max_abs_deg, b.max_abs_deg);
  ExpectSameBits(a.iae, b.iae);
  ExpectSameBits(a.ise, b.ise);
  ExpectSameBits(a.itae, b.itae);
  ExpectSameBits(a.peak_tau, b.peak_tau);
  ExpectSameBits(a.tau_tv_per_s, b.tau_tv_per_s);
  ExpectSameBits(a.saturated_s, b.saturated_s);
}

TEST(MetricsJsonTest, KeysAndOrderAreAsSpecified) {
  const std::string text = FormatMetricsJson(Metrics());
  std::vector<std::size_t> positions;
  for (const char* key : {"\"controller\": \"nina\"", "\"scenario\": \"section6_sinusoid\"",
                          "\"status\": \"ok\"", "\"subsystems\"", "\"load_1\"", "\"motor_1\"",
                          "\"load_2\"", "\"motor_2\"", "\"load_10\""}) {
    positions.push_back(text.find(key));
    EXPECT_NE(positions.back(), std::string::npos) << key;
  }
  EXPECT_TRUE(std::is_sorted(positions.begin(), positions.end())) << text;

  const std::size_t load_1 = text.find("\"load_1\"");
  std::vector<std::size_t> fields;
  for (const char* key : {"ssp_deg", "ctp_s", "sse", "cte_s", "rms_deg", "max_abs_deg", "iae",
                          "ise", "itae", "peak_tau", "tau_tv_per_s", "saturated_s"}) {
    fields.push_back(text.find("\"" + std::string(key) + "\"", load_1));
  }
  EXPECT_TRUE(std::is_sorted(fields.begin(), fields.end())) << text;
  EXPECT_LT(fields.back(), text.find("\"motor_1\""));
  EXPECT_TRUE(Contains(text, "\"ssp_deg\": [\n")) << text;
  EXPECT_EQ(text.back(), '\n');
  EXPECT_EQ(FormatMetricsJson(Metrics()), text);  // deterministic
}

TEST(MetricsJsonTest, RoundTripIsExact) {
  ScratchDir dir;
  const TraceMetrics metrics = Metrics();
  const std::string path = dir.File("metrics.json");
  WriteMetricsJson(path, metrics);
  const TraceMetrics back = ReadMetricsJson(path);
  EXPECT_EQ(back.controller, metrics.controller);
  EXPECT_EQ(back.scenario, metrics.scenario);
  EXPECT_EQ(back.status, metrics.status);
  ASSERT_EQ(back.subsystems.size(), metrics.subsystems.size());
  for (const auto& [name, m] : metrics.subsystems) ExpectSame(m, back.subsystems.at(name));
  EXPECT_EQ(dir.Entries(), std::vector<std::string>{"metrics.json"});
}

TEST(MetricsJsonTest, NonFiniteMetricsBecomeNullAndReadAsNaN) {
  TraceMetrics metrics = Metrics();
  metrics.status = "diverged";
  metrics.subsystems["load_1"].rms_deg = std::numeric_limits<double>::infinity();
  metrics.subsystems["load_1"].sse.first = std::numeric_limits<double>::quiet_NaN();
  const std::string text = FormatMetricsJson(metrics);
  EXPECT_TRUE(Contains(text, "\"rms_deg\": null")) << text;
  const TraceMetrics back = ParseMetricsJson(text, "m.json");
  EXPECT_TRUE(std::isnan(back.subsystems.at("load_1").rms_deg));
  EXPECT_TRUE(std::isnan(back.subsystems.at("load_1").sse.first));
  EXPECT_EQ(back.status, "diverged");
}

TEST(MetricsJsonTest, ReaderRejectsMalformedFiles) {
  const std::string good = FormatMetricsJson(Metrics());
  auto replace = [&](const std::string& from, const std::string& to) {
    std::string text = good;
    text.replace(text.find(from), from.size(), to);
    return text;
  };
  EXPECT_TRUE(
      ThrowsInputError([&] { ParseMetricsJson(replace("\"status\"", "\"state\""), "m.json"); },
                       "m.json", 0, "state", "unknown key 'state'"));
  EXPECT_TRUE(ThrowsInputError([&] { ParseMetricsJson(replace("\"ctp_s\"", "\"ctp\""), "m.json"); },
                               "m.json", 0, "subsystems.load_1.ctp", "unknown key 'ctp'"));
  EXPECT_TRUE(ThrowsInputError([&] { ParseMetricsJson(replace("\"ok\"", "3"), "m.json"); },
                               "m.json", 0, "status", "expected a string"));
  EXPECT_TRUE(ThrowsInputError(
      [&] {
        ParseMetricsJson("{\"controller\": \"nina\", \"scenario\": \"s\", \"status\": \"ok\"}",
                         "m.json");
      },
      "m.json", 0, "subsystems", "missing required key 'subsystems'"));
  EXPECT_TRUE(ThrowsInputError(
      [&] { ParseMetricsJson("{\n  \"controller\": \"nina\",\n  oops\n}", "m.json"); }, "m.json", 3,
      "", "JSON syntax error"));
  ScratchDir dir;
  const std::string missing = dir.File("none.json");
  EXPECT_TRUE(
      ThrowsInputError([&] { ReadMetricsJson(missing); }, missing, 0, "", "does not exist"));
}

}  // namespace
}  // namespace ninatune::io
