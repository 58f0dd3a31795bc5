#include "identification/output_error_covariance.h"

#include <Eigen/SparseQR>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>

#include "identification/long_run_covariance.h"
#include "identification/student_t.h"

namespace ninatune::identification {
namespace {

// A positive parameter below this fraction of its start (or of its prior's scale, if that is
// smaller) has been driven to zero by the fit ...
constexpr double kAtZeroFraction = 1e-6;
// ... and is held at zero (ComputeCovariance) when, besides, the data alone cannot tell it from
// 0: their information on z = log p (weighted residuals, without the priors) is below 1.96^2,
// p / sigma_p below 1.96 with every other parameter known and white residuals, so that 0 is
// inside that conditional white 95 % interval. (Conditional and white on purpose: the
// sandwich and the marginal covariance depend on which parameters are held. A parameter just
// above the bound whose sandwich interval is wider is not held, and gets a log interval.)
constexpr double kHeldInformation = 1.96 * 1.96;

// A prior's scale, what "driven to zero" is measured against when it is below the start (a
// start far above the prior must not make the prior's own value look like zero): a log-normal
// prior's median; a Gaussian prior's mean or, if larger, its sigma (a mean of 0 or 1e-6
// would put nothing, or next to nothing, below it). Empty without a prior or above the start.
struct PriorReference {
  double value = 0.0;
  const char* what = "";
};
std::optional<PriorReference> PriorScale(const ParameterStart& s) {
  if (!s.prior) return std::nullopt;
  const PriorSpec& prior = *s.prior;
  PriorReference r;
  if (prior.kind == PriorKind::kGaussian) {
    r = prior.mean >= prior.sigma ? PriorReference{prior.mean, "its prior's mean"}
                                  : PriorReference{prior.sigma, "its prior's sigma"};
  } else {
    r = {prior.median, "its prior's median"};
  }
  if (!(r.value > 0.0) || !(r.value < s.value)) return std::nullopt;
  return r;
}

double AtZeroReference(const ParameterStart& s) {
  const std::optional<PriorReference> prior = PriorScale(s);
  return prior ? prior->value : s.value;
}

bool AtZero(const ParameterStart& s, double value) { return value < kAtZeroFraction * AtZeroReference(s); }
// What the message of a positive parameter driven to zero despite its prior says of the prior:
// a Gaussian one costs only (mean / sigma)^2 / 2 at zero, a log-normal one grows without bound
// (its cost at the value reached).
std::string AgainstPrior(const PriorSpec& prior, double value) {
  if (prior.kind == PriorKind::kGaussian) {
    return fmt::format(
        ", despite its prior (mean {:.6g}, sigma {:.6g}, which costs only {:.3g} at zero; "
        "a prior whose sigma is well below its mean holds it)",
        prior.mean, prior.sigma, 0.5 * (prior.mean / prior.sigma) * (prior.mean / prior.sigma));
  }
  const double r = (std::log(value) - std::log(prior.median)) / std::log(prior.factor);
  return fmt::format(
      ", despite its log-normal prior (median {:.6g}, factor {:.4g}, which costs {:.3g} there: "
      "what the data gain by it is more)",
      prior.median, prior.factor, 0.5 * r * r);
}

// The LDL^T of the shooting-state block D = J_x^T J_x is used while every pivot keeps more
// than this fraction of its diagonal entry: fewer than ten of the sixteen digits cancelled
// (a pivot d_i = D_ii - what the earlier states explain; invariant to the states' scaling).
constexpr double kPivotFraction = 1e-10;
// The standard normal's 0.975 quantile: the half-width of a 95 % interval in sigmas.
constexpr double kNormal975 = 1.96;

// A parameter the log barely sees: its data-only information is below its prior's. In the
// posterior (data and prior) the marginal variance of z_k is then above half the prior's
// variance 1 / slope^2 (one parameter: 1 / (d + p) > 1 / (2 p) exactly when d < p; with
// correlated parameters the marginal variance counts what the others take away). `cov` is
// the covariance the intervals are made of (z coordinates, free parameters: the white one,
// or the sandwich that widens it for correlated residuals and the scatter between logs), so
// d is the data's effective information, the one the printed interval shows. Such a
// parameter is listed in decided_by_prior, with the numbers, unless the rank test listed it
// already, or it is not separable, or at zero (the data's answer; a fault if it must be > 0:
// RankTest); the data's marginal
// information, reported, is 1 / variance - the prior's.
void ListPriorDominated(const Eigen::MatrixXd& cov, const std::vector<int>& free,
                        const std::vector<bool>& separable, const std::vector<std::string>& names,
                        const std::vector<ParameterStart>& start, const std::vector<bool>& is_log,
                        const std::vector<double>& p, OutputErrorResult* result) {
  const int nz = static_cast<int>(free.size());
  for (int k = 0; k < nz; ++k) {
    const ParameterStart& s = start[free[k]];
    if (!s.prior || !separable[free[k]] || result->parameters[free[k]].at_zero) continue;
    const double slope = s.prior->Slope(p[free[k]], is_log[free[k]]);
    const double prior_information = slope * slope;
    const double variance_ratio = cov(k, k) * prior_information;  // posterior / prior variance
    if (!(prior_information > 0.0) || !(variance_ratio > 0.5) || !std::isfinite(variance_ratio)) continue;
    const std::string& name = names[free[k]];
    bool listed = false;
    for (const RankDeficiency& d : result->decided_by_prior) {
      listed = listed || std::find(d.parameters.begin(), d.parameters.end(), name) != d.parameters.end();
    }
    if (listed) continue;
    RankDeficiency d;
    d.parameters = {name};
    d.reason = fmt::format(
        "the data's information on it is {:.3g} of its prior's (posterior variance {:.3g} of the "
        "prior's{}, above one half): the prior on {} decides it, not the log",
        std::max(1.0 / variance_ratio - 1.0, 0.0), variance_ratio,
        is_log[free[k]] ? ", in log units" : "", name);
    result->decided_by_prior.push_back(std::move(d));
  }
}

// The eigen-decomposition of the scaled information: eigenvalues (ascending within the held
// and within the others) and eigenvectors (columns) over the free parameters.
struct ScaledEigen {
  Eigen::VectorXd values;
  Eigen::MatrixXd vectors;
};

// `normalised` decomposed over the parameters not held at zero; each held one is its own
// eigenvector e_k with eigenvalue 0, first. (Decomposed with them, an exact 0 beside a
// collinearity's rounding-level eigenvalue let the solver mix the two eigenvectors, and a
// held parameter was named inside the collinearity.) False when the decomposition failed.
bool DecomposeNotHeld(const Eigen::MatrixXd& normalised, const std::vector<bool>& held, ScaledEigen* out) {
  const Eigen::Index nz = normalised.rows();
  std::vector<Eigen::Index> kept, held_index;
  for (Eigen::Index k = 0; k < nz; ++k) (held[static_cast<std::size_t>(k)] ? held_index : kept).push_back(k);
  const Eigen::Index nk = static_cast<Eigen::Index>(kept.size());
  out->values = Eigen::VectorXd::Zero(nz);
  out->vectors = Eigen::MatrixXd::Zero(nz, nz);
  Eigen::Index column = 0;
  for (const Eigen::Index k : held_index) out->vectors(k, column++) = 1.0;
  if (nk == 0) return true;
  Eigen::MatrixXd sub(nk, nk);
  for (Eigen::Index a = 0; a < nk; ++a) {
    for (Eigen::Index b = 0; b < nk; ++b) sub(a, b) = normalised(kept[a], kept[b]);
  }
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(sub);
  if (eig.info() != Eigen::Success || !eig.eigenvalues().allFinite()) return false;
  for (Eigen::Index i = 0; i < nk; ++i, ++column) {
    out->values[column] = eig.eigenvalues()[i];
    for (Eigen::Index a = 0; a < nk; ++a) out->vectors(kept[a], column) = eig.eigenvectors()(a, i);
  }
  return true;
}

// The unit-diagonal scale of `info` (its diagonal's square root, floored at 1e-150), 1 for a
// parameter held at zero (rounding in its row must not be multiplied by 1e150).
Eigen::VectorXd InformationScale(const Eigen::MatrixXd& info, const std::vector<bool>& held) {
  Eigen::VectorXd scale = info.diagonal().cwiseMax(1e-300).cwiseSqrt();
  for (Eigen::Index k = 0; k < scale.size(); ++k) {
    if (held[static_cast<std::size_t>(k)]) scale[k] = 1.0;
  }
  return scale;
}

// The data's own information on each free z (the diagonal of `info` without the priors' terms).
Eigen::VectorXd DataInformation(const Eigen::MatrixXd& info, const std::vector<int>& free,
                                const std::vector<ParameterStart>& start, const std::vector<bool>& is_log,
                                const std::vector<double>& p) {
  Eigen::VectorXd data = info.diagonal();
  for (std::size_t k = 0; k < free.size(); ++k) {
    const ParameterStart& s = start[free[k]];
    if (!s.prior) continue;
    const double slope = s.prior->Slope(p[free[k]], is_log[free[k]]);
    data[static_cast<Eigen::Index>(k)] -= slope * slope;
  }
  return data;
}

// The directions that the data alone do not see and a prior decides (see the header): the
// rank test of `info` (free parameters, z coordinates) with the priors taken off, over the
// parameters not held at zero (a held one is at zero, the data's answer, not the prior's).
void FindDecidedByPrior(const Eigen::MatrixXd& info, const std::vector<int>& free,
                        const std::vector<bool>& held, const std::vector<std::string>& names,
                        const std::vector<ParameterStart>& start, const std::vector<bool>& is_log,
                        const std::vector<double>& p, OutputErrorResult* result) {
  const int nz = static_cast<int>(free.size());
  Eigen::MatrixXd data = info;
  bool any = false;
  for (int k = 0; k < nz; ++k) {
    const ParameterStart& s = start[free[k]];
    if (!s.prior) continue;
    const double slope = s.prior->Slope(p[free[k]], is_log[free[k]]);
    data(k, k) -= slope * slope;
    any = true;
  }
  if (!any) return;
  const Eigen::VectorXd scale = InformationScale(info, held);
  const Eigen::MatrixXd normalised =
      scale.cwiseInverse().asDiagonal() * data * scale.cwiseInverse().asDiagonal();
  ScaledEigen eig;
  if (!DecomposeNotHeld(normalised, held, &eig)) return;  // the posterior's decomposition fails too
  const double largest = eig.values.maxCoeff();
  // The held ones' eigenvectors come first (DecomposeNotHeld): at zero, not the prior's.
  const int held_count = static_cast<int>(std::count(held.begin(), held.end(), true));
  for (int k = held_count; k < nz; ++k) {
    if (eig.values[k] > 1e-8 * largest) continue;
    RankDeficiency d;
    std::vector<std::pair<double, std::string>> terms;
    std::vector<std::string> with_prior;
    for (int i = 0; i < nz; ++i) {
      if (std::abs(eig.vectors(i, k)) < 0.1) continue;
      d.parameters.push_back(names[free[i]]);
      terms.emplace_back(eig.vectors(i, k), names[free[i]]);
      if (start[free[i]].prior) with_prior.push_back(names[free[i]]);
    }
    if (with_prior.empty()) continue;  // the posterior test finds it: a fault
    d.reason = fmt::format(
        "the data alone do not see {} (the scaled combination {}: eigenvalue {:.2g} of the "
        "largest without the priors); the prior on {} decides it",
        d.parameters.size() == 1 ? "it" : "them", FormatCombination(terms),
        std::max(eig.values[k], 0.0) / largest, fmt::format("{}", fmt::join(with_prior, ", ")));
    result->decided_by_prior.push_back(std::move(d));
  }
}

// How the shooting states were eliminated from the information (SchurInformation).
enum class StateElimination { kLdlt, kQr };

// The free parameters' information with the states eliminated by a QR factorisation of the
// state columns, each scaled to unit norm (the states in units of their own information):
// info = (Q2^T J_z)^T (Q2^T J_z), Q2 the orthogonal complement of the states' columns, and
// D^-1 B^T = J_x^+ J_z. The same quantities as the LDL^T of D = J_x^T J_x in exact
// arithmetic, without squaring the condition number of J_x. False: the QR failed.
bool SchurInformationByQr(const Eigen::SparseMatrix<double>& jac, int nz, Eigen::MatrixXd* info,
                          Eigen::MatrixXd* state_projection) {
  const Eigen::Index states = jac.cols() - nz;
  Eigen::SparseMatrix<double> jx = jac.rightCols(states);
  Eigen::VectorXd inverse_norm(states);
  for (Eigen::Index k = 0; k < states; ++k) {
    const double norm = jx.col(k).norm();
    inverse_norm[k] = norm > 0.0 ? 1.0 / norm : 1.0;
  }
  jx = jx * inverse_norm.asDiagonal();
  jx.makeCompressed();
  Eigen::SparseQR<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> qr(jx);
  if (qr.info() != Eigen::Success) return false;
  const Eigen::MatrixXd jz = Eigen::MatrixXd(jac.leftCols(nz));
  const Eigen::MatrixXd rotated = qr.matrixQ().adjoint() * jz;
  const Eigen::MatrixXd orthogonal = rotated.bottomRows(jac.rows() - qr.rank());
  *info = orthogonal.transpose() * orthogonal;
  const Eigen::MatrixXd scaled_projection = qr.solve(jz);
  *state_projection = inverse_norm.asDiagonal() * scaled_projection;
  return info->allFinite() && state_projection->allFinite();
}

// The free parameters' information with the states eliminated, and D^-1 B^T (the states'
// least-squares response to z; empty without states). By the LDL^T of D = J_x^T J_x while
// every pivot keeps kPivotFraction of its diagonal entry; past that (or with a pivot that is
// not positive, which a sum of squares cannot have), D has lost the digits that the
// elimination needs (its condition is the square of J_x's), and the QR of the unit-scaled
// state columns does it instead. False: both failed.
bool SchurInformation(const Eigen::SparseMatrix<double>& jac, int nz, Eigen::MatrixXd* info,
                      Eigen::MatrixXd* state_projection, StateElimination* elimination) {
  const Eigen::Index cols = jac.cols();
  const Eigen::SparseMatrix<double> jtj = Eigen::SparseMatrix<double>(jac.transpose()) * jac;
  *info = Eigen::MatrixXd(jtj.topLeftCorner(nz, nz));
  if (cols > nz) {
    const Eigen::MatrixXd b = Eigen::MatrixXd(jtj.block(0, nz, nz, cols - nz));
    const Eigen::SparseMatrix<double> d = jtj.block(nz, nz, cols - nz, cols - nz);
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(d);
    bool reliable = ldlt.info() == Eigen::Success;
    for (Eigen::Index i = 0; reliable && i < d.rows(); ++i) {
      // The pivot of state i (vectorD is in the fill-reducing order) against its diagonal.
      const double pivot = ldlt.vectorD()[ldlt.permutationP().indices()[i]];
      reliable = pivot > kPivotFraction * d.coeff(i, i);
    }
    if (!reliable) {
      *elimination = StateElimination::kQr;
      if (!SchurInformationByQr(jac, nz, info, state_projection)) return false;
      *info = 0.5 * (*info + info->transpose());
      return true;
    }
    const Eigen::MatrixXd bt = b.transpose();
    *state_projection = ldlt.solve(bt);
    *info -= b * *state_projection;
  }
  *info = 0.5 * (*info + info->transpose());
  return true;
}

// The rank test of the scaled information (see output_error.h): the separable parameters;
// fills not_separable, rank_deficiencies and at_zero.
std::vector<bool> RankTest(const CovarianceStep& c, const std::vector<int>& free,
                           const ScaledEigen& eig, const std::vector<bool>& held, OutputErrorResult* out) {
  const int nz = static_cast<int>(free.size());
  const std::vector<std::string>& names = c.names;
  const std::vector<double>& p = c.values;
  const std::vector<ParameterStart>& start = c.start;
  OutputErrorResult& result = *out;
  const double largest = eig.values.maxCoeff();
  std::vector<bool> separable(names.size(), true);
  // Parameters held at zero (ComputeCovariance): d/dz = p d/dp vanishes with p, so the
  // direction is lost to the log parametrisation, not to the data, which put them at their
  // lower limit (Table 5's rig has no friction at all). Each is its own eigenvector.
  for (int k = 0; k < nz; ++k) {
    if (!held[k]) continue;
    separable[free[k]] = false;
    result.parameters[free[k]].at_zero = true;
    result.at_zero.push_back(names[free[k]]);
  }
  // The held ones' eigenvectors come first (DecomposeNotHeld); the others are the test.
  const int held_count = static_cast<int>(std::count(held.begin(), held.end(), true));
  for (int k = held_count; k < nz; ++k) {
    if (eig.values[k] > 1e-8 * largest) continue;
    std::string members;
    std::vector<std::pair<double, std::string>> terms;
    RankDeficiency deficiency;
    const Eigen::VectorXd v = eig.vectors.col(k);
    for (int i = 0; i < nz; ++i) {
      if (std::abs(v[i]) < 0.1) continue;
      separable[free[i]] = false;
      deficiency.parameters.push_back(names[free[i]]);
      members += (members.empty() ? "" : ", ") + names[free[i]];
      terms.emplace_back(v[i], names[free[i]]);
    }
    const std::string combination = FormatCombination(terms);
    result.not_separable.push_back(fmt::format("{} (the scaled combination {} is not seen)",
                                               members, combination));
    deficiency.reason =
        deficiency.parameters.size() == 1
            ? fmt::format("no output depends on it (its output-error Jacobian column, with the "
                          "shooting states eliminated, is zero or a combination of the others: "
                          "eigenvalue {:.2g} of the largest)",
                          eig.values[k] / largest)
            : fmt::format("their output-error Jacobian columns are collinear (the scaled "
                          "combination {} changes no output)",
                          combination);
    result.rank_deficiencies.push_back(std::move(deficiency));
  }
  // At zero is the data's answer for a parameter that may be 0 (friction); one that must be
  // > 0 (an inertia, the spring, the joint damping) held at zero (below kAtZeroFraction of its
  // start and not told from 0 by the data) is no plant: the log does not give it. (One the
  // data pin far below its start is a value.) A prior does not change that: a Gaussian
  // prior on p costs at most (mean / sigma)^2 / 2 at p = 0, and in z = log p its pull p (p - mean) / sigma^2 vanishes
  // with p, so a parameter at zero despite its prior is where the data (or a term the model
  // lacks) put it, not where the prior decided. (A log-normal prior's cost grows without bound
  // as p -> 0; a parameter held below 1e-6 of its median despite it is no plant either.)
  for (int k = 0; k < nz; ++k) {
    const int j = free[k];
    if (c.sign[j] != ParameterSign::kPositive || !held[k]) continue;
    const std::optional<PriorSpec>& prior = start[j].prior;
    const std::optional<PriorReference> scale = PriorScale(start[j]);
    const std::string reference =
        fmt::format("{} {:.6g}", scale ? scale->what : "its start", AtZeroReference(start[j]));
    const std::string against_prior = prior ? AgainstPrior(*prior, p[j]) : "";
    result.rank_deficiencies.push_back(
        {{names[j]},
         fmt::format("the fit drove it to zero ({:.3g}, below {:.0e} of {}), its lower limit{}, and "
                     "a rig needs {} > 0: the log does not separate {} from the other terms of the "
                     "model (or a term the model lacks takes its place)",
                     p[j], kAtZeroFraction, reference, against_prior, names[j], names[j])});
    // Not decided by its prior, then, but a fault: FindDecidedByPrior leaves held parameters
    // out (at p -> 0 the data's information in z = log p scales as p^2, a Gaussian prior's
    // too, (p / sigma)^2, and a log-normal prior's is the constant 1 / (log factor)^2, so the
    // prior would look decisive).
  }
  return separable;
}

// A parameter with more than this share of its variance in directions that one log alone
// informs (long_run_covariance.h) is named: its sigma_logs leaves that part out (the HAC
// sigma covers it). A log is named behind it when its own lost directions hold more than
// kBehindShare of that variance (below it: rounding).
constexpr double kNotEstimableShare = 0.01;
constexpr double kBehindShare = 1e-6;

// The logs (indices) whose lost directions hold a flagged parameter's variance.
std::vector<int> LogsBehind(const ClusterCovariance& clusters, const std::vector<int>& flagged) {
  std::vector<int> logs;
  for (std::size_t i = 0; i < clusters.not_estimable_logs.size(); ++i) {
    for (const int k : flagged) {
      if (clusters.not_estimable_share_by_log[i][k] > kBehindShare) {
        logs.push_back(clusters.not_estimable_logs[i]);
        break;
      }
    }
  }
  return logs;
}

// The z variances of the free parameters beside the one the intervals use: the white one
// (inverse information), and with the cluster term over logs the HAC and the cluster ones
// (empty without it).
struct SideVariances {
  Eigen::VectorXd white;
  Eigen::VectorXd hac;
  Eigen::VectorXd logs;
  Eigen::VectorXd logs_dof;  // the cluster term's degrees of freedom and its t quantile
  Eigen::VectorXd logs_t;
};

// The priors' information (pseudo-observations with their stated sigma, in parameter or, for a
// log-normal prior, log units), added to a meat.
void AddPriorInformation(const CovarianceStep& c, const std::vector<int>& free,
                         Eigen::MatrixXd* meat) {
  for (int k = 0; k < static_cast<int>(free.size()); ++k) {
    const ParameterStart& ps = c.start[free[k]];
    if (!ps.prior) continue;
    const double slope = ps.prior->Slope(c.values[free[k]], c.is_log[free[k]]);
    (*meat)(k, k) += slope * slope;
  }
}

// Per log, in the order of the logs (0 for one without samples): the mean over the
// parameters (those with information) of its share H_c,kk / H_kk of the output residuals'
// information (output_error.h).
std::vector<double> InformationShares(const ShootingScores& scores) {
  Eigen::VectorXd total = Eigen::VectorXd::Zero(scores.join_information.rows());
  for (const Eigen::VectorXd& d : scores.information_diagonal) total += d;
  std::vector<double> shares;
  for (std::size_t l = 0; l < scores.series.size(); ++l) {
    if (scores.series[l].rows() == 0) {
      shares.push_back(0.0);
      continue;
    }
    double sum = 0.0;
    int counted = 0;
    for (Eigen::Index k = 0; k < total.size(); ++k) {
      if (!(total[k] > 0.0)) continue;
      sum += scores.information_diagonal[l][k] / total[k];
      ++counted;
    }
    shares.push_back(counted > 0 ? sum / counted : 0.0);
  }
  return shares;
}

// OutputErrorResult::variance_inflation: the eigenvalues of H Sigma over the directions the
// data see, H = s V diag(e) V^T s from the scaled information's eigen-decomposition `eig`
// (s: `scale`), as those of diag(e)^1/2 V^T s Sigma s V diag(e)^1/2 (symmetric; I for the
// white Sigma = H^-1).
std::vector<double> VarianceInflation(const ScaledEigen& eig, const Eigen::VectorXd& scale,
                                      const Eigen::MatrixXd& cov) {
  const Eigen::VectorXd& e = eig.values;
  const double largest = e.maxCoeff();
  std::vector<Eigen::Index> seen;
  for (Eigen::Index k = 0; k < e.size(); ++k) {
    if (e[k] > 1e-8 * largest) seen.push_back(k);
  }
  if (seen.empty()) return {};  // every free parameter held at zero or unseen
  Eigen::MatrixXd root(e.size(), static_cast<Eigen::Index>(seen.size()));
  for (std::size_t i = 0; i < seen.size(); ++i) {
    root.col(static_cast<Eigen::Index>(i)) = eig.vectors.col(seen[i]) * std::sqrt(e[seen[i]]);
  }
  const Eigen::MatrixXd scaled = scale.asDiagonal() * cov * scale.asDiagonal();
  const Eigen::MatrixXd m = root.transpose() * scaled * root;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> inflation(0.5 * (m + m.transpose()),
                                                           Eigen::EigenvaluesOnly);
  const Eigen::VectorXd& lambda = inflation.eigenvalues();
  return std::vector<double>(lambda.data(), lambda.data() + lambda.size());
}

// The sandwich (see output_error.h): the HAC meat of the profile scores plus the joins' and
// the priors' information (pseudo-observations), and for kHacAndLogs with two or more logs
// the cluster-robust meat of the logs' total scores (output residuals and joins:
// shooting_scores.h), the priors' part at the normal quantile; the covariance
// then is the HAC one scaled per parameter to the wider of the two 95 % half-widths. `cov`:
// the white covariance in, the sandwich out. Returns which term was not finite, if any.
enum class SandwichFailure { kNone, kHac, kLogs };
SandwichFailure SandwichCovarianceOfFit(const CovarianceStep& c, const std::vector<int>& free,
                                        const Eigen::MatrixXd& state_projection,
                                        UncertaintyMethod method, Eigen::MatrixXd* cov,
                                        SideVariances* side, OutputErrorResult* result) {
  const int nz = static_cast<int>(free.size());
  const ShootingScores scores =
      ShootingScoreSeries(c.jacobian, c.residuals, state_projection, nz, c.layout, c.num_logs);
  const LongRunCovariance meat = EstimateLongRunCovariance(scores.series);
  Eigen::MatrixXd hac_meat = meat.meat + scores.join_information;
  AddPriorInformation(c, free, &hac_meat);
  const Eigen::MatrixXd bread = *cov;
  *cov = SandwichCovariance(bread, hac_meat);
  if (!cov->allFinite()) return SandwichFailure::kHac;
  result->uncertainty = UncertaintyMethod::kHac;
  result->hac_bandwidth = meat.bandwidth;
  result->hac_score_rho = meat.mean_rho;
  if (method != UncertaintyMethod::kHacAndLogs) return SandwichFailure::kNone;
  // Each log's total score: its output residuals' and its joins' (shooting_scores.h).
  const ClusterCovariance clusters = EstimateClusterCovariance(
      scores.series, scores.join_totals, scores.information, ClusterCorrection::kCr2);
  if (clusters.clusters < 2) return SandwichFailure::kNone;
  // The between-log part is estimated (Bell and McCaffrey's degrees of freedom, at most
  // C - 1: t), the priors' part is known (the normal quantile): t^2 sigma_logs^2 = t^2 V_logs
  // + 1.96^2 V_priors. (Both with t, a tight prior alone widened two copies of one log 3.6
  // times.)
  // A parameter at zero (its lower limit) gets no interval (WriteIntervals) and has no
  // scatter between the logs: it is held at its limit. Its row and column are left out of
  // the term over the logs. With next to no information its white variance is huge (6.6e276
  // for b_load in the KUKA axis 2 A + B fit, reports/kuka/), and the leverage correction
  // leaves rounding of 1e-27 in its row of the meat, where the HAC meat has 1e-274: bread *
  // meat * bread overflowed for every parameter. Without a parameter at zero, `held` is
  // `bread` and `logs_meat` the cluster meat, bit for bit.
  Eigen::MatrixXd held = bread;
  Eigen::MatrixXd logs_meat = clusters.meat;
  for (int k = 0; k < nz; ++k) {
    if (!result->parameters[free[k]].at_zero) continue;
    held.row(k).setZero();
    held.col(k).setZero();
    logs_meat.row(k).setZero();
    logs_meat.col(k).setZero();
  }
  const Eigen::MatrixXd logs = SandwichCovariance(held, logs_meat);
  Eigen::MatrixXd prior_meat = Eigen::MatrixXd::Zero(nz, nz);
  AddPriorInformation(c, free, &prior_meat);
  const Eigen::MatrixXd priors = SandwichCovariance(bread, prior_meat);
  if (!logs.allFinite() || !priors.allFinite()) return SandwichFailure::kLogs;
  const double t_clusters = StudentTQuantile(0.975, clusters.clusters - 1);
  // Per parameter t at Bell and McCaffrey's degrees of freedom (C - 1 for equal logs, fewer
  // where one log's term is small and the others' are nearly opposite; long_run_covariance.h).
  const Eigen::VectorXd dof = ClusterDegreesOfFreedom(clusters, held);
  if (!dof.allFinite()) return SandwichFailure::kLogs;  // its trace or squares overflowed
  side->hac = cov->diagonal();
  side->logs = logs.diagonal();
  side->logs_dof = dof;
  side->logs_t = Eigen::VectorXd::Constant(nz, std::nan(""));
  Eigen::VectorXd widen = Eigen::VectorXd::Ones(nz);
  std::vector<int> flagged;
  for (int k = 0; k < nz; ++k) {
    if (clusters.not_estimable_share.size() > 0 && !result->parameters[free[k]].at_zero &&
        clusters.not_estimable_share[k] > kNotEstimableShare) {
      // One log holds all the logs' information on part of it: the meat leaves that part out,
      // the rest is still a valid between-log variance (the HAC term covers the part left out).
      result->logs_not_estimable.push_back(c.names[free[k]]);
      result->logs_not_estimable_share.push_back(clusters.not_estimable_share[k]);
      flagged.push_back(k);
    }
    const double t = StudentTQuantileFractional(0.975, dof[k]);
    side->logs[k] += (kNormal975 * kNormal975 / (t * t)) * priors(k, k);
    const double hac = std::sqrt(std::max(side->hac[k], 0.0));
    const double cluster = std::sqrt(std::max(side->logs[k], 0.0));
    if (hac > 0.0 && t * cluster > kNormal975 * hac) widen[k] = t * cluster / (kNormal975 * hac);
    side->logs_t[k] = t;
  }
  *cov = widen.asDiagonal() * *cov * widen.asDiagonal();
  result->uncertainty = UncertaintyMethod::kHacAndLogs;
  result->logs = clusters.clusters;
  result->logs_t_quantile = t_clusters;
  result->logs_information_share = InformationShares(scores);
  result->logs_correction = ClusterCorrectionName(clusters.correction);
  result->logs_holding_all = LogsBehind(clusters, flagged);
  return SandwichFailure::kNone;
}

// The delta method from z to the parameters, the correlation, and the free parameters'
// sigmas and intervals (see output_error.h).
void WriteIntervals(const CovarianceStep& c, const std::vector<int>& free,
                    const std::vector<bool>& separable, const Eigen::MatrixXd& cov_z_free,
                    const SideVariances& side, OutputErrorResult* out) {
  const int np = static_cast<int>(c.names.size());
  const int nz = static_cast<int>(free.size());
  const std::vector<bool>& is_log = c.is_log;
  const std::vector<double>& p = c.values;
  const std::vector<double>& z = c.z;
  OutputErrorResult& result = *out;
  Eigen::MatrixXd cov = Eigen::MatrixXd::Zero(np, np);
  for (int a = 0; a < nz; ++a) {
    for (int b = 0; b < nz; ++b) {
      const double da = is_log[free[a]] ? p[free[a]] : 1.0;
      const double db = is_log[free[b]] ? p[free[b]] : 1.0;
      cov(free[a], free[b]) = da * db * cov_z_free(a, b);
    }
  }
  result.covariance.assign(np, std::vector<double>(np, 0.0));
  result.correlation.assign(np, std::vector<double>(np, 0.0));
  for (int a = 0; a < np; ++a) {
    for (int b = 0; b < np; ++b) {
      result.covariance[a][b] = cov(a, b);
      const double denom = std::sqrt(cov(a, a) * cov(b, b));
      result.correlation[a][b] = a == b ? 1.0 : (denom > 0.0 ? cov(a, b) / denom : 0.0);
    }
  }
  for (int k = 0; k < nz; ++k) {
    const int j = free[k];
    ParameterEstimate& e = result.parameters[j];
    e.identifiable = separable[j];
    if (!separable[j]) {
      e.sigma = e.white_sigma = std::nan("");
      e.lower95 = e.at_zero ? 0.0 : -INFINITY;
      e.upper95 = INFINITY;
      continue;
    }
    const double sigma_z = std::sqrt(std::max(cov_z_free(k, k), 0.0));
    e.sigma = std::sqrt(std::max(cov(j, j), 0.0));
    const double slope = is_log[j] ? p[j] : 1.0;
    e.white_sigma = slope * std::sqrt(std::max(side.white[k], 0.0));
    if (side.logs.size() > 0) {
      e.hac_sigma = slope * std::sqrt(std::max(side.hac[k], 0.0));
      e.logs_sigma = slope * std::sqrt(std::max(side.logs[k], 0.0));
      e.logs_dof = side.logs_dof[k];
      e.logs_t_quantile = side.logs_t[k];
    }
    if (is_log[j]) {
      e.lower95 = std::exp(z[j] - kNormal975 * sigma_z);
      e.upper95 = std::exp(z[j] + kNormal975 * sigma_z);
    } else {
      e.lower95 = e.value - kNormal975 * e.sigma;
      e.upper95 = e.value + kNormal975 * e.sigma;
    }
  }
}

}  // namespace

void ComputeCovariance(const CovarianceStep& c, UncertaintyMethod method, OutputErrorResult* out) {
  OutputErrorResult& result = *out;
  const int np = static_cast<int>(c.names.size());
  const std::vector<ParameterStart>& start = c.start;
  std::vector<int> free;
  for (int j = 0; j < np; ++j) {
    if (!start[j].fixed) free.push_back(j);
  }
  if (free.empty()) return;  // nothing was fitted: no interval to compute
  auto fail = [&](const std::string& why) {
    result.covariance_failed = true;
    result.covariance_message = why;
    for (int j = 0; j < np; ++j) {
      if (start[j].fixed) continue;
      result.parameters[j].sigma = result.parameters[j].white_sigma = std::nan("");
      result.parameters[j].lower95 = -INFINITY;
      result.parameters[j].upper95 = INFINITY;
    }
  };
  if (!c.evaluated) return fail("the Jacobian at the solution could not be evaluated (not finite)");
  const int nz = static_cast<int>(c.jacobian.cols()) - c.state_size * c.num_states;
  Eigen::MatrixXd info, state_projection;
  StateElimination elimination = StateElimination::kLdlt;
  if (!SchurInformation(c.jacobian, nz, &info, &state_projection, &elimination)) {
    return fail(fmt::format("the elimination of the shooting states failed (a pivot of the "
                            "LDL^T of J_x^T J_x below {:.0e} of its diagonal entry, and the QR "
                            "of the unit-scaled state columns failed or was not finite)",
                            kPivotFraction));
  }
  if (!info.allFinite()) return fail("the information matrix is not finite");
  // A log-scaled parameter driven to zero has the column d/dz = p d/dp, which vanishes with
  // p; the unit-diagonal scaling below would make it whole again unless it is below 1e-150
  // (where its diagonal falls under the 1e-300 floor), so whether the rank test saw it at zero
  // depended on how far the solver happened to take it (1e-74 and 1e-200 both seen). One below
  // kAtZeroFraction of its reference that the data alone cannot tell from 0 (their information
  // on z below kHeldInformation) is held at zero: left out of the decompositions (here and in
  // FindDecidedByPrior), its own eigenvector with eigenvalue 0, so the rank test takes it as at
  // zero and the others' covariance is the same at any depth. One the data do pin down,
  // however far below its start, is a value like any other.
  const Eigen::VectorXd data_information = DataInformation(info, free, start, c.is_log, c.values);
  std::vector<bool> held_at_zero(nz, false);
  for (int k = 0; k < nz; ++k) {
    held_at_zero[k] = c.is_log[free[k]] && AtZero(start[free[k]], c.values[free[k]]) &&
                      data_information[k] < kHeldInformation;
  }
  FindDecidedByPrior(info, free, held_at_zero, c.names, start, c.is_log, c.values, &result);
  const Eigen::VectorXd scale = InformationScale(info, held_at_zero);
  const Eigen::MatrixXd normalised = scale.cwiseInverse().asDiagonal() * info * scale.cwiseInverse().asDiagonal();
  ScaledEigen eig;
  if (!DecomposeNotHeld(normalised, held_at_zero, &eig)) {
    return fail("the eigen-decomposition of the scaled information matrix failed");
  }
  const double largest = eig.values.maxCoeff();
  bool rank_deficient = false;
  for (int k = 0; k < nz; ++k) rank_deficient = rank_deficient || !(eig.values[k] > 1e-8 * largest);
  const std::vector<bool> separable = RankTest(c, free, eig, held_at_zero, &result);
  Eigen::MatrixXd cov_z_free;  // nz x nz in z coordinates
  if (!rank_deficient && c.sparse_qr_covariance && c.sparse_qr_covariance(nz, &cov_z_free)) {
    result.covariance_method = "ceres_sparse_qr";
  } else {
    // Pseudo-inverse of the Schur complement on the separable subspace (the same marginal
    // covariance as ceres::Covariance when the problem has full rank).
    Eigen::VectorXd inv = eig.values;
    for (int k = 0; k < nz; ++k) inv[k] = inv[k] > 1e-8 * largest ? 1.0 / inv[k] : 0.0;
    cov_z_free = scale.cwiseInverse().asDiagonal() * eig.vectors * inv.asDiagonal() *
                 eig.vectors.transpose() * scale.cwiseInverse().asDiagonal();
    result.covariance_method =
        elimination == StateElimination::kQr ? "schur_complement_qr" : "schur_complement";
  }
  SideVariances side;
  side.white = cov_z_free.diagonal();
  if (method != UncertaintyMethod::kWhite) {
    switch (SandwichCovarianceOfFit(c, free, state_projection, method, &cov_z_free, &side,
                                    &result)) {
      case SandwichFailure::kNone:
        break;
      case SandwichFailure::kHac:
        return fail("the sandwich covariance (HAC term) is not finite");
      case SandwichFailure::kLogs:
        return fail("the sandwich covariance's term over the logs (cluster-robust) is not "
                    "finite; `identification.uncertainty: hac` in the spec gives the HAC "
                    "intervals alone");
    }
  }
  ListPriorDominated(cov_z_free, free, separable, c.names, start, c.is_log, c.values, &result);
  WriteIntervals(c, free, separable, cov_z_free, side, &result);
  result.variance_inflation = VarianceInflation(eig, scale, cov_z_free);
}

}  // namespace ninatune::identification
