/// @file width_dispatch.hpp
/// @brief The compile-time widths a node block of width W is evaluated with, and the dispatch
///        from a width found at setup (a colour or input count) to the instantiation for it.
///
/// Layer: nlp (standard library only).
///
/// Why: a Jacobian block needs as many directions as its column colouring has colours, a
/// Hessian block as many as its inputs in a nonzero second derivative; both are known only
/// at setup, but the scalars' widths are template arguments. A few widths <= W are compiled
/// and the count is rounded up to one of them.
#pragma once

#include <array>
#include <type_traits>
#include <utility>

namespace tide::nlp {

/// The widths of the first-order and SymDual2 passes over a node term of W inputs: every width
/// from ceil(W / 2) to W for W <= 8, the even ones and W above (the first-order loops run on
/// pairs of doubles, so an odd width costs about as much as the next even one). A count is
/// rounded up to the next of them (below ceil(W / 2): to the smallest). {widths, how many}.
template <int W>
constexpr auto node_widths() {
  std::array<int, W> w{};
  int n = 0;
  for (int k = (W + 1) / 2; k < W; ++k)
    if (k >= 1 && (W <= 8 || k % 2 == 0)) w[n++] = k;
  w[n++] = W;
  return std::pair{w, n};
}

/// The widths of the Taped<P> of forward-over-reverse: the multiples of 4 below W (whole
/// 32-byte vectors for the tangents), and W.
template <int W>
constexpr auto taped_widths() {
  std::array<int, W> w{};
  int n = 0;
  for (int k = 4; k < W; k += 4) w[n++] = k;
  w[n++] = W;
  return std::pair{w, n};
}

/// The first of Widths() (a list of compile-time widths, widest last) >= needed.
template <auto Widths>
constexpr int width_for(int needed) {
  const auto [w, n] = Widths();
  for (int i = 0; i < n; ++i)
    if (w[i] >= needed) return w[i];
  return w[n - 1];
}

/// f(std::integral_constant<int, w>{}) for the width w of Widths() equal to `width` (the
/// widest when none is).
template <auto Widths, int I = 0, class F>
void with_width(int width, F&& f) {
  constexpr auto widths = Widths();
  if constexpr (I < widths.second) {
    constexpr int w = widths.first[I];
    if (w == width || I + 1 == widths.second) f(std::integral_constant<int, w>{});
    else with_width<Widths, I + 1>(width, std::forward<F>(f));
  }
}

}  // namespace tide::nlp
