/// @file node_assembly.hpp
/// @brief What the derivative evaluations of a TranscribedNlp write through, built once at
///        setup: the global Jacobian and Hessian patterns, the seeds of the node passes and
///        the scatter maps from the blocks' local slots to the nonzeros.
///
/// Layer: nlp (uses sparse/{term_sparsity, node_colouring, storage_order, pattern,
/// scatter_map}.hpp, nlp/{node_terms, bounds_and_guess, node_jacobian, node_hessian,
/// width_dispatch}.hpp). docs/math/assembly.md.
///
/// - Local patterns: the node and boundary terms evaluated with SparsityScalar at the guess
///   and at random points (sparse/term_sparsity.hpp).
/// - Jacobian: the constant defect part (its values scaled, kept in `jacobian_constant`), the
///   node blocks and the boundary block; stored in the order of the first writes, and with
///   P::batch_nodes the batches of four nodes sharing one map interleaved.
/// - Gradient: a dense vector, entries scaled by s_z / s_f.
/// - Hessian of the Lagrangian, lower triangle, entries scaled by s_zi s_zj; the node map reads
///   SymDual2's packed triangle or the Taped block H S, as node_hessian says.
#pragma once

#include <algorithm>
#include <array>
#include <bitset>
#include <cstddef>
#include <utility>
#include <vector>

#include "tide/ad/sparsity.hpp"
#include "tide/ad/sym_dual2.hpp"
#include "tide/nlp/bounds_and_guess.hpp"
#include "tide/nlp/node_hessian.hpp"
#include "tide/nlp/node_jacobian.hpp"
#include "tide/nlp/node_terms.hpp"
#include "tide/nlp/width_dispatch.hpp"
#include "tide/sparse/node_colouring.hpp"
#include "tide/sparse/pattern.hpp"
#include "tide/sparse/scatter_map.hpp"
#include "tide/sparse/storage_order.hpp"
#include "tide/sparse/term_sparsity.hpp"
#include "tide/transcription/layout.hpp"
#include "tide/transcription/transcription.hpp"

namespace tide::nlp {

template <class P>
struct NodeAssembly {
  using Terms = NodeTerms<P>;
  static constexpr int nx = Terms::nx, nb = Terms::nb, W = Terms::W, Wb = Terms::Wb,
                       nout = Terms::nout;

  sparse::Pattern jacobian, hessian;
  std::vector<double> jacobian_constant;  ///< in storage order
  /// Entries from here on are written by no block: they take their constant (one copy).
  Index jac_constant_tail = 0;
  std::vector<Index> hess_unwritten;            ///< Hessian entries no block writes (kept 0)
  std::vector<std::array<int, 4>> jac_batches;  ///< batched Jacobian: lanes' nodes (-1: unused)
  int jac_interleaved_nodes = 0;
  std::array<int, W> jac_colour{};  ///< colour of each node input, -1: not differentiated
  int jac_colours = 0, jac_width = W;
  sparse::NodeHessianColouring<W> hess_colouring;  ///< slots and star colouring
  int hess_width = W, hess_taped_width = W;
  NodeHessian node_hessian = NodeHessian::SymmetricDual;
  std::array<std::bitset<W>, W> hess_local{};  ///< structural pattern of the node Lagrangian
  sparse::ScatterMap jac_nodes, jac_boundary, grad_nodes, grad_boundary, hess_nodes, hess_boundary;

