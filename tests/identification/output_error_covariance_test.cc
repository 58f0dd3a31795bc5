// The covariance step of the output error (identification/output_error_covariance.h) on
// Jacobians built by hand: a shooting-state block too ill-conditioned for the normal
// equations, and a positive parameter that the fit drove to zero.
#include <gtest/gtest.h>

#include <Eigen/Sparse>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "identification/identification_yaml.h"
#include "identification/output_error_covariance.h"
#include "identification/student_t.h"
#include "src/io/yaml_writer.h"

namespace ninatune::identification {
namespace {

Eigen::SparseMatrix<double> Sparse(const Eigen::MatrixXd& dense) { return dense.sparseView(0.0, 0.0); }

// One free parameter z (offset-like: linear, value 0) and two shooting states whose columns
// are 1e14 times longer than the parameter's (the sensitivity of a segment's outputs to its
// start state through RK4 steps that are unstable at the Coulomb slope: on the KUKA logs
// h tau_c / (v_c J_motor) is about 35 at 4 ms) and, scaled to unit length, 1e-8 apart. J_x
// has full rank (condition about 1e8), but D = J_x^T J_x (condition 1e16) rounds to a
// singular matrix (1e28 + 1e12 = 1e28), so its LDL^T has a zero pivot. The states span c1 =
// (1e14, 1, 0, 0) and e3, so with them eliminated z keeps only the rows (1, -1e14, 0, 0) and
// e2 of J_z = (1, 0, 1, 5): information 1 + 1 / (1 + 1e28), sigma 1 (the e3 component, 25 of
// information, is the states').
CovarianceStep IllConditionedStates() {
  Eigen::MatrixXd j(4, 3);
  j << 1.0, 1e14, 1e14,
       0.0, 1.0, 1.0,
       1.0, 0.0, 0.0,
       5.0, 0.0, 1e6;
  CovarianceStep step;
  step.evaluated = true;
  step.jacobian = Sparse(j);
  step.residuals = {0.1, -0.2, 0.3, -0.1};
  step.num_states = 1;
  step.state_size = 2;
  step.layout = {{0, 0, 4, 1, 0}};
  step.num_logs = 1;
  step.names = {"q_load_offset"};
  step.start = {ParameterStart{}};
  step.z = {0.0};
  step.values = {0.0};
  step.is_log = {false};
  step.sign = {ParameterSign::kAny};
  return step;
}

TEST(OutputErrorCovarianceTest, EliminatesAnIllConditionedStateBlockWithoutTheNormalEquations) {
  OutputErrorResult result;
  result.parameters.resize(1);
  result.parameters[0].name = "q_load_offset";
  ComputeCovariance(IllConditionedStates(), UncertaintyMethod::kWhite, &result);
  ASSERT_FALSE(result.covariance_failed) << result.covariance_message;
  ASSERT_TRUE(result.parameters[0].identifiable);
  EXPECT_NEAR(result.parameters[0].sigma, 1.0, 1e-9);
  EXPECT_NEAR(result.parameters[0].lower95, -1.96, 1e-8);
  EXPECT_NEAR(result.parameters[0].upper95, 1.96, 1e-8);
}

// The sandwich uses the states' least-squares response D^-1 B^T as well: on the same block
// it is finite and its white part is the same sigma.
TEST(OutputErrorCovarianceTest, SandwichOnAnIllConditionedStateBlockIsFinite) {
  OutputErrorResult result;
  result.parameters.resize(1);
  result.parameters[0].name = "q_load_offset";
  ComputeCovariance(IllConditionedStates(), UncertaintyMethod::kHac, &result);
  ASSERT_FALSE(result.covariance_failed) << result.covariance_message;
  EXPECT_TRUE(std::isfinite(result.parameters[0].sigma));
  EXPECT_NEAR(result.parameters[0].white_sigma, 1.0, 1e-9);
}

// Three rig parameters without states: J_load seen, b_load (may be 0) and k_d (must be > 0)
// driven to 1e-12 of their start; b_load's column (d/dz = p d/dp) is zero, k_d's is 1e-12,
// which the rank test of the unit-diagonal information does not see as deficient. b_load at
// zero is the data's answer (at_zero, no fault); k_d at zero is no rig: a rank deficiency
// naming it, so that identify ends with a not_identifiable fault and its remedies (the KUKA
// axis 3 C log with the k_s prior gave a plant with k_d = 6.8e-17 before).
enum class KdPrior { kNone, kGiven };

// J_load seen, b_load and k_d at 1e-12 of their start of 1 (k_d at `kd`, from `kd_start`);
// with KdPrior::kGiven a prior on k_d (mean 1, sigma 0.5) and its residual row
// (p - mean) / sigma in z = log p.
OutputErrorResult DrivenToZeroCovariance(KdPrior prior, double kd = 1e-12, double kd_start = 1.0) {
  const bool with_prior = prior == KdPrior::kGiven;
  Eigen::MatrixXd j = Eigen::MatrixXd::Zero(with_prior ? 4 : 3, 3);
  j(0, 0) = 2.0;
  j(1, 0) = 1.0;
  j(2, 2) = 1e-12;  // k_d's column d/dz = p d/dp: small, yet a direction of its own
  if (with_prior) j(3, 2) = kd / 0.5;
  CovarianceStep step;
  step.evaluated = true;
  step.jacobian = Sparse(j);
  step.residuals = {0.1, -0.2, 0.3};
  if (with_prior) step.residuals.push_back((kd - 1.0) / 0.5);
  step.layout = {{0, 0, 3, 1, 0}};
  step.num_logs = 1;
  step.names = {"J_load", "b_load", "k_d"};
  step.start.assign(3, ParameterStart{});
  for (ParameterStart& s : step.start) s.value = 1.0;
  step.start[2].value = kd_start;
  if (with_prior) step.start[2].prior = PriorSpec{1.0, 0.5};
  step.values = {1.0, 1e-12, kd};
  step.z = {0.0, std::log(1e-12), std::log(kd)};
  step.is_log = {true, true, true};
  step.sign = {ParameterSign::kPositive, ParameterSign::kNonNegative, ParameterSign::kPositive};
  OutputErrorResult result;
  result.parameters.resize(3);
  for (int k = 0; k < 3; ++k) result.parameters[k].name = step.names[k], result.parameters[k].value = step.values[k];
  ComputeCovariance(step, UncertaintyMethod::kWhite, &result);
  return result;
}

TEST(OutputErrorCovarianceTest, APositiveParameterDrivenToZeroIsNamedNotIdentifiable) {
  const OutputErrorResult result = DrivenToZeroCovariance(KdPrior::kNone);
  ASSERT_FALSE(result.covariance_failed) << result.covariance_message;
  EXPECT_EQ(result.at_zero, (std::vector<std::string>{"b_load", "k_d"}));
  ASSERT_EQ(result.rank_deficiencies.size(), 1u);
  EXPECT_EQ(result.rank_deficiencies[0].parameters, std::vector<std::string>{"k_d"});
  EXPECT_NE(result.rank_deficiencies[0].reason.find("k_d > 0"), std::string::npos)
      << result.rank_deficiencies[0].reason;
  EXPECT_TRUE(result.parameters[0].identifiable);
  EXPECT_FALSE(result.parameters[2].identifiable);
}

ParameterStart StartAt(double value) {
  ParameterStart s;
  s.value = value;
  return s;
}

// A covariance step without shooting states over the parameters `names` (J_load, k_s, k_d and
// J_motor kPositive, the others kNonNegative; all log-scaled, started at 1) from a dense
// Jacobian in z = log p
// (one output channel, one log, one segment of the rows but the last `prior_rows`, the priors'),
// values `values`.
OutputErrorResult CovarianceOf(const Eigen::MatrixXd& j, const std::vector<std::string>& names,
                               const std::vector<double>& values, UncertaintyMethod method,
                               const std::vector<ParameterStart>& starts = {}, int prior_rows = 0) {
  const int n = static_cast<int>(names.size());
  CovarianceStep step;
  step.evaluated = true;
  step.jacobian = Sparse(j);
  std::mt19937_64 rng(5);
  std::normal_distribution<double> normal;
  for (Eigen::Index r = 0; r < j.rows(); ++r) step.residuals.push_back(normal(rng));
  step.layout = {{0, 0, static_cast<int>(j.rows()) - prior_rows, 1, 0}};
  step.num_logs = 1;
  step.names = names;
  step.start = starts.empty() ? std::vector<ParameterStart>(n, StartAt(1.0)) : starts;
  step.values = values;
  for (const double v : values) step.z.push_back(std::log(v));
  step.is_log.assign(n, true);
  for (const std::string& name : names) {
    const bool positive = name == "J_load" || name == "k_s" || name == "k_d" || name == "J_motor";
    step.sign.push_back(positive ? ParameterSign::kPositive : ParameterSign::kNonNegative);
  }
  OutputErrorResult result;
  result.parameters.resize(n);
  for (int k = 0; k < n; ++k) result.parameters[k].name = names[k], result.parameters[k].value = values[k];
  ComputeCovariance(step, method, &result);
  return result;
}

// J_load seen and b_load (may be 0) driven below 1e-6 of its start, with a column of its own
// d/dz = p d/dp that shrinks with it and leans on J_load's (correlation 0.6), under the HAC
// sandwich: at zero at every depth, the data's answer and no fault, and J_load's sigma the
// same at every depth (b_load held at 0). Before, the unit-diagonal scaling made a column
// above 1e-150 whole again: at 1e-12 and 1e-74 b_load came out "identified" with [0, inf].
TEST(OutputErrorCovarianceTest, ANonNegativeParameterAtZeroIsAtZeroAtEveryDepth) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd base(40, 2);
  for (int r = 0; r < 40; ++r) {
    base(r, 0) = 1.0 + normal(rng);
    base(r, 1) = 0.6 * base(r, 0) + 0.8 * normal(rng);
  }
  double sigma_at_first_depth = 0.0;
  for (const double depth : {1e-12, 1e-74, 1e-200}) {
    Eigen::MatrixXd j = base;
    j.col(1) *= depth;
    const OutputErrorResult r = CovarianceOf(j, {"J_load", "b_load"}, {1.0, depth}, UncertaintyMethod::kHac);
    ASSERT_FALSE(r.covariance_failed) << r.covariance_message;
    EXPECT_EQ(r.at_zero, std::vector<std::string>{"b_load"}) << depth;
    EXPECT_TRUE(r.rank_deficiencies.empty()) << depth;
    EXPECT_FALSE(r.parameters[1].identifiable) << depth;
    EXPECT_EQ(r.parameters[1].lower95, 0.0) << depth;
    EXPECT_TRUE(r.parameters[0].identifiable) << depth;
    if (sigma_at_first_depth == 0.0) sigma_at_first_depth = r.parameters[0].sigma;
    EXPECT_EQ(r.parameters[0].sigma, sigma_at_first_depth) << depth;
  }
  EXPECT_GT(sigma_at_first_depth, 0.0);
}

// b_load at 1e-4, far below its start of 1000 (below 1e-6 of it), but pinned by the data (its
// column in z 100 long: p / sigma_p about 600): a value like any other, with its interval, not
// at zero; J_load's sigma counts it.
TEST(OutputErrorCovarianceTest, ANonNegativeParameterTheDataPinFarBelowItsStartIsNotAtZero) {
  std::mt19937_64 rng(4);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd j(40, 2);
  for (int r = 0; r < 40; ++r) {
    j(r, 0) = 1.0 + normal(rng);
    j(r, 1) = 100.0 * (0.6 * j(r, 0) + 0.8 * normal(rng));
  }
  std::vector<ParameterStart> starts(2, StartAt(1.0));
  starts[1].value = 1000.0;
  const OutputErrorResult r = CovarianceOf(j, {"J_load", "b_load"}, {1.0, 1e-4}, UncertaintyMethod::kWhite, starts);
  ASSERT_FALSE(r.covariance_failed) << r.covariance_message;
  EXPECT_TRUE(r.at_zero.empty());
  EXPECT_TRUE(r.parameters[1].identifiable);
  EXPECT_GT(r.parameters[1].lower95, 0.0);
  EXPECT_LT(r.parameters[1].upper95, 2e-4);
  // The white covariance of the two columns: J_load's variance is (J^T J)^-1's first entry.
  const Eigen::MatrixXd inverse = (j.transpose() * j).inverse();
  EXPECT_NEAR(r.parameters[0].sigma, std::sqrt(inverse(0, 0)), 1e-9 * std::sqrt(inverse(0, 0)));
}

// b_load held at zero (1e-9) beside a genuine collinearity, tau_sensor_offset = 0.7 J_load -
// 1.3 k_s, over 200 random Jacobians: the deficiency names J_load, k_s and tau_sensor_offset
// and never b_load, which is at zero with [0, inf). (Decomposed with it, its exact 0 beside the
// collinearity's rounding-level eigenvalue let the solver mix the two eigenvectors: 547 of
// 2000 such Jacobians named b_load inside the collinearity, and it lost its at_zero flag.)
TEST(OutputErrorCovarianceTest, AParameterHeldAtZeroIsNotMixedIntoACollinearity) {
  std::mt19937_64 rng(6);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 200; ++trial) {
    Eigen::MatrixXd j(30, 4);
    for (int r = 0; r < 30; ++r) {
      j(r, 0) = normal(rng);
      j(r, 1) = 1e-9 * normal(rng);
      j(r, 2) = normal(rng);
      j(r, 3) = 0.7 * j(r, 0) - 1.3 * j(r, 2);
    }
    const OutputErrorResult r = CovarianceOf(j, {"J_load", "b_load", "k_s", "tau_sensor_offset"},
                                             {1.0, 1e-9, 1.0, 1.0}, UncertaintyMethod::kWhite);
    ASSERT_FALSE(r.covariance_failed) << r.covariance_message;
    ASSERT_EQ(r.at_zero, std::vector<std::string>{"b_load"}) << trial;
    EXPECT_EQ(r.parameters[1].lower95, 0.0) << trial;
    ASSERT_EQ(r.rank_deficiencies.size(), 1u) << trial;
    EXPECT_EQ(r.rank_deficiencies[0].parameters,
              (std::vector<std::string>{"J_load", "k_s", "tau_sensor_offset"}))
        << trial;
  }
}

