// SPDX-License-Identifier: MIT
// convex_overlap with the default convex_clipper: analytic cases, the degenerate suite with exact expected
// values (shared edges, vertex on edge, vertex on vertex, collinear edges, containment, identical, 1e-12
// perturbations, slivers, huge offsets), a Sutherland–Hodgman cross-check on grid-snapped (maximally
// degenerate) pairs, and the invariances. The differential test against Boost.Geometry lives in
// convex_overlap_differential_test.cpp.
#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "catch.hpp"
#include "polygrain/geometry/convex_overlap.hpp"
#include "polygrain/geometry/polygon.hpp"

using polygrain::vec2;
using polygrain::geometry::contact_line_kind;
using polygrain::geometry::convex_overlap;
using v2 = vec2<double>;
using ring = std::vector<v2>;

namespace {

ring box(double x0, double y0, double x1, double y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }
ring shifted(ring r, v2 const& d) {
  for (auto& p : r) p += d;
  return r;
}
ring rotated(ring r, double angle, v2 const& about) {
  double const c = std::cos(angle), s = std::sin(angle);
  for (auto& p : r) {
    v2 const q = p - about;
    p = about + v2(c * q.x() - s * q.y(), s * q.x() + c * q.y());
  }
  return r;
}
ring regular(int n, double radius, v2 const& centre, double phase = 0) {
  ring r;
  for (int k = 0; k < n; ++k)
    r.push_back(centre + radius * v2(std::cos(phase + 2 * M_PI * k / n), std::sin(phase + 2 * M_PI * k / n)));
  return r;
}

bool finite(polygrain::geometry::overlap<double> const& o) {
  bool ok = std::isfinite(o.area) && o.centroid.allFinite() && o.contact_line.allFinite() &&
            std::isfinite(o.principal_length);
  for (auto const& p : o.points) ok = ok && p.allFinite();
  return ok;
}

// Independent reference for the area: Sutherland–Hodgman clipping of a by the half-planes of b.
double reference_area(ring const& a, ring const& b) {
  ring poly = a;
  for (std::size_t e = 0; e < b.size() && !poly.empty(); ++e) {
    v2 const p0 = b[e], p1 = b[(e + 1) % b.size()];
    auto side = [&](v2 const& q) { return polygrain::cross(v2(p1 - p0), v2(q - p0)); };
    ring out;
    for (std::size_t k = 0; k < poly.size(); ++k) {
      v2 const s = poly[k], t = poly[(k + 1) % poly.size()];
      double const ds = side(s), dt = side(t);
      if (ds >= 0) out.push_back(s);
      if ((ds >= 0) != (dt >= 0)) out.push_back(s + (ds / (ds - dt)) * (t - s));
    }
    poly.swap(out);
  }
  double a2 = 0;
  for (std::size_t k = 0; k < poly.size(); ++k) a2 += polygrain::cross(poly[k], poly[(k + 1) % poly.size()]);
  return a2 / 2;
}

bool near_perpendicular_chords(polygrain::geometry::overlap<double> const& o) {
  std::size_t const pairs = o.points.size() / 2;
  for (std::size_t i = 0; i < pairs; ++i)
    for (std::size_t j = 0; j < pairs; ++j) {
      v2 const ci = o.points[2 * i + 1] - o.points[2 * i], cj = o.points[2 * j + 1] - o.points[2 * j];
      if (std::abs(ci.dot(cj)) < 1e-6 * ci.norm() * cj.norm()) return true;
    }
  return false;
}

}  // namespace

TEST_CASE("geometry: overlap of two crossing rectangles (2 crossings)", "[geometry][overlap]") {
  auto const o = convex_overlap(box(0, 0, 1, 1), box(0.5, 0.25, 1.5, 0.75));
  REQUIRE(o);
  CHECK(o->area == Approx(0.25));
  CHECK((o->centroid - v2(0.75, 0.5)).norm() < 1e-15);
  REQUIRE(o->crossing_count() == 2);
  // points[0] enters ∂a (the overlap boundary switches from ∂b to ∂a there): a's right edge is entered at
  // y = 0.25 and left at y = 0.75.
  CHECK((o->points[0] - v2(1, 0.25)).norm() < 1e-15);
  CHECK((o->points[1] - v2(1, 0.75)).norm() < 1e-15);
  CHECK(o->line_kind == contact_line_kind::chords);
  CHECK((o->contact_line - v2(0, 0.5)).norm() < 1e-15);
  CHECK(o->contact_length() == Approx(0.5));
  CHECK(o->principal_length == Approx(0.5));  // a 0.5 × 0.5 square
}

