// Every export format carries the gains' slowest safe sample period in its provenance (from
// the stability block that `tune` writes, tuners/sample_rate.h).
#include <gtest/gtest.h>

#include <string>

#include "src/io/gains_file.h"
#include "tests/tuners/tuner_test_util.h"
#include "tuners/export_formats.h"

namespace ninatune::tuners {
namespace {

// The shipped gains' stability block without its own max_safe_sample_time line.
io::GainsFile WithoutSampleRate() {
  io::GainsFile gains = io::LoadGainsFile(testing::Source("configs/gains/rig_tuned.yaml"));
  std::string& s = gains.stability_yaml;
  const std::size_t at = s.find("max_safe_sample_time:");
  if (at != std::string::npos) s.erase(s.rfind('\n', at) + 1, s.find('\n', at) - s.rfind('\n', at));
  return gains;
}

TEST(ExportSampleRateTest, EveryFormatCarriesMaxSafeSampleTime) {
  io::GainsFile gains = WithoutSampleRate();
  gains.stability_yaml += "\nmax_safe_sample_time: 0.00125  # s; 0.0013 s fails (5 % resolution)\n";
  ExportInfo info;
  info.source_path = "rig_tuned.yaml";
  info.toolkit_version = "test";
  info.verification = "stability block: holds";
  for (const char* format : {"yaml", "json", "c-header", "ros2"}) {
    const std::string text = FormatExport(gains, ParseExportFormat(format), info);
    const std::string key = std::string(format) == "json" ? "\"max_safe_sample_time\": 0.00125"
                                                          : "max_safe_sample_time: 0.00125";
    EXPECT_NE(text.find(key), std::string::npos) << format << "\n" << text;
  }
  // Unknown (null) stays null, never a number.
  io::GainsFile unknown = WithoutSampleRate();
  unknown.stability_yaml += "\nmax_safe_sample_time: null  # unknown: no bound\n";
  EXPECT_NE(FormatExport(unknown, ParseExportFormat("json"), info)
                .find("\"max_safe_sample_time\": null"),
            std::string::npos);
}

}  // namespace
}  // namespace ninatune::tuners
