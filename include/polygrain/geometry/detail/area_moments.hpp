// SPDX-License-Identifier: MIT
// Private: area, centroid and second moments of a simple CCW polygon, shared by the mass properties of a
// body and by the overlap polygon of a contact (whose principal axis gives the fallback contact line).
#pragma once

#include <cstddef>

#include "polygrain/core/vec2.hpp"

namespace polygrain::geometry::detail {

template <class S>
struct area_moments {
  S area{};            ///< signed: > 0 for counter-clockwise vertices
  vec2<S> centroid{};  ///< in the frame of the input points
  S ixx{}, iyy{}, ixy{};  ///< ∫x², ∫y², ∫xy dA about the centroid (only if requested)
};

/// Two passes, both exact for polygons: the second one works relative to the centroid so that the second
/// moments do not suffer the cancellation of the parallel-axis shift (I_c = I_o − A|c|²).
/// Points should be given relative to a nearby origin (round-off); `second` = false skips the second pass.
template <class S>
area_moments<S> compute_area_moments(vec2<S> const* p, std::size_t n, bool second = true) noexcept {
  area_moments<S> m;
  S a2 = 0, cx = 0, cy = 0;
  for (std::size_t k = 0; k < n; ++k) {
    vec2<S> const& p0 = p[k];
    vec2<S> const& p1 = p[k + 1 == n ? 0 : k + 1];
    S const c = cross(p0, p1);
    a2 += c;
    cx += (p0.x() + p1.x()) * c;
    cy += (p0.y() + p1.y()) * c;
  }
  m.area = a2 / 2;
  if (a2 == 0) return m;
  m.centroid = vec2<S>(cx / (3 * a2), cy / (3 * a2));
  if (!second) return m;
  S ixx = 0, iyy = 0, ixy = 0;
  for (std::size_t k = 0; k < n; ++k) {
    vec2<S> const q0 = p[k] - m.centroid;
    vec2<S> const q1 = p[k + 1 == n ? 0 : k + 1] - m.centroid;
    S const c = cross(q0, q1);
    ixx += c * (q0.x() * q0.x() + q0.x() * q1.x() + q1.x() * q1.x());
    iyy += c * (q0.y() * q0.y() + q0.y() * q1.y() + q1.y() * q1.y());
    ixy += c * (q0.x() * q1.y() + 2 * q0.x() * q0.y() + 2 * q1.x() * q1.y() + q1.x() * q0.y());
  }
  m.ixx = ixx / 12;
  m.iyy = iyy / 12;
  m.ixy = ixy / 24;
  return m;
}

}  // namespace polygrain::geometry::detail
