// SPDX-License-Identifier: MIT
// Tests of build_sample(): the finite sample of a periodic tessellation, jagged (the paper's) and clipped to the
// lattice rectangle: zero-void tiling, contour flags, neighbour pairs that touch without overlapping.
#include <polygrain/geometry/convex_overlap.hpp>
#include <polygrain/geometry/sample.hpp>
#include <polygrain/geometry/voronoi_tessellation.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>
#include <utility>
#include <vector>

#include "catch.hpp"

namespace {

using polygrain::vec2;
using polygrain::geometry::build_sample;
using polygrain::geometry::sample;
using polygrain::geometry::sample_options;
using polygrain::geometry::voronoi_tessellation;

// Number of vertices of a that coincide (within tol) with a vertex of b: 2 for polygons sharing one edge.
std::size_t shared_vertices(sample<double> const& s, std::size_t a, std::size_t b, double tol) {
  auto const va = s.polygons[a].world_vertices(), vb = s.polygons[b].world_vertices();
  std::size_t n = 0;
  for (auto const& p : va)
    for (auto const& q : vb)
      if ((p - q).norm() < tol) ++n;
  return n;
}

// Overlaps of the pairs whose bounding circles intersect. Touching neighbours do not overlap in exact
// arithmetic, but their shared edge is computed twice (once per cell, then through each polygon's body frame), so
// the exact clipper often finds a round-off sliver between them: about 40 % of the pairs, with A ≲ 1e-14 ℓ².
// Anything else overlapping, or a larger sliver, would be a real void or overlap.
struct overlap_census {
  std::size_t non_neighbours = 0;  // overlapping pairs that are not neighbours: must be none
  double largest_area = 0;         // largest overlap area among all pairs
};
overlap_census census(sample<double> const& s) {
  std::set<std::pair<std::size_t, std::size_t>> const pairs(s.neighbours.begin(), s.neighbours.end());
  overlap_census c;
  for (std::size_t a = 0; a < s.size(); ++a)
    for (std::size_t b = a + 1; b < s.size(); ++b) {
      auto const& pa = s.polygons[a];
      auto const& pb = s.polygons[b];
      if ((pa.centroid() - pb.centroid()).norm() > pa.radius() + pb.radius()) continue;
      auto const ov = polygrain::geometry::convex_overlap(pa.world_vertices(), pb.world_vertices());
      if (!ov) continue;
      if (pairs.count({a, b}) == 0) ++c.non_neighbours;
      c.largest_area = std::max(c.largest_area, ov->area);
    }
  return c;
}

double total_area(sample<double> const& s) {
  double a = 0;
  for (auto const& p : s.polygons) a += p.area();
  return a;
}

}  // namespace

