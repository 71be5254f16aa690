/// @file alloc_counter.hpp
/// @brief A heap-allocation counter for the benchmark harness: every malloc, calloc,
/// realloc, aligned allocation (and so every operator new, which calls malloc) of the
/// process is counted, with the bytes allocated, the live bytes and their peak.
///
/// Layer: benchmarks. The counting functions are defined in alloc_counter.cpp, which
/// interposes glibc's allocator entry points in the benchmark executable (C libraries such as
/// ADOL-C are counted too). Single-threaded use: the counters are plain integers.
#pragma once

#include <cstddef>

namespace bench::alloc {

/// A snapshot of the counters.
struct Counts {
  std::size_t allocations = 0;  ///< calls that returned new memory (malloc, calloc, realloc, ...)
  std::size_t bytes = 0;        ///< bytes requested by those calls
  std::size_t live = 0;         ///< bytes currently allocated (usable sizes)
  std::size_t peak = 0;         ///< peak of `live` since the last reset_peak()
};

/// The counters now.
Counts now();
/// Sets the peak of live bytes to the current live bytes.
void reset_peak();

}  // namespace bench::alloc
