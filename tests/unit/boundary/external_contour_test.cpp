// SPDX-License-Identifier: MIT
// Tests of compute_external_contour(): single polygon, union of two squares, zero-void Voronoi sample and the same
// sample with slightly overlapping neighbours, the discrete identities of docs/model.md §1.5, errors.
#include <polygrain/boundary/external_contour.hpp>
#include <polygrain/core/error.hpp>
#include <polygrain/geometry/convex_overlap.hpp>
#include <polygrain/geometry/polygon.hpp>
#include <polygrain/geometry/sample.hpp>
#include <polygrain/geometry/voronoi_tessellation.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <set>
#include <utility>
#include <vector>

#include "catch.hpp"

namespace {

using polygrain::vec2;
using polygrain::boundary::compute_external_contour;
using polygrain::boundary::external_contour;
using pt = vec2<double>;
using poly_list = std::vector<std::vector<pt>>;
using pair_list = std::vector<std::pair<std::size_t, std::size_t>>;

external_contour<double> contour_of(poly_list const& polys, pair_list const& pairs,
                                    external_contour<double> const* previous = nullptr) {
  return compute_external_contour<double>([&](std::size_t i) -> std::vector<pt> const& { return polys[i]; },
                                          polys.size(), pairs, previous);
}

pair_list all_pairs(std::size_t n) {
  pair_list p;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) p.emplace_back(i, j);
  return p;
}

double shoelace(std::vector<pt> const& v) {
  double a = 0;
  for (std::size_t k = 0; k < v.size(); ++k) a += polygrain::cross(v[k], v[(k + 1) % v.size()]);
  return a / 2;
}

// Convex ∩ convex by clipping a with each edge line of b (both CCW); independent of the library's clipper.
std::vector<pt> clip(std::vector<pt> a, std::vector<pt> const& b) {
  for (std::size_t k = 0; k < b.size() && !a.empty(); ++k) {
    pt const p = b[k], q = b[(k + 1) % b.size()];
    auto side = [&](pt const& x) { return polygrain::cross(pt(q - p), pt(x - p)); };
    std::vector<pt> out;
    for (std::size_t m = 0; m < a.size(); ++m) {
      pt const c = a[m], d = a[(m + 1) % a.size()];
      double const sc = side(c), sd = side(d);
      if (sc >= 0) out.push_back(c);
      if ((sc >= 0) != (sd >= 0)) out.push_back(c + (sc / (sc - sd)) * (d - c));
    }
    a = out;
  }
  return a.size() >= 3 ? a : std::vector<pt>{};
}

void check_closed_ccw(external_contour<double> const& c, double tol) {
  REQUIRE(c.size() >= 3);
  for (std::size_t k = 0; k < c.size(); ++k) {
    CAPTURE(k);
    REQUIRE((c.segments[k].to - c.segments[(k + 1) % c.size()].from).norm() <= tol);
  }
  REQUIRE(c.area > 0);
}

// The discrete identities of docs/model.md §1.5 for a closed CCW loop with midpoint application points.
void check_identities(external_contour<double> const& c, double scale) {
  double sxdy = 0, sydx = 0, sxdx = 0, sydy = 0, torque = 0;
  pt force(0, 0);
  double const s1 = 1.7, s3 = -0.4;  // arbitrary σ1, σ3
  for (std::size_t k = 0; k < c.size(); ++k) {
    // Use the next segment's start as this one's end so that the loop is exactly closed (the identities are
    // exact for closed loops; the stored ends agree with the next starts to within the matching tolerance).
    pt const from = c.segments[k].from, to = c.segments[(k + 1) % c.size()].from;
    pt const d = to - from, mid = (from + to) / 2;
    sxdy += mid.x() * d.y();
    sydx += mid.y() * d.x();
    sxdx += mid.x() * d.x();
    sydy += mid.y() * d.y();
    pt const f(-s1 * d.y(), s3 * d.x());
    force += f;
    torque += polygrain::cross(mid, f);
  }
  double const a = c.area, round = 1e-12 * a;
  CHECK(sxdy == Approx(a).epsilon(1e-12));
  CHECK(sydx == Approx(-a).epsilon(1e-12));
  CHECK(std::abs(sxdx) <= round);
  CHECK(std::abs(sydy) <= round);
  CHECK(force.norm() <= 1e-12 * scale);
  CHECK(std::abs(torque) <= round);
}

}  // namespace