  /// Builds everything from the terms' structural patterns (found at `initial` and at random
  /// points within `limits`). objective_scale: the signed scale of the objective.
  void build(const Terms& terms, const transcription::Structure& structure,
             const transcription::Layout& layout, const NlpBounds& limits,
             const std::vector<double>& initial, double objective_scale) {
    using S = ad::SparsityScalar<W>;
    using SB = ad::SparsityScalar<Wb>;
    sparse::TermPattern<W, nout> local;
    sparse::TermPattern<Wb, (nb > 0 ? nb : 1)> blocal;
    const auto record = [&](const double* x) {
      typename Terms::template Node<S> v;
      std::array<S, nout> out;
      for (int ci = 0; ci < terms.count(); ++ci) {
        terms.load_node(x, ci, v, Terms::template seed_all<S>);
        terms.node_constraints(terms.tau(ci), out.data(), v);
        for (int o = 0; o < nout; ++o) local.add_output(o, out[o]);
        if constexpr (ocp::HasRunningCostFor<P, double>)
          local.add_cost(terms.node_cost(terms.tau(ci), v));
      }
      typename Terms::template Boundary<SB> vb;
      terms.load_boundary(x, vb, Terms::template seed_all<SB>);
      if constexpr (nb > 0) {
        std::array<SB, nb> b;
        terms.boundary_constraints(vb, b.data());
        for (int j = 0; j < nb; ++j) blocal.add_output(j, b[j]);
      }
      if constexpr (ocp::HasTerminalCostFor<P, double>) blocal.add_cost(terms.boundary_cost(vb));
    };
    sparse::record_at_sample_points(record, initial, limits.x_lower, limits.x_upper,
                                    limits.var_scale);
    local.symmetrise();
    blocal.symmetrise();
    const auto& scale = limits.var_scale;
    const auto jscale = [&](Index r, Index c) { return scale[c] / limits.row_scale[r]; };
    const auto& bg = terms.boundary_globals();

    // Jacobian: constant defect part + node blocks + boundary block.
    std::vector<std::pair<Index, Index>> entries;
    for (std::size_t e = 0; e < structure.defects.size(); ++e)
      for (auto [pt, a] : structure.defects[e].states)
        for (int k = 0; k < nx; ++k)
          if (a != 0) entries.emplace_back(static_cast<Index>(e) * nx + k, layout.x(pt) + k);
    for (int ci = 0; ci < terms.count(); ++ci)
      for_each_jacobian_entry(terms, local, ci, [&](int, int, Index r, Index c, double) {
        entries.emplace_back(r, c);
      });
    for (int j = 0; j < nb; ++j)
      for (int a = 0; a < Wb; ++a)
        if (blocal.jacobian[j][a] && bg[a] >= 0) entries.emplace_back(terms.boundary_row(j), bg[a]);
    jacobian = sparse::Pattern(terms.rows(), layout.variables(), std::move(entries));
    jacobian_constant.assign(static_cast<std::size_t>(jacobian.nonzeros()), 0.0);
    for (std::size_t e = 0; e < structure.defects.size(); ++e)
      for (auto [pt, a] : structure.defects[e].states)
        for (int k = 0; k < nx; ++k) {
          if (a == 0) continue;
          const Index r = static_cast<Index>(e) * nx + k, c = layout.x(pt) + k;
          jacobian_constant[jacobian.find(r, c)] += a * jscale(r, c);
        }
    // Column colouring of the node block over the inputs that some node maps to a variable.
    std::array<bool, W> used{};
    for (int ci = 0; ci < terms.count(); ++ci)
      for (int a = 0; a < W; ++a)
        if (terms.node_globals(ci)[a] >= 0) used[a] = true;
    const sparse::NodeJacobianColouring<W> colouring =
        sparse::colour_node_jacobian<W>(local.jacobian, used);
    jac_colour = colouring.colour;
    jac_colours = colouring.colours;
    jac_width = width_for<&node_widths<W>>(jac_colours);
    for (int ci = 0; ci < terms.count(); ++ci) {
      jac_nodes.begin_term();
      for_each_jacobian_entry(terms, local, ci, [&](int o, int a, Index r, Index c, double b) {
        jac_nodes.add(o * jac_width + jac_colour[a], jacobian.find(r, c), b * jscale(r, c));
      });
    }
    jac_nodes.finish();
    jac_boundary.begin_term();
    for (int j = 0; j < nb; ++j)
      for (int a = 0; a < Wb; ++a)
        if (blocal.jacobian[j][a] && bg[a] >= 0) {
          const Index r = terms.boundary_row(j), c = bg[a];
          jac_boundary.add(j * Wb + a, jacobian.find(r, c), jscale(r, c));
        }
    jac_boundary.finish();
    {
      std::vector<sparse::ScatterMap*> writers{&jac_nodes};
      if constexpr (nb > 0) writers.push_back(&jac_boundary);
      jac_constant_tail = sparse::store_in_first_write_order(jacobian, jacobian_constant, writers);
    }
    if constexpr (ocp::batch_nodes_of<P>) {
      jac_batches = plan_jacobian_batches(jac_nodes, terms.count());
      sparse::ScatterMap* others[] = {&jac_boundary};
      jac_interleaved_nodes = sparse::interleave_batches(jacobian, jacobian_constant, jac_nodes,
                                                         others, jac_batches, jac_constant_tail);
    }

    // Gradient of the objective (dense vector; entries scaled by s_z / s_f).
    for (int ci = 0; ci < terms.count(); ++ci) {
      grad_nodes.begin_term();
      const auto& g = terms.node_globals(ci);
      for (int a = 0; a < W; ++a)
        if (local.cost[a] && g[a] >= 0)
          grad_nodes.add(a, g[a], terms.weight(ci) * scale[g[a]] / objective_scale);
    }
    grad_nodes.finish();
    grad_boundary.begin_term();
    for (int a = 0; a < Wb; ++a)
      if (blocal.cost[a] && bg[a] >= 0) grad_boundary.add(a, bg[a], scale[bg[a]] / objective_scale);
    grad_boundary.finish();

    // Hessian of the Lagrangian, lower triangle, entries scaled by s_zi s_zj.
    std::vector<std::pair<Index, Index>> hentries;
    for (int ci = 0; ci < terms.count(); ++ci) {
      const auto& g = terms.node_globals(ci);
      for (int a = 0; a < W; ++a)
        for (int b = 0; b <= a; ++b)
          if (local.hessian[a][b] && g[a] >= 0 && g[b] >= 0)
            hentries.emplace_back(std::max(g[a], g[b]), std::min(g[a], g[b]));
    }
    for (int a = 0; a < Wb; ++a)
      for (int b = 0; b <= a; ++b)
        if (blocal.hessian[a][b] && bg[a] >= 0 && bg[b] >= 0)
          hentries.emplace_back(std::max(bg[a], bg[b]), std::min(bg[a], bg[b]));
    hessian = sparse::Pattern(layout.variables(), layout.variables(), std::move(hentries));
    hess_colouring = sparse::colour_node_hessian<W>(local.hessian, used);
    hess_width = width_for<&node_widths<W>>(hess_colouring.inputs);
    node_hessian = default_node_hessian(hess_colouring.inputs);
    hess_local = local.hessian;
    hess_taped_width = width_for<&taped_widths<W>>(hess_colouring.colours);
    hess_boundary.begin_term();
    for (int a = 0; a < Wb; ++a)
      for (int b = 0; b <= a; ++b)
        if (blocal.hessian[a][b] && bg[a] >= 0 && bg[b] >= 0)
          hess_boundary.add(ad::SymDual2<Wb>::index(a, b),
                            hessian.find(std::max(bg[a], bg[b]), std::min(bg[a], bg[b])),
                            scale[bg[a]] * scale[bg[b]]);
    hess_boundary.finish();
    build_node_hessian_map(terms, limits);
  }

