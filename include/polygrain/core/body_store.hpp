// SPDX-License-Identifier: MIT
// body_store<S>: the rigid bodies of a simulation as structure-of-arrays. Hot columns (position, angle,
// velocities, accumulated force and torque, inverse mass and inertia) are separate contiguous vectors so
// that integrators and force loops stream through exactly what they touch.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "polygrain/core/error.hpp"
#include "polygrain/core/vec2.hpp"
#include "polygrain/detail/format.hpp"

namespace polygrain {

template <class S = double>
struct body_store {
  using scalar_type = S;
  using point_type = vec2<S>;

  // Kinematic state (the degrees of freedom x, y, θ and their rates).
  std::vector<point_type> x;  ///< centroid position
  std::vector<S> theta;       ///< rotation angle from the shape's body frame, radians CCW
  std::vector<point_type> v;  ///< centroid velocity
  std::vector<S> omega;       ///< angular velocity
  // Accumulated by the force stages of a step.
  std::vector<point_type> f;  ///< total force
  std::vector<S> tau;         ///< total torque (z component)
  // Inertia. Zero inverse mass/inertia = a body of prescribed motion (wall, fixed polygon).
  std::vector<S> mass, inertia, inv_mass, inv_inertia;
  std::vector<std::uint32_t> shape;  ///< index of the body's shape in the simulation's shape list

  std::size_t size() const noexcept { return x.size(); }

  /// Appends a body at rest; mass and inertia must be finite and > 0, or both 0 for a fixed body.
  std::uint32_t add(point_type const& position, S angle, S m, S moment, std::uint32_t shape_index) {
    bool const fixed = (m == 0 && moment == 0);
    if (!fixed && !(m > 0 && moment > 0 && std::isfinite(m) && std::isfinite(moment)))
      throw invalid_argument(polygrain::detail::concat("body_store::add: mass ", m, " and moment of inertia ", moment,
                                                       " must both be finite and > 0 (or both 0 for a fixed body)"));
    if (!position.allFinite() || !std::isfinite(angle))
      throw invalid_argument(polygrain::detail::concat("body_store::add: position (", position.x(), ", ",
                                                       position.y(), ") and angle ", angle, " must be finite"));
    x.push_back(position);
    theta.push_back(angle);
    v.push_back(point_type::Zero());
    omega.push_back(0);
    f.push_back(point_type::Zero());
    tau.push_back(0);
    mass.push_back(m);
    inertia.push_back(moment);
    inv_mass.push_back(fixed ? S(0) : 1 / m);
    inv_inertia.push_back(fixed ? S(0) : 1 / moment);
    shape.push_back(shape_index);
    return static_cast<std::uint32_t>(x.size() - 1);
  }

  void clear_forces() noexcept {
    for (auto& fi : f) fi.setZero();
    for (auto& ti : tau) ti = 0;
  }
};

}  // namespace polygrain