TEST_CASE("external_contour: a single polygon is its own boundary", "[contour][boundary]") {
  poly_list const polys{{pt(1, 0), pt(3, 1), pt(2, 3), pt(0, 2)}};
  auto const c = contour_of(polys, {});
  REQUIRE(c.size() == 4);
  REQUIRE(c.loop_count == 1);
  CHECK(c.area == Approx(shoelace(polys[0])));
  // Same vertices in CCW order (the loop may start at any edge).
  std::size_t const e0 = c.segments[0].edge;
  for (std::size_t k = 0; k < 4; ++k) {
    CAPTURE(k);
    CHECK(c.segments[k].owner == 0);
    CHECK(c.segments[k].edge == (e0 + k) % 4);
    CHECK(c.segments[k].from == polys[0][(e0 + k) % 4]);
    CHECK(c.segments[k].to == polys[0][(e0 + k + 1) % 4]);
  }
  check_identities(c, 3.0);
}

TEST_CASE("external_contour: two overlapping squares give the boundary of their union", "[contour][boundary]") {
  // [0,2]² ∪ [1,3]×[0.5,2.5]: union area = 4 + 4 − 1·1.5 = 6.5, boundary of 8 segments (each square loses a
  // corner: two edges of each are cut once).
  poly_list const polys{{pt(0, 0), pt(2, 0), pt(2, 2), pt(0, 2)}, {pt(1, 0.5), pt(3, 0.5), pt(3, 2.5), pt(1, 2.5)}};
  auto const c = contour_of(polys, {{0, 1}});
  check_closed_ccw(c, 1e-12);
  CHECK(c.loop_count == 1);
  CHECK(c.size() == 8);
  CHECK(c.area == Approx(6.5).epsilon(1e-14));
  double perimeter = 0;
  for (auto const& s : c.segments) perimeter += (s.to - s.from).norm();
  CHECK(perimeter == Approx(8 + 8 - 2 * (1 + 1.5)).epsilon(1e-14));
  // No segment lies strictly inside the other square.
  for (auto const& s : c.segments) {
    pt const m = (s.from + s.to) / 2;
    auto const& other = polys[1 - s.owner];
    bool inside = m.x() > other[0].x() && m.x() < other[2].x() && m.y() > other[0].y() && m.y() < other[2].y();
    CHECK_FALSE(inside);
  }
  check_identities(c, 3.0);

  SECTION("without the pair, the hidden edges stay exposed: two loops, the larger kept") {
    auto const c2 = contour_of(polys, {});
    CHECK(c2.loop_count == 2);
    CHECK(c2.size() == 4);
    CHECK(c2.area == Approx(4));
  }
  SECTION("topology change counter") {
    auto const again = contour_of(polys, {{0, 1}}, &c);
    CHECK_FALSE(again.topology_changed);
    CHECK(again.topology_changes == 0);
    poly_list moved = polys;
    for (auto& v : moved[1]) v += pt(2, 0);  // [3,5]×[0.5,2.5]: detached from [0,2]²
    auto const apart = contour_of(moved, {{0, 1}}, &again);
    CHECK(apart.topology_changed);
    CHECK(apart.topology_changes == 1);
    CHECK(apart.loop_count == 2);
  }
}

