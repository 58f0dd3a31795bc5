// The delete-one-block jackknife of the output error (identification/jackknife.h): its blocks
// over the logs end to end, the slices of a log and of its filtered log, the interval, the
// widening, and end to end through Identify on logs whose plant differs between them.
#include "identification/jackknife.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "identification/identify.h"
#include "identification/multi_start.h"
#include "identification/spec_log_checks.h"
#include "identification/student_t.h"
#include "identification/synthetic_log.h"
#include "tests/identification/truth_rig.h"
#include "src/core/input_error.h"
#include "tests/io/io_test_util.h"

namespace ninatune::identification {
namespace {

using Ranges = std::vector<std::pair<std::size_t, std::size_t>>;

// One 3 s log of the truth rig (from `seed`), its filtered log, and a start at `scale` x the
// truth (the offsets at 0, tau_load_bias held at 0).
struct TruthFit {
  TruthFit(std::uint64_t seed, double scale)
      : log(ParseExperimentLog(SynthesizeRigLog(TruthRig(), RealSensorExcitation(), seed), "log.csv",
                               ModelKind::kRig, ExperimentSpec{})),
        filtered(Preprocess(log, ModelKind::kRig, Pre(), constants)),
        start(ParameterNames(ModelKind::kRig).size()) {
    const models::RigParameters<double> p = TruthRig().parameters();
    const double values[] = {p.J_load, p.b_load, p.g_load, p.k_s, p.k_d, p.J_motor, p.b_motor, p.tau_c_motor};
    for (std::size_t k = 0; k < 8; ++k) start[k].value = scale * values[k];
    start[10].fixed = true;
  }
  static PreprocessingSpec Pre() {
    PreprocessingSpec pre;
    pre.cutoff_hz = 30.0;
    return pre;
  }
  KnownConstants constants{50.0, 0.05, {}};
  ExperimentLog log;
  PreprocessedLog filtered;
  std::vector<ParameterStart> start;
};

TEST(JackknifeTest, OneLogKeepsThePartsBeforeAndAfterTheBlock) {
  const std::vector<std::size_t> sizes = {100}, shortest = {10};
  EXPECT_EQ(KeptRanges(sizes, 5, 0, shortest)[0], (Ranges{{20, 100}}));
  EXPECT_EQ(KeptRanges(sizes, 5, 2, shortest)[0], (Ranges{{0, 40}, {60, 100}}));
  EXPECT_EQ(KeptRanges(sizes, 5, 4, shortest)[0], (Ranges{{0, 80}}));
  // A part shorter than one segment is left out.
  EXPECT_EQ(KeptRanges(sizes, 5, 1, {30})[0], (Ranges{{40, 100}}));
  // Blocks of unequal length where K does not divide n: floor(j n / K).
  EXPECT_EQ(KeptRanges({10}, 3, 1, {1})[0], (Ranges{{0, 3}, {6, 10}}));
}

TEST(JackknifeTest, TheBlocksRunOverTheLogsEndToEnd) {
  // 60 + 40 samples in 4 blocks of 25 (counted from 1): blocks 1-3 touch the first log, 3 and
  // 4 the second.
  const std::vector<std::size_t> sizes = {60, 40}, shortest = {5, 5};
  const auto k0 = KeptRanges(sizes, 4, 0, shortest);
  EXPECT_EQ(k0[0], (Ranges{{25, 60}}));
  EXPECT_EQ(k0[1], (Ranges{{0, 40}}));
  const auto k1 = KeptRanges(sizes, 4, 1, shortest);
  EXPECT_EQ(k1[0], (Ranges{{0, 25}, {50, 60}}));
  EXPECT_EQ(k1[1], (Ranges{{0, 40}}));
  const auto k2 = KeptRanges(sizes, 4, 2, shortest);
  EXPECT_EQ(k2[0], (Ranges{{0, 50}}));
  EXPECT_EQ(k2[1], (Ranges{{15, 40}}));
  const auto k3 = KeptRanges(sizes, 4, 3, shortest);
  EXPECT_EQ(k3[0], (Ranges{{0, 60}}));
  EXPECT_EQ(k3[1], (Ranges{{0, 15}}));
  EXPECT_THROW(KeptRanges(sizes, 1, 0, shortest), std::invalid_argument);
  EXPECT_THROW(KeptRanges(sizes, 4, 4, shortest), std::invalid_argument);
  EXPECT_THROW(KeptRanges(sizes, 4, 0, {5}), std::invalid_argument);
}

// Preprocess drops two samples at each end: the filtered slice of log samples [a, b) starts
// at the log's sample a + 2, as Preprocess of the sliced log would.
TEST(JackknifeTest, TheFilteredSliceIsTheSlicedLogsOwnSamples) {
  ExperimentLog log;
  log.sample_time = 0.01;
  for (int i = 0; i < 200; ++i) {
    log.signals["t"].push_back(0.01 * i);
    log.signals["q"].push_back(std::sin(0.05 * i));
    log.signals["tau"].push_back(std::cos(0.05 * i));
  }
  PreprocessingSpec pre;
  pre.cutoff_hz = 10.0;
  const PreprocessedLog filtered = Preprocess(log, ModelKind::kRigidAxis, pre);
  ASSERT_EQ(filtered.size(), 196u);
  const ExperimentLog part = SliceLog(log, 50, 120);
  ASSERT_EQ(part.size(), 70u);
  EXPECT_EQ(part.at("t").front(), log.at("t")[50]);
  EXPECT_EQ(part.at("q").back(), log.at("q")[119]);
  const PreprocessedLog part_filtered = SliceFiltered(filtered, 50, 120);
  ASSERT_EQ(part_filtered.size(), 66u);
  EXPECT_EQ(part_filtered.at("t").front(), log.at("t")[52]);
  EXPECT_EQ(part_filtered.at("t").back(), log.at("t")[117]);
  EXPECT_EQ(part_filtered.at("q").front(), filtered.at("q")[50]);
  EXPECT_EQ(part_filtered.noise_rms, filtered.noise_rms);
  EXPECT_THROW(SliceLog(log, 150, 201), std::invalid_argument);
  EXPECT_THROW(SliceFiltered(filtered, 10, 14), std::invalid_argument);
}

TEST(JackknifeTest, TheIntervalIsTheEstimatePlusMinusTTimesTheJackknifeSigma) {
  // About the estimate 2.4: sum of squares 1.96 + 0.16 + 0.36 + 2.56 = 5.04, x (K - 1) / K.
  const auto [lower, upper] = JackknifeInterval(2.4, {1.0, 2.0, 3.0, 4.0}, 2.0);
  EXPECT_NEAR(lower, 2.4 - 2.0 * std::sqrt(0.75 * 5.04), 1e-14);
  EXPECT_NEAR(upper, 2.4 + 2.0 * std::sqrt(0.75 * 5.04), 1e-14);
  // Fits that agree with each other away from the estimate still widen it.
  const auto [shifted_lower, shifted_upper] = JackknifeInterval(0.0, {1.0, 1.0}, 12.7);
  EXPECT_NEAR(shifted_lower, -12.7 * std::sqrt(0.5 * 2.0), 1e-14);
  EXPECT_NEAR(shifted_upper, 12.7 * std::sqrt(0.5 * 2.0), 1e-14);
  const auto [same_lower, same_upper] = JackknifeInterval(1.0, {1.0, 1.0, 1.0}, 4.3);
  EXPECT_EQ(same_lower, 1.0);
  EXPECT_EQ(same_upper, 1.0);
  EXPECT_THROW(JackknifeInterval(1.0, {1.0}, 2.0), std::invalid_argument);
}

ParameterEstimate Estimate(const std::string& name, double value, double lower, double upper, double sigma) {
  ParameterEstimate e;
  e.name = name;
  e.value = value;
  e.lower95 = lower;
  e.upper95 = upper;
  e.sigma = sigma;
  return e;
}

// A log-scaled parameter is widened in log p by the ratio of the half-widths, its sigma and
// its covariance row and column with it; an offset whose jackknife interval is inside its
// own is not; a fixed parameter is left alone; a fit at zero puts the interval in p.
TEST(JackknifeTest, WidensToTheHullOfItsOwnAndTheJackknifesInterval) {
  const std::vector<ParameterInfo> table = {
      {"a", ParameterSign::kPositive, 1e-3, true},
      {"offset", ParameterSign::kAny, 0.0, false},
      {"fixed", ParameterSign::kPositive, 1e-3, true},
      {"g", ParameterSign::kPositive, 1e-3, true}};
  std::vector<ParameterEstimate> e = {Estimate("a", 1.0, std::exp(-0.2), std::exp(0.2), 0.1),
                                      Estimate("offset", 0.0, -1.0, 1.0, 0.5),
                                      Estimate("fixed", 2.0, 2.0, 2.0, 0.0),
                                      Estimate("g", 10.0, 9.0, 11.0, 0.5)};
  e[2].fixed = true;
  JackknifeResult j;
  j.blocks = 5;
  j.t_quantile = StudentTQuantile(0.975, 4);
  j.complete = true;
  const std::vector<double> za = {-1.0, -0.5, 0.0, 0.5, 1.0};
  const std::vector<double> g = {0.0, 8.0, 9.0, 10.0, 11.0};
  for (int i = 0; i < 5; ++i) j.values.push_back({std::exp(za[i]), 0.01 * (i - 2), 2.0, g[i]});
  std::vector<std::vector<double>> covariance(4, std::vector<double>(4, 1.0));
  WidenToJackknife(table, &j, &e, &covariance);
  const double half = j.t_quantile * std::sqrt(0.8 * 2.5);
  EXPECT_NEAR(e[0].lower95, std::exp(-half), 1e-12);
  EXPECT_NEAR(e[0].upper95, std::exp(half), 1e-12);
  EXPECT_NEAR(e[0].sigma, 0.1 * half / 0.2, 1e-12);
  EXPECT_NEAR(covariance[0][1], half / 0.2, 1e-12);
  EXPECT_NEAR(covariance[0][0], (half / 0.2) * (half / 0.2), 1e-9);
  EXPECT_EQ(e[1].lower95, -1.0);  // the offset's jackknife interval is inside its own
  EXPECT_EQ(e[1].sigma, 0.5);
  EXPECT_EQ(e[2].sigma, 0.0);
  EXPECT_TRUE(std::isnan(j.lower95[2]));
  // g: one fit at 0, so in p: about 10, sum of squares 100 + 4 + 1 + 0 + 1 = 106.
  const double g_half = j.t_quantile * std::sqrt(0.8 * 106.0);
  EXPECT_NEAR(j.upper95[3], 10.0 + g_half, 1e-12);
  EXPECT_EQ(j.lower95[3], 0.0);
  EXPECT_EQ(e[3].lower95, 0.0);
  EXPECT_NEAR(e[3].upper95, 10.0 + g_half, 1e-12);
  // The clipped side shows none of the spread: the sigma is the jackknife's half-width in p.
  EXPECT_NEAR(e[3].sigma, g_half / 1.96, 1e-12);
  EXPECT_EQ(j.in_p, (std::vector<std::string>{"g"}));
  EXPECT_EQ(j.widened, (std::vector<std::string>{"a", "g"}));
  EXPECT_TRUE(j.unbounded.empty());
  // A fit whose value is not finite leaves the parameter without a jackknife interval.
  std::vector<ParameterEstimate> nan_estimate = {Estimate("a", 1.0, 0.9, 1.1, 0.05)};
  JackknifeResult nan_fits;
  nan_fits.blocks = 2;
  nan_fits.t_quantile = 12.7;
  nan_fits.values = {{1.0}, {std::nan("")}};
  nan_fits.complete = true;
  std::vector<std::vector<double>> none;
  WidenToJackknife({table[0]}, &nan_fits, &nan_estimate, &none);
  EXPECT_EQ(nan_fits.unbounded, (std::vector<std::string>{"a"}));
  EXPECT_EQ(nan_estimate[0].upper95, 1.1);
}

// The starts' widening is one-sided as often as not; the jackknife's after it is measured
// against the wider side as it stands, so that the factors do not compound: local half-width
// 1, the starts take the lower side to 3 (sigma x 3), the jackknife makes it +-4: sigma x 4
// in all, not 3 x 4.
TEST(JackknifeTest, ASecondWideningAfterAOneSidedFirstDoesNotCompound) {
  ParameterEstimate e = Estimate("offset", 0.0, -1.0, 1.0, 1.0 / 1.96);
  std::vector<std::vector<double>> covariance = {{1.0}};
  EXPECT_DOUBLE_EQ(WidenInterval(-3.0, 1.0, false, 0, &e, &covariance), 3.0);
  EXPECT_DOUBLE_EQ(WidenInterval(-4.0, 4.0, false, 0, &e, &covariance), 4.0 / 3.0);
  EXPECT_DOUBLE_EQ(e.sigma, 4.0 / 1.96);
  EXPECT_DOUBLE_EQ(covariance[0][0], 16.0);
  EXPECT_EQ(e.lower95, -4.0);
  EXPECT_EQ(e.upper95, 4.0);
}

TEST(JackknifeTest, AParameterTheBlocksDoNotDetermineIsNamed) {
  const std::vector<ParameterInfo> table = {{"k_s", ParameterSign::kPositive, 1.0, true},
                                            {"J_load", ParameterSign::kPositive, 1e-3, true},
                                            {"q_load_offset", ParameterSign::kAny, 0.0, false}};
  JackknifeResult j;
  j.lower95 = {10.0, 1.0, -1e3};
  j.upper95 = {1e4, 99.0, 1e3};
  const std::vector<ParameterEstimate> e = {Estimate("k_s", 300.0, 10.0, 1e4, 1.0),
                                            Estimate("J_load", 10.0, 1.0, 99.0, 1.0),
                                            Estimate("q_load_offset", 0.0, -1e3, 1e3, 1.0)};
  std::vector<std::string> warnings = UndeterminedWarnings(table, j, e);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0], "the jackknife's fits do not agree on k_s: its jackknife interval [10, 1e+04] "
                         "spans more than a factor 100; the log's blocks do not determine it");
  j.lower95[1] = 0.0;  // taken in p: a fit drove it to zero
  warnings = UndeterminedWarnings(table, j, e);
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_EQ(warnings[1], "the jackknife's fits do not agree on J_load: its jackknife interval [0, 99] "
                         "reaches 0 (a fit without a block drove it there); the log's blocks do not "
                         "determine it");
}

