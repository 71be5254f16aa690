/// @file solution.hpp
/// @brief The solution of a transcribed problem: states and controls at the
/// mesh points and at any time, interpolated as each transcription implies,
/// with CSV and JSON export.
///
/// Layer: top (uses transcription, ocp, nlp). Interpolation:
/// - trapezoidal: states and controls piecewise linear;
/// - Hermite-Simpson: states cubic Hermite per interval (values and dynamics
///   at both ends), controls quadratic through (u_k, u_mid, u_k+1);
/// - Radau: per interval, states the Lagrange polynomial on the N LGR nodes
///   plus the interval end, controls the Lagrange polynomial on the N nodes.
#pragma once

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <ostream>
#include <string>
#include <vector>

#include "tide/core/error.hpp"
#include "tide/nlp/transcribed_nlp.hpp"
#include "tide/ocp/guess.hpp"
#include "tide/transcription/lagrange.hpp"
#include "tide/transcription/structure.hpp"

namespace tide {

class Solution {
 public:
  using Method = transcription::Method;

  Solution() = default;

  /// The solution at solver point `xs` (scaled coordinates) of `nlp`.
  template <class P>
  Solution(const nlp::TranscribedNlp<P>& nlp, std::span<const double> xs) {
    const VectorXd x = nlp.unscaled(xs);
    const auto& s = nlp.structure();
    const auto& layout = nlp.layout();
    method_ = s.method;
    t0_ = nlp.t0_at(x);
    tf_ = nlp.tf_at(x);
    breakpoints_ = s.breakpoints;
    first_point_ = s.interval_first_point;
    const int n = layout.points(), nx = layout.nx(), nu = layout.nu();
    times_.resize(n);
    states_.resize(n, nx);
    derivatives_.resize(n, nx);
    controls_ = MatrixXd::Constant(n, nu, std::numeric_limits<double>::quiet_NaN());
    has_control_.resize(static_cast<std::size_t>(n));
    for (int pt = 0; pt < n; ++pt) {
      times_[pt] = t0_ + s.points[pt].tau * (tf_ - t0_);
      for (int k = 0; k < nx; ++k) states_(pt, k) = x[layout.x(pt) + k];
      has_control_[pt] = layout.u(pt) >= 0;
      if (has_control_[pt])
        for (int k = 0; k < nu; ++k) controls_(pt, k) = x[layout.u(pt) + k];
      derivatives_.row(pt) = nlp.dynamics_at(x, pt).transpose();
    }
    parameters_ = x.segment(layout.p(), layout.np());
  }

  Method method() const { return method_; }
  double t0() const { return t0_; }
  double tf() const { return tf_; }
  int nx() const { return static_cast<int>(states_.cols()); }
  int nu() const { return static_cast<int>(controls_.cols()); }
  /// Times of the mesh points.
  const VectorXd& times() const { return times_; }
  /// States at the mesh points (points x nx).
  const MatrixXd& states() const { return states_; }
  /// Controls at the mesh points (points x nu); NaN rows where a point has no control.
  const MatrixXd& controls() const { return controls_; }
  bool has_control(int point) const { return has_control_[static_cast<std::size_t>(point)]; }
  const VectorXd& parameters() const { return parameters_; }
  /// Dynamics f(x, u, p, t) at the mesh points (points x nx; zero controls where a point has none).
  const MatrixXd& derivatives() const { return derivatives_; }
  /// The first point of mesh interval k (k = intervals(): the final point); interval k spans
  /// the points first_point(k) .. first_point(k + 1).
  int first_point(int k) const { return first_point_[static_cast<std::size_t>(k)]; }

  /// State at time t in [t0, tf].
  /// @throws BoundsError when t is outside the horizon.
  VectorXd state(double t) const {
    const int k = interval_of(t);
    const int a = first_point_[k], b = first_point_[k + 1];
    switch (method_) {
      case Method::Trapezoidal: {
        const double s = (t - times_[a]) / (times_[b] - times_[a]);
        return ((1 - s) * states_.row(a) + s * states_.row(b)).transpose();
      }
      case Method::HermiteSimpson: {
        const double h = times_[b] - times_[a], s = (t - times_[a]) / h;
        const double h00 = 2 * s * s * s - 3 * s * s + 1, h10 = s * s * s - 2 * s * s + s;
        const double h01 = -2 * s * s * s + 3 * s * s, h11 = s * s * s - s * s;
        return (h00 * states_.row(a) + h10 * h * derivatives_.row(a) + h01 * states_.row(b) +
                h11 * h * derivatives_.row(b))
            .transpose();
      }
      case Method::Radau: return lagrange_rows(states_, a, b + 1, t);
    }
    return {};
  }

  /// Control at time t in [t0, tf].
  /// @throws BoundsError when t is outside the horizon.
  VectorXd control(double t) const {
    const int k = interval_of(t);
    const int a = first_point_[k], b = first_point_[k + 1];
    switch (method_) {
      case Method::Trapezoidal: {
        const double s = (t - times_[a]) / (times_[b] - times_[a]);
        return ((1 - s) * controls_.row(a) + s * controls_.row(b)).transpose();
      }
      case Method::HermiteSimpson: {
        const double s = (t - times_[a]) / (times_[b] - times_[a]);
        const double la = 2 * (s - 0.5) * (s - 1), lm = -4 * s * (s - 1), lb = 2 * s * (s - 0.5);
        return (la * controls_.row(a) + lm * controls_.row(a + 1) + lb * controls_.row(b))
            .transpose();
      }
      case Method::Radau: return lagrange_rows(controls_, a, b, t);
    }
    return {};
  }

