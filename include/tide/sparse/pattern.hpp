/// @file pattern.hpp
/// @brief Sparsity patterns in coordinate form, built once from the terms'
/// entries: sorted by (row, column), duplicates merged, with O(log) lookup.
///
/// Layer: sparse (uses core).
#pragma once

#include <algorithm>
#include <utility>
#include <vector>

#include "tide/core/error.hpp"
#include "tide/core/types.hpp"

namespace tide::sparse {

/// A fixed sparsity pattern: nonzero k sits at (rows()[k], cols()[k]); entries
/// are sorted by row, then column (compressed-row order).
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
    const auto begin = cols_.begin() + row_start_[static_cast<std::size_t>(r)];
    const auto end = cols_.begin() + row_start_[static_cast<std::size_t>(r) + 1];
    const auto it = std::lower_bound(begin, end, c);
    return (it != end && *it == c) ? static_cast<Index>(it - cols_.begin()) : -1;
  }

 private:
  Index n_rows_ = 0, n_cols_ = 0;
  std::vector<Index> rows_, cols_;
  std::vector<Index> row_start_;
};

}  // namespace tide::sparse
