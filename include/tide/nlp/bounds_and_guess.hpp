/// @file bounds_and_guess.hpp
/// @brief The problem's bounds, scales and guess on the NLP: validated once at setup (every
///        message names the variable and the values), then laid out on the NLP variables and
///        constraint rows; the guess sampled on the mesh and checked finite in every term.
///
/// Layer: nlp (uses core/error.hpp, ocp/bounds.hpp, ocp/guess.hpp, nlp/node_terms.hpp).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

#include "tide/core/error.hpp"
#include "tide/nlp/node_terms.hpp"
#include "tide/ocp/bounds.hpp"
#include "tide/ocp/guess.hpp"
#include "tide/ocp/problem.hpp"

namespace tide::nlp {

/// Checks the bounds of P: no NaN, lower <= upper, the initial and final state bounds meet the
/// state bounds, a fixed horizon has t0 < tf and agrees with fixed_horizon.
/// @throws BoundsError naming the bound and its values.
template <class P>
void validate_bounds(const ocp::Bounds<P>& bounds) {
  constexpr int nx = P::nx, nt = ocp::nt_of<P>;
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
  check_vec(bounds.x_lower, bounds.x_upper, "state x");
  check_vec(bounds.x0_lower, bounds.x0_upper, "initial state x0");
  check_vec(bounds.xf_lower, bounds.xf_upper, "final state xf");
  check_vec(bounds.u_lower, bounds.u_upper, "control u");
  check_vec(bounds.p_lower, bounds.p_upper, "parameter p");
  check_vec(bounds.path_lower, bounds.path_upper, "path constraint");
  check_vec(bounds.boundary_lower, bounds.boundary_upper, "boundary constraint");
  check_pair(bounds.t0_lower, bounds.t0_upper, "initial time t0", 0);
  check_pair(bounds.tf_lower, bounds.tf_upper, "final time tf", 0);
  for (int k = 0; k < nx; ++k) {
    TIDE_CHECK(std::max(bounds.x_lower(k), bounds.x0_lower(k)) <=
                   std::min(bounds.x_upper(k), bounds.x0_upper(k)),
               BoundsError,
               "bounds: initial state x0["
                   << k << "] bounds [" << bounds.x0_lower(k) << ", " << bounds.x0_upper(k)
                   << "] do not intersect the state bounds [" << bounds.x_lower(k) << ", "
                   << bounds.x_upper(k) << "]");
    TIDE_CHECK(std::max(bounds.x_lower(k), bounds.xf_lower(k)) <=
                   std::min(bounds.x_upper(k), bounds.xf_upper(k)),
               BoundsError,
               "bounds: final state xf["
                   << k << "] bounds [" << bounds.xf_lower(k) << ", " << bounds.xf_upper(k)
                   << "] do not intersect the state bounds [" << bounds.x_lower(k) << ", "
                   << bounds.x_upper(k) << "]");
  }
  if constexpr (nt == 0) {
    TIDE_CHECK(!bounds.initial_time_free() && !bounds.final_time_free(), BoundsError,
               "bounds: the problem declares fixed_horizon = true but t0 in ["
                   << bounds.t0_lower << ", " << bounds.t0_upper << "], tf in [" << bounds.tf_lower
                   << ", " << bounds.tf_upper
                   << "] are not both fixed; remove fixed_horizon or fix the times");
  }
  TIDE_CHECK(bounds.t0_upper < bounds.tf_lower ||
                 (bounds.initial_time_free() || bounds.final_time_free()),
             BoundsError,
             "bounds: fixed horizon t0 = " << bounds.t0_lower << ", tf = " << bounds.tf_lower
                                           << "; expected t0 < tf");
}

/// Checks that every scale of P is positive and finite.
/// @throws BoundsError naming the scale and its value.
template <class P>
void validate_scales(const ocp::Scales<P>& scales) {
  auto check_scale = [](double s, const char* what, int i) {
    TIDE_CHECK(std::isfinite(s) && s > 0, BoundsError,
               "scales: " << what << "[" << i << "] = " << s
                          << "; expected a positive finite scale");
  };
  for (int k = 0; k < P::nx; ++k) check_scale(scales.x(k), "state", k);
  for (int k = 0; k < P::nu; ++k) check_scale(scales.u(k), "control", k);
  for (int k = 0; k < ocp::np_of<P>; ++k) check_scale(scales.p(k), "parameter", k);
  for (int k = 0; k < ocp::nc_of<P>; ++k) check_scale(scales.path(k), "path constraint", k);
  for (int k = 0; k < ocp::nb_of<P>; ++k) check_scale(scales.boundary(k), "boundary constraint", k);
  check_scale(scales.time, "time", 0);
  check_scale(scales.objective, "objective", 0);
}

/// Bounds and scales of every NLP variable and constraint row, unscaled.
struct NlpBounds {
  std::vector<double> var_scale, x_lower, x_upper;  ///< per variable
  std::vector<double> row_scale, g_lower, g_upper;  ///< per constraint row
};

/// The bounds and scales of P laid out on the variables of `layout` and the rows of `terms`
/// (the initial and final points take the intersection with the state bounds).
template <class P>
NlpBounds lay_out_bounds(const ocp::Bounds<P>& bounds, const ocp::Scales<P>& scales,
                         const transcription::Layout& layout, const NodeTerms<P>& terms,
                         std::size_t defects) {
  constexpr int nx = P::nx, nu = P::nu, np = ocp::np_of<P>, nc = ocp::nc_of<P>, nb = ocp::nb_of<P>;
  NlpBounds r;
  const auto n = static_cast<std::size_t>(layout.variables());
  r.var_scale.assign(n, 1.0);
  r.x_lower.assign(n, -ocp::infinity);
  r.x_upper.assign(n, ocp::infinity);
  const int last = layout.points() - 1;
  for (int pt = 0; pt < layout.points(); ++pt) {
    for (int k = 0; k < nx; ++k) {
      const Index j = layout.x(pt) + k;
      r.var_scale[j] = scales.x(k);
      double lo = bounds.x_lower(k), hi = bounds.x_upper(k);
      if (pt == 0) lo = std::max(lo, bounds.x0_lower(k)), hi = std::min(hi, bounds.x0_upper(k));
      if (pt == last) lo = std::max(lo, bounds.xf_lower(k)), hi = std::min(hi, bounds.xf_upper(k));
      r.x_lower[j] = lo;
      r.x_upper[j] = hi;
    }
    if (layout.u(pt) >= 0)
      for (int k = 0; k < nu; ++k) {
        const Index j = layout.u(pt) + k;
        r.var_scale[j] = scales.u(k);
        r.x_lower[j] = bounds.u_lower(k);
        r.x_upper[j] = bounds.u_upper(k);
      }
  }
  for (int k = 0; k < np; ++k) {
    r.var_scale[layout.p() + k] = scales.p(k);
    r.x_lower[layout.p() + k] = bounds.p_lower(k);
    r.x_upper[layout.p() + k] = bounds.p_upper(k);
  }
  if (layout.t0() >= 0) {
    r.var_scale[layout.t0()] = scales.time;
    r.x_lower[layout.t0()] = bounds.t0_lower;
    r.x_upper[layout.t0()] = bounds.t0_upper;
  }
  if (layout.tf() >= 0) {
    r.var_scale[layout.tf()] = scales.time;
    r.x_lower[layout.tf()] = bounds.tf_lower;
    r.x_upper[layout.tf()] = bounds.tf_upper;
  }
  const auto m = static_cast<std::size_t>(terms.rows());
  r.row_scale.assign(m, 1.0);
  r.g_lower.assign(m, 0.0);
  r.g_upper.assign(m, 0.0);
  for (std::size_t e = 0; e < defects; ++e)
    for (int k = 0; k < nx; ++k) r.row_scale[e * nx + k] = scales.x(k);
  for (int ci = 0; ci < terms.count(); ++ci)
    for (int j = 0; j < nc; ++j) {
      r.row_scale[terms.path_row(ci, j)] = scales.path(j);
      r.g_lower[terms.path_row(ci, j)] = bounds.path_lower(j);
      r.g_upper[terms.path_row(ci, j)] = bounds.path_upper(j);
    }
  for (int j = 0; j < nb; ++j) {
    r.row_scale[terms.boundary_row(j)] = scales.boundary(j);
    r.g_lower[terms.boundary_row(j)] = bounds.boundary_lower(j);
    r.g_upper[terms.boundary_row(j)] = bounds.boundary_upper(j);
  }
  return r;
}

/// The guess sampled at every point of the layout (unscaled NLP variables); the free times
/// take the guess's, the fixed ones [t0_fixed, tf_fixed].
/// @throws SizeError, BoundsError, NonFiniteError naming the guess's fault.
template <class P>
std::vector<double> sample_guess(const ocp::Guess& guess, const ocp::Bounds<P>& bounds,
                                 const transcription::Structure& structure,
                                 const transcription::Layout& layout, double t0_fixed,
                                 double tf_fixed) {
  constexpr int nx = P::nx, nu = P::nu, np = ocp::np_of<P>;
  TIDE_CHECK(
      static_cast<bool>(guess.trajectory), SizeError,
      "guess: no trajectory function; use Guess::linear, Guess::from_function or a solution");
  TIDE_CHECK(guess.p.size() == np, SizeError,
             "guess: parameter vector has " << guess.p.size() << " entries; expected np = " << np);
  TIDE_CHECK(std::isfinite(guess.t0) && std::isfinite(guess.tf) && guess.tf > guess.t0, BoundsError,
             "guess: times t0 = " << guess.t0 << ", tf = " << guess.tf
                                  << "; expected finite times with tf > t0");
  const double t0 = bounds.initial_time_free() ? guess.t0 : t0_fixed;
  const double tf = bounds.final_time_free() ? guess.tf : tf_fixed;
  TIDE_CHECK(tf > t0, BoundsError,
             "guess: horizon from t0 = " << t0 << " to tf = " << tf << "; expected tf > t0");
  std::vector<double> initial(static_cast<std::size_t>(layout.variables()), 0.0);
  VectorXd xg(nx), ug(nu);
  for (int pt = 0; pt < layout.points(); ++pt) {
    const double tg = guess.t0 + structure.points[pt].tau * (guess.tf - guess.t0);
    xg.setZero();
    ug.setZero();
    guess.trajectory(tg, xg, ug);
    TIDE_CHECK(xg.size() == nx, SizeError,
               "guess: state at t = " << tg << " has " << xg.size()
                                      << " entries; expected nx = " << nx);
    TIDE_CHECK(ug.size() == nu, SizeError,
               "guess: control at t = " << tg << " has " << ug.size()
                                        << " entries; expected nu = " << nu);
    for (int k = 0; k < nx; ++k) initial[layout.x(pt) + k] = xg(k);
    if (layout.u(pt) >= 0)
      for (int k = 0; k < nu; ++k) initial[layout.u(pt) + k] = ug(k);
  }
  for (int k = 0; k < np; ++k) initial[layout.p() + k] = guess.p(k);
  if (layout.t0() >= 0) initial[layout.t0()] = t0;
  if (layout.tf() >= 0) initial[layout.tf()] = tf;
  for (Index j = 0; j < layout.variables(); ++j)
    TIDE_CHECK(std::isfinite(initial[j]), NonFiniteError,
               "guess: variable " << j << " is " << initial[j] << "; expected a finite value");
  return initial;
}

/// Checks that every term of P is finite at the (unscaled) point x of the guess.
/// @throws NonFiniteError naming the function, the component and the node.
template <class P>
void check_finite_at_guess(const NodeTerms<P>& terms, const double* x) {
  using Terms = NodeTerms<P>;
  constexpr int nx = Terms::nx, nout = Terms::nout, nb = Terms::nb;
  const double t0 = terms.t0_fixed(), tf = terms.tf_fixed();
  typename Terms::template Node<double> v;
  std::array<double, nout> out;
  for (int ci = 0; ci < terms.count(); ++ci) {
    terms.load_node(x, ci, v, Terms::template seed_all<double>);
    terms.node_constraints(terms.tau(ci), out.data(), v);
    for (int o = 0; o < nout; ++o)
      TIDE_CHECK(std::isfinite(out[o]), NonFiniteError,
                 (o < nx ? "dynamics" : "path")
                     << " returned " << out[o] << " in component " << (o < nx ? o : o - nx)
                     << " at node " << ci << " (t = " << t0 + terms.tau(ci) * (tf - t0)
                     << " for a fixed horizon) of the initial guess; expected a finite value");
    if constexpr (ocp::HasRunningCostFor<P, double>) {
      const double c = terms.node_cost(terms.tau(ci), v);
      TIDE_CHECK(std::isfinite(c), NonFiniteError,
                 "running_cost returned " << c << " at node " << ci
                                          << " of the initial guess; expected a finite value");
    }
  }
  typename Terms::template Boundary<double> vb;
  terms.load_boundary(x, vb, Terms::template seed_all<double>);
  if constexpr (nb > 0) {
    std::array<double, nb> b;
    terms.boundary_constraints(vb, b.data());
    for (int j = 0; j < nb; ++j)
      TIDE_CHECK(std::isfinite(b[j]), NonFiniteError,
                 "boundary returned " << b[j] << " in component " << j
                                      << " at the initial guess; expected a finite value");
  }
  if constexpr (ocp::HasTerminalCostFor<P, double>) {
    const double c = terms.boundary_cost(vb);
    TIDE_CHECK(std::isfinite(c), NonFiniteError,
               "terminal_cost returned " << c << " at the initial guess; expected a finite value");
  }
}

}  // namespace tide::nlp
