// SPDX-License-Identifier: MIT
// convex_clipper: the default overlap strategy, an allocation-free exact clipper for two convex CCW polygons
// written for the narrow phase (the hot path of every step). See convex_overlap() for the entry point and
// boost_geometry_overlap for the reference it is tested against.
#pragma once

#include <cstddef>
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
  ///  1. d[k][e] = cross(b_{e+1} − b_e, a_k − b_e): > 0 iff vertex a_k is strictly left of (inside) edge e of b.
  ///     If some edge e of b has every a_k outside, the polygons are separated (SAT) → nothing.
  ///  2. Each edge k of a (a_k → a_{k+1}) is clipped against the m half-planes of b (Cyrus–Beck) using only the
  ///     signs and values of d: it enters b at t0 through edge e0 and leaves at t1 through edge e1.
  ///  3. Walking a's edges CCW, the overlap boundary is: entry crossing, a's vertices inside b, exit crossing,
  ///     then b's vertices e1+1 … e0' up to the next entry (the piece of ∂b inside a), and so on.
  ///  4. No crossing: a ⊂ b, b ⊂ a or disjoint, told apart by a point inside each polygon.
  ///  5. Area, centroid and second moments of the overlap polygon; contact line from the crossings.
  /// Robustness: "inside" is the strict predicate d > 0 everywhere, so points on ∂b count as outside. Every
  /// combinatorial decision (which vertices are inside, which edges enter or leave) derives from the signs of
  /// the same n·m numbers; entries and exits therefore always alternate and their count is even, whatever
  /// the degeneracy (shared edges, vertex on edge, vertex on vertex, collinear edges, identical polygons).
  /// Cost O(n·m) with a small constant: no square roots, one division per crossing candidate.
  template <class S>
  std::optional<overlap<S>> operator()(vec2<S> const* a, std::size_t na, vec2<S> const* b, std::size_t nb) const;
};

