/// @file sym_dual2.hpp
/// @brief `SymDual2<N>`: a symmetric second-order forward scalar (value, gradient and the packed
///        lower triangle of the Hessian over N inputs), with arithmetic, comparisons and the
///        math functions of dual_math.hpp, found by argument-dependent lookup.
///
/// Layer: ad (uses ad/dual.hpp for the no-init tag, <cmath>). See docs/math/duals.md.
///
/// It gives the same numbers as the nested `Dual2<N> = Dual<Dual<double, N>, N>` (to rounding)
/// with about half the work: Dual2 carries (N + 1)^2 numbers (the gradient twice and both
/// triangles of the Hessian), SymDual2 carries 1 + N + N (N + 1) / 2 (TinyAD's scalar,
/// Schmidt et al. 2022). A product costs N + N (N + 1) / 2 fused updates of four terms each.
///
/// - Seed input i with `SymDual2<N>(z_i, i)`; a constant with `SymDual2<N>(c)`.
/// - Result: `val`, `grad[i]` = dy/dz_i, `hess[index(i, j)]` = d2y/dz_i dz_j for i >= j
///   (`hessian(i, j)` for any order).
/// - `SymDual2<N> x;` leaves the numbers uninitialised, like `double x;` (this is what makes
///   Eigen vectors of it cheap); `SymDual2<N>()`, `SymDual2<N>{}` and `SymDual2<N>(0.0)` are 0.
/// - Comparisons compare values, so model branches work (the derivative of the branch taken).
/// - The value member is `val`, not `a`: code that tells first-order duals apart by an
///   arithmetic member `a` (e.g. to choose the number of Newton steps of an implicit function,
///   one for first order, two for second order) treats it as second order, which it is.
/// - Singular points follow dual_math.hpp: where f' or f'' is not finite, components along
///   directions the argument does not depend on (exact zeros) stay exactly 0; the others are
///   not finite. abs(0), hypot(0, 0) give zero derivatives, floor/ceil/round zero derivatives,
///   pow follows the special cases of Ceres' jet.h (as Dual2 does).
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <type_traits>

#include <tide/ad/chunks.hpp>
#include <tide/ad/dual.hpp>

namespace tide::ad {

/// Value, gradient and packed lower-triangular Hessian over N inputs.
///
/// @tparam N number of inputs (compile-time width), N >= 0.
template <int N>
struct SymDual2 {
  static_assert(N >= 0, "SymDual2<N>: the width N (number of inputs) must be >= 0");

  using value_type = double;
  static constexpr int width = N;
  /// Number of entries of the packed lower triangle, N (N + 1) / 2.
  static constexpr int packed = N * (N + 1) / 2;

  double val;                     ///< value
  std::array<double, N> grad;     ///< gradient, grad[i] = d/dz_i
  std::array<double, packed> hess;  ///< lower triangle, row by row: hess[index(i, j)], i >= j

  /// Position of the pair (i, j), i >= j, in `hess`.
  static constexpr int index(int i, int j) noexcept { return i * (i + 1) / 2 + j; }

  /// Uninitialised (like double); `SymDual2<N>()` and `SymDual2<N>{}` are zero.
  SymDual2() = default;

  /// A constant from any arithmetic scalar; implicit.
  template <class S>
    requires std::is_arithmetic_v<S>
  constexpr SymDual2(S s)  // NOLINT(google-explicit-constructor)
      : val(static_cast<double>(s)), grad(), hess() {}

  /// Input i: value `value`, gradient e_i, zero Hessian.
  /// @throws tide::BoundsError when i is not in [0, N).
  constexpr SymDual2(double value, int i) : val(value), hess() {
    if (i < 0 || i >= N) [[unlikely]] {
      detail::throw_bad_variable_index(i, N);
    }
    if (N >= 8 && !std::is_constant_evaluated()) {
      detail::unit_doubles<N>(grad.data(), i);  // whole chunks (see Dual(value, i))
    } else {
      for (int j = 0; j < N; ++j) grad[static_cast<std::size_t>(j)] = j == i ? 1.0 : 0.0;
    }
  }

  /// Internal: value set, gradient and Hessian left for the caller to write (all of them).
  constexpr SymDual2(double value, detail::NoInitTag) : val(value) {}