// A Gaussian prior centred at 0 (allowed for a parameter that may be 0) and a column the data
// leave at 0: "driven to zero" is measured against the prior's sigma (its mean 0 put nothing
// below it: b_load came out "identified" with [0, inf]), b_load at 1e-74 is at zero, and not
// also decided by its prior (the data alone do not see it, so FindDecidedByPrior listed it).
// Its prior's row (p - 0) / 0.01 has the slope p / 0.01 in z.
TEST(OutputErrorCovarianceTest, AParameterAtZeroUnderAPriorCentredAtZeroIsAtZeroNotDecidedByIt) {
  Eigen::MatrixXd j(4, 2);
  j << 2.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1e-72;
  std::vector<ParameterStart> starts(2, StartAt(1.0));
  starts[1].prior = PriorSpec{};
  starts[1].prior->sigma = 0.01;
  const OutputErrorResult r =
      CovarianceOf(j, {"J_load", "b_load"}, {1.0, 1e-74}, UncertaintyMethod::kWhite, starts, 1);
  ASSERT_FALSE(r.covariance_failed) << r.covariance_message;
  EXPECT_EQ(r.at_zero, std::vector<std::string>{"b_load"});
  EXPECT_FALSE(r.parameters[1].identifiable);
  EXPECT_TRUE(r.decided_by_prior.empty()) << r.decided_by_prior[0].reason;
}