TEST_CASE("geometry: pathological contacts with 4 and 6 crossings", "[geometry][overlap]") {
  SECTION("a cross: 4 crossings, the two chords add up") {
    auto const o = convex_overlap(box(-2, -0.5, 2, 0.5), box(-0.25, -3, 0.25, 3));
    REQUIRE(o);
    CHECK(o->area == Approx(0.5));
    REQUIRE(o->crossing_count() == 4);
    CHECK(o->line_kind == contact_line_kind::chords);
    // a's pieces inside b are its bottom edge (→ +x) and its top edge (→ −x): flipped and summed, |C| = 2 × 0.5.
    CHECK(std::abs(o->contact_line.y()) < 1e-15);
    CHECK(std::abs(o->contact_line.x()) == Approx(1.0));
  }
  SECTION("two triangles forming a hexagram: 6 crossings") {
    auto const o = convex_overlap(regular(3, 1, v2(0, 0), 0.1), regular(3, 1, v2(0, 0), 0.1 + M_PI / 3));
    REQUIRE(o);
    REQUIRE(o->crossing_count() == 6);
    // The overlap is the regular hexagon of circumradius 1/√3.
    CHECK(o->area == Approx(1.5 * std::sqrt(3.0) / 3.0));
    CHECK(o->centroid.norm() < 1e-15);
    CHECK(finite(*o));
  }
}

