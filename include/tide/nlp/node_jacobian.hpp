/// @file node_jacobian.hpp
/// @brief The Jacobian blocks of the node terms: one node per pass with Dual<double, Pw>, or
///        four nodes per pass with Dual<Pack4, Pw> (problems that declare batch_nodes), and
///        the batches of four those passes take.
///
/// Layer: nlp (uses ad, sparse/scatter_map.hpp, nlp/node_terms.hpp).
/// docs/math/node-batching.md.
///
/// Input a is seeded along its colour of the column colouring (a constant when it has none),
/// so block entry (o, a) is out[o].v[colour(a)], which the scatter map reads from
/// local[o * Pw + colour(a)].
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

#include "tide/ad/dual.hpp"
#include "tide/ad/pack.hpp"
#include "tide/nlp/node_terms.hpp"
#include "tide/sparse/scatter_map.hpp"

namespace tide::nlp {

/// The Jacobian block of node ci alone (vars: scratch kept across the nodes of a call).
template <int Pw, class P>
void node_jacobian(const NodeTerms<P>& terms, const std::array<int, NodeTerms<P>::W>& colour,
                   const sparse::ScatterMap& map, const double* x, int ci,
                   NodeVars<P, ad::Dual<double, Pw>>& vars, double* values) {
  using J = ad::Dual<double, Pw>;
  constexpr int nout = NodeTerms<P>::nout;
  std::array<J, nout> out;
  std::array<double, nout * Pw> local;
  terms.load_node(x, ci, vars,
                  [&](double v, int a) { return colour[a] >= 0 ? J(v, colour[a]) : J(v); });
  terms.node_constraints(terms.tau(ci), out.data(), vars);
  for (int o = 0; o < nout; ++o)
    for (int c = 0; c < Pw; ++c) local[o * Pw + c] = out[o].v[c];
  map.assign(ci, local.data(), values);
}

/// The Jacobian blocks of every node, one node per pass.
template <int Pw, class P>
void node_jacobians(const NodeTerms<P>& terms, const std::array<int, NodeTerms<P>::W>& colour,
                    const sparse::ScatterMap& map, const double* x, double* values) {
  NodeVars<P, ad::Dual<double, Pw>> vars;
  for (int ci = 0; ci < terms.count(); ++ci)
    node_jacobian<Pw>(terms, colour, map, x, ci, vars, values);
}

/// The Jacobian blocks four nodes per pass with Dual<Pack4, Pw>: lane l of batch b holds node
/// batches[b][l] (plan_jacobian_batches). The tangent seeds are the same at every node, so
/// they are written once per call and each batch loads values only. A batch of four nodes with
/// one shared scatter map is scattered four lanes at a time (ScatterMap::assign4), any other
/// lane by lane (stride 4); a partial batch repeats its last node in the unused lanes. A batch
/// whose nodes take different branches of the model (ad::DivergentLanes) is evaluated node by
/// node.
template <int Pw, class P>
void node_jacobians_batched(const NodeTerms<P>& terms,
                            const std::array<int, NodeTerms<P>::W>& colour,
                            const sparse::ScatterMap& map,
                            const std::vector<std::array<int, 4>>& batches, const double* x,
                            double* values) {
  using J = ad::Dual<ad::Pack4, Pw>;
  constexpr int nout = NodeTerms<P>::nout, lanes = 4;
  std::array<J, nout> out;
  alignas(32) std::array<double, nout * Pw * lanes> local;
  NodeVars<P, J> vars;
  vars.for_each_input(
      [&](int a, J& z) { z = colour[a] >= 0 ? J(ad::Pack4(0.0), colour[a]) : J(ad::Pack4(0.0)); });
  if constexpr (NodeTerms<P>::nt == 0) {
    vars.t0 = J(terms.t0_fixed());
    vars.tf = J(terms.tf_fixed());
  }
  for (const std::array<int, lanes>& batch : batches) {
    // Unused lanes (-1) repeat the last used node.
    int used = lanes;
    while (batch[static_cast<std::size_t>(used - 1)] < 0) --used;
    const auto node = [&](int l) { return batch[static_cast<std::size_t>(std::min(l, used - 1))]; };
    vars.for_each_input([&](int a, J& z) {
      for (int l = 0; l < lanes; ++l) z.a.set(l, terms.input(terms.node_globals(node(l)), x, a));
    });
    const ad::Pack4 tau(terms.tau(node(0)), terms.tau(node(1)), terms.tau(node(2)),
                        terms.tau(node(3)));
    try {
      terms.node_constraints(tau, out.data(), vars);
    } catch (const ad::DivergentLanes&) {
      NodeVars<P, ad::Dual<double, Pw>> one;
      for (int l = 0; l < used; ++l) node_jacobian<Pw>(terms, colour, map, x, node(l), one, values);
      continue;
    }
    for (int o = 0; o < nout; ++o)
      for (int c = 0; c < Pw; ++c) ad::store(out[o].v[c], &local[(o * Pw + c) * lanes]);
    if (used == lanes && map.assign4(batch, local.data(), values)) continue;
    for (int l = 0; l < used; ++l) map.template assign<lanes>(node(l), local.data() + l, values);
  }
}

/// The batches of node_jacobians_batched over the `count` terms of `map`. When no Jacobian
/// entry is written by two nodes (ScatterMap::terms_independent: no free times or parameters
/// shared by the nodes), nodes are grouped by their scatter map: four nodes sharing one map (a
/// uniform mesh's interior nodes of one kind: Hermite-Simpson's nodes or midpoints, Radau's
/// nodes at one position in their interval) form a batch, in order of appearance; the rest,
/// and every node when entries are shared (the order of the first writes then matters), in
/// consecutive groups. Unused lanes are -1.
inline std::vector<std::array<int, 4>> plan_jacobian_batches(const sparse::ScatterMap& map,
                                                             int count) {
  std::vector<std::array<int, 4>> batches;
  std::vector<int> rest;
  if (map.terms_independent()) {
    std::vector<std::vector<int>> pending(static_cast<std::size_t>(count));
    for (int ci = 0; ci < count; ++ci) {
      std::vector<int>& group = pending[static_cast<std::size_t>(map.data_term(ci))];
      group.push_back(ci);
      if (group.size() == 4) {
        batches.push_back({group[0], group[1], group[2], group[3]});
        group.clear();
      }
    }
    for (int ci = 0; ci < count; ++ci) {  // leftovers, in node order
      const auto& group = pending[static_cast<std::size_t>(map.data_term(ci))];
      if (std::find(group.begin(), group.end(), ci) != group.end()) rest.push_back(ci);
    }
  } else {
    for (int ci = 0; ci < count; ++ci) rest.push_back(ci);
  }
  for (std::size_t i = 0; i < rest.size(); i += 4) {
    std::array<int, 4> batch{-1, -1, -1, -1};
    for (std::size_t l = 0; l < 4 && i + l < rest.size(); ++l) batch[l] = rest[i + l];
    batches.push_back(batch);
  }
  return batches;
}

}  // namespace tide::nlp
