/// @file statistics.hpp
/// @brief Order statistics of objective values used by CMA-ES: the median, pycma's percentile,
///        and the ranking key that puts failed evaluations last.
///
/// Layer: cmaes (standard library only).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace tide::cmaes::detail {

/// Median of values (sorted copy; +inf stays +inf).
inline double median(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  const std::size_t h = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(h), v.end());
  const double upper = v[h];
  if (v.size() % 2) return upper;
  const double lower = *std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(h));
  return 0.5 * (lower + upper);
}

/// pycma's Mh.prctile: percentile p (0..100) of sorted data with linear interpolation.
inline double percentile_sorted(const std::vector<double>& sorted, double p) {
  const double n = static_cast<double>(sorted.size());
  const double fi = p * n / 100.0 - 0.5;
  if (fi <= 0.0) return sorted.front();
  if (fi >= n - 1.0) return sorted.back();
  const auto i = static_cast<std::size_t>(fi);
  const double frac = fi - static_cast<double>(i);
  return (1.0 - frac) * sorted[i] + frac * sorted[i + 1];
}

/// A failed value (NaN, +inf, -inf) ranks after every finite one.
inline double rank_key(double v) {
  return std::isfinite(v) ? v : std::numeric_limits<double>::infinity();
}

}  // namespace tide::cmaes::detail
