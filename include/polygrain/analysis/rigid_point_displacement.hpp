// SPDX-License-Identifier: MIT
// rigid_point_displacement: how far a point attached to a rigid body moves when the body translates by Δx
// and rotates by Δφ: Δx + (R(Δφ) − I)ℓ (docs/model.md §1.8, the Δu^b of the Bagi strain).
#pragma once

#include <cmath>

#include "polygrain/core/vec2.hpp"

namespace polygrain::analysis {

/// Displacement of the point at branch vector ℓ = x_point − x_centroid (taken in the reference state) of a
/// body whose centroid moves by Δx and which turns by Δφ (radians, CCW). The exact rotation (docs/model.md §1.8),
/// so that the point lands where the body actually put it; the linearised Δx + Δφ ẑ × ℓ differs by
/// O(Δφ² |ℓ|). Note that the small-strain tensor is not rotation-invariant: a whole sample turned rigidly
/// by Δφ has the affine field G = R − I, and bagi_strain then returns (cos Δφ − 1)·I (≈ −Δφ²/2), not 0.
template <class S>
vec2<S> rigid_point_displacement(vec2<S> const& centroid_displacement, S rotation, vec2<S> const& branch) {
  using std::cos;
  using std::sin;
  S const c = cos(rotation), s = sin(rotation);
  vec2<S> const rotated(c * branch.x() - s * branch.y(), s * branch.x() + c * branch.y());
  return centroid_displacement + (rotated - branch);
}

}  // namespace polygrain::analysis
