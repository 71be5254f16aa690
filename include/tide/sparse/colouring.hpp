/// @file colouring.hpp
/// @brief Column colouring of a small sparse block (Curtis, Powell and Reid 1974): columns
/// that share no row get the same colour, so one directional derivative per colour gives
/// the whole block (column compression of a forward-mode Jacobian).
///
/// Layer: sparse (uses core). Setup-time code for node blocks of at most a few dozen
/// columns; it allocates and is not meant for evaluation loops.
#pragma once

#include <algorithm>
#include <numeric>
#include <utility>
#include <vector>

#include "tide/core/error.hpp"

namespace tide::sparse {

/// A colouring of the columns of a block.
struct ColumnColouring {
  std::vector<int> colour;  ///< colour of each column, -1 for a column with no entries
  int colours = 0;          ///< number of colours used
};

/// Greedy distance-2 colouring of the columns of a block given by its rows (each row the list
/// of its column indices in [0, columns)): two columns sharing a row get different colours.
/// Columns with no entries get colour -1. Tries the natural order and the largest-degree-first
/// order and keeps the one with fewer colours (the natural order on a tie).
/// @throws SizeError when a column index is outside [0, columns).
inline ColumnColouring colour_columns(const std::vector<std::vector<int>>& rows, int columns) {
  std::vector<std::vector<int>> rows_of(static_cast<std::size_t>(columns));
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (int c : rows[r]) {
      TIDE_CHECK(c >= 0 && c < columns, SizeError,
                 "colour_columns: row " << r << " has column " << c << "; expected 0 <= column < "
                                        << columns);
      rows_of[static_cast<std::size_t>(c)].push_back(static_cast<int>(r));
    }
  auto greedy = [&](const std::vector<int>& order) {
    ColumnColouring out;
    out.colour.assign(static_cast<std::size_t>(columns), -1);
    // used[r] lists the colours already taken in row r.
    std::vector<std::vector<int>> used(rows.size());
    for (int c : order) {
      const auto& rs = rows_of[static_cast<std::size_t>(c)];
      if (rs.empty()) continue;
      int k = 0;
      for (;; ++k) {
        bool free = true;
        for (int r : rs) {
          const auto& u = used[static_cast<std::size_t>(r)];
          if (std::find(u.begin(), u.end(), k) != u.end()) {
            free = false;
            break;
          }
        }
        if (free) break;
      }
      out.colour[static_cast<std::size_t>(c)] = k;
      out.colours = std::max(out.colours, k + 1);
      for (int r : rs) used[static_cast<std::size_t>(r)].push_back(k);
    }
    return out;
  };
  std::vector<int> order(static_cast<std::size_t>(columns));
  std::iota(order.begin(), order.end(), 0);
  ColumnColouring best = greedy(order);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return rows_of[static_cast<std::size_t>(a)].size() > rows_of[static_cast<std::size_t>(b)].size();
  });
  ColumnColouring other = greedy(order);
  if (other.colours < best.colours) best = std::move(other);
  return best;
}

/// True when no two columns of the same colour share a row and every column with an entry
/// has a colour in [0, colours).
inline bool is_valid_colouring(const std::vector<std::vector<int>>& rows,
                               const ColumnColouring& colouring) {
  for (const auto& row : rows) {
    std::vector<int> seen;
    for (int c : row) {
      const int k = colouring.colour[static_cast<std::size_t>(c)];
      if (k < 0 || k >= colouring.colours) return false;
      if (std::find(seen.begin(), seen.end(), k) != seen.end()) return false;
      seen.push_back(k);
    }
  }
  return true;
}

}  // namespace tide::sparse

