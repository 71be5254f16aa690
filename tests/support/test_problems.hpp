/// @file test_problems.hpp
/// @brief Problems that exercise every part of the problem concept at once
/// (parameters, path and boundary constraints, free t0 and tf, both costs,
/// non-unit scales), for the derivative battery and the error tests.
#pragma once

#include "tide/tide.hpp"

namespace tide::testing {

/// Nonlinear everything: 2 states, 2 controls, 1 parameter, 2 path and 2
/// boundary constraints, free t0 and tf, running and terminal cost, scales
/// far from 1. Not meant to be solved, only differentiated.
struct KitchenSink {
  static constexpr int nx = 2, nu = 2, np = 1, nc = 2, nb = 2;

  template <class T>
  void dynamics(const Vec<T, 2>& x, const Vec<T, 2>& u, const Vec<T, 1>& p, const T& t,
                Vec<T, 2>& xdot) const {
    using std::exp;
    using std::sin;
    xdot(0) = x(1) * sin(u(0)) + p(0) * t;
    xdot(1) = -x(0) * x(0) * exp(0.1 * u(1)) + u(0) * u(1);
  }
  template <class T>
  T running_cost(const Vec<T, 2>& x, const Vec<T, 2>& u, const Vec<T, 1>& p, const T& t) const {
    using std::cos;
    return x(0) * x(0) + u(1) * u(1) * cos(t) + p(0) * u(0);
  }
  template <class T>
  T terminal_cost(const Vec<T, 2>& x0, const Vec<T, 2>& xf, const T& t0, const T& tf,
                  const Vec<T, 1>& p) const {
    return xf(0) * xf(1) + (tf - t0) * (tf - t0) + p(0) * x0(1);
  }
  template <class T>
  void path(const Vec<T, 2>& x, const Vec<T, 2>& u, const Vec<T, 1>& p, const T&,
            Vec<T, 2>& c) const {
    using std::sqrt;
    c(0) = x(0) * u(0) + p(0);
    c(1) = sqrt(1.0 + x(1) * x(1));
  }
  template <class T>
  void boundary(const Vec<T, 2>& x0, const Vec<T, 2>& xf, const T& t0, const T& tf,
                const Vec<T, 1>& p, Vec<T, 2>& b) const {
    b(0) = x0(0) * xf(0) - p(0);
    b(1) = tf * tf - t0 + xf(1);
  }
  ocp::Bounds<KitchenSink> bounds() const {
    ocp::Bounds<KitchenSink> b;
    b.t0_lower = -1;
    b.t0_upper = 0.5;
    b.tf_lower = 1;
    b.tf_upper = 4;
    b.path_upper = Vec<double, 2>(1, 2);
    b.boundary_lower = Vec<double, 2>(0, 0);
    b.boundary_upper = Vec<double, 2>(0, 1);
    return b;
  }
  ocp::Scales<KitchenSink> scales() const {
    ocp::Scales<KitchenSink> s;
    s.x = Vec<double, 2>(10, 0.1);
    s.u = Vec<double, 2>(2, 0.5);
    s.p = Vec<double, 1>(3);
    s.time = 2;
    s.path = Vec<double, 2>(5, 0.2);
    s.boundary = Vec<double, 2>(4, 0.25);
    s.objective = 7;
    return s;
  }
  ocp::Guess guess(unsigned seed = 0) const {
    const double shift = 0.1 * seed;
    return ocp::Guess::linear(Eigen::Vector2d(0.3 + shift, -0.2), Eigen::Vector2d(0.8, 0.5 - shift),
                              Eigen::Vector2d(0.1, -0.4), Eigen::Vector2d(0.7 + shift, 0.2), 0.0, 2.0,
                              Eigen::VectorXd::Constant(1, 0.4 + shift));
  }
};

}  // namespace tide::testing
