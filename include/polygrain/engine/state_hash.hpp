// SPDX-License-Identifier: MIT
// state_hash(bodies): a 64-bit FNV-1a hash of the exact bits of every body's position, angle and velocities.
// Two runs with equal hashes are bitwise identical; the determinism regression test stores one per scalar.
#pragma once

#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>

#include "polygrain/core/body_store.hpp"

namespace polygrain::engine {

namespace detail {
struct fnv1a {
  std::uint64_t h = 0xcbf29ce484222325ull;
  template <class T>
  void add(T const& v) noexcept {
    unsigned char bytes[sizeof(T)];
    std::memcpy(bytes, &v, sizeof(T));
    // x87 long double: 10 significant bytes, the rest is padding with unspecified contents.
    constexpr std::size_t n =
        std::is_same_v<T, long double> && std::numeric_limits<long double>::digits == 64 ? 10 : sizeof(T);
    for (std::size_t k = 0; k < n; ++k) {
      h ^= bytes[k];
      h *= 0x100000001b3ull;
    }
  }
};
}  // namespace detail

template <class S>
std::uint64_t state_hash(body_store<S> const& b) noexcept {
  detail::fnv1a f;
  for (std::size_t i = 0; i < b.size(); ++i) {
    f.add(b.x[i].x());
    f.add(b.x[i].y());
    f.add(b.theta[i]);
    f.add(b.v[i].x());
    f.add(b.v[i].y());
    f.add(b.omega[i]);
  }
  return f.h;
}

}  // namespace polygrain::engine
