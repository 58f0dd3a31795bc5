// The covariance step (identification/output_error_covariance.h) with a log-normal prior, on a
// Jacobian built by hand: the prior's information in z = log p is 1 / (log factor)^2 whatever
// p is (a Gaussian prior's is (p / sigma)^2), in the posterior, in the sandwich's priors part
// and in the rank test of the data alone.
#include <gtest/gtest.h>

#include <Eigen/Sparse>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "identification/output_error_covariance.h"

namespace ninatune::identification {
namespace {

// J_load seen by three output rows; k_s at 0.1, unseen by them (a zero column), with a
// log-normal prior {median 0.2, factor 3} and its row (z - log 0.2) / log 3.
OutputErrorResult UnseenBehindALogNormalPrior(UncertaintyMethod method) {
  const double log_f = std::log(3.0);
  Eigen::MatrixXd j = Eigen::MatrixXd::Zero(4, 2);
  j(0, 0) = 2.0;
  j(1, 0) = 1.0;
  j(3, 1) = 1.0 / log_f;
  CovarianceStep step;
  step.evaluated = true;
  step.jacobian = j.sparseView(0.0, 0.0);
  step.residuals = {0.1, -0.2, 0.3, (std::log(0.1) - std::log(0.2)) / log_f};
  step.layout = {{0, 0, 3, 1, 0}};
  step.num_logs = 1;
  step.names = {"J_load", "k_s"};
  step.start.assign(2, ParameterStart{});
  step.start[0].value = 1.0;
  step.start[1].value = 0.1;
  PriorSpec prior;
  prior.kind = PriorKind::kLogNormal;
  prior.median = 0.2;
  prior.factor = 3.0;
  step.start[1].prior = prior;
  step.values = {1.0, 0.1};
  step.z = {0.0, std::log(0.1)};
  step.is_log = {true, true};
  step.sign = {ParameterSign::kPositive, ParameterSign::kPositive};
  OutputErrorResult result;
  result.parameters.resize(2);
  for (int k = 0; k < 2; ++k) {
    result.parameters[k].name = step.names[k];
    result.parameters[k].value = step.values[k];
  }
  ComputeCovariance(step, method, &result);
  return result;
}

// The posterior of the unseen k_s is its prior: sigma of log k_s = log 3, so sigma = 0.1 log 3,
// in the white covariance and in the HAC sandwich (whose priors part is added to the meat);
// the data alone do not see it, so it is listed as decided by its prior. (With a Gaussian
// prior's slope p / sigma, the data's information would have kept 1 / log(3)^2 - 0.01 and
// k_s would not be listed, and the sandwich's sigma would be 0.012, 9x too small.)
TEST(LogNormalPriorCovarianceTest, AnUnseenParameterHasItsPriorsSigmaInLogUnitsAndIsDecidedByIt) {
  for (const UncertaintyMethod method : {UncertaintyMethod::kWhite, UncertaintyMethod::kHac}) {
    const OutputErrorResult r = UnseenBehindALogNormalPrior(method);
    ASSERT_FALSE(r.covariance_failed) << r.covariance_message;
    EXPECT_NEAR(r.parameters[1].sigma, 0.1 * std::log(3.0), 1e-9) << static_cast<int>(method);
    EXPECT_EQ(r.decided_by_prior.size(), 1u) << static_cast<int>(method);
    if (r.decided_by_prior.size() == 1u) {
      EXPECT_EQ(r.decided_by_prior[0].parameters, std::vector<std::string>{"k_s"});
    }
    EXPECT_TRUE(r.rank_deficiencies.empty());
  }
}

}  // namespace
}  // namespace ninatune::identification
