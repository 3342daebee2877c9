// SPDX-License-Identifier: MIT
// Private: the contact line C from the ordered crossings (docs/model.md §1.3), with the fallbacks that keep
// kn·A/L_c finite and continuous. Shared by every overlap strategy so that they agree by construction.
#pragma once

#include <cmath>
#include <cstddef>

#include "polygrain/geometry/detail/area_moments.hpp"
#include "polygrain/geometry/overlap.hpp"

namespace polygrain::geometry::detail {

/// Fills o.contact_line, o.line_kind and o.principal_length. Needs o.points (ordered, entries at even
/// indices), o.area > 0 and the second moments of the overlap polygon about its centroid.
///
///   chords   c_k = points[2k+1] − points[2k]  (the piece of ∂P_a inside P_b, in P_a's CCW direction)
///   C        = Σ_k sign(c_k·c_ref) c_k,  c_ref = the longest chord
///   floor    L_c ≥ κ·L_pa, L_pa = √(12 λ_max/A); when the chords are shorter (a polygon almost inside the
///            other: two crossings close together around a large overlap), |C| is raised to κ·L_pa keeping its
///            direction; with no crossings at all (containment, identical polygons) C = κ·L_pa along the
///            major principal axis.
/// The flip makes C continuous when a pair of crossings is born (the new chord starts at length 0) and the
/// longest chord as reference keeps the flips stable (a newborn chord is never the reference). Using the
/// maximum of two continuous lengths keeps |C|, hence kn·A/L_c, continuous through the floor. κ = 0.1 never
/// acts on a physical contact: a shallow overlap has |C| ≈ L_pa, a vertex poking in has |C|/L_pa ≥ 1 until it
/// is ~10 times deeper than wide.
template <class S>
void assign_contact_line(overlap<S>& o, area_moments<S> const& m, S min_line_fraction) noexcept {
  using point_type = vec2<S>;
  S const half_tr = (m.ixx + m.iyy) / 2;
  S const half_diff = (m.ixx - m.iyy) / 2;
  S const lambda_max = half_tr + std::sqrt(half_diff * half_diff + m.ixy * m.ixy);
  o.principal_length = o.area > 0 ? std::sqrt(std::max(S(0), 12 * lambda_max / o.area)) : S(0);
  S const floor_length = min_line_fraction * o.principal_length;

  point_type c = point_type::Zero();
  std::size_t const pairs = o.points.size() / 2;
  if (pairs > 0) {
    std::size_t ref = 0;
    S ref_len2 = -1;
    for (std::size_t k = 0; k < pairs; ++k) {
      S const len2 = (o.points[2 * k + 1] - o.points[2 * k]).squaredNorm();
      if (len2 > ref_len2) {
        ref_len2 = len2;
        ref = k;
      }
    }
    point_type const c_ref = o.points[2 * ref + 1] - o.points[2 * ref];
    for (std::size_t k = 0; k < pairs; ++k) {
      point_type const ck = o.points[2 * k + 1] - o.points[2 * k];
      if (ck.dot(c_ref) >= 0)
        c += ck;
      else
        c -= ck;
    }
  }
  S const len = c.norm();
  if (pairs > 0 && len >= floor_length) {
    o.contact_line = c;
    o.line_kind = contact_line_kind::chords;
  } else if (pairs > 0 && len > 0) {
    o.contact_line = c * (floor_length / len);
    o.line_kind = contact_line_kind::floored;
  } else {
    S const angle = std::atan2(2 * m.ixy, m.ixx - m.iyy) / 2;
    o.contact_line = point_type(std::cos(angle), std::sin(angle)) * floor_length;
    o.line_kind = contact_line_kind::principal_axis;
  }
}

}  // namespace polygrain::geometry::detail
