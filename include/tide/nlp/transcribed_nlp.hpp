/// @file transcribed_nlp.hpp
/// @brief An optimal-control problem transcribed on a mesh: the NLP with exact
/// sparse Jacobian and Hessian of the Lagrangian, scaled by the problem's
/// characteristic magnitudes.
///
/// Layer: nlp (uses ad, ocp, transcription, sparse). docs/math/assembly.md
/// describes the assembly; in short:
/// - a node term is the function z_i -> [(tf - t0) f, path c, (tf - t0) L] of
///   z_i = [x_i, u_i, p, (t0, tf)] (width W, a compile-time constant);
/// - its Jacobian block comes from one pass with Dual<double, P>, P the number
///   of colours of a column colouring of the block (sparse/colouring.hpp; with
///   P::batch_nodes, four nodes per pass with Dual<Pack4, P>,
///   docs/math/node-batching.md), its
///   Lagrangian Hessian block from one pass with SymDual2<Q> on the multiplier
///   weighted sum, Q the number of inputs that appear in a nonzero second
///   derivative (the others are constants of that pass), or, from Q = 12 on, by
///   forward-over-reverse with Taped (ad/tape.hpp) along a star colouring
///   (NodeHessian); P and Q are rounded up at setup to one of a few
///   compile-time widths <= W (node_widths(), taped_widths());
///   multipliers are run-time inputs, nothing is re-taped;
/// - blocks are scattered into fixed global patterns through maps built once,
///   from the transcription's declared structure and the structural pattern of
///   the user's functions (found with SparsityScalar), never from finite differences;
/// - the Jacobian nonzeros are stored (jacobian_structure) in the order the node
///   blocks first write them, node by node: each node fills one contiguous range;
/// - constraint rows: defects (e * nx + k), then path constraints (node by node),
///   then boundary constraints.
/// Evaluations allocate no heap memory.
#pragma once

#include <algorithm>
#include <array>
#include <bitset>
#include <cmath>
#include <exception>
#include <limits>
#include <random>
#include <span>
#include <type_traits>
#include <utility>
#include <vector>

#include "tide/ad/ad.hpp"
#include "tide/core/error.hpp"
#include "tide/ocp/guess.hpp"
#include "tide/ocp/problem.hpp"
#include "tide/sparse/colouring.hpp"
#include "tide/sparse/pattern.hpp"
#include "tide/sparse/scatter_map.hpp"
#include "tide/transcription/layout.hpp"
#include "tide/transcription/transcription.hpp"

namespace tide::nlp {

/// How the Lagrangian Hessian blocks of the node terms are evaluated; both are exact.
enum class NodeHessian {
  symmetric_dual,        ///< one forward pass with SymDual2<Q>: O(Q^2) per operation
  forward_over_reverse,  ///< Taped<Q>: record, one reverse sweep; O(Q) per operation
};

template <class P>
class TranscribedNlp {
  static_assert(ocp::check_problem<P>());
  template <class T>
  struct NodeVars;

 public:
  static constexpr int nx = P::nx, nu = P::nu, np = ocp::np_of<P>, nc = ocp::nc_of<P>,
                       nb = ocp::nb_of<P>, nt = ocp::nt_of<P>;
  static constexpr int W = nx + nu + np + nt;   ///< width of a node term
  static constexpr int Wb = 2 * nx + np + nt;   ///< width of the boundary term
  static constexpr int nout = nx + nc;          ///< constraint outputs of a node term
  static constexpr bool has_running_cost = ocp::HasRunningCostFor<P, double>;
  static constexpr bool has_terminal_cost = ocp::HasTerminalCostFor<P, double>;
  /// Jacobian blocks evaluated four nodes per pass (the problem declares batch_nodes).
  static constexpr bool batches_nodes = ocp::batch_nodes_of<P>;
  using Method = transcription::Method;
  using Mesh = transcription::Mesh;

  /// Transcribes `problem` with `method` on `mesh`, starting from `guess`.
  /// @throws BoundsError, SizeError, NonFiniteError, MeshError for bad input.
  TranscribedNlp(P problem, Method method, const Mesh& mesh, const ocp::Guess& guess)
      : problem_(std::move(problem)),
        method_(method),
        mesh_(mesh),
        structure_(transcription::make_structure(method, mesh)) {
    bounds_ = problem_.bounds();
    if constexpr (ocp::HasScales<P>) scales_ = problem_.scales();
    validate_bounds_and_scales();
    layout_ = transcription::Layout(structure_, nx, nu, np, bounds_.initial_time_free(),
                                    bounds_.final_time_free());
    build_index_maps();
    build_scales();
    make_initial_point(guess);
    check_finite_at_guess();
    build_patterns();
    scratch_x_.resize(layout_.variables());
  }

  // ---- sizes and bounds (NLP concept) --------------------------------------
  Index variables() const { return layout_.variables(); }
  Index constraints() const { return m_; }

  void variable_bounds(std::span<double> lower, std::span<double> upper) const {
    for (Index j = 0; j < variables(); ++j) {
      lower[j] = x_lower_[j] / var_scale_[j];
      upper[j] = x_upper_[j] / var_scale_[j];
    }
  }
  void constraint_bounds(std::span<double> lower, std::span<double> upper) const {
    for (Index r = 0; r < m_; ++r) {
      lower[r] = g_lower_[r] / row_scale_[r];
      upper[r] = g_upper_[r] / row_scale_[r];
    }
  }
  /// The guess sampled on the mesh, in the solver's (scaled) coordinates.
  void initial_point(std::span<double> x) const {
    for (Index j = 0; j < variables(); ++j) x[j] = initial_[j] / var_scale_[j];
  }

  // ---- values ----------------------------------------------------------------
  double objective(std::span<const double> xs) {
    const double* x = unscale(xs);
    double f = 0;
    if constexpr (has_running_cost) {
      std::array<double, W> z;
      for (int ci = 0; ci < collocation_count(); ++ci) {
        load_node(x, ci, z.data());
        f += weights_[ci] * node_cost<double>(z.data(), tau_[ci]);
      }
    }
    if constexpr (has_terminal_cost) {
      std::array<double, Wb> zb;
      load_boundary(x, zb.data());
      f += boundary_cost<double>(zb.data());
    }
    return f / signed_objective_scale();
  }

  void constraint_values(std::span<const double> xs, std::span<double> g) {
    const double* x = unscale(xs);
    // Linear part of the defects, the defect rows' first writes (one pass over the flat
    // terms: the per-defect vectors of Structure are scattered over the heap, which cost
    // +30% per row at 10^5 nodes, docs/benchmarks.md), then the other rows zeroed.
    const Index n_defects = static_cast<Index>(defect_state_begin_.size()) - 1;
    for (Index e = 0; e < n_defects; ++e) {
      double* ge = g.data() + e * nx;
      for (int k = 0; k < nx; ++k) ge[k] = 0;
      for (Index j = defect_state_begin_[e]; j < defect_state_begin_[e + 1]; ++j) {
        const double a = defect_state_coef_[j];
        const double* xj = x + defect_state_x_[j];
        for (int k = 0; k < nx; ++k) ge[k] += a * xj[k];
      }
    }
    for (Index r = n_defects * nx; r < m_; ++r) g[r] = 0;
    std::array<double, W> z;
    std::array<double, nout> out;
    for (int ci = 0; ci < collocation_count(); ++ci) {
      load_node(x, ci, z.data());
      node_constraints<double>(z.data(), tau_[ci], out.data());
      for (Index k = node_defect_offset_[ci]; k < node_defect_offset_[ci + 1]; ++k) {
        const auto [e, b] = node_defects_[k];
        for (int c = 0; c < nx; ++c) g[e * nx + c] += b * out[c];
      }
      for (int j = 0; j < nc; ++j) g[path_row(ci, j)] = out[nx + j];
    }
    if constexpr (nb > 0) {
      std::array<double, Wb> zb;
      std::array<double, nb> bout;
      load_boundary(x, zb.data());
      boundary_constraints<double>(zb.data(), bout.data());
      for (int j = 0; j < nb; ++j) g[boundary_row(j)] = bout[j];
    }
    for (Index r = 0; r < m_; ++r) g[r] /= row_scale_[r];
  }

  // ---- first derivatives -----------------------------------------------------
  void gradient(std::span<const double> xs, std::span<double> grad) {
    const double* x = unscale(xs);
    for (Index j = 0; j < variables(); ++j) grad[j] = 0;
    if constexpr (has_running_cost) {
      std::array<Jet, W> z;
      std::array<double, W> local;
      for (int ci = 0; ci < collocation_count(); ++ci) {
        load_node(x, ci, z.data());
        const Jet c = node_cost<Jet>(z.data(), tau_[ci]);
        for (int a = 0; a < W; ++a) local[a] = c.v[a];
        grad_nodes_.apply(ci, local.data(), grad.data());
      }
    }
    if constexpr (has_terminal_cost) {
      std::array<JetB, Wb> zb;
      std::array<double, Wb> local;
      load_boundary(x, zb.data());
      const JetB c = boundary_cost<JetB>(zb.data());
      for (int a = 0; a < Wb; ++a) local[a] = c.v[a];
      grad_boundary_.apply(0, local.data(), grad.data());
    }
  }