  // From N = 8 on, copies move the gradient and the triangle in the 32-byte chunks the
  // arithmetic loads them with (detail::copy_doubles, docs/math/duals.md "Copies and seeds of wide
  // duals"); narrower ones stay trivially copyable.
  static constexpr bool vector_copy = N >= 8;
  SymDual2(const SymDual2&)
    requires(!vector_copy)
  = default;
  SymDual2& operator=(const SymDual2&)
    requires(!vector_copy)
  = default;
  SymDual2(const SymDual2& o)
    requires(vector_copy)
      : val(o.val) {
    detail::copy_doubles<N>(grad.data(), o.grad.data());
    detail::copy_doubles<packed>(hess.data(), o.hess.data());
  }
  SymDual2& operator=(const SymDual2& o)
    requires(vector_copy)
  {
    val = o.val;
    detail::copy_doubles<N>(grad.data(), o.grad.data());
    detail::copy_doubles<packed>(hess.data(), o.hess.data());
    return *this;
  }

  /// d2/dz_i dz_j for any i, j in [0, N).
  constexpr double hessian(int i, int j) const noexcept {
    return i >= j ? hess[static_cast<std::size_t>(index(i, j))]
                  : hess[static_cast<std::size_t>(index(j, i))];
  }

  // ---- compound assignment ------------------------------------------------------------

  constexpr SymDual2& operator+=(const SymDual2& y) {
    val += y.val;
    for (int i = 0; i < N; ++i) grad[i] += y.grad[i];
    for (int k = 0; k < packed; ++k) hess[k] += y.hess[k];
    return *this;
  }
  constexpr SymDual2& operator-=(const SymDual2& y) {
    val -= y.val;
    for (int i = 0; i < N; ++i) grad[i] -= y.grad[i];
    for (int k = 0; k < packed; ++k) hess[k] -= y.hess[k];
    return *this;
  }
  constexpr SymDual2& operator*=(const SymDual2& y) { return *this = *this * y; }
  constexpr SymDual2& operator/=(const SymDual2& y) { return *this = *this / y; }
  constexpr SymDual2& operator+=(double s) {
    val += s;
    return *this;
  }
  constexpr SymDual2& operator-=(double s) {
    val -= s;
    return *this;
  }
  constexpr SymDual2& operator*=(double s) {
    val *= s;
    for (int i = 0; i < N; ++i) grad[i] *= s;
    for (int k = 0; k < packed; ++k) hess[k] *= s;
    return *this;
  }
  constexpr SymDual2& operator/=(double s) { return *this *= (1.0 / s); }

  // ---- unary ----------------------------------------------------------------------------

  friend constexpr SymDual2 operator+(const SymDual2& x) { return x; }
  friend constexpr SymDual2 operator-(const SymDual2& x) {
    SymDual2 r(-x.val, detail::no_init);
    for (int i = 0; i < N; ++i) r.grad[i] = -x.grad[i];
    for (int k = 0; k < packed; ++k) r.hess[k] = -x.hess[k];
    return r;
  }

  // ---- scalar op scalar ---------------------------------------------------------------