TEST_CASE("external_contour: zero-void and slightly overlapping Voronoi samples", "[contour][boundary]") {
  auto const t = polygrain::geometry::voronoi_tessellation(10, 10, 1.0, 7u);
  auto const s = polygrain::geometry::build_sample(t);
  poly_list polys;
  double sum_area = 0;
  pt centre(0, 0);
  for (auto const& p : s.polygons) {
    auto const w = p.world_vertices();
    polys.emplace_back(w.begin(), w.end());
    sum_area += p.area();
    centre += p.centroid() / double(s.size());
  }

  SECTION("zero void: one loop enclosing the sum of the areas, owned by the contour polygons") {
    auto const c = contour_of(polys, s.neighbours);
    check_closed_ccw(c, 1e-9);
    CHECK(c.loop_count == 1);
    CHECK(c.area == Approx(sum_area).epsilon(1e-9));
    std::set<std::size_t> owners;
    for (auto const& seg : c.segments) {
      CAPTURE(seg.owner);
      CHECK(s.on_contour[seg.owner]);
      owners.insert(seg.owner);
    }
    CHECK(owners.size() == s.contour_count());
    check_identities(c, 10.0);
    // All pairs give the same contour (the extra pairs do not overlap).
    auto const c_all = contour_of(polys, all_pairs(polys.size()));
    CHECK(c_all.size() == c.size());
    CHECK(c_all.area == Approx(c.area).epsilon(1e-12));
  }

  SECTION("centroids drawn 0.3 % towards the centre: one loop of the union area") {
    // Shapes unchanged, positions scaled by 0.997 about the centre: neighbours overlap by ~0.003 ℓ.
    poly_list moved = polys;
    for (std::size_t i = 0; i < moved.size(); ++i) {
      pt const shift = -0.003 * (s.polygons[i].centroid() - centre);
      for (auto& v : moved[i]) v += shift;
    }
    auto const pairs = all_pairs(moved.size());
    auto const c = contour_of(moved, pairs);
    check_closed_ccw(c, 1e-9);
    CHECK(c.loop_count == 1);
    // Union by inclusion–exclusion: Σ A − Σ pair overlaps + Σ triple overlaps (Voronoi vertices have degree 3;
    // a quadruple overlap would need four cells at one vertex).
    double pair_sum = 0, triple_sum = 0;
    std::size_t overlapping = 0;
    std::vector<std::vector<std::size_t>> adj(moved.size());
    for (auto const& [i, j] : pairs)
      if (auto const o = polygrain::geometry::convex_overlap(moved[i], moved[j])) {
        pair_sum += o->area;
        ++overlapping;
        adj[i].push_back(j);
      }
    for (std::size_t i = 0; i < moved.size(); ++i)
      for (std::size_t j : adj[i])
        for (std::size_t k : adj[j])
          if (std::find(adj[i].begin(), adj[i].end(), k) != adj[i].end())
            triple_sum += shoelace(clip(clip(moved[i], moved[j]), moved[k]));
    double const union_area = sum_area - pair_sum + triple_sum;
    INFO("pair overlaps " << overlapping << ", Σ pair " << pair_sum << ", Σ triple " << triple_sum);
    REQUIRE(overlapping >= s.neighbours.size());
    REQUIRE(pair_sum > 1e-3 * sum_area);
    CHECK(c.area == Approx(union_area).epsilon(1e-10));  // measured 1.4e-16; Σ A − Σ pairs alone is 1.5e-5 off
    CHECK(c.area < sum_area * (1 - 1e-3));
    check_identities(c, 10.0);
    for (auto const& seg : c.segments) CHECK(s.on_contour[seg.owner]);
  }
}

TEST_CASE("external_contour: bad input gives clear errors", "[contour][boundary]") {
  using Catch::Matchers::Contains;
  poly_list const sq{{pt(0, 0), pt(1, 0), pt(1, 1), pt(0, 1)}};
  CHECK_THROWS_AS(contour_of({}, {}), polygrain::invalid_argument);
  CHECK_THROWS_WITH(contour_of(sq, {{0, 0}}), Contains("pair (0, 0)"));
  CHECK_THROWS_WITH(contour_of(sq, {{0, 3}}), Contains("pair (0, 3)"));
  CHECK_THROWS_WITH(contour_of({{pt(0, 0), pt(1, 0)}}, {}), Contains("2 vertices"));
  CHECK_THROWS_WITH(contour_of({{pt(0, 0), pt(0, 1), pt(1, 1), pt(1, 0)}}, {}), Contains("counter-clockwise"));
  CHECK_THROWS_WITH(contour_of({{pt(0, 0), pt(1, 0), pt(std::nan(""), 1)}}, {}), Contains("non-finite"));
  // A square exactly covering another (same edges, same orientation): the lower index keeps its edges.
  poly_list const twin{sq[0], sq[0]};
  auto const c = contour_of(twin, {{0, 1}});
  CHECK(c.size() == 4);
  for (auto const& seg : c.segments) CHECK(seg.owner == 0);
  // A square strictly inside a larger one is hidden: only the large one is exposed.
  poly_list const nested{{pt(0, 0), pt(2, 0), pt(2, 2), pt(0, 2)}, {pt(-1, -1), pt(3, -1), pt(3, 3), pt(-1, 3)}};
  auto const c2 = contour_of(nested, {{0, 1}});
  CHECK(c2.size() == 4);
  CHECK(c2.loop_count == 1);
  for (auto const& seg : c2.segments) CHECK(seg.owner == 1);
}

TEST_CASE("external_contour: a chain that cannot close is a numerical_error", "[contour][boundary]") {
  using Catch::Matchers::Contains;
  // A non-convex body (outside the contract): "inside" is then the kernel of its edge half-planes, so the square's
  // edges are only partly hidden while its own are fully hidden: the pieces cannot be chained.
  poly_list const bad{{pt(0, 0), pt(4, 2), pt(0, 4), pt(1, 2)}, {pt(0.5, 1.5), pt(1.5, 1.5), pt(1.5, 2.5), pt(0.5, 2.5)}};
  CHECK_THROWS_AS(contour_of(bad, {{0, 1}}), polygrain::numerical_error);
  CHECK_THROWS_WITH(contour_of(bad, {{0, 1}}), Contains("no closed loop can be formed"));
}

