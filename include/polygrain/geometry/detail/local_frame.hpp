// SPDX-License-Identifier: MIT
// Private: copies of vertex lists shifted to a nearby origin. Every geometric computation of polygrain works
// relative to a vertex of its input (Box2D's "shift to the origin for round-off"), so that coordinates 10⁶ ℓ
// from the world origin give the same overlaps, areas and moments as near it.
#pragma once

#include <cstddef>

#include "polygrain/core/vec2.hpp"
#include "polygrain/detail/small_vector.hpp"

namespace polygrain::geometry::detail {

/// Inline capacity of every per-polygon scratch buffer: Voronoi cells have 3–12 vertices.
inline constexpr std::size_t inline_vertices = 16;

template <class S>
using local_points = polygrain::detail::small_vector<vec2<S>, inline_vertices>;

template <class S>
void shift_into(vec2<S> const* v, std::size_t n, vec2<S> const& origin, local_points<S>& out) {
  out.resize(n);
  for (std::size_t k = 0; k < n; ++k) out[k] = v[k] - origin;
}

/// v[0..n) relative to v[0].
template <class S>
class small_local_points {
 public:
  small_local_points(vec2<S> const* v, std::size_t n) { shift_into(v, n, v[0], m_points); }
  vec2<S> const* data() const noexcept { return m_points.data(); }

 private:
  local_points<S> m_points;
};

}  // namespace polygrain::geometry::detail