namespace tide::sparse {

/// A star colouring of a symmetric pattern and how to read its entries from H S, where
/// S(i, k) = 1 when colour(i) == k (one Hessian-times-vector product per colour).
struct StarColouring {
  std::vector<int> colour;  ///< colour of each vertex (every vertex gets one)
  int colours = 0;          ///< number of colours used
};

/// Greedy star colouring (Gebremedhin, Manne and Pothen 2005, "What color is your Jacobian?",
/// sec. 4.2) of the graph of a symmetric pattern: `adjacency[i]` lists the j != i with
/// H(i, j) != 0. Adjacent vertices get different colours and every path on four vertices uses
/// at least three colours, so each H(i, j) is read directly from H S (star_source). Vertices
/// without neighbours get colour 0. For node blocks (a few dozen vertices): every candidate is
/// checked against all paths through the vertex. Tries the natural and the largest-degree-first
/// order and keeps the one with fewer colours (the natural order on a tie).
/// @throws SizeError when a neighbour index is outside [0, n) or a vertex is its own neighbour.
inline StarColouring colour_star(const std::vector<std::vector<int>>& adjacency) {
  const int n = static_cast<int>(adjacency.size());
  for (int i = 0; i < n; ++i)
    for (int j : adjacency[static_cast<std::size_t>(i)])
      TIDE_CHECK(j >= 0 && j < n && j != i, SizeError,
                 "colour_star: vertex " << i << " has neighbour " << j
                                        << "; expected 0 <= neighbour < " << n << " and != " << i);
  const auto nb = [&](int i) -> const std::vector<int>& {
    return adjacency[static_cast<std::size_t>(i)];
  };
  auto greedy = [&](const std::vector<int>& order) {
    StarColouring out;
    out.colour.assign(static_cast<std::size_t>(n), -1);
    const auto c = [&](int i) { return out.colour[static_cast<std::size_t>(i)]; };
    // Colour k is allowed for v when no neighbour has it and no path on four coloured vertices
    // through v alternates two colours: v-a-b-d (c(b) == k, c(d) == c(a)) or a-v-b-d
    // (c(a) == c(b), c(d) == k), d distinct from the others.
    auto allowed = [&](int v, int k) {
      for (int a : nb(v))
        if (c(a) == k) return false;
      for (int a : nb(v)) {
        if (c(a) < 0) continue;
        for (int b : nb(a)) {
          if (b == v || c(b) != k) continue;
          for (int d : nb(b))
            if (d != a && d != v && c(d) == c(a)) return false;
        }
        for (int b : nb(v)) {
          if (b == a || c(b) != c(a)) continue;
          for (int d : nb(b))
            if (d != a && d != v && c(d) == k) return false;
        }
      }
      return true;
    };
    for (int v : order) {
      int k = 0;
      while (!allowed(v, k)) ++k;
      out.colour[static_cast<std::size_t>(v)] = k;
      out.colours = std::max(out.colours, k + 1);
    }
    return out;
  };
  std::vector<int> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  StarColouring best = greedy(order);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return nb(a).size() > nb(b).size(); });
  StarColouring other = greedy(order);
  if (other.colours < best.colours) best = std::move(other);
  return best;
}

/// Where H(i, j) is in H S for a star colouring: {row, colour} with H(i, j) = (H S)(row, colour).
/// The diagonal is (i, colour(i)); an off-diagonal entry is (i, colour(j)) when j is the only
/// neighbour of i with that colour, else (j, colour(i)). Returns {-1, -1} when neither holds
/// (the colouring is not a star colouring of this pattern).
inline std::pair<int, int> star_source(const std::vector<std::vector<int>>& adjacency,
                                       const StarColouring& colouring, int i, int j) {
  const auto c = [&](int v) { return colouring.colour[static_cast<std::size_t>(v)]; };
  if (i == j) return {i, c(i)};
  auto only = [&](int row, int col) {
    for (int w : adjacency[static_cast<std::size_t>(row)])
      if (w != col && c(w) == c(col)) return false;
    return true;
  };
  if (only(i, j)) return {i, c(j)};
  if (only(j, i)) return {j, c(i)};
  return {-1, -1};
}

}  // namespace tide::sparse
