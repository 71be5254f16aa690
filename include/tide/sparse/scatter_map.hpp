/// @file scatter_map.hpp
/// @brief Scatter maps from the slots of a term's local derivative block to the
/// global nonzeros, with the coefficient (transcription weight times scaling)
/// baked in, computed once per mesh.
///
/// Layer: sparse (uses core). Applying a map is one fused multiply-add per
/// entry and allocates nothing.
#pragma once

#include <vector>

#include "tide/core/types.hpp"

namespace tide::sparse {

/// One scatter entry: global[target] += coefficient * local[source].
struct ScatterEntry {
  int source;
  Index target;
  double coefficient;
};

/// Scatter entries grouped by term (node): the entries of term i are
/// entries[offsets[i] .. offsets[i+1]).
class ScatterMap {
 public:
  void begin_term() { offsets_.push_back(static_cast<Index>(entries_.size())); }
  void add(int source, Index target, double coefficient) {
    entries_.push_back(ScatterEntry{source, target, coefficient});
  }
  void finish() { offsets_.push_back(static_cast<Index>(entries_.size())); }

  /// global[target] += coefficient * local[source] for every entry of term i.
  void apply(int term, const double* local, double* global) const {
    const Index end = offsets_[static_cast<std::size_t>(term) + 1];
    for (Index k = offsets_[static_cast<std::size_t>(term)]; k < end; ++k) {
      const ScatterEntry& e = entries_[static_cast<std::size_t>(k)];
      global[e.target] += e.coefficient * local[e.source];
    }
  }

  Index size() const { return static_cast<Index>(entries_.size()); }
  int terms() const { return offsets_.empty() ? 0 : static_cast<int>(offsets_.size()) - 1; }

 private:
  std::vector<ScatterEntry> entries_;
  std::vector<Index> offsets_;
};

}  // namespace tide::sparse
