#include "identification/long_run_covariance.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>

namespace ninatune::identification {
namespace {

// G_l = sum_k g_k g_{k-l}^T over every series.
Eigen::MatrixXd LagProduct(const std::vector<Eigen::MatrixXd>& series, int lag, int p) {
  Eigen::MatrixXd g = Eigen::MatrixXd::Zero(p, p);
  for (const Eigen::MatrixXd& s : series) {
    const int t = static_cast<int>(s.rows());
    if (t <= lag) continue;
    g.noalias() += s.bottomRows(t - lag).transpose() * s.topRows(t - lag);
  }
  return g;
}

// Andrews' AR(1) plug-in bandwidth for the Bartlett kernel (see the header).
int PlugInBandwidth(const std::vector<Eigen::MatrixXd>& series, int p, long instants,
                    double max_rho, double* mean_rho) {
  double numerator = 0.0, denominator = 0.0, rho_sum = 0.0;
  int used = 0;
  for (int a = 0; a < p; ++a) {
    double c0 = 0.0, c1 = 0.0;  // sum x_{k-1}^2 and sum x_k x_{k-1}
    double n = 0.0, sum = 0.0, sum2 = 0.0;
    for (const Eigen::MatrixXd& s : series) {
      for (Eigen::Index k = 1; k < s.rows(); ++k) {
        c0 += s(k - 1, a) * s(k - 1, a);
        c1 += s(k, a) * s(k - 1, a);
      }
      for (Eigen::Index k = 0; k < s.rows(); ++k) {
        sum += s(k, a);
        sum2 += s(k, a) * s(k, a);
        n += 1.0;
      }
    }
    if (!(c0 > 0.0) || n < 3.0) continue;
    const double rho = std::clamp(c1 / c0, -max_rho, max_rho);
    // Innovation variance of the AR(1): var(x) (1 - rho^2).
    const double variance = std::max(sum2 / n - (sum / n) * (sum / n), 0.0) * (1.0 - rho * rho);
    const double s4 = variance * variance;
    if (!(s4 > 0.0)) continue;
    numerator += 4.0 * rho * rho * s4 / (std::pow(1.0 - rho, 6) * std::pow(1.0 + rho, 2));
    denominator += s4 / std::pow(1.0 - rho, 4);
    rho_sum += rho;
    ++used;
  }
  *mean_rho = used > 0 ? rho_sum / used : 0.0;
  if (!(denominator > 0.0)) return 0;
  const double alpha = numerator / denominator;
  const double bandwidth = 1.1447 * std::cbrt(alpha * static_cast<double>(instants));
  return static_cast<int>(std::clamp(std::floor(bandwidth), 0.0, std::floor(instants / 2.0)));
}

}  // namespace

LongRunCovariance EstimateLongRunCovariance(const std::vector<Eigen::MatrixXd>& series,
                                            const LongRunCovarianceOptions& options) {
  LongRunCovariance out;
  const int p = series.empty() ? 0 : static_cast<int>(series.front().cols());
  long instants = 0;
  for (const Eigen::MatrixXd& s : series) instants += static_cast<long>(s.rows());
  if (instants < 2) {
    out.meat = LagProduct(series, 0, p);
    return out;
  }
  double mean_rho = 0.0;
  out.bandwidth = options.bandwidth
                      ? std::clamp(*options.bandwidth, 0, static_cast<int>(instants / 2))
                      : PlugInBandwidth(series, p, instants, options.max_rho, &mean_rho);
  out.mean_rho = mean_rho;
  // The Bartlett sum in O(T p^2) whatever L: with m = L + 1 and B_t the sum of the scores of
  // instants t .. t + m - 1 (zero outside the series, t from -(m - 1)), sum_t B_t B_t^T / m
  // weighs g_i g_j^T by the (m - |i - j|) windows that hold both: exactly
  // G_0 + sum_l (1 - l / m) (G_l + G_l^T).
  const int m = out.bandwidth + 1;
  out.meat = Eigen::MatrixXd::Zero(p, p);
  for (const Eigen::MatrixXd& s : series) {
    const Eigen::Index t = s.rows();
    if (t == 0) continue;
    Eigen::MatrixXd prefix = Eigen::MatrixXd::Zero(t + 1, p);
    for (Eigen::Index k = 0; k < t; ++k) prefix.row(k + 1) = prefix.row(k) + s.row(k);
    Eigen::MatrixXd windows(t + m - 1, p);
    for (Eigen::Index w = 0; w < t + m - 1; ++w) {
      const Eigen::Index first = std::max<Eigen::Index>(w - (m - 1), 0);
      const Eigen::Index last = std::min<Eigen::Index>(w + 1, t);  // exclusive
      windows.row(w) = prefix.row(last) - prefix.row(first);
    }
    out.meat.noalias() += windows.transpose() * windows / static_cast<double>(m);
  }
  return out;
}

const char* ClusterCorrectionName(ClusterCorrection correction) {
  return correction == ClusterCorrection::kCr2 ? "cr2" : "cr1";
}

namespace {

// Eigenvalues of H (unit-diagonal scaled) below this fraction of the largest: outside its
// range (the covariance step's rank test on the same scaled information uses 1e-8 too).
// B_c = W^T H_c W is then accurate to about eps lambda_max / lambda <= 2e-16 / 1e-8 = 2e-8
// in each retained direction (W scales by lambda^-1/2), 50 times below kLeverageFloor, so
// rounding alone cannot mark a direction lost.
constexpr double kRangeFraction = 1e-8;
// An eigenvalue of B_c above 1 - this: cluster c holds all the information of that direction
// (a log that does hold it gives 1 to rounding, 1e-8 at worst, far above this; a share of
// 1 - 1e-6 is one log all but alone, its (1 - B)^-1/2 = 1000 already).
constexpr double kLeverageFloor = 1e-6;

// The clusters' totals and, when weighted, their information (empty series dropped).
struct Clusters {
  std::vector<Eigen::VectorXd> totals;
  std::vector<Eigen::MatrixXd> information;
  std::vector<int> index;  // the series each came from
};

// CR1 (see the header): centred on the plain mean, or by information with H^-1 from a
// complete orthogonal decomposition.
Eigen::MatrixXd Cr1Meat(const Clusters& k, const Eigen::VectorXd& sum) {
  const Eigen::Index p = sum.size();
  const int clusters = static_cast<int>(k.totals.size());
  const bool weighted = !k.information.empty();
  Eigen::VectorXd pull = sum / static_cast<double>(clusters);  // per cluster, unweighted
  if (weighted) {
    Eigen::MatrixXd h = Eigen::MatrixXd::Zero(p, p);
    for (const Eigen::MatrixXd& w : k.information) h += w;
    pull = h.completeOrthogonalDecomposition().solve(sum);  // H^-1 sum
  }
  Eigen::MatrixXd meat = Eigen::MatrixXd::Zero(p, p);
  for (std::size_t c = 0; c < k.totals.size(); ++c) {
    const Eigen::VectorXd d = weighted ? Eigen::VectorXd(k.totals[c] - k.information[c] * pull)
                                       : Eigen::VectorXd(k.totals[c] - pull);
    meat.noalias() += d * d.transpose();
  }
  return meat * (static_cast<double>(clusters) / (clusters - 1.0));
}

// CR2 (see the header): H = L L^T on its range (L = S^-1 U Lambda^1/2 from the unit-diagonal
// scaling S H S = U Lambda U^T), W = S U Lambda^-1/2 (so W^T H W = I and H^+ = W W^T), each
// d_c = s_c - H_c H^+ sum s corrected by L (I - B_c)^{-1/2} W^T, B_c = W^T H_c W.
void Cr2Meat(const Clusters& k, const Eigen::VectorXd& sum, ClusterCovariance* out) {
  const Eigen::Index p = sum.size();
  Eigen::MatrixXd h = Eigen::MatrixXd::Zero(p, p);
  for (const Eigen::MatrixXd& w : k.information) h += w;
  Eigen::VectorXd scale(p);
  for (Eigen::Index a = 0; a < p; ++a) scale[a] = h(a, a) > 0.0 ? 1.0 / std::sqrt(h(a, a)) : 1.0;
  const Eigen::MatrixXd scaled = scale.asDiagonal() * h * scale.asDiagonal();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(0.5 * (scaled + scaled.transpose()));
  const Eigen::VectorXd lambda = eig.eigenvalues();
  const double largest = lambda.size() > 0 ? lambda.maxCoeff() : 0.0;
  std::vector<Eigen::Index> range;
  for (Eigen::Index i = 0; i < lambda.size(); ++i) {
    if (lambda[i] > kRangeFraction * largest) range.push_back(i);
  }
  const Eigen::Index r = static_cast<Eigen::Index>(range.size());
  Eigen::MatrixXd l(p, r), w(p, r);
  for (Eigen::Index j = 0; j < r; ++j) {
    const Eigen::VectorXd u = eig.eigenvectors().col(range[j]);
    l.col(j) = scale.cwiseInverse().cwiseProduct(u) * std::sqrt(lambda[range[j]]);
    w.col(j) = scale.cwiseProduct(u) / std::sqrt(lambda[range[j]]);
  }
  const Eigen::VectorXd pull = w * (w.transpose() * sum);  // H^+ sum
  Eigen::MatrixXd lost(r, 0);  // whitened directions left out of the meat
  for (std::size_t c = 0; c < k.totals.size(); ++c) {
    const Eigen::VectorXd d = k.totals[c] - k.information[c] * pull;
    const Eigen::MatrixXd b = w.transpose() * k.information[c] * w;
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> leverage(0.5 * (b + b.transpose()));
    Eigen::VectorXd factor(r);
    bool holds_all = false;
    const Eigen::Index lost_before = lost.cols();
    for (Eigen::Index i = 0; i < r; ++i) {
      const double free = 1.0 - std::clamp(leverage.eigenvalues()[i], 0.0, 1.0);
      if (free > kLeverageFloor) {
        factor[i] = 1.0 / std::sqrt(free);
        continue;
      }
      factor[i] = 0.0;
      holds_all = true;
      lost.conservativeResize(Eigen::NoChange, lost.cols() + 1);
      lost.rightCols(1) = leverage.eigenvectors().col(i);
    }
    if (holds_all) {
      // This log's lost directions (orthonormal eigenvectors): each parameter's share in them.
      const Eigen::MatrixXd own = lost.rightCols(lost.cols() - lost_before);
      Eigen::VectorXd share = Eigen::VectorXd::Zero(p);
      for (Eigen::Index a = 0; a < p; ++a) {
        const double total = w.row(a).squaredNorm();
        if (total > 0.0) share[a] = (own.transpose() * w.row(a).transpose()).squaredNorm() / total;
      }
      out->not_estimable_logs.push_back(k.index[c]);
      out->not_estimable_share_by_log.push_back(std::move(share));
    }
    const Eigen::MatrixXd& v = leverage.eigenvectors();
    Eigen::MatrixXd correction = l * (v * factor.asDiagonal() * v.transpose()) * w.transpose();
    const Eigen::VectorXd corrected = correction * d;
    out->meat.noalias() += corrected * corrected.transpose();
    out->corrections.push_back(std::move(correction));
    out->cluster_information.push_back(k.information[c]);
  }
  out->information_inverse = w * w.transpose();
  out->not_estimable_share = Eigen::VectorXd::Zero(p);
  if (lost.cols() == 0) return;
  // The share of parameter a's variance (W W^T)_aa in the span of the lost directions.
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(lost, Eigen::ComputeThinU);
  const Eigen::Index rank = (svd.singularValues().array() > 1e-8).count();
  const Eigen::MatrixXd basis = svd.matrixU().leftCols(rank);
  for (Eigen::Index a = 0; a < p; ++a) {
    const Eigen::VectorXd row = w.row(a).transpose();
    const double total = row.squaredNorm();
    if (total > 0.0) out->not_estimable_share[a] = (basis.transpose() * row).squaredNorm() / total;
  }
}

}  // namespace

ClusterCovariance EstimateClusterCovariance(const std::vector<Eigen::MatrixXd>& series,
                                            const std::vector<Eigen::VectorXd>& extra_totals,
                                            const std::vector<Eigen::MatrixXd>& information,
                                            ClusterCorrection correction) {
  if (!information.empty() && information.size() != series.size()) {
    throw std::invalid_argument("EstimateClusterCovariance: " + std::to_string(information.size()) +
                                " information matrices for " + std::to_string(series.size()) +
                                " series (one per series, or none)");
  }
  ClusterCovariance out;
  const Eigen::Index p = series.empty() ? 0 : series.front().cols();
  out.meat = Eigen::MatrixXd::Zero(p, p);
  Clusters k;
  const bool weighted = !information.empty();
  for (std::size_t c = 0; c < series.size(); ++c) {
    if (series[c].rows() == 0) continue;
    Eigen::VectorXd total = series[c].colwise().sum().transpose();
    if (c < extra_totals.size()) total += extra_totals[c];
    k.totals.push_back(std::move(total));
    k.index.push_back(static_cast<int>(c));
    if (weighted) k.information.push_back(information[c]);
  }
  out.clusters = static_cast<int>(k.totals.size());
  if (out.clusters < 2) return out;
  // Centred: the totals sum to minus the priors' (or an active bound's) pull, not to zero,
  // and log c's part of it, H_c H^-1 times the sum, is no scatter between the clusters.
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(p);
  for (const Eigen::VectorXd& total : k.totals) sum += total;
  if (weighted && correction == ClusterCorrection::kCr2) {
    out.correction = ClusterCorrection::kCr2;
    Cr2Meat(k, sum, &out);
  } else {
    out.meat = Cr1Meat(k, sum);
  }
  return out;
}

Eigen::VectorXd ClusterDegreesOfFreedom(const ClusterCovariance& clusters,
                                        const Eigen::MatrixXd& bread) {
  const Eigen::Index p = bread.rows();
  const int n = static_cast<int>(clusters.corrections.size());
  Eigen::VectorXd dof = Eigen::VectorXd::Constant(p, std::max(clusters.clusters - 1, 0));
  if (clusters.correction != ClusterCorrection::kCr2 || n < 2) return dof;
  for (Eigen::Index k = 0; k < p; ++k) {
    // Q_ce = delta_ce u_c^T H_c u_c - (H_c u_c)^T H^+ (H_e u_e), u_c = T_c^T bread e_k.
    Eigen::MatrixXd hu(p, n);
    Eigen::VectorXd own(n);
    for (int c = 0; c < n; ++c) {
      const Eigen::VectorXd u = clusters.corrections[c].transpose() * bread.col(k);
      hu.col(c) = clusters.cluster_information[c] * u;
      own[c] = u.dot(hu.col(c));
    }
    Eigen::MatrixXd q = -(hu.transpose() * clusters.information_inverse * hu);
    q.diagonal() += own;
    const double trace = q.trace();
    const double squares = q.squaredNorm();
    if (trace > 0.0 && squares > 0.0) dof[k] = std::min(trace * trace / squares, dof[k]);
  }
  return dof;
}

Eigen::MatrixXd SandwichCovariance(const Eigen::MatrixXd& bread, const Eigen::MatrixXd& meat) {
  const Eigen::MatrixXd c = bread * meat * bread.transpose();
  return 0.5 * (c + c.transpose());
}

}  // namespace ninatune::identification
