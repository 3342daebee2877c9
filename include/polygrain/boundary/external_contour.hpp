// SPDX-License-Identifier: MIT
// external_contour<S> and compute_external_contour(): the outer boundary of the union of the polygons as a closed
// counter-clockwise loop of pieces of polygon edges, each owned by one polygon (docs/model.md §1.5, default algorithm).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "polygrain/core/error.hpp"
#include "polygrain/core/vec2.hpp"
#include "polygrain/detail/format.hpp"

namespace polygrain::boundary {

/// Matching tolerance of compute_external_contour(), relative to the length scale ℓ = sqrt(Σ A_i / N) (the mean
/// polygon size; for a Voronoi sample the lattice spacing). Two piece endpoints closer than the tolerance are the
/// same point; two edges whose ends both lie within it of each other's line are collinear; exposed pieces shorter
/// than it are dropped. 1e-9 ℓ is ~10⁶ ulps of double at unit scale: far above the round-off of coincident Voronoi
/// edges (~1e-15 ℓ) and of edge-edge crossings, far below any genuine contour feature (the shortest Voronoi edge of
/// a 40×40 tessellation is ~1e-6 ℓ). The tolerance actually used is never below contour_round_off ulps of the
/// coordinates (contour_tolerances()): in float, or far from the origin, 1e-9 ℓ is below the round-off itself.
inline constexpr double contour_tolerance = 1e-9;

/// The floor of the matching tolerance in units of ε·X, ε = std::numeric_limits<S>::epsilon() and X the largest
/// |coordinate| of a vertex: a crossing computed from two nearly parallel edges carries many ulps of ε·X. 256 is
/// a chosen margin, not a measured optimum (no other value was tried); with it float runs of the 10×10 test packing
/// at p/kn = 1e-2 … 1e-4 kept one closed contour (before, the 1e-9 ℓ tolerance lay below float's ulp and the chains
/// broke). In double at |x| ≲ 10⁵ ℓ the floor is below 1e-9 ℓ and changes nothing.
inline constexpr double contour_round_off = 256;

/// Membrane width of compute_external_contour(), relative to ℓ: two facing edges (opposite orientations, nearly
/// parallel) of which one has both ends within contour_membrane_width·ℓ of the other's line count as one shared edge,
/// covered on both sides, even where a gap has opened between them. Why: two neighbours of a zero-void packing
/// that separate by a hair (from a relative rotation early in a compression) would otherwise open a crack in the
/// union, and a line of such cracks splits the sample into islands, the largest of which was then loaded as if it
/// were the sample. docs/model.md §1.5 names "membrane" bridging as the alternative reading. Measured on 10×10 samples
/// compressed to 160 kPa, seeds 1–6: 1e-5 ℓ (with bridging 1e-4 ℓ) keeps one contour for all; 1e-4 and 1e-3
/// break chains for some seeds (short edges near a junction hidden; docs/protocol.md). Never below 4× the matching
/// tolerance (contour_tolerances()).
inline constexpr double contour_membrane_width = 1e-5;
/// ... and whose directions differ by less than asin(contour_membrane_parallel) (0.57°): a short edge that merely
/// passes near a neighbour's edge line is not a shared edge.
inline constexpr double contour_membrane_parallel = 1e-2;

/// Gap bridging of compute_external_contour(), relative to ℓ like contour_tolerance. When no piece starts within
/// the matching tolerance of a piece's end, the nearest start within the bridging tolerance continues the loop
/// and the gap is counted in external_contour::bridged_gaps. Why: two polygons that shared an edge and have since
/// turned by a tiny relative angle δ meet at a crossing whose two computations (i's edge leaving j, j's edge
/// leaving i) disagree by ~ε|x|/δ; with δ ~ 1e-7 that is ~1e-9 ℓ, the size of contour_tolerance, right where a
/// compressed zero-void packing starts; and a piece hidden by the membrane leaves a gap up to its length. A bridged
/// gap changes the enclosed area and the net load by ~gap/perimeter (≤ 1e-5 relative at 10×10). Never below 4× the
/// membrane width (contour_tolerances()).
inline constexpr double contour_bridge_tolerance = 1e-4;

/// The three lengths compute_external_contour() works with, for vertices of scalar type S whose coordinates reach
/// X = max |x|, |y| on polygons of mean size ℓ: each the ℓ-relative value above, raised where the scalar type
/// cannot resolve it: match = max(contour_tolerance·ℓ, contour_round_off·ε·X), membrane = max(
/// contour_membrane_width·ℓ, 4·match), bridge = max(contour_bridge_tolerance·ℓ, 4·membrane). In double near the
/// origin these are the ℓ-relative values exactly; in float at X = 10 ℓ: 3.1e-4 ℓ, 1.2e-3 ℓ, 4.9e-3 ℓ.
template <class S>
struct contour_lengths {
  S match{}, membrane{}, bridge{};
};
template <class S>
contour_lengths<S> contour_tolerances(S ell, S coordinate_magnitude) {
  S const eps = std::numeric_limits<S>::epsilon();
  contour_lengths<S> t;
  t.match = std::max(S(contour_tolerance) * ell, S(contour_round_off) * eps * coordinate_magnitude);
  t.membrane = std::max(S(contour_membrane_width) * ell, 4 * t.match);
  t.bridge = std::max(S(contour_bridge_tolerance) * ell, 4 * t.membrane);
  return t;
}

/// The external contour of a set of polygons. segments are in traversal order: segments[k].to == segments[k+1].from
/// (within the tolerance), the last ends where the first starts, and the enclosed area is positive (CCW).
template <class S = double>
struct external_contour {
  using scalar_type = S;

