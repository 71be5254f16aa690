/// @file layout.hpp
/// @brief The variable layout of a transcribed problem: the sole owner of NLP
/// variable indices.
///
/// Layer: transcription. Variables are ordered point by point, each point's
/// states then its controls (if it has any), followed by the static
/// parameters, then t0 and tf when they are free:
///   [x_0 u_0 | x_1 u_1 | ... | x_last (u_last) | p | t0 | tf]
/// This interleaving keeps the KKT matrix banded in time.
#pragma once

#include <vector>

#include "tide/core/types.hpp"
#include "tide/transcription/structure.hpp"

namespace tide::transcription {

class Layout {
 public:
  Layout() = default;
  Layout(const Structure& s, int nx, int nu, int np, bool t0_free, bool tf_free)
      : nx_(nx), nu_(nu), np_(np) {
    Index next = 0;
    for (const Point& pt : s.points) {
      x_index_.push_back(next);
      next += nx;
      if (pt.has_control) {
        u_index_.push_back(next);
        next += nu;
      } else {
        u_index_.push_back(-1);
      }
    }
    p_index_ = next;
    next += np;
    t0_index_ = t0_free ? next++ : -1;
    tf_index_ = tf_free ? next++ : -1;
    n_ = next;
  }

  Index variables() const { return n_; }
  int points() const { return static_cast<int>(x_index_.size()); }
  /// Index of state component 0 at point i (components are contiguous).
  Index x(int point) const { return x_index_[static_cast<std::size_t>(point)]; }
  /// Index of control component 0 at point i, or -1 when the point has no control.
  Index u(int point) const { return u_index_[static_cast<std::size_t>(point)]; }
  /// Index of parameter 0.
  Index p() const { return p_index_; }
  /// Index of t0 (-1 when fixed) and of tf (-1 when fixed).
  Index t0() const { return t0_index_; }
  Index tf() const { return tf_index_; }
  int nx() const { return nx_; }
  int nu() const { return nu_; }
  int np() const { return np_; }

 private:
  int nx_ = 0, nu_ = 0, np_ = 0;
  std::vector<Index> x_index_, u_index_;
  Index p_index_ = 0, t0_index_ = -1, tf_index_ = -1, n_ = 0;
};

}  // namespace tide::transcription
