/// @file adaptation.hpp
/// @brief How CMA-ES adapts its distribution: the strategy parameters of a population size
///        (tutorial Appendix A, T.49-58) and one generation's update of mean, evolution paths,
///        covariance and step size (T.41-47), with the lazy eigendecomposition (Section B.2).
///
/// Layer: cmaes (uses cmaes/optimizer.hpp, Eigen). N. Hansen, "The CMA Evolution Strategy:
/// A Tutorial", arXiv:1604.00772 (2016); equations cited as (T.nn).
#pragma once

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "tide/cmaes/optimizer.hpp"

namespace tide::cmaes::detail {

/// Population size lambda and the strategy parameters that follow from it (tutorial
/// Appendix A): weights, mu_eff, learning rates, eigensystem interval, history length.
inline void set_population(Optimizer& es, int lambda) {
  es.lambda_ = lambda;
  const double n = static_cast<double>(es.n_);
  const double lam = static_cast<double>(lambda);
  es.mu_ = lambda / 2;
  Eigen::VectorXd wp(lambda);
  for (int i = 0; i < lambda; ++i)
    wp[i] = std::log((lam + 1.0) / 2.0) - std::log(static_cast<double>(i + 1));
  const double sum_pos = wp.head(es.mu_).sum();
  es.mueff_ = sum_pos * sum_pos / wp.head(es.mu_).squaredNorm();
  const int n_neg = lambda - es.mu_;
  const double sum_neg = -wp.tail(n_neg).sum();
  const double mueff_neg = sum_neg > 0.0 ? sum_neg * sum_neg / wp.tail(n_neg).squaredNorm() : 0.0;
  constexpr double alpha_cov = 2.0;
  es.c1_ = alpha_cov / ((n + 1.3) * (n + 1.3) + es.mueff_);
  es.cmu_ = std::min(1.0 - es.c1_, alpha_cov * (es.mueff_ - 2.0 + 1.0 / es.mueff_) /
                                       ((n + 2.0) * (n + 2.0) + alpha_cov * es.mueff_ / 2.0));
  es.cc_ = (4.0 + es.mueff_ / n) / (n + 4.0 + 2.0 * es.mueff_ / n);
  es.cs_ = (es.mueff_ + 2.0) / (n + es.mueff_ + 5.0);
  es.damps_ = 1.0 + 2.0 * std::max(0.0, std::sqrt((es.mueff_ - 1.0) / (n + 1.0)) - 1.0) + es.cs_;
  es.chi_n_ = std::sqrt(n) * (1.0 - 1.0 / (4.0 * n) + 1.0 / (21.0 * n * n));
  es.weights_.resize(lambda);
  es.weights_.head(es.mu_) = wp.head(es.mu_) / sum_pos;
  es.weights_.tail(n_neg).setZero();
  if (es.options_.active && sum_neg > 0.0 && es.cmu_ > 0.0) {
    const double alpha_mu = 1.0 + es.c1_ / es.cmu_;
    const double alpha_mueff = 1.0 + 2.0 * mueff_neg / (es.mueff_ + 2.0);
    const double alpha_posdef = (1.0 - es.c1_ - es.cmu_) / (n * es.cmu_);
    const double alpha = std::max(0.0, std::min({alpha_mu, alpha_mueff, alpha_posdef}));
    es.weights_.tail(n_neg) = alpha * wp.tail(n_neg) / sum_neg;
  }
  es.eigen_interval_ = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::floor(
                                                     1.0 / (10.0 * n * (es.c1_ + es.cmu_)))));
  es.hist_length_ = 10 + static_cast<std::size_t>(std::ceil(30.0 * n / lam));
  es.Z_.resize(es.n_, lambda);
  es.Y_.resize(es.n_, lambda);
}