  /// Nodes whose Jacobian entries are stored interleaved with three others' (batches of
  /// four sharing one scatter map, see interleave_jacobian_batches).
  int jacobian_interleaved_nodes() const { return jac_interleaved_nodes_; }

  Index jacobian_nonzeros() const { return jacobian_.nonzeros(); }
  void jacobian_structure(std::span<Index> rows, std::span<Index> cols) const {
    std::copy(jacobian_.rows().begin(), jacobian_.rows().end(), rows.begin());
    std::copy(jacobian_.cols().begin(), jacobian_.cols().end(), cols.begin());
  }
  void jacobian_values(std::span<const double> xs, std::span<double> values) {
    const double* x = unscale(xs);
    // Entries no block writes (the tail of the storage order) get their constant; every other
    // entry is written once, as constant + first contribution, by the scatter maps
    // (ScatterMap::assign; node by node, each node's first writes in one contiguous range).
    std::copy(jacobian_constant_.begin() + jac_constant_tail_, jacobian_constant_.end(),
              values.begin() + jac_constant_tail_);
    with_width<&node_widths>(jac_width_, [&](auto width) {
      jacobian_nodes<decltype(width)::value>(x, values.data());
    });
    if constexpr (nb > 0) {
      std::array<JetB, Wb> zb;
      std::array<JetB, nb> bout;
      std::array<double, nb * Wb> blocal;
      load_boundary(x, zb.data());
      boundary_constraints<JetB>(zb.data(), bout.data());
      for (int o = 0; o < nb; ++o)
        for (int a = 0; a < Wb; ++a) blocal[o * Wb + a] = bout[o].v[a];
      jac_boundary_.assign(0, blocal.data(), values.data());
    }
  }

  // ---- second derivatives ----------------------------------------------------
  Index hessian_nonzeros() const { return hessian_.nonzeros(); }
  void hessian_structure(std::span<Index> rows, std::span<Index> cols) const {
    std::copy(hessian_.rows().begin(), hessian_.rows().end(), rows.begin());
    std::copy(hessian_.cols().begin(), hessian_.cols().end(), cols.begin());
  }
  /// Lower triangle of sigma * f + lambda^T g (scaled coordinates, scaled multipliers).
  void hessian_values(std::span<const double> xs, double sigma, std::span<const double> lambda,
                      std::span<double> values) {
    const double* x = unscale(xs);
    for (Index k : hess_unwritten_) values[k] = 0;
    const double sigma_u = sigma / signed_objective_scale();
    if (node_hessian_ == NodeHessian::forward_over_reverse) {
      with_width<&taped_widths>(hess_taped_width_, [&](auto width) {
        hessian_nodes_taped<decltype(width)::value>(x, sigma_u, lambda, values.data());
      });
    } else {
      with_width<&node_widths>(hess_width_, [&](auto width) {
        hessian_nodes<decltype(width)::value>(x, sigma_u, lambda, values.data());
      });
    }
    if constexpr (nb > 0 || has_terminal_cost) {
      std::array<Jet2B, Wb> zb;
      load_boundary(x, zb.data());
      Jet2B phi(0.0);
      if constexpr (nb > 0) {
        std::array<Jet2B, nb> bout;
        boundary_constraints<Jet2B>(zb.data(), bout.data());
        for (int j = 0; j < nb; ++j)
          add_scaled(phi, lambda[boundary_row(j)] / row_scale_[boundary_row(j)], bout[j]);
      }
      if constexpr (has_terminal_cost) {
        if (sigma_u != 0) add_scaled(phi, sigma_u, boundary_cost<Jet2B>(zb.data()));
      }
      hess_boundary_.assign(0, phi.hess.data(), values.data());
    }
  }

  // ---- introspection -----------------------------------------------------------
  const P& problem() const { return problem_; }
  Method method() const { return method_; }
  const Mesh& mesh() const { return mesh_; }
  const transcription::Structure& structure() const { return structure_; }
  const transcription::Layout& layout() const { return layout_; }
  const sparse::Pattern& jacobian_pattern() const { return jacobian_; }
  const sparse::Pattern& hessian_pattern() const { return hessian_; }
  /// Scale of variable j: unscaled value = scale * solver value.
  double variable_scale(Index j) const { return var_scale_[j]; }
  /// Scale of constraint row r: solver value = unscaled value / scale.
  double constraint_scale(Index r) const { return row_scale_[r]; }
  /// The problem's objective scale (positive).
  double objective_scale() const { return scales_.objective; }
  /// +1 when the problem's objective is minimised, -1 when it is maximised: the NLP
  /// minimises objective_sign() * J / objective_scale().
  static constexpr double objective_sign() { return ocp::sense_of<P> == ocp::Sense::maximize ? -1.0 : 1.0; }
  double signed_objective_scale() const { return objective_sign() * scales_.objective; }
  int collocation_count() const { return static_cast<int>(colloc_.size()); }
  /// Colours of the column colouring of the node Jacobian block (directions needed).
  int jacobian_colours() const { return jac_colours_; }
  /// Nodes whose Jacobian block fills one contiguous range of the values (all of them, by the
  /// storage order; fewer would mean the scatter reads targets again).
  int jacobian_contiguous_nodes() const { return jac_nodes_.contiguous_terms(); }
  /// Nodes whose Jacobian scatter reads an earlier node's identical map (ScatterMap::
  /// shared_terms): all interior nodes of a uniform mesh.
  int jacobian_shared_nodes() const { return jac_nodes_.shared_terms(); }
  /// Width P of the Dual<double, P> that evaluates the node Jacobian blocks (>= colours).
  int jacobian_seed_width() const { return jac_width_; }
  /// Node inputs that appear in a nonzero second derivative of the node terms.
  int hessian_inputs() const { return hess_inputs_; }
  /// Width Q of the SymDual2<Q> that evaluates the node Hessian blocks (>= hessian_inputs());
  /// forward-over-reverse uses hessian_taped_width().
  int hessian_seed_width() const { return hess_width_; }
  /// How the node Hessian blocks are evaluated (chosen at setup, see default_node_hessian()).
  NodeHessian node_hessian() const { return node_hessian_; }
  /// Overrides the choice of setup; both give the exact Hessian (equal to rounding).
  /// @throws OptionError for a value that is not a NodeHessian.
  void set_node_hessian(NodeHessian method) {
    TIDE_CHECK(method == NodeHessian::symmetric_dual || method == NodeHessian::forward_over_reverse,
               OptionError, "set_node_hessian: " << static_cast<int>(method)
                                                 << " is not a NodeHessian (expected symmetric_dual "
                                                    "or forward_over_reverse)");
    if (method == node_hessian_) return;
    node_hessian_ = method;
    build_node_hessian_map();
  }
  /// Colours of the star colouring of the node Hessian (tangents of forward-over-reverse).
  int hessian_colours() const { return hess_colours_; }
  /// Width of the Taped<P> of forward-over-reverse (>= hessian_colours()).
  int hessian_taped_width() const { return hess_taped_width_; }
  /// The setup's choice for Q Hessian inputs: SymDual2 carries 1 + Q + Q (Q + 1) / 2 numbers
  /// through each operation, forward-over-reverse about 4 (Q + 1) (the recorded partials and
  /// the sweep) plus the tape's traffic; measured on the benchmark problems
  /// (docs/benchmarks.md), the tape wins from Q = 12 on.
  static constexpr NodeHessian default_node_hessian(int hessian_inputs) {
    return hessian_inputs >= 12 ? NodeHessian::forward_over_reverse : NodeHessian::symmetric_dual;
  }
  /// The compile-time widths the node blocks can be evaluated with: every width from
  /// ceil(W / 2) to W for W <= 8, the even ones and W above (the first-order loops run on
  /// pairs of doubles, so an odd width costs about as much as the next even one); a colouring
  /// or a Hessian input count is rounded up to the next of them (below ceil(W / 2): to the
  /// smallest).
  static constexpr auto node_widths() {
    std::array<int, W> w{};
    int n = 0;
    for (int k = (W + 1) / 2; k < W; ++k)
      if (k >= 1 && (W <= 8 || k % 2 == 0)) w[n++] = k;
    w[n++] = W;
    return std::pair{w, n};
  }
  /// The width node_widths() rounds `needed` up to.
  static constexpr int node_width_for(int needed) { return width_for<&node_widths>(needed); }
  /// The compile-time widths of the Taped<P> of forward-over-reverse: the multiples of 4 below
  /// W (whole 32-byte vectors for the tangents), and W.
  static constexpr auto taped_widths() {
    std::array<int, W> w{};
    int n = 0;
    for (int k = 4; k < W; k += 4) w[n++] = k;
    w[n++] = W;
    return std::pair{w, n};
  }
  /// The width taped_widths() rounds a star colour count up to.
  static constexpr int taped_width_for(int colours) { return width_for<&taped_widths>(colours); }
  /// Point index of collocation node ci.
  int collocation_point(int ci) const { return colloc_[ci]; }
  Index path_row(int ci, int j) const { return path_base_ + ci * nc + j; }
  Index boundary_row(int j) const { return boundary_base_ + j; }
  /// Solver (scaled) point -> unscaled NLP variables.
  VectorXd unscaled(std::span<const double> xs) const {
    VectorXd x(variables());
    for (Index j = 0; j < variables(); ++j) x[j] = xs[j] * var_scale_[j];
    return x;
  }
  /// Start time and final time at an unscaled point.
  double t0_at(const VectorXd& x) const { return layout_.t0() >= 0 ? x[layout_.t0()] : t0_fixed_; }
  double tf_at(const VectorXd& x) const { return layout_.tf() >= 0 ? x[layout_.tf()] : tf_fixed_; }
  /// The dynamics f(x, u, p, t) at point `pt` of an unscaled NLP point (zero controls
  /// at points without controls).
  Vec<double, nx> dynamics_at(const VectorXd& x, int pt) const {
    Vec<double, nx> xs, xdot;
    Vec<double, nu> us = Vec<double, nu>::Zero();
    Vec<double, np> ps;
    for (int k = 0; k < nx; ++k) xs(k) = x[layout_.x(pt) + k];
    if (layout_.u(pt) >= 0)
      for (int k = 0; k < nu; ++k) us(k) = x[layout_.u(pt) + k];
    for (int k = 0; k < np; ++k) ps(k) = x[layout_.p() + k];
    const double t0 = t0_at(x), tf = tf_at(x);
    problem_.template dynamics<double>(xs, us, ps, t0 + structure_.points[pt].tau * (tf - t0), xdot);
    return xdot;
  }