template <class S>
std::optional<overlap<S>> convex_clipper::operator()(vec2<S> const* a_world, std::size_t na,
                                                     vec2<S> const* b_world, std::size_t nb) const {
  using point_type = vec2<S>;
  using polygrain::detail::small_vector;
  if (na < 3 || nb < 3)
    throw invalid_polygon(polygrain::detail::concat("convex_overlap: polygons need at least 3 vertices, got ", na,
                                                    " and ", nb));

  point_type const origin = a_world[0];
  detail::local_points<S> a, b, eb;
  detail::shift_into(a_world, na, origin, a);
  detail::shift_into(b_world, nb, origin, b);
  eb.resize(nb);
  for (std::size_t e = 0; e < nb; ++e) eb[e] = b[e + 1 == nb ? 0 : e + 1] - b[e];

  // 1. Signed distances (times |edge|) of a's vertices to b's edges, with the SAT early out on b's edges.
  small_vector<S, detail::inline_vertices * detail::inline_vertices> d(na * nb);
  small_vector<unsigned char, detail::inline_vertices> inside(na);
  for (std::size_t k = 0; k < na; ++k) {
    bool in = true;
    for (std::size_t e = 0; e < nb; ++e) {
      S const v = cross(eb[e], point_type(a[k] - b[e]));
      d[k * nb + e] = v;
      in = in && v > 0;
    }
    inside[k] = in;
  }
  for (std::size_t e = 0; e < nb; ++e) {
    bool separated = true;
    for (std::size_t k = 0; k < na && separated; ++k) separated = !(d[k * nb + e] > 0);
    if (separated) return std::nullopt;
  }

  // 2.–3. Clip a's edges and build the overlap boundary, starting at the first edge that enters b (so that
  // points[0] is an entry), or at edge 0 when a has no entry.
  struct clipped_edge {
    S t0, t1;
    int e0, e1;  // entering / leaving edge of b, −1 if none
  };
  auto clip = [&](std::size_t k) -> std::optional<clipped_edge> {
    S const* d0 = &d[k * nb];
    S const* d1 = &d[(k + 1 == na ? 0 : k + 1) * nb];
    clipped_edge c{S(0), S(1), -1, -1};
    for (std::size_t e = 0; e < nb; ++e) {
      S const u = d0[e], w = d1[e];
      if (u > 0) {
        if (w > 0) continue;             // both ends inside this half-plane
        S const t = u / (u - w);         // leaving, t in (0, 1]
        if (c.e1 < 0 || t < c.t1) c.t1 = t, c.e1 = int(e);
      } else {
        if (!(w > 0)) return std::nullopt;  // both ends outside: the edge misses b
        S const t = u / (u - w);            // entering, t in [0, 1)
        if (c.e0 < 0 || t > c.t0) c.t0 = t, c.e0 = int(e);
      }
    }
    if (!(c.t0 < c.t1)) return std::nullopt;  // grazes a vertex of b, or touches it
    return c;
  };

  small_vector<clipped_edge, detail::inline_vertices> edges(na);
  small_vector<unsigned char, detail::inline_vertices> has(na);
  std::size_t start = na;
  for (std::size_t k = 0; k < na; ++k) {
    auto c = clip(k);
    has[k] = c.has_value();
    if (c) {
      edges[k] = *c;
      if (start == na && c->e0 >= 0) start = k;
    }
  }

  overlap<S> o;
  detail::local_points<S> poly;
  if (start < na) {
    int pending_exit = -1;  // edge of b through which a left b last
    int first_entry = -1;
    for (std::size_t i = 0; i < na; ++i) {
      std::size_t const k = (start + i) % na;
      if (!has[k]) continue;
      clipped_edge const& c = edges[k];
      point_type const ak = a[k], dk = a[k + 1 == na ? 0 : k + 1] - a[k];
      if (c.e0 >= 0) {
        if (pending_exit >= 0)
          for (int j = pending_exit; j != c.e0;) {  // b's vertices between the exit and this entry
            j = (j + 1) % int(nb);
            poly.push_back(b[j]);
          }
        if (first_entry < 0) first_entry = c.e0;
        point_type const p = ak + c.t0 * dk;
        poly.push_back(p);
        o.points.push_back(p);
      } else {
        poly.push_back(ak);  // a_k strictly inside b
      }
      if (c.e1 >= 0) {
        point_type const p = ak + c.t1 * dk;
        poly.push_back(p);
        o.points.push_back(p);
        pending_exit = c.e1;
      }
    }
    for (int j = pending_exit; j != first_entry;) {  // close the loop: back to the first entry
      j = (j + 1) % int(nb);
      poly.push_back(b[j]);
    }
  } else {
    // 4. No crossing: either one polygon contains the other (their boundaries may touch) or the interiors are
    // disjoint. All of a's vertices strictly inside b: a ⊂ b. All of b's strictly inside a: b ⊂ a. Otherwise
    // the boundaries touch (identical polygons, one inside the other against its edge, or touching from
    // outside): an interior point of either inside the other means containment, and the overlap is then the
    // smaller of the two.
    auto strictly_inside = [](point_type const& p, detail::local_points<S> const& q) {
      std::size_t const n = q.size();
      for (std::size_t e = 0; e < n; ++e)
        if (!(cross(point_type(q[e + 1 == n ? 0 : e + 1] - q[e]), point_type(p - q[e])) > 0)) return false;
      return true;
    };
    auto mean = [](detail::local_points<S> const& q) {
      point_type s = point_type::Zero();
      for (auto const& p : q) s += p;
      return point_type(s / S(q.size()));
    };
    bool a_in_b = true, b_in_a = true;
    for (std::size_t k = 0; k < na; ++k) a_in_b = a_in_b && inside[k];
    for (std::size_t k = 0; k < nb && b_in_a && !a_in_b; ++k) b_in_a = strictly_inside(b[k], a);
    if (a_in_b) {
      poly = a;
    } else if (b_in_a) {
      poly = b;
    } else if (strictly_inside(mean(a), b) || strictly_inside(mean(b), a)) {
      S const area_a = detail::compute_area_moments(a.data(), na, false).area;
      S const area_b = detail::compute_area_moments(b.data(), nb, false).area;
      poly = area_a <= area_b ? a : b;
    } else {
      return std::nullopt;
    }
  }

  // 5. Moments of the overlap polygon and the contact line.
  // Relative to a vertex of the overlap itself: for a sliver 1e-12 wide the shoelace terms are then 1e-12,
  // not 1, and the centroid keeps its full relative accuracy.
  if (poly.size() < 3) return std::nullopt;  // cannot happen for valid input; keeps the compiler's flow analysis happy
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
