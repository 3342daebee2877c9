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

/// One pass for the overlap of a contact: area and centroid exactly as compute_area_moments (same sums in the
/// same order), second moments about the first point and shifted to the centroid (I_c = I_o − A c c^T).
/// The shift loses accuracy only when the polygon is far from p[0] relative to its size, which never happens
/// for an overlap polygon expressed relative to its own first vertex; the second moments serve only the
/// principal length of the contact-line floor, which needs a few digits. Half the cost of the two-pass form.
template <class S>
area_moments<S> compute_overlap_moments(vec2<S> const* p, std::size_t n) noexcept {
  area_moments<S> m;
  S a2 = 0, cx = 0, cy = 0, ixx = 0, iyy = 0, ixy = 0;
  for (std::size_t k = 0; k < n; ++k) {
    vec2<S> const& p0 = p[k];
    vec2<S> const& p1 = p[k + 1 == n ? 0 : k + 1];
    S const c = cross(p0, p1);
    a2 += c;
    cx += (p0.x() + p1.x()) * c;
    cy += (p0.y() + p1.y()) * c;
    ixx += c * (p0.x() * p0.x() + p0.x() * p1.x() + p1.x() * p1.x());
    iyy += c * (p0.y() * p0.y() + p0.y() * p1.y() + p1.y() * p1.y());
    ixy += c * (p0.x() * p1.y() + 2 * p0.x() * p0.y() + 2 * p1.x() * p1.y() + p1.x() * p0.y());
  }
  m.area = a2 / 2;
  if (a2 == 0) return m;
  m.centroid = vec2<S>(cx / (3 * a2), cy / (3 * a2));
  m.ixx = ixx / 12 - m.area * m.centroid.x() * m.centroid.x();
  m.iyy = iyy / 12 - m.area * m.centroid.y() * m.centroid.y();
  m.ixy = ixy / 24 - m.area * m.centroid.x() * m.centroid.y();
  return m;
}

}  // namespace polygrain::geometry::detail
