/// @file scatter_map.hpp
/// @brief Scatter maps from the slots of a term's local derivative block to the
/// global nonzeros, with the coefficient (transcription weight times scaling)
/// baked in, computed once per mesh.
///
/// Layer: sparse (uses core). Applying a map is one fused multiply-add per
/// entry and allocates nothing. `split_first_writes` + `assign` let an evaluation
/// write each global entry once instead of clearing (or copying a constant part into)
/// the whole output first and adding to it.
#pragma once

#include <algorithm>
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

  /// Reorders the entries of every term so that its first writes come first: an entry is a
  /// first write when no earlier term (in term order, after the terms of maps split before
  /// with the same `written`) and no earlier entry of its term has its target. Marks the
  /// targets in `written` (one flag per global entry). Order of application inside a term
  /// does not change the sums; `apply` stays valid.
  ///
  /// With `base` (the constant part that assign() will be given), the first writes whose
  /// base is nonzero come first: assign() reads base only for them (the others store
  /// coefficient * local), which saves streaming the whole base array through the cache.
  void split_first_writes(std::vector<unsigned char>& written, const double* base = nullptr) {
    firsts_.assign(offsets_.empty() ? 0 : offsets_.size() - 1, 0);
    based_.assign(firsts_.size(), 0);
    std::vector<ScatterEntry> rest, unbased;
    for (std::size_t t = 0; t + 1 < offsets_.size(); ++t) {
      rest.clear();
      unbased.clear();
      const auto begin = entries_.begin() + offsets_[t], end = entries_.begin() + offsets_[t + 1];
      auto out = begin;
      for (auto it = begin; it != end; ++it) {
        unsigned char& w = written[static_cast<std::size_t>(it->target)];
        if (!w) {
          w = 1;
          if (base == nullptr || base[it->target] != 0.0) *out++ = *it;
          else unbased.push_back(*it);
        } else {
          rest.push_back(*it);
        }
      }
      based_[t] = static_cast<Index>(out - begin);
      out = std::copy(unbased.begin(), unbased.end(), out);
      firsts_[t] = static_cast<Index>(out - begin);
      std::copy(rest.begin(), rest.end(), out);
    }
  }

  /// After split_first_writes: global[target] = base[target] + coefficient * local[source] for
  /// the first writes of term i (base == nullptr: 0 + ...; entries split off as having a zero
  /// base: coefficient * local), += for its other entries.
  void assign(int term, const double* local, const double* base, double* global) const {
    const auto t = static_cast<std::size_t>(term);
    const Index begin = offsets_[t], mid = begin + firsts_[t], end = offsets_[t + 1];
    const ScatterEntry* e = entries_.data();
    if (base != nullptr) {
      const Index based = begin + based_[t];
      for (Index k = begin; k < based; ++k)
        global[e[k].target] = base[e[k].target] + e[k].coefficient * local[e[k].source];
      for (Index k = based; k < mid; ++k)
        global[e[k].target] = e[k].coefficient * local[e[k].source];
    } else {
      for (Index k = begin; k < mid; ++k)
        global[e[k].target] = e[k].coefficient * local[e[k].source];
    }
    for (Index k = mid; k < end; ++k) global[e[k].target] += e[k].coefficient * local[e[k].source];
  }

  Index size() const { return static_cast<Index>(entries_.size()); }
  int terms() const { return offsets_.empty() ? 0 : static_cast<int>(offsets_.size()) - 1; }

 private:
  std::vector<ScatterEntry> entries_;
  std::vector<Index> offsets_;
  std::vector<Index> firsts_;  // per term: number of first writes (split_first_writes)
  std::vector<Index> based_;   // per term: first writes that read the base (the leading ones)
};

}  // namespace tide::sparse
