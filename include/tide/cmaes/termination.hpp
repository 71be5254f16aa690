/// @file termination.hpp
/// @brief When a CMA-ES run ends: the termination criteria of Hansen's tutorial, Appendix B.3
///        (TolFun, TolX, NoEffectAxis, NoEffectCoord, ConditionCov, TolUpSigma, Stagnation),
///        after all-failed generations and failed decompositions, read from an Optimizer.
///
/// Layer: cmaes (uses cmaes/optimizer.hpp, cmaes/statistics.hpp). The target value and the
/// evaluation budget end the whole optimisation and are tested in Optimizer::tell.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "tide/cmaes/optimizer.hpp"
#include "tide/cmaes/statistics.hpp"

namespace tide::cmaes::detail {

/// Tutorial B.3 "Stagnation": over the last max(120 + 30 n/lambda, 0.2 g)
/// generations (at most 20000), the medians of the most recent 30% of the
/// best and of the median values are no better than those of the oldest 30%.
inline bool stagnated(const Optimizer& es) {
  const double g = static_cast<double>(es.run_generation_);
  const double min_len = 120.0 +
                         30.0 * static_cast<double>(es.n_) / static_cast<double>(es.lambda_);
  const auto window = static_cast<std::size_t>(
      std::min(std::max(min_len, 0.2 * g), static_cast<double>(Optimizer::stagnation_cap)));
  if (es.stag_best_.size() < window || window < 10) return false;
  const std::size_t part = static_cast<std::size_t>(0.3 * static_cast<double>(window));
  auto compare = [&](const std::vector<double>& h) {
    const std::size_t begin = h.size() - window;
    std::vector<double> old_part(h.begin() + static_cast<std::ptrdiff_t>(begin),
                                 h.begin() + static_cast<std::ptrdiff_t>(begin + part));
    std::vector<double> new_part(h.end() - static_cast<std::ptrdiff_t>(part), h.end());
    return detail::median(new_part) >= detail::median(old_part);
  };
  return compare(es.stag_best_) && compare(es.stag_median_);
}

/// Why the current run ends after a generation with values f (Termination::None: it goes on);
/// the tests of Appendix B.3 (see Options), in a fixed order.
inline Termination run_end_reason(const Optimizer& es, const std::vector<double>& f) {
  if (es.consecutive_failed_ >= es.options_.max_failed_generations) return Termination::AllFailed;
  if (es.decomposition_failed_) return Termination::ConditionCov;
  if (es.consecutive_failed_ == 0 && es.options_.tol_fun > 0.0 && !es.hist_best_.empty()) {
    // The range of the current values is taken over the successful ones, so
    // that a few failed (e.g. infeasible) members near a constrained optimum
    // do not keep the run alive forever; at least mu of them must succeed.
    const auto [lo, hi] = std::minmax_element(es.hist_best_.begin(), es.hist_best_.end());
    double flo = std::numeric_limits<double>::infinity(), fhi = -flo;
    int finite = 0;
    for (double v : f)
      if (std::isfinite(v)) flo = std::min(flo, v), fhi = std::max(fhi, v), ++finite;
    if (finite >= std::max(1, es.lambda_ / 2) && *hi - *lo < es.options_.tol_fun &&
        fhi - flo < es.options_.tol_fun)
      return Termination::TolFun;
  }
  if (es.options_.tol_x > 0.0) {
    bool small = true;
    for (int i = 0; i < es.n_ && small; ++i)
      small = es.sigma_ * std::sqrt(es.C_(i, i)) < es.options_.tol_x &&
              es.sigma_ * std::abs(es.pc_[i]) < es.options_.tol_x;
    if (small) return Termination::TolX;
  }
  if (es.options_.no_effect) {
    const int axis = static_cast<int>(es.run_generation_ % es.n_);
    const double step = 0.1 * es.sigma_ * es.D_[axis];
    bool unchanged = true;
    for (int i = 0; i < es.n_ && unchanged; ++i)
      unchanged = es.mean_[i] + step * es.B_(i, axis) == es.mean_[i];
    if (unchanged) return Termination::NoEffectAxis;
    for (int i = 0; i < es.n_; ++i)
      if (es.mean_[i] + 0.2 * es.sigma_ * std::sqrt(es.C_(i, i)) == es.mean_[i])
        return Termination::NoEffectCoord;
  }
  const double d_max = es.D_.maxCoeff();
  const double d_min = es.D_.minCoeff();
  if (es.options_.tol_condition > 0.0 && d_max * d_max > es.options_.tol_condition * d_min * d_min)
    return Termination::ConditionCov;
  if (es.options_.tol_up_sigma > 0.0 &&
      es.sigma_ * d_max > es.options_.tol_up_sigma * es.options_.sigma0)
    return Termination::TolUpSigma;
  if (es.options_.stagnation && stagnated(es)) return Termination::Stagnation;
  return Termination::None;
}

}  // namespace tide::cmaes::detail
