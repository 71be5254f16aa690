/// @file types.hpp
/// @brief Shared vocabulary types: fixed-size vectors of any scalar, index type.
///
/// Layer: core (depends on Eigen).
#pragma once

#include <Eigen/Core>
#include <cstdint>

namespace tide {

/// Index of a variable, constraint or nonzero in the NLP (Ipopt uses int).
using Index = int;

/// Fixed-size column vector of scalar T (double, Dual, nested Dual, ...).
/// Size 0 is allowed (a problem without parameters has Vec<T, 0>).
template <class T, int n>
using Vec = Eigen::Matrix<T, n, 1>;

/// Dynamic-size vector and matrix of doubles.
using VectorXd = Eigen::VectorXd;
using MatrixXd = Eigen::MatrixXd;

}  // namespace tide