  friend constexpr SymDual2 operator+(const SymDual2& x, const SymDual2& y) {
    SymDual2 r(x.val + y.val, detail::no_init);
    for (int i = 0; i < N; ++i) r.grad[i] = x.grad[i] + y.grad[i];
    for (int k = 0; k < packed; ++k) r.hess[k] = x.hess[k] + y.hess[k];
    return r;
  }
  friend constexpr SymDual2 operator-(const SymDual2& x, const SymDual2& y) {
    SymDual2 r(x.val - y.val, detail::no_init);
    for (int i = 0; i < N; ++i) r.grad[i] = x.grad[i] - y.grad[i];
    for (int k = 0; k < packed; ++k) r.hess[k] = x.hess[k] - y.hess[k];
    return r;
  }
  // d(xy) = y dx + x dy;  d2(xy)_ij = y x_ij + x y_ij + x_i y_j + y_i x_j
  friend constexpr SymDual2 operator*(const SymDual2& x, const SymDual2& y) {
    SymDual2 r(x.val * y.val, detail::no_init);
    for (int i = 0; i < N; ++i) r.grad[i] = x.val * y.grad[i] + y.val * x.grad[i];
    for (int i = 0; i < N; ++i) {
      const int row = index(i, 0);
      const double xi = x.grad[i], yi = y.grad[i];
      for (int j = 0; j <= i; ++j)
        r.hess[row + j] = x.val * y.hess[row + j] + y.val * x.hess[row + j] + xi * y.grad[j] +
                          yi * x.grad[j];
    }
    return r;
  }
  // q = x / y:  dq = (dx - q dy) / y;  d2q_ij = (x_ij - q y_ij - y_i q_j - q_i y_j) / y
  friend constexpr SymDual2 operator/(const SymDual2& x, const SymDual2& y) {
    const double inv = 1.0 / y.val;
    SymDual2 r(x.val * inv, detail::no_init);
    for (int i = 0; i < N; ++i) r.grad[i] = (x.grad[i] - r.val * y.grad[i]) * inv;
    for (int i = 0; i < N; ++i) {
      const int row = index(i, 0);
      const double yi = y.grad[i], qi = r.grad[i];
      for (int j = 0; j <= i; ++j)
        r.hess[row + j] =
            (x.hess[row + j] - r.val * y.hess[row + j] - yi * r.grad[j] - qi * y.grad[j]) * inv;
    }
    return r;
  }

  // ---- scalar op double (any arithmetic converts to double) ----------------------------

  friend constexpr SymDual2 operator+(const SymDual2& x, double s) {
    SymDual2 r = x;
    r.val += s;
    return r;
  }
  friend constexpr SymDual2 operator+(double s, const SymDual2& x) { return x + s; }
  friend constexpr SymDual2 operator-(const SymDual2& x, double s) { return x + (-s); }
  friend constexpr SymDual2 operator-(double s, const SymDual2& x) {
    SymDual2 r = -x;
    r.val += s;
    return r;
  }
  friend constexpr SymDual2 operator*(const SymDual2& x, double s) {
    SymDual2 r(x.val * s, detail::no_init);
    for (int i = 0; i < N; ++i) r.grad[i] = x.grad[i] * s;
    for (int k = 0; k < packed; ++k) r.hess[k] = x.hess[k] * s;
    return r;
  }
  friend constexpr SymDual2 operator*(double s, const SymDual2& x) { return x * s; }
  friend constexpr SymDual2 operator/(const SymDual2& x, double s) {
    SymDual2 r(x.val / s, detail::no_init);
    const double inv = 1.0 / s;
    for (int i = 0; i < N; ++i) r.grad[i] = x.grad[i] * inv;
    for (int k = 0; k < packed; ++k) r.hess[k] = x.hess[k] * inv;
    return r;
  }
  // ---- comparisons: values only ---------------------------------------------------------