TEST_CASE("external_contour: a shared edge of two touching squares is interior", "[contour][boundary]") {
  poly_list const polys{{pt(0, 0), pt(1, 0), pt(1, 1), pt(0, 1)}, {pt(0, 1), pt(1, 1), pt(1, 2), pt(0, 2)}};
  // Shared edge y = 1 (opposite orientations): interior. The union is the 1×2 rectangle; its sides x = 0 and x = 1
  // stay split at y = 1 (one piece per owner), so 6 segments.
  auto const c = contour_of(polys, {{0, 1}});
  CHECK(c.size() == 6);
  CHECK(c.area == Approx(2.0));
  CHECK(c.loop_count == 1);
}

TEST_CASE("external_contour: a facing edge within the membrane of its partner's line is a membrane for both",
          "[contour][boundary]") {
  // Square A below y = 0 and quadrilateral B above, B's bottom edge tilted across A's top edge: B's ends lie 0.9 w
  // from A's line (w = the membrane width), A's ends 1.125 w from B's line. Tested from B alone, the pair is a
  // membrane (B's bottom hidden); tested from A alone it is not, and A's top edge is exposed where the lines gape
  // (0.5 < x < 0.9) while nothing continues it: the chain broke and the contour threw "no closed loop". So it did
  // for seed 4 of the quick preset at 80 kPa (docs/model.md §1.5). The pair is a membrane for both now.
  double const ell = std::sqrt((1.0 + 0.8) / 2);  // ℓ = sqrt(mean area): A is 1, B is 0.8 (its tilt cancels)
  double const w = 0.9 * polygrain::boundary::contour_membrane_width * ell;
  poly_list const polys{{pt(0, -1), pt(1, -1), pt(1, 0), pt(0, 0)},
                        {pt(0.1, -w), pt(0.9, w), pt(0.9, 1), pt(0.1, 1)}};
  external_contour<double> c;
  REQUIRE_NOTHROW(c = contour_of(polys, {{0, 1}}));
  CHECK(c.loop_count == 1);
  CHECK(c.open_chains == 0);
  // The union: A and B (1 + 0.8), to the slivers between the two lines (~0.4 w each) and the bridged gap at x = 0.9
  // (contour_bridge_tolerance: ~gap/perimeter).
  CHECK(c.area == Approx(1.8).epsilon(1e-5));
  // Both orders of the bodies close the contour: the decision does not depend on which edge is tested first.
  poly_list const swapped{polys[1], polys[0]};
  external_contour<double> d;
  REQUIRE_NOTHROW(d = contour_of(swapped, {{0, 1}}));
  CHECK(d.loop_count == 1);
  CHECK(d.area == Approx(1.8).epsilon(1e-5));
}

TEST_CASE("compute_external_contour: tolerances relative to ℓ, never below the round-off of the coordinates",
          "[boundary]") {
  using polygrain::boundary::contour_tolerances;
  // Double near the origin: the ℓ-relative values exactly.
  auto const d = contour_tolerances(1.0, 10.0);
  CHECK(d.match == polygrain::boundary::contour_tolerance);
  CHECK(d.membrane == polygrain::boundary::contour_membrane_width);
  CHECK(d.bridge == polygrain::boundary::contour_bridge_tolerance);
  // Float at X = 10 ℓ, or double 1e8 ℓ from the origin: raised to contour_round_off·ε·X, the others with it.
  auto const f = contour_tolerances(1.0f, 10.0f);
  CHECK(f.match == Approx(256 * 1.1920929e-7 * 10).epsilon(1e-6));
  CHECK(f.membrane == Approx(4 * f.match));
  CHECK(f.bridge == Approx(16 * f.match));
  auto const far = contour_tolerances(1.0, 1e8);
  CHECK(far.match == Approx(256 * 2.220446049250313e-16 * 1e8));
  // ... and the contour reports what it used.
  poly_list const squares = {{pt(0, 0), pt(1, 0), pt(1, 1), pt(0, 1)}, {pt(1, 0), pt(2, 0), pt(2, 1), pt(1, 1)}};
  auto const c = compute_external_contour<double>([&](std::size_t i) { return squares[i]; }, 2, pair_list{{0, 1}});
  CHECK(c.length_scale == Approx(1));
  CHECK(c.coordinate_magnitude == 2);
  CHECK(c.tolerances.match == d.match);
  CHECK(c.area == Approx(2));
}