// g_load of either sign (gravity_sign: any) whose jackknife interval holds 0: its sign, the
// question `any` asks, is undetermined; an offset's interval holding 0 is no warning.
TEST(JackknifeTest, AGravityOfUndeterminedSignIsNamed) {
  const std::vector<ParameterInfo>& table = ParameterTable(ModelKind::kRig, GravitySign::kAny);
  ASSERT_EQ(table[2].name, "g_load");
  JackknifeResult j;
  std::vector<ParameterEstimate> e;
  for (const ParameterInfo& row : table) {
    j.lower95.push_back(row.log_scaled ? 1.0 : -1.0);
    j.upper95.push_back(row.log_scaled ? 2.0 : 1.0);
    e.push_back(Estimate(row.name, row.log_scaled ? 1.5 : 0.0, j.lower95.back(), j.upper95.back(), 0.1));
  }
  j.lower95[2] = -124.0;
  j.upper95[2] = 974.0;
  std::vector<std::string> warnings = UndeterminedWarnings(table, j, e);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0], "the jackknife's fits do not agree on the sign of g_load: its jackknife "
                         "interval [-124, 974] holds 0; the log's blocks do not determine whether "
                         "the link's gravity pulls it towards q = 0 or away");
  j.lower95[2] = 300.0;  // one sign: no warning
  EXPECT_TRUE(UndeterminedWarnings(table, j, e).empty());
}