  friend constexpr bool operator==(const SymDual2& x, const SymDual2& y) { return x.val == y.val; }
  friend constexpr bool operator!=(const SymDual2& x, const SymDual2& y) { return x.val != y.val; }
  friend constexpr bool operator<(const SymDual2& x, const SymDual2& y) { return x.val < y.val; }
  friend constexpr bool operator<=(const SymDual2& x, const SymDual2& y) { return x.val <= y.val; }
  friend constexpr bool operator>(const SymDual2& x, const SymDual2& y) { return x.val > y.val; }
  friend constexpr bool operator>=(const SymDual2& x, const SymDual2& y) { return x.val >= y.val; }
  friend constexpr bool operator==(const SymDual2& x, double s) { return x.val == s; }
  friend constexpr bool operator!=(const SymDual2& x, double s) { return x.val != s; }
  friend constexpr bool operator<(const SymDual2& x, double s) { return x.val < s; }
  friend constexpr bool operator<=(const SymDual2& x, double s) { return x.val <= s; }
  friend constexpr bool operator>(const SymDual2& x, double s) { return x.val > s; }
  friend constexpr bool operator>=(const SymDual2& x, double s) { return x.val >= s; }
  friend constexpr bool operator==(double s, const SymDual2& x) { return s == x.val; }
  friend constexpr bool operator!=(double s, const SymDual2& x) { return s != x.val; }
  friend constexpr bool operator<(double s, const SymDual2& x) { return s < x.val; }
  friend constexpr bool operator<=(double s, const SymDual2& x) { return s <= x.val; }
  friend constexpr bool operator>(double s, const SymDual2& x) { return s > x.val; }
  friend constexpr bool operator>=(double s, const SymDual2& x) { return s >= x.val; }
};

/// Innermost double value.
template <int N>
constexpr double value(const SymDual2<N>& x) noexcept {
  return x.val;
}

namespace detail {

template <class X>
struct IsSymDual2 : std::false_type {};
template <int N>
struct IsSymDual2<SymDual2<N>> : std::true_type {};

/// 0 * anything = 0 (also 0 * inf, 0 * NaN): keeps exact zeros at singular points.
inline double sym_keep_zero(double d, double u) noexcept {
  return (d == 0.0 || u == 0.0) ? 0.0 : d * u;
}

/// y = f(x) with f(a) = f0, f'(a) = f1, f''(a) = f2:
/// grad = f1 x.grad, hess_ij = f1 x.hess_ij + f2 x.grad_i x.grad_j.
template <int N>
SymDual2<N> sym_unary(double f0, double f1, double f2, const SymDual2<N>& x) {
  SymDual2<N> r(f0, no_init);
  if (std::isfinite(f1) && std::isfinite(f2)) [[likely]] {
    for (int i = 0; i < N; ++i) r.grad[i] = f1 * x.grad[i];
    for (int i = 0; i < N; ++i) {
      const int row = SymDual2<N>::index(i, 0);
      const double t = f2 * x.grad[i];
      for (int j = 0; j <= i; ++j) r.hess[row + j] = f1 * x.hess[row + j] + t * x.grad[j];
    }
  } else {
    for (int i = 0; i < N; ++i) r.grad[i] = sym_keep_zero(f1, x.grad[i]);
    for (int i = 0; i < N; ++i) {
      const int row = SymDual2<N>::index(i, 0);
      for (int j = 0; j <= i; ++j)
        r.hess[row + j] =
            sym_keep_zero(f1, x.hess[row + j]) + sym_keep_zero(f2, x.grad[i] * x.grad[j]);
    }
  }
  return r;
}

/// z = f(x, y) with partials fx, fy, fxx, fxy, fyy at (x.val, y.val).
template <int N>
SymDual2<N> sym_binary(double f0, double fx, double fy, double fxx, double fxy, double fyy,
                       const SymDual2<N>& x, const SymDual2<N>& y) {
  SymDual2<N> r(f0, no_init);
  const bool finite = std::isfinite(fx) && std::isfinite(fy) && std::isfinite(fxx) &&
                      std::isfinite(fxy) && std::isfinite(fyy);
  if (finite) [[likely]] {
    for (int i = 0; i < N; ++i) r.grad[i] = fx * x.grad[i] + fy * y.grad[i];
    for (int i = 0; i < N; ++i) {
      const int row = SymDual2<N>::index(i, 0);
      const double ai = fxx * x.grad[i] + fxy * y.grad[i];
      const double bi = fxy * x.grad[i] + fyy * y.grad[i];
      for (int j = 0; j <= i; ++j)
        r.hess[row + j] = fx * x.hess[row + j] + fy * y.hess[row + j] + ai * x.grad[j] +
                          bi * y.grad[j];
    }
  } else {
    const auto k = sym_keep_zero;
    for (int i = 0; i < N; ++i) r.grad[i] = k(fx, x.grad[i]) + k(fy, y.grad[i]);
    for (int i = 0; i < N; ++i) {
      const int row = SymDual2<N>::index(i, 0);
      for (int j = 0; j <= i; ++j)
        r.hess[row + j] = k(fx, x.hess[row + j]) + k(fy, y.hess[row + j]) +
                          k(fxx, x.grad[i] * x.grad[j]) +
                          k(fxy, x.grad[i] * y.grad[j] + y.grad[i] * x.grad[j]) +
                          k(fyy, y.grad[i] * y.grad[j]);
    }
  }
  return r;
}

/// True when the gradient and Hessian are exactly zero (a constant).
template <int N>
bool sym_is_constant(const SymDual2<N>& x) noexcept {
  for (int i = 0; i < N; ++i)
    if (x.grad[i] != 0.0) return false;
  for (int k = 0; k < SymDual2<N>::packed; ++k)
    if (x.hess[k] != 0.0) return false;
  return true;
}

/// x with NaN in every derivative component along which y is not exactly zero (y's changes
/// leave the reals, as pow of a negative base with a varying integer exponent).
template <int N>
SymDual2<N> sym_nan_along(SymDual2<N> x, const SymDual2<N>& y) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int i = 0; i < N; ++i)
    if (y.grad[i] != 0.0) x.grad[i] = nan;
  for (int i = 0; i < N; ++i) {
    const int row = SymDual2<N>::index(i, 0);
    for (int j = 0; j <= i; ++j)
      if (y.grad[i] != 0.0 || y.grad[j] != 0.0 || y.hess[row + j] != 0.0) x.hess[row + j] = nan;
  }
  return x;
}

}  // namespace detail

