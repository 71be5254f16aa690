/// @file term_sparsity.hpp
/// @brief The structural pattern of a small dense term (which outputs depend on which inputs,
///        which input pairs appear in a nonzero second derivative), found by evaluating it
///        with SparsityScalar, and the points it is evaluated at.
///
/// Layer: sparse (uses ad/sparsity.hpp).
///
/// A model may branch on values, so a pattern found at one point is that of the branches
/// taken there: the union is taken over the guess and a few random points inside the bounds
/// (or around the guess, one scale away, where a bound is infinite). Never finite differences.
#pragma once

#include <array>
#include <bitset>
#include <cmath>
#include <cstddef>
#include <exception>
#include <random>
#include <vector>

#include "tide/ad/sparsity.hpp"

namespace tide::sparse {

/// Union of the structural patterns of a term of N inputs and `Outs` outputs (plus a cost).
template <int N, int Outs>
struct TermPattern {
  std::array<std::bitset<N>, Outs> jacobian{};  ///< output o may depend on input a
  std::bitset<N> cost;                          ///< the cost may depend on input a
  std::array<std::bitset<N>, N> hessian{};      ///< (a, b) in a second derivative of any output

  void add_output(int o, const ad::SparsityScalar<N>& y) {
    jacobian[static_cast<std::size_t>(o)] |= y.deps();
    add_hessian(y);
  }
  void add_cost(const ad::SparsityScalar<N>& y) {
    cost |= y.deps();
    add_hessian(y);
  }
  void add_hessian(const ad::SparsityScalar<N>& y) {
    for (int a = 0; a < N; ++a)
      for (int b = 0; b < N; ++b)
        if (y.hessian_pair(a, b)) hessian[a][b] = true;
  }
  /// Makes the Hessian pattern symmetric.
  void symmetrise() {
    for (int a = 0; a < N; ++a)
      for (int b = 0; b < N; ++b)
        if (hessian[a][b]) hessian[b][a] = true;
  }
};

/// record(x) at the guess, then at `trials` random points: x_j uniform in [lower_j, upper_j]
/// when both are finite, else guess_j +- scale_j. A model that rejects a point (throws) adds
/// nothing from it; the guess has been recorded already. The seed is fixed: the same
/// problem gives the same pattern.
template <class Record>
void record_at_sample_points(const Record& record, const std::vector<double>& guess,
                             const std::vector<double>& lower, const std::vector<double>& upper,
                             const std::vector<double>& scale, int trials = 2) {
  std::mt19937_64 rng(20261213);
  std::vector<double> sample(guess);
  record(guess.data());
  for (int trial = 0; trial < trials; ++trial) {
    for (std::size_t j = 0; j < guess.size(); ++j) {
      const double lo = lower[j], hi = upper[j];
      std::uniform_real_distribution<double> u01(0.0, 1.0);
      const double r = u01(rng);
      if (std::isfinite(lo) && std::isfinite(hi)) sample[j] = lo + r * (hi - lo);
      else sample[j] = guess[j] + (2 * r - 1) * scale[j];
    }
    try {
      record(sample.data());
    } catch (const std::exception&) {
    }
  }
}

}  // namespace tide::sparse
