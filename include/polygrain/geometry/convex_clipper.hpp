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
#include <vector>

#include "polygrain/core/error.hpp"
#include "polygrain/core/vec2.hpp"
#include "polygrain/detail/format.hpp"
#include "polygrain/geometry/clip_features.hpp"
#include "polygrain/geometry/detail/area_moments.hpp"
#include "polygrain/geometry/detail/contact_line.hpp"
#include "polygrain/geometry/detail/local_frame.hpp"
#include "polygrain/geometry/overlap.hpp"

// The hot helpers of convex_clip must be inlined, which g++ does not always decide to do by itself.
#if defined(__GNUC__) || defined(__clang__)
#define POLYGRAIN_CLIPPER_INLINE inline __attribute__((always_inline))
#else
#define POLYGRAIN_CLIPPER_INLINE inline
#endif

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

  /// The same overlap, bit for bit, with a warm start (geometry/clip_features.hpp, docs/geometry.md "Warm start").
  /// reuse = false: the computation above, recording into `features` which edges can take part (an edge of b is kept
  /// when some vertex of a is not beyond the margin inside it, an edge of a likewise) and by how much the others clear
  /// the other polygon (the slack). reuse = true, which the caller may pass only while no vertex of either polygon has
  /// moved, relative to the other, by slack/2 since the features were recorded: only the cached edges are visited,
  /// through bit masks (convex_clip_warm), and a separated pair returns nothing at once; when that finds no
  /// crossing, the full computation runs and records afresh. An excluded edge has the other polygon strictly on its
  /// inner side, so it contributes no sign; the kept ones are computed with the same expressions in the same order,
  /// so the result is the one of operator(). Polygons above 16 vertices are clipped in full, never cached.
  template <class S>
  std::optional<overlap<S>> operator()(vec2<S> const* a, std::size_t na, vec2<S> const* b, std::size_t nb,
                                       clip_features<S>& features, bool reuse) const;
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
/// farthest outside (min) the half-plane left of the edge from p to p + e. The box comes as lo_yx = (lo.y, lo.x)
/// and hi_yx = (hi.y, hi.x): then the y and the x terms are the two lanes of one SIMD register.
template <class S>
POLYGRAIN_CLIPPER_INLINE void box_extent(vec2<S> const& p, vec2<S> const& e, Eigen::Array<S, 2, 1> const& lo_yx,
                Eigen::Array<S, 2, 1> const& hi_yx, S& dmin, S& dmax) noexcept {
  // d(q) = e.x (q.y − p.y) − e.y (q.x − p.x): separable in q.x and q.y, each term extremal at lo or hi.
  using lanes = Eigen::Array<S, 2, 1>;
  lanes const w(e.x(), -e.y()), r(p.y(), p.x());
  lanes const at_lo = w * (lo_yx - r), at_hi = w * (hi_yx - r);  // (y term, x term) at lo and at hi
  lanes const mn = at_lo.min(at_hi), mx = at_lo.max(at_hi);
  dmin = mn.x() + mn.y();
  dmax = mx.x() + mx.y();
}

/// Scratch storage of convex_clip: with Fixed, N elements on the stack, neither initialised nor destroyed (the
/// narrow phase of two cells must not pay for a constructor per buffer); without, n elements on the heap.
template <class T, std::size_t N, bool Fixed>
class scratch_array {
 public:
  explicit scratch_array(std::size_t) noexcept {}
  T* data() noexcept { return m_items; }

 private:
  T m_items[N];
};

template <class T, std::size_t N>
class scratch_array<T, N, false> {
 public:
  explicit scratch_array(std::size_t n) : m_items(n) {}
  T* data() noexcept { return m_items.data(); }
  void grow(std::size_t n) { m_items.resize(n); }

 private:
  std::vector<T> m_items;
};

template <class S>
struct clipped_edge {
  S t0, t1;
  int e0, e1;  // entering / leaving edge of b, −1 if none
};

/// retry_cold: the warm start found no crossing (or no room); the full clip decides.
enum class clip_status { disjoint, overlapping, retry_on_heap, retry_cold };