// s / x: f = s/a, f' = -f/a, f'' = -2 f'/a
template <int N>
SymDual2<N> operator/(double s, const SymDual2<N>& x) {
  const double f = s / x.val;
  const double f1 = -f / x.val;
  return detail::sym_unary(f, f1, -2.0 * f1 / x.val, x);
}

// ---- roots, exponentials, logarithms (f, f', f'') ---------------------------------------

// sqrt: s, 1/(2s), -f'/(2a)
template <int N>
SymDual2<N> sqrt(const SymDual2<N>& x) {
  const double s = std::sqrt(x.val);
  const double f1 = 0.5 / s;
  return detail::sym_unary(s, f1, -0.5 * f1 / x.val, x);
}
// cbrt: c, 1/(3c^2), -(2/3) f'/a
template <int N>
SymDual2<N> cbrt(const SymDual2<N>& x) {
  const double c = std::cbrt(x.val);
  const double f1 = 1.0 / (3.0 * (c * c));
  return detail::sym_unary(c, f1, -(2.0 / 3.0) * f1 / x.val, x);
}
// exp: e, e, e
template <int N>
SymDual2<N> exp(const SymDual2<N>& x) {
  const double e = std::exp(x.val);
  return detail::sym_unary(e, e, e, x);
}
// expm1: expm1(a), exp(a), exp(a)
template <int N>
SymDual2<N> expm1(const SymDual2<N>& x) {
  const double e = std::expm1(x.val);
  return detail::sym_unary(e, e + 1.0, e + 1.0, x);
}
// log: log a, 1/a, -1/a^2
template <int N>
SymDual2<N> log(const SymDual2<N>& x) {
  const double f1 = 1.0 / x.val;
  return detail::sym_unary(std::log(x.val), f1, -(f1 * f1), x);
}
// log1p: log1p a, 1/(1+a), -1/(1+a)^2
template <int N>
SymDual2<N> log1p(const SymDual2<N>& x) {
  const double f1 = 1.0 / (1.0 + x.val);
  return detail::sym_unary(std::log1p(x.val), f1, -(f1 * f1), x);
}
// log10: log10 a, 1/(a ln 10), -f'/a
template <int N>
SymDual2<N> log10(const SymDual2<N>& x) {
  const double f1 = 1.0 / (std::numbers::ln10 * x.val);
  return detail::sym_unary(std::log10(x.val), f1, -f1 / x.val, x);
}

// ---- powers -----------------------------------------------------------------------------

// pow(x, p) for a number p: p == 0 the constant 1, p == 1 x itself; otherwise
// a^p, p a^(p-1), p (p-1) a^(p-2) (at a = 0 the non-finite partials keep zero directions 0).
template <int N, class S>
  requires std::is_arithmetic_v<S>
SymDual2<N> pow(const SymDual2<N>& x, S p) {
  const double q = static_cast<double>(p);
  if (q == 0.0) return SymDual2<N>(1.0);
  if (q == 1.0) return x;
  return detail::sym_unary(std::pow(x.val, q), q * std::pow(x.val, q - 1.0),
                           q * (q - 1.0) * std::pow(x.val, q - 2.0), x);
}