 private:
  using Jet = ad::Dual<double, W>;
  using JetB = ad::Dual<double, Wb>;
  using Jet2B = ad::SymDual2<Wb>;

  /// The first of Widths() (a list of compile-time widths, widest last) >= needed.
  template <auto Widths>
  static constexpr int width_for(int needed) {
    const auto [w, n] = Widths();
    for (int i = 0; i < n; ++i)
      if (w[i] >= needed) return w[i];
    return W;
  }
  /// f(std::integral_constant<int, w>) for the width w == width of Widths() (node_widths() or
  /// taped_widths()).
  template <auto Widths, int I = 0, class F>
  static void with_width(int width, F&& f) {
    constexpr auto widths = Widths();
    if constexpr (I < widths.second) {
      constexpr int w = widths.first[I];
      if (w == width || I + 1 == widths.second) f(std::integral_constant<int, w>{});
      else with_width<Widths, I + 1>(width, std::forward<F>(f));
    }
  }

  /// phi += m * y (one pass, no temporary).
  template <int Q>
  static void add_scaled(ad::SymDual2<Q>& phi, double m, const ad::SymDual2<Q>& y) {
    phi.val += m * y.val;
    for (int i = 0; i < Q; ++i) phi.grad[i] += m * y.grad[i];
    for (int k = 0; k < ad::SymDual2<Q>::packed; ++k) phi.hess[k] += m * y.hess[k];
  }

  /// Node Jacobian blocks with Dual<double, Pw>: input a seeded along its colour (a constant
  /// when it has none); block entry (o, a) is out[o].v[colour(a)], which the scatter map reads
  /// from local[o * Pw + colour(a)].
  template <int Pw>
  void jacobian_nodes(const double* x, double* values) const {
    if constexpr (batches_nodes) {
      jacobian_nodes_batched<Pw>(x, values);
    } else {
      NodeVars<ad::Dual<double, Pw>> vars;
      for (int ci = 0; ci < collocation_count(); ++ci) jacobian_node<Pw>(x, ci, vars, values);
    }
  }
  /// The Jacobian block of node ci alone (vars: scratch kept across the nodes of a call).
  template <int Pw>
  void jacobian_node(const double* x, int ci, NodeVars<ad::Dual<double, Pw>>& vars,
                     double* values) const {
    using J = ad::Dual<double, Pw>;
    std::array<J, nout> out;
    std::array<double, nout * Pw> local;
    load_node_vars(x, ci, vars, [this](double v, int a) {
      return jac_colour_[a] >= 0 ? J(v, jac_colour_[a]) : J(v);
    });
    node_constraints_loaded<J>(tau_[ci], out.data(), vars);
    for (int o = 0; o < nout; ++o)
      for (int c = 0; c < Pw; ++c) local[o * Pw + c] = out[o].v[c];
    jac_nodes_.assign(ci, local.data(), values);
  }

  /// Node Jacobian blocks four nodes per pass with Dual<Pack4, Pw> (P::batch_nodes, see
  /// docs/math/node-batching.md): lane l of batch b holds node jac_batches_[b][l] (see
  /// plan_jacobian_batches). The tangent seeds are the same at every node, so they are written
  /// once per call and each batch loads values only. A batch of four nodes with one shared
  /// scatter map is scattered four lanes at a time (ScatterMap::assign4), any other lane by
  /// lane (stride 4); a partial batch repeats its last node in the unused lanes. A batch whose
  /// nodes take different branches of the model (ad::DivergentLanes) is evaluated node by node.
  template <int Pw>
  void jacobian_nodes_batched(const double* x, double* values) const {
    using J = ad::Dual<ad::Pack4, Pw>;
    constexpr int lanes = 4;
    std::array<J, nout> out;
    alignas(32) std::array<double, nout * Pw * lanes> local;
    NodeVars<J> vars;
    for_each_node_input(vars, [this](int a, J& z) {
      z = jac_colour_[a] >= 0 ? J(ad::Pack4(0.0), jac_colour_[a]) : J(ad::Pack4(0.0));
    });
    if constexpr (nt == 0) {
      vars.t0 = J(t0_fixed_);
      vars.tf = J(tf_fixed_);
    }
    for (const std::array<int, lanes>& batch : jac_batches_) {
      // Unused lanes (-1) repeat the last used node.
      int used = lanes;
      while (batch[static_cast<std::size_t>(used - 1)] < 0) --used;
      const auto node = [&](int l) {
        return batch[static_cast<std::size_t>(std::min(l, used - 1))];
      };
      for_each_node_input(vars, [&](int a, J& z) {
        for (int l = 0; l < lanes; ++l) z.a.set(l, node_input(x, node(l), a));
      });
      const ad::Pack4 tau(tau_[node(0)], tau_[node(1)], tau_[node(2)], tau_[node(3)]);
      try {
        node_constraints_loaded<J>(tau, out.data(), vars);
      } catch (const ad::DivergentLanes&) {
        NodeVars<ad::Dual<double, Pw>> one;
        for (int l = 0; l < used; ++l) jacobian_node<Pw>(x, node(l), one, values);
        continue;
      }
      for (int o = 0; o < nout; ++o)
        for (int c = 0; c < Pw; ++c) ad::store(out[o].v[c], &local[(o * Pw + c) * lanes]);
      if (used == lanes && jac_nodes_.assign4(batch, local.data(), values)) continue;
      for (int l = 0; l < used; ++l)
        jac_nodes_.template assign<lanes>(node(l), local.data() + l, values);
    }
  }

  /// The batches of jacobian_nodes_batched. When no Jacobian entry is written by two nodes
  /// (ScatterMap::terms_independent: no free times or parameters shared by the nodes), nodes
  /// are grouped by their scatter map: four nodes sharing one map (a uniform mesh's interior
  /// nodes of one kind: Hermite-Simpson's nodes or midpoints, Radau's nodes at one position
  /// in their interval) form a batch, in order of appearance; the rest, and every node when
  /// entries are shared (the order of the first writes then matters), in consecutive groups.
  void plan_jacobian_batches() {
    jac_batches_.clear();
    const int count = collocation_count();
    std::vector<int> rest;
    if (jac_nodes_.terms_independent()) {
      std::vector<std::vector<int>> pending(static_cast<std::size_t>(count));
      for (int ci = 0; ci < count; ++ci) {
        std::vector<int>& group = pending[static_cast<std::size_t>(jac_nodes_.data_term(ci))];
        group.push_back(ci);
        if (group.size() == 4) {
          jac_batches_.push_back({group[0], group[1], group[2], group[3]});
          group.clear();
        }
      }
      for (int ci = 0; ci < count; ++ci) {  // leftovers, in node order
        const auto& group = pending[static_cast<std::size_t>(jac_nodes_.data_term(ci))];
        if (std::find(group.begin(), group.end(), ci) != group.end()) rest.push_back(ci);
      }
    } else {
      for (int ci = 0; ci < count; ++ci) rest.push_back(ci);
    }
    for (std::size_t i = 0; i < rest.size(); i += 4) {
      std::array<int, 4> batch{-1, -1, -1, -1};
      for (std::size_t l = 0; l < 4 && i + l < rest.size(); ++l) batch[l] = rest[i + l];
      jac_batches_.push_back(batch);
    }
  }