// The console: a table of each fit's estimates and the jackknife's interval, or, when a fit
// failed, each fit's outcome and no interval.
TEST(JackknifeTest, TheConsoleShowsTheFitsOrWhyThereIsNoInterval) {
  IdentifyResult r;
  r.parameters = {Estimate("J_load", 1.0, 0.9, 1.1, 0.05), Estimate("k_s", 800.0, 700.0, 900.0, 50.0)};
  JackknifeResult& j = r.jackknife.emplace();
  j.blocks = 2;
  j.t_quantile = 12.71;
  j.status = {FitStatus::kConverged, FitStatus::kConverged};
  j.outcomes = {"converged", "converged"};
  j.values = {{1.0, 750.0}, {1.1, 850.0}};
  j.complete = true;
  j.lower95 = {std::nan(""), 500.0};
  j.upper95 = {std::nan(""), 1300.0};
  j.widened = {"k_s"};
  j.widening = {4.0};
  j.widened_lower = {500.0};
  j.widened_upper = {1300.0};
  std::string text = FormatJackknife(r);
  EXPECT_NE(text.find("jackknife: 2 fits, each without one of 2 blocks of the logs; 2 converged; "
                      "t_{0.975, 1} = 12.71; each fit's estimates and the jackknife's 95 % interval:"),
            std::string::npos) << text;
  EXPECT_NE(text.find("  k_s                       750          850  [500, 1300]"), std::string::npos) << text;
  EXPECT_EQ(text.find("  J_load "), std::string::npos) << text;  // no jackknife interval
  EXPECT_NE(text.find("jackknife: the k_s interval widened 4x to [500, 1300]"), std::string::npos) << text;
  j.complete = false;
  j.status[1] = FitStatus::kNoConvergence;
  j.outcomes[1] = "no_convergence: Maximum number of iterations reached.";
  text = FormatJackknife(r);
  EXPECT_NE(text.find("1 converged; t_{0.975, 1} = 12.71; no interval:\n"
                      "  without block 1: converged\n"
                      "  without block 2: no_convergence: Maximum number of iterations reached.\n"),
            std::string::npos) << text;
  EXPECT_EQ(FormatJackknife(IdentifyResult{}), "");
}

