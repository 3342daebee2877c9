// SPDX-License-Identifier: MIT
// wall_control<S>: how one wall of a biaxial box (boundary::biaxial_walls) moves: fixed, at a prescribed velocity
// (strain control), or driven by a first-order stress servo towards a target stress (stress control).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "polygrain/core/error.hpp"
#include "polygrain/detail/format.hpp"

namespace polygrain::boundary {

/// A value type; build it with one of the three factories. Velocities are rates of the wall's coordinate
/// (dx/dt for left and right, dy/dt for bottom and top: +x̂ or +ŷ is positive whatever the side), stresses are
/// compressive-positive forces per unit length of wall (Pa in 2D: N/m per unit thickness).
template <class S = double>
class wall_control {
 public:
  using scalar_type = S;

  enum class kind {
    fixed,                ///< the wall does not move
    prescribed_velocity,  ///< position(t) = x0 + v·(t − t0), x0 and t0 taken when the control is set
    servo                 ///< outward speed gain·(σ_measured − σ_target), clamped to ±max_speed (σ_measured:
                          ///< the wall's elastic stress, see biaxial_walls)
  };

  /// A fixed wall (the default).
  wall_control() noexcept = default;

  static wall_control fixed() noexcept { return wall_control(); }

  /// Strain control: the wall's coordinate moves at `velocity` (finite, any sign).
  static wall_control prescribed_velocity(S velocity) {
    if (!std::isfinite(velocity))
      throw invalid_argument(
          polygrain::detail::concat("wall_control::prescribed_velocity: velocity must be finite, got ", velocity));
    wall_control c;
    c.m_kind = kind::prescribed_velocity;
    c.m_velocity = velocity;
    return c;
  }

  /// Stress control: a wall without inertia whose outward speed (along its outward normal) is
  /// gain·(σ_measured − target_stress), clamped to ±max_speed. target_stress finite and ≥ 0; gain (length per
  /// time per stress) finite and > 0; max_speed > 0, +∞ (the default) for no clamp.
  static wall_control servo(S target_stress, S gain, S max_speed = std::numeric_limits<S>::infinity()) {
    check_target(target_stress, "wall_control::servo");
    if (!(gain > 0) || !std::isfinite(gain))
      throw invalid_argument(polygrain::detail::concat(
          "wall_control::servo: gain must be a finite number > 0 (use fixed() for a wall that does not move), got ",
          gain));
    if (!(max_speed > 0))
      throw invalid_argument(polygrain::detail::concat(
          "wall_control::servo: max_speed must be > 0 (+infinity for no clamp), got ", max_speed));
    wall_control c;
    c.m_kind = kind::servo;
    c.m_target = target_stress;
    c.m_gain = gain;
    c.m_max_speed = max_speed;
    return c;
  }

  kind mode() const noexcept { return m_kind; }
  /// The prescribed coordinate rate (0 unless prescribed_velocity).
  S velocity() const noexcept { return m_velocity; }
  /// The servo's target stress, gain and speed clamp (0, 0, +∞ unless servo).
  S target_stress() const noexcept { return m_target; }
  S gain() const noexcept { return m_gain; }
  S max_speed() const noexcept { return m_max_speed; }

  /// The same servo with another target (finite, ≥ 0). Throws invalid_argument unless this is a servo.
  wall_control with_target_stress(S target_stress) const {
    if (m_kind != kind::servo)
      throw invalid_argument("wall_control::with_target_stress: only a servo wall has a target stress");
    check_target(target_stress, "wall_control::with_target_stress");
    wall_control c = *this;
    c.m_target = target_stress;
    return c;
  }

  /// The servo's outward speed for a measured stress: clamp(gain·(measured − target), −max_speed, max_speed).
  S servo_speed(S measured_stress) const noexcept {
    S const u = m_gain * (measured_stress - m_target);
    return std::clamp(u, -m_max_speed, m_max_speed);
  }

 private:
  static void check_target(S target_stress, char const* where) {
    if (!(target_stress >= 0) || !std::isfinite(target_stress))
      throw invalid_argument(polygrain::detail::concat(
          where, ": target_stress must be a finite number >= 0 (compression positive), got ", target_stress));
  }

  kind m_kind = kind::fixed;
  S m_velocity = 0;
  S m_target = 0;
  S m_gain = 0;
  S m_max_speed = std::numeric_limits<S>::infinity();
};

}  // namespace polygrain::boundary