  /// Stores the entries of every batch of four nodes sharing one scatter map interleaved
  /// (entry j of lane l at 4 j + l of the batch's run; ScatterMap::interleaved_first_write_order),
  /// the runs first, in batch order, then the other nodes' ranges in batch order, then the rest
  /// as before. A batch's values are then stored as they come out of Dual<Pack4, P>, one
  /// whole vector per entry with no transposes, and the batches write the Jacobian in one
  /// sequential pass (docs/math/node-batching.md, "Interleaved storage"). Only when no entry
  /// is written by two nodes (the batches are then planned by map).
  void interleave_jacobian_batches() {
    if (!jac_nodes_.terms_independent()) return;
    const auto nnz = static_cast<std::size_t>(jacobian_.nonzeros());
    std::vector<Index> order;  // order[new index] = current index
    order.reserve(nnz);
    std::vector<const std::array<int, 4>*> others;
    int interleaved = 0;
    for (const std::array<int, 4>& batch : jac_batches_) {
      if (batch[3] >= 0 && jac_nodes_.interleaved_first_write_order(batch, order))
        interleaved += 4;
      else
        others.push_back(&batch);
    }
    if (interleaved == 0) return;
    jac_interleaved_nodes_ = interleaved;
    for (const std::array<int, 4>* batch : others)
      for (int node : *batch)
        if (node >= 0) jac_nodes_.first_write_order(node, order);
    std::vector<unsigned char> placed(nnz, 0);
    for (Index k : order) placed[static_cast<std::size_t>(k)] = 1;
    for (std::size_t k = 0; k < nnz; ++k)  // the boundary block and the constant tail
      if (!placed[k]) order.push_back(static_cast<Index>(k));
    const std::vector<Index> position = sparse::positions_of(order);
    // The tail (entries no block writes) keeps its place.
    TIDE_ASSERT(jac_constant_tail_ == jacobian_.nonzeros() ||
                position[static_cast<std::size_t>(jac_constant_tail_)] == jac_constant_tail_);
    std::vector<double> constant(nnz);
    for (std::size_t i = 0; i < nnz; ++i)
      constant[i] = jacobian_constant_[static_cast<std::size_t>(order[i])];
    jacobian_.reorder(position);
    jacobian_constant_ = std::move(constant);
    jac_nodes_.remap_targets(position);
    jac_boundary_.remap_targets(position);
  }

  /// Node Lagrangian Hessian blocks with SymDual2<Q>: only the inputs with a slot (those in a
  /// nonzero second derivative) are seeded, the others are constants; the scatter map reads
  /// the packed triangle of phi directly.
  template <int Q>
  void hessian_nodes(const double* x, double sigma_u, std::span<const double> lambda,
                     double* values) const {
    using H = ad::SymDual2<Q>;
    std::array<H, nout> out;
    std::array<double, nout> mu;
    NodeVars<H> vars;
    for (int ci = 0; ci < collocation_count(); ++ci) {
      node_multipliers(ci, lambda, mu);
      load_node_vars(x, ci, vars, [this](double v, int a) {
        return hess_slot_[a] >= 0 ? H(v, hess_slot_[a]) : H(v);
      });
      node_constraints_loaded<H>(tau_[ci], out.data(), vars);
      H phi(0.0);
      for (int o = 0; o < nout; ++o)
        if (mu[o] != 0) add_scaled(phi, mu[o], out[o]);
      if constexpr (has_running_cost) {
        if (sigma_u != 0) add_scaled(phi, sigma_u * weights_[ci], node_cost_loaded<H>(tau_[ci], vars));
      }
      hess_nodes_.assign(ci, phi.hess.data(), values);
    }
  }

  /// Multipliers of node ci's outputs in the unscaled Lagrangian.
  void node_multipliers(int ci, std::span<const double> lambda, std::array<double, nout>& mu) const {
    for (int o = 0; o < nout; ++o) mu[o] = 0;
    for (Index k = node_defect_offset_[ci]; k < node_defect_offset_[ci + 1]; ++k) {
      const auto [e, b] = node_defects_[k];
      for (int c = 0; c < nx; ++c) mu[c] += b * lambda[e * nx + c] / row_scale_[e * nx + c];
    }
    for (int j = 0; j < nc; ++j) mu[nx + j] = lambda[path_row(ci, j)] / row_scale_[path_row(ci, j)];
  }

  /// Node Lagrangian Hessian blocks by forward-over-reverse (ad/tape.hpp): the node Lagrangian
  /// is recorded with Taped<Q> (an input with a slot carries the tangent e_k of its star colour
  /// k, the others are constants), one reverse sweep gives its gradient with the tangents
  /// (H S)(slot, k), and the scatter map reads each entry where the star colouring puts it.
  /// The tape is per thread (evaluations stay const and thread-safe) and keeps its capacity
  /// between nodes and calls.
  template <int Q>
  void hessian_nodes_taped(const double* x, double sigma_u, std::span<const double> lambda,
                           double* values) const {
    using R = ad::Taped<Q>;
    thread_local ad::Tape<Q> tape;
    std::array<R, nout> out;
    std::array<double, nout> mu;
    std::array<double, W * Q> local{};
    std::array<typename ad::Tape<Q>::Seed, nout + 1> seed;
    NodeVars<R> vars;
    for (int ci = 0; ci < collocation_count(); ++ci) {
      node_multipliers(ci, lambda, mu);
      tape.start(W);
      load_node_vars(x, ci, vars, [this](double v, int a) {
        return hess_slot_[a] >= 0
                   ? tape.input(ad::Dual<double, Q>(v, hess_star_colour_[a]), hess_slot_[a])
                   : R(v);
      });
      node_constraints_loaded<R>(tau_[ci], out.data(), vars);
      // The node Lagrangian as adjoint seeds (its sum is not recorded).
      int seeds = 0;
      for (int o = 0; o < nout; ++o)
        if (mu[o] != 0 && out[o].id >= 0) seed[seeds++] = {out[o].id, mu[o] * out[o].scale};
      if constexpr (has_running_cost) {
        if (sigma_u != 0) {
          const R cost = node_cost_loaded<R>(tau_[ci], vars);
          if (cost.id >= 0) seed[seeds++] = {cost.id, sigma_u * weights_[ci] * cost.scale};
        }
      }
      if (seeds > 0) {
        tape.reverse(std::span<const typename ad::Tape<Q>::Seed>(seed.data(), seeds));
        for (int a = 0; a < hess_inputs_; ++a) {
          const auto& row = tape.adjoint(a).v;
          for (int c = 0; c < Q; ++c) local[a * Q + c] = row[c];
        }
      } else {
        local.fill(0.0);
      }
      hess_nodes_.assign(ci, local.data(), values);
    }
  }

  // ---- the user's functions as node and boundary terms ----------------------
  // Node term variables: z = [x (nx), u (nu), p (np), t0, tf (nt = 2 only)].
  template <class T>
  void split_node(const T* z, Vec<T, nx>& x, Vec<T, nu>& u, Vec<T, np>& p, T& t0, T& tf) const {
    for (int k = 0; k < nx; ++k) x(k) = z[k];
    for (int k = 0; k < nu; ++k) u(k) = z[nx + k];
    for (int k = 0; k < np; ++k) p(k) = z[nx + nu + k];
    if constexpr (nt == 2) {
      t0 = z[nx + nu + np];
      tf = z[nx + nu + np + 1];
    } else {
      t0 = T(t0_fixed_);
      tf = T(tf_fixed_);
    }
  }

  /// The user's arguments and results at one node, kept across the nodes of one evaluation
  /// (a Dual default-constructs to zero: building them once per call, not once per node,
  /// saves that fill; every entry is overwritten at each node).
  template <class T>
  struct NodeVars {
    Vec<T, nx> x, xdot;
    Vec<T, nu> u;
    Vec<T, np> p;
    Vec<T, nc> c;
    T t0, tf;
  };

  /// out = [(tf - t0) f (nx), path c (nc)].
  template <class T>
  void node_constraints(const T* z, double tau, T* out) const {
    NodeVars<T> v;
    node_constraints(z, tau, out, v);
  }
  template <class T>
  void node_constraints(const T* z, double tau, T* out, NodeVars<T>& v) const {
    split_node(z, v.x, v.u, v.p, v.t0, v.tf);
    node_constraints_loaded(tau, out, v);
  }
  /// Input a of node ci's term z_i: its variable's value, or the fixed t0 / tf.
  double node_input(const double* x, int ci, int a) const {
    const Index j = node_globals_[ci][a];
    return j >= 0 ? x[j] : (a == W - 1 ? tf_fixed_ : t0_fixed_);
  }
  /// f(a, input a of v) for every input a of a node term (the times only when free).
  template <class T, class F>
  static void for_each_node_input(NodeVars<T>& v, const F& f) {
    for (int k = 0; k < nx; ++k) f(k, v.x(k));
    for (int k = 0; k < nu; ++k) f(nx + k, v.u(k));
    for (int k = 0; k < np; ++k) f(nx + nu + k, v.p(k));
    if constexpr (nt == 2) {
      f(nx + nu + np, v.t0);
      f(W - 1, v.tf);
    }
  }
  /// Node ci's inputs straight into v: input a is seed(value, a) (no z array in between).
  template <class T, class Seed>
  void load_node_vars(const double* x, int ci, NodeVars<T>& v, const Seed& seed) const {
    const auto& g = node_globals_[ci];
    auto at = [&](int a) { return g[a] >= 0 ? x[g[a]] : (a == W - 1 ? tf_fixed_ : t0_fixed_); };
    for (int k = 0; k < nx; ++k) v.x(k) = seed(at(k), k);
    for (int k = 0; k < nu; ++k) v.u(k) = seed(at(nx + k), nx + k);
    for (int k = 0; k < np; ++k) v.p(k) = seed(at(nx + nu + k), nx + nu + k);
    if constexpr (nt == 2) {
      v.t0 = seed(at(nx + nu + np), nx + nu + np);
      v.tf = seed(at(W - 1), W - 1);
    } else {
      v.t0 = T(t0_fixed_);
      v.tf = T(tf_fixed_);
    }
  }
  /// node_constraints with v's inputs already loaded (tau: a double, or a Pack4 of four
  /// nodes' collocation points).
  template <class T, class Tau = double>
  void node_constraints_loaded(const Tau& tau, T* out, NodeVars<T>& v) const {
    const T dt = v.tf - v.t0;
    const T t = v.t0 + tau * dt;
    problem_.template dynamics<T>(v.x, v.u, v.p, t, v.xdot);
    for (int k = 0; k < nx; ++k) out[k] = dt * v.xdot(k);
    if constexpr (nc > 0) {
      problem_.template path<T>(v.x, v.u, v.p, t, v.c);
      for (int j = 0; j < nc; ++j) out[nx + j] = v.c(j);
    }
  }

