/// @file second_order_inputs.hpp
/// @brief The evaluation point and the two inner quantities of 3 inputs that the tests of the
/// second-order scalars share (tests/ad/sym_dual2_test.cpp, tests/ad/tape_test.cpp): each has
/// a nonzero gradient and Hessian, and a value near c, so that f(inner_u(z, c)) probes f at c.
#pragma once

#include <array>

namespace tide::test {

inline constexpr std::array<double, 3> kSecondOrderZ0{0.11, -0.23, 0.31};

template <class T>
T inner_u(const std::array<T, 3>& z, double c) {
  return c + 0.3 * z[0] - 0.2 * z[1] * z[2] + 0.1 * z[2] * z[2] - 0.03;
}
template <class T>
T inner_v(const std::array<T, 3>& z, double c) {
  return c - 0.25 * z[1] + 0.15 * z[0] * z[2] + 0.05 * z[0] * z[0] + 0.06;
}

}  // namespace tide::test
