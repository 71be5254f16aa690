/// @file compose.hpp
/// @brief Local differentiation of a sub-model: evaluates a small function
/// y (M inputs) -> K outputs with duals of width M only, then chains its exact
/// local derivatives into the caller's wide scalar.
///
/// Layer: ad (uses dual, sym_dual2, sparsity). Why: a node function of width W (e.g. 11
/// for the FOWT) often calls an expensive sub-model of few inputs (a mooring
/// network of 3, a rotor table of 2). Evaluating the sub-model at width W costs
/// O(W) per operation (first order) and O(W^2) (nested duals); evaluating it at
/// width M and composing costs O(M) and O(M^2) per operation plus one chain
/// rule, exact to rounding:
///   first order   d f_k / d z_b = sum_i J_ki dy_i/dz_b
///   second order  d2 f_k / dz_a dz_b = sum_i J_ki d2y_i/dz_a dz_b
///                                    + sum_ij H_kij dy_i/dz_a dy_j/dz_b.
/// The function must be a generic callable taking `const std::array<S, M>&` and
/// returning `std::array<S, K>` for every scalar S of tide (double, Dual,
/// Dual2, SymDual2, SparsityScalar, Taped); with SymDual2 the sub-model is evaluated with
/// SymDual2<M>, with Taped it is recorded like the rest of the function.
#pragma once

#include <array>
#include <type_traits>

#include "tide/ad/dual.hpp"
#include "tide/ad/sparsity.hpp"
#include "tide/ad/sym_dual2.hpp"
#include "tide/ad/tape.hpp"

namespace tide::ad {

namespace detail {
template <class X>
struct IsDual2 : std::false_type {};
template <int N>
struct IsDual2<Dual<Dual<double, N>, N>> : std::true_type {};
template <class X>
struct IsSparsity : std::false_type {};
template <int N>
struct IsSparsity<SparsityScalar<N>> : std::true_type {};
}  // namespace detail

/// f(y) for y of scalar T, with f differentiated locally at width M.
template <int M, class T, class F>
auto compose(const F& f, const std::array<T, M>& y) {
  if constexpr (std::is_arithmetic_v<T> || detail::IsTaped<T>::value) {
    return f(y);  // a Taped sub-model is recorded like the rest of the function
  } else if constexpr (detail::IsDual2<T>::value) {
    constexpr int N = T::width;
    using Local = Dual2<M>;
    std::array<Local, M> yl;
    for (int i = 0; i < M; ++i) yl[i] = Local(Dual<double, M>(value(y[i]), i), i);
    const auto out = f(yl);
    constexpr int K = static_cast<int>(std::tuple_size_v<std::decay_t<decltype(out)>>);
    std::array<T, K> r;
    for (int k = 0; k < K; ++k) {
      const Local& o = out[k];
      T& rk = r[k];
      rk.a.a = o.a.a;
      for (int b = 0; b < N; ++b) {
        double s = 0;
        for (int i = 0; i < M; ++i) s += o.a.v[i] * y[i].a.v[b];
        rk.a.v[b] = s;
      }
      for (int a = 0; a < N; ++a) {
        double s = 0;
        for (int i = 0; i < M; ++i) s += o.a.v[i] * y[i].v[a].a;
        rk.v[a].a = s;
        // H_kij dy_i/dz_a, reused for every b.
        std::array<double, M> hy{};
        for (int j = 0; j < M; ++j)
          for (int i = 0; i < M; ++i) hy[j] += o.v[i].v[j] * y[i].v[a].a;
        for (int b = 0; b < N; ++b) {
          double t = 0;
          for (int i = 0; i < M; ++i) t += o.a.v[i] * y[i].v[a].v[b] + hy[i] * y[i].a.v[b];
          rk.v[a].v[b] = t;
        }
      }
    }
    return r;
  } else if constexpr (detail::IsSymDual2<T>::value) {
    constexpr int N = T::width;
    using Local = SymDual2<M>;
    std::array<Local, M> yl;
    for (int i = 0; i < M; ++i) yl[i] = Local(y[i].a, i);
    const auto out = f(yl);
    constexpr int K = static_cast<int>(std::tuple_size_v<std::decay_t<decltype(out)>>);
    std::array<T, K> r;
    for (int k = 0; k < K; ++k) {
      const Local& o = out[k];
      T& rk = r[k];
      rk.a = o.a;
      for (int b = 0; b < N; ++b) {
        double s = 0;
        for (int i = 0; i < M; ++i) s += o.grad[i] * y[i].grad[b];
        rk.grad[b] = s;
      }
      for (int a = 0; a < N; ++a) {
        // ht[j] = sum_i H_kij dy_i/dz_a, reused for every b <= a.
        std::array<double, M> ht{};
        for (int j = 0; j < M; ++j)
          for (int i = 0; i < M; ++i) ht[j] += o.hessian(i, j) * y[i].grad[a];
        const int row = T::index(a, 0);
        for (int b = 0; b <= a; ++b) rk.hess[row + b] = 0.0;
        for (int i = 0; i < M; ++i) {
          const double gi = o.grad[i], hj = ht[i];
          for (int b = 0; b <= a; ++b)
            rk.hess[row + b] += gi * y[i].hess[row + b] + hj * y[i].grad[b];
        }
      }
    }
    return r;
  } else if constexpr (detail::IsDual<T>::value) {
    static_assert(std::is_same_v<typename T::value_type, double>,
                  "tide::ad::compose: first-order duals must have double values (Dual<double, N>); "
                  "nested duals must be Dual2<N> = Dual<Dual<double, N>, N>");
    constexpr int N = T::width;
    using Local = Dual<double, M>;
    std::array<Local, M> yl;
    for (int i = 0; i < M; ++i) yl[i] = Local(y[i].a, i);
    const auto out = f(yl);
    constexpr int K = static_cast<int>(std::tuple_size_v<std::decay_t<decltype(out)>>);
    std::array<T, K> r;
    for (int k = 0; k < K; ++k) {
      r[k].a = out[k].a;
      for (int b = 0; b < N; ++b) {
        double s = 0;
        for (int i = 0; i < M; ++i) s += out[k].v[i] * y[i].v[b];
        r[k].v[b] = s;
      }
    }
    return r;
  } else if constexpr (detail::IsSparsity<T>::value) {
    // Local pattern of f, then the outer pattern by the chain rule's structure:
    // linear terms carry y_i's own pattern, local Hessian pairs add y_i x y_j.
    using Local = SparsityScalar<M>;
    std::array<Local, M> yl;
    for (int i = 0; i < M; ++i) yl[i] = Local::variable(value(y[i]), i);
    const auto out = f(yl);
    constexpr int K = static_cast<int>(std::tuple_size_v<std::decay_t<decltype(out)>>);
    std::array<T, K> r;
    for (int k = 0; k < K; ++k) {
      T acc(0.0);
      for (int i = 0; i < M; ++i) {
        if (out[k].depends_on(i)) acc = acc + y[i];
        for (int j = 0; j <= i; ++j)
          if (out[k].hessian_pair(i, j)) acc = acc + y[i] * y[j];
      }
      r[k] = acc * 0.0 + out[k].value();  // keeps the structure, sets the value
    }
    return r;
  } else {
    static_assert(std::is_arithmetic_v<T>,
                  "tide::ad::compose: unsupported scalar; expected double, Dual<double, N>, "
                  "Dual2<N>, SymDual2<N>, SparsityScalar<N> or Taped<N>");
  }
}

}  // namespace tide::ad
