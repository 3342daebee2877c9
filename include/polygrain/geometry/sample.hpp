// SPDX-License-Identifier: MIT
// sample<S> and build_sample(): the finite, non-periodic sample made from a periodic Voronoi tessellation:
// one rigid convex polygon per cell, which of them lie on the external contour, and which pairs of them
// touch along a shared edge (a zero-void packing: neighbours touch, nothing overlaps).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

#include "polygrain/core/error.hpp"
#include "polygrain/core/vec2.hpp"
#include "polygrain/detail/format.hpp"
#include "polygrain/geometry/detail/voronoi_cell.hpp"
#include "polygrain/geometry/polygon.hpp"
#include "polygrain/geometry/sample_options.hpp"
#include "polygrain/geometry/tessellation.hpp"

namespace polygrain::geometry {

template <class S = double>
struct sample {
  using scalar_type = S;

  /// polygons[k] comes from tessellation cell k (the seed of lattice cell (k % nx, k / nx)), at its world pose.
  std::vector<polygon<S>> polygons;
  /// on_contour[k]: polygon k has an edge on the external contour. Jagged sample: an edge the periodic
  /// tessellation shares with a periodic image (no real neighbour in the finite sample). Clipped sample: an edge
  /// on a side of the rectangle.
  std::vector<bool> on_contour;
  /// Pairs (a, b), a < b, sorted, of polygons that share an edge in the finite sample.
  std::vector<std::pair<std::size_t, std::size_t>> neighbours;
  S width{}, height{};   ///< the lattice rectangle [0, width] × [0, height]
  bool clipped = false;  ///< built with sample_options::clip_to_rectangle

  std::size_t size() const noexcept { return polygons.size(); }
  std::size_t contour_count() const noexcept {
    return static_cast<std::size_t>(std::count(on_contour.begin(), on_contour.end(), true));
  }
};

namespace detail {

// Labels of the rectangle's sides while clipping (neighbour = voronoi_unlabelled, the shift says which side).
inline bool is_side(std::size_t neighbour) { return neighbour == voronoi_unlabelled; }

// Puts a vertex that lies on a side exactly on it (the relative-to-seed arithmetic may be an ulp off).
template <class S>
void snap_to_side(vec2<S>& v, int shift_x, int shift_y, S width, S height) {
  if (shift_x < 0) v.x() = 0;
  if (shift_x > 0) v.x() = width;
  if (shift_y < 0) v.y() = 0;
  if (shift_y > 0) v.y() = height;
}

}  // namespace detail

/// The finite sample of the nx·ny cells of `t` (see sample_options for the jagged and the clipped variant).
/// Throws invalid_argument for a tessellation that is not the output of voronoi_tessellation() (wrong cell count,
/// lattice smaller than 3 × 3), and invalid_polygon / numerical_error if a cell is degenerate.
template <class S>
sample<S> build_sample(tessellation<S> const& t, sample_options const& options = {}) {
  using polygrain::detail::concat;
  if (t.nx < 3 || t.ny < 3 || t.cells.size() != static_cast<std::size_t>(t.nx) * static_cast<std::size_t>(t.ny) ||
      !(t.ell > 0) || !std::isfinite(t.ell))
    throw invalid_argument(concat("build_sample: expected a tessellation from voronoi_tessellation() with nx·ny cells ",
                                  "(nx, ny >= 3, ell finite > 0), got nx = ", t.nx, ", ny = ", t.ny, ", ell = ", t.ell,
                                  " and ", t.cells.size(), " cells"));
  std::size_t const count = t.cells.size();
  S const width = t.width(), height = t.height();
  // The "strictly inside the rectangle" test compares world coordinates up to max(width, height), whose
  // round-off scales with that extent, not with ℓ: 64 ulps of the larger of the two.
  S const tol = detail::voronoi_tolerance(std::max(t.ell, std::max(width, height)));

  sample<S> out;
  out.width = width;
  out.height = height;
  out.clipped = options.clip_to_rectangle;
  out.polygons.reserve(count);
  out.on_contour.assign(count, false);

  std::vector<vec2<S>> seeds(count);
  for (std::size_t k = 0; k < count; ++k) seeds[k] = t.cells[k].seed;
  detail::seed_lattice<S> const lattice{seeds.data(), t.nx, t.ny, t.ell};
  detail::voronoi_workspace<S> work;
  detail::voronoi_polygon<S> poly;
  std::vector<vec2<S>> world;

  for (std::size_t k = 0; k < count; ++k) {
    auto const& cell = t.cells[k];
    if (cell.vertices.size() != cell.edges.size() || cell.vertices.size() < 3)
      throw invalid_argument(concat("build_sample: cell ", k, " has ", cell.vertices.size(), " vertices and ",
                                    cell.edges.size(), " edges; expected as many edges as vertices, at least 3"));
    bool periodic = false;
    bool inside = true;  // every vertex strictly inside the rectangle (by more than the round-off tolerance)
    for (std::size_t m = 0; m < cell.edges.size(); ++m) {
      periodic = periodic || cell.edges[m].periodic();
      auto const& v = cell.vertices[m];
      inside = inside && v.x() > tol && v.x() < width - tol && v.y() > tol && v.y() < height - tol;
    }

    if (!options.clip_to_rectangle || (!periodic && inside)) {
      // Jagged sample, or a clipped-sample cell that is the same in both (sample_options: no image shapes it,
      // nothing to cut).
      out.polygons.emplace_back(cell.vertices);
      out.on_contour[k] = !options.clip_to_rectangle && periodic;
      for (auto const& e : cell.edges)
        if (!e.periodic()) out.neighbours.emplace_back(std::min(k, e.neighbour), std::max(k, e.neighbour));
      continue;
    }

    // Clipped sample, border cell: the Voronoi cell of the real seeds inside the rectangle, from scratch.
    vec2<S> const p = cell.seed;
    poly.assign({{vec2<S>(-p.x(), -p.y()), detail::voronoi_unlabelled, 0, -1},
                 {vec2<S>(width - p.x(), -p.y()), detail::voronoi_unlabelled, 1, 0},
                 {vec2<S>(width - p.x(), height - p.y()), detail::voronoi_unlabelled, 0, 1},
                 {vec2<S>(-p.x(), height - p.y()), detail::voronoi_unlabelled, -1, 0}});
    detail::clip_voronoi_cell(lattice, k, false, poly, work, "build_sample");
    std::size_t const n = poly.size();
    world.resize(n);
    for (std::size_t m = 0; m < n; ++m) {
      auto const& here = poly[m];
      auto const& before = poly[(m + n - 1) % n];  // its edge ends at vertex m
      world[m] = p + here.p;
      if (detail::is_side(here.neighbour)) detail::snap_to_side(world[m], here.shift_x, here.shift_y, width, height);
      if (detail::is_side(before.neighbour))
        detail::snap_to_side(world[m], before.shift_x, before.shift_y, width, height);
      if (detail::is_side(here.neighbour))
        out.on_contour[k] = true;
      else
        out.neighbours.emplace_back(std::min(k, here.neighbour), std::max(k, here.neighbour));
    }
    out.polygons.emplace_back(world);
  }

  std::sort(out.neighbours.begin(), out.neighbours.end());
  out.neighbours.erase(std::unique(out.neighbours.begin(), out.neighbours.end()), out.neighbours.end());
  return out;
}

}  // namespace polygrain::geometry
