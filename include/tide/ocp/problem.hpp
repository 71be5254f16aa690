/// @file problem.hpp
/// @brief The optimal-control problem concept: what a user's problem struct
/// must provide, optional members detected at compile time, and
/// check_problem<P>() whose static_asserts say what is missing and how to add it.
///
/// Layer: ocp (uses core). A problem is a plain struct:
/// @code
/// struct MyProblem {
///   static constexpr int nx = 3, nu = 1;        // required: states, controls
///   static constexpr int np = 0, nc = 0, nb = 0; // optional: parameters, path, boundary
///   static constexpr bool fixed_horizon = true;  // optional: t0, tf never free (narrower derivatives)
///   static constexpr bool batch_nodes = true;    // optional: Jacobian of four nodes per pass,
///                                                // Dual<Pack4, N> (docs/math/node-batching.md)
///   template <class T> void dynamics(const Vec<T, nx>& x, const Vec<T, nu>& u,
///                                    const Vec<T, np>& p, const T& t, Vec<T, nx>& xdot) const;
///   template <class T> T running_cost(x, u, p, t) const;                        // optional
///   template <class T> T terminal_cost(x0, xf, t0, tf, p) const;                // optional
///   template <class T> void path(x, u, p, t, Vec<T, nc>& c) const;             // when nc > 0
///   template <class T> void boundary(x0, xf, t0, tf, p, Vec<T, nb>& b) const;  // when nb > 0
///   tide::ocp::Bounds<MyProblem> bounds() const;
///   tide::ocp::Scales<MyProblem> scales() const;                               // optional
///   static constexpr tide::ocp::Sense sense = tide::ocp::Sense::maximize;      // optional
/// };
/// @endcode
/// The objective is terminal_cost + integral of running_cost, minimised unless the problem
/// declares `sense = Sense::maximize`.
#pragma once

#include <concepts>

#include "tide/core/types.hpp"
#include "tide/ocp/bounds.hpp"

