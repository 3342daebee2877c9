// SPDX-License-Identifier: MIT
// Mass properties of a rigid polygon of uniform areal density (per unit thickness, as everywhere in the 2D
// model: mass in kg/m, moment of inertia in kg·m for ρ in kg/m³ and lengths in m).
#pragma once

#include <cmath>
#include <cstddef>
#include <iterator>

#include "polygrain/core/error.hpp"
#include "polygrain/core/vec2.hpp"
#include "polygrain/detail/format.hpp"
#include "polygrain/geometry/detail/area_moments.hpp"
#include "polygrain/geometry/detail/local_frame.hpp"

namespace polygrain::geometry {

/// Area A, centroid, mass m = ρA and moment of inertia about the centroid
/// I = ρ ∫ |r − c|² dA = (ρ/12) Σ_k (x_k y_{k+1} − x_{k+1} y_k)(x_k² + x_k x_{k+1} + x_{k+1}² + y_k² + y_k y_{k+1} + y_{k+1}²)
/// with (x_k, y_k) relative to the centroid (docs/model.md §1.2 item 5).
template <class S>
struct mass_properties {
  S area{};
  vec2<S> centroid{};
  S mass{};
  S inertia{};
};

/// Mass properties of the CCW polygon v[0..n) (world frame) for density rho > 0. Works relative to v[0], so
/// polygons far from the origin lose no accuracy. Throws invalid_argument for a non-positive or non-finite
/// density and invalid_polygon for a non-positive area (clockwise or degenerate input).
template <class S>
mass_properties<S> compute_mass_properties(vec2<S> const* v, std::size_t n, S rho) {
  if (!(rho > 0) || !std::isfinite(rho))
    throw invalid_argument(polygrain::detail::concat("mass_properties: density must be finite and > 0, got ", rho));
  if (n < 3)
    throw invalid_polygon(polygrain::detail::concat("mass_properties: needs at least 3 vertices, got ", n));
  detail::small_local_points<S> local(v, n);
  auto const m = detail::compute_area_moments(local.data(), n);
  if (!(m.area > 0))
    throw invalid_polygon(polygrain::detail::concat("mass_properties: the signed area is ", m.area,
                                                    "; expected > 0 (counter-clockwise, non-degenerate vertices)"));
  mass_properties<S> r;
  r.area = m.area;
  r.centroid = v[0] + m.centroid;
  r.mass = rho * m.area;
  r.inertia = rho * (m.ixx + m.iyy);
  return r;
}

/// Range overload: any contiguous range of vec2<S> (std::vector, std::array, a polygon's world vertices).
template <class Range, class S>
auto compute_mass_properties(Range const& vertices, S rho)
    -> mass_properties<std::decay_t<decltype(std::data(vertices)->x())>> {
  using T = std::decay_t<decltype(std::data(vertices)->x())>;
  return compute_mass_properties<T>(std::data(vertices), std::size(vertices), static_cast<T>(rho));
}

}  // namespace polygrain::geometry
