// SPDX-License-Identifier: MIT
// scene<S>: the shapes and bodies a simulation starts from. make_scene() turns validated polygons into bodies
// of uniform density placed at the polygons' centroids, at rest.
#pragma once

#include <cstdint>
#include <vector>

#include "polygrain/core/body_store.hpp"
#include "polygrain/geometry/polygon.hpp"

namespace polygrain::engine {

template <class S = double>
struct scene {
  std::vector<geometry::polygon<S>> shapes;  ///< body-frame shapes, indexed by body_store::shape
  body_store<S> bodies;
};

/// One body per polygon, shape k for body k, density rho (kg/m³, per unit thickness: mass ρA in kg/m).
template <class S>
scene<S> make_scene(std::vector<geometry::polygon<S>> polygons, S rho) {
  scene<S> sc;
  sc.shapes = std::move(polygons);
  for (std::size_t k = 0; k < sc.shapes.size(); ++k) {
    auto const m = sc.shapes[k].mass_properties_for(rho);
    sc.bodies.add(sc.shapes[k].centroid(), S(0), m.mass, m.inertia, std::uint32_t(k));
  }
  return sc;
}

}  // namespace polygrain::engine