TEST_CASE("geometry: degenerate suite with exact expected values", "[geometry][overlap][degenerate]") {
  ring const a = box(0, 0, 1, 1);
  SECTION("shared edge: touching, no overlap") {
    CHECK_FALSE(convex_overlap(a, box(1, 0, 2, 1)));
    CHECK_FALSE(convex_overlap(box(1, 0, 2, 1), a));
    // A slanted shared edge (exact in binary), as between Voronoi neighbours.
    ring const t1{{0, 0}, {1, 0}, {0, 1}}, t2{{1, 0}, {1, 1}, {0, 1}};
    CHECK_FALSE(convex_overlap(t1, t2));
    CHECK_FALSE(convex_overlap(t2, t1));
    // Shared edge of different lengths (a half-edge shared).
    CHECK_FALSE(convex_overlap(a, box(1, 0.5, 3, 2)));
  }
  SECTION("vertex on edge") {
    ring const tri{{1, 0.5}, {2, 0}, {2, 1}};
    CHECK_FALSE(convex_overlap(a, tri));  // touching from outside
    CHECK_FALSE(convex_overlap(tri, a));
    ring const inner{{0.25, 0.5}, {0.75, 0.5}, {0.5, 1}};  // inside a, apex on a's top edge
    for (auto const& o : {convex_overlap(a, inner), convex_overlap(inner, a)}) {
      REQUIRE(o);
      CHECK(o->area == Approx(0.125));
      CHECK((o->centroid - v2(0.5, 2.0 / 3.0)).norm() < 1e-15);
      // Seen from a, the apex touches a's edge from inside: no crossing. Seen from the triangle, its apex is a
      // double crossing (leaves ∂a and re-enters at the same point): a zero chord. Both fall back alike.
      CHECK(o->crossing_count() % 2 == 0);
      CHECK(o->line_kind == contact_line_kind::principal_axis);
      CHECK(finite(*o));
    }
  }
  SECTION("vertex on vertex") {
    CHECK_FALSE(convex_overlap(a, box(1, 1, 2, 2)));
    CHECK_FALSE(convex_overlap(box(1, 1, 2, 2), a));
    ring const diamond{{1, 1}, {2, 0.5}, {3, 1}, {2, 1.5}};
    CHECK_FALSE(convex_overlap(a, diamond));
  }
  SECTION("collinear overlapping edges") {
    auto const o = convex_overlap(a, box(0.5, 0, 1.5, 1));  // bottom and top edges collinear
    REQUIRE(o);
    CHECK(o->area == Approx(0.5));
    CHECK((o->centroid - v2(0.75, 0.5)).norm() < 1e-15);
    REQUIRE(o->crossing_count() == 2);
    CHECK(std::abs(o->contact_line.x()) < 1e-15);
    CHECK(o->contact_length() == Approx(1.0));  // the full height: the normal is horizontal
    auto const o2 = convex_overlap(a, box(0.5, 0, 1.5, 0.5));  // one collinear edge
    REQUIRE(o2);
    CHECK(o2->area == Approx(0.25));
    CHECK((o2->centroid - v2(0.75, 0.25)).norm() < 1e-15);
    CHECK(o2->crossing_count() % 2 == 0);
  }
  SECTION("containment, both orders") {
    ring const small = box(0.25, 0.25, 0.75, 0.75);
    for (auto const& o : {convex_overlap(a, small), convex_overlap(small, a)}) {
      REQUIRE(o);
      CHECK(o->area == Approx(0.25));
      CHECK((o->centroid - v2(0.5, 0.5)).norm() < 1e-15);
      CHECK(o->crossing_count() == 0);
      CHECK(o->line_kind == contact_line_kind::principal_axis);
      CHECK(o->principal_length == Approx(0.5));
      CHECK(o->contact_length() == Approx(0.1 * 0.5));  // κ·L_pa with the default κ = 0.1
    }
  }
  SECTION("identical polygons") {
    for (ring const& p : {a, regular(7, 1.0, v2(3, -2), 0.3)}) {
      auto const o = convex_overlap(p, p);
      REQUIRE(o);
      auto const self = polygrain::geometry::polygon<double>(p);
      CHECK(o->area == Approx(self.area()).epsilon(1e-14));
      CHECK((o->centroid - self.centroid()).norm() < 1e-14);
      CHECK(o->crossing_count() == 0);
      CHECK(o->line_kind == contact_line_kind::principal_axis);
      CHECK(o->contact_length() > 0);
    }
  }
  SECTION("1e-12 perturbations") {
    // A sliver 1e-12 wide along a shared edge: area, centroid and the full-length contact line are exact.
    auto const o = convex_overlap(a, shifted(a, v2(1 - 1e-12, 0)));
    REQUIRE(o);
    CHECK(o->area == Approx(1e-12).epsilon(1e-3));
    CHECK(o->centroid.x() == Approx(1 - 0.5e-12));
    CHECK(o->centroid.y() == Approx(0.5));
    REQUIRE(o->crossing_count() == 2);
    CHECK(o->contact_length() == Approx(1.0));
    CHECK(o->line_kind == contact_line_kind::chords);
    // Near-identical: shifted diagonally by 1e-12, and rotated by 1e-12 about the centre.
    auto const d = convex_overlap(a, shifted(a, v2(1e-12, 1e-12)));
    REQUIRE(d);
    CHECK(d->area == Approx((1 - 1e-12) * (1 - 1e-12)).epsilon(1e-15));
    CHECK(d->crossing_count() % 2 == 0);
    CHECK(finite(*d));
    auto const r = convex_overlap(a, rotated(a, 1e-12, v2(0.5, 0.5)));
    REQUIRE(r);
    CHECK(r->area == Approx(1.0).epsilon(1e-11));
    CHECK(r->area <= 1.0);
    CHECK(r->crossing_count() % 2 == 0);
    CHECK(finite(*r));
    // Touching but for 1e-12: no overlap on the far side, a 1e-12-deep one on the near side.
    CHECK_FALSE(convex_overlap(a, shifted(a, v2(1 + 1e-12, 0))));
  }
  SECTION("slivers") {
    // A needle poking into a: apex inside, 2e-9 wide at its base 1.5 away. Its chord is ~1e5 times shorter
    // than the overlap, so the contact line is floored at κ·L_pa.
    ring const needle{{0.5, 0.5}, {2, 0.5 - 1e-9}, {2, 0.5 + 1e-9}};
    auto const o = convex_overlap(a, needle);
    REQUIRE(o);
    CHECK(o->area == Approx(2e-9 / 1.5 * 0.125).epsilon(1e-6));
    CHECK(o->centroid.x() == Approx(0.5 + 0.5 * 2.0 / 3.0).epsilon(1e-9));
    REQUIRE(o->crossing_count() == 2);
    CHECK(o->line_kind == contact_line_kind::floored);
    CHECK(o->contact_length() == Approx(0.1 * o->principal_length));
    // A thin plate lying across a: 1e-9 thick, crossing both sides.
    auto const p = convex_overlap(a, box(-1, 0.3, 2, 0.3 + 1e-9));
    REQUIRE(p);
    CHECK(p->area == Approx(1e-9).epsilon(1e-6));
    CHECK(p->crossing_count() == 4);
    // The paper's C would be the two 1e-9 chords across the plate, making kn·A/L_c = kn/2 for a 1e-9 sliver:
    // this is the regime the floor is for.
    CHECK(p->line_kind == contact_line_kind::floored);
    CHECK(p->contact_length() == Approx(0.1 * p->principal_length));
  }
  SECTION("separated") {
    CHECK_FALSE(convex_overlap(a, box(3, 3, 4, 4)));
    CHECK_FALSE(convex_overlap(a, box(1.5, -10, 2, 10)));
    // Separated along an edge of a only (no edge of b separates): exercises the full clipping path.
    ring const tri{{1.1, 0.5}, {3, -2}, {3, 3}};
    CHECK_FALSE(convex_overlap(a, tri));
    CHECK_FALSE(convex_overlap(tri, a));
  }
}