  /// node_cost with v's inputs already loaded.
  template <class T>
  T node_cost_loaded(double tau, const NodeVars<T>& v) const {
    const T dt = v.tf - v.t0;
    return dt * problem_.template running_cost<T>(v.x, v.u, v.p, v.t0 + tau * dt);
  }

  /// (tf - t0) L(x, u, p, t).
  template <class T>
  T node_cost(const T* z, double tau) const {
    Vec<T, nx> x;
    Vec<T, nu> u;
    Vec<T, np> p;
    T t0, tf;
    split_node(z, x, u, p, t0, tf);
    const T dt = tf - t0;
    return dt * problem_.template running_cost<T>(x, u, p, t0 + tau * dt);
  }

  // Boundary term variables: zb = [x0 (nx), xf (nx), p (np), t0, tf (nt = 2 only)].
  template <class T>
  void split_boundary(const T* z, Vec<T, nx>& x0, Vec<T, nx>& xf, Vec<T, np>& p, T& t0,
                      T& tf) const {
    for (int k = 0; k < nx; ++k) {
      x0(k) = z[k];
      xf(k) = z[nx + k];
    }
    for (int k = 0; k < np; ++k) p(k) = z[2 * nx + k];
    if constexpr (nt == 2) {
      t0 = z[2 * nx + np];
      tf = z[2 * nx + np + 1];
    } else {
      t0 = T(t0_fixed_);
      tf = T(tf_fixed_);
    }
  }
  template <class T>
  T boundary_cost(const T* z) const {
    Vec<T, nx> x0, xf;
    Vec<T, np> p;
    T t0, tf;
    split_boundary(z, x0, xf, p, t0, tf);
    return problem_.template terminal_cost<T>(x0, xf, t0, tf, p);
  }
  template <class T>
  void boundary_constraints(const T* z, T* out) const {
    if constexpr (nb > 0) {
      Vec<T, nx> x0, xf;
      Vec<T, np> p;
      T t0, tf;
      split_boundary(z, x0, xf, p, t0, tf);
      Vec<T, nb> b;
      problem_.template boundary<T>(x0, xf, t0, tf, p, b);
      for (int j = 0; j < nb; ++j) out[j] = b(j);
    }
  }

  // ---- loading local variables from the global point --------------------------
  static double seed(double v, int, double*) { return v; }
  template <int N>
  static ad::Dual<double, N> seed(double v, int i, ad::Dual<double, N>*) {
    return ad::Dual<double, N>(v, i);
  }
  template <int N>
  static ad::Dual2<N> seed(double v, int i, ad::Dual2<N>*) {
    return ad::Dual2<N>(ad::Dual<double, N>(v, i), i);
  }
  template <int N>
  static ad::SymDual2<N> seed(double v, int i, ad::SymDual2<N>*) {
    return ad::SymDual2<N>(v, i);
  }
  template <int N>
  static ad::SparsityScalar<N> seed(double v, int i, ad::SparsityScalar<N>*) {
    return ad::SparsityScalar<N>::variable(v, i);
  }

  template <class T>
  void load_node(const double* x, int ci, T* z) const {
    const auto& g = node_globals_[ci];
    for (int a = 0; a < W; ++a) {
      const double v = g[a] >= 0 ? x[g[a]] : (a == W - 1 ? tf_fixed_ : t0_fixed_);
      z[a] = seed(v, a, static_cast<T*>(nullptr));
    }
  }
  template <class T>
  void load_boundary(const double* x, T* z) const {
    for (int a = 0; a < Wb; ++a) {
      const Index g = boundary_globals_[a];
      const double v = g >= 0 ? x[g] : (a == Wb - 1 ? tf_fixed_ : t0_fixed_);
      z[a] = seed(v, a, static_cast<T*>(nullptr));
    }
  }

  const double* unscale(std::span<const double> xs) {
    for (Index j = 0; j < variables(); ++j) scratch_x_[j] = xs[j] * var_scale_[j];
    return scratch_x_.data();
  }

  // ---- setup ------------------------------------------------------------------
  void validate_bounds_and_scales() {
    auto check_pair = [](double lo, double hi, const char* what, int i) {
      TIDE_CHECK(!std::isnan(lo) && !std::isnan(hi), BoundsError,
                 "bounds: " << what << "[" << i << "] has a NaN bound (lower " << lo << ", upper "
                            << hi << ")");
      TIDE_CHECK(lo <= hi, BoundsError,
                 "bounds: " << what << "[" << i << "] has lower bound " << lo
                            << " above its upper bound " << hi << "; expected lower <= upper");
    };
    auto check_vec = [&](const auto& lo, const auto& hi, const char* what) {
      for (int i = 0; i < lo.size(); ++i) check_pair(lo(i), hi(i), what, i);
    };
    check_vec(bounds_.x_lower, bounds_.x_upper, "state x");
    check_vec(bounds_.x0_lower, bounds_.x0_upper, "initial state x0");
    check_vec(bounds_.xf_lower, bounds_.xf_upper, "final state xf");
    check_vec(bounds_.u_lower, bounds_.u_upper, "control u");
    check_vec(bounds_.p_lower, bounds_.p_upper, "parameter p");
    check_vec(bounds_.path_lower, bounds_.path_upper, "path constraint");
    check_vec(bounds_.boundary_lower, bounds_.boundary_upper, "boundary constraint");
    check_pair(bounds_.t0_lower, bounds_.t0_upper, "initial time t0", 0);
    check_pair(bounds_.tf_lower, bounds_.tf_upper, "final time tf", 0);
    for (int k = 0; k < nx; ++k) {
      TIDE_CHECK(std::max(bounds_.x_lower(k), bounds_.x0_lower(k)) <=
                     std::min(bounds_.x_upper(k), bounds_.x0_upper(k)),
                 BoundsError,
                 "bounds: initial state x0[" << k << "] bounds [" << bounds_.x0_lower(k) << ", "
                                             << bounds_.x0_upper(k)
                                             << "] do not intersect the state bounds ["
                                             << bounds_.x_lower(k) << ", " << bounds_.x_upper(k) << "]");
      TIDE_CHECK(std::max(bounds_.x_lower(k), bounds_.xf_lower(k)) <=
                     std::min(bounds_.x_upper(k), bounds_.xf_upper(k)),
                 BoundsError,
                 "bounds: final state xf[" << k << "] bounds [" << bounds_.xf_lower(k) << ", "
                                           << bounds_.xf_upper(k)
                                           << "] do not intersect the state bounds ["
                                           << bounds_.x_lower(k) << ", " << bounds_.x_upper(k) << "]");
    }
    if constexpr (nt == 0) {
      TIDE_CHECK(!bounds_.initial_time_free() && !bounds_.final_time_free(), BoundsError,
                 "bounds: the problem declares fixed_horizon = true but t0 in ["
                     << bounds_.t0_lower << ", " << bounds_.t0_upper << "], tf in ["
                     << bounds_.tf_lower << ", " << bounds_.tf_upper
                     << "] are not both fixed; remove fixed_horizon or fix the times");
    }
    TIDE_CHECK(bounds_.t0_upper < bounds_.tf_lower ||
                   (bounds_.initial_time_free() || bounds_.final_time_free()),
               BoundsError,
               "bounds: fixed horizon t0 = " << bounds_.t0_lower << ", tf = " << bounds_.tf_lower
                                             << "; expected t0 < tf");
    t0_fixed_ = bounds_.t0_lower;
    tf_fixed_ = bounds_.tf_lower;
    auto check_scale = [](double s, const char* what, int i) {
      TIDE_CHECK(std::isfinite(s) && s > 0, BoundsError,
                 "scales: " << what << "[" << i << "] = " << s << "; expected a positive finite scale");
    };
    for (int k = 0; k < nx; ++k) check_scale(scales_.x(k), "state", k);
    for (int k = 0; k < nu; ++k) check_scale(scales_.u(k), "control", k);
    for (int k = 0; k < np; ++k) check_scale(scales_.p(k), "parameter", k);
    for (int k = 0; k < nc; ++k) check_scale(scales_.path(k), "path constraint", k);
    for (int k = 0; k < nb; ++k) check_scale(scales_.boundary(k), "boundary constraint", k);
    check_scale(scales_.time, "time", 0);
    check_scale(scales_.objective, "objective", 0);
  }

