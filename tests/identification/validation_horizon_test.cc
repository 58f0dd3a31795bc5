// The validation free run restarted every `validation_horizon` (identification/validation.h):
// each window is measured against the constant-velocity extrapolation from its start, so the
// true plant scores near 100 % and a wrong inertia scores clearly less; horizon 0 is the one
// free run over the whole log, as before.
#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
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

// The whiteness of a residual. Diverged free runs printed "residual white": KUKA axis 3 A with
// its angles shifted (RMSE 4.8e114, finite: 1 lag of 20 outside, since a window that explodes
// within a few samples decides the autocorrelation), and a residual growing to 1e170 (its sum
// of squares inf, every comparison with the NaN ratio false: 0 lags). Neither is tested now,
// nor is a constant residual or one with a NaN; a large but finite, spread sum of squares is
// (a ramp's residual: 20 lags of 20 outside at any scale).
TEST(ValidationHorizonTest, ADivergedOrConstantResidualIsNotCalledWhite) {
  const int n = 500;
  const std::vector<double> measured(n, 0.0), offset(n, 0.25), tenth(n, 0.1);
  std::vector<double> diverged(n), explosive(n, 0.0), finite_explosive(n, 1e-3), ramp(n);
  for (int i = 0; i < n; ++i) {
    diverged[i] = std::pow(10.0, 150.0 + 0.04 * i);  // 1e150 .. 1e170
    ramp[i] = 1e-3 * i;
  }
  for (int i = 0; i < 5; ++i) {
    explosive[n - 5 + i] = std::pow(10.0, 260.0 + 10.0 * i);        // RMSE inf
    finite_explosive[n - 5 + i] = std::pow(10.0, 74.0 + 10.0 * i);  // RMSE 4.9e112
  }
  EXPECT_TRUE(std::isfinite(CompareChannel("q_load", measured, finite_explosive).rmse));
  for (const std::vector<double>* run : std::initializer_list<const std::vector<double>*>{
           &diverged, &explosive, &finite_explosive, &offset, &tenth}) {
    const ChannelValidation c = CompareChannel("q_load", measured, *run);
    EXPECT_FALSE(c.whiteness_measured) << c.rmse;
    EXPECT_FALSE(c.white) << c.rmse;
  }
  EXPECT_FALSE(std::isfinite(CompareChannel("q_load", measured, diverged).rmse));
  std::vector<double> nan_run = ramp;
  nan_run[100] = std::nan("");
  EXPECT_FALSE(CompareChannel("q_load", measured, nan_run).whiteness_measured);
  for (const double scale : {1.0, 1e100}) {
    std::vector<double> scaled = ramp;
    for (double& v : scaled) v *= scale;
    const ChannelValidation r = CompareChannel("q_load", measured, scaled);
    EXPECT_TRUE(r.whiteness_measured) << scale;
    EXPECT_FALSE(r.white) << scale;
    EXPECT_EQ(r.lags_outside, 20) << scale;
  }
}

}  // namespace
}  // namespace ninatune::identification
