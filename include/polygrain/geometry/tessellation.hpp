// SPDX-License-Identifier: MIT
// tessellation<S>: the result of voronoi_tessellation(): one complete (unclipped) convex Voronoi cell per seed
// of a periodic nx × ny lattice, with the neighbour across every edge and its periodic image. The sample
// builder (sample.hpp) reads the images to find the cells on the external contour of the finite sample.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "polygrain/core/vec2.hpp"

namespace polygrain::geometry {

template <class S = double>
struct tessellation {
  using scalar_type = S;
  using point_type = vec2<S>;

  /// Neighbour label of an edge that no seed produced (never present in a successful result).
  static constexpr std::size_t no_neighbour = std::numeric_limits<std::size_t>::max();

  /// Edge k of a cell, from vertex k to vertex k+1 (cyclic): half of the perpendicular bisector between the
  /// cell's seed and the seed of `neighbour` displaced by (shift_x·width(), shift_y·height()). A shift other
  /// than (0, 0) means the edge is shared with a periodic image: in the finite sample it is exposed.
  struct edge {
    std::size_t neighbour = no_neighbour;
    int shift_x = 0;
    int shift_y = 0;
    bool periodic() const noexcept { return shift_x != 0 || shift_y != 0; }
  };

  struct cell {
    point_type seed{};                 ///< the seed point, inside lattice cell (index % nx, index / nx)
    std::vector<point_type> vertices;  ///< world coordinates, counter-clockwise, complete (may leave the box)
    std::vector<edge> edges;           ///< edges[k] joins vertices[k] and vertices[(k + 1) % size]
  };

  int nx = 0, ny = 0;          ///< lattice cells along x and y
  S ell = S(1);                ///< lattice spacing ℓ (the mean cell area is ℓ²)
  std::uint64_t rng_seed = 0;  ///< seed of the std::mt19937_64 that drew the seed points
  /// cells[j·nx + i] belongs to the seed of lattice cell (i, j), i.e. of the square [iℓ, (i+1)ℓ] × [jℓ, (j+1)ℓ].
  std::vector<cell> cells;

  S width() const noexcept { return S(nx) * ell; }   ///< periodic length along x, nx·ℓ
  S height() const noexcept { return S(ny) * ell; }  ///< periodic length along y, ny·ℓ
  std::size_t size() const noexcept { return cells.size(); }

  /// Where the neighbour across `e` sits as seen from the cell: its seed plus the periodic shift.
  point_type neighbour_seed(edge const& e) const {
    return cells[e.neighbour].seed + point_type(S(e.shift_x) * width(), S(e.shift_y) * height());
  }
};

}  // namespace polygrain::geometry
