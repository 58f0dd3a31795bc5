// The validation free run restarted every `validation_horizon` (identification/validation.h):
// each window is measured against the constant-velocity extrapolation from its start, so the
// true plant scores near 100 % and a wrong inertia scores clearly less; horizon 0 is the one
// free run over the whole log, as before.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "identification/experiment_log.h"
#include "identification/experiment_spec.h"
#include "identification/preprocessing.h"
#include "identification/synthetic_log.h"
#include "identification/validation.h"
#include "src/io/plant_file.h"

namespace ninatune::identification {
namespace {

struct Inputs {
  ExperimentLog log;
  KnownConstants constants;
  PreprocessedLog filtered;
  std::vector<double> truth;
};

Inputs TruthInputs() {
  const auto rig = std::get<models::FlexibleJointRig<double>>(
      io::LoadPlantFile(std::string(NINATUNE_SOURCE_DIR) + "/configs/identification/rig_2kg_truth.yaml").model);
  ExcitationSpec e;
  e.duration = 4.0;
  e.ramp_time = 0.5;
  e.load_encoder_counts = 65536;
  e.motor_encoder_counts = 4096;
  Inputs in;
  in.log = ParseExperimentLog(SynthesizeRigLog(rig, e, 21), "horizon.csv", ModelKind::kRig, ExperimentSpec{});
  in.constants = ResolveConstants(ModelKind::kRig, {in.log}, ExperimentSpec{}, std::nullopt);
  in.filtered = Preprocess(in.log, ModelKind::kRig, PreprocessingSpec{}, in.constants);
  in.truth.assign(11, 0.0);
  rig.parameters().ToArray(in.truth.data());
  return in;
}

double Fit(const ValidationResult& v, const std::string& channel) {
  for (const ChannelValidation& c : v.channels) {
    if (c.name == channel) return c.fit_percent;
  }
  ADD_FAILURE() << channel;
  return 0.0;
}

TEST(ValidationHorizonTest, WindowsScoreTheTruthHighAndAWrongInertiaLow) {
  const Inputs in = TruthInputs();
  const ValidationResult truth = Validate(ModelKind::kRig, in.log, in.filtered, in.constants, in.truth, 0.5);
  EXPECT_EQ(truth.horizon, 0.5);
  std::vector<double> wrong = in.truth;
  wrong[0] *= 1.5;  // J_load
  const ValidationResult off = Validate(ModelKind::kRig, in.log, in.filtered, in.constants, wrong, 0.5);
  for (const char* channel : {"q_load", "q_motor"}) {
    EXPECT_GE(Fit(truth, channel), 90.0) << channel;
    EXPECT_LT(Fit(off, channel), Fit(truth, channel) - 10.0) << channel;  // 98 against 82-84 %
  }
}

// Each window starts from the filtered state at its own first sample (the filtered log's
// index 0 is raw sample 2): the simulated angle there is the filtered measurement.
TEST(ValidationHorizonTest, EveryWindowStartsFromTheFilteredStateAtItsFirstSample) {
  const Inputs in = TruthInputs();
  for (const double horizon : {0.0, 0.5}) {
    const ValidationResult v = Validate(ModelKind::kRig, in.log, in.filtered, in.constants, in.truth, horizon);
    ASSERT_EQ(v.time.size(), in.filtered.size());
    const std::size_t window =
        horizon > 0.0 ? static_cast<std::size_t>(std::lround(horizon / in.log.sample_time)) : v.time.size();
    for (std::size_t j = 0; j < v.time.size(); j += window) {
      EXPECT_EQ(v.time[j], in.filtered.at("t")[j]) << j;
      EXPECT_DOUBLE_EQ(v.channels[0].simulated[j], in.filtered.at("q_load")[j]) << horizon << " " << j;
      EXPECT_DOUBLE_EQ(v.channels[1].simulated[j], in.filtered.at("q_motor")[j]) << horizon << " " << j;
    }
  }
}

TEST(ValidationHorizonTest, ZeroIsTheFreeRunOverTheWholeLog) {
  const Inputs in = TruthInputs();
  const ValidationResult whole = Validate(ModelKind::kRig, in.log, in.filtered, in.constants, in.truth);
  const ValidationResult zero = Validate(ModelKind::kRig, in.log, in.filtered, in.constants, in.truth, 0.0);
  ASSERT_EQ(whole.channels.size(), zero.channels.size());
  for (std::size_t c = 0; c < whole.channels.size(); ++c) {
    EXPECT_EQ(whole.channels[c].fit_percent, zero.channels[c].fit_percent);
    EXPECT_EQ(whole.channels[c].simulated, zero.channels[c].simulated);
  }
  EXPECT_EQ(zero.horizon, 0.0);
  // A spec key, positive seconds.
  EXPECT_EQ(ParseExperimentSpec("identification:\n  validation_horizon: 0.5\n", "h.yaml").validation_horizon, 0.5);
  EXPECT_ANY_THROW(ParseExperimentSpec("identification:\n  validation_horizon: -1\n", "h.yaml"));
}

// A free run that diverges scores, say, -3.89e+118 %: the terminal line prints it in four
// significant digits, not the 120 of fixed point; ordinary fits keep two decimals.
TEST(ValidationHorizonTest, ADivergedFitPercentPrintsInFourDigits) {
  EXPECT_EQ(FitPercentText(-3.8903310671789799e118), "-3.89e+118");
  EXPECT_EQ(FitPercentText(97.1234), "97.12");
  EXPECT_EQ(FitPercentText(-12345.678), "-12345.68");
  EXPECT_EQ(FitPercentText(-2.5e6), "-2.5e+06");
  EXPECT_EQ(FitPercentText(std::nan("")), "nan");
}

// The whiteness of a residual: a diverged run's residual (growing to 1e170, whose squares
// overflow) is as correlated as a residual gets, 20 lags of 20 outside the band (it printed
// "residual white": its sums were inf and every comparison with their NaN ratio false); one
// that is not finite, or constant, has no autocorrelation to test: neither white nor counted.
TEST(ValidationHorizonTest, ADivergedOrConstantResidualIsNotCalledWhite) {
  const int n = 500;
  const std::vector<double> measured(n, 0.0), offset(n, 0.25);
  std::vector<double> diverged(n), ramp(n);
  for (int i = 0; i < n; ++i) {
    diverged[i] = std::pow(10.0, 150.0 + 0.04 * i);  // 1e150 .. 1e170
    ramp[i] = 1e-3 * i;
  }
  const ChannelValidation d = CompareChannel("q_load", measured, diverged);
  EXPECT_TRUE(d.whiteness_measured);
  EXPECT_FALSE(d.white);
  EXPECT_EQ(d.lags_outside, 20);
  diverged.back() = INFINITY;
  const ChannelValidation inf = CompareChannel("q_load", measured, diverged);
  EXPECT_FALSE(inf.whiteness_measured);
  EXPECT_FALSE(inf.white);
  const ChannelValidation c = CompareChannel("q_load", measured, offset);
  EXPECT_FALSE(c.whiteness_measured);
  EXPECT_FALSE(c.white);
  // a constant that is not a binary fraction is constant too
  const std::vector<double> tenth(n, 0.1);
  EXPECT_FALSE(CompareChannel("q_load", measured, tenth).whiteness_measured);
  std::vector<double> nan_run = ramp;
  nan_run[100] = std::nan("");
  EXPECT_FALSE(CompareChannel("q_load", measured, nan_run).whiteness_measured);
  // A ramp's residual is as correlated as a residual gets: 20 lags of 20 outside, at 0.5 and at
  // 5e153 at most alike (the sums are of the residual over its largest magnitude).
  const ChannelValidation r = CompareChannel("q_load", measured, ramp);
  EXPECT_TRUE(r.whiteness_measured);
  EXPECT_FALSE(r.white);
  EXPECT_EQ(r.lags_outside, 20);
  std::vector<double> huge_ramp = ramp;
  for (double& v : huge_ramp) v *= 1e154;  // squares summing past 1e308
  const ChannelValidation h = CompareChannel("q_load", measured, huge_ramp);
  EXPECT_TRUE(h.whiteness_measured);
  EXPECT_EQ(h.lags_outside, 20);
}

}  // namespace
}  // namespace ninatune::identification
