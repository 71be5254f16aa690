/// @file scalar_traits.hpp
/// @brief `ScalarTraits<T>`: what code generic over tide's scalars may ask of one: its
///        derivative order, its width, how to seed input i, and its value (a double; four
///        lanes for Dual<Pack4, N>). `ad::value(x)` gives the same double for every scalar.
///
/// Layer: ad (uses ad/dual.hpp, ad/pack.hpp, ad/sym_dual2.hpp, ad/tape.hpp, ad/sparsity.hpp).
///
/// Why: code that must treat the scalars differently (an implicit function lifted by Newton
/// steps needs one step per derivative order; a term loader seeds its inputs) asks these
/// traits, never the name of a member (a test for a member `a` also matches the first-order
/// `Dual<Pack4, N>`, whose value is not a double, and misses nothing that tells it the order).
///
/// | scalar            | order | seed(v, i)                          |
/// |-------------------|-------|-------------------------------------|
/// | arithmetic        | 0     | v                                   |
/// | Dual<double, N>   | 1     | Dual(v, i)                          |
/// | Dual<Pack4, N>    | 1     | Dual(v, i) (v in every lane)        |
/// | Dual2<N>          | 2     | Dual2(Dual(v, i), i)                |
/// | SymDual2<N>       | 2     | SymDual2(v, i)                      |
/// | Taped<N>          | 2     | none (inputs come from Tape::input) |
/// | SparsityScalar<N> | 2     | SparsityScalar::variable(v, i)      |
///
/// SparsityScalar counts as second order because it records the pattern of second
/// derivatives; Taped because one reverse sweep of its tape gives the Hessian.
#pragma once

#include <type_traits>

#include "tide/ad/dual.hpp"
#include "tide/ad/pack.hpp"
#include "tide/ad/sparsity.hpp"
#include "tide/ad/sym_dual2.hpp"
#include "tide/ad/tape.hpp"

namespace tide::ad {

/// Traits of one of tide's scalars; specialised below for each of them.
template <class T>
struct ScalarTraits {
  static_assert(std::is_arithmetic_v<T>,
                "tide::ad::ScalarTraits<T>: T is not a scalar of tide; expected an arithmetic "
                "type, Dual<double, N>, Dual<Pack4, N>, Dual2<N>, SymDual2<N>, Taped<N> or "
                "SparsityScalar<N>");
  static constexpr int order = 0;  ///< highest derivative the scalar carries exactly
  static constexpr int width = 0;  ///< number of inputs it differentiates along
  static constexpr T seed(double v, int) { return static_cast<T>(v); }
  static constexpr double value(T x) { return static_cast<double>(x); }
};

template <int N>
struct ScalarTraits<Dual<double, N>> {
  static constexpr int order = 1;
  static constexpr int width = N;
  static constexpr Dual<double, N> seed(double v, int i) { return Dual<double, N>(v, i); }
  static constexpr double value(const Dual<double, N>& x) { return x.a; }
};

template <int N>
struct ScalarTraits<Dual<Pack4, N>> {
  static constexpr int order = 1;
  static constexpr int width = N;
  static Dual<Pack4, N> seed(double v, int i) { return Dual<Pack4, N>(Pack4(v), i); }
  static Pack4 value(const Dual<Pack4, N>& x) { return x.a; }  ///< one value per lane
};

template <int N>
struct ScalarTraits<Dual<Dual<double, N>, N>> {
  static constexpr int order = 2;
  static constexpr int width = N;
  static constexpr Dual2<N> seed(double v, int i) { return Dual2<N>(Dual<double, N>(v, i), i); }
  static constexpr double value(const Dual2<N>& x) { return x.a.a; }
};

template <int N>
struct ScalarTraits<SymDual2<N>> {
  static constexpr int order = 2;
  static constexpr int width = N;
  static constexpr SymDual2<N> seed(double v, int i) { return SymDual2<N>(v, i); }
  static constexpr double value(const SymDual2<N>& x) { return x.a; }
};

template <int N>
struct ScalarTraits<Taped<N>> {
  static constexpr int order = 2;
  static constexpr int width = N;
  // No seed: an input is recorded on a tape, Tape<N>::input(value, i).
  static constexpr double value(const Taped<N>& x) { return x.v.a; }
};

template <int N>
struct ScalarTraits<SparsityScalar<N>> {
  static constexpr int order = 2;
  static constexpr int width = N;
  static SparsityScalar<N> seed(double v, int i) { return SparsityScalar<N>::variable(v, i); }
  static double value(const SparsityScalar<N>& x) { return x.value(); }
};

/// Highest derivative order T carries exactly: 0 (double), 1 (first-order duals), 2.
template <class T>
inline constexpr int derivative_order_v = ScalarTraits<std::remove_cvref_t<T>>::order;

/// Input i of a function of scalar T at value v (derivative e_i; a double for T = double).
template <class T>
constexpr T seed(double v, int i) {
  return ScalarTraits<T>::seed(v, i);
}

}  // namespace tide::ad
