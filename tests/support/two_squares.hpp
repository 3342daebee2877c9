// SPDX-License-Identifier: MIT
// Test scene shared by the engine tests: two unit squares of density 1, the second `gap` to the right of the
// first and shifted up by `y_offset`. Aligned (y_offset = 0), their overlap is a δ × 1 rectangle: A = δ,
// L_c = 1 and kn·A/L_c = kn·δ, a linear spring with an analytic collision.
#pragma once

#include <utility>
#include <vector>

#include "polygrain/engine/scene.hpp"
#include "polygrain/geometry/polygon.hpp"

namespace polygrain_test {

template <class S>
polygrain::engine::scene<S> two_squares(S gap, S y_offset) {
  using polygrain::vec2;
  std::vector<polygrain::geometry::polygon<S>> p;
  p.emplace_back(std::vector<vec2<S>>{{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  S const x0 = 1 + gap;
  p.emplace_back(std::vector<vec2<S>>{{x0, y_offset}, {x0 + 1, y_offset}, {x0 + 1, y_offset + 1}, {x0, y_offset + 1}});
  return polygrain::engine::make_scene(std::move(p), S(1));
}

}  // namespace polygrain_test
