// SPDX-License-Identifier: MIT
// vec2<S>: the 2D vector of polygrain, a fixed-size Eigen column vector, and the few free helpers on it that
// the geometry needs (the 2D cross product and the perpendicular).
#pragma once

#include <Eigen/Core>

namespace polygrain {

/// A point or a vector in the plane. Eigen's fixed-size 2-vector: pass by const&, never store an Eigen
/// expression in `auto` (it keeps references to its operands).
template <class S>
using vec2 = Eigen::Matrix<S, 2, 1>;

/// z-component of the 3D cross product of two in-plane vectors: a.x b.y − a.y b.x
/// (> 0 when b is counter-clockwise from a).
template <class S>
constexpr S cross(vec2<S> const& a, vec2<S> const& b) noexcept {
  return a.x() * b.y() - a.y() * b.x();
}

/// a rotated by +90°: ẑ × a = (−a.y, a.x).
template <class S>
vec2<S> perp(vec2<S> const& a) noexcept {
  return vec2<S>(-a.y(), a.x());
}

}  // namespace polygrain