  void build_index_maps() {
    for (int pt = 0; pt < layout_.points(); ++pt) {
      if (!structure_.points[pt].has_control) continue;
      colloc_.push_back(pt);
      tau_.push_back(structure_.points[pt].tau);
      weights_.push_back(structure_.quadrature_weights[pt]);
      std::array<Index, W> g{};
      for (int k = 0; k < nx; ++k) g[k] = layout_.x(pt) + k;
      for (int k = 0; k < nu; ++k) g[nx + k] = layout_.u(pt) + k;
      for (int k = 0; k < np; ++k) g[nx + nu + k] = layout_.p() + k;
      if constexpr (nt == 2) {
        g[nx + nu + np] = layout_.t0();
        g[nx + nu + np + 1] = layout_.tf();
      }
      node_globals_.push_back(g);
    }
    for (int k = 0; k < nx; ++k) {
      boundary_globals_[k] = layout_.x(0) + k;
      boundary_globals_[nx + k] = layout_.x(layout_.points() - 1) + k;
    }
    for (int k = 0; k < np; ++k) boundary_globals_[2 * nx + k] = layout_.p() + k;
    if constexpr (nt == 2) {
      boundary_globals_[2 * nx + np] = layout_.t0();
      boundary_globals_[2 * nx + np + 1] = layout_.tf();
    }
    // Which defects each collocation node's dynamics enter, with which coefficient.
    std::vector<int> ci_of_point(static_cast<std::size_t>(layout_.points()), -1);
    for (int ci = 0; ci < collocation_count(); ++ci) ci_of_point[colloc_[ci]] = ci;
    std::vector<std::vector<std::pair<int, double>>> per_node(colloc_.size());
    for (std::size_t e = 0; e < structure_.defects.size(); ++e)
      for (auto [pt, b] : structure_.defects[e].nodes) {
        TIDE_ASSERT(ci_of_point[pt] >= 0);
        per_node[ci_of_point[pt]].emplace_back(static_cast<int>(e), b);
      }
    // The state terms of the defects, flat (constraint_values reads them in one stream).
    defect_state_begin_.assign(1, 0);
    for (const auto& defect : structure_.defects) {
      for (auto [pt, a] : defect.states) {
        defect_state_x_.push_back(layout_.x(pt));
        defect_state_coef_.push_back(a);
      }
      defect_state_begin_.push_back(static_cast<Index>(defect_state_x_.size()));
    }
    node_defect_offset_.push_back(0);
    for (auto& list : per_node) {
      node_defects_.insert(node_defects_.end(), list.begin(), list.end());
      node_defect_offset_.push_back(static_cast<Index>(node_defects_.size()));
    }
    const Index n_defect_rows = static_cast<Index>(structure_.defects.size()) * nx;
    path_base_ = n_defect_rows;
    boundary_base_ = path_base_ + collocation_count() * nc;
    m_ = boundary_base_ + nb;
  }

  void build_scales() {
    const Index n = layout_.variables();
    var_scale_.assign(static_cast<std::size_t>(n), 1.0);
    x_lower_.assign(static_cast<std::size_t>(n), -ocp::infinity);
    x_upper_.assign(static_cast<std::size_t>(n), ocp::infinity);
    const int last = layout_.points() - 1;
    for (int pt = 0; pt < layout_.points(); ++pt) {
      for (int k = 0; k < nx; ++k) {
        const Index j = layout_.x(pt) + k;
        var_scale_[j] = scales_.x(k);
        double lo = bounds_.x_lower(k), hi = bounds_.x_upper(k);
        if (pt == 0) lo = std::max(lo, bounds_.x0_lower(k)), hi = std::min(hi, bounds_.x0_upper(k));
        if (pt == last)
          lo = std::max(lo, bounds_.xf_lower(k)), hi = std::min(hi, bounds_.xf_upper(k));
        x_lower_[j] = lo;
        x_upper_[j] = hi;
      }
      if (layout_.u(pt) >= 0)
        for (int k = 0; k < nu; ++k) {
          const Index j = layout_.u(pt) + k;
          var_scale_[j] = scales_.u(k);
          x_lower_[j] = bounds_.u_lower(k);
          x_upper_[j] = bounds_.u_upper(k);
        }
    }
    for (int k = 0; k < np; ++k) {
      var_scale_[layout_.p() + k] = scales_.p(k);
      x_lower_[layout_.p() + k] = bounds_.p_lower(k);
      x_upper_[layout_.p() + k] = bounds_.p_upper(k);
    }
    if (layout_.t0() >= 0) {
      var_scale_[layout_.t0()] = scales_.time;
      x_lower_[layout_.t0()] = bounds_.t0_lower;
      x_upper_[layout_.t0()] = bounds_.t0_upper;
    }
    if (layout_.tf() >= 0) {
      var_scale_[layout_.tf()] = scales_.time;
      x_lower_[layout_.tf()] = bounds_.tf_lower;
      x_upper_[layout_.tf()] = bounds_.tf_upper;
    }
    row_scale_.assign(static_cast<std::size_t>(m_), 1.0);
    g_lower_.assign(static_cast<std::size_t>(m_), 0.0);
    g_upper_.assign(static_cast<std::size_t>(m_), 0.0);
    for (std::size_t e = 0; e < structure_.defects.size(); ++e)
      for (int k = 0; k < nx; ++k) row_scale_[e * nx + k] = scales_.x(k);
    for (int ci = 0; ci < collocation_count(); ++ci)
      for (int j = 0; j < nc; ++j) {
        row_scale_[path_row(ci, j)] = scales_.path(j);
        g_lower_[path_row(ci, j)] = bounds_.path_lower(j);
        g_upper_[path_row(ci, j)] = bounds_.path_upper(j);
      }
    for (int j = 0; j < nb; ++j) {
      row_scale_[boundary_row(j)] = scales_.boundary(j);
      g_lower_[boundary_row(j)] = bounds_.boundary_lower(j);
      g_upper_[boundary_row(j)] = bounds_.boundary_upper(j);
    }
  }

  void make_initial_point(const ocp::Guess& guess) {
    TIDE_CHECK(static_cast<bool>(guess.trajectory), SizeError,
               "guess: no trajectory function; use Guess::linear, Guess::from_function or a solution");
    TIDE_CHECK(guess.p.size() == np, SizeError,
               "guess: parameter vector has " << guess.p.size() << " entries; expected np = " << np);
    TIDE_CHECK(std::isfinite(guess.t0) && std::isfinite(guess.tf) && guess.tf > guess.t0,
               BoundsError,
               "guess: times t0 = " << guess.t0 << ", tf = " << guess.tf
                                    << "; expected finite times with tf > t0");
    const double t0 = bounds_.initial_time_free() ? guess.t0 : t0_fixed_;
    const double tf = bounds_.final_time_free() ? guess.tf : tf_fixed_;
    TIDE_CHECK(tf > t0, BoundsError,
               "guess: horizon from t0 = " << t0 << " to tf = " << tf << "; expected tf > t0");
    initial_.assign(static_cast<std::size_t>(layout_.variables()), 0.0);
    VectorXd xg(nx), ug(nu);
    for (int pt = 0; pt < layout_.points(); ++pt) {
      const double tg = guess.t0 + structure_.points[pt].tau * (guess.tf - guess.t0);
      xg.setZero();
      ug.setZero();
      guess.trajectory(tg, xg, ug);
      TIDE_CHECK(xg.size() == nx, SizeError,
                 "guess: state at t = " << tg << " has " << xg.size() << " entries; expected nx = " << nx);
      TIDE_CHECK(ug.size() == nu, SizeError,
                 "guess: control at t = " << tg << " has " << ug.size() << " entries; expected nu = " << nu);
      for (int k = 0; k < nx; ++k) initial_[layout_.x(pt) + k] = xg(k);
      if (layout_.u(pt) >= 0)
        for (int k = 0; k < nu; ++k) initial_[layout_.u(pt) + k] = ug(k);
    }
    for (int k = 0; k < np; ++k) initial_[layout_.p() + k] = guess.p(k);
    if (layout_.t0() >= 0) initial_[layout_.t0()] = t0;
    if (layout_.tf() >= 0) initial_[layout_.tf()] = tf;
    for (Index j = 0; j < layout_.variables(); ++j)
      TIDE_CHECK(std::isfinite(initial_[j]), NonFiniteError,
                 "guess: variable " << j << " is " << initial_[j] << "; expected a finite value");
  }

  void check_finite_at_guess() const {
    const double* x = initial_.data();
    std::array<double, W> z;
    std::array<double, nout> out;
    for (int ci = 0; ci < collocation_count(); ++ci) {
      load_node(x, ci, z.data());
      node_constraints<double>(z.data(), tau_[ci], out.data());
      for (int o = 0; o < nout; ++o)
        TIDE_CHECK(std::isfinite(out[o]), NonFiniteError,
                   (o < nx ? "dynamics" : "path") << " returned " << out[o] << " in component "
                       << (o < nx ? o : o - nx) << " at node " << ci << " (t = "
                       << t0_fixed_ + tau_[ci] * (tf_fixed_ - t0_fixed_)
                       << " for a fixed horizon) of the initial guess; expected a finite value");
      if constexpr (has_running_cost) {
        const double c = node_cost<double>(z.data(), tau_[ci]);
        TIDE_CHECK(std::isfinite(c), NonFiniteError,
                   "running_cost returned " << c << " at node " << ci
                                            << " of the initial guess; expected a finite value");
      }
    }
    std::array<double, Wb> zb;
    load_boundary(x, zb.data());
    if constexpr (nb > 0) {
      std::array<double, nb> b;
      boundary_constraints<double>(zb.data(), b.data());
      for (int j = 0; j < nb; ++j)
        TIDE_CHECK(std::isfinite(b[j]), NonFiniteError,
                   "boundary returned " << b[j] << " in component " << j
                                        << " at the initial guess; expected a finite value");
    }
    if constexpr (has_terminal_cost) {
      const double c = boundary_cost<double>(zb.data());
      TIDE_CHECK(std::isfinite(c), NonFiniteError,
                 "terminal_cost returned " << c << " at the initial guess; expected a finite value");
    }
  }

