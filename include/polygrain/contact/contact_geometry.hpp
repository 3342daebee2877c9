// SPDX-License-Identifier: MIT
// contact_geometry<S>: what a contact law knows about the shape of a contact between bodies i < j, in the
// pair's canonical frame (n̂ from i towards j, t̂ = ẑ × n̂), built from geometry::overlap by the engine.
#pragma once

#include "polygrain/core/vec2.hpp"

namespace polygrain::contact {

template <class S>
struct contact_geometry {
  vec2<S> normal = vec2<S>::Zero();  ///< n̂: unit, ⟂ the contact line, oriented from body i towards body j
  vec2<S> tangent = vec2<S>::Zero();  ///< t̂ = ẑ × n̂
  vec2<S> point = vec2<S>::Zero();  ///< x_c: centroid of the overlap, where the force acts
  vec2<S> branch_i = vec2<S>::Zero();  ///< ℓ_i = x_c − x_i
  vec2<S> branch_j = vec2<S>::Zero();  ///< ℓ_j = x_c − x_j
  S area{};            ///< overlap area A > 0
  S length{};          ///< L_c = |C| (with the contact-line fallbacks of docs/geometry.md), > 0
};

}  // namespace polygrain::contact
