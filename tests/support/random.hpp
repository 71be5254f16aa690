/// @file random.hpp
/// @brief Reproducible random inputs for tests: uniform doubles from std::mt19937_64, whose
///        sequence the standard fixes, so a seed gives the same points on every platform.
///
/// Layer: tests/support (standard library only).
#pragma once

#include <random>

namespace tide::test {

/// Uniform double in [0, 1): the 53 high bits of one engine word, exactly (unlike
/// std::uniform_real_distribution, whose algorithm the standard leaves open).
inline double uniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

}  // namespace tide::test