  /// The scatter map of the node Hessian blocks for the current node_hessian: SymDual2 blocks
  /// are packed triangles over the slots, Taped blocks are H S (row slot * width + colour), read
  /// where the star colouring puts each entry. Then the first writes of both Hessian maps.
  void build_node_hessian_map(const Terms& terms, const NlpBounds& limits) {
    const auto& scale = limits.var_scale;
    hess_nodes = sparse::ScatterMap{};
    const bool taped = node_hessian == NodeHessian::ForwardOverReverse;
    const auto& slot = hess_colouring.slot;
    for (int ci = 0; ci < terms.count(); ++ci) {
      const auto& g = terms.node_globals(ci);
      hess_nodes.begin_term();
      for (int a = 0; a < W; ++a)
        for (int b = 0; b <= a; ++b)
          if (hess_local[a][b] && g[a] >= 0 && g[b] >= 0) {
            // Slots keep the order of the inputs, so slot(a) >= slot(b) for a >= b.
            const int sa = slot[a], sb = slot[b];
            const auto [row, colour] = hess_colouring.source[static_cast<std::size_t>(a * W + b)];
            const int source = taped ? row * hess_taped_width + colour : sa * (sa + 1) / 2 + sb;
            hess_nodes.add(source, hessian.find(std::max(g[a], g[b]), std::min(g[a], g[b])),
                           scale[g[a]] * scale[g[b]]);
          }
    }
    hess_nodes.finish();
    std::vector<unsigned char> written(static_cast<std::size_t>(hessian.nonzeros()), 0);
    hess_nodes.split_first_writes(written);
    if constexpr (nb > 0 || ocp::HasTerminalCostFor<P, double>)
      hess_boundary.split_first_writes(written);
    hess_unwritten.clear();
    for (Index k = 0; k < hessian.nonzeros(); ++k)
      if (!written[static_cast<std::size_t>(k)]) hess_unwritten.push_back(k);
  }

 private:
  /// f(o, a, row, column, coefficient) for every entry (o, a) of node ci's Jacobian block, in
  /// the order the scatter map adds them: a dynamics output enters each defect of its node with
  /// the defect's coefficient, a path output its own row with 1.
  template <class Pattern, class F>
  static void for_each_jacobian_entry(const Terms& terms, const Pattern& local, int ci,
                                      const F& f) {
    const auto& g = terms.node_globals(ci);
    for (int o = 0; o < nout; ++o)
      for (int a = 0; a < W; ++a) {
        if (!local.jacobian[o][a] || g[a] < 0) continue;
        if (o < nx) {
          for (const auto& [e, b] : terms.node_defects(ci)) f(o, a, e * nx + o, g[a], b);
        } else {
          f(o, a, terms.path_row(ci, o - nx), g[a], 1.0);
        }
      }
  }
};

}  // namespace tide::nlp