// pow(f, y) for a number base f (Ceres jet.h cases, as dual_math.hpp): f == 0 and y > 0 the
// constant 0; f < 0 and y integer: NaN along the directions y depends on; otherwise
// f^y, f^y log f, f^y log^2 f.
template <int N, class S>
  requires std::is_arithmetic_v<S>
SymDual2<N> pow(S base, const SymDual2<N>& y) {
  const double f = static_cast<double>(base);
  if (f == 0.0 && y.val > 0.0) return SymDual2<N>(0.0);
  const double p = std::pow(f, y.val);
  if (f < 0.0 && y.val == std::floor(y.val)) return detail::sym_nan_along(SymDual2<N>(p), y);
  const double l = std::log(f);
  return detail::sym_unary(p, p * l, p * l * l, y);
}

// pow(x, y), both scalars (Ceres jet.h cases, as dual_math.hpp):
// a == 0, b > 1: the constant 0; a == 0, b == 1: x; a < 0, b integer: pow(x, b) along the
// directions y does not depend on, NaN along the others; otherwise the partials
// fx = b a^(b-1), fy = a^b log a, fxx = b (b-1) a^(b-2), fxy = a^(b-1) (1 + b log a),
// fyy = a^b log^2 a.
template <int N>
SymDual2<N> pow(const SymDual2<N>& x, const SymDual2<N>& y) {
  const double a = x.val, b = y.val;
  if (a == 0.0 && b >= 1.0) {
    if (b > 1.0) return SymDual2<N>(0.0);
    return x;
  }
  if (a < 0.0 && b == std::floor(b)) {
    const SymDual2<N> r = pow(x, b);
    if (detail::sym_is_constant(y)) return r;
    return detail::sym_nan_along(r, y);
  }
  const double p = std::pow(a, b);
  const double pm1 = std::pow(a, b - 1.0);
  const double l = std::log(a);
  return detail::sym_binary(p, b * pm1, p * l, b * (b - 1.0) * std::pow(a, b - 2.0),
                            pm1 * (1.0 + b * l), p * l * l, x, y);
}

// ---- trigonometric ------------------------------------------------------------------------

template <int N>
SymDual2<N> sin(const SymDual2<N>& x) {
  const double s = std::sin(x.val), c = std::cos(x.val);
  return detail::sym_unary(s, c, -s, x);
}
template <int N>
SymDual2<N> cos(const SymDual2<N>& x) {
  const double s = std::sin(x.val), c = std::cos(x.val);
  return detail::sym_unary(c, -s, -c, x);
}
// tan: t, 1 + t^2, 2 t (1 + t^2)
template <int N>
SymDual2<N> tan(const SymDual2<N>& x) {
  const double t = std::tan(x.val);
  const double f1 = 1.0 + t * t;
  return detail::sym_unary(t, f1, 2.0 * t * f1, x);
}
// asin: d = 1/sqrt(1 - a^2), f'' = a d^3
template <int N>
SymDual2<N> asin(const SymDual2<N>& x) {
  const double d = 1.0 / std::sqrt((1.0 - x.val) * (1.0 + x.val));
  return detail::sym_unary(std::asin(x.val), d, x.val * d * d * d, x);
}
// acos: -d, -a d^3
template <int N>
SymDual2<N> acos(const SymDual2<N>& x) {
  const double d = 1.0 / std::sqrt((1.0 - x.val) * (1.0 + x.val));
  return detail::sym_unary(std::acos(x.val), -d, -x.val * d * d * d, x);
}
// atan: 1/(1 + a^2), -2 a f'^2
template <int N>
SymDual2<N> atan(const SymDual2<N>& x) {
  const double f1 = 1.0 / (1.0 + x.val * x.val);
  return detail::sym_unary(std::atan(x.val), f1, -2.0 * x.val * f1 * f1, x);
}
// atan2(y, x), r2 = x^2 + y^2: fy = x/r2, fx = -y/r2, fyy = -2xy/r2^2, fxx = 2xy/r2^2,
// fxy = (y^2 - x^2)/r2^2; NaN along dependent directions at 0/0
template <int N>
SymDual2<N> atan2(const SymDual2<N>& y, const SymDual2<N>& x) {
  const double a = y.val, b = x.val;
  const double inv = 1.0 / (a * a + b * b);
  const double inv2 = inv * inv;
  return detail::sym_binary(std::atan2(a, b), b * inv, -a * inv, -2.0 * a * b * inv2,
                            (a * a - b * b) * inv2, 2.0 * a * b * inv2, y, x);
}
template <int N, class S>
  requires std::is_arithmetic_v<S>