namespace tide::ocp {

/// Whether a problem's objective is minimised (the default) or maximised.
enum class Sense { minimize, maximize };

namespace detail {
template <class P> concept declares_np = requires { { P::np } -> std::convertible_to<int>; };
template <class P> concept declares_nc = requires { { P::nc } -> std::convertible_to<int>; };
template <class P> concept declares_nb = requires { { P::nb } -> std::convertible_to<int>; };
template <class P> concept declares_fixed_horizon = requires {
  { P::fixed_horizon } -> std::convertible_to<bool>;
};
template <class P> concept declares_batch_nodes = requires {
  { P::batch_nodes } -> std::convertible_to<bool>;
};
template <class P> concept declares_sense = requires {
  { P::sense } -> std::convertible_to<Sense>;
};
}  // namespace detail

/// The sense of P's objective (minimize unless P declares `sense`).
template <class P> inline constexpr Sense sense_of = [] {
  if constexpr (detail::declares_sense<P>) return Sense(P::sense); else return Sense::minimize;
}();

/// Number of static parameters of P (0 unless P declares np).
template <class P> inline constexpr int np_of = [] {
  if constexpr (detail::declares_np<P>) return int(P::np); else return 0;
}();
/// Number of path constraints of P (0 unless P declares nc).
template <class P> inline constexpr int nc_of = [] {
  if constexpr (detail::declares_nc<P>) return int(P::nc); else return 0;
}();
/// Number of boundary constraints of P (0 unless P declares nb).
template <class P> inline constexpr int nb_of = [] {
  if constexpr (detail::declares_nb<P>) return int(P::nb); else return 0;
}();
/// Whether P promises that t0 and tf are fixed (then derivatives leave the times out).
template <class P> inline constexpr bool fixed_horizon_of = [] {
  if constexpr (detail::declares_fixed_horizon<P>) return bool(P::fixed_horizon); else return false;
}();
/// Whether P's model functions may be evaluated at four nodes at once with Dual<Pack4, N>
/// (its code compiles with that scalar: arithmetic, <cmath> functions, comparisons; no
/// value() and no lookups indexed by a value). Off unless P declares batch_nodes = true.
template <class P> inline constexpr bool batch_nodes_of = [] {
  if constexpr (detail::declares_batch_nodes<P>) return bool(P::batch_nodes); else return false;
}();
/// Number of time variables a node function of P depends on (0 or 2).
template <class P> inline constexpr int nt_of = fixed_horizon_of<P> ? 0 : 2;

/// Bounds and scales sized for problem P.
template <class P> using Bounds = BoundsOf<P::nx, P::nu, np_of<P>, nc_of<P>, nb_of<P>>;
template <class P> using Scales = ScalesOf<P::nx, P::nu, np_of<P>, nc_of<P>, nb_of<P>>;

/// The parts every problem must have: sizes, dynamics for T = double, bounds.
template <class P>
concept HasSizes = requires {
  { P::nx } -> std::convertible_to<int>;
  { P::nu } -> std::convertible_to<int>;
};

template <class P, class T>
concept HasDynamicsFor = requires(const P& p, const Vec<T, P::nx>& x, const Vec<T, P::nu>& u,
                                  const Vec<T, np_of<P>>& par, const T& t, Vec<T, P::nx>& xdot) {
  p.template dynamics<T>(x, u, par, t, xdot);
};

template <class P>
concept HasBounds = requires(const P& p) {
  { p.bounds() } -> std::convertible_to<Bounds<P>>;
};

template <class P, class T>
concept HasRunningCostFor = requires(const P& p, const Vec<T, P::nx>& x, const Vec<T, P::nu>& u,
                                     const Vec<T, np_of<P>>& par, const T& t) {
  { p.template running_cost<T>(x, u, par, t) } -> std::convertible_to<T>;
};

template <class P, class T>
concept HasTerminalCostFor = requires(const P& p, const Vec<T, P::nx>& x0,
                                      const Vec<T, P::nx>& xf, const T& t0, const T& tf,
                                      const Vec<T, np_of<P>>& par) {
  { p.template terminal_cost<T>(x0, xf, t0, tf, par) } -> std::convertible_to<T>;
};

template <class P, class T>
concept HasPathFor = requires(const P& p, const Vec<T, P::nx>& x, const Vec<T, P::nu>& u,
                              const Vec<T, np_of<P>>& par, const T& t, Vec<T, nc_of<P>>& c) {
  p.template path<T>(x, u, par, t, c);
};

template <class P, class T>
concept HasBoundaryFor = requires(const P& p, const Vec<T, P::nx>& x0, const Vec<T, P::nx>& xf,
                                  const T& t0, const T& tf, const Vec<T, np_of<P>>& par,
                                  Vec<T, nb_of<P>>& b) {
  p.template boundary<T>(x0, xf, t0, tf, par, b);
};

template <class P>
concept HasScales = requires(const P& p) {
  { p.scales() } -> std::convertible_to<Scales<P>>;
};

/// An optimal-control problem tide can transcribe.
template <class P>
concept OcpProblem = HasSizes<P> && HasDynamicsFor<P, double> && HasBounds<P> &&
                     (nc_of<P> == 0 || HasPathFor<P, double>) &&
                     (nb_of<P> == 0 || HasBoundaryFor<P, double>);

/// Compile-time check of a problem with one readable sentence per missing part.
/// Call it (or rely on the transcriptions, which call it) to get messages that
/// say what is missing and how to add it, instead of a wall of template errors.
template <class P>
constexpr bool check_problem() {
  static_assert(HasSizes<P>,
                "tide: the problem must declare its sizes: add `static constexpr int nx = ..., nu = ...;` "
                "(states and controls; np, nc, nb are optional and default to 0)");
  if constexpr (HasSizes<P>) {
    static_assert(P::nx >= 1, "tide: the problem needs at least one state (nx >= 1)");
    static_assert(P::nu >= 0 && np_of<P> >= 0 && nc_of<P> >= 0 && nb_of<P> >= 0,
                  "tide: sizes nu, np, nc, nb must be non-negative");
    static_assert(HasDynamicsFor<P, double>,
                  "tide: the problem has no usable dynamics: add `template <class T> void dynamics("
                  "const tide::Vec<T, nx>& x, const tide::Vec<T, nu>& u, const tide::Vec<T, np>& p, "
                  "const T& t, tide::Vec<T, nx>& xdot) const;` (a template on the scalar T)");
    static_assert(HasBounds<P>,
                  "tide: the problem has no bounds: add `tide::ocp::Bounds<YourProblem> bounds() const;`");
    static_assert(nc_of<P> == 0 || HasPathFor<P, double>,
                  "tide: the problem declares nc > 0 path constraints but no path function: add "
                  "`template <class T> void path(const tide::Vec<T, nx>& x, const tide::Vec<T, nu>& u, "
                  "const tide::Vec<T, np>& p, const T& t, tide::Vec<T, nc>& c) const;`");
    static_assert(nb_of<P> == 0 || HasBoundaryFor<P, double>,
                  "tide: the problem declares nb > 0 boundary constraints but no boundary function: add "
                  "`template <class T> void boundary(const tide::Vec<T, nx>& x0, const tide::Vec<T, nx>& xf, "
                  "const T& t0, const T& tf, const tide::Vec<T, np>& p, tide::Vec<T, nb>& b) const;`");
  }
  return OcpProblem<P>;
}

}  // namespace tide::ocp
