// SPDX-License-Identifier: MIT
// state_hash(bodies): a 64-bit FNV-1a hash of the exact bits of every body's position, angle and velocities.
// Two runs with equal hashes are bitwise identical; the determinism regression test stores one per scalar.
#pragma once

#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>

#include "polygrain/core/body_store.hpp"
#include "polygrain/detail/fnv1a.hpp"

namespace polygrain::engine {

namespace detail {
using polygrain::detail::fnv1a;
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
