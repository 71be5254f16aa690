/// @file pattern.hpp
/// @brief Sparsity patterns in coordinate form, built once from the terms'
/// entries: sorted by (row, column), duplicates merged, with O(log) lookup;
/// optionally stored in an order of the owner's choosing (reorder).
///
/// Layer: sparse (uses core).
#pragma once

#include <algorithm>
#include <utility>
#include <vector>

#include "tide/core/error.hpp"
#include "tide/core/types.hpp"

namespace tide::sparse {

/// A fixed sparsity pattern: nonzero k sits at (rows()[k], cols()[k]). Built in
/// compressed-row order (by row, then column); reorder() puts the nonzeros in any
/// other order (the order of an evaluation's writes, say), find() follows it.
class Pattern {
 public:
  Pattern() = default;

  /// Builds the pattern of `entries` (any order, duplicates allowed) of a rows x cols matrix.
  Pattern(Index n_rows, Index n_cols, std::vector<std::pair<Index, Index>> entries)
      : n_rows_(n_rows), n_cols_(n_cols) {
    std::sort(entries.begin(), entries.end());
    entries.erase(std::unique(entries.begin(), entries.end()), entries.end());
    row_start_.assign(static_cast<std::size_t>(n_rows) + 1, 0);
    rows_.reserve(entries.size());
    cols_.reserve(entries.size());
    for (auto [r, c] : entries) {
      TIDE_ASSERT(r >= 0 && r < n_rows && c >= 0 && c < n_cols);
      rows_.push_back(r);
      cols_.push_back(c);
      ++row_start_[static_cast<std::size_t>(r) + 1];
    }
    for (std::size_t r = 0; r < static_cast<std::size_t>(n_rows); ++r)
      row_start_[r + 1] += row_start_[r];
  }

  Index nonzeros() const { return static_cast<Index>(rows_.size()); }
  Index n_rows() const { return n_rows_; }
  Index n_cols() const { return n_cols_; }
  const std::vector<Index>& rows() const { return rows_; }
  const std::vector<Index>& cols() const { return cols_; }

  /// Index of the nonzero at (r, c), or -1 when (r, c) is structurally zero.
  Index find(Index r, Index c) const {
    if (r < 0 || r >= n_rows_) return -1;
    const std::vector<Index>& sorted = position_.empty() ? cols_ : csr_cols_;
    const auto begin = sorted.begin() + row_start_[static_cast<std::size_t>(r)];
    const auto end = sorted.begin() + row_start_[static_cast<std::size_t>(r) + 1];
    const auto it = std::lower_bound(begin, end, c);
    if (it == end || *it != c) return -1;
    const auto k = static_cast<Index>(it - sorted.begin());
    return position_.empty() ? k : position_[static_cast<std::size_t>(k)];
  }

  /// Moves nonzero k (of the current order) to index new_position[k]; rows(), cols() and
  /// find() follow. new_position must be a permutation of 0 .. nonzeros()-1.
  void reorder(const std::vector<Index>& new_position) {
    const auto n = rows_.size();
    TIDE_CHECK(new_position.size() == n, SizeError,
               "Pattern::reorder: " << new_position.size() << " positions given for " << n
                                     << " nonzeros");
    std::vector<unsigned char> taken(n, 0);
    for (Index p : new_position) {
      TIDE_CHECK(p >= 0 && static_cast<std::size_t>(p) < n && !taken[static_cast<std::size_t>(p)],
                 Error, "Pattern::reorder: the positions are not a permutation (position "
                            << p << ")");
      taken[static_cast<std::size_t>(p)] = 1;
    }
    if (position_.empty()) {  // first reorder: keep the sorted columns for find()
      csr_cols_ = cols_;
      position_.resize(n);
      for (std::size_t k = 0; k < n; ++k) position_[k] = static_cast<Index>(k);
    }
    for (Index& p : position_) p = new_position[static_cast<std::size_t>(p)];
    std::vector<Index> rows(n), cols(n);
    for (std::size_t k = 0; k < n; ++k) {
      rows[static_cast<std::size_t>(new_position[k])] = rows_[k];
      cols[static_cast<std::size_t>(new_position[k])] = cols_[k];
    }
    rows_ = std::move(rows);
    cols_ = std::move(cols);
  }

 private:
  Index n_rows_ = 0, n_cols_ = 0;
  std::vector<Index> rows_, cols_;
  std::vector<Index> row_start_;
  // After reorder(): the columns in compressed-row order and, for each of those, its index.
  std::vector<Index> csr_cols_, position_;
};

/// The inverse of a permutation given as a storage order, order[new index] = old index:
/// position[old index] = new index, the argument of Pattern::reorder and
/// ScatterMap::remap_targets. order must be a permutation of 0 .. order.size()-1.
inline std::vector<Index> positions_of(const std::vector<Index>& order) {
  std::vector<Index> position(order.size(), -1);
  for (std::size_t i = 0; i < order.size(); ++i) {
    const Index k = order[i];
    TIDE_CHECK(k >= 0 && static_cast<std::size_t>(k) < order.size() &&
                   position[static_cast<std::size_t>(k)] < 0,
               Error, "positions_of: the order is not a permutation (index " << k << " at " << i
                                                                              << ")");
    position[static_cast<std::size_t>(k)] = static_cast<Index>(i);
  }
  return position;
}

}  // namespace tide::sparse
