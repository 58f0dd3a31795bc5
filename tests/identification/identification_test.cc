// Tests of identification/: log checks, constants, preprocessing, equation error and output
// error on seeded synthetic logs, the numerical faults (no excitation, not identifiable,
// non-finite shooting, no convergence, unstable or invalid estimates, and the zero-friction
// case that is not a fault), and the EMPS benchmark.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "identification/equation_error.h"
#include "identification/experiment_log.h"
#include "identification/identify.h"
#include "identification/output_error.h"
#include "identification/preprocessing.h"
#include "identification/synthetic_log.h"
#include "src/core/input_error.h"
#include "tests/identification/truth_rig.h"
#include "tests/identification/one_way_axis_log.h"
#include "tests/io/io_test_util.h"

namespace ninatune::identification {
namespace {

// The paper's Table 5 rig (2 kg load; no friction, configs/plants/rig_2kg.yaml) with the
// given load inertia.
models::FlexibleJointRig<double> Table5Rig(double j_load = 1.09) {
  models::RigParameters<double> p;
  p.J_load = j_load;
  p.b_load = 0.0;
  p.g_load = 15.12;
  p.k_s = 927.0;
  p.k_d = 1.54;
  p.J_motor = 4.65e-4;
  p.b_motor = 0.0;
  p.tau_c_motor = 0.0;
  return models::FlexibleJointRig<double>(p, {50.0, 0.05});
}

// The sensors of a synthetic log: exact, or quantised encoders and a noisy, offset torque
// sensor.
enum class Sensors { kExact, kReal };

ExcitationSpec ShortExcitation(Sensors sensors) {
  ExcitationSpec e;
  e.duration = 6.0;
  e.ramp_time = 1.0;
  e.substeps = 4;
  if (sensors == Sensors::kReal) {
    e.load_encoder_counts = 65536;
    e.motor_encoder_counts = 4096;
    e.torque_sensor_std = 0.05;
    e.torque_sensor_offset = 0.15;
  }
  return e;
}

std::string ExpectInputError(const std::string& text) {
  try {
    ParseExperimentLog(text, "log.csv", ModelKind::kRig, ExperimentSpec{});
  } catch (const core::InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError for:\n" << text.substr(0, 200);
  return "";
}

std::string GoodRows(int n, double dt = 1e-3) {
  std::string out;
  for (int i = 0; i < n; ++i) {
    out += std::to_string(i * dt) + "," + std::to_string(0.1 * std::sin(i * 0.01)) + "," +
           std::to_string(5.0 * std::sin(i * 0.01)) + ",0.1\n";
  }
  return out;
}

TEST(IdentificationLogTest, ReadsMetadataAndColumns) {
  const ExperimentLog log = ParseExperimentLog("# gear_ratio: 50\n# a comment here\nt,q_load,q_motor,tau_motor\n" + GoodRows(60),
                                               "log.csv", ModelKind::kRig, ExperimentSpec{});
  EXPECT_EQ(log.metadata.at("gear_ratio"), "50");
  EXPECT_EQ(log.size(), 60u);
  EXPECT_FALSE(log.has("tau_load"));
  EXPECT_NEAR(log.sample_time, 1e-3, 1e-12);
}

TEST(IdentificationLogTest, EveryCheckNamesFileRowAndColumn) {
  const std::string header = "t,q_load,q_motor,tau_motor\n";
  // Missing column.
  EXPECT_NE(ExpectInputError("t,q_load,tau_motor\n0,0,0\n").find("q_motor"), std::string::npos);
  // Non-finite value on data line 3 (file line 4).
  std::string rows = GoodRows(60);
  std::string bad = header + "0,0,0,0\n0.001,nan,0,0\n" + rows.substr(rows.find('\n', rows.find('\n') + 1) + 1);
  std::string msg = ExpectInputError(bad);
  EXPECT_NE(msg.find("log.csv:3"), std::string::npos) << msg;
  EXPECT_NE(msg.find("q_load"), std::string::npos) << msg;
  // Time not strictly increasing.
  msg = ExpectInputError(header + "0,0,0,0\n0,0,0,0\n" + GoodRows(60));
  EXPECT_NE(msg.find("log.csv:3"), std::string::npos) << msg;
  EXPECT_NE(msg.find("increase"), std::string::npos) << msg;
  // Jitter: one step of 1.5 ms among 1 ms steps.
  std::string jitter = header;
  for (int i = 0; i < 60; ++i) jitter += std::to_string(i * 1e-3 + (i >= 30 ? 5e-4 : 0.0)) + ",0,0,0\n";
  msg = ExpectInputError(jitter);
  EXPECT_NE(msg.find("not uniform"), std::string::npos) << msg;
  EXPECT_NE(msg.find(":32:"), std::string::npos) << msg;
  // Implausible range.
  msg = ExpectInputError(header + "0,0,0,5000\n" + GoodRows(60).substr(GoodRows(60).find('\n') + 1));
  EXPECT_NE(msg.find("plausible range"), std::string::npos) << msg;
  EXPECT_NE(msg.find("tau_motor"), std::string::npos) << msg;
  // Too short.
  msg = ExpectInputError(header + GoodRows(10));
  EXPECT_NE(msg.find("at least"), std::string::npos) << msg;
}

TEST(IdentificationLogTest, ConstantsConflictAndMissingAreErrors) {
  const ExperimentLog with = ParseExperimentLog("# gear_ratio: 50\nt,q_load,q_motor,tau_motor\n" + GoodRows(60),
                                                "a.csv", ModelKind::kRig, ExperimentSpec{});
  const ExperimentLog without = ParseExperimentLog("t,q_load,q_motor,tau_motor\n" + GoodRows(60), "b.csv",
                                                   ModelKind::kRig, ExperimentSpec{});
  EXPECT_DOUBLE_EQ(ResolveConstants(ModelKind::kRig, {with}, {}, std::nullopt).gear_ratio, 50.0);
  EXPECT_DOUBLE_EQ(ResolveConstants(ModelKind::kRig, {with}, {}, 50.0).gear_ratio, 50.0);
  try {
    ResolveConstants(ModelKind::kRig, {with}, {}, 100.0);
    ADD_FAILURE() << "conflict not reported";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("conflicts"), std::string::npos);
  }
  try {
    ResolveConstants(ModelKind::kRig, {without}, {}, std::nullopt);
    ADD_FAILURE() << "missing gear ratio not reported";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--gear-ratio"), std::string::npos);
  }
}

// MATLAB's decimate(x, 10): 8th-order Chebyshev I, 0.05 dB ripple, edge 0.08 of the Nyquist
// frequency, zero phase (the ripple counts twice: -0.1 dB at the edge, a DC gain of
// 10^(-0.1/20)); the samples kept end with the last one; a tone in the band that would
// alias (0.1 of the Nyquist frequency, the decimated Nyquist) is down by 46 dB.
TEST(IdentificationPreprocessingTest, ChebyshevDecimateIsMatlabsDecimate) {
  const std::size_t n = 4003;
  std::vector<double> constant(n, 2.0), slow(n), fast(n), index(n);
  for (std::size_t i = 0; i < n; ++i) {
    // Peaks on kept samples (2 + 10 k) so that the kept samples' peak is the amplitude.
    slow[i] = std::cos(M_PI * 0.01 * (i - 2.0));  // 0.01 of Nyquist: passband
    fast[i] = std::cos(M_PI * 0.1 * (i - 2.0));
    index[i] = static_cast<double>(i);
  }
  const std::vector<double> c = ChebyshevDecimate(constant, 10);
  ASSERT_EQ(c.size(), 401u);  // ceil(4003 / 10)
  for (const double v : c) EXPECT_NEAR(v, 2.0 * std::pow(10.0, -0.1 / 20.0), 1e-9);
  // Kept samples 2, 12, ..., 4002 (MATLAB's nbeg = 3, 1-based): a ramp comes out as its
  // indices (times the DC gain); a sample off would be 1 off (the ends' start-up transient
  // stays below 0.25 from the tenth kept sample on).
  const std::vector<double> r = ChebyshevDecimate(index, 10);
  for (std::size_t k = 10; k + 10 < r.size(); ++k) {
    EXPECT_NEAR(r[k] / std::pow(10.0, -0.1 / 20.0), 2.0 + 10.0 * k, 0.25);
  }
  const std::vector<double> s = ChebyshevDecimate(slow, 10);
  const std::vector<double> f = ChebyshevDecimate(fast, 10);
  double slow_peak = 0.0, fast_peak = 0.0;
  for (std::size_t k = 60; k + 60 < s.size(); ++k) {  // away from the ends
    slow_peak = std::max(slow_peak, std::abs(s[k]));
    fast_peak = std::max(fast_peak, std::abs(f[k]));
  }
  EXPECT_NEAR(20.0 * std::log10(slow_peak), -0.0295, 0.005);
  EXPECT_LT(20.0 * std::log10(fast_peak), -45.0);
  EXPECT_GT(20.0 * std::log10(fast_peak), -48.0);
}

TEST(IdentificationPreprocessingTest, ZeroPhaseFilterHasNoLag) {
  std::vector<double> x(2000);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = std::sin(2.0 * M_PI * 2.0 * i * 1e-3);
  const std::vector<double> y = ZeroPhaseLowPass(x, 1e-3, 50.0, 4);
  for (std::size_t i = 200; i < 1800; ++i) EXPECT_NEAR(y[i], x[i], 1e-4);
}

IdentifyResult IdentifySynthetic(const io::testing::ScratchDir& dir, Sensors sensors, std::uint64_t seed, const std::string& name) {
  const std::string path = dir.Write(name, SynthesizeRigLog(TruthRig(), ShortExcitation(sensors), seed));
  IdentifyOptions options;
  options.logs = {path};
  options.output_error = true;
  return Identify(options);
}

void ExpectNear(const IdentifyResult& r, double tolerance, const std::string& skip = "") {
  double truth[8];
  TruthRig().parameters().ToArray(truth);
  for (int j = 0; j < 8; ++j) {
    if (r.parameters[j].name == skip) continue;
    EXPECT_NEAR(r.parameters[j].value / truth[j], 1.0, tolerance) << r.parameters[j].name;
  }
}

TEST(IdentificationRecoveryTest, NoiseFreeOutputErrorWithinHalfPercent) {
  // The full pipeline (equation-error start, then output error): every parameter, b_load
  // and tau_c_motor included, within 0.5 %. (The equation error alone misses b_motor on a
  // 6 s log: the filtered accelerations distort the tiny motor-friction torque.)
  const io::testing::ScratchDir dir;
  const IdentifyResult r = IdentifySynthetic(dir, Sensors::kExact, 1, "clean.csv");
  EXPECT_EQ(r.output_error.status, FitStatus::kConverged) << r.output_error.message;
  ExpectNear(r, 0.005);
}

TEST(IdentificationRecoveryTest, NoisyQuantisedOutputErrorWithinFivePercent) {
  const io::testing::ScratchDir dir;
  const IdentifyResult r = IdentifySynthetic(dir, Sensors::kReal, 3, "noisy.csv");
  EXPECT_EQ(r.output_error.status, FitStatus::kConverged) << r.output_error.message;
  ExpectNear(r, 0.05);
  EXPECT_NEAR(r.parameters[8].value, 0.15, 0.02);  // torque sensor offset
}

// From a +-50 % start (J_load and g_load at 1.5x, k_s and J_motor at half, k_d at 1.5x)
// the two-stage multiple shooting (0.05 s, then 0.2 s segments) still finds the truth.
TEST(IdentificationRecoveryTest, OutputErrorFromFiftyPercentStartConverges) {
  const io::testing::ScratchDir dir;
  const std::string path = dir.Write("oe.csv", SynthesizeRigLog(TruthRig(), ShortExcitation(Sensors::kReal), 5));
  const std::string spec = dir.Write("oe.yaml",
      "identification:\n  parameters:\n    J_load: {initial: 1.875}\n    k_s: {initial: 425}\n"
      "    g_load: {initial: 24.75}\n    J_motor: {initial: 2.6e-4}\n    k_d: {initial: 2.7}\n");
  IdentifyOptions options;
  options.logs = {path};
  options.spec_path = spec;
  const IdentifyResult r = Identify(options);
  EXPECT_EQ(r.output_error.status, FitStatus::kConverged) << r.output_error.message;
  ExpectNear(r, 0.05);
}

// Over 50 noisy, quantised replicates, each at its own set point (0.6 + 0.0004 r rad: its own
// trajectory and encoder quantisation error), the default fit's 95 % intervals cover the truth
// 85-99 % of the time, pooled over the ten parameters (q_load_offset too); 3 s logs at 2 ms.
TEST(IdentificationUncertaintyTest, NinetyFivePercentIntervalsCoverTheTruth) {
  const io::testing::ScratchDir dir;
  double truth[10];
  TruthRig().parameters().ToArray(truth);
  truth[8] = 0.15;
  truth[9] = 0.0;  // q_load_offset: the generator's encoders share their zero
  ExcitationSpec e = ShortExcitation(Sensors::kReal);
  e.duration = 3.0;
  e.ramp_time = 0.5;
  int covered = 0, total = 0;
  std::vector<int> per_parameter(10, 0);
  std::vector<double> sum_error2(10, 0.0), sum_sigma2(10, 0.0);
  for (int replicate = 0; replicate < 50; ++replicate, e.set_point += 0.0004) {
    const std::string path = dir.Write("cover.csv", SynthesizeRigLog(TruthRig(), e, 100 + replicate));
    IdentifyOptions options;
    options.logs = {path};
    const IdentifyResult r = Identify(options);
    for (int j = 0; j < 10; ++j) {
      const ParameterEstimate& p = r.parameters[j];
      const bool in = p.lower95 <= truth[j] && truth[j] <= p.upper95;
      covered += in ? 1 : 0;
      per_parameter[j] += in ? 1 : 0;
      sum_error2[j] += std::pow(p.value - truth[j], 2);
      sum_sigma2[j] += p.sigma * p.sigma;
      ++total;
    }
  }
  const double coverage = 100.0 * covered / total;
  std::string detail;
  for (int j = 0; j < 10; ++j) {
    detail += " " + std::to_string(per_parameter[j]);
  }
  detail += "; RMS error / RMS sigma:";
  for (int j = 0; j < 10; ++j) {
    char buffer[16];
    std::snprintf(buffer, sizeof buffer, " %.2f", std::sqrt(sum_error2[j] / sum_sigma2[j]));
    detail += buffer;
  }
  std::printf("[ coverage ] pooled %.1f %% (per parameter of 50:%s)\n", coverage, detail.c_str());
  EXPECT_GE(coverage, 85.0) << detail;
  EXPECT_LE(coverage, 99.0) << detail;
}

// A 3 s noisy log of the truth rig, preprocessed, with the output error started at the truth
// (sensor offset 0.15 N m, no encoder offset): the inputs of the covariance tests.
struct TruthFitInputs {
  std::string text;
  ExperimentLog log;
  KnownConstants constants;
  PreprocessedLog filtered;
  std::vector<ParameterStart> start;

