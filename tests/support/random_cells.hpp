// SPDX-License-Identifier: MIT
// Test support: deterministic random Voronoi-like convex cells (4–10 vertices, area 1) and pairs of them with
// a prescribed overlap, shallow or deep. Shared by the differential tests and the overlap benchmark so that
// both measure the same population of contacts.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <vector>

#include "polygrain/core/vec2.hpp"

namespace polygrain_test {

using point = polygrain::vec2<double>;
using cell = std::vector<point>;  ///< convex, counter-clockwise, open

/// std::mt19937_64 with our own mappings to [0, 1) and to integers: the standard distributions are
/// implementation-defined, and the cells must be identical on every standard library.
class random_source {
 public:
  explicit random_source(std::uint64_t seed) : m_engine(seed) {}

  /// Uniform in [0, 1): the top 53 bits of one draw.
  double uniform() { return double(m_engine() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Uniform in {lo, …, hi}; the modulo bias (< 2⁻⁶⁰) is irrelevant here.
  int integer(int lo, int hi) { return lo + int(m_engine() % std::uint64_t(hi - lo + 1)); }

 private:
  std::mt19937_64 m_engine;
};

namespace detail {

inline double cross(point const& u, point const& v) { return u.x() * v.y() - u.y() * v.x(); }

inline double signed_area(cell const& c) {
  double a2 = 0;
  for (std::size_t k = 0; k < c.size(); ++k) a2 += cross(c[k] - c[0], c[(k + 1) % c.size()] - c[0]);
  return a2 / 2;
}

inline point centroid(cell const& c) {
  double a2 = 0;
  point s = point::Zero();
  for (std::size_t k = 0; k < c.size(); ++k) {
    point const p0 = c[k] - c[0], p1 = c[(k + 1) % c.size()] - c[0];
    double const w = cross(p0, p1);
    a2 += w;
    s += (p0 + p1) * w;
  }
  return point(c[0] + s / (3 * a2));
}

/// Convex hull (Andrew's monotone chain), counter-clockwise, collinear points dropped.
inline cell convex_hull(cell p) {
  std::sort(p.begin(), p.end(),
            [](point const& l, point const& r) { return l.x() < r.x() || (l.x() == r.x() && l.y() < r.y()); });
  cell h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 1] - h[k - 2], p[i] - h[k - 2]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(h[k - 1] - h[k - 2], p[i] - h[k - 2]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  return h;
}

/// Area of a ∩ b by Sutherland–Hodgman (a clipped by each half-plane of b): an implementation independent of
/// the library's clippers, used to place the pairs. Both convex CCW with at most 16 vertices.
inline double overlap_area(cell const& a, cell const& b) {
  constexpr std::size_t capacity = 64;  // 16 vertices + at most one per clipping edge
  if (a.size() > 16 || b.size() > 16) throw std::invalid_argument("overlap_area: more than 16 vertices");
  std::array<point, capacity> buf[2];
  std::size_t n = a.size();
  for (std::size_t k = 0; k < n; ++k) buf[0][k] = a[k] - a[0];
  int cur = 0;
  for (std::size_t e = 0; e < b.size() && n > 0; ++e) {
    point const q0 = b[e] - a[0], edge = b[(e + 1) % b.size()] - b[e];
    auto const& in = buf[cur];
    auto& out = buf[1 - cur];
    std::size_t m = 0;
    for (std::size_t k = 0; k < n; ++k) {
      point const& p0 = in[k];
      point const& p1 = in[(k + 1) % n];
      double const d0 = cross(edge, p0 - q0), d1 = cross(edge, p1 - q0);
      if (d0 > 0) out[m++] = p0;
      if ((d0 > 0) != (d1 > 0)) out[m++] = p0 + (d0 / (d0 - d1)) * (p1 - p0);
    }
    n = m;
    cur = 1 - cur;
  }
  double a2 = 0;
  for (std::size_t k = 0; k < n; ++k) a2 += cross(buf[cur][k], buf[cur][(k + 1) % n]);
  return a2 / 2;
}

inline cell transformed(cell const& c, double angle, point const& shift) {
  double const cs = std::cos(angle), sn = std::sin(angle);
  cell r(c.size());
  for (std::size_t k = 0; k < c.size(); ++k)
    r[k] = point(cs * c[k].x() - sn * c[k].y() + shift.x(), sn * c[k].x() + cs * c[k].y() + shift.y());
  return r;
}

inline double circumradius(cell const& c) {
  double r2 = 0;
  for (point const& p : c) r2 = std::max(r2, p.squaredNorm());
  return std::sqrt(r2);
}

}  // namespace detail

/// A random convex cell like those of a jittered-lattice Voronoi tessellation: 4–10 vertices at jittered
/// angles on a perturbed circle, made convex (reflex vertices dropped), then centred on its centroid and
/// scaled to area 1. Cells with an edge shorter than 0.03 or an interior angle above 175° are redrawn, so the
/// population stays generic (no near-collinear vertices), as real cells are.
inline cell random_cell(random_source& rng) {
  constexpr double pi = 3.14159265358979323846;
  for (;;) {
    int const n = rng.integer(4, 10);
    double const phase = rng.uniform(0, 2 * pi);
    cell p(static_cast<std::size_t>(n));
    for (int k = 0; k < n; ++k) {
      double const theta = phase + 2 * pi * (k + 0.7 * (rng.uniform() - 0.5)) / n;
      double const r = 1 + 0.3 * (rng.uniform() - 0.5);
      p[std::size_t(k)] = point(r * std::cos(theta), r * std::sin(theta));
    }
    cell c = detail::convex_hull(p);
    if (c.size() < 4) continue;
    point const g = detail::centroid(c);
    double const scale = 1 / std::sqrt(detail::signed_area(c));
    for (point& q : c) q = (q - g) * scale;
    bool generic = true;
    for (std::size_t k = 0; k < c.size() && generic; ++k) {
      point const e0 = c[(k + 1) % c.size()] - c[k];
      point const e1 = c[(k + 2) % c.size()] - c[(k + 1) % c.size()];
      double const sin_turn = detail::cross(e0, e1) / (e0.norm() * e1.norm());
      generic = e0.norm() >= 0.03 && sin_turn >= std::sin(5 * pi / 180);
    }
    if (generic) return c;
  }
}

/// A random cell stretched to the aspect ratio `aspect` (x by √aspect, y by 1/√aspect: area stays 1).
inline cell random_elongated_cell(random_source& rng, double aspect) {
  cell c = random_cell(rng);
  double const sx = std::sqrt(aspect);
  for (point& q : c) q = point(q.x() * sx, q.y() / sx);
  return c;
}

enum class overlap_depth {
  shallow,  ///< 0.5–2 % of the smaller area: the ordinary contact of a dense packing
  deep,     ///< 5–30 %: rare in a simulation, but where multiple crossing pairs appear
  crossed,  ///< two elongated cells crossed like an X: mostly 4 crossings, C from two chords
};

struct cell_pair {
  cell a, b;          ///< world-frame, convex, CCW
  double fraction{};  ///< area(a ∩ b) / min(area a, area b), as placed (Sutherland–Hodgman)
  overlap_depth depth{};
};

/// Two random cells, rotated at random, a centred at a random point of [−10, 10]², b moved from a's centre
/// along a random direction until the overlap is the target fraction (drawn in the range of `depth`) of the
/// smaller area, to 0.1 %. The separation is found by bisection: √area(a ∩ (b + s·u)) is concave in s
/// (Brunn–Minkowski), so the overlap crosses the target exactly once between s = 0 and touching.
inline cell_pair random_pair(random_source& rng, overlap_depth depth) {
  constexpr double pi = 3.14159265358979323846;
  for (;;) {
    double const target = depth == overlap_depth::shallow ? rng.uniform(0.005, 0.02) : rng.uniform(0.05, 0.30);
    cell const ca = random_cell(rng), cb = random_cell(rng);
    point const centre(rng.uniform(-10, 10), rng.uniform(-10, 10));
    double const phi = rng.uniform(0, 2 * pi);
    point const u(std::cos(phi), std::sin(phi));
    cell const a = detail::transformed(ca, rng.uniform(0, 2 * pi), centre);
    double const beta = rng.uniform(0, 2 * pi);
    double const smaller = std::min(detail::signed_area(a), detail::signed_area(cb));
    auto fraction_at = [&](double s, cell& b) {
      b = detail::transformed(cb, beta, point(centre + s * u));
      return detail::overlap_area(a, b) / smaller;
    };
    cell b;
    double lo = 0, hi = detail::circumradius(ca) + detail::circumradius(cb);
    if (!(fraction_at(lo, b) > target)) continue;  // never for area-1 cells sharing a centre; kept for safety
    for (int it = 0; it < 200; ++it) {
      double const s = (lo + hi) / 2;
      double const f = fraction_at(s, b);
      if (std::abs(f - target) <= 1e-3 * target) return {a, b, f, depth};
      (f > target ? lo : hi) = s;
    }
  }
}

/// Two elongated cells (aspect 2.5–4) crossed at 45°–135°, centres at most 0.3 apart, random position and
/// orientation: the case of 4 (sometimes 2 or 6) crossings that round cells almost never produce.
inline cell_pair crossed_pair(random_source& rng) {
  constexpr double pi = 3.14159265358979323846;
  for (;;) {
    point const centre(rng.uniform(-10, 10), rng.uniform(-10, 10));
    double const theta = rng.uniform(0, 2 * pi);
    double const r = 0.3 * std::sqrt(rng.uniform()), phi = rng.uniform(0, 2 * pi);
    cell const a = detail::transformed(random_elongated_cell(rng, rng.uniform(2.5, 4)), theta, centre);
    cell const b =
        detail::transformed(random_elongated_cell(rng, rng.uniform(2.5, 4)), theta + rng.uniform(pi / 4, 3 * pi / 4),
                            point(centre + r * point(std::cos(phi), std::sin(phi))));
    double const f = detail::overlap_area(a, b) / std::min(detail::signed_area(a), detail::signed_area(b));
    if (f > 0) return {a, b, f, overlap_depth::crossed};
  }
}

/// Touching neighbours as a tessellation makes them: a random cell and its point reflection through the
/// midpoint of one of its edges, the two shared vertices copied exactly (as Voronoi neighbours share them).
/// The overlap is empty.
inline cell_pair edge_sharing_pair(random_source& rng) {
  constexpr double pi = 3.14159265358979323846;
  cell const a =
      detail::transformed(random_cell(rng), rng.uniform(0, 2 * pi), point(rng.uniform(-10, 10), rng.uniform(-10, 10)));
  std::size_t const n = a.size(), e = std::size_t(rng.integer(0, int(n) - 1)), e1 = (e + 1) % n;
  point const twice_mid = a[e] + a[e1];
  cell b(n);
  for (std::size_t i = 0; i < n; ++i) {  // a rotation by π keeps the counter-clockwise order
    std::size_t const j = (e + i) % n;
    b[i] = j == e ? a[e1] : j == e1 ? a[e] : point(twice_mid - a[j]);
  }
  return {a, b, 0, overlap_depth::shallow};
}

/// `count` pairs, shallow and deep in equal proportion (drawn at random), reproducible from `seed`.
inline std::vector<cell_pair> random_pairs(std::uint64_t seed, std::size_t count) {
  random_source rng(seed);
  std::vector<cell_pair> pairs;
  pairs.reserve(count);
  for (std::size_t k = 0; k < count; ++k)
    pairs.push_back(random_pair(rng, rng.uniform() < 0.5 ? overlap_depth::shallow : overlap_depth::deep));
  return pairs;
}

/// The cell in another scalar type (rounded coordinate by coordinate).
template <class S>
std::vector<polygrain::vec2<S>> cast_cell(cell const& c) {
  std::vector<polygrain::vec2<S>> r(c.size());
  for (std::size_t k = 0; k < c.size(); ++k) r[k] = c[k].cast<S>();
  return r;
}

}  // namespace polygrain_test