TEST_CASE("sample: the jagged sample is the complete cells, touching and not overlapping", "[geometry][sample]") {
  int const n = 10;
  double const ell = 1.3;
  std::uint64_t const seed = GENERATE(1u, 2u, 3u, 4u, 5u);
  CAPTURE(seed);
  auto const t = voronoi_tessellation(n, n, ell, seed);
  auto const s = build_sample(t);
  REQUIRE(s.size() == t.size());
  REQUIRE(s.on_contour.size() == s.size());
  CHECK(!s.clipped);
  CHECK(s.width == t.width());
  CHECK(s.height == t.height());

  // Zero voids: the polygons are disjoint (up to round-off slivers between neighbours) and their areas add up
  // to the rectangle's, so their union has the area n·n·ℓ².
  auto const c = census(s);
  CHECK(c.non_neighbours == 0);
  CHECK(c.largest_area < 1e-13 * ell * ell);
  CHECK(total_area(s) == Approx(n * n * ell * ell).epsilon(1e-12));

  // on_contour = the cell has an edge shared with a periodic image; about the 4(n − 1) = 36 border cells.
  std::size_t contour = 0;
  for (std::size_t k = 0; k < s.size(); ++k) {
    bool periodic = false;
    for (auto const& e : t.cells[k].edges) periodic = periodic || e.periodic();
    CHECK(s.on_contour[k] == periodic);
    contour += periodic ? 1 : 0;
    // The polygon is the cell, at its place.
    CHECK((s.polygons[k].centroid() - t.cells[k].seed).norm() < 1.5 * ell);
    CHECK(s.polygons[k].size() == t.cells[k].vertices.size());
  }
  CHECK(s.contour_count() == contour);
  // 1000 seeds of 10 × 10: mean 37.5, range 33–44 (seeds 1–5 here: 38, 40, 40, 37, 40).
  CHECK(contour >= 30);
  CHECK(contour <= 45);
  // Nearly all of the border ring of lattice cells is on the contour; a seed 3 or more lattice cells from the
  // border never is (an image is then > 3ℓ away, beyond the 2√2ℓ reach of a Voronoi neighbour).
  std::size_t ring = 0;
  for (std::size_t k = 0; k < s.size(); ++k) {
    int const i = static_cast<int>(k) % n, j = static_cast<int>(k) / n;
    int const depth = std::min(std::min(i, n - 1 - i), std::min(j, n - 1 - j));
    if (depth == 0) ring += s.on_contour[k] ? 1 : 0;
    if (depth >= 3) CHECK(!s.on_contour[k]);
  }
  CHECK(ring >= 30);  // of 36

  // Neighbours: every pair shares an edge (two common vertices) and touches (overlap empty, or a round-off
  // sliver, see census); an interior
  // polygon (not on the contour) has one neighbour per edge: its coordination number is its edge count.
  REQUIRE(!s.neighbours.empty());
  CHECK(std::is_sorted(s.neighbours.begin(), s.neighbours.end()));
  std::vector<std::size_t> degree(s.size(), 0);
  for (auto const& [a, b] : s.neighbours) {
    REQUIRE(a < b);
    REQUIRE(b < s.size());
    ++degree[a];
    ++degree[b];
    CHECK(shared_vertices(s, a, b, 1e-12 * ell) == 2);
    auto const ov = polygrain::geometry::convex_overlap(s.polygons[a].world_vertices(), s.polygons[b].world_vertices());
    CHECK((!ov || ov->area < 1e-13 * ell * ell));
  }
  double interior = 0, interior_degree = 0;
  for (std::size_t k = 0; k < s.size(); ++k) {
    if (s.on_contour[k]) {
      CHECK(degree[k] < s.polygons[k].size());
    } else {
      CHECK(degree[k] == s.polygons[k].size());
      interior += 1;
      interior_degree += static_cast<double>(degree[k]);
    }
  }
  CHECK(interior_degree / interior == Approx(6).margin(0.3));  // N0 of the paper, over ~60 interior cells
}

