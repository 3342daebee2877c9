// SPDX-License-Identifier: MIT
// Private: one Voronoi cell of a jittered lattice by half-plane clipping. A convex polygon known to contain
// the cell is cut by the perpendicular bisector of every seed in a ring of lattice cells around the cell's
// own, nearest first; every edge remembers which seed (and which periodic image) cut it.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "polygrain/core/error.hpp"
#include "polygrain/core/vec2.hpp"
#include "polygrain/detail/format.hpp"

namespace polygrain::geometry::detail {

/// T in a non-deduced context (std::type_identity_t of C++20): voronoi_tessellation(40, 40, 1, seed) then means
/// S = double instead of failing to deduce S = int.
template <class T>
struct non_deduced {
  using type = T;
};
template <class T>
using non_deduced_t = typename non_deduced<T>::type;

inline constexpr std::size_t voronoi_unlabelled = std::numeric_limits<std::size_t>::max();

/// A vertex of a cell under construction, relative to the cell's seed, and the label of the edge that leaves it
/// (to the next vertex, counter-clockwise): the seed index and periodic shift that made that edge.
template <class S>
struct voronoi_vertex {
  vec2<S> p;
  std::size_t neighbour = voronoi_unlabelled;
  int shift_x = 0, shift_y = 0;
};

template <class S>
using voronoi_polygon = std::vector<voronoi_vertex<S>>;

/// Chebyshev radius, in lattice cells, of the ring of cells whose seeds are tried as neighbours.
/// Why 3 is always enough: every point of the plane is within √2ℓ of the seed of the lattice cell containing it,
/// so every point of a cell is within R < √2ℓ of its own seed, and only a seed closer than 2R < 2√2ℓ ≈ 2.83ℓ can
/// cut the cell; every seed outside the ring is farther than 3ℓ. clip_voronoi_cell still checks this per cell
/// (2R < distance to the nearest seed outside the ring), so a round-off or input problem cannot pass unnoticed.
inline constexpr int voronoi_ring = 3;

/// Round-off tolerance of the clipping for lattice spacing ell: a vertex within tol of a bisector is on it (so a
/// bisector through a vertex, as where four cells meet, makes no zero-length edge). 64 ulps of ℓ: the clipping
/// works relative to the seed, on coordinates ≲ 4ℓ, so its round-off is a few ulps of ℓ; and edges this short
/// (probability ~1e-13 per edge) are far below anything the polygon or the contact model can resolve.
template <class S>
S voronoi_tolerance(S ell) {
  return S(64) * std::numeric_limits<S>::epsilon() * ell;
}

/// Cuts from the convex CCW polygon `poly` (relative to the seed, which is at the origin) every point nearer to q
/// than to the origin, i.e. keeps {z : z·q̂ ≤ |q|/2}. The new edge, if any, gets the label (neighbour, sx, sy).
/// Vertices within tol of the bisector count as on it: kept, and never split (no edges shorter than ~tol).
template <class S>
void clip_by_bisector(voronoi_polygon<S>& poly, voronoi_polygon<S>& out, vec2<S> const& q, std::size_t neighbour,
                      int sx, int sy, S tol) {
  S const len = q.norm();
  vec2<S> const n = q / len;
  S const half = len / 2;
  std::size_t const m = poly.size();
  out.clear();
  auto dist = [&](vec2<S> const& z) { return z.dot(n) - half; };  // > 0: nearer to q
  for (std::size_t k = 0; k < m; ++k) {
    voronoi_vertex<S> const& a = poly[k];
    voronoi_vertex<S> const& b = poly[(k + 1) % m];
    S const da = dist(a.p), db = dist(b.p);
    bool const a_out = da > tol, b_out = db > tol;
    if (!a_out) {
      out.push_back(a);
      // a on the bisector and b beyond it: a is where the cell leaves the old edge, the new edge starts at a.
      if (b_out && da >= -tol) out.back() = voronoi_vertex<S>{a.p, neighbour, sx, sy};
    }
    if (da < -tol && b_out) {  // strictly in → out: the new edge starts at the crossing
      out.push_back(voronoi_vertex<S>{a.p + (b.p - a.p) * (da / (da - db)), neighbour, sx, sy});
    } else if (a_out && db < -tol) {  // out → strictly in: the old edge resumes at the crossing
      out.push_back(voronoi_vertex<S>{a.p + (b.p - a.p) * (da / (da - db)), a.neighbour, a.shift_x, a.shift_y});
    }
  }
  poly.swap(out);
}

/// Largest distance from the seed (origin) to a vertex.
template <class S>
S voronoi_circumradius(voronoi_polygon<S> const& poly) {
  S r2 = 0;
  for (auto const& v : poly) r2 = std::max(r2, v.p.squaredNorm());
  return std::sqrt(r2);
}

/// The seeds of a lattice in the order of tessellation::cells (index j·nx + i for lattice cell (i, j)).
template <class S>
struct seed_lattice {
  vec2<S> const* seeds;  // nx·ny of them
  int nx, ny;
  S ell;
  vec2<S> const& seed(std::size_t k) const { return seeds[k]; }
};

template <class S>
struct voronoi_candidate {
  vec2<S> q;  // relative to the cell's seed
  S dist2;
  int order;  // position in the ring scan: a unique tie-breaker, so the clipping order is the same everywhere
  std::size_t index;
  int shift_x, shift_y;
};

template <class S>
struct voronoi_workspace {
  std::vector<voronoi_candidate<S>> candidates;
  voronoi_polygon<S> scratch;
};

inline int floor_div(int a, int b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

/// Clips `poly` (a convex CCW polygon containing the cell of seed k, relative to that seed) down to the cell:
/// periodic = true uses the seeds of the ring cells and their periodic images (indices wrapped, shifts recorded);
/// periodic = false uses only the real seeds (ring cells outside the lattice are skipped), which gives the
/// Voronoi cell of the finite seed set within `poly`. Throws numerical_error if the ring may have missed a seed.
template <class S>
void clip_voronoi_cell(seed_lattice<S> const& lattice, std::size_t k, bool periodic, voronoi_polygon<S>& poly,
                       voronoi_workspace<S>& work, char const* who) {
  using polygrain::detail::concat;
  int const nx = lattice.nx, ny = lattice.ny;
  int const i = static_cast<int>(k % static_cast<std::size_t>(nx));
  int const j = static_cast<int>(k / static_cast<std::size_t>(nx));
  S const ell = lattice.ell;
  S const width = S(nx) * ell, height = S(ny) * ell;
  S const tol = voronoi_tolerance(ell);
  vec2<S> const p = lattice.seed(k);
  int const r = voronoi_ring;

  auto& cand = work.candidates;
  cand.clear();
  int order = 0;
  for (int dj = -r; dj <= r; ++dj) {
    for (int di = -r; di <= r; ++di, ++order) {
      if (di == 0 && dj == 0) continue;
      int const ci = i + di, cj = j + dj;
      int const sx = floor_div(ci, nx), sy = floor_div(cj, ny);
      if (!periodic && (sx != 0 || sy != 0)) continue;
      std::size_t const index = static_cast<std::size_t>(cj - sy * ny) * static_cast<std::size_t>(nx) +
                                static_cast<std::size_t>(ci - sx * nx);
      vec2<S> const& s = lattice.seed(index);
      vec2<S> const q((s.x() + S(sx) * width) - p.x(), (s.y() + S(sy) * height) - p.y());
      cand.push_back(voronoi_candidate<S>{q, q.squaredNorm(), order, index, sx, sy});
    }
  }
  std::sort(cand.begin(), cand.end(), [](voronoi_candidate<S> const& a, voronoi_candidate<S> const& b) {
    return a.dist2 < b.dist2 || (a.dist2 == b.dist2 && a.order < b.order);
  });

  S radius = voronoi_circumradius(poly);
  for (auto const& c : cand) {
    S const dist = std::sqrt(c.dist2);
    // Sorted by distance: once a bisector is beyond every vertex, so are all the following ones.
    if (dist / 2 - radius > tol) break;
    if (!(dist > 2 * tol))
      throw numerical_error(concat(who, ": seeds ", k, " at (", p.x(), ", ", p.y(), ") and ", c.index,
                                   " (periodic shift ", c.shift_x, ", ", c.shift_y, ") are ", dist,
                                   " apart; expected distinct seed points (farther apart than ", 2 * tol, ")"));
    clip_by_bisector(poly, work.scratch, c.q, c.index, c.shift_x, c.shift_y, tol);
    radius = voronoi_circumradius(poly);
  }

  // The nearest seed the ring did not try lies beyond the ring's outer lattice lines.
  S const unsearched = std::min(std::min(p.x() - S(i - r) * ell, S(i + r + 1) * ell - p.x()),
                                std::min(p.y() - S(j - r) * ell, S(j + r + 1) * ell - p.y()));
  if (poly.size() < 3 || !(2 * radius + 2 * tol < unsearched))
    throw numerical_error(concat(who, ": the cell of seed ", k, " at (", p.x(), ", ", p.y(), ") has ", poly.size(),
                                 " vertices and circumradius R = ", radius, " about its seed, but seeds outside the ",
                                 "searched ring of ", r, " lattice cells may be as close as ", unsearched,
                                 "; expected 2R < that distance (non-finite or corrupted seed coordinates?)"));
}

}  // namespace polygrain::geometry::detail
