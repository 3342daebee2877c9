// SPDX-License-Identifier: MIT
// uniform01: the one mapping from std::mt19937_64 output to a uniform number in [0, 1) used by polygrain.
// Written out by hand because std::uniform_real_distribution is implementation-defined (libstdc++, libc++
// and MSVC give different numbers for the same engine state), while the engine's own sequence is fixed by
// the standard. With it, a seed gives the same sample on every platform.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <type_traits>

namespace polygrain {

/// The next number of `engine`, mapped to [0, 1): the top b bits of one 64-bit output, times 2^−b, with
/// b = min(64, digits of S) (53 for double, 24 for float, 64 for x87 long double). Exact: every value is
/// k·2^−b for an integer 0 ≤ k < 2^b, so it never rounds up to 1. Consumes exactly one engine output.
template <class S = double>
S uniform01(std::mt19937_64& engine) {
  static_assert(std::is_floating_point_v<S>, "uniform01: S must be a floating-point type");
  constexpr int bits = std::numeric_limits<S>::digits < 64 ? std::numeric_limits<S>::digits : 64;
  // mt19937_64 is specified with word size 64, so every output is < 2^64 even if uint_fast64_t is wider.
  std::uint64_t const word = static_cast<std::uint64_t>(engine());
  std::uint64_t const top = bits == 64 ? word : (word >> (64 - bits));
  return std::ldexp(static_cast<S>(top), -bits);  // top < 2^bits has at most `bits` digits: converted exactly
}

}  // namespace polygrain