TEST_CASE("geometry: overlap far from the origin equals the overlap near it", "[geometry][overlap]") {
  // The far pair is built first and the near pair is derived from it by exact subtraction (Sterbenz), so
  // both describe exactly the same shapes, translated by exactly `offset`.
  for (double offset : {1e3, 1e6}) {
    v2 const off(offset, -0.5 * offset);
    ring const far_a = shifted(regular(6, 0.6, v2(0, 0), 0.2), off);
    ring const far_b = shifted(regular(7, 0.55, v2(1.05, 0.1), 1.0), off);
    ring const near_a = shifted(far_a, -off), near_b = shifted(far_b, -off);
    auto const f = convex_overlap(far_a, far_b), n = convex_overlap(near_a, near_b);
    REQUIRE(f);
    REQUIRE(n);
    CAPTURE(offset);
    CHECK(f->area == Approx(n->area).epsilon(1e-12));
    CHECK((f->centroid - off - n->centroid).norm() < 1e-15 * offset * 8);
    CHECK((f->contact_line - n->contact_line).norm() < 1e-12);
    CHECK(f->crossing_count() == n->crossing_count());
  }
}

TEST_CASE("geometry: overlap invariances (swap, rigid motion)", "[geometry][overlap]") {
  std::mt19937_64 rng(42);
  auto u = [&] { return double(rng() >> 11) * 0x1.0p-53; };
  for (int trial = 0; trial < 2000; ++trial) {
    ring const a = regular(4 + int(rng() % 7), 0.5 + 0.2 * u(), v2(0, 0), 6.3 * u());
    ring const b = regular(4 + int(rng() % 7), 0.5 + 0.2 * u(), v2(0.9 * (u() - 0.5), 0.9 * (u() - 0.5)), 6.3 * u());
    auto const ab = convex_overlap(a, b), ba = convex_overlap(b, a);
    REQUIRE(ab.has_value() == ba.has_value());
    if (!ab) continue;
    CAPTURE(trial);
    CHECK(ab->area == Approx(ba->area).epsilon(1e-13));
    CHECK((ab->centroid - ba->centroid).norm() < 1e-13);
    CHECK(ab->crossing_count() == ba->crossing_count());
    if (ab->crossing_count() == 2) CHECK(ab->contact_length() == Approx(ba->contact_length()).epsilon(1e-12));
    double const angle = 6.3 * u();
    v2 const t(10 * u(), -10 * u());
    auto const m = convex_overlap(shifted(rotated(a, angle, v2(0, 0)), t), shifted(rotated(b, angle, v2(0, 0)), t));
    REQUIRE(m);
    CHECK(m->area == Approx(ab->area).epsilon(1e-12));
    v2 const c = shifted(rotated(ring{ab->centroid}, angle, v2(0, 0)), t)[0];
    CHECK((m->centroid - c).norm() < 1e-12);
    // The chord flip sign(c_k·c_ref) is discontinuous where a chord is perpendicular to the reference; away
    // from that knife edge |C| is invariant.
    if (!near_perpendicular_chords(*ab)) CHECK(m->contact_length() == Approx(ab->contact_length()).epsilon(1e-9));
  }
}

