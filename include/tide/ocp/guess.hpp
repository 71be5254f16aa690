/// @file guess.hpp
/// @brief Initial guesses: linear between boundary values, a user function of
/// time, or a previous solution (on any mesh, through its interpolation).
///
/// Layer: ocp (uses core). The transcription samples the guess at its points.
#pragma once

#include <functional>
#include <utility>

#include "tide/core/error.hpp"
#include "tide/core/types.hpp"

namespace tide::ocp {

/// A guess of the whole trajectory: times, parameters, and states and controls
/// as a function of time.
struct Guess {
  double t0 = 0, tf = 1;
  VectorXd p;  ///< static parameters (size np)
  /// Writes x(t) (size nx) and u(t) (size nu) into presized vectors.
  std::function<void(double t, VectorXd& x, VectorXd& u)> trajectory;

  /// States and controls linear in time between (x0, u0) at t0 and (xf, uf) at tf.
  static Guess linear(const VectorXd& x0, const VectorXd& xf, const VectorXd& u0,
                      const VectorXd& uf, double t0, double tf, VectorXd p = {}) {
    TIDE_CHECK(x0.size() == xf.size(), SizeError,
               "guess: initial state has " << x0.size() << " entries but final state has "
                                           << xf.size() << "; expected the same size nx");
    TIDE_CHECK(u0.size() == uf.size(), SizeError,
               "guess: initial control has " << u0.size() << " entries but final control has "
                                             << uf.size() << "; expected the same size nu");
    TIDE_CHECK(tf != t0, BoundsError, "guess: t0 = tf = " << t0 << "; expected tf != t0");
    Guess g;
    g.t0 = t0;
    g.tf = tf;
    g.p = std::move(p);
    g.trajectory = [=](double t, VectorXd& x, VectorXd& u) {
      const double s = (t - t0) / (tf - t0);
      x = (1 - s) * x0 + s * xf;
      u = (1 - s) * u0 + s * uf;
    };
    return g;
  }

  /// A guess given by a function of time.
  static Guess from_function(std::function<void(double, VectorXd&, VectorXd&)> f, double t0,
                             double tf, VectorXd p = {}) {
    TIDE_CHECK(static_cast<bool>(f), Error, "guess: the trajectory function is empty");
    Guess g;
    g.t0 = t0;
    g.tf = tf;
    g.p = std::move(p);
    g.trajectory = std::move(f);
    return g;
  }
};

}  // namespace tide::ocp