// The refits' first-guess noise levels are the fit's own when given (the whole log's: a part
// alone would estimate its own), and recorded as the data's.
TEST(JackknifeTest, GivenFirstNoiseLevelsAreTheFitsFirstWeights) {
  const TruthFit truth(9, 1.0);
  const ExperimentLog& log = truth.log;
  const PreprocessedLog& filtered = truth.filtered;
  const KnownConstants& constants = truth.constants;
  const std::vector<ParameterStart>& start = truth.start;
  OutputErrorOptions options;
  options.max_iterations = 1;
  options.compute_covariance = false;
  const OutputErrorResult own = FitOutputError(ModelKind::kRig, {log}, {filtered}, constants, start, options);
  options.first_noise_sigma = {2e-4, 3e-3, 0.5};
  const OutputErrorResult given = FitOutputError(ModelKind::kRig, {log}, {filtered}, constants, start, options);
  EXPECT_EQ(given.data_noise_sigma, options.first_noise_sigma);
  EXPECT_NE(own.data_noise_sigma, options.first_noise_sigma);
  options.first_noise_sigma = {2e-4};
  EXPECT_THROW(FitOutputError(ModelKind::kRig, {log}, {filtered}, constants, start, options), std::out_of_range);
}

TEST(JackknifeTest, AnIncompleteJackknifeWidensNothing) {
  const std::vector<ParameterInfo> table = {{"a", ParameterSign::kPositive, 1e-3, true}};
  std::vector<ParameterEstimate> e = {Estimate("a", 1.0, 0.9, 1.1, 0.05)};
  JackknifeResult j;
  j.blocks = 2;
  j.t_quantile = 12.7;
  j.values = {{0.1}, {10.0}};
  j.complete = false;
  std::vector<std::vector<double>> covariance;
  WidenToJackknife(table, &j, &e, &covariance);
  EXPECT_EQ(e[0].upper95, 1.1);
  EXPECT_TRUE(j.widened.empty());
  EXPECT_TRUE(std::isnan(j.upper95[0]));
}