/// Mean, paths, covariance and step size (T.41-47), then the lazy eigensystem.
inline void update(Optimizer& es, const std::vector<int>& order, const std::vector<double>& f) {
  const double n = static_cast<double>(es.n_);
  // Weights by original column index (the sorting is the selection).
  Eigen::VectorXd w_col = Eigen::VectorXd::Zero(es.lambda_);
  Eigen::VectorXd w_pos = Eigen::VectorXd::Zero(es.lambda_);
  for (int r = 0; r < es.lambda_; ++r) {
    const int i = order[static_cast<std::size_t>(r)];
    const double w = es.weights_[r];
    if (w >= 0.0) {
      w_col[i] = w;
      w_pos[i] = w;
    } else {
      // (T.46): negative weights are rescaled by n / |C^-1/2 y|^2 = n / |z|^2.
      w_col[i] = w * n / std::max(es.Z_.col(i).squaredNorm(), 1e-300);
    }
  }
  const Eigen::VectorXd y_w = es.Y_ * w_pos;
  const Eigen::VectorXd z_w = es.Z_ * w_pos;
  es.mean_.noalias() += es.sigma_ * y_w;  // c_m = 1
  es.ps_ = (1.0 - es.cs_) * es.ps_ + std::sqrt(es.cs_ * (2.0 - es.cs_) * es.mueff_) * (es.B_ * z_w);
  const double g1 = static_cast<double>(es.run_generation_ + 1);
  const double ps_norm = es.ps_.norm();
  const bool h_sigma = ps_norm / std::sqrt(1.0 - std::pow(1.0 - es.cs_, 2.0 * g1)) <
                       (1.4 + 2.0 / (n + 1.0)) * es.chi_n_;
  es.pc_ = (1.0 - es.cc_) * es.pc_;
  if (h_sigma) es.pc_.noalias() += std::sqrt(es.cc_ * (2.0 - es.cc_) * es.mueff_) * y_w;
  const double delta_h = h_sigma ? 0.0 : es.cc_ * (2.0 - es.cc_);
  es.C_ *= 1.0 + es.c1_ * delta_h - es.c1_ - es.cmu_ * es.weights_.sum();
  es.C_.noalias() += es.c1_ * es.pc_ * es.pc_.transpose();
  es.C_.noalias() += es.cmu_ * (es.Y_ * w_col.asDiagonal()) * es.Y_.transpose();
  es.sigma_ *= std::exp(std::min(1.0, es.cs_ / es.damps_ * (ps_norm / es.chi_n_ - 1.0)));
  if (es.run_generation_ + 1 - es.eigen_generation_ >= es.eigen_interval_) {
    decompose(es);
    es.eigen_generation_ = es.run_generation_ + 1;
  }
  // Histories for TolFun and Stagnation.
  const double best = f[static_cast<std::size_t>(order.front())];
  const double med = f[static_cast<std::size_t>(order[static_cast<std::size_t>(es.lambda_ / 2)])];
  es.hist_best_.push_back(best);
  if (es.hist_best_.size() > es.hist_length_) es.hist_best_.erase(es.hist_best_.begin());
  es.stag_best_.push_back(best);
  es.stag_median_.push_back(med);
  if (es.stag_best_.size() > Optimizer::stagnation_cap) {
    es.stag_best_.erase(es.stag_best_.begin());
    es.stag_median_.erase(es.stag_median_.begin());
  }
}

inline void decompose(Optimizer& es) {
  es.C_ = (0.5 * (es.C_ + es.C_.transpose())).eval();
  es.solver_.compute(es.C_, Eigen::ComputeEigenvectors);
  if (es.solver_.info() != Eigen::Success || !es.solver_.eigenvalues().allFinite() ||
      !es.solver_.eigenvectors().allFinite()) {
    es.decomposition_failed_ = true;  // keep the last good B, D; ends the run (ConditionCov)
    return;
  }
  Eigen::VectorXd ev = es.solver_.eigenvalues();
  const double lo = ev.minCoeff();
  const double hi = ev.maxCoeff();
  if (hi <= 0.0) {
    es.decomposition_failed_ = true;
    return;
  }
  if (lo <= 0.0) {  // restore positive definiteness by a diagonal shift (as pycma)
    const double shift = -lo + 1e-14 * hi;
    es.C_.diagonal().array() += shift;
    ev.array() += shift;
  }
  es.B_ = es.solver_.eigenvectors();
  es.D_ = ev.cwiseSqrt();
}

}  // namespace tide::cmaes::detail
