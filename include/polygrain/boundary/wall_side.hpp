// SPDX-License-Identifier: MIT
// wall_side: names one of the four axis-aligned walls of a biaxial box (boundary::biaxial_walls), with the axis
// its line is normal to and the sign of its outward normal.
#pragma once

#include <cstddef>

namespace polygrain::boundary {

/// left: the line x = x_min, outward normal −x̂; right: x = x_max, +x̂; bottom: y = y_min, −ŷ; top: y = y_max,
/// +ŷ. "Outward" points out of the box, into the wall.
enum class wall_side : unsigned char { left = 0, right = 1, bottom = 2, top = 3 };

/// The four sides in index order (left, right, bottom, top).
inline constexpr wall_side wall_sides[4] = {wall_side::left, wall_side::right, wall_side::bottom, wall_side::top};

/// 0, 1, 2, 3 for left, right, bottom, top.
constexpr std::size_t wall_index(wall_side s) noexcept { return static_cast<std::size_t>(s); }

/// The coordinate the wall's position is: 0 (x) for left and right, 1 (y) for bottom and top.
constexpr std::size_t wall_axis(wall_side s) noexcept { return wall_index(s) / 2; }

/// +1 if the outward normal points along +x̂ or +ŷ (right, top), −1 otherwise (left, bottom).
constexpr int wall_outward_sign(wall_side s) noexcept { return wall_index(s) % 2 == 1 ? 1 : -1; }

/// "left", "right", "bottom", "top" (for messages).
constexpr char const* to_string(wall_side s) noexcept {
  switch (s) {
    case wall_side::left:
      return "left";
    case wall_side::right:
      return "right";
    case wall_side::bottom:
      return "bottom";
    case wall_side::top:
      return "top";
  }
  return "?";
}

}  // namespace polygrain::boundary