ExperimentLog Samples(std::size_t n) {
  ExperimentLog log;
  log.source = "log.csv";
  log.sample_time = 0.001;
  for (std::size_t i = 0; i < n; ++i) log.signals["t"].push_back(0.001 * static_cast<double>(i));
  return log;
}

// Over all the estimation logs: every block at least one shooting segment (201 samples of
// 1 ms at 0.2 s), else an input error with the count that fits, or that the logs are too short.
TEST(JackknifeTest, BlocksShorterThanASegmentOverAllLogsAreRefused) {
  ExperimentSpec spec;
  spec.jackknife.blocks = 10;
  const OutputErrorOptions options;
  EXPECT_NO_THROW(CheckJackknifeBlocks(spec, {Samples(1500), Samples(600)}, options));  // 210 each
  try {
    CheckJackknifeBlocks(spec, {Samples(1000), Samples(1000)}, options);
    ADD_FAILURE() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("10 blocks of the 2000 estimation samples are 200 samples "
                                         "each, fewer than one shooting segment (201 samples"),
              std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("use at most 9 blocks"), std::string::npos) << e.what();
  }
  spec.jackknife.blocks = 2;
  try {
    CheckJackknifeBlocks(spec, {Samples(150), Samples(150)}, options);
    ADD_FAILURE() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("the 300 estimation samples are too few for a jackknife: "
                                         "two blocks need 402 samples"),
              std::string::npos) << e.what();
  }
}