  /// Mesh intervals (0 for an empty solution).
  int intervals() const {
    return breakpoints_.empty() ? 0 : static_cast<int>(breakpoints_.size()) - 1;
  }

  /// The points whose controls define the control interpolant of mesh interval k (the one
  /// control() evaluates): Radau the interval's N collocation points, Hermite-Simpson its
  /// ends and midpoint, trapezoidal its ends.
  /// @throws BoundsError when k is not in [0, intervals())
  std::vector<int> control_points(int k) const {
    TIDE_CHECK(k >= 0 && k < intervals(), BoundsError,
               "solution: interval " << k << "; expected 0 to " << intervals() - 1);
    const int a = first_point_[k], b = first_point_[k + 1];
    switch (method_) {
      case Method::Trapezoidal: return {a, b};
      case Method::HermiteSimpson: return {a, a + 1, b};
      case Method::Radau: break;
    }
    std::vector<int> points;
    for (int pt = a; pt < b; ++pt) points.push_back(pt);
    return points;
  }

  /// This solution as a guess for another solve (any mesh or method).
  ocp::Guess as_guess() const {
    Solution copy = *this;
    return ocp::Guess::from_function(
        [copy](double t, VectorXd& x, VectorXd& u) {
          const double tc = std::clamp(t, copy.t0_, copy.tf_);
          x = copy.state(tc);
          u = copy.control(tc);
        },
        t0_, tf_, parameters_);
  }

  /// CSV: a header `t,x0..,u0..` then one row per mesh point (empty control
  /// cells where a point has no control).
  void write_csv(std::ostream& out) const {
    out << "t";
    for (int k = 0; k < nx(); ++k) out << ",x" << k;
    for (int k = 0; k < nu(); ++k) out << ",u" << k;
    out << "\n" << std::setprecision(17);
    for (int pt = 0; pt < times_.size(); ++pt) {
      out << times_[pt];
      for (int k = 0; k < nx(); ++k) out << "," << states_(pt, k);
      for (int k = 0; k < nu(); ++k) {
        out << ",";
        if (has_control(pt)) out << controls_(pt, k);
      }
      out << "\n";
    }
  }

  /// JSON: {"method", "t0", "tf", "parameters", "t", "x" (rows per point), "u" (null where none)}.
  void write_json(std::ostream& out) const {
    auto number = [&](double v) {
      if (std::isfinite(v)) out << v;
      else out << "null";
    };
    out << std::setprecision(17) << "{\"method\":\"" << transcription::to_string(method_)
        << "\",\"t0\":";
    number(t0_);
    out << ",\"tf\":";
    number(tf_);
    out << ",\"parameters\":[";
    for (int k = 0; k < parameters_.size(); ++k) {
      if (k) out << ",";
      number(parameters_[k]);
    }
    out << "],\"t\":[";
    for (int pt = 0; pt < times_.size(); ++pt) {
      if (pt) out << ",";
      number(times_[pt]);
    }
    out << "],\"x\":[";
    for (int pt = 0; pt < times_.size(); ++pt) {
      out << (pt ? ",[" : "[");
      for (int k = 0; k < nx(); ++k) {
        if (k) out << ",";
        number(states_(pt, k));
      }
      out << "]";
    }
    out << "],\"u\":[";
    for (int pt = 0; pt < times_.size(); ++pt) {
      if (pt) out << ",";
      if (!has_control(pt)) {
        out << "null";
        continue;
      }
      out << "[";
      for (int k = 0; k < nu(); ++k) {
        if (k) out << ",";
        number(controls_(pt, k));
      }
      out << "]";
    }
    out << "]}";
  }

 private:
  int interval_of(double t) const {
    const double span = tf_ - t0_, slack = 1e-12 * std::max(1.0, std::abs(span));
    TIDE_CHECK(t >= t0_ - slack && t <= tf_ + slack, BoundsError,
               "solution: time " << t << " is outside the horizon [" << t0_ << ", " << tf_ << "]");
    const double tau = std::clamp((t - t0_) / span, 0.0, 1.0);
    const auto it = std::upper_bound(breakpoints_.begin(), breakpoints_.end(), tau);
    const int k = static_cast<int>(it - breakpoints_.begin()) - 1;
    return std::clamp(k, 0, static_cast<int>(breakpoints_.size()) - 2);
  }

  /// Lagrange interpolation at t of rows [begin, end) of `values`.
  VectorXd lagrange_rows(const MatrixXd& values, int begin, int end, double t) const {
    const int m = end - begin;
    VectorXd pts(m);
    std::vector<VectorXd> vals;
    for (int j = 0; j < m; ++j) {
      pts[j] = times_[begin + j];
      vals.push_back(values.row(begin + j).transpose());
    }
    return transcription::lagrange_interpolate(pts, transcription::barycentric_weights(pts), vals, t);
  }

  Method method_ = Method::Trapezoidal;
  double t0_ = 0, tf_ = 0;
  VectorXd times_, parameters_;
  MatrixXd states_, derivatives_, controls_;
  std::vector<bool> has_control_;
  std::vector<double> breakpoints_;
  std::vector<int> first_point_;
};

}  // namespace tide
