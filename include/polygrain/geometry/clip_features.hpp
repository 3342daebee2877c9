// SPDX-License-Identifier: MIT
// clip_features<S>: what convex_clipper remembers of one pair of polygons between two steps (Box2D-style cached
// features): which edges took part in the clip and by how much the others cleared the other polygon. The engine keeps
// one per candidate pair, next to the pair and not in the contact law's history, and hands it back with the pair's
// relative motion since; the clipper then skips the bounding filters (docs/geometry.md, "Warm start").
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>

namespace polygrain::geometry {

template <class S>
struct clip_features {
  enum class kind : std::uint8_t {
    none,       ///< nothing cached (first contact, box-disjoint, containment, polygons above 16 vertices)
    clipped,    ///< relevant/active hold the edges that took part; the others clear the other polygon by slack
    separated,  ///< an edge of one polygon separated the other's bounding box by slack
  };
  kind state = kind::none;
  std::uint32_t relevant = 0;  ///< bit k: edge k of a (a_k → a_{k+1}) may cross b
  std::uint32_t active = 0;    ///< bit e: edge e of b may hold a vertex of a outside its half-plane
  /// The smallest distance by which an excluded edge cleared the other polygon (its vertices when clipped, its
  /// bounding box when separated) beyond the filter's round-off margin when the features were recorded (+∞: nothing
  /// was excluded). While the relative motion of the
  /// two polygons since then moves no vertex by half of it, every excluded edge still has the other polygon strictly
  /// on its inner side (clipped) or outer side (separated), and the clip computed from the cached edges is the one the
  /// full filters would give, bit for bit.
  S slack = std::numeric_limits<S>::infinity();
  /// Set by every call: true when the features were (re)recorded by this call, false when they were reused. The
  /// caller measures the motion from the poses of the last recording.
  bool fresh = false;

  /// The capacity of the bit masks (one bit per edge). convex_clipper caches only polygons of up to 16 vertices
  /// (the size of its stack buffers); larger ones are clipped in full, state none.
  static constexpr std::size_t max_vertices = 32;
};

}  // namespace polygrain::geometry
