/// @file trapezoidal.hpp
/// @brief Trapezoidal direct collocation (Betts 2010, sec. 4.5; Kelly 2017).
///
/// Layer: transcription. On each interval [tau_k, tau_k+1] of length h_k:
///   X_k+1 - X_k - (h_k / 2) (F_k + F_k+1) = 0,   F = (tf - t0) f.
/// States and controls live at the K+1 breakpoints; the running cost uses the
/// trapezoidal rule. Second order accurate; controls are piecewise linear.
#pragma once

#include "tide/transcription/structure.hpp"

namespace tide::transcription {

inline Structure trapezoidal_structure(const Mesh& mesh) {
  Structure s;
  s.method = Method::Trapezoidal;
  s.breakpoints = mesh.breakpoints();
  const int K = mesh.intervals();
  s.points.resize(static_cast<std::size_t>(K + 1));
  s.quadrature_weights.assign(static_cast<std::size_t>(K + 1), 0.0);
  for (int k = 0; k <= K; ++k) {
    s.points[k] = Point{mesh.breakpoint(k), true, k < K ? k : K - 1};
    s.interval_first_point.push_back(k);
  }
  for (int k = 0; k < K; ++k) {
    const double h = mesh.length(k);
    s.quadrature_weights[k] += h / 2;
    s.quadrature_weights[k + 1] += h / 2;
    s.defects.push_back(Defect{{{k + 1, 1.0}, {k, -1.0}}, {{k, -h / 2}, {k + 1, -h / 2}}});
  }
  return s;
}

}  // namespace tide::transcription
