/// @file sym_dual2_math.hpp
/// @brief The math functions of `SymDual2<N>` (roots, exponentials, powers, trigonometric,
///        hyperbolic, error function, abs/hypot/min/max, rounding, classification), each as
///        f, f', f'' through the chain rules of sym_dual2.hpp, found by argument-dependent lookup.
///
/// Layer: ad (uses ad/sym_dual2.hpp, <cmath>). Singular points follow dual_math.hpp (see
/// sym_dual2.hpp). See docs/math/duals.md.
#pragma once

#include <cmath>
#include <limits>
#include <numbers>
#include <type_traits>

#include "tide/ad/sym_dual2.hpp"

namespace tide::ad {

// ---- roots, exponentials, logarithms (f, f', f'') ---------------------------------------

// sqrt: s, 1/(2s), -f'/(2a)
template <int N>
SymDual2<N> sqrt(const SymDual2<N>& x) {
  const double s = std::sqrt(x.a);
  const double f1 = 0.5 / s;
  return detail::sym_unary(s, f1, -0.5 * f1 / x.a, x);
}
// cbrt: c, 1/(3c^2), -(2/3) f'/a
template <int N>
SymDual2<N> cbrt(const SymDual2<N>& x) {
  const double c = std::cbrt(x.a);
  const double f1 = 1.0 / (3.0 * (c * c));
  return detail::sym_unary(c, f1, -(2.0 / 3.0) * f1 / x.a, x);
}
// exp: e, e, e
template <int N>
SymDual2<N> exp(const SymDual2<N>& x) {
  const double e = std::exp(x.a);
  return detail::sym_unary(e, e, e, x);
}
// expm1: expm1(a), exp(a), exp(a)
template <int N>
SymDual2<N> expm1(const SymDual2<N>& x) {
  const double e = std::expm1(x.a);
  return detail::sym_unary(e, e + 1.0, e + 1.0, x);
}
// log: log a, 1/a, -1/a^2
template <int N>
SymDual2<N> log(const SymDual2<N>& x) {
  const double f1 = 1.0 / x.a;
  return detail::sym_unary(std::log(x.a), f1, -(f1 * f1), x);
}
// log1p: log1p a, 1/(1+a), -1/(1+a)^2
template <int N>
SymDual2<N> log1p(const SymDual2<N>& x) {
  const double f1 = 1.0 / (1.0 + x.a);
  return detail::sym_unary(std::log1p(x.a), f1, -(f1 * f1), x);
}
// log10: log10 a, 1/(a ln 10), -f'/a
template <int N>
SymDual2<N> log10(const SymDual2<N>& x) {
  const double f1 = 1.0 / (std::numbers::ln10 * x.a);
  return detail::sym_unary(std::log10(x.a), f1, -f1 / x.a, x);
}

// ---- powers -----------------------------------------------------------------------------

// pow(x, p) for a number p: p == 0 the constant 1, p == 1 x itself; otherwise
// a^p, p a^(p-1), p (p-1) a^(p-2) (at a = 0 the non-finite partials keep zero directions 0).
template <int N, class S>
requires std::is_arithmetic_v<S> SymDual2<N> pow(const SymDual2<N>& x, S p) {
  const double q = static_cast<double>(p);
  if (q == 0.0) return SymDual2<N>(1.0);
  if (q == 1.0) return x;
  return detail::sym_unary(std::pow(x.a, q), q * std::pow(x.a, q - 1.0),
                           q * (q - 1.0) * std::pow(x.a, q - 2.0), x);
}

// pow(f, y) for a number base f (Ceres jet.h cases, as dual_math.hpp): f == 0 and y > 0 the
// constant 0; f < 0 and y integer: NaN along the directions y depends on; otherwise
// f^y, f^y log f, f^y log^2 f.
template <int N, class S>
requires std::is_arithmetic_v<S> SymDual2<N> pow(S base, const SymDual2<N>& y) {
  const double f = static_cast<double>(base);
  if (f == 0.0 && y.a > 0.0) return SymDual2<N>(0.0);
  const double p = std::pow(f, y.a);
  if (f < 0.0 && y.a == std::floor(y.a)) return detail::sym_nan_along(SymDual2<N>(p), y);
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
  const double a = x.a, b = y.a;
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
  const double s = std::sin(x.a), c = std::cos(x.a);
  return detail::sym_unary(s, c, -s, x);
}
template <int N>
SymDual2<N> cos(const SymDual2<N>& x) {
  const double s = std::sin(x.a), c = std::cos(x.a);
  return detail::sym_unary(c, -s, -c, x);
}
// tan: t, 1 + t^2, 2 t (1 + t^2)
template <int N>
SymDual2<N> tan(const SymDual2<N>& x) {
  const double t = std::tan(x.a);
  const double f1 = 1.0 + t * t;
  return detail::sym_unary(t, f1, 2.0 * t * f1, x);
}
// asin: d = 1/sqrt(1 - a^2), f'' = a d^3
template <int N>
SymDual2<N> asin(const SymDual2<N>& x) {
  const double d = 1.0 / std::sqrt((1.0 - x.a) * (1.0 + x.a));
  return detail::sym_unary(std::asin(x.a), d, x.a * d * d * d, x);
}
// acos: -d, -a d^3
template <int N>
SymDual2<N> acos(const SymDual2<N>& x) {
  const double d = 1.0 / std::sqrt((1.0 - x.a) * (1.0 + x.a));
  return detail::sym_unary(std::acos(x.a), -d, -x.a * d * d * d, x);
}
// atan: 1/(1 + a^2), -2 a f'^2
template <int N>
SymDual2<N> atan(const SymDual2<N>& x) {
  const double f1 = 1.0 / (1.0 + x.a * x.a);
  return detail::sym_unary(std::atan(x.a), f1, -2.0 * x.a * f1 * f1, x);
}
// atan2(y, x), r2 = x^2 + y^2: fy = x/r2, fx = -y/r2, fyy = -2xy/r2^2, fxx = 2xy/r2^2,
// fxy = (y^2 - x^2)/r2^2; NaN along dependent directions at 0/0
template <int N>
SymDual2<N> atan2(const SymDual2<N>& y, const SymDual2<N>& x) {
  const double a = y.a, b = x.a;
  const double inv = 1.0 / (a * a + b * b);
  const double inv2 = inv * inv;
  return detail::sym_binary(std::atan2(a, b), b * inv, -a * inv, -2.0 * a * b * inv2,
                            (a * a - b * b) * inv2, 2.0 * a * b * inv2, y, x);
}
template <int N, class S>
requires std::is_arithmetic_v<S> SymDual2<N> atan2(const SymDual2<N>& y, S x) {
  const double a = y.a, b = static_cast<double>(x);
  const double inv = 1.0 / (a * a + b * b);
  return detail::sym_unary(std::atan2(a, b), b * inv, -2.0 * a * b * inv * inv, y);
}
template <int N, class S>
requires std::is_arithmetic_v<S> SymDual2<N> atan2(S y, const SymDual2<N>& x) {
  const double a = static_cast<double>(y), b = x.a;
  const double inv = 1.0 / (a * a + b * b);
  return detail::sym_unary(std::atan2(a, b), -a * inv, 2.0 * a * b * inv * inv, x);
}

// ---- hyperbolic -----------------------------------------------------------------------------

template <int N>
SymDual2<N> sinh(const SymDual2<N>& x) {
  const double s = std::sinh(x.a), c = std::cosh(x.a);
  return detail::sym_unary(s, c, s, x);
}
template <int N>
SymDual2<N> cosh(const SymDual2<N>& x) {
  const double s = std::sinh(x.a), c = std::cosh(x.a);
  return detail::sym_unary(c, s, c, x);
}
// tanh: t, 1 - t^2, -2 t (1 - t^2)
template <int N>
SymDual2<N> tanh(const SymDual2<N>& x) {
  const double t = std::tanh(x.a);
  const double f1 = 1.0 - t * t;
  return detail::sym_unary(t, f1, -2.0 * t * f1, x);
}
// asinh: d = 1/sqrt(a^2 + 1), -a d^3
template <int N>
SymDual2<N> asinh(const SymDual2<N>& x) {
  const double d = 1.0 / std::sqrt(x.a * x.a + 1.0);
  return detail::sym_unary(std::asinh(x.a), d, -x.a * d * d * d, x);
}
// acosh: d = 1/sqrt(a^2 - 1), -a d^3
template <int N>
SymDual2<N> acosh(const SymDual2<N>& x) {
  const double d = 1.0 / std::sqrt((x.a - 1.0) * (x.a + 1.0));
  return detail::sym_unary(std::acosh(x.a), d, -x.a * d * d * d, x);
}
// atanh: 1/(1 - a^2), 2 a f'^2
template <int N>
SymDual2<N> atanh(const SymDual2<N>& x) {
  const double f1 = 1.0 / ((1.0 - x.a) * (1.0 + x.a));
  return detail::sym_unary(std::atanh(x.a), f1, 2.0 * x.a * f1 * f1, x);
}

// ---- error function -------------------------------------------------------------------------

// erf: (2/sqrt(pi)) exp(-a^2), -2 a f'
template <int N>
SymDual2<N> erf(const SymDual2<N>& x) {
  const double f1 = 2.0 * std::numbers::inv_sqrtpi * std::exp(-(x.a * x.a));
  return detail::sym_unary(std::erf(x.a), f1, -2.0 * x.a * f1, x);
}
template <int N>
SymDual2<N> erfc(const SymDual2<N>& x) {
  const double f1 = -2.0 * std::numbers::inv_sqrtpi * std::exp(-(x.a * x.a));
  return detail::sym_unary(std::erfc(x.a), f1, -2.0 * x.a * f1, x);
}

// ---- piecewise: abs, hypot, min, max ----------------------------------------------------------

// |x|: the sign times x; at 0 the zero subgradient (all derivatives 0); NaN in, NaN out
template <int N>
SymDual2<N> abs(const SymDual2<N>& x) {
  if (x.a < 0.0) return -x;
  if (x.a > 0.0) return x;
  if (x.a == 0.0) return SymDual2<N>(0.0);
  return SymDual2<N>(std::numeric_limits<double>::quiet_NaN());
}
template <int N>
SymDual2<N> fabs(const SymDual2<N>& x) {
  return abs(x);
}
// hypot(x, y), h = hypot(a, b): a/h, b/h, b^2/h^3, -ab/h^3, a^2/h^3; at h = 0 all zero
template <int N>
SymDual2<N> hypot(const SymDual2<N>& x, const SymDual2<N>& y) {
  const double a = x.a, b = y.a;
  const double h = std::hypot(a, b);
  if (h == 0.0) return SymDual2<N>(0.0);
  const double inv = 1.0 / h;
  const double inv3 = inv * inv * inv;
  return detail::sym_binary(h, a * inv, b * inv, b * b * inv3, -a * b * inv3, a * a * inv3, x, y);
}
template <int N, class S>
requires std::is_arithmetic_v<S> SymDual2<N> hypot(const SymDual2<N>& x, S y) {
  const double a = x.a, b = static_cast<double>(y);
  const double h = std::hypot(a, b);
  if (h == 0.0) return SymDual2<N>(0.0);
  const double inv = 1.0 / h;
  return detail::sym_unary(h, a * inv, b * b * inv * inv * inv, x);
}
template <int N, class S>
requires std::is_arithmetic_v<S> SymDual2<N> hypot(S x, const SymDual2<N>& y) {
  return hypot(y, x);
}

// max / min: the argument selected by value (a tie returns the first, as std::max/min)
template <int N>
SymDual2<N> max(const SymDual2<N>& x, const SymDual2<N>& y) {
  return (x < y) ? y : x;
}
template <int N, class S>
requires std::is_arithmetic_v<S> SymDual2<N> max(const SymDual2<N>& x, S s) {
  return (x < static_cast<double>(s)) ? SymDual2<N>(s) : x;
}
template <int N, class S>
requires std::is_arithmetic_v<S> SymDual2<N> max(S s, const SymDual2<N>& y) {
  return (static_cast<double>(s) < y) ? y : SymDual2<N>(s);
}
template <int N>
SymDual2<N> min(const SymDual2<N>& x, const SymDual2<N>& y) {
  return (y < x) ? y : x;
}
template <int N, class S>
requires std::is_arithmetic_v<S> SymDual2<N> min(const SymDual2<N>& x, S s) {
  return (static_cast<double>(s) < x) ? SymDual2<N>(s) : x;
}
template <int N, class S>
requires std::is_arithmetic_v<S> SymDual2<N> min(S s, const SymDual2<N>& y) {
  return (y < static_cast<double>(s)) ? y : SymDual2<N>(s);
}

// ---- rounding: zero derivatives ---------------------------------------------------------------

template <int N>
SymDual2<N> floor(const SymDual2<N>& x) {
  return SymDual2<N>(std::floor(x.a));
}
template <int N>
SymDual2<N> ceil(const SymDual2<N>& x) {
  return SymDual2<N>(std::ceil(x.a));
}
template <int N>
SymDual2<N> round(const SymDual2<N>& x) {
  return SymDual2<N>(std::round(x.a));
}

// ---- classification: value and every derivative -------------------------------------------------

template <int N>
bool isfinite(const SymDual2<N>& x) {
  if (!std::isfinite(x.a)) return false;
  for (int i = 0; i < N; ++i)
    if (!std::isfinite(x.grad[i])) return false;
  for (int k = 0; k < SymDual2<N>::packed; ++k)
    if (!std::isfinite(x.hess[k])) return false;
  return true;
}
template <int N>
bool isinf(const SymDual2<N>& x) {
  if (std::isinf(x.a)) return true;
  for (int i = 0; i < N; ++i)
    if (std::isinf(x.grad[i])) return true;
  for (int k = 0; k < SymDual2<N>::packed; ++k)
    if (std::isinf(x.hess[k])) return true;
  return false;
}
template <int N>
bool isnan(const SymDual2<N>& x) {
  if (std::isnan(x.a)) return true;
  for (int i = 0; i < N; ++i)
    if (std::isnan(x.grad[i])) return true;
  for (int k = 0; k < SymDual2<N>::packed; ++k)
    if (std::isnan(x.hess[k])) return true;
  return false;
}

}  // namespace tide::ad
