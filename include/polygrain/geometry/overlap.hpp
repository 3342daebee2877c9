// SPDX-License-Identifier: MIT
// overlap<S>: what the narrow phase knows about two overlapping convex polygons: the overlap area A, its
// centroid (the force application point x_c), the boundary crossings C_k and the contact line C of the
// paper (docs/model.md §1.3). Produced by convex_overlap() with any overlap strategy.
#pragma once

#include <cstddef>
#include <cstdint>

#include "polygrain/core/vec2.hpp"
#include "polygrain/detail/small_vector.hpp"

namespace polygrain::geometry {

/// How overlap::contact_line was obtained.
enum class contact_line_kind : std::uint8_t {
  chords,          ///< the paper's C = Σ chords C_{2k−1}C_{2k} of the boundary crossings (the normal case)
  floored,         ///< the chords were shorter than min_line_fraction × principal length: length raised to that floor
  principal_axis,  ///< no crossings (containment, identical polygons): the overlap's major principal axis
};

/// Inline capacity for crossings: two convex polygons with ≤ 16 vertices cross at most 32 times.
inline constexpr std::size_t inline_crossings = 32;

template <class S>
struct overlap {
  using point_type = vec2<S>;

  /// User-provided so that value-initialisation (std::optional::emplace(), overlap<S>{}) runs the member
  /// initialisers only, instead of first zeroing all ~600 bytes of the inline crossing buffer.
  overlap() noexcept {}

  S area{};               ///< A = area(P_a ∩ P_b) > 0
  point_type centroid{};  ///< centroid of P_a ∩ P_b: the point of application of the contact force

  /// Crossings of ∂P_a with ∂P_b, counter-clockwise along ∂(P_a ∩ P_b), starting at a point where the overlap
  /// boundary switches from ∂P_b to ∂P_a. Hence points[2k] enters ∂P_a and points[2k+1] leaves it: the
  /// pairs (2k, 2k+1) bound the pieces of ∂P_a inside P_b. Always an even number.
  polygrain::detail::small_vector<point_type, inline_crossings> points;

  /// The contact line C (docs/model.md §1.3): chords c_k = points[2k+1] − points[2k], each flipped to point along
  /// the longest chord, summed. Its sign is arbitrary (the contact law orients n̂ from a to b); its length is
  /// L_c. See contact_line_kind for the fallbacks, documented in docs/geometry.md.
  point_type contact_line{};
  contact_line_kind line_kind = contact_line_kind::chords;

  /// √(12 λ_max / A), λ_max the larger principal second moment of the overlap about its centroid: the length of
  /// the overlap along its major axis (exact for a rectangle). The scale of the contact-line floor.
  S principal_length{};

  std::size_t crossing_count() const noexcept { return points.size(); }
  S contact_length() const noexcept { return contact_line.norm(); }
};

}  // namespace polygrain::geometry
