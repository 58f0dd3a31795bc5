#include "tuners/cma_es.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace ninatune::tuners {

CmaEs::CmaEs(const std::vector<double>& mean, double sigma, int population, std::uint64_t seed,
             const std::vector<double>& scales, int max_resamples)
    : n_(static_cast<int>(mean.size())),
      sigma_(sigma),
      max_resamples_(std::max(0, max_resamples)),
      rng_{seed ^ 0x434D41455353454EULL} {
  if (n_ < 1 || !(sigma > 0.0)) throw std::invalid_argument("CmaEs: empty mean or sigma <= 0");
  const double n = n_;
  lambda_ = population > 1 ? population : 4 + static_cast<int>(std::floor(3.0 * std::log(n)));
  mu_ = lambda_ / 2;
  // The tutorial's weights (its eqs. 49-53): log-decreasing over all lambda points, the mu
  // best summing to 1 and driving the mean, the others negative (active CMA: the covariance
  // shrinks along the directions of the worst points).
  weights_.resize(lambda_);
  for (int i = 0; i < lambda_; ++i) {
    weights_[i] = std::log((lambda_ + 1.0) / 2.0) - std::log(i + 1.0);
  }
  const Eigen::VectorXd best = weights_.head(mu_);
  const Eigen::VectorXd worst = weights_.tail(lambda_ - mu_);
  mueff_ = best.sum() * best.sum() / best.squaredNorm();
  const double mueff_minus = worst.sum() * worst.sum() / std::max(worst.squaredNorm(), 1e-300);
  cc_ = (4.0 + mueff_ / n) / (n + 4.0 + 2.0 * mueff_ / n);
  cs_ = (mueff_ + 2.0) / (n + mueff_ + 5.0);
  c1_ = 2.0 / ((n + 1.3) * (n + 1.3) + mueff_);
  cmu_ = std::min(1.0 - c1_ - 1e-8,
                  2.0 * (mueff_ - 2.0 + 1.0 / mueff_) / ((n + 2.0) * (n + 2.0) + mueff_));
  const double alpha_minus = std::min({1.0 + c1_ / cmu_, 1.0 + 2.0 * mueff_minus / (mueff_ + 2.0),
                                       (1.0 - c1_ - cmu_) / (n * cmu_)});
  double positive_sum = 0.0, negative_sum = 0.0;
  for (int i = 0; i < lambda_; ++i)
    (weights_[i] > 0.0 ? positive_sum : negative_sum) += std::abs(weights_[i]);
  for (int i = 0; i < lambda_; ++i) {
    weights_[i] *=
        weights_[i] > 0.0 ? 1.0 / positive_sum : alpha_minus / std::max(negative_sum, 1e-300);
  }
  damps_ = 1.0 + 2.0 * std::max(0.0, std::sqrt((mueff_ - 1.0) / (n + 1.0)) - 1.0) + cs_;
  chi_n_ = std::sqrt(n) * (1.0 - 1.0 / (4.0 * n) + 1.0 / (21.0 * n * n));
  mean_ = Eigen::Map<const Eigen::VectorXd>(mean.data(), n_);
  pc_ = Eigen::VectorXd::Zero(n_);
  ps_ = Eigen::VectorXd::Zero(n_);
  d_ = Eigen::VectorXd::Ones(n_);
  if (!scales.empty()) {
    if (static_cast<int>(scales.size()) != n_) throw std::invalid_argument("CmaEs: scales size");
    for (int i = 0; i < n_; ++i) {
      if (!(scales[i] > 0.0)) throw std::invalid_argument("CmaEs: scale <= 0");
      d_[i] = scales[i];
    }
  }
  c_ = d_.cwiseAbs2().asDiagonal();
  b_ = Eigen::MatrixXd::Identity(n_, n_);
}

std::vector<double> CmaEs::StandardDeviations() const {
  std::vector<double> out(n_);
  for (int i = 0; i < n_; ++i) out[i] = sigma_ * std::sqrt(c_(i, i));
  return out;
}

std::vector<std::vector<double>> CmaEs::Ask() {
  asked_.clear();
  std::vector<std::vector<double>> out;
  for (int k = 0; k < lambda_; ++k) {
    Eigen::VectorXd x(n_);
    for (int draw = 0; draw <= max_resamples_; ++draw) {
      Eigen::VectorXd z(n_);
      for (int i = 0; i < n_; ++i) z[i] = rng_.Normal();
      x = mean_ + sigma_ * (b_ * d_.cwiseProduct(z));
      if (x.minCoeff() >= 0.0 && x.maxCoeff() <= 1.0) break;
    }
    for (int i = 0; i < n_; ++i) x[i] = std::clamp(x[i], 0.0, 1.0);
    asked_.push_back(x);
    out.emplace_back(x.data(), x.data() + n_);
  }
  return out;
}

void CmaEs::Tell(const std::vector<double>& fitness) {
  if (fitness.size() != asked_.size()) throw std::invalid_argument("CmaEs::Tell: size");
  std::vector<int> order(fitness.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return fitness[a] < fitness[b]; });
  const Eigen::VectorXd old_mean = mean_;
  Eigen::MatrixXd y(n_, lambda_);
  for (int i = 0; i < lambda_; ++i) y.col(i) = (asked_[order[i]] - old_mean) / sigma_;
  const Eigen::VectorXd y_w = y.leftCols(mu_) * weights_.head(mu_);
  mean_ = old_mean + sigma_ * y_w;
  // C^(-1/2) v = B D^-1 B^T v.
  const auto c_inv_sqrt = [&](const Eigen::VectorXd& v) -> Eigen::VectorXd {
    return b_ * (b_.transpose() * v).cwiseQuotient(d_);
  };
  ps_ = (1.0 - cs_) * ps_ + std::sqrt(cs_ * (2.0 - cs_) * mueff_) * c_inv_sqrt(y_w);
  ++generation_;
  const double ps_norm = ps_.norm() / std::sqrt(1.0 - std::pow(1.0 - cs_, 2.0 * generation_));
  const bool hsig = ps_norm / chi_n_ < 1.4 + 2.0 / (n_ + 1.0);
  pc_ = (1.0 - cc_) * pc_ + (hsig ? std::sqrt(cc_ * (2.0 - cc_) * mueff_) : 0.0) * y_w;
  const double delta = hsig ? 0.0 : cc_ * (2.0 - cc_);
  // Negative weights act on the steps rescaled to length sqrt(n) in the metric of C (eq. 46),
  // which keeps C positive definite.
  Eigen::VectorXd w_circ = weights_;
  for (int i = mu_; i < lambda_; ++i) {
    w_circ[i] *= n_ / std::max(c_inv_sqrt(y.col(i)).squaredNorm(), 1e-300);
  }
  c_ = (1.0 + c1_ * delta - c1_ - cmu_ * weights_.sum()) * c_ + c1_ * (pc_ * pc_.transpose()) +
       cmu_ * y * w_circ.asDiagonal() * y.transpose();
  sigma_ *= std::exp((cs_ / damps_) * (ps_.norm() / chi_n_ - 1.0));
  sigma_ = std::min(sigma_, 1.0);  // a step beyond the cube's side explores nothing new
  c_ = 0.5 * (c_ + c_.transpose());
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(c_);
  b_ = eigen.eigenvectors();
  d_ = eigen.eigenvalues().cwiseMax(1e-20).cwiseSqrt();
}

}  // namespace ninatune::tuners
