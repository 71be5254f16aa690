/// @file taped_hessian.hpp
/// @brief The Lagrangian Hessian blocks of the node terms by forward-over-reverse
///        (ad/tape.hpp), along a star colouring of their pattern (NodeHessian::ForwardOverReverse).
///
/// Layer: nlp (uses ad/tape.hpp, sparse/scatter_map.hpp, nlp/node_terms.hpp).
/// docs/decisions/node-hessian-method.md.
#pragma once

#include <array>
#include <span>
#include <vector>

#include "tide/ad/dual.hpp"
#include "tide/ad/tape.hpp"
#include "tide/nlp/node_terms.hpp"
#include "tide/ocp/problem.hpp"
#include "tide/sparse/scatter_map.hpp"

namespace tide::nlp {

/// The node Lagrangian is recorded with Taped<Q> (an input with a slot carries the tangent
/// e_k of its star colour k, the others are constants), one reverse sweep gives its gradient
/// with the tangents (H S)(slot, k), and the scatter map reads each entry where the star
/// colouring puts it. The tape is per thread (evaluations stay const and thread-safe) and keeps
/// its capacity between nodes and calls. `inputs`: the slots (rows of H S).
template <int Q, class P>
void taped_node_hessians(const NodeTerms<P>& terms, const std::array<int, NodeTerms<P>::W>& slot,
                         const std::array<int, NodeTerms<P>::W>& star_colour, int inputs,
                         const std::vector<double>& row_scale, const sparse::ScatterMap& map,
                         const double* x, double sigma_u, std::span<const double> lambda,
                         double* values) {
  using R = ad::Taped<Q>;
  constexpr int W = NodeTerms<P>::W, nout = NodeTerms<P>::nout;
  thread_local ad::Tape<Q> tape;
  std::array<R, nout> out;
  std::array<double, nout> mu;
  std::array<double, W * Q> local{};
  std::array<typename ad::Tape<Q>::Seed, nout + 1> seed;
  NodeVars<P, R> vars;
  for (int ci = 0; ci < terms.count(); ++ci) {
    terms.node_multipliers(ci, lambda, row_scale, mu);
    tape.start(W);
    terms.load_node(x, ci, vars, [&](double v, int a) {
      return slot[a] >= 0 ? tape.input(ad::Dual<double, Q>(v, star_colour[a]), slot[a]) : R(v);
    });
    terms.node_constraints(terms.tau(ci), out.data(), vars);
    // The node Lagrangian as adjoint seeds (its sum is not recorded).
    int seeds = 0;
    for (int o = 0; o < nout; ++o)
      if (mu[o] != 0 && out[o].id >= 0) seed[seeds++] = {out[o].id, mu[o] * out[o].scale};
    if constexpr (ocp::HasRunningCostFor<P, double>) {
      if (sigma_u != 0) {
        const R cost = terms.node_cost(terms.tau(ci), vars);
        if (cost.id >= 0) seed[seeds++] = {cost.id, sigma_u * terms.weight(ci) * cost.scale};
      }
    }
    if (seeds > 0) {
      tape.reverse(std::span<const typename ad::Tape<Q>::Seed>(seed.data(), seeds));
      for (int a = 0; a < inputs; ++a) {
        const auto& row = tape.adjoint(a).v;
        for (int c = 0; c < Q; ++c) local[a * Q + c] = row[c];
      }
    } else {
      local.fill(0.0);
    }
    map.assign(ci, local.data(), values);
  }
}

}  // namespace tide::nlp