// A Gaussian prior with a tiny positive mean (1e-6, sigma 0.01): b_load at 1e-10, between
// 1e-6 of the mean (1e-12) and 1e-6 of the sigma (1e-8), the data blind to it, is at zero:
// "driven to zero" is measured against the prior's scale, the larger of its mean and sigma.
TEST(OutputErrorCovarianceTest, AGaussianPriorsScaleIsTheLargerOfItsMeanAndSigma) {
  Eigen::MatrixXd j(4, 2);
  j << 2.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1e-10 / 0.01;
  std::vector<ParameterStart> starts(2, StartAt(1.0));
  starts[1].prior = PriorSpec{};
  starts[1].prior->mean = 1e-6;
  starts[1].prior->sigma = 0.01;
  const OutputErrorResult r =
      CovarianceOf(j, {"J_load", "b_load"}, {1.0, 1e-10}, UncertaintyMethod::kWhite, starts, 1);
  ASSERT_FALSE(r.covariance_failed) << r.covariance_message;
  EXPECT_EQ(r.at_zero, std::vector<std::string>{"b_load"});
}

// The bound on the data's information: b_load below 1e-6 of its start with a column in z of
// information 3 (p / sigma_p 1.73: 0 inside its 95 % interval) is held at zero; with 5 (2.24)
// it is a value.
TEST(OutputErrorCovarianceTest, HeldAtZeroWhenZeroIsInsideItsConditionalInterval) {
  for (const double information : {3.0, 5.0}) {
    Eigen::MatrixXd j = Eigen::MatrixXd::Zero(3, 2);
    j(0, 0) = 2.0;
    j(1, 0) = 1.0;
    j(2, 1) = std::sqrt(information);
    const OutputErrorResult r = CovarianceOf(j, {"J_load", "b_load"}, {1.0, 1e-9}, UncertaintyMethod::kWhite);
    ASSERT_FALSE(r.covariance_failed) << r.covariance_message;
    EXPECT_EQ(r.parameters[1].at_zero, information < 1.96 * 1.96) << information;
    EXPECT_EQ(r.parameters[1].identifiable, information > 1.96 * 1.96) << information;
  }
}

