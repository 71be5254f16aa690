/// @file radau.hpp
/// @brief Multi-interval Legendre-Gauss-Radau pseudospectral collocation in
/// differential form (Garg et al. 2010, Automatica 46(11); Patterson & Rao
/// 2014, GPOPS-II, ACM TOMS 41(1)).
///
/// Layer: transcription (uses quadrature and Lagrange bases). Interval k of
/// length h_k has N_k LGR collocation nodes s_i in [-1, 1) plus the
/// non-collocated end point s = +1, which is the first point of interval k+1
/// (state continuity by shared variables). With D the N_k x (N_k + 1) Radau
/// differentiation matrix, the defects are
///   sum_j D_ij X_j - (h_k / 2) F_i = 0,   i = 0..N_k-1,   F = (tf - t0) f,
/// and the running cost uses the LGR weights (h_k / 2) w_i. Controls live at the
/// collocation nodes only (the final point has none, as in GPOPS-II). The error
/// decreases exponentially with N_k on smooth problems.
#pragma once

#include "tide/transcription/lagrange.hpp"
#include "tide/transcription/quadrature.hpp"
#include "tide/transcription/structure.hpp"

namespace tide::transcription {

inline Structure radau_structure(const Mesh& mesh) {
  Structure s;
  s.method = Method::Radau;
  s.breakpoints = mesh.breakpoints();
  const int K = mesh.intervals();
  for (int k = 0; k < K; ++k) {
    const int N = mesh.nodes(k);
    const double h = mesh.length(k), tau0 = mesh.breakpoint(k);
    const Quadrature q = legendre_gauss_radau(N);
    const Eigen::MatrixXd D = radau_differentiation_matrix(N);
    const int first = static_cast<int>(s.points.size());
    s.interval_first_point.push_back(first);
    for (int i = 0; i < N; ++i) {
      s.points.push_back(Point{tau0 + h * (q.nodes(i) + 1) / 2, true, k});
      s.quadrature_weights.push_back(h / 2 * q.weights(i));
    }
    for (int i = 0; i < N; ++i) {
      Defect d;
      for (int j = 0; j <= N; ++j) d.states.emplace_back(first + j, D(i, j));
      d.nodes.emplace_back(first + i, -h / 2);
      s.defects.push_back(std::move(d));
    }
  }
  s.points.push_back(Point{1.0, false, K - 1});
  s.quadrature_weights.push_back(0.0);
  s.interval_first_point.push_back(static_cast<int>(s.points.size()) - 1);
  return s;
}

}  // namespace tide::transcription