// A fit without a block that does not converge leaves the jackknife incomplete, with the
// reason, and widens nothing (Identify turns it into a fault: no plant).
TEST(JackknifeTest, AFitThatDoesNotConvergeLeavesTheJackknifeIncomplete) {
  const TruthFit truth(5, 3.0);  // far off
  std::vector<ParameterStart> start = truth.start;
  start[8].fixed = true;  // tau_sensor_offset at 0
  OutputErrorOptions options;
  options.max_iterations = 1;
  JackknifeResult j = RunJackknife(ModelKind::kRig, {truth.log}, {truth.filtered}, truth.constants,
                                   start, options, 3, 2);
  EXPECT_FALSE(j.complete);
  ASSERT_EQ(j.outcomes.size(), 3u);
  for (std::size_t b = 0; b < 3; ++b) {
    EXPECT_NE(j.status[b], FitStatus::kConverged);
    EXPECT_NE(j.outcomes[b], "converged");
  }
  std::vector<ParameterEstimate> e(11, Estimate("x", 1.0, 0.9, 1.1, 0.05));
  std::vector<std::vector<double>> none;
  WidenToJackknife(ParameterTable(ModelKind::kRig, GravitySign::kNonNegative), &j, &e, &none);
  EXPECT_TRUE(j.widened.empty());
  EXPECT_EQ(e[3].upper95, 1.1);
}

// 3 s of the truth rig with its stiffness scaled, under the estimation multisine.
std::string StiffnessLog(double scale, std::uint64_t seed) {
  models::RigParameters<double> p = TruthRig().parameters();
  p.k_s *= scale;
  ExcitationSpec e = RealSensorExcitation();
  e.torque_sensor_offset = 0.15;
  return SynthesizeRigLog(models::FlexibleJointRig<double>(p, {50.0, 0.05}), e, seed);
}