  /// Structural patterns of the node and boundary terms, found with the
  /// sparsity scalar at every node of the guess and at random points inside
  /// the bounds (so that value-dependent branches are covered), then the
  /// global patterns and scatter maps.
  void build_patterns() {
    using S = ad::SparsityScalar<W>;
    using SB = ad::SparsityScalar<Wb>;
    std::array<std::bitset<W>, nout> jac_local{};
    std::bitset<W> cost_local;
    std::array<std::bitset<W>, W> hess_local{};
    std::array<std::bitset<Wb>, (nb > 0 ? nb : 1)> bjac_local{};
    std::bitset<Wb> bcost_local;
    std::array<std::bitset<Wb>, Wb> bhess_local{};

    std::mt19937_64 rng(20261213);
    std::vector<double> sample(initial_);
    auto record_nodes = [&](const double* x) {
      std::array<S, W> z;
      std::array<S, nout> out;
      for (int ci = 0; ci < collocation_count(); ++ci) {
        load_node(x, ci, z.data());
        node_constraints<S>(z.data(), tau_[ci], out.data());
        for (int o = 0; o < nout; ++o) {
          jac_local[o] |= out[o].deps();
          for (int a = 0; a < W; ++a)
            for (int b = 0; b < W; ++b)
              if (out[o].hessian_pair(a, b)) hess_local[a][b] = true;
        }
        if constexpr (has_running_cost) {
          const S c = node_cost<S>(z.data(), tau_[ci]);
          cost_local |= c.deps();
          for (int a = 0; a < W; ++a)
            for (int b = 0; b < W; ++b)
              if (c.hessian_pair(a, b)) hess_local[a][b] = true;
        }
      }
      std::array<SB, Wb> zb;
      load_boundary(x, zb.data());
      if constexpr (nb > 0) {
        std::array<SB, nb> b;
        boundary_constraints<SB>(zb.data(), b.data());
        for (int j = 0; j < nb; ++j) {
          bjac_local[j] |= b[j].deps();
          for (int a = 0; a < Wb; ++a)
            for (int c = 0; c < Wb; ++c)
              if (b[j].hessian_pair(a, c)) bhess_local[a][c] = true;
        }
      }
      if constexpr (has_terminal_cost) {
        const SB c = boundary_cost<SB>(zb.data());
        bcost_local |= c.deps();
        for (int a = 0; a < Wb; ++a)
          for (int b = 0; b < Wb; ++b)
            if (c.hessian_pair(a, b)) bhess_local[a][b] = true;
      }
    };
    record_nodes(initial_.data());
    for (int trial = 0; trial < 2; ++trial) {
      for (Index j = 0; j < layout_.variables(); ++j) {
        const double lo = x_lower_[j], hi = x_upper_[j];
        std::uniform_real_distribution<double> u01(0.0, 1.0);
        const double r = u01(rng);
        if (std::isfinite(lo) && std::isfinite(hi)) sample[j] = lo + r * (hi - lo);
        else sample[j] = initial_[j] + (2 * r - 1) * var_scale_[j];
      }
      // A model may reject points far from the guess (throw); such a sample adds
      // nothing, the guess has been recorded already.
      try {
        record_nodes(sample.data());
      } catch (const std::exception&) {
      }
    }

    // Jacobian: constant defect part + node blocks + boundary block.
    std::vector<std::pair<Index, Index>> entries;
    for (std::size_t e = 0; e < structure_.defects.size(); ++e)
      for (auto [pt, a] : structure_.defects[e].states)
        for (int k = 0; k < nx; ++k)
          if (a != 0) entries.emplace_back(static_cast<Index>(e) * nx + k, layout_.x(pt) + k);
    for (int ci = 0; ci < collocation_count(); ++ci) {
      const auto& g = node_globals_[ci];
      for (int o = 0; o < nout; ++o)
        for (int a = 0; a < W; ++a) {
          if (!jac_local[o][a] || g[a] < 0) continue;
          if (o < nx) {
            for (Index k = node_defect_offset_[ci]; k < node_defect_offset_[ci + 1]; ++k)
              entries.emplace_back(node_defects_[k].first * nx + o, g[a]);
          } else {
            entries.emplace_back(path_row(ci, o - nx), g[a]);
          }
        }
    }
    for (int j = 0; j < nb; ++j)
      for (int a = 0; a < Wb; ++a)
        if (bjac_local[j][a] && boundary_globals_[a] >= 0)
          entries.emplace_back(boundary_row(j), boundary_globals_[a]);
    jacobian_ = sparse::Pattern(m_, layout_.variables(), std::move(entries));

    auto jscale = [&](Index r, Index c) { return var_scale_[c] / row_scale_[r]; };
    jacobian_constant_.assign(static_cast<std::size_t>(jacobian_.nonzeros()), 0.0);
    for (std::size_t e = 0; e < structure_.defects.size(); ++e)
      for (auto [pt, a] : structure_.defects[e].states)
        for (int k = 0; k < nx; ++k) {
          if (a == 0) continue;
          const Index r = static_cast<Index>(e) * nx + k, c = layout_.x(pt) + k;
          jacobian_constant_[jacobian_.find(r, c)] += a * jscale(r, c);
        }
    // Column colouring of the node block over the inputs that some node maps to a variable.
    std::array<bool, W> used{};
    for (int ci = 0; ci < collocation_count(); ++ci)
      for (int a = 0; a < W; ++a)
        if (node_globals_[ci][a] >= 0) used[a] = true;
    {
      std::vector<std::vector<int>> rows(nout);
      for (int o = 0; o < nout; ++o)
        for (int a = 0; a < W; ++a)
          if (jac_local[o][a] && used[a]) rows[o].push_back(a);
      const sparse::ColumnColouring colouring = sparse::colour_columns(rows, W);
      for (int a = 0; a < W; ++a) jac_colour_[a] = colouring.colour[a];
      jac_colours_ = colouring.colours;
      jac_width_ = node_width_for(jac_colours_);
    }
    for (int ci = 0; ci < collocation_count(); ++ci) {
      const auto& g = node_globals_[ci];
      jac_nodes_.begin_term();
      for (int o = 0; o < nout; ++o)
        for (int a = 0; a < W; ++a) {
          if (!jac_local[o][a] || g[a] < 0) continue;
          if (o < nx) {
            for (Index k = node_defect_offset_[ci]; k < node_defect_offset_[ci + 1]; ++k) {
              const Index r = node_defects_[k].first * nx + o;
              jac_nodes_.add(o * jac_width_ + jac_colour_[a], jacobian_.find(r, g[a]),
                             node_defects_[k].second * jscale(r, g[a]));
            }
          } else {
            const Index r = path_row(ci, o - nx);
            jac_nodes_.add(o * jac_width_ + jac_colour_[a], jacobian_.find(r, g[a]),
                           jscale(r, g[a]));
          }
        }
    }
    jac_nodes_.finish();
    jac_boundary_.begin_term();
    for (int j = 0; j < nb; ++j)
      for (int a = 0; a < Wb; ++a)
        if (bjac_local[j][a] && boundary_globals_[a] >= 0) {
          const Index r = boundary_row(j), c = boundary_globals_[a];
          jac_boundary_.add(j * Wb + a, jacobian_.find(r, c), jscale(r, c));
        }
    jac_boundary_.finish();
    {
      std::vector<unsigned char> written(static_cast<std::size_t>(jacobian_.nonzeros()), 0);
      jac_nodes_.split_first_writes(written, jacobian_constant_.data());
      if constexpr (nb > 0) jac_boundary_.split_first_writes(written, jacobian_constant_.data());
      // Store the nonzeros in the order of the first writes (node by node, then the boundary
      // block, then the entries only the constant part has): each node's block then fills one
      // contiguous range, written in sequence (docs/math/assembly.md, "Storage order").
      std::vector<Index> order;  // order[new index] = compressed-row index
      order.reserve(static_cast<std::size_t>(jacobian_.nonzeros()));
      jac_nodes_.first_write_order(order);
      if constexpr (nb > 0) jac_boundary_.first_write_order(order);
      jac_constant_tail_ = static_cast<Index>(order.size());
      for (Index k = 0; k < jacobian_.nonzeros(); ++k)
        if (!written[static_cast<std::size_t>(k)]) order.push_back(k);
      const std::vector<Index> position = sparse::positions_of(order);
      std::vector<double> constant(order.size());
      for (std::size_t i = 0; i < order.size(); ++i)
        constant[i] = jacobian_constant_[static_cast<std::size_t>(order[i])];
      jacobian_.reorder(position);
      jacobian_constant_ = std::move(constant);
      jac_nodes_.remap_targets(position);
      jac_boundary_.remap_targets(position);
    }
    if constexpr (batches_nodes) {
      plan_jacobian_batches();
      interleave_jacobian_batches();
    }

    // Gradient of the objective (dense vector; entries scaled by s_z / s_f).
    for (int ci = 0; ci < collocation_count(); ++ci) {
      grad_nodes_.begin_term();
      const auto& g = node_globals_[ci];
      for (int a = 0; a < W; ++a)
        if (cost_local[a] && g[a] >= 0)
          grad_nodes_.add(a, g[a], weights_[ci] * var_scale_[g[a]] / signed_objective_scale());
    }
    grad_nodes_.finish();
    grad_boundary_.begin_term();
    for (int a = 0; a < Wb; ++a)
      if (bcost_local[a] && boundary_globals_[a] >= 0)
        grad_boundary_.add(a, boundary_globals_[a],
                           var_scale_[boundary_globals_[a]] / signed_objective_scale());
    grad_boundary_.finish();

    // Hessian of the Lagrangian, lower triangle, entries scaled by s_zi s_zj.
    auto symmetric = [](auto& h, int n) {
      for (int a = 0; a < n; ++a)
        for (int b = 0; b < n; ++b)
          if (h[a][b]) h[b][a] = true;
    };
    symmetric(hess_local, W);
    symmetric(bhess_local, Wb);
    std::vector<std::pair<Index, Index>> hentries;
    for (int ci = 0; ci < collocation_count(); ++ci) {
      const auto& g = node_globals_[ci];
      for (int a = 0; a < W; ++a)
        for (int b = 0; b <= a; ++b)
          if (hess_local[a][b] && g[a] >= 0 && g[b] >= 0)
            hentries.emplace_back(std::max(g[a], g[b]), std::min(g[a], g[b]));
    }
    for (int a = 0; a < Wb; ++a)
      for (int b = 0; b <= a; ++b) {
        const Index ga = boundary_globals_[a], gb = boundary_globals_[b];
        if (bhess_local[a][b] && ga >= 0 && gb >= 0)
          hentries.emplace_back(std::max(ga, gb), std::min(ga, gb));
      }
    hessian_ = sparse::Pattern(layout_.variables(), layout_.variables(), std::move(hentries));
    // Hessian slots: the inputs that appear in a nonzero second derivative, in order.
    hess_inputs_ = 0;
    for (int a = 0; a < W; ++a) {
      bool nonlinear = false;
      for (int b = 0; b < W; ++b) nonlinear = nonlinear || (hess_local[a][b] && used[b]);
      hess_slot_[a] = (nonlinear && used[a]) ? hess_inputs_++ : -1;
    }
    hess_width_ = node_width_for(hess_inputs_);
    node_hessian_ = default_node_hessian(hess_inputs_);
    hess_local_ = hess_local;
    // Star colouring of the slots' pattern: the tangents of the forward-over-reverse pass.
    {
      std::vector<std::vector<int>> adjacency(static_cast<std::size_t>(hess_inputs_));
      for (int a = 0; a < W; ++a)
        for (int b = 0; b < W; ++b)
          if (a != b && hess_slot_[a] >= 0 && hess_slot_[b] >= 0 && hess_local[a][b])
            adjacency[static_cast<std::size_t>(hess_slot_[a])].push_back(hess_slot_[b]);
      const sparse::StarColouring star = sparse::colour_star(adjacency);
      hess_colours_ = star.colours;
      hess_taped_width_ = taped_width_for(hess_colours_);
      for (int a = 0; a < W; ++a) hess_star_colour_[a] = -1;
      for (int a = 0; a < W; ++a)
        if (hess_slot_[a] >= 0)
          hess_star_colour_[a] = star.colour[static_cast<std::size_t>(hess_slot_[a])];
      hess_star_source_.assign(static_cast<std::size_t>(W * W), -1);
      for (int a = 0; a < W; ++a)
        for (int b = 0; b <= a; ++b)
          if (hess_local[a][b] && hess_slot_[a] >= 0 && hess_slot_[b] >= 0) {
            const auto [row, colour] =
                sparse::star_source(adjacency, star, hess_slot_[a], hess_slot_[b]);
            TIDE_CHECK(row >= 0, Error,
                       "TranscribedNlp: internal error: the star colouring of the node Hessian "
                       "cannot recover entry (" << a << ", " << b << ")");
            hess_star_source_[static_cast<std::size_t>(a * W + b)] = row * hess_taped_width_ + colour;
          }
    }
    hess_boundary_.begin_term();
    for (int a = 0; a < Wb; ++a)
      for (int b = 0; b <= a; ++b) {
        const Index ga = boundary_globals_[a], gb = boundary_globals_[b];
        if (bhess_local[a][b] && ga >= 0 && gb >= 0)
          hess_boundary_.add(Jet2B::index(a, b), hessian_.find(std::max(ga, gb), std::min(ga, gb)),
                             var_scale_[ga] * var_scale_[gb]);
      }
    hess_boundary_.finish();
    build_node_hessian_map();
  }