/// Step 5 of convex_clip, shared with its warm start: area, centroid and contact line of the overlap polygon `poly`
/// (np points relative to `origin`, which it overwrites), and the crossings moved back to world coordinates.
/// Moments are taken relative to a vertex of the overlap itself: for a sliver 1e-12 wide the shoelace terms are
/// then 1e-12, not 1, and the centroid keeps its full relative accuracy.
template <class S>
clip_status finish_overlap(vec2<S>* poly, std::size_t np, vec2<S> const& origin, S min_line_fraction, overlap<S>& o) {
  if (np < 3) return clip_status::disjoint;  // cannot happen for valid input; keeps flow analysis happy
  vec2<S> const pivot = poly[0];
  for (std::size_t k = 0; k < np; ++k) poly[k] -= pivot;
  auto const m = compute_overlap_moments(poly, np);
  if (!(m.area > 0)) return clip_status::disjoint;
  o.area = m.area;
  o.centroid = origin + (pivot + m.centroid);
  assign_contact_line(o, m, min_line_fraction);
  for (auto& p : o.points) p += origin;
  return clip_status::overlapping;
}

/// Distance units of a box filter's d: d = cross(e, q − p) is |e| times the distance, and |e| ≤ |e.x| + |e.y|.
template <class S>
POLYGRAIN_CLIPPER_INLINE S clearance(S d_beyond_margin, vec2<S> const& e) noexcept {
  return d_beyond_margin / (std::abs(e.x()) + std::abs(e.y()));
}

/// The features of a clipped pair for the warm start, tighter than the box filters: an edge of b is kept when some
/// vertex of a is not beyond the filter's margin inside it, an edge of a when some vertex of b is not; the slack is
/// the smallest clearance beyond the margin of the others. An edge excluded so has the other polygon strictly on
/// its inner side: it contributes no sign to the clip (the argument that lets the box filters skip edges, applied to
/// the vertices instead of the bounding box). O(n·m), paid only when the features are recorded.
template <class S>
void record_clip_features(vec2<S> const* a, vec2<S> const* ea, std::size_t na, vec2<S> const* b, vec2<S> const* eb,
                          std::size_t nb, S margin_factor, clip_features<S>& f) {
  using point_type = vec2<S>;
  S slack = std::numeric_limits<S>::infinity();
  std::uint32_t active = 0, relevant = 0;
  for (std::size_t e = 0; e < nb; ++e) {
    S least = std::numeric_limits<S>::infinity();
    for (std::size_t k = 0; k < na; ++k) least = std::min(least, cross(eb[e], point_type(a[k] - b[e])));
    S const margin = margin_factor * (std::abs(eb[e].x()) + std::abs(eb[e].y()));
    if (least > margin) slack = std::min(slack, clearance(least - margin, eb[e]));
    else active |= std::uint32_t(1) << e;
  }
  for (std::size_t k = 0; k < na; ++k) {
    S least = std::numeric_limits<S>::infinity();
    for (std::size_t e = 0; e < nb; ++e) least = std::min(least, cross(ea[k], point_type(b[e] - a[k])));
    S const margin = margin_factor * (std::abs(ea[k].x()) + std::abs(ea[k].y()));
    if (least > margin) slack = std::min(slack, clearance(least - margin, ea[k]));
    else relevant |= std::uint32_t(1) << k;
  }
  f.state = clip_features<S>::kind::clipped;
  f.active = active;
  f.relevant = relevant;
  f.slack = slack;
}