  OutputErrorResult Fit(const OutputErrorOptions& options) const {
    return FitOutputError(ModelKind::kRig, {log}, {filtered}, constants, start, options);
  }
};

TruthFitInputs ShortTruthFitInputs(std::uint64_t seed, const std::string& name) {
  ExcitationSpec e = ShortExcitation(Sensors::kReal);
  e.duration = 3.0;
  e.ramp_time = 0.5;
  TruthFitInputs in;
  in.text = SynthesizeRigLog(TruthRig(), e, seed);
  in.log = ParseExperimentLog(in.text, name, ModelKind::kRig, ExperimentSpec{});
  in.constants = ResolveConstants(ModelKind::kRig, {in.log}, {}, std::nullopt);
  in.filtered = Preprocess(in.log, ModelKind::kRig, PreprocessingSpec{});
  double truth[11];
  TruthRig().parameters().ToArray(truth);
  truth[8] = 0.15;
  truth[9] = 0.0;
  truth[10] = 0.0;  // tau_load_bias: the truth rig hangs at q = 0 (held, as load_bias: off)
  in.start.resize(11);
  for (int j = 0; j < 11; ++j) in.start[j].value = truth[j];
  in.start[10].fixed = true;
  return in;
}

// The shooting states start at their own sample: Preprocess drops two samples at each end,
// so the filtered log's index i is the log's sample i + 2. At the truth, with no solve, the
// segments' outputs and joins then differ from the data by the sensor noise and the filter's
// error alone. sqrt(2 cost / residuals) of the first solve's start, measured with the states
// read s samples late: 5.0 (s = 0), 8.2 (s = 1 early or late), 14.0 (s = 2, the index taken
// as the log's sample): the bound is between the right sample and one off.
TEST(IdentificationRecoveryTest, ShootingStatesStartAtTheirOwnSample) {
  const TruthFitInputs in = ShortTruthFitInputs(22, "start.csv");
  OutputErrorOptions options;
  options.max_iterations = 0;
  options.compute_covariance = false;
  const OutputErrorResult r = in.Fit(options);
  ASSERT_GT(r.num_residuals, 0u);
  const double rms = std::sqrt(2.0 * r.initial_cost / static_cast<double>(r.num_residuals));
  std::printf("[ start ] sqrt(2 cost / N) at the truth: %.3f\n", rms);
  EXPECT_LT(rms, 6.5);
}

// The two covariance paths agree: ceres::Covariance (sparse QR of the whole Jacobian) and
// the inverse Schur complement of J^T J with the shooting states eliminated.
TEST(IdentificationUncertaintyTest, SchurComplementMatchesCeresCovariance) {
  const TruthFitInputs in = ShortTruthFitInputs(21, "schur.csv");
  OutputErrorOptions ceres_path, schur_path;
  schur_path.ceres_covariance_max_residuals = 0;
  const OutputErrorResult a = in.Fit(ceres_path);
  const OutputErrorResult b = in.Fit(schur_path);
  ASSERT_LE(a.num_residuals, ceres_path.ceres_covariance_max_residuals);
  for (int j = 0; j < 10; ++j) {
    EXPECT_NEAR(b.parameters[j].sigma / a.parameters[j].sigma, 1.0, 1e-3) << a.parameters[j].name;
  }
}

// `uncertainty: white` is the inverse information alone (sigma = white_sigma); the default
// sandwich (hac) of the same fit keeps that as white_sigma and, on a model-exact log (white
// residuals but for quantisation), stays within a factor 0.5-1.5 of it. The plant file
// records the method.
TEST(IdentificationUncertaintyTest, WhiteIsTheInverseInformationAndHacIsRecorded) {
  const io::testing::ScratchDir dir;
  const TruthFitInputs in = ShortTruthFitInputs(31, "hac.csv");
  OutputErrorOptions white_options, hac_options;
  white_options.uncertainty = UncertaintyMethod::kWhite;
  const OutputErrorResult white = in.Fit(white_options);
  const OutputErrorResult hac = in.Fit(hac_options);
  EXPECT_EQ(white.uncertainty, UncertaintyMethod::kWhite);
  EXPECT_EQ(hac.uncertainty, UncertaintyMethod::kHac);
  for (int j = 0; j < 10; ++j) {
    const std::string& name = white.parameters[j].name;
    EXPECT_NEAR(white.parameters[j].white_sigma / white.parameters[j].sigma, 1.0, 1e-12) << name;
    EXPECT_NEAR(hac.parameters[j].white_sigma / white.parameters[j].sigma, 1.0, 1e-9) << name;
    EXPECT_GT(hac.parameters[j].sigma / white.parameters[j].sigma, 0.5) << name;
    EXPECT_LT(hac.parameters[j].sigma / white.parameters[j].sigma, 1.5) << name;
  }
  // The eigenvalues of H Sigma (multi_start.h's lambdas): 1 for the inverse information, near
  // 1 for the sandwich of a model-exact log.
  ASSERT_EQ(white.variance_inflation.size(), 10u);
  for (const double l : white.variance_inflation) EXPECT_NEAR(l, 1.0, 1e-9);
  ASSERT_EQ(hac.variance_inflation.size(), 10u);
  for (const double l : hac.variance_inflation) {
    EXPECT_GT(l, 0.1);
    EXPECT_LT(l, 4.0);
  }
  const std::string path = dir.Write("hac_id.csv", in.text);
  IdentifyOptions options;
  options.logs = {path};
  const IdentifyResult r = Identify(options);
  ASSERT_TRUE(r.faults.empty()) << FormatFaults(r.faults);
  EXPECT_NE(r.plant.identification_yaml.find("uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: "),
            std::string::npos) << r.plant.identification_yaml;
}

// A log without motion (no excitation, the rig hanging still) is a no_excitation fault: no
// fit runs, no plant is made, and the fault is the data's (exit 2 in the CLI).
TEST(IdentificationFaultTest, LogWithoutMotionIsNoExcitation) {
  const io::testing::ScratchDir dir;
  ExcitationSpec e = ShortExcitation(Sensors::kReal);
  e.amplitude = 0.0;
  e.set_point = 0.0;
  const std::string path = dir.Write("still.csv", SynthesizeRigLog(TruthRig(), e, 1));
  IdentifyOptions options;
  options.logs = {path};
  const IdentifyResult r = Identify(options);
  ASSERT_EQ(r.faults.size(), 1u) << FormatFaults(r.faults);
  EXPECT_EQ(r.faults[0].kind, FaultKind::kNoExcitation);
  EXPECT_TRUE(IsDataFault(r.faults[0].kind));
  EXPECT_NE(r.faults[0].message.find("no motion"), std::string::npos) << r.faults[0].message;
  EXPECT_TRUE(r.parameters.empty());
  EXPECT_TRUE(r.plant.identification_yaml.empty());
  EXPECT_EQ(r.output_error.residual_evaluations, 0);  // nothing was fitted
}

void ExpectCoulombAndOffsetNotIdentifiable(const IdentifyResult& r, const std::string& columns) {
  ASSERT_EQ(r.faults.size(), 1u) << FormatFaults(r.faults);
  const IdentificationFault& f = r.faults[0];
  EXPECT_EQ(f.kind, FaultKind::kNotIdentifiable);
  EXPECT_EQ(f.parameters, (std::vector<std::string>{"F_c", "offset"}));
  EXPECT_NE(f.message.find("F_c, offset are not identifiable from this log"), std::string::npos)
      << f.message;
  EXPECT_NE(f.message.find(columns + " are collinear"), std::string::npos) << f.message;
  EXPECT_TRUE(r.plant.identification_yaml.empty());
}

TEST(IdentificationFaultTest, CollinearColumnsAreNotIdentifiableInBothMethods) {
  const io::testing::ScratchDir dir;
  const std::string path = dir.Write("oneway.csv", testing::OneWayRigidAxisLog());
  IdentifyOptions options;
  options.model = ModelKind::kRigidAxis;
  options.logs = {path};
  options.output_error = false;
  ExpectCoulombAndOffsetNotIdentifiable(Identify(options), "regressors");
  options.output_error = true;
  const IdentifyResult oe = Identify(options);
  ExpectCoulombAndOffsetNotIdentifiable(oe, "Jacobian columns");
  EXPECT_EQ(oe.output_error.status, FitStatus::kConverged);
  EXPECT_GT(oe.output_error.residual_evaluations, 0);
}

// Fixing one of the pair in the spec makes the rest identifiable: M, F_v and the offset come
// back from the noise-free log.
TEST(IdentificationFaultTest, FixingOneOfACollinearPairRemovesTheFault) {
  const io::testing::ScratchDir dir;
  const std::string path = dir.Write("oneway_fixed.csv", testing::OneWayRigidAxisLog());
  const std::string spec = dir.Write(
      "oneway_fixed.yaml",
      "identification:\n  model: rigid_axis\n  method: equation_error\n"
      "  parameters:\n    F_c: {initial: 1.5, fixed: true}\n");
  IdentifyOptions options;
  options.model = ModelKind::kRigidAxis;
  options.logs = {path};
  options.spec_path = spec;
  const IdentifyResult r = Identify(options);
  EXPECT_TRUE(r.faults.empty()) << FormatFaults(r.faults);
  ASSERT_EQ(r.parameters.size(), 4u);
  EXPECT_NEAR(r.parameters[0].value, 2.0, 1e-3);   // M
  EXPECT_NEAR(r.parameters[1].value, 5.0, 1e-2);   // F_v
  EXPECT_NEAR(r.parameters[3].value, 0.3, 1e-2);   // offset
  EXPECT_NE(r.plant.identification_yaml.find("not_identifiable: 0"), std::string::npos);
}

// A clamped link (an inertia of 1e9 kg m^2 that the drive cannot move: the quantised load
// encoder reads 0 throughout): the link columns of the equation error are exactly zero.
TEST(IdentificationFaultTest, ZeroRegressorColumnsNameTheirParameters) {
  const io::testing::ScratchDir dir;
  models::RigParameters<double> p = TruthRig().parameters();
  p.J_load = 1e9;
  const std::string path = dir.Write(
      "clamped.csv", SynthesizeRigLog(models::FlexibleJointRig<double>(p, {50.0, 0.05}),
                                      ShortExcitation(Sensors::kReal), 2));
  IdentifyOptions options;
  options.logs = {path};
  options.output_error = false;
  const IdentifyResult r = Identify(options);
  std::vector<std::string> named;
  for (const IdentificationFault& f : r.faults) {
    EXPECT_EQ(f.kind, FaultKind::kNotIdentifiable) << f.message;
    ASSERT_EQ(f.parameters.size(), 1u) << f.message;
    EXPECT_NE(f.message.find("is zero throughout"), std::string::npos) << f.message;
    named.push_back(f.parameters[0]);
  }
  EXPECT_EQ(named, (std::vector<std::string>{"J_load", "b_load", "g_load"})) << FormatFaults(r.faults);
  for (int j = 0; j < 3; ++j) {
    EXPECT_FALSE(r.parameters[j].identifiable);
    EXPECT_TRUE(std::isnan(r.parameters[j].sigma));
  }
}

// A start far too stiff for RK4 at the log's period (k_s = 1e9: h omega is about 28) makes the
// shooting diverge at every trial: the fit fails, and the fault says why, with the count.
TEST(IdentificationFaultTest, DivergingShootingIsNonFiniteModelWithCounts) {
  const io::testing::ScratchDir dir;
  ExcitationSpec e = ShortExcitation(Sensors::kReal);
  e.duration = 3.0;
  e.ramp_time = 0.5;
  const std::string path = dir.Write("stiff.csv", SynthesizeRigLog(TruthRig(), e, 3));
  const std::string spec = dir.Write(
      "stiff.yaml", "identification:\n  parameters:\n    k_s: {initial: 1.0e9}\n");
  IdentifyOptions options;
  options.logs = {path};
  options.spec_path = spec;
  const IdentifyResult r = Identify(options);
  ASSERT_EQ(r.faults.size(), 1u) << FormatFaults(r.faults);
  EXPECT_EQ(r.faults[0].kind, FaultKind::kNonFiniteModel);
  EXPECT_FALSE(IsDataFault(r.faults[0].kind));
  EXPECT_EQ(r.output_error.status, FitStatus::kFailed);
  EXPECT_GT(r.output_error.non_finite_evaluations, 0);
  EXPECT_LE(r.output_error.non_finite_evaluations, r.output_error.residual_evaluations);
  EXPECT_NE(r.faults[0].message.find(std::to_string(r.output_error.non_finite_evaluations) + " of " +
                                     std::to_string(r.output_error.residual_evaluations)),
            std::string::npos)
      << r.faults[0].message;
  EXPECT_TRUE(r.plant.identification_yaml.empty());
}

TEST(IdentificationFaultTest, IterationLimitIsNoConvergence) {
  const io::testing::ScratchDir dir;
  ExcitationSpec e = ShortExcitation(Sensors::kReal);
  e.duration = 3.0;
  e.ramp_time = 0.5;
  const std::string path = dir.Write("limit.csv", SynthesizeRigLog(TruthRig(), e, 4));
  IdentifyOptions options;
  options.logs = {path};
  options.output_error_max_iterations = 1;
  const IdentifyResult r = Identify(options);
  ASSERT_FALSE(r.faults.empty());
  EXPECT_EQ(r.faults[0].kind, FaultKind::kNoConvergence) << FormatFaults(r.faults);
  EXPECT_EQ(r.output_error.status, FitStatus::kNoConvergence);
  ASSERT_FALSE(r.output_error.solves.empty());
  EXPECT_EQ(r.output_error.solves.back().termination, FitStatus::kNoConvergence);
  EXPECT_EQ(r.output_error.solves.back().iterations, 1);
}

// An almost clamped link (J_load = 1e6: the load encoder moves by a few counts) gives the
// unconstrained equation error a negative inertia: that is a not_physical fault naming it
// (it was a warning, and the plant file was written), and nothing is written.
TEST(IdentificationFaultTest, UnstableEstimatesAreNotPhysical) {
  const io::testing::ScratchDir dir;
  ExcitationSpec e = ShortExcitation(Sensors::kReal);
  e.duration = 3.0;
  e.ramp_time = 0.5;
  const std::string path = dir.Write("stuck.csv", SynthesizeRigLog(Table5Rig(1e6), e, 2));
  IdentifyOptions options;
  options.logs = {path};
  options.output_error = false;
  const IdentifyResult r = Identify(options);
  ASSERT_FALSE(r.faults.empty());
  const auto counts = CountFaults(r.faults);
  EXPECT_EQ(counts[static_cast<int>(FaultKind::kNotPhysical)], 1) << FormatFaults(r.faults);
  const IdentificationFault& f = *std::find_if(r.faults.begin(), r.faults.end(), [](const auto& x) {
    return x.kind == FaultKind::kNotPhysical;
  });
  EXPECT_NE(std::find(f.parameters.begin(), f.parameters.end(), "J_load"), f.parameters.end())
      << f.message;
  EXPECT_NE(f.message.find("--method output_error"), std::string::npos) << f.message;
  EXPECT_TRUE(r.plant.identification_yaml.empty());
  EXPECT_FALSE(r.rejected_plant.has_value());
}

// The paper's Table 5 rig has no friction: the fit drives tau_c_motor and b_motor to zero
// (1e-74 and 8e-20 on this log), where their log-parameter columns vanish. That is the data's
// answer (0), not a rank fault: both at zero, without an interval (before the at-zero fix a
// friction left above 1e-150 came out "identified" with [0, inf]).
TEST(IdentificationFaultTest, FrictionDrivenToZeroIsNotAFault) {
  const io::testing::ScratchDir dir;
  ExcitationSpec e = ShortExcitation(Sensors::kReal);
  e.duration = 4.0;
  const std::string path = dir.Write("table5.csv", SynthesizeRigLog(Table5Rig(), e, 3));
  IdentifyOptions options;
  options.logs = {path};
  const IdentifyResult r = Identify(options);
  EXPECT_TRUE(r.faults.empty()) << FormatFaults(r.faults);
  ASSERT_FALSE(r.output_error.at_zero.empty());
  for (const std::string friction : {"tau_c_motor", "b_motor"}) {
    EXPECT_EQ(std::count(r.output_error.at_zero.begin(), r.output_error.at_zero.end(), friction), 1)
        << friction;
  }
  for (const std::string& name : r.output_error.at_zero) {
    const auto it = std::find_if(r.parameters.begin(), r.parameters.end(),
                                 [&](const ParameterEstimate& x) { return x.name == name; });
    ASSERT_NE(it, r.parameters.end());
    EXPECT_TRUE(it->at_zero);
    EXPECT_FALSE(it->identifiable) << name;
    EXPECT_LT(it->value, 1e-9) << name;
    EXPECT_EQ(it->lower95, 0.0) << name;
  }
  EXPECT_NE(r.plant.identification_yaml.find("at_zero: [" + r.output_error.at_zero[0]),
            std::string::npos)
      << r.plant.identification_yaml;
}

// A converged fit still reports its counts in the plant file.
TEST(IdentificationFaultTest, PlantFileRecordsTheNumericalOutcomes) {
  const io::testing::ScratchDir dir;
  const IdentifyResult r = IdentifySynthetic(dir, Sensors::kReal, 3, "counts.csv");
  ASSERT_TRUE(r.faults.empty()) << FormatFaults(r.faults);
  const OutputErrorResult& oe = r.output_error;
  EXPECT_GT(oe.residual_evaluations, 0);
  EXPECT_GE(oe.solves.size(), 2u);  // the short-segment and the full-segment stage
  EXPECT_EQ(oe.solves.front().stage, "short segments");
  const std::string& y = r.plant.identification_yaml;
  EXPECT_NE(y.find("residual_evaluations: " + std::to_string(oe.residual_evaluations)),
            std::string::npos) << y;
  EXPECT_NE(y.find("non_finite_evaluations: " + std::to_string(oe.non_finite_evaluations)),
            std::string::npos) << y;
  EXPECT_NE(y.find("fit_failed: 0"), std::string::npos) << y;
  EXPECT_NE(y.find("covariance: " + oe.covariance_method), std::string::npos) << y;
}

TEST(IdentificationSyntheticTest, SameSeedSameBytes) {
  EXPECT_EQ(SynthesizeRigLog(TruthRig(), ShortExcitation(Sensors::kReal), 7),
            SynthesizeRigLog(TruthRig(), ShortExcitation(Sensors::kReal), 7));
  EXPECT_NE(SynthesizeRigLog(TruthRig(), ShortExcitation(Sensors::kReal), 7),
            SynthesizeRigLog(TruthRig(), ShortExcitation(Sensors::kReal), 8));
}

std::string SharedDir() {
  const char* env = std::getenv("NINATUNE_SHARED_DIR");
  return env != nullptr ? env : "/work/shared";
}

TEST(IdentificationEmpsTest, MatchesPublishedIdimLs) {
  const std::string dir = SharedDir() + "/datasets/emps";
  if (!std::filesystem::exists(dir + "/emps_estimation.csv")) GTEST_SKIP() << dir << " absent";
  IdentifyOptions options;
  options.model = ModelKind::kRigidAxis;
  options.logs = {dir + "/emps_estimation.csv"};
  options.spec_path = std::string(NINATUNE_SOURCE_DIR) + "/configs/identification/emps.yaml";
  const IdentifyResult r = Identify(options);
  // Published IDIM-LS (EMPS_Description.pdf, Section 3.4): value and standard deviation.
  // The spec reproduces the benchmark's filter chain (Butterworth 100 Hz, central
  // differences, MATLAB's decimate by 10 of every regressor column and of the force): M
  // within 0.1 % (0.004 % now; 0.21 % with plain every-10th-sample decimation) and every
  // parameter within half a published sigma (the Butterworth's end padding and the filtered
  // force are what still differ).
  const double published[4][2] = {{95.1089, 0.1085}, {203.5034, 1.1460}, {20.3935, 0.1012},
                                  {-3.1648, 0.0444}};
  ASSERT_TRUE(r.faults.empty()) << FormatFaults(r.faults);
  EXPECT_NEAR(r.parameters[0].value / published[0][0], 1.0, 1e-3);
  for (int j = 0; j < 4; ++j) {
    EXPECT_NEAR(r.parameters[j].value, published[j][0], 0.5 * published[j][1]) << r.parameters[j].name;
  }
}

}  // namespace
}  // namespace ninatune::identification