// b_load (may be 0) under a log-normal prior (median 1, factor 2) left at 1e-8 of its median,
// the data blind to it: the prior's information in z is the constant 1 / log(2)^2 = 2.08, so
// with it b_load's information never fell below the bound and it was not held (an interval
// [p / 3.9, 3.9 p] about 1e-8 and "decided by the prior"); the data's own information (0)
// decides: at zero, not decided by the prior.
TEST(OutputErrorCovarianceTest, ALogNormalPriorDoesNotKeepAParameterTheDataPutAtZeroOffZero) {
  Eigen::MatrixXd j(4, 2);
  const double factor_log = std::log(2.0);
  j << 2.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0 / factor_log;
  std::vector<ParameterStart> starts(2, StartAt(1.0));
  PriorSpec prior;
  prior.kind = PriorKind::kLogNormal;
  prior.median = 1.0;
  prior.factor = 2.0;
  starts[1].prior = prior;
  const OutputErrorResult r =
      CovarianceOf(j, {"J_load", "b_load"}, {1.0, 1e-8}, UncertaintyMethod::kWhite, starts, 1);
  ASSERT_FALSE(r.covariance_failed) << r.covariance_message;
  EXPECT_EQ(r.at_zero, std::vector<std::string>{"b_load"});
  EXPECT_TRUE(r.decided_by_prior.empty()) << r.decided_by_prior[0].reason;
}