  /// The scatter map of the node Hessian blocks for the current node_hessian_: SymDual2 blocks
  /// are packed triangles over the slots, Taped blocks are H S (row slot * width + colour), read
  /// where the star colouring puts each entry. Then the first writes of both Hessian maps.
  void build_node_hessian_map() {
    hess_nodes_ = sparse::ScatterMap{};
    const bool taped = node_hessian_ == NodeHessian::forward_over_reverse;
    for (int ci = 0; ci < collocation_count(); ++ci) {
      const auto& g = node_globals_[ci];
      hess_nodes_.begin_term();
      for (int a = 0; a < W; ++a)
        for (int b = 0; b <= a; ++b)
          if (hess_local_[a][b] && g[a] >= 0 && g[b] >= 0) {
            // Slots keep the order of the inputs, so slot(a) >= slot(b) for a >= b.
            const int sa = hess_slot_[a], sb = hess_slot_[b];
            const int source = taped ? hess_star_source_[static_cast<std::size_t>(a * W + b)]
                                     : sa * (sa + 1) / 2 + sb;
            hess_nodes_.add(source, hessian_.find(std::max(g[a], g[b]), std::min(g[a], g[b])),
                            var_scale_[g[a]] * var_scale_[g[b]]);
          }
    }
    hess_nodes_.finish();
    std::vector<unsigned char> written(static_cast<std::size_t>(hessian_.nonzeros()), 0);
    hess_nodes_.split_first_writes(written);
    if constexpr (nb > 0 || has_terminal_cost) hess_boundary_.split_first_writes(written);
    hess_unwritten_.clear();
    for (Index k = 0; k < hessian_.nonzeros(); ++k)
      if (!written[static_cast<std::size_t>(k)]) hess_unwritten_.push_back(k);
  }

  P problem_;
  Method method_;
  Mesh mesh_;
  transcription::Structure structure_;
  transcription::Layout layout_;
  ocp::Bounds<P> bounds_;
  ocp::Scales<P> scales_;
  double t0_fixed_ = 0, tf_fixed_ = 1;
  Index m_ = 0, path_base_ = 0, boundary_base_ = 0;

  std::vector<int> colloc_;        // point index of each collocation node
  std::vector<double> tau_, weights_;
  std::vector<std::array<Index, W>> node_globals_;
  std::array<Index, Wb> boundary_globals_{};
  std::vector<std::pair<int, double>> node_defects_;  // (defect, coefficient) per node
  std::vector<Index> node_defect_offset_;
  // Defect e's state terms: x offsets and coefficients at defect_state_begin_[e] ..
  // defect_state_begin_[e + 1] (Structure::defects flattened).
  std::vector<Index> defect_state_begin_, defect_state_x_;
  std::vector<double> defect_state_coef_;

  std::vector<double> var_scale_, row_scale_, x_lower_, x_upper_, g_lower_, g_upper_, initial_;
  std::vector<double> scratch_x_;

  std::array<int, W> jac_colour_{};  // colour of each node input, -1: not differentiated
  std::array<int, W> hess_slot_{};   // SymDual2 slot of each node input, -1: a constant
  int jac_colours_ = 0, jac_width_ = W, hess_inputs_ = 0, hess_width_ = W;
  NodeHessian node_hessian_ = NodeHessian::symmetric_dual;
  std::array<std::bitset<W>, W> hess_local_{};  // structural pattern of the node Lagrangian
  std::array<int, W> hess_star_colour_{};       // star colour of each node input, -1: constant
  int hess_colours_ = 0, hess_taped_width_ = W;
  std::vector<int> hess_star_source_;  // (a * W + b) -> index in the Taped block H S

  sparse::Pattern jacobian_, hessian_;
  std::vector<double> jacobian_constant_;  // in storage order
  // Entries from here on are written by no block: they take their constant (one copy).
  Index jac_constant_tail_ = 0;
  std::vector<Index> hess_unwritten_;     // Hessian entries no block writes (kept at 0)
  std::vector<std::array<int, 4>> jac_batches_;  // batched Jacobian: lanes' nodes (-1: unused)
  int jac_interleaved_nodes_ = 0;
  sparse::ScatterMap jac_nodes_, jac_boundary_, grad_nodes_, grad_boundary_, hess_nodes_,
      hess_boundary_;
};

}  // namespace tide::nlp
