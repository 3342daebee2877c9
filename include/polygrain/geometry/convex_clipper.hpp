// SPDX-License-Identifier: MIT
// convex_clipper: the default overlap strategy, an allocation-free exact clipper for two convex CCW polygons
// written for the narrow phase (the hot path of every step). See convex_overlap() for the entry point and
// boost_geometry_overlap for the reference it is tested against.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>

#include "polygrain/core/error.hpp"
#include "polygrain/core/vec2.hpp"
#include "polygrain/detail/format.hpp"
#include "polygrain/detail/small_vector.hpp"
#include "polygrain/geometry/detail/area_moments.hpp"
#include "polygrain/geometry/detail/contact_line.hpp"
#include "polygrain/geometry/detail/local_frame.hpp"
#include "polygrain/geometry/overlap.hpp"

namespace polygrain::geometry {

struct convex_clipper {
  /// κ of the contact-line floor L_c ≥ κ·L_pa (see overlap::principal_length); must be in (0, 1].
  double min_line_fraction = 0.1;

  /// Algorithm (a and b convex and counter-clockwise, n and m vertices; everything relative to a[0]):
  ///  0. Bounding boxes. An edge of b whose half-plane holds a's box with a margin cannot constrain a
  ///     ("inactive"); an edge of a whose half-plane holds b's box cannot meet b ("irrelevant"). Either kind
  ///     of edge with the other box wholly outside separates the pair (SAT on boxes) → nothing. A shallow
  ///     contact between two cells keeps 2–3 edges of each: the work below shrinks from n·m to ~9 terms.
  ///  1. d[k][e] = cross(b_{e+1} − b_e, a_k − b_e) for the endpoints of relevant edges and the active edges:
  ///     > 0 iff a_k is strictly left of (inside) edge e. One bit per active edge marks "not inside".
  ///  2. Each relevant edge k of a (a_k → a_{k+1}) is clipped against the half-planes its endpoints violate
  ///     (Cyrus–Beck), using only the signs and values of d: it enters b at t0 through edge e0 and leaves at
  ///     t1 through edge e1.
  ///  3. Walking a's edges CCW, the overlap boundary is: entry crossing, a's vertices inside b, exit crossing,
  ///     then b's vertices e1+1 … e0' up to the next entry (the piece of ∂b inside a), and so on.
  ///  4. No crossing: a ⊂ b, b ⊂ a or disjoint, told apart by a point inside each polygon.
  ///  5. Area, centroid and second moments of the overlap polygon; contact line from the crossings.
  /// Robustness: "inside" is the strict predicate d > 0 everywhere, so points on ∂b count as outside. Every
  /// combinatorial decision (which vertices are inside, which edges enter or leave) derives from the signs of
  /// the same numbers; entries and exits therefore always alternate and their count is even, whatever the
  /// degeneracy (shared edges, vertex on edge, vertex on vertex, collinear edges, identical polygons). The box
  /// margins exceed the rounding error of d several times, so skipping an edge never changes a sign that the
  /// full n·m computation would have produced.
  /// Cost: O(n + m) for the boxes plus O(relevant × active) for the rest; no square root, one division per
  /// crossing candidate, no heap allocation up to 16 vertices.
  template <class S>
  std::optional<overlap<S>> operator()(vec2<S> const* a, std::size_t na, vec2<S> const* b, std::size_t nb) const;
};

namespace detail {
/// Index of the lowest set bit of x ≠ 0 (std::countr_zero is C++20).
inline unsigned lowest_set_bit(std::uint64_t x) noexcept {
#if defined(__GNUC__) || defined(__clang__)
  return unsigned(__builtin_ctzll(x));
#else
  unsigned n = 0;
  for (; !(x & 1); x >>= 1) ++n;
  return n;
#endif
}

/// Signed distance (times the edge length) of the point of the box [lo, hi] farthest inside (max) and
/// farthest outside (min) the half-plane left of the edge from p to p + e.
template <class S>
void box_extent(vec2<S> const& p, vec2<S> const& e, vec2<S> const& lo, vec2<S> const& hi, S& dmin, S& dmax) noexcept {
  // d(q) = e.x (q.y − p.y) − e.y (q.x − p.x): separable in q.x and q.y.
  S const ylo = e.x() * (lo.y() - p.y()), yhi = e.x() * (hi.y() - p.y());
  S const xlo = -e.y() * (lo.x() - p.x()), xhi = -e.y() * (hi.x() - p.x());
  dmin = std::min(ylo, yhi) + std::min(xlo, xhi);
  dmax = std::max(ylo, yhi) + std::max(xlo, xhi);
}
}  // namespace detail

template <class S>
std::optional<overlap<S>> convex_clipper::operator()(vec2<S> const* a_world, std::size_t na,
                                                     vec2<S> const* b_world, std::size_t nb) const {
  using point_type = vec2<S>;
  using polygrain::detail::small_vector;
  if (na < 3 || nb < 3)
    throw invalid_polygon(polygrain::detail::concat("convex_overlap: polygons need at least 3 vertices, got ", na,
                                                    " and ", nb));

  // Scratch buffers, accessed through raw pointers (small_vector::operator[] tests inline-or-heap each time).
  point_type const origin = a_world[0];
  detail::local_points<S> a_buf(na), b_buf(nb), ea_buf(na), eb_buf(nb);
  point_type* const a = a_buf.data();
  point_type* const b = b_buf.data();
  point_type* const ea = ea_buf.data();
  point_type* const eb = eb_buf.data();
  point_type alo, ahi, blo, bhi;
  for (std::size_t k = 0; k < na; ++k) a[k] = a_world[k] - origin;
  for (std::size_t e = 0; e < nb; ++e) b[e] = b_world[e] - origin;
  alo = ahi = a[0];
  for (std::size_t k = 0; k < na; ++k) {
    ea[k] = a[k + 1 == na ? 0 : k + 1] - a[k];
    alo = alo.cwiseMin(a[k]);
    ahi = ahi.cwiseMax(a[k]);
  }
  blo = bhi = b[0];
  for (std::size_t e = 0; e < nb; ++e) {
    eb[e] = b[e + 1 == nb ? 0 : e + 1] - b[e];
    blo = blo.cwiseMin(b[e]);
    bhi = bhi.cwiseMax(b[e]);
  }
  if (ahi.x() < blo.x() || bhi.x() < alo.x() || ahi.y() < blo.y() || bhi.y() < alo.y()) return std::nullopt;

  // 0. Box filters. |rounding error of d| ≤ ~8 ε (|e.x| + |e.y|) span; the margin is 4 times that.
  S const span = std::max({std::abs(alo.x()), std::abs(alo.y()), std::abs(ahi.x()), std::abs(ahi.y()),
                           std::abs(blo.x()), std::abs(blo.y()), std::abs(bhi.x()), std::abs(bhi.y())});
  S const margin_factor = 32 * std::numeric_limits<S>::epsilon() * span;
  small_vector<std::uint32_t, detail::inline_vertices> active_buf(nb);
  std::uint32_t* const active = active_buf.data();
  std::size_t n_active = 0;
  for (std::size_t e = 0; e < nb; ++e) {
    S dmin, dmax;
    detail::box_extent(b[e], eb[e], alo, ahi, dmin, dmax);
    S const margin = margin_factor * (std::abs(eb[e].x()) + std::abs(eb[e].y()));
    if (dmax < -margin) return std::nullopt;  // a's box wholly outside this edge of b
    if (!(dmin > margin)) active[n_active++] = std::uint32_t(e);
  }
  small_vector<unsigned char, detail::inline_vertices> relevant_buf(na), computed_buf(na);
  unsigned char* const relevant = relevant_buf.data();
  unsigned char* const computed = computed_buf.data();
  for (std::size_t k = 0; k < na; ++k) {
    S dmin, dmax;
    detail::box_extent(a[k], ea[k], blo, bhi, dmin, dmax);
    S const margin = margin_factor * (std::abs(ea[k].x()) + std::abs(ea[k].y()));
    if (dmax < -margin) return std::nullopt;  // b's box wholly outside this edge of a
    relevant[k] = !(dmin > margin);
    computed[k] = 0;
  }

  // 1. Signed distances of the endpoints of relevant edges to the active edges of b, and per vertex the bit
  // set of active edges it is not strictly inside (one 64-bit word per 64 active edges: one word for cells).
  std::size_t const words = n_active == 0 ? 1 : (n_active + 63) / 64;
  small_vector<S, detail::inline_vertices * detail::inline_vertices> d_buf(na * (n_active == 0 ? 1 : n_active));
  small_vector<std::uint64_t, detail::inline_vertices> outside_buf(na * words);
  S* const d = d_buf.data();
  std::uint64_t* const outside = outside_buf.data();
  auto compute_vertex = [&](std::size_t k) {
    if (computed[k]) return;
    computed[k] = 1;
    for (std::size_t w = 0; w < words; ++w) {
      std::size_t const i0 = 64 * w, i1 = std::min(n_active, i0 + 64);
      std::uint64_t bits = 0;  // in a register: or-ing into memory makes a store-to-load chain
      for (std::size_t i = i0; i < i1; ++i) {
        std::uint32_t const e = active[i];
        S const v = cross(eb[e], point_type(a[k] - b[e]));
        d[k * n_active + i] = v;
        bits |= std::uint64_t(!(v > 0)) << (i - i0);
      }
      outside[k * words + w] = bits;
    }
  };
  for (std::size_t k = 0; k < na; ++k)
    if (relevant[k]) {
      compute_vertex(k);
      compute_vertex(k + 1 == na ? 0 : k + 1);
    }
  auto inside = [&](std::size_t k) {  // a_k strictly inside b (vertices of irrelevant edges only: outside)
    if (!computed[k]) return false;
    for (std::size_t w = 0; w < words; ++w)
      if (outside[k * words + w] != 0) return false;
    return true;
  };

  // 2. Clip the relevant edges of a. Only the half-planes one end violates matter (both ends inside: no
  // constraint; both ends outside one: the edge misses b); they are visited in increasing edge order so that
  // ties resolve as in a plain loop over all edges.
  struct clipped_edge {
    S t0, t1;
    int e0, e1;  // entering / leaving edge of b, −1 if none
  };
  auto clip = [&](std::size_t k, clipped_edge& c) -> bool {
    std::size_t const k1 = k + 1 == na ? 0 : k + 1;
    S const* const d0 = d + k * n_active;
    S const* const d1 = d + k1 * n_active;
    std::uint64_t const* const out0 = outside + k * words;
    std::uint64_t const* const out1 = outside + k1 * words;
    for (std::size_t w = 0; w < words; ++w)
      if (out0[w] & out1[w]) return false;
    c = clipped_edge{S(0), S(1), -1, -1};
    for (std::size_t w = 0; w < words; ++w) {
      for (std::uint64_t bits = out0[w] | out1[w]; bits != 0; bits &= bits - 1) {
        unsigned const bit = detail::lowest_set_bit(bits);
        std::size_t const i = w * 64 + bit;
        int const e = int(active[i]);
        S const u = d0[i], v = d1[i];
        S const t = u / (u - v);
        if (out1[w] >> bit & 1) {  // a_k inside, a_{k+1} not: leaving, t in (0, 1]
          if (c.e1 < 0 || t < c.t1) c.t1 = t, c.e1 = e;
        } else {  // entering, t in [0, 1)
          if (c.e0 < 0 || t > c.t0) c.t0 = t, c.e0 = e;
        }
      }
    }
    return c.t0 < c.t1;  // false: grazes a vertex of b, or touches it
  };

  small_vector<clipped_edge, detail::inline_vertices> edges_buf(na);
  small_vector<unsigned char, detail::inline_vertices> has_buf(na);
  clipped_edge* const edges = edges_buf.data();
  unsigned char* const has = has_buf.data();
  std::size_t start = na;
  for (std::size_t k = 0; k < na; ++k) {
    has[k] = relevant[k] && clip(k, edges[k]);
    if (has[k] && start == na && edges[k].e0 >= 0) start = k;
  }

  // 3. The overlap boundary, starting at the first edge that enters b (so that points[0] is an entry).
  overlap<S> o;
  detail::local_points<S> poly;
  if (start < na) {
    int pending_exit = -1;  // edge of b through which a left b last
    int first_entry = -1;
    int const mb = int(nb);
    for (std::size_t i = 0, k = start; i < na; ++i, k = k + 1 == na ? 0 : k + 1) {
      if (!has[k]) continue;
      clipped_edge const& c = edges[k];
      if (c.e0 >= 0) {
        if (pending_exit >= 0)
          for (int j = pending_exit; j != c.e0;) {  // b's vertices between the exit and this entry
            j = j + 1 == mb ? 0 : j + 1;
            poly.push_back(b[j]);
          }
        if (first_entry < 0) first_entry = c.e0;
        point_type const p = a[k] + c.t0 * ea[k];
        poly.push_back(p);
        o.points.push_back(p);
      } else {
        poly.push_back(a[k]);  // a_k strictly inside b
      }
      if (c.e1 >= 0) {
        point_type const p = a[k] + c.t1 * ea[k];
        poly.push_back(p);
        o.points.push_back(p);
        pending_exit = c.e1;
      }
    }
    for (int j = pending_exit; j != first_entry;) {  // close the loop: back to the first entry
      j = j + 1 == mb ? 0 : j + 1;
      poly.push_back(b[j]);
    }
  } else {
    // 4. No crossing: either one polygon contains the other (their boundaries may touch) or the interiors are
    // disjoint. All of a's vertices strictly inside b: a ⊂ b. All of b's strictly inside a: b ⊂ a. Otherwise
    // the boundaries touch (identical polygons, one inside the other against its edge, or touching from
    // outside): an interior point of either inside the other means containment, and the overlap is then the
    // smaller of the two.
    auto strictly_inside = [](point_type const& p, point_type const* q, point_type const* eq, std::size_t n) {
      for (std::size_t e = 0; e < n; ++e)
        if (!(cross(eq[e], point_type(p - q[e])) > 0)) return false;
      return true;
    };
    auto mean = [](point_type const* q, std::size_t n) {
      point_type s = point_type::Zero();
      for (std::size_t k = 0; k < n; ++k) s += q[k];
      return point_type(s / S(n));
    };
    bool a_in_b = true, b_in_a = true;
    for (std::size_t k = 0; k < na && a_in_b; ++k) a_in_b = inside(k);
    for (std::size_t k = 0; k < nb && b_in_a && !a_in_b; ++k) b_in_a = strictly_inside(b[k], a, ea, na);
    if (a_in_b) {
      poly = a_buf;
    } else if (b_in_a) {
      poly = b_buf;
    } else if (strictly_inside(mean(a, na), b, eb, nb) || strictly_inside(mean(b, nb), a, ea, na)) {
      S const area_a = detail::compute_area_moments(a, na, false).area;
      S const area_b = detail::compute_area_moments(b, nb, false).area;
      poly = area_a <= area_b ? a_buf : b_buf;
    } else {
      return std::nullopt;
    }
  }

  // 5. Moments relative to a vertex of the overlap itself: for a sliver 1e-12 wide the shoelace terms are then
  // 1e-12, not 1, and the centroid keeps its full relative accuracy.
  if (poly.size() < 3) return std::nullopt;  // cannot happen for valid input; keeps flow analysis happy
  point_type const pivot = poly[0];
  for (auto& p : poly) p -= pivot;
  auto const m = detail::compute_area_moments(poly.data(), poly.size());
  if (!(m.area > 0)) return std::nullopt;
  o.area = m.area;
  o.centroid = origin + (pivot + m.centroid);
  detail::assign_contact_line(o, m, S(min_line_fraction));
  for (auto& p : o.points) p += origin;
  return o;
}

}  // namespace polygrain::geometry
