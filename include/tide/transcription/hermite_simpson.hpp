/// @file hermite_simpson.hpp
/// @brief Hermite-Simpson direct collocation in separated form (Betts 2010, sec. 4.6).
///
/// Layer: transcription. Each interval [tau_k, tau_k+1] of length h has a
/// midpoint m with its own state and control variables, and two defects:
///   X_m - (X_k + X_k+1)/2 - (h/8)(F_k - F_k+1) = 0           (Hermite interpolation)
///   X_k+1 - X_k - (h/6)(F_k + 4 F_m + F_k+1) = 0             (Simpson quadrature)
/// with F = (tf - t0) f. States are cubic Hermite per interval, controls
/// quadratic through (u_k, u_m, u_k+1); fourth order accurate on smooth problems.
#pragma once

#include "tide/transcription/structure.hpp"

namespace tide::transcription {

inline Structure hermite_simpson_structure(const Mesh& mesh) {
  Structure s;
  s.method = Method::HermiteSimpson;
  s.breakpoints = mesh.breakpoints();
  const int K = mesh.intervals();
  s.points.resize(static_cast<std::size_t>(2 * K + 1));
  s.quadrature_weights.assign(s.points.size(), 0.0);
  for (int k = 0; k < K; ++k) {
    const double h = mesh.length(k);
    const int a = 2 * k, m = 2 * k + 1, b = 2 * k + 2;
    s.points[a] = Point{mesh.breakpoint(k), true, k};
    s.points[m] = Point{mesh.breakpoint(k) + h / 2, true, k};
    s.interval_first_point.push_back(a);
    s.quadrature_weights[a] += h / 6;
    s.quadrature_weights[m] += 4 * h / 6;
    s.quadrature_weights[b] += h / 6;
    s.defects.push_back(Defect{{{m, 1.0}, {a, -0.5}, {b, -0.5}}, {{a, -h / 8}, {b, h / 8}}});
    s.defects.push_back(Defect{{{b, 1.0}, {a, -1.0}}, {{a, -h / 6}, {m, -4 * h / 6}, {b, -h / 6}}});
  }
  s.points[2 * K] = Point{1.0, true, K - 1};
  s.interval_first_point.push_back(2 * K);
  return s;
}

}  // namespace tide::transcription