  /// A piece of edge `edge` (from vertex `edge` to vertex `edge + 1`) of polygon `owner`.
  struct segment {
    vec2<S> from, to;
    std::size_t owner{};
    std::size_t edge{};
  };

  std::vector<segment> segments;
  S area{};                         ///< signed area enclosed by the loop (> 0: it is CCW)
  std::size_t loop_count{};         ///< closed loops found: 1 + the pores (inner loops) + detached islands
  std::size_t bridged_gaps{};       ///< joints of the kept loop closed within contour_bridge_tolerance only
  std::size_t open_chains{};        ///< chains of pieces that could not be closed (slivers, ill-conditioned
                                    ///< crossings inside the sample), dropped; see compute_external_contour
  S length_scale{};                 ///< ℓ = sqrt(Σ A_i / N) of the bodies (the tolerances' unit)
  S coordinate_magnitude{};         ///< X = the largest |coordinate| of a vertex (the round-off's unit, ε·X)
  contour_lengths<S> tolerances{};  ///< the matching, membrane and bridging lengths used (contour_tolerances)
  bool topology_changed{};          ///< the set of (owner, edge) differs from the `previous` contour's
  std::size_t topology_changes{};   ///< previous->topology_changes + topology_changed (a counter to log)

  std::size_t size() const noexcept { return segments.size(); }
};

namespace detail {

// Signed distance (positive inside) of p from the line of the CCW edge a → b of length len.
template <class S>
S edge_distance(vec2<S> const& a, vec2<S> const& b, S len, vec2<S> const& p) {
  return cross(vec2<S>(b - a), vec2<S>(p - a)) / len;
}

// The owner-edge key of a contour, sorted: two contours with the same key have the same topology.
template <class S>
std::vector<std::pair<std::size_t, std::size_t>> contour_key(external_contour<S> const& c) {
  std::vector<std::pair<std::size_t, std::size_t>> key;
  key.reserve(c.segments.size());
  for (auto const& s : c.segments) key.emplace_back(s.owner, s.edge);
  std::sort(key.begin(), key.end());
  key.erase(std::unique(key.begin(), key.end()), key.end());
  return key;
}

}  // namespace detail

/// The external contour of bodies 0 … count−1. `vertices(i)` returns body i's world vertices, convex and CCW, as
/// any range of vec2<S> (e.g. simulation::world_vertices(i), polygon<S>::world_vertices()). `pairs` lists the
/// candidate overlapping pairs (i, j), i ≠ j, in any order (a broad phase's output, or all pairs for small N); a
/// pair that does not overlap is harmless, a missing overlapping pair leaves the hidden edge exposed.
///
/// Algorithm (docs/model.md §1.5): for each edge of each polygon i, remove the parts lying strictly inside any paired
/// polygon j. A point on an edge of j whose outward normal is opposite to that of i's edge (a shared edge of a
/// zero-void tiling, coincident to round-off) also counts as inside: the union covers both sides of it. Where the
/// edges of i and j are collinear with the same orientation, the copy of the lower index is kept. The exposed
/// pieces keep their owner's CCW direction, so the union lies on their left; they are chained into loops by matching
/// each piece's end with the nearest unused piece start within the tolerance. The loop with the largest |signed
/// area| is the external contour (oriented CCW); the others (pores, islands) are only counted in loop_count.
/// With `exposable`, only the edges of bodies i with (*exposable)[i] are tested (the others still hide edges): a
/// driver that knows where the contour was a few steps ago passes its owners and their neighbours and skips the
/// interior, which cannot reach the contour in a few steps. With `previous`, the topology (the set of owner-edge pairs) is compared and the change counter carried on.
/// At a pinch point (two exposed starts within the tolerance of one end) the nearer start wins; S is explicit:
/// compute_external_contour<double>([&](std::size_t i) { return sim.world_vertices(i); }, n, pairs).
///
/// Throws invalid_argument for count = 0, a body with fewer than 3 vertices or non-finite ones, a pair index out of
/// range or i = j; numerical_error when no piece is exposed or no chain of pieces closes into a loop. A chain that
/// cannot be closed while others can is dropped and counted in open_chains: inside a compressed zero-void packing,
/// nearly collinear former shared edges produce sliver pieces of ~1e-9 ℓ that belong to no loop.
template <class S, class VertexFn>
external_contour<S> compute_external_contour(VertexFn&& vertices, std::size_t count,
                                             std::vector<std::pair<std::size_t, std::size_t>> const& pairs,
                                             external_contour<S> const* previous = nullptr,
                                             std::vector<bool> const* exposable = nullptr) {
  using polygrain::detail::concat;
  using point = vec2<S>;
  if (count == 0) throw invalid_argument("compute_external_contour: body count is 0; expected at least one body");

  // Flat copy of the vertices (the callable may return by value).
  std::vector<point> flat;
  std::vector<std::size_t> first(count + 1, 0);
  S total_area = 0, magnitude = 0;
  for (std::size_t i = 0; i < count; ++i) {
    first[i] = flat.size();
    for (auto const& v : vertices(i)) {
      if (!std::isfinite(v.x()) || !std::isfinite(v.y()))
        throw invalid_argument(concat("compute_external_contour: body ", i, " has a non-finite vertex (", v.x(), ", ",
                                      v.y(), "); expected finite coordinates"));
      flat.push_back(point(v.x(), v.y()));
      magnitude = std::max({magnitude, S(std::abs(v.x())), S(std::abs(v.y()))});
    }
    std::size_t const n = flat.size() - first[i];
    if (n < 3)
      throw invalid_argument(
          concat("compute_external_contour: body ", i, " has ", n, " vertices; expected a polygon of at least 3"));
    S a = 0;
    for (std::size_t k = 0; k < n; ++k)
      a += cross(point(flat[first[i] + k] - flat[first[i]]), point(flat[first[i] + (k + 1) % n] - flat[first[i]]));
    if (!(a > 0))
      throw invalid_argument(concat("compute_external_contour: body ", i, " has signed area ", a / 2,
                                    "; expected a counter-clockwise polygon of positive area"));
    total_area += a / 2;
  }
  first[count] = flat.size();
  // |edge| of every edge k → k+1, once: the exposure test below needs each neighbour's edges many times.
  std::vector<S> edge_length(flat.size());
  for (std::size_t i = 0; i < count; ++i)
    for (std::size_t k = first[i]; k < first[i + 1]; ++k)
      edge_length[k] = point(flat[k + 1 < first[i + 1] ? k + 1 : first[i]] - flat[k]).norm();
  S const ell = std::sqrt(total_area / S(count));
  contour_lengths<S> const lengths = contour_tolerances(ell, magnitude);
  S const tol = lengths.match, bridge_tol = lengths.bridge, membrane = lengths.membrane;

  if (exposable != nullptr && exposable->size() != count)
    throw invalid_argument(concat("compute_external_contour: exposable has ", exposable->size(),
                                  " flags; expected one per body (", count, ")"));
  auto tested = [&](std::size_t i) { return exposable == nullptr || (*exposable)[i]; };
  // Neighbours of the tested bodies in CSR form (one allocation, not one vector per body: this runs every few
  // steps of a simulation).
  std::vector<std::size_t> adjacent_start(count + 1, 0), adjacent;
  for (auto const& [i, j] : pairs) {
    if (i >= count || j >= count || i == j)
      throw invalid_argument(concat("compute_external_contour: pair (", i, ", ", j, ") is invalid for ", count,
                                    " bodies; expected two different indices below ", count));
    if (tested(i)) ++adjacent_start[i + 1];
    if (tested(j)) ++adjacent_start[j + 1];
  }
  for (std::size_t i = 0; i < count; ++i) adjacent_start[i + 1] += adjacent_start[i];
  adjacent.resize(adjacent_start[count]);
  {
    std::vector<std::size_t> fill(adjacent_start.begin(), adjacent_start.end() - 1);
    for (auto const& [i, j] : pairs) {
      if (tested(i)) adjacent[fill[i]++] = j;
      if (tested(j)) adjacent[fill[j]++] = i;
    }
  }

  using segment = typename external_contour<S>::segment;
  std::vector<segment> pieces;
  std::vector<std::pair<S, S>> removed;  // open parameter intervals of the current edge inside some polygon
  for (std::size_t i = 0; i < count; ++i) {
    if (!tested(i)) continue;
    std::size_t const ni = first[i + 1] - first[i];
    auto const nb_begin = adjacent.begin() + std::ptrdiff_t(adjacent_start[i]);
    std::sort(nb_begin, adjacent.begin() + std::ptrdiff_t(adjacent_start[i + 1]));
    auto const nb_end = std::unique(nb_begin, adjacent.begin() + std::ptrdiff_t(adjacent_start[i + 1]));
    for (std::size_t e = 0; e < ni; ++e) {
      point const a = flat[first[i] + e], b = flat[first[i] + (e + 1) % ni];
      point const u = b - a;
      S const len = u.norm();
      if (!(len > tol)) continue;  // a degenerate edge exposes nothing
      removed.clear();
      for (auto nb = nb_begin; nb != nb_end; ++nb) {
        std::size_t const j = *nb;
        std::size_t const nj = first[j + 1] - first[j];
        S lo = 0, hi = 1;
        for (std::size_t k = 0; k < nj && lo < hi; ++k) {
          point const p = flat[first[j] + k], q = flat[first[j] + (k + 1) % nj];
          S const lk = edge_length[first[j] + k];
          if (!(lk > 0)) continue;
          S const d0 = detail::edge_distance(p, q, lk, a), d1 = detail::edge_distance(p, q, lk, b);
          bool const opposite = u.dot(q - p) < 0;
          bool const parallel = std::abs(cross(u, point(q - p))) <= S(contour_membrane_parallel) * len * lk;
          bool const facing = opposite && parallel;
          S const reach = facing ? membrane : tol;
          bool within = std::abs(d0) <= reach && std::abs(d1) <= reach;
          if (facing && !within) {
            // The same test seen from j's edge (the ends of p → q against i's edge line): a shared edge is one for
            // both of its polygons, or the two would disagree about which side of the membrane is covered.
            S const e0 = detail::edge_distance(a, b, len, p), e1 = detail::edge_distance(a, b, len, q);
            within = std::abs(e0) <= membrane && std::abs(e1) <= membrane;
          }
          if (within) {
            // Collinear edges: opposite orientation = a shared edge, covered on both sides (no constraint), also
            // across a gap up to the membrane width; same orientation = duplicated boundary, kept once (by the
            // lower index).
            if ((opposite && parallel) || (opposite && reach == tol) || j < i) continue;
            hi = lo;
            break;
          }
          // Strictly inside: d0 + t (d1 − d0) > 0; transversal crossings need no tolerance (slivers are dropped).
          S const slope = d1 - d0;
          if (slope > 0)
            lo = std::max(lo, -d0 / slope);
          else if (slope < 0)
            hi = std::min(hi, -d0 / slope);
          else if (!(d0 > 0))
            hi = lo;
        }
        if (hi > lo) removed.emplace_back(lo, hi);
      }
      std::sort(removed.begin(), removed.end());
      S t = 0;
      auto emit = [&](S t0, S t1) {
        if ((t1 - t0) * len >= tol) pieces.push_back({a + t0 * u, t1 >= 1 ? b : point(a + t1 * u), i, e});
      };
      for (auto const& [r0, r1] : removed) {
        if (r0 > t) emit(t, r0);
        t = std::max(t, r1);
      }
      if (t < 1) emit(t, S(1));
    }
  }
  if (pieces.empty())
    throw numerical_error(concat("compute_external_contour: no edge of the ", count,
                                 " bodies is exposed (every edge lies inside another body); no closed loop exists"));

  // Chain: piece starts sorted by x, each end matched with the nearest unused start within tol.
  std::size_t const np = pieces.size();
  std::vector<std::size_t> by_x(np);
  for (std::size_t k = 0; k < np; ++k) by_x[k] = k;
  std::sort(by_x.begin(), by_x.end(),
            [&](std::size_t l, std::size_t r) { return pieces[l].from.x() < pieces[r].from.x(); });
  std::vector<bool> used(np, false);
  auto next_of = [&](point const& end, S reach) {
    auto it = std::lower_bound(by_x.begin(), by_x.end(), end.x() - reach,
                               [&](std::size_t k, S x) { return pieces[k].from.x() < x; });
    std::size_t best = np;
    S best_d = std::numeric_limits<S>::infinity();
    for (; it != by_x.end() && pieces[*it].from.x() <= end.x() + reach; ++it) {
      S const d = (pieces[*it].from - end).norm();
      if (d <= reach && d < best_d && !used[*it]) {
        best = *it;
        best_d = d;
      }
    }
    return best;
  };

  external_contour<S> out;
  out.length_scale = ell;
  out.coordinate_magnitude = magnitude;
  out.tolerances = lengths;
  std::string broken_chain;  // the first chain that could not be closed, for the error message
  S best_abs = -1;
  std::vector<segment> loop;
  for (std::size_t start = 0; start < np; ++start) {
    if (used[start]) continue;
    loop.clear();
    bool open = false;
    std::size_t bridged = 0;
    std::size_t k = start;
    used[k] = true;
    loop.push_back(pieces[k]);
    while (true) {
      point const end = pieces[k].to;
      S const to_start = (end - pieces[start].from).norm();
      if (to_start <= tol && loop.size() >= 2) break;  // closed
      if (to_start <= bridge_tol && loop.size() >= 2 && next_of(end, tol) == np) {
        ++bridged;  // closed across a gap
        break;
      }
      std::size_t nxt = next_of(end, tol);
      if (nxt == np) {
        nxt = next_of(end, bridge_tol);
        if (nxt != np) ++bridged;
      }
      if (nxt == np) {
        if (broken_chain.empty())
          broken_chain = concat("the chain of exposed edge pieces starting on body ", pieces[start].owner, " edge ",
                                pieces[start].edge, " breaks at (", end.x(), ", ", end.y(), ") after ", loop.size(),
                                " pieces (no unused piece starts within ", tol, " or ", bridge_tol, ")");
        open = true;
        break;
      }
      used[nxt] = true;
      loop.push_back(pieces[nxt]);
      k = nxt;
    }
    if (open) {
      ++out.open_chains;
      continue;
    }
    ++out.loop_count;
    point const ref = loop.front().from;
    S area2 = 0;
    for (auto const& s : loop) area2 += cross(point(s.from - ref), point(s.to - ref));
    if (std::abs(area2) / 2 > best_abs) {
      best_abs = std::abs(area2) / 2;
      out.area = area2 / 2;
      out.segments = loop;
      out.bridged_gaps = bridged;
    }
  }
  if (out.loop_count == 0)
    throw numerical_error(concat("compute_external_contour: no closed loop can be formed from the ", np,
                                 " exposed edge pieces of ", count, " bodies: ", broken_chain));
  if (out.area < 0) {  // a union's outer loop is CCW already; reverse defensively so the load pushes inward
    std::reverse(out.segments.begin(), out.segments.end());
    for (auto& s : out.segments) std::swap(s.from, s.to);
    out.area = -out.area;
  }

  if (previous != nullptr) {
    out.topology_changed = detail::contour_key(*previous) != detail::contour_key(out);
    out.topology_changes = previous->topology_changes + (out.topology_changed ? 1 : 0);
  }
  return out;
}

}  // namespace polygrain::boundary
