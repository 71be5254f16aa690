/// @file storage_order.hpp
/// @brief The order in which a pattern's nonzeros are stored: that of the first writes of its
///        scatter maps (each term's block then fills one contiguous range, written in
///        sequence), and the interleaved runs of batches of four terms sharing one map.
///
/// Layer: sparse (uses sparse/pattern.hpp, sparse/scatter_map.hpp). docs/math/assembly.md,
/// "Storage order"; docs/math/node-batching.md, "Interleaved storage".
#pragma once

#include <array>
#include <cstddef>
#include <span>
#include <utility>
#include <vector>

#include "tide/core/error.hpp"
#include "tide/core/types.hpp"
#include "tide/sparse/pattern.hpp"
#include "tide/sparse/scatter_map.hpp"

namespace tide::sparse {

namespace detail {
/// Applies order (order[new index] = current index) to the pattern, the constants and the
/// targets of the maps.
inline void apply_storage_order(const std::vector<Index>& order, Pattern& pattern,
                                std::vector<double>& constant, std::span<ScatterMap* const> maps) {
  const std::vector<Index> position = positions_of(order);
  std::vector<double> reordered(order.size());
  for (std::size_t i = 0; i < order.size(); ++i)
    reordered[i] = constant[static_cast<std::size_t>(order[i])];
  pattern.reorder(position);
  constant = std::move(reordered);
  for (ScatterMap* map : maps) map->remap_targets(position);
}
}  // namespace detail

/// Splits each entry's first write from its accumulations (the first write also adds the
/// entry's constant), then stores the nonzeros in the order of the first writes of `writers`
/// (in that order), then the entries only the constant part has.
/// @return the start of that constant tail (entries no map writes).
inline Index store_in_first_write_order(Pattern& pattern, std::vector<double>& constant,
                                        std::span<ScatterMap* const> writers) {
  const auto nnz = static_cast<std::size_t>(pattern.nonzeros());
  std::vector<unsigned char> written(nnz, 0);
  for (ScatterMap* map : writers) map->split_first_writes(written, constant.data());
  std::vector<Index> order;  // order[new index] = compressed-row index
  order.reserve(nnz);
  for (const ScatterMap* map : writers) map->first_write_order(order);
  const auto tail = static_cast<Index>(order.size());
  for (std::size_t k = 0; k < nnz; ++k)
    if (!written[k]) order.push_back(static_cast<Index>(k));
  detail::apply_storage_order(order, pattern, constant, writers);
  return tail;
}

/// Stores the entries of every batch of four terms of `terms` sharing one scatter map
/// interleaved (entry j of lane l at 4 j + l of the batch's run;
/// ScatterMap::interleaved_first_write_order), the runs first, in batch order, then the other
/// terms' ranges in batch order, then the rest as before (its constant tail keeps its place).
/// Only when no entry is written by two terms (ScatterMap::terms_independent). `others` are
/// the other maps writing the pattern (remapped).
/// @return the number of terms stored interleaved (0: nothing changed).
inline int interleave_batches(Pattern& pattern, std::vector<double>& constant, ScatterMap& terms,
                              std::span<ScatterMap* const> others,
                              const std::vector<std::array<int, 4>>& batches, Index tail) {
  if (!terms.terms_independent()) return 0;
  const auto nnz = static_cast<std::size_t>(pattern.nonzeros());
  std::vector<Index> order;  // order[new index] = current index
  order.reserve(nnz);
  std::vector<const std::array<int, 4>*> rest;
  int interleaved = 0;
  for (const std::array<int, 4>& batch : batches) {
    if (batch[3] >= 0 && terms.interleaved_first_write_order(batch, order)) interleaved += 4;
    else rest.push_back(&batch);
  }
  if (interleaved == 0) return 0;
  for (const std::array<int, 4>* batch : rest)
    for (int term : *batch)
      if (term >= 0) terms.first_write_order(term, order);
  std::vector<unsigned char> placed(nnz, 0);
  for (Index k : order) placed[static_cast<std::size_t>(k)] = 1;
  for (std::size_t k = 0; k < nnz; ++k)  // the other maps' entries and the constant tail
    if (!placed[k]) order.push_back(static_cast<Index>(k));
  // The tail (entries no block writes) keeps its place.
  TIDE_ASSERT(tail == pattern.nonzeros() || order[static_cast<std::size_t>(tail)] == tail);
  std::vector<ScatterMap*> maps{&terms};
  maps.insert(maps.end(), others.begin(), others.end());
  detail::apply_storage_order(order, pattern, constant, maps);
  return interleaved;
}

}  // namespace tide::sparse
