/// @file node_colouring.hpp
/// @brief The seeds of a node term's derivative passes, from its structural pattern: the
///        column colouring of its Jacobian block (one direction per colour), the Hessian slots
///        (the inputs in a nonzero second derivative; the others are constants of that pass)
///        and the star colouring of the slots (the tangents of forward-over-reverse), with
///        where each Hessian entry is read from.
///
/// Layer: sparse (uses sparse/colouring.hpp, core/error.hpp).
#pragma once

#include <array>
#include <bitset>
#include <cstddef>
#include <utility>
#include <vector>

#include "tide/core/error.hpp"
#include "tide/sparse/colouring.hpp"

namespace tide::sparse {

/// Column colouring of a node Jacobian block of W inputs.
template <int W>
struct NodeJacobianColouring {
  std::array<int, W> colour{};  ///< colour of each input, -1: not differentiated
  int colours = 0;
};

/// Colours the columns of the block `pattern` (output o depends on input a) over the inputs
/// that some node maps to a variable (`used`).
template <int W, std::size_t Outs>
NodeJacobianColouring<W> colour_node_jacobian(const std::array<std::bitset<W>, Outs>& pattern,
                                              const std::array<bool, W>& used) {
  std::vector<std::vector<int>> rows(Outs);
  for (std::size_t o = 0; o < Outs; ++o)
    for (int a = 0; a < W; ++a)
      if (pattern[o][a] && used[a]) rows[o].push_back(a);
  const ColumnColouring colouring = colour_columns(rows, W);
  NodeJacobianColouring<W> r;
  for (int a = 0; a < W; ++a) r.colour[a] = colouring.colour[a];
  r.colours = colouring.colours;
  return r;
}

/// Hessian slots and star colouring of a node Lagrangian of W inputs.
template <int W>
struct NodeHessianColouring {
  std::array<int, W> slot{};         ///< slot of each input, -1: a constant of the pass
  int inputs = 0;                    ///< inputs with a slot
  std::array<int, W> star_colour{};  ///< star colour of each input, -1: a constant
  int colours = 0;                   ///< colours of the star colouring
  /// Entry (a, b), b <= a, of the block is (H S)(row slot, colour) at source[a * W + b]
  /// ({-1, -1}: not in the pattern).
  std::vector<std::pair<int, int>> source;
};

/// Slots (inputs in a nonzero second derivative, in input order, among `used`) and the star
/// colouring of their (symmetric) pattern.
/// @throws Error if the star colouring cannot recover an entry (an internal error).
template <int W>
NodeHessianColouring<W> colour_node_hessian(const std::array<std::bitset<W>, W>& pattern,
                                            const std::array<bool, W>& used) {
  NodeHessianColouring<W> r;
  for (int a = 0; a < W; ++a) {
    bool nonlinear = false;
    for (int b = 0; b < W; ++b) nonlinear = nonlinear || (pattern[a][b] && used[b]);
    r.slot[a] = (nonlinear && used[a]) ? r.inputs++ : -1;
  }
  std::vector<std::vector<int>> adjacency(static_cast<std::size_t>(r.inputs));
  for (int a = 0; a < W; ++a)
    for (int b = 0; b < W; ++b)
      if (a != b && r.slot[a] >= 0 && r.slot[b] >= 0 && pattern[a][b])
        adjacency[static_cast<std::size_t>(r.slot[a])].push_back(r.slot[b]);
  const StarColouring star = colour_star(adjacency);
  r.colours = star.colours;
  for (int a = 0; a < W; ++a)
    r.star_colour[a] = r.slot[a] >= 0 ? star.colour[static_cast<std::size_t>(r.slot[a])] : -1;
  r.source.assign(static_cast<std::size_t>(W * W), {-1, -1});
  for (int a = 0; a < W; ++a)
    for (int b = 0; b <= a; ++b)
      if (pattern[a][b] && r.slot[a] >= 0 && r.slot[b] >= 0) {
        const auto [row, colour] = star_source(adjacency, star, r.slot[a], r.slot[b]);
        TIDE_CHECK(row >= 0, Error,
                   "TranscribedNlp: internal error: the star colouring of the node Hessian "
                   "cannot recover entry ("
                       << a << ", " << b << ")");
        r.source[static_cast<std::size_t>(a * W + b)] = {row, colour};
      }
  return r;
}

}  // namespace tide::sparse
