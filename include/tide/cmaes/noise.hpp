/// @file noise.hpp
/// @brief Uncertainty handling of CMA-ES (UH-CMA-ES, N. Hansen, A. S. P. Niederberger,
///        L. Guzzella, P. Koumoutsakos, "A Method for Handling Uncertainty in Evolutionary
///        Optimization...", IEEE TEC 13(1), 2009; as pycma's NoiseHandler): the rank changes of
///        re-evaluated points measure the uncertainty level s; s > 0 raises sigma and the
///        evaluations per solution, s <= 0 lowers the evaluations.
///
/// Layer: cmaes (uses cmaes/optimizer.hpp, cmaes/statistics.hpp). Which points are
/// re-evaluated is drawn in Optimizer::ask.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numeric>
#include <vector>

#include "tide/cmaes/optimizer.hpp"
#include "tide/cmaes/statistics.hpp"

namespace tide::cmaes::detail {

/// UH-CMA-ES uncertainty measurement and treatment (Hansen et al. 2009, pycma's NoiseHandler).
inline void handle_uncertainty(Optimizer& es, const std::vector<double>& f,
                               const std::vector<double>& f_re) {
  const int lam = es.lambda_;
  const auto L = static_cast<std::size_t>(2 * lam);
  std::vector<double> all(L);
  for (int i = 0; i < lam; ++i) {
    const auto k = static_cast<std::size_t>(i);
    all[k] = f[k];
    all[k + static_cast<std::size_t>(lam)] = i < es.pending_reevaluations_ ? f_re[k] : f[k];
  }
  std::vector<int> idx(L);
  std::iota(idx.begin(), idx.end(), 0);
  std::stable_sort(idx.begin(), idx.end(), [&](int a, int b) {
    return all[static_cast<std::size_t>(a)] < all[static_cast<std::size_t>(b)];
  });
  std::vector<int> rank(L);
  for (std::size_t r = 0; r < L; ++r) rank[static_cast<std::size_t>(idx[r])] = static_cast<int>(r);
  const double theta = es.options_.noise.theta;
  std::vector<double> dist(L - 1);
  auto limit = [&](int ra, int rb) {
    const int centre = ra + 1 - (ra > rb ? 1 : 0);
    for (std::size_t r = 1; r < L; ++r)
      dist[r - 1] = std::abs(static_cast<double>(static_cast<int>(r) - centre));
    std::sort(dist.begin(), dist.end());
    return detail::percentile_sorted(dist, theta * 50.0);
  };
  double s = 0.0;
  for (int i = 0; i < es.pending_reevaluations_; ++i) {
    const int r0 = rank[static_cast<std::size_t>(i)];
    const int r1 = rank[static_cast<std::size_t>(i + lam)];
    const int diff = r0 - r1;
    const int delta = diff - (diff > 0 ? 1 : (diff < 0 ? -1 : 0));
    const double lim = 0.5 * (limit(r0, r1) + limit(r1, r0));
    s += std::abs(static_cast<double>(delta)) - std::max(lim, 1.0);
  }
  s /= static_cast<double>(es.pending_reevaluations_);
  es.noise_s_ += es.options_.noise.cumulation * (s - es.noise_s_);
  const double n = static_cast<double>(es.n_);
  const double alpha_sigma = es.options_.noise.alpha_sigma > 0.0 ? es.options_.noise.alpha_sigma
                                                                 : 1.0 + 2.0 / (n + 10.0);
  const double alpha_evals = es.options_.noise.alpha_evaluations > 0.0
                                 ? es.options_.noise.alpha_evaluations
                                 : 1.0 + 2.0 / (n + 10.0);
  const double max_evals = static_cast<double>(es.options_.noise.max_evaluations_per_solution);
  if (es.noise_s_ > 0.0) {
    es.noise_evaluations_ = std::min(es.noise_evaluations_ * alpha_evals, max_evals);
    es.sigma_ *= alpha_sigma;
  } else {
    es.noise_evaluations_ = std::max(es.noise_evaluations_ * std::pow(alpha_evals, -0.25), 1.0);
  }
}

}  // namespace tide::cmaes::detail
