/// @file bounds.hpp
/// @brief Bounds and characteristic scales of an optimal-control problem.
///
/// Layer: ocp (uses core). Infinite bounds are +-infinity; the Ipopt adapter
/// maps them to Ipopt's infinity.
#pragma once

#include <limits>

#include "tide/core/types.hpp"

namespace tide::ocp {

inline constexpr double infinity = std::numeric_limits<double>::infinity();

/// Bounds of every variable and constraint of a problem with nx states, nu
/// controls, np parameters, nc path and nb boundary constraints. Everything
/// starts unbounded except the times, which start fixed at t0 = 0, tf = 1.
/// A time is free when its lower bound is below its upper bound.
template <int nx, int nu, int np, int nc, int nb>
struct BoundsOf {
  Vec<double, nx> x_lower = Vec<double, nx>::Constant(-infinity);   ///< states, whole horizon
  Vec<double, nx> x_upper = Vec<double, nx>::Constant(infinity);
  Vec<double, nx> x0_lower = Vec<double, nx>::Constant(-infinity);  ///< initial state
  Vec<double, nx> x0_upper = Vec<double, nx>::Constant(infinity);
  Vec<double, nx> xf_lower = Vec<double, nx>::Constant(-infinity);  ///< final state
  Vec<double, nx> xf_upper = Vec<double, nx>::Constant(infinity);
  Vec<double, nu> u_lower = Vec<double, nu>::Constant(-infinity);   ///< controls
  Vec<double, nu> u_upper = Vec<double, nu>::Constant(infinity);
  Vec<double, np> p_lower = Vec<double, np>::Constant(-infinity);   ///< static parameters
  Vec<double, np> p_upper = Vec<double, np>::Constant(infinity);
  double t0_lower = 0.0, t0_upper = 0.0;                            ///< initial time
  double tf_lower = 1.0, tf_upper = 1.0;                            ///< final time
  Vec<double, nc> path_lower = Vec<double, nc>::Constant(-infinity);  ///< path constraints
  Vec<double, nc> path_upper = Vec<double, nc>::Constant(infinity);
  Vec<double, nb> boundary_lower = Vec<double, nb>::Constant(-infinity);  ///< boundary constraints
  Vec<double, nb> boundary_upper = Vec<double, nb>::Constant(infinity);

  /// Fixes the initial state to x0.
  void fix_initial_state(const Vec<double, nx>& x0) { x0_lower = x0_upper = x0; }
  /// Fixes the final state to xf.
  void fix_final_state(const Vec<double, nx>& xf) { xf_lower = xf_upper = xf; }
  /// Fixes the horizon to [t0, tf].
  void fix_times(double t0, double tf) {
    t0_lower = t0_upper = t0;
    tf_lower = tf_upper = tf;
  }
  bool initial_time_free() const { return t0_lower < t0_upper; }
  bool final_time_free() const { return tf_lower < tf_upper; }
};

/// Characteristic magnitudes of a problem's quantities (all 1 by default).
/// The NLP that the solver sees works on quantity / scale, so a model in
/// newton-metres and radians solves as well as one in units of order one.
/// Defect constraints are scaled by the scale of their state.
template <int nx, int nu, int np, int nc, int nb>
struct ScalesOf {
  Vec<double, nx> x = Vec<double, nx>::Ones();         ///< states
  Vec<double, nu> u = Vec<double, nu>::Ones();         ///< controls
  Vec<double, np> p = Vec<double, np>::Ones();         ///< parameters
  double time = 1.0;                                   ///< free initial/final times
  Vec<double, nc> path = Vec<double, nc>::Ones();      ///< path constraints
  Vec<double, nb> boundary = Vec<double, nb>::Ones();  ///< boundary constraints
  double objective = 1.0;                              ///< objective
};

}  // namespace tide::ocp