// Every free parameter held at zero (a spec that fixes all but two frictions of a frictionless
// rig): no covariance to speak of, and no crash (the variance inflation had an empty matrix).
TEST(OutputErrorCovarianceTest, EveryFreeParameterHeldAtZeroIsNoCrash) {
  Eigen::MatrixXd j = Eigen::MatrixXd::Zero(5, 2);
  j(0, 0) = 1e-80;
  j(1, 1) = 1e-90;
  const OutputErrorResult r = CovarianceOf(j, {"b_load", "b_motor"}, {1e-80, 1e-90}, UncertaintyMethod::kHac);
  ASSERT_FALSE(r.covariance_failed) << r.covariance_message;
  EXPECT_EQ(r.at_zero, (std::vector<std::string>{"b_load", "b_motor"}));
  EXPECT_TRUE(r.rank_deficiencies.empty());
  EXPECT_TRUE(r.variance_inflation.empty());
}

// b_load and b_motor both below 1e-6 of their starts of 1000 but pinned by the data (columns in
// z 100 long), collinear with each other: the data see their sum, not the split. A rank
// deficiency naming both, not "at zero" for both (the at-zero test had looked at the values
// alone: every member of the null direction below 1e-6 of its start).
TEST(OutputErrorCovarianceTest, TwoParametersPinnedFarBelowTheirStartsAndCollinearAreADeficiency) {
  std::mt19937_64 rng(8);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd j(40, 3);
  for (int r = 0; r < 40; ++r) {
    j(r, 0) = 1.0 + normal(rng);
    j(r, 1) = 100.0 * normal(rng);
    j(r, 2) = 0.5 * j(r, 1);
  }
  std::vector<ParameterStart> starts(3, StartAt(1000.0));
  starts[0].value = 1.0;
  const OutputErrorResult r = CovarianceOf(j, {"J_load", "b_load", "b_motor"}, {1.0, 1e-4, 1e-4},
                                           UncertaintyMethod::kWhite, starts);
  ASSERT_FALSE(r.covariance_failed) << r.covariance_message;
  EXPECT_TRUE(r.at_zero.empty());
  ASSERT_EQ(r.rank_deficiencies.size(), 1u);
  EXPECT_EQ(r.rank_deficiencies[0].parameters, (std::vector<std::string>{"b_load", "b_motor"}));
}

