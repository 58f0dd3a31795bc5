#include "identification/long_run_covariance.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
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

ClusterCovariance EstimateClusterCovariance(const std::vector<Eigen::MatrixXd>& series,
                                            const std::vector<Eigen::VectorXd>& extra_totals,
                                            const std::vector<Eigen::MatrixXd>& information) {
  ClusterCovariance out;
  const Eigen::Index p = series.empty() ? 0 : series.front().cols();
  out.meat = Eigen::MatrixXd::Zero(p, p);
  std::vector<Eigen::VectorXd> totals;
  std::vector<Eigen::MatrixXd> weights;  // H_c, when given
  const bool weighted = !information.empty();
  for (std::size_t c = 0; c < series.size(); ++c) {
    if (series[c].rows() == 0) continue;
    Eigen::VectorXd total = series[c].colwise().sum().transpose();
    if (c < extra_totals.size()) total += extra_totals[c];
    totals.push_back(std::move(total));
    if (weighted) weights.push_back(information[c]);
  }
  out.clusters = static_cast<int>(totals.size());
  if (out.clusters < 2) return out;
  // Centred: the totals sum to minus the priors' (or an active bound's) pull, not to zero,
  // and log c's part of it, H_c H^-1 times the sum, is no scatter between the clusters.
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(p);
  for (const Eigen::VectorXd& total : totals) sum += total;
  Eigen::VectorXd pull = sum / static_cast<double>(out.clusters);  // per cluster, unweighted
  if (weighted) {
    Eigen::MatrixXd h = Eigen::MatrixXd::Zero(p, p);
    for (const Eigen::MatrixXd& w : weights) h += w;
    pull = h.completeOrthogonalDecomposition().solve(sum);  // H^-1 sum
  }
  for (std::size_t c = 0; c < totals.size(); ++c) {
    const Eigen::VectorXd d = weighted ? Eigen::VectorXd(totals[c] - weights[c] * pull)
                                       : Eigen::VectorXd(totals[c] - pull);
    out.meat.noalias() += d * d.transpose();
  }
  out.meat *= static_cast<double>(out.clusters) / (out.clusters - 1.0);
  return out;
}

Eigen::MatrixXd SandwichCovariance(const Eigen::MatrixXd& bread, const Eigen::MatrixXd& meat) {
  const Eigen::MatrixXd c = bread * meat * bread.transpose();
  return 0.5 * (c + c.transpose());
}

}  // namespace ninatune::identification