TEST_CASE("sample: the clipped sample is exactly the rectangle, with straight sides", "[geometry][sample]") {
  int const nx = 10, ny = 7;
  double const ell = 0.8;
  std::uint64_t const seed = GENERATE(1u, 2u, 3u);
  CAPTURE(seed);
  auto const t = voronoi_tessellation(nx, ny, ell, seed);
  sample_options options;
  options.clip_to_rectangle = true;
  auto const s = build_sample(t, options);
  auto const jagged = build_sample(t);
  REQUIRE(s.size() == t.size());
  CHECK(s.clipped);
  double const w = nx * ell, h = ny * ell;

  CHECK(total_area(s) == Approx(w * h).epsilon(1e-12));
  auto const c = census(s);
  CHECK(c.non_neighbours == 0);
  CHECK(c.largest_area < 1e-13 * ell * ell);

  // Straight sides: no vertex outside the rectangle, and the edges lying on each side add up to its length.
  double on_left = 0, on_right = 0, on_bottom = 0, on_top = 0;
  std::size_t touching = 0;
  for (std::size_t k = 0; k < s.size(); ++k) {
    auto const v = s.polygons[k].world_vertices();
    bool touches = false;
    for (std::size_t m = 0; m < v.size(); ++m) {
      auto const& a = v[m];
      auto const& b = v[(m + 1) % v.size()];
      CHECK(a.x() >= -1e-13 * ell);
      CHECK(a.x() <= w + 1e-13 * ell);
      CHECK(a.y() >= -1e-13 * ell);
      CHECK(a.y() <= h + 1e-13 * ell);
      double const len = (b - a).norm(), eps = 1e-12 * ell;
      bool side = false;
      if (std::abs(a.x()) < eps && std::abs(b.x()) < eps) on_left += len, side = true;
      if (std::abs(a.x() - w) < eps && std::abs(b.x() - w) < eps) on_right += len, side = true;
      if (std::abs(a.y()) < eps && std::abs(b.y()) < eps) on_bottom += len, side = true;
      if (std::abs(a.y() - h) < eps && std::abs(b.y() - h) < eps) on_top += len, side = true;
      touches = touches || side;
    }
    CHECK(s.on_contour[k] == touches);
    touching += touches ? 1 : 0;
  }
  CHECK(on_left == Approx(h).epsilon(1e-12));
  CHECK(on_right == Approx(h).epsilon(1e-12));
  CHECK(on_bottom == Approx(w).epsilon(1e-12));
  CHECK(on_top == Approx(w).epsilon(1e-12));
  CHECK(s.contour_count() == touching);
  // About the 2(nx + ny) − 4 = 30 border cells (1000 seeds: mean 28.8, range 24–32).
  CHECK(touching >= 22);
  CHECK(touching <= 34);

  // Cells with no periodic edge and inside the rectangle are the same as in the jagged sample.
  std::size_t unchanged = 0;
  for (std::size_t k = 0; k < s.size(); ++k) {
    bool border = false;
    for (std::size_t m = 0; m < t.cells[k].vertices.size(); ++m) {
      auto const& v = t.cells[k].vertices[m];
      border = border || t.cells[k].edges[m].periodic() || v.x() <= 0 || v.x() >= w || v.y() <= 0 || v.y() >= h;
    }
    if (border) continue;
    ++unchanged;
    CHECK(s.polygons[k].area() == jagged.polygons[k].area());
    CHECK(!s.on_contour[k]);
  }
  CHECK(unchanged >= static_cast<std::size_t>((nx - 4) * (ny - 4)));

  // Neighbours share an edge (and touch, see census); the pairs include the jagged sample's interior ones.
  for (auto const& [a, b] : s.neighbours) CHECK(shared_vertices(s, a, b, 1e-12 * ell) == 2);
  std::set<std::pair<std::size_t, std::size_t>> const pairs(s.neighbours.begin(), s.neighbours.end());
  for (auto const& p : jagged.neighbours)
    if (!jagged.on_contour[p.first] && !jagged.on_contour[p.second]) CHECK(pairs.count(p) == 1);
}

TEST_CASE("sample: a tessellation that voronoi_tessellation() did not make is rejected", "[geometry][sample]") {
  using Catch::Matchers::Contains;
  polygrain::geometry::tessellation<double> empty;
  REQUIRE_THROWS_AS(build_sample(empty), polygrain::invalid_argument);
  REQUIRE_THROWS_WITH(build_sample(empty), Contains("build_sample") && Contains("nx = 0") && Contains("0 cells"));

  auto t = voronoi_tessellation(4, 4, 1.0, 8);
  t.cells.pop_back();
  REQUIRE_THROWS_WITH(build_sample(t), Contains("15 cells"));

  auto u = voronoi_tessellation(4, 4, 1.0, 8);
  u.cells[5].edges.pop_back();
  REQUIRE_THROWS_WITH(build_sample(u), Contains("cell 5") && Contains("expected as many edges as vertices"));
}