// k_d (must be > 0) at 0.5, far below an equation-error start of 1e7, pinned by the data: a
// value with its interval, not "driven to zero" (a fault whose message was false).
TEST(OutputErrorCovarianceTest, APositiveParameterThePinFarBelowItsStartIsAValue) {
  std::mt19937_64 rng(9);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd j(40, 2);
  for (int r = 0; r < 40; ++r) {
    j(r, 0) = 1.0 + normal(rng);
    j(r, 1) = 100.0 * normal(rng);
  }
  std::vector<ParameterStart> starts(2, StartAt(1.0));
  starts[1].value = 1e7;
  const OutputErrorResult r = CovarianceOf(j, {"J_load", "k_d"}, {1.0, 0.5}, UncertaintyMethod::kWhite, starts);
  ASSERT_FALSE(r.covariance_failed) << r.covariance_message;
  EXPECT_TRUE(r.at_zero.empty());
  EXPECT_TRUE(r.rank_deficiencies.empty());
  EXPECT_TRUE(r.parameters[1].identifiable);
  EXPECT_GT(r.parameters[1].lower95, 0.4);
}

// The same fit with a prior on k_d (mean 1, sigma 0.5) that left it at 1e-12, two prior sigmas
// below the mean: the prior did not decide it (zero is only two sigma away, a cost of 2, and in log p its
// pull vanishes), so it is named as without a prior, and the reason says the prior was there.
// (A KUKA recording fitted with a damping prior of 2000 +- 2000 N m s/rad ended at k_d 8e-36
// and was written as a plant before.)
TEST(OutputErrorCovarianceTest, APositiveParameterDrivenToZeroDespiteItsPriorIsNamed) {
  const OutputErrorResult result = DrivenToZeroCovariance(KdPrior::kGiven);
  ASSERT_FALSE(result.covariance_failed) << result.covariance_message;
  const auto named = std::find_if(result.rank_deficiencies.begin(), result.rank_deficiencies.end(),
                                  [](const RankDeficiency& d) { return d.reason.find("k_d > 0") != std::string::npos; });
  ASSERT_NE(named, result.rank_deficiencies.end());
  EXPECT_EQ(named->parameters, std::vector<std::string>{"k_d"});
  EXPECT_NE(named->reason.find(", despite its prior (mean 1, sigma 0.5, which costs only 2 at zero"),
            std::string::npos)
      << named->reason;
  EXPECT_FALSE(result.parameters[2].identifiable);
  // ... and not also listed as decided by its prior.
  for (const RankDeficiency& d : result.decided_by_prior) {
    EXPECT_EQ(std::count(d.parameters.begin(), d.parameters.end(), "k_d"), 0) << d.reason;
  }
}

// A parameter at its prior's mean is not at zero, however far above it its start was (an
// equation-error start of 1.46e6 N m s/rad against a prior of 1 +- 0.5, the data blind to it):
// "driven to zero" is measured against the smaller of the two.
TEST(OutputErrorCovarianceTest, APositiveParameterAtItsPriorMeanFarBelowItsStartIsNotAtZero) {
  const OutputErrorResult result = DrivenToZeroCovariance(KdPrior::kGiven, 1.0, 1.46e6);
  ASSERT_FALSE(result.covariance_failed) << result.covariance_message;
  EXPECT_EQ(std::count(result.at_zero.begin(), result.at_zero.end(), "k_d"), 0);
  for (const RankDeficiency& d : result.rank_deficiencies) {
    EXPECT_EQ(d.reason.find("k_d > 0"), std::string::npos) << d.reason;
  }
}

