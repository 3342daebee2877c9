// SPDX-License-Identifier: MIT
// scene<S>: the shapes and bodies a simulation starts from. make_scene() turns validated polygons into bodies
// of uniform density placed at the polygons' centroids, at rest.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "polygrain/core/body_store.hpp"
#include "polygrain/core/error.hpp"
#include "polygrain/detail/format.hpp"
#include "polygrain/geometry/polygon.hpp"

namespace polygrain::engine {

template <class S = double>
struct scene {
  std::vector<geometry::polygon<S>> shapes;  ///< body-frame shapes, indexed by body_store::shape
  body_store<S> bodies;
};

/// One body per polygon, shape k for body k, density rho (kg/m³, per unit thickness: mass ρA in kg/m). Throws
/// invalid_argument naming make_scene and the value unless rho is finite and > 0.
template <class S>
scene<S> make_scene(std::vector<geometry::polygon<S>> polygons, S rho) {
  // Checked here, not left to polygon::mass_properties_for: a bad density is the caller's argument, not a bad polygon.
  if (!(rho > 0) || !std::isfinite(rho))
    throw invalid_argument(polygrain::detail::concat("make_scene: the density rho must be finite and > 0, got ", rho));
  scene<S> sc;
  sc.shapes = std::move(polygons);
  for (std::size_t k = 0; k < sc.shapes.size(); ++k) {
    auto const m = sc.shapes[k].mass_properties_for(rho);
    sc.bodies.add(sc.shapes[k].centroid(), S(0), m.mass, m.inertia, std::uint32_t(k));
  }
  return sc;
}

}  // namespace polygrain::engine