/// The body of convex_clipper::operator() (see the algorithm there), writing into `o` when it returns
/// overlapping. Fixed: both polygons have at most inline_vertices vertices and every buffer lives on the stack;
/// should the overlap polygon not fit its buffer, which valid input never does, it returns retry_on_heap and the
/// caller repeats with Fixed = false. Both variants do exactly the same arithmetic.
/// features (Fixed only): null, or where to record the warm start's features (convex_clip_warm reads them).
template <bool Fixed, class S>
clip_status convex_clip(vec2<S> const* a_world, std::size_t na, vec2<S> const* b_world, std::size_t nb,
                        S min_line_fraction, overlap<S>& o, clip_features<S>* features = nullptr) {
  using point_type = vec2<S>;
  constexpr std::size_t N = inline_vertices;

  point_type const origin = a_world[0];
  scratch_array<point_type, N, Fixed> a_buf(na), b_buf(nb), ea_buf(na), eb_buf(nb);
  point_type* const a = a_buf.data();
  point_type* const b = b_buf.data();
  point_type* const ea = ea_buf.data();
  point_type* const eb = eb_buf.data();
  point_type alo, ahi, blo, bhi;
  for (std::size_t k = 0; k < na; ++k) a[k] = a_world[k] - origin;
  for (std::size_t e = 0; e < nb; ++e) b[e] = b_world[e] - origin;
  alo = ahi = a_world[0] - origin;  // = a[0], read from the input: g++ cannot tell that the scratch is filled
  for (std::size_t k = 0; k < na; ++k) {
    ea[k] = a[k + 1 == na ? 0 : k + 1] - a[k];
    alo = alo.cwiseMin(a[k]);
    ahi = ahi.cwiseMax(a[k]);
  }
  blo = bhi = b_world[0] - origin;
  for (std::size_t e = 0; e < nb; ++e) {
    eb[e] = b[e + 1 == nb ? 0 : e + 1] - b[e];
    blo = blo.cwiseMin(b[e]);
    bhi = bhi.cwiseMax(b[e]);
  }
  bool const record = features != nullptr;
  if (record) features->fresh = true, features->state = clip_features<S>::kind::none;
  scratch_array<std::uint32_t, N, Fixed> active_buf(nb);
  std::uint32_t* const active = active_buf.data();
  std::size_t n_active = 0;
  scratch_array<unsigned char, N, Fixed> relevant_buf(na);
  unsigned char* const relevant = relevant_buf.data();
  if (ahi.x() < blo.x() || bhi.x() < alo.x() || ahi.y() < blo.y() || bhi.y() < alo.y()) return clip_status::disjoint;

  // 0. Box filters. |rounding error of d| ≤ ~8 ε (|e.x| + |e.y|) span; the margin is 4 times that.
  S const span = std::max({std::abs(alo.x()), std::abs(alo.y()), std::abs(ahi.x()), std::abs(ahi.y()),
                           std::abs(blo.x()), std::abs(blo.y()), std::abs(bhi.x()), std::abs(bhi.y())});
  S const margin_factor = 32 * std::numeric_limits<S>::epsilon() * span;
  Eigen::Array<S, 2, 1> const alo_yx(alo.y(), alo.x()), ahi_yx(ahi.y(), ahi.x());
  Eigen::Array<S, 2, 1> const blo_yx(blo.y(), blo.x()), bhi_yx(bhi.y(), bhi.x());
  for (std::size_t e = 0; e < nb; ++e) {
    S dmin, dmax;
    box_extent(b[e], eb[e], alo_yx, ahi_yx, dmin, dmax);
    S const margin = margin_factor * (std::abs(eb[e].x()) + std::abs(eb[e].y()));
    if (dmax < -margin) {  // a's box wholly outside this edge of b
      if (record) features->state = clip_features<S>::kind::separated, features->slack = clearance(-dmax - margin, eb[e]);
      return clip_status::disjoint;
    }
    if (!(dmin > margin)) active[n_active++] = std::uint32_t(e);
  }
  for (std::size_t k = 0; k < na; ++k) {
    S dmin, dmax;
    box_extent(a[k], ea[k], blo_yx, bhi_yx, dmin, dmax);
    S const margin = margin_factor * (std::abs(ea[k].x()) + std::abs(ea[k].y()));
    if (dmax < -margin) {  // b's box wholly outside this edge of a
      if (record) features->state = clip_features<S>::kind::separated, features->slack = clearance(-dmax - margin, ea[k]);
      return clip_status::disjoint;
    }
    relevant[k] = !(dmin > margin);
  }

  // 1. Signed distances of the endpoints of relevant edges to the active edges of b, and per vertex the bit
  // set of active edges it is not strictly inside (one 64-bit word per 64 active edges: one word for cells).
  std::size_t const words = Fixed || n_active == 0 ? 1 : (n_active + 63) / 64;
  scratch_array<S, N * N, Fixed> d_buf(na * (n_active == 0 ? 1 : n_active));
  scratch_array<std::uint64_t, N, Fixed> outside_buf(na * words);
  scratch_array<unsigned char, N, Fixed> computed_buf(na);
  scratch_array<point_type, N, Fixed> act_b_buf(nb), act_eb_buf(nb);
  S* const d = d_buf.data();
  std::uint64_t* const outside = outside_buf.data();
  unsigned char* const computed = computed_buf.data();
  point_type* const act_b = act_b_buf.data();  // b_e and its edge for the active edges, in order: the inner
  point_type* const act_eb = act_eb_buf.data();  // loop below then streams through memory without indirection
  for (std::size_t i = 0; i < n_active; ++i) act_b[i] = b[active[i]], act_eb[i] = eb[active[i]];
  for (std::size_t k = 0; k < na; ++k) {
    computed[k] = relevant[k] | relevant[k == 0 ? na - 1 : k - 1];
    if (!computed[k]) continue;
    point_type const ak = a[k];
    S* const dk = d + k * n_active;
    for (std::size_t w = 0; w < words; ++w) {
      std::size_t const i0 = 64 * w, i1 = std::min(n_active, i0 + 64);
      std::uint64_t bits = 0;  // in a register: or-ing into memory makes a store-to-load chain
      for (std::size_t i = i0; i < i1; ++i) {
        S const v = cross(act_eb[i], point_type(ak - act_b[i]));
        dk[i] = v;
        bits |= std::uint64_t(!(v > 0)) << (i - i0);
      }
      outside[k * words + w] = bits;
    }
  }

  // 2. Clip the relevant edges of a. Only the half-planes one end violates matter (both ends inside: no
  // constraint; both ends outside one: the edge misses b); they are visited in increasing edge order so that
  // ties resolve as in a plain loop over all edges.
  scratch_array<clipped_edge<S>, N, Fixed> edges_buf(na);
  scratch_array<unsigned char, N, Fixed> has_buf(na);
  clipped_edge<S>* const edges = edges_buf.data();
  unsigned char* const has = has_buf.data();
  std::size_t start = na;
  for (std::size_t k = 0; k < na; ++k) {
    has[k] = 0;
    if (!relevant[k]) continue;
    std::size_t const k1 = k + 1 == na ? 0 : k + 1;
    S const* const d0 = d + k * n_active;
    S const* const d1 = d + k1 * n_active;
    std::uint64_t const* const out0 = outside + k * words;
    std::uint64_t const* const out1 = outside + k1 * words;
    bool misses = false;
    for (std::size_t w = 0; w < words; ++w) misses |= (out0[w] & out1[w]) != 0;
    if (misses) continue;
    clipped_edge<S> c{S(0), S(1), -1, -1};
    for (std::size_t w = 0; w < words; ++w) {
      for (std::uint64_t bits = out0[w] | out1[w]; bits != 0; bits &= bits - 1) {
        unsigned const bit = lowest_set_bit(bits);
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
    if (!(c.t0 < c.t1)) continue;  // grazes a vertex of b, or touches it
    edges[k] = c;
    has[k] = 1;
    if (start == na && c.e0 >= 0) start = k;
  }

  // The overlap polygon: at most 2 points per edge of a plus the pieces of ∂b, ≤ 2·na + nb points when the
  // exits and entries go once around b (always, for valid input). The fixed buffer holds 3·N; should a piece
  // of ∂b not fit, the caller starts over on the heap.
  scratch_array<point_type, 3 * N, Fixed> poly_buf(2 * na + nb);
  point_type* poly = poly_buf.data();
  std::size_t np = 0, poly_capacity = Fixed ? 3 * N : 2 * na + nb;
  auto append_b = [&](int from, int to) {  // b's vertices from+1 … to (cyclic), the piece of ∂b inside a
    int const mb = int(nb);
    std::size_t const count = std::size_t(to >= from ? to - from : to - from + mb);
    if (np + count > poly_capacity) {
      if constexpr (Fixed) {
        return false;
      } else {
        poly_capacity = 2 * (np + count);
        poly_buf.grow(poly_capacity);
        poly = poly_buf.data();
      }
    }
    for (int j = from; j != to;) {
      j = j + 1 == mb ? 0 : j + 1;
      poly[np++] = b[j];
    }
    return true;
  };

  // 3. The overlap boundary, starting at the first edge that enters b (so that points[0] is an entry).
  if (start < na) {
    o.points.resize(2 * na);  // inline for na ≤ N: inline_crossings = 2·N
    point_type* const points = o.points.data();
    std::size_t n_points = 0;
    int pending_exit = -1;  // edge of b through which a left b last
    int first_entry = -1;
    for (std::size_t i = 0, k = start; i < na; ++i, k = k + 1 == na ? 0 : k + 1) {
      if (!has[k]) continue;
      clipped_edge<S> const& c = edges[k];
      if (c.e0 >= 0) {
        if (pending_exit >= 0 && !append_b(pending_exit, c.e0)) return clip_status::retry_on_heap;
        if (first_entry < 0) first_entry = c.e0;
        point_type const p = a[k] + c.t0 * ea[k];
        poly[np++] = p;
        points[n_points++] = p;
      } else {
        poly[np++] = a[k];  // a_k strictly inside b
      }
      if (c.e1 >= 0) {
        point_type const p = a[k] + c.t1 * ea[k];
        poly[np++] = p;
        points[n_points++] = p;
        pending_exit = c.e1;
      }
    }
    if (!append_b(pending_exit, first_entry)) return clip_status::retry_on_heap;  // close the loop
    o.points.resize(n_points);
    if (record) record_clip_features(a, ea, na, b, eb, nb, margin_factor, *features);
  } else {
    // 4. No crossing: either one polygon contains the other (their boundaries may touch) or the interiors are
    // disjoint. All of a's vertices strictly inside b: a ⊂ b. All of b's strictly inside a: b ⊂ a. Otherwise
    // the boundaries touch (identical polygons, one inside the other against its edge, or touching from
    // outside): an interior point of either inside the other means containment, and the overlap is then the
    // smaller of the two.
    auto inside = [&](std::size_t k) {  // a_k strictly inside b (vertices of irrelevant edges only: outside)
      if (!computed[k]) return false;
      for (std::size_t w = 0; w < words; ++w)
        if (outside[k * words + w] != 0) return false;
      return true;
    };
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
    bool use_a;
    if (a_in_b) {
      use_a = true;
    } else if (b_in_a) {
      use_a = false;
    } else if (strictly_inside(mean(a, na), b, eb, nb) || strictly_inside(mean(b, nb), a, ea, na)) {
      S const area_a = compute_area_moments(a, na, false).area;
      S const area_b = compute_area_moments(b, nb, false).area;
      use_a = area_a <= area_b;
    } else {
      return clip_status::disjoint;
    }
    // poly holds ≥ 2·na + nb ≥ max(na, nb) points.
    np = use_a ? na : nb;
    std::copy(use_a ? a : b, (use_a ? a : b) + np, poly);
    o.points.clear();
  }

  return finish_overlap(poly, np, origin, min_line_fraction, o);
}

/// The warm start of convex_clip<true> (features.state == clipped, both polygons ≤ inline_vertices): the same
/// arithmetic on the cached edges only, driven by bit masks so that its cost follows the edges that take part, not
/// the vertex count. Vertices are made relative to a[0] exactly as there, the distances d of the computed vertices
/// to the active edges are the same expressions in the same order, the crossings are chosen by the same
/// comparisons, and the overlap polygon is walked from the same start: the result is the one of convex_clip, bit
/// for bit. retry_cold when no crossing is found (containment and touching need every vertex).
template <class S>
clip_status convex_clip_warm(vec2<S> const* a_world, std::size_t na, vec2<S> const* b_world, std::size_t nb,
                             S min_line_fraction, overlap<S>& o, clip_features<S> const& features) {
  using point_type = vec2<S>;
  constexpr std::size_t N = inline_vertices;
  auto ones = [](std::size_t n) { return n >= 32 ? ~std::uint32_t(0) : (std::uint32_t(1) << n) - 1; };
  std::uint32_t const relevant = features.relevant & ones(na);
  std::uint32_t const active_mask = features.active & ones(nb);
  // Vertex k is computed when edge k or edge k − 1 is relevant.
  std::uint32_t const computed = (relevant | (relevant << 1) | (relevant >> (na - 1))) & ones(na);
  point_type const origin = a_world[0];
  point_type a[N], ea[N], act_b[N], act_eb[N];
  std::uint32_t active[N];
  std::size_t n_active = 0;
  for (std::uint32_t m = computed; m != 0; m &= m - 1) {
    unsigned const k = lowest_set_bit(m);
    a[k] = a_world[k] - origin;
  }
  for (std::uint32_t m = relevant; m != 0; m &= m - 1) {
    unsigned const k = lowest_set_bit(m);
    ea[k] = a[k + 1 == na ? 0 : k + 1] - a[k];
  }
  for (std::uint32_t m = active_mask; m != 0; m &= m - 1) {
    unsigned const e = lowest_set_bit(m);
    point_type const be = b_world[e] - origin, be1 = b_world[e + 1 == nb ? 0 : e + 1] - origin;
    act_b[n_active] = be;
    act_eb[n_active] = be1 - be;
    active[n_active++] = e;
  }
  S d[N * N];
  std::uint64_t outside[N];
  for (std::uint32_t m = computed; m != 0; m &= m - 1) {
    unsigned const k = lowest_set_bit(m);
    point_type const ak = a[k];
    S* const dk = d + k * n_active;
    std::uint64_t bits = 0;
    for (std::size_t i = 0; i < n_active; ++i) {
      S const v = cross(act_eb[i], point_type(ak - act_b[i]));
      dk[i] = v;
      bits |= std::uint64_t(!(v > 0)) << i;
    }
    outside[k] = bits;
  }
  clipped_edge<S> edges[N];
  std::uint32_t has = 0;
  std::size_t start = na;
  for (std::uint32_t m = relevant; m != 0; m &= m - 1) {
    unsigned const k = lowest_set_bit(m);
    std::size_t const k1 = k + 1 == na ? 0 : k + 1;
    std::uint64_t const out0 = outside[k], out1 = outside[k1];
    if ((out0 & out1) != 0) continue;
    S const* const d0 = d + k * n_active;
    S const* const d1 = d + k1 * n_active;
    clipped_edge<S> c{S(0), S(1), -1, -1};
    for (std::uint64_t bits = out0 | out1; bits != 0; bits &= bits - 1) {
      unsigned const i = lowest_set_bit(bits);
      int const e = int(active[i]);
      S const u = d0[i], v = d1[i];
      S const t = u / (u - v);
      if (out1 >> i & 1) {
        if (c.e1 < 0 || t < c.t1) c.t1 = t, c.e1 = e;
      } else {
        if (c.e0 < 0 || t > c.t0) c.t0 = t, c.e0 = e;
      }
    }
    if (!(c.t0 < c.t1)) continue;
    edges[k] = c;
    has |= std::uint32_t(1) << k;
    if (start == na && c.e0 >= 0) start = k;
  }
  if (start == na) return clip_status::retry_cold;

  point_type poly[3 * N];
  std::size_t np = 0;
  auto append_b = [&](int from, int to) {  // as in convex_clip, b's vertices made relative on the way
    int const mb = int(nb);
    std::size_t const count = std::size_t(to >= from ? to - from : to - from + mb);
    if (np + count > 3 * N) return false;
    for (int j = from; j != to;) {
      j = j + 1 == mb ? 0 : j + 1;
      poly[np++] = b_world[j] - origin;
    }
    return true;
  };
  o.points.resize(2 * na);
  point_type* const points = o.points.data();
  std::size_t n_points = 0;
  int pending_exit = -1, first_entry = -1;
  // The edges with a piece inside b, cyclically from start: those at or after it, then those before.
  std::uint32_t const from_start = has & ~ones(start), before_start = has & ones(start);
  for (std::uint32_t const part : {from_start, before_start}) {
    for (std::uint32_t m = part; m != 0; m &= m - 1) {
      unsigned const k = lowest_set_bit(m);
      clipped_edge<S> const& c = edges[k];
      if (c.e0 >= 0) {
        if (pending_exit >= 0 && !append_b(pending_exit, c.e0)) return clip_status::retry_cold;
        if (first_entry < 0) first_entry = c.e0;
        point_type const p = a[k] + c.t0 * ea[k];
        poly[np++] = p;
        points[n_points++] = p;
      } else {
        poly[np++] = a[k];
      }
      if (c.e1 >= 0) {
        point_type const p = a[k] + c.t1 * ea[k];
        poly[np++] = p;
        points[n_points++] = p;
        pending_exit = c.e1;
      }
    }
  }
  if (!append_b(pending_exit, first_entry)) return clip_status::retry_cold;
  o.points.resize(n_points);
  return finish_overlap(poly, np, origin, min_line_fraction, o);
}
}  // namespace detail

template <class S>
std::optional<overlap<S>> convex_clipper::operator()(vec2<S> const* a, std::size_t na, vec2<S> const* b,
                                                     std::size_t nb) const {
  if (na < 3 || nb < 3)
    throw invalid_polygon(polygrain::detail::concat("convex_overlap: polygons need at least 3 vertices, got ", na,
                                                    " and ", nb));
  // One named result for every return: built in the caller's object (NRVO), never copied. Engaged from the
  // start because libstdc++ 12 zeroes the whole ~600-byte storage of a default-constructed (empty) optional,
  // while in-place construction only runs overlap's member initialisers.
  std::optional<overlap<S>> result(std::in_place);
  using detail::clip_status;
  clip_status status = clip_status::retry_on_heap;
  if (na <= detail::inline_vertices && nb <= detail::inline_vertices)
    status = detail::convex_clip<true>(a, na, b, nb, S(min_line_fraction), *result);
  if (status == clip_status::retry_on_heap)
    status = detail::convex_clip<false>(a, na, b, nb, S(min_line_fraction), *result);
  if (status != clip_status::overlapping) result.reset();
  return result;
}

template <class S>
std::optional<overlap<S>> convex_clipper::operator()(vec2<S> const* a, std::size_t na, vec2<S> const* b,
                                                     std::size_t nb, clip_features<S>& features, bool reuse) const {
  static_assert(detail::inline_vertices <= clip_features<S>::max_vertices, "one bit per edge");
  if (na < 3 || nb < 3 || na > detail::inline_vertices || nb > detail::inline_vertices) {
    features.state = clip_features<S>::kind::none;  // no warm start beyond the stack buffers
    features.fresh = true;
    return (*this)(a, na, b, nb);
  }
  std::optional<overlap<S>> result(std::in_place);
  using detail::clip_status;
  reuse = reuse && features.state != clip_features<S>::kind::none;
  clip_status status = clip_status::retry_cold;
  if (reuse && features.state == clip_features<S>::kind::separated) {
    features.fresh = false;
    status = clip_status::disjoint;
  } else if (reuse) {
    features.fresh = false;
    status = detail::convex_clip_warm(a, na, b, nb, S(min_line_fraction), *result, features);
  }
  if (status == clip_status::retry_cold)
    status = detail::convex_clip<true>(a, na, b, nb, S(min_line_fraction), *result, &features);
  if (status == clip_status::retry_on_heap) {
    features.state = clip_features<S>::kind::none;
    features.fresh = true;
    status = detail::convex_clip<false>(a, na, b, nb, S(min_line_fraction), *result);
  }
  if (status != clip_status::overlapping) result.reset();
  return result;
}

}  // namespace polygrain::geometry

#undef POLYGRAIN_CLIPPER_INLINE