// Two logs of 30 samples, y = 2 + theta2 x + e + g_log (e ~ N(0, 1), the logs' offsets g ~
// N(0, 0.5^2)), x informative in the first log only (zero in the second): theta2's direction
// is one log's alone. Its interval stays max(1.96 sigma_hac, t sigma_logs) with sigma_logs
// over the directions both logs inform (88.7 % coverage with the HAC interval alone, 98.6 %
// so, in 2000 replicates); the result, the plant record and the console name it and its share.
TEST(OutputErrorCovarianceTest, AParameterOneLogAloneInformsKeepsTheIntervalOverTheLogs) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd x(60, 2);
  Eigen::VectorXd y(60);
  const double offsets[2] = {0.5 * normal(rng), 0.5 * normal(rng)};
  for (int k = 0; k < 60; ++k) {
    x(k, 0) = 1.0;
    x(k, 1) = k < 30 ? normal(rng) + 0.4 : 0.0;
    y[k] = 2.0 + x(k, 1) + normal(rng) + offsets[k < 30 ? 0 : 1];
  }
  const Eigen::VectorXd beta = (x.transpose() * x).ldlt().solve(x.transpose() * y);
  const Eigen::VectorXd r = x * beta - y;  // residual x z - y: its Jacobian is x
  CovarianceStep step;
  step.evaluated = true;
  step.jacobian = Sparse(x);
  step.residuals.assign(r.data(), r.data() + r.size());
  step.layout = {{0, 0, 30, 1, 0}, {1, 0, 30, 1, 0}};
  step.num_logs = 2;
  step.names = {"q_load_offset", "tau_sensor_offset"};
  step.start.assign(2, ParameterStart{});
  step.z = step.values = {beta[0], beta[1]};
  step.is_log = {false, false};
  step.sign = {ParameterSign::kAny, ParameterSign::kAny};
  IdentifyResult identified;
  OutputErrorResult& oe = identified.output_error;
  oe.parameters.resize(2);
  for (int k = 0; k < 2; ++k) oe.parameters[k].name = step.names[k], oe.parameters[k].value = beta[k];
  ComputeCovariance(step, UncertaintyMethod::kHacAndLogs, &oe);
  ASSERT_FALSE(oe.covariance_failed) << oe.covariance_message;
  ASSERT_EQ(oe.uncertainty, UncertaintyMethod::kHacAndLogs);
  ASSERT_EQ(oe.logs_not_estimable, std::vector<std::string>{"tau_sensor_offset"});
  const Eigen::MatrixXd h = x.transpose() * x;
  ASSERT_EQ(oe.logs_not_estimable_share.size(), 1u);
  EXPECT_NEAR(oe.logs_not_estimable_share[0], 1.0 / (h(1, 1) * h.inverse()(1, 1)), 1e-9);
  EXPECT_EQ(oe.logs_holding_all, std::vector<int>{0});
  for (const ParameterEstimate& e : oe.parameters) {
    ASSERT_TRUE(std::isfinite(e.logs_sigma)) << e.name;
    EXPECT_GT(e.logs_sigma, 0.0) << e.name;
    EXPECT_NEAR(e.logs_dof, 1.0, 1e-9) << e.name;  // two logs: C - 1
    EXPECT_NEAR(e.logs_t_quantile, StudentTQuantileFractional(0.975, e.logs_dof), 1e-12);
    const double expected = std::max(e.hac_sigma, e.logs_t_quantile * e.logs_sigma / 1.96);
    EXPECT_NEAR(e.sigma, expected, 1e-12 * expected) << e.name;
  }
  const std::string yaml = io::FormatYaml(UncertaintyBlock(oe, 1e-3));
  EXPECT_NE(yaml.find("logs_scatter_not_estimable: {parameters: [tau_sensor_offset], "
                      "variance_share: {tau_sensor_offset: "),
            std::string::npos)
      << yaml;
  EXPECT_NE(yaml.find("held_by_logs: [1]"), std::string::npos) << yaml;
  // The record of the correction and of each parameter's degrees of freedom and t.
  EXPECT_NE(yaml.find("cluster_correction: cr2\n"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("logs_degrees_of_freedom:\n  q_load_offset: 1\n  tau_sensor_offset: 1\n"),
            std::string::npos)
      << yaml;
  EXPECT_NE(yaml.find("logs_t_quantiles:\n  q_load_offset: 12.7062\n  tau_sensor_offset: 12.7062\n"),
            std::string::npos)
      << yaml;
  EXPECT_NE(FormatLogsNotEstimable(identified).find("notice: tau_sensor_offset: "),
            std::string::npos);
}

}  // namespace
}  // namespace ninatune::identification