TEST_CASE("geometry: grid-snapped pairs never give NaN, odd crossings or a wrong area", "[geometry][overlap][degenerate]") {
  // Vertices on a coarse dyadic grid make shared edges, vertices on edges and collinear edges the rule rather
  // than the exception. The areas are compared with an independent Sutherland–Hodgman clipper.
  std::mt19937_64 rng(7);
  auto grid = [&](int n) { return double(int(rng() % std::uint64_t(n))) / 8.0; };
  auto random_convex = [&](v2 const& origin) {
    // Convex hull of a few grid points (monotone chain), CCW.
    std::vector<v2> pts;
    for (int k = 0; k < 6; ++k) pts.push_back(origin + v2(grid(9), grid(9)));
    std::sort(pts.begin(), pts.end(), [](v2 const& p, v2 const& q) { return p.x() < q.x() || (p.x() == q.x() && p.y() < q.y()); });
    pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
    ring hull(2 * pts.size());
    std::size_t h = 0;
    for (int pass = 0; pass < 2; ++pass) {
      std::size_t const start = h;
      for (std::size_t i = 0; i < pts.size(); ++i) {
        v2 const& p = pass == 0 ? pts[i] : pts[pts.size() - 1 - i];
        while (h >= start + 2 && polygrain::cross(v2(hull[h - 1] - hull[h - 2]), v2(p - hull[h - 2])) <= 0) --h;
        hull[h++] = p;
      }
      --h;
    }
    hull.resize(h);
    return hull;
  };
  int overlapping = 0, tested = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    ring const a = random_convex(v2(0, 0));
    ring const b = random_convex(v2(grid(9) - 0.5, grid(9) - 0.5));
    if (a.size() < 3 || b.size() < 3) continue;
    ++tested;
    auto const o = convex_overlap(a, b);
    double const ref = reference_area(a, b);
    CAPTURE(trial);
    if (!o) {
      CHECK(std::abs(ref) < 1e-14);
      continue;
    }
    ++overlapping;
    CHECK(finite(*o));
    CHECK(o->crossing_count() % 2 == 0);
    CHECK(o->area == Approx(ref).epsilon(1e-12).margin(1e-14));
    CHECK(o->contact_length() > 0);
  }
  CHECK(tested > 15000);
  CHECK(overlapping > 3000);
}

TEST_CASE("geometry: overlap in float agrees with double", "[geometry][overlap]") {
  std::vector<vec2<float>> a{{0, 0}, {1, 0}, {1, 1}, {0, 1}}, b{{0.5f, 0.25f}, {1.5f, 0.25f}, {1.5f, 0.75f}, {0.5f, 0.75f}};
  auto const o = convex_overlap(a, b);
  REQUIRE(o);
  CHECK(o->area == Approx(0.25f).epsilon(1e-6));
  CHECK(o->contact_length() == Approx(0.5f).epsilon(1e-6));
}

TEST_CASE("geometry: convex_overlap rejects polygons with fewer than 3 vertices", "[geometry][overlap]") {
  ring const a = box(0, 0, 1, 1), seg{{0, 0}, {1, 1}};
  REQUIRE_THROWS_WITH(convex_overlap(a, seg), Catch::Matchers::Contains("at least 3 vertices, got 4 and 2"));
}
