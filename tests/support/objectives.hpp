/// @file objectives.hpp
/// @brief Standard objectives of the optimiser tests (CMA-ES, co-design drivers).
///
/// Layer: tests/support (uses Eigen/Core).
#pragma once

#include <Eigen/Core>

namespace tide::test {

/// Rosenbrock's function sum_i 100 (x_i^2 - x_{i+1})^2 + (x_i - 1)^2, the chained form of
/// Hansen's benchmark set: minimum 0 at (1, ..., 1), a curved valley that needs the
/// covariance to adapt.
inline double rosenbrock(const Eigen::VectorXd& x) {
  double s = 0.0;
  for (Eigen::Index i = 0; i + 1 < x.size(); ++i) {
    const double a = x[i] * x[i] - x[i + 1];
    const double b = x[i] - 1.0;
    s += 100.0 * a * a + b * b;
  }
  return s;
}

}  // namespace tide::test