SymDual2<N> atan2(const SymDual2<N>& y, S x) {
  const double a = y.val, b = static_cast<double>(x);
  const double inv = 1.0 / (a * a + b * b);
  return detail::sym_unary(std::atan2(a, b), b * inv, -2.0 * a * b * inv * inv, y);
}
template <int N, class S>
  requires std::is_arithmetic_v<S>
SymDual2<N> atan2(S y, const SymDual2<N>& x) {
  const double a = static_cast<double>(y), b = x.val;
  const double inv = 1.0 / (a * a + b * b);
  return detail::sym_unary(std::atan2(a, b), -a * inv, 2.0 * a * b * inv * inv, x);
}

// ---- hyperbolic -----------------------------------------------------------------------------

template <int N>
SymDual2<N> sinh(const SymDual2<N>& x) {
  const double s = std::sinh(x.val), c = std::cosh(x.val);
  return detail::sym_unary(s, c, s, x);
}
template <int N>
SymDual2<N> cosh(const SymDual2<N>& x) {
  const double s = std::sinh(x.val), c = std::cosh(x.val);
  return detail::sym_unary(c, s, c, x);
}
// tanh: t, 1 - t^2, -2 t (1 - t^2)
template <int N>
SymDual2<N> tanh(const SymDual2<N>& x) {
  const double t = std::tanh(x.val);
  const double f1 = 1.0 - t * t;
  return detail::sym_unary(t, f1, -2.0 * t * f1, x);
}
// asinh: d = 1/sqrt(a^2 + 1), -a d^3
template <int N>
SymDual2<N> asinh(const SymDual2<N>& x) {
  const double d = 1.0 / std::sqrt(x.val * x.val + 1.0);
  return detail::sym_unary(std::asinh(x.val), d, -x.val * d * d * d, x);
}
// acosh: d = 1/sqrt(a^2 - 1), -a d^3
template <int N>
SymDual2<N> acosh(const SymDual2<N>& x) {
  const double d = 1.0 / std::sqrt((x.val - 1.0) * (x.val + 1.0));
  return detail::sym_unary(std::acosh(x.val), d, -x.val * d * d * d, x);
}
// atanh: 1/(1 - a^2), 2 a f'^2
template <int N>
SymDual2<N> atanh(const SymDual2<N>& x) {
  const double f1 = 1.0 / ((1.0 - x.val) * (1.0 + x.val));
  return detail::sym_unary(std::atanh(x.val), f1, 2.0 * x.val * f1 * f1, x);
}

// ---- error function -------------------------------------------------------------------------

// erf: (2/sqrt(pi)) exp(-a^2), -2 a f'
template <int N>
SymDual2<N> erf(const SymDual2<N>& x) {
  const double f1 = 2.0 * std::numbers::inv_sqrtpi * std::exp(-(x.val * x.val));
  return detail::sym_unary(std::erf(x.val), f1, -2.0 * x.val * f1, x);
}
template <int N>
SymDual2<N> erfc(const SymDual2<N>& x) {
  const double f1 = -2.0 * std::numbers::inv_sqrtpi * std::exp(-(x.val * x.val));
  return detail::sym_unary(std::erfc(x.val), f1, -2.0 * x.val * f1, x);
}

// ---- piecewise: abs, hypot, min, max ----------------------------------------------------------