// Two logs of one rig whose stiffness differs by 10 % between them (a plant that changes
// between recordings: no single k_s is true). With the HAC interval alone (uncertainty: hac)
// the k_s interval holds neither log's stiffness; the jackknife's blocks, which cut one log
// and not the other, see the difference and widen it to hold both.
TEST(JackknifeTest, AStiffnessThatDiffersBetweenTheLogsIsInTheJackknifesInterval) {
  const io::testing::ScratchDir dir;
  const double k_s = TruthRig().parameters().k_s;
  IdentifyOptions options;
  options.logs = {dir.Write("soft.csv", StiffnessLog(0.95, 7)), dir.Write("stiff.csv", StiffnessLog(1.05, 8))};
  options.start_threads = 2;
  std::ofstream(dir.File("hac.yaml")) << "identification:\n  uncertainty: hac\n";
  std::ofstream(dir.File("jackknife.yaml")) << "identification:\n  uncertainty: hac\n  jackknife: {blocks: 4}\n";
  options.spec_path = dir.File("hac.yaml");
  const IdentifyResult hac = Identify(options);
  ASSERT_TRUE(hac.faults.empty()) << FormatFaults(hac.faults);
  const ParameterEstimate& local = hac.parameters[3];
  ASSERT_EQ(local.name, "k_s");
  std::printf("[ jackknife ] k_s HAC interval [%.2f, %.2f], truths %.2f and %.2f\n", local.lower95,
              local.upper95, 0.95 * k_s, 1.05 * k_s);
  EXPECT_FALSE(local.lower95 <= 0.95 * k_s && 1.05 * k_s <= local.upper95);

  options.spec_path = dir.File("jackknife.yaml");
  const IdentifyResult r = Identify(options);
  ASSERT_TRUE(r.faults.empty()) << FormatFaults(r.faults);
  ASSERT_TRUE(r.jackknife.has_value());
  EXPECT_EQ(r.jackknife->blocks, 4);
  EXPECT_TRUE(r.jackknife->complete);
  EXPECT_NEAR(r.jackknife->t_quantile, 3.182446305284263, 1e-12);
  const ParameterEstimate& widened = r.parameters[3];
  std::printf("[ jackknife ] k_s jackknife interval [%.2f, %.2f]\n", widened.lower95, widened.upper95);
  EXPECT_EQ(widened.value, local.value);  // the jackknife moves intervals, not estimates
  EXPECT_LE(widened.lower95, 0.95 * k_s);
  EXPECT_GE(widened.upper95, 1.05 * k_s);
  EXPECT_LE(widened.lower95, local.lower95);
  EXPECT_GE(widened.upper95, local.upper95);
  EXPECT_NEAR(widened.sigma / local.sigma,
              std::log(widened.upper95 / widened.value) / std::log(local.upper95 / local.value), 1e-9);
  const std::string& yaml = r.plant.identification_yaml;
  EXPECT_NE(yaml.find("jackknife:"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("t_quantile: 3.182446305283"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("k_s: {interval: ["), std::string::npos) << yaml;
}

// One log of the model: every fit converges, and the jackknife's half-width is of the order
// of the HAC one (the same variance, estimated twice: within a factor 3 on the parameters
// the log shows best).
TEST(JackknifeTest, OnAModelExactLogTheJackknifeIsOfTheOrderOfTheHacInterval) {
  const io::testing::ScratchDir dir;
  IdentifyOptions options;
  options.logs = {dir.Write("exact.csv", StiffnessLog(1.0, 11))};
  const IdentifyResult local = Identify(options);
  ASSERT_TRUE(local.faults.empty()) << FormatFaults(local.faults);
  options.jackknife_blocks = 5;
  const IdentifyResult r = Identify(options);
  ASSERT_TRUE(r.faults.empty()) << FormatFaults(r.faults);
  ASSERT_TRUE(r.jackknife && r.jackknife->complete);
  for (const std::size_t k : {0u, 2u, 3u, 5u}) {
    const ParameterEstimate& e = local.parameters[k];
    ASSERT_EQ(r.parameters[k].value, e.value) << e.name;
    const double jack = std::log(r.jackknife->upper95[k] / e.value);
    const double hac = std::log(e.upper95 / e.value);
    std::printf("[ jackknife ] %s: jackknife / HAC half-width %.3f\n", e.name.c_str(), jack / hac);
    EXPECT_GT(jack / hac, 1.0 / 3.0) << e.name;
    EXPECT_LT(jack / hac, 3.0) << e.name;
  }
}

}  // namespace
}  // namespace ninatune::identification
