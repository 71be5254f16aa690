/// @file nlp.hpp
/// @brief The NLP concept: what a nonlinear program offers a solver.
///
/// Layer: nlp (uses core). Problem form:
///   min f(x)  s.t.  g_l <= g(x) <= g_u,  x_l <= x <= x_u,
/// with the constraint Jacobian in coordinate form and the Hessian of the
/// Lagrangian sigma f + lambda^T g as its lower triangle (row >= column), the
/// form Ipopt expects. Structures are fixed for the lifetime of the NLP.
#pragma once

#include <concepts>
#include <span>

#include "tide/core/types.hpp"

namespace tide::nlp {

template <class N>
concept Nlp = requires(N& nlp, const N& cnlp, std::span<const double> x, std::span<double> out,
                       std::span<double> out2, std::span<Index> rows, std::span<Index> cols,
                       double sigma, std::span<const double> lambda) {
  { cnlp.variables() } -> std::convertible_to<Index>;
  { cnlp.constraints() } -> std::convertible_to<Index>;
  cnlp.variable_bounds(out, out2);
  cnlp.constraint_bounds(out, out2);
  cnlp.initial_point(out);
  { nlp.objective(x) } -> std::convertible_to<double>;
  nlp.gradient(x, out);
  nlp.constraint_values(x, out);
  { cnlp.jacobian_nonzeros() } -> std::convertible_to<Index>;
  cnlp.jacobian_structure(rows, cols);
  nlp.jacobian_values(x, out);
  { cnlp.hessian_nonzeros() } -> std::convertible_to<Index>;
  cnlp.hessian_structure(rows, cols);
  nlp.hessian_values(x, sigma, lambda, out);
};

}  // namespace tide::nlp
