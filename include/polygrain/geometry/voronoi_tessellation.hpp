// SPDX-License-Identifier: MIT
// voronoi_tessellation(nx, ny, ℓ, seed): the polygons of the paper (docs/model.md §1.2): one seed drawn uniformly in
// each cell of an nx × ny square lattice of spacing ℓ, and the Voronoi tessellation of the seeds on the periodic
// rectangle nx·ℓ × ny·ℓ. Reproducible: the same arguments give bitwise the same cells on every platform
// that follows IEEE arithmetic without contracting multiply-adds.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

#include "polygrain/core/error.hpp"
#include "polygrain/core/random.hpp"
#include "polygrain/core/vec2.hpp"
#include "polygrain/detail/format.hpp"
#include "polygrain/geometry/detail/voronoi_cell.hpp"
#include "polygrain/geometry/tessellation.hpp"

namespace polygrain::geometry {

/// Smallest lattice accepted along each axis. With n ≤ 2 a cell can border its own periodic image (for n = 1
/// every cell does, through its four sides), and with n = 2 the two cells of a row typically border each other
/// twice. With n ≥ 3 a cell's own images are ≥ 3ℓ away, farther than any Voronoi neighbour can be (< 2√2ℓ),
/// so no cell touches itself and the finite sample has a well-defined inside.
inline constexpr int voronoi_min_cells = 3;
/// Largest number of cells accepted (about 10⁸: far beyond any DEM sample, and safe from index overflow).
inline constexpr long long voronoi_max_cells = 100'000'000;

/// The periodic jittered-lattice Voronoi tessellation.
///
/// Seeds. A std::mt19937_64 is constructed from `seed` (its one-integer seeding and its output sequence are fixed
/// by the C++ standard). The lattice cells are visited row by row, j = 0 … ny−1 and within a row i = 0 … nx−1;
/// for each, two outputs are drawn, u then v, each mapped to [0, 1) by uniform01<double> (the top 53 bits times
/// 2⁻⁵³), and the seed of cell (i, j) is ((i + u)·ℓ, (j + v)·ℓ), evaluated in S. u and v are always drawn in
/// double, so float, double and long double tessellations of one seed have the same points up to rounding.
///
/// Cells. cells[j·nx + i] is the Voronoi cell of the seed of lattice cell (i, j) among all seeds and their
/// periodic images (shifts by multiples of nx·ℓ and ny·ℓ): counter-clockwise world vertices, not wrapped back
/// into the rectangle, so a cell of a border seed sticks out of it and the cells together tile the plane
/// periodically (their areas sum to nx·ny·ℓ²). Every edge names the neighbouring seed and its periodic shift.
///
/// Algorithm (pseudo-code):
///   for each seed p:  P ← square of half-side 4ℓ about p
///     for each seed or image q of the 7 × 7 lattice cells about p's cell, nearest first:
///       stop once |q − p|/2 exceeds the circumradius R of P about p;  P ← P ∩ {z : |z − p| ≤ |z − q|}
///     check 2R < the distance from p to the nearest seed outside the 7 × 7 cells (else numerical_error)
///
/// Throws invalid_argument unless 3 ≤ nx, ny, nx·ny ≤ 10⁸ and ℓ is finite and > 0 (with nx·ℓ, ny·ℓ finite).
/// Cost: O(nx·ny), about 4 µs per cell (40 × 40 in ~6 ms; docs/voronoi.md).
template <class S = double>
tessellation<S> voronoi_tessellation(int nx, int ny, detail::non_deduced_t<S> ell, std::uint64_t seed) {
  using polygrain::detail::concat;
  if (nx < voronoi_min_cells || ny < voronoi_min_cells)
    throw invalid_argument(concat("voronoi_tessellation: the lattice must have at least ", voronoi_min_cells,
                                  " cells along each axis (so that no cell borders its own periodic image), got nx = ",
                                  nx, ", ny = ", ny));
  if (static_cast<long long>(nx) * static_cast<long long>(ny) > voronoi_max_cells)
    throw invalid_argument(concat("voronoi_tessellation: nx·ny = ", static_cast<long long>(nx) * ny,
                                  " cells is more than the ", voronoi_max_cells, " accepted"));
  if (!(ell > 0) || !std::isfinite(ell) || !std::isfinite(S(nx) * ell) || !std::isfinite(S(ny) * ell))
    throw invalid_argument(concat("voronoi_tessellation: the lattice spacing ell must be finite and > 0 (with nx·ell ",
                                  "and ny·ell finite), got ell = ", ell));

  tessellation<S> t;
  t.nx = nx;
  t.ny = ny;
  t.ell = ell;
  t.rng_seed = seed;
  std::size_t const count = static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny);

  std::vector<vec2<S>> seeds(count);
  std::mt19937_64 engine(seed);
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      double const u = uniform01<double>(engine);
      double const v = uniform01<double>(engine);
      seeds[static_cast<std::size_t>(j) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(i)] =
          vec2<S>((S(i) + S(u)) * ell, (S(j) + S(v)) * ell);
    }
  }

  detail::seed_lattice<S> const lattice{seeds.data(), nx, ny, ell};
  detail::voronoi_workspace<S> work;
  detail::voronoi_polygon<S> poly;
  S const half = S(detail::voronoi_ring + 1) * ell;  // contains the cell (R < √2ℓ); remnants fail the 2R check
  t.cells.resize(count);
  for (std::size_t k = 0; k < count; ++k) {
    poly.assign({{vec2<S>(-half, -half)}, {vec2<S>(half, -half)}, {vec2<S>(half, half)}, {vec2<S>(-half, half)}});
    detail::clip_voronoi_cell(lattice, k, true, poly, work, "voronoi_tessellation");
    auto& cell = t.cells[k];
    cell.seed = seeds[k];
    cell.vertices.resize(poly.size());
    cell.edges.resize(poly.size());
    for (std::size_t m = 0; m < poly.size(); ++m) {
      if (poly[m].neighbour == detail::voronoi_unlabelled)  // a side of the start square survived: cannot pass
        throw numerical_error(concat("voronoi_tessellation: the cell of seed ", k, " was not closed by its ",
                                     "neighbours; expected a bounded cell"));  // the 2R check above, kept explicit
      cell.vertices[m] = seeds[k] + poly[m].p;
      cell.edges[m] = typename tessellation<S>::edge{poly[m].neighbour, poly[m].shift_x, poly[m].shift_y};
    }
  }
  return t;
}

}  // namespace polygrain::geometry