// |x|: the sign times x; at 0 the zero subgradient (all derivatives 0); NaN in, NaN out
template <int N>
SymDual2<N> abs(const SymDual2<N>& x) {
  if (x.val < 0.0) return -x;
  if (x.val > 0.0) return x;
  if (x.val == 0.0) return SymDual2<N>(0.0);
  return SymDual2<N>(std::numeric_limits<double>::quiet_NaN());
}
template <int N>
SymDual2<N> fabs(const SymDual2<N>& x) {
  return abs(x);
}
// hypot(x, y), h = hypot(a, b): a/h, b/h, b^2/h^3, -ab/h^3, a^2/h^3; at h = 0 all zero
template <int N>
SymDual2<N> hypot(const SymDual2<N>& x, const SymDual2<N>& y) {
  const double a = x.val, b = y.val;
  const double h = std::hypot(a, b);
  if (h == 0.0) return SymDual2<N>(0.0);
  const double inv = 1.0 / h;
  const double inv3 = inv * inv * inv;
  return detail::sym_binary(h, a * inv, b * inv, b * b * inv3, -a * b * inv3, a * a * inv3, x, y);
}
template <int N, class S>
  requires std::is_arithmetic_v<S>
SymDual2<N> hypot(const SymDual2<N>& x, S y) {
  const double a = x.val, b = static_cast<double>(y);
  const double h = std::hypot(a, b);
  if (h == 0.0) return SymDual2<N>(0.0);
  const double inv = 1.0 / h;
  return detail::sym_unary(h, a * inv, b * b * inv * inv * inv, x);
}
template <int N, class S>
  requires std::is_arithmetic_v<S>
SymDual2<N> hypot(S x, const SymDual2<N>& y) {
  return hypot(y, x);
}

// max / min: the argument selected by value (a tie returns the first, as std::max/min)
template <int N>
SymDual2<N> max(const SymDual2<N>& x, const SymDual2<N>& y) {
  return (x < y) ? y : x;
}
template <int N, class S>
  requires std::is_arithmetic_v<S>
SymDual2<N> max(const SymDual2<N>& x, S s) {
  return (x < static_cast<double>(s)) ? SymDual2<N>(s) : x;
}
template <int N, class S>
  requires std::is_arithmetic_v<S>
SymDual2<N> max(S s, const SymDual2<N>& y) {
  return (static_cast<double>(s) < y) ? y : SymDual2<N>(s);
}
template <int N>
SymDual2<N> min(const SymDual2<N>& x, const SymDual2<N>& y) {
  return (y < x) ? y : x;
}
template <int N, class S>
  requires std::is_arithmetic_v<S>
SymDual2<N> min(const SymDual2<N>& x, S s) {
  return (static_cast<double>(s) < x) ? SymDual2<N>(s) : x;
}
template <int N, class S>
  requires std::is_arithmetic_v<S>
SymDual2<N> min(S s, const SymDual2<N>& y) {
  return (y < static_cast<double>(s)) ? y : SymDual2<N>(s);
}

// ---- rounding: zero derivatives ---------------------------------------------------------------

template <int N>
SymDual2<N> floor(const SymDual2<N>& x) {
  return SymDual2<N>(std::floor(x.val));
}
template <int N>
SymDual2<N> ceil(const SymDual2<N>& x) {
  return SymDual2<N>(std::ceil(x.val));
}
template <int N>
SymDual2<N> round(const SymDual2<N>& x) {
  return SymDual2<N>(std::round(x.val));
}

// ---- classification: value and every derivative -------------------------------------------------

template <int N>
bool isfinite(const SymDual2<N>& x) {
  if (!std::isfinite(x.val)) return false;
  for (int i = 0; i < N; ++i)
    if (!std::isfinite(x.grad[i])) return false;
  for (int k = 0; k < SymDual2<N>::packed; ++k)
    if (!std::isfinite(x.hess[k])) return false;
  return true;
}
template <int N>
bool isinf(const SymDual2<N>& x) {
  if (std::isinf(x.val)) return true;
  for (int i = 0; i < N; ++i)
    if (std::isinf(x.grad[i])) return true;
  for (int k = 0; k < SymDual2<N>::packed; ++k)
    if (std::isinf(x.hess[k])) return true;
  return false;
}
template <int N>
bool isnan(const SymDual2<N>& x) {
  if (std::isnan(x.val)) return true;
  for (int i = 0; i < N; ++i)
    if (std::isnan(x.grad[i])) return true;
  for (int k = 0; k < SymDual2<N>::packed; ++k)
    if (std::isnan(x.hess[k])) return true;
  return false;
}

}  // namespace tide::ad

namespace tide {
using ad::SymDual2;
}  // namespace tide
