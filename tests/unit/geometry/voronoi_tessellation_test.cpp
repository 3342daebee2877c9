// SPDX-License-Identifier: MIT
// Tests of voronoi_tessellation() and of the uniform01 mapping it draws with: the paper's cell statistics,
// exact tiling identities, agreement with a brute-force empty-circle oracle, determinism, bad input.
#include <polygrain/core/random.hpp>
#include <polygrain/geometry/polygon.hpp>
#include <polygrain/geometry/voronoi_tessellation.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <set>
#include <tuple>
#include <vector>

#include "catch.hpp"

namespace {

using polygrain::vec2;
using polygrain::geometry::polygon;
using polygrain::geometry::tessellation;
using polygrain::geometry::voronoi_tessellation;

double shoelace(std::vector<vec2<double>> const& v) {
  double a = 0;
  for (std::size_t k = 0; k < v.size(); ++k) a += polygrain::cross(v[k], v[(k + 1) % v.size()]);
  return a / 2;
}

// FNV-1a over 64-bit words, fed byte by byte from the value (not from memory), so it is endian-independent.
struct fnv1a {
  std::uint64_t h = 1469598103934665603ull;
  void add(std::uint64_t w) {
    for (int b = 0; b < 8; ++b) {
      h ^= (w >> (8 * b)) & 0xffu;
      h *= 1099511628211ull;
    }
  }
  void add_bits(double x) {
    std::uint64_t w;
    std::memcpy(&w, &x, sizeof w);
    add(w);
  }
};

// The Voronoi neighbours of seed k found without clipping: q (a seed or image) is a neighbour iff some circle
// through the seed p and q contains no other seed, i.e. the centres c = m + t·n̂ on their bisector that are
// nearer to p than to every other seed form an interval of positive length.
std::set<std::tuple<std::size_t, int, int>> brute_force_neighbours(tessellation<double> const& t, std::size_t k) {
  std::vector<vec2<double>> points;
  std::vector<std::tuple<std::size_t, int, int>> ids;
  for (int sy = -2; sy <= 2; ++sy)
    for (int sx = -2; sx <= 2; ++sx)
      for (std::size_t c = 0; c < t.size(); ++c) {
        points.push_back(t.cells[c].seed + vec2<double>(sx * t.width(), sy * t.height()));
        ids.emplace_back(c, sx, sy);
      }
  vec2<double> const p = t.cells[k].seed;
  std::set<std::tuple<std::size_t, int, int>> found;
  for (std::size_t a = 0; a < points.size(); ++a) {
    vec2<double> const d = points[a] - p;
    if (d.norm() == 0 || d.norm() > 3 * t.ell) continue;  // itself; or too far for a neighbour (< 2√2ℓ)
    vec2<double> const m = (p + points[a]) / 2;
    vec2<double> const n = vec2<double>(-d.y(), d.x()).normalized();
    double lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity();
    for (std::size_t b = 0; b < points.size(); ++b) {
      vec2<double> const e = points[b] - p;
      if (b == a || e.norm() == 0) continue;
      // |c − p|² < |c − r|²  ⇔  2 c·(r − p) < |r|² − |p|²  ⇔  A t < B
      double const A = 2 * n.dot(e);
      double const B = points[b].squaredNorm() - p.squaredNorm() - 2 * m.dot(e);
      if (A > 0) hi = std::min(hi, B / A);
      if (A < 0) lo = std::max(lo, B / A);
      if (A == 0 && B <= 0) hi = lo;  // r on the line through p and q beyond q's bisector: no empty circle
    }
    if (hi - lo > 1e-9 * t.ell) found.insert(ids[a]);
  }
  return found;
}

}  // namespace

TEST_CASE("random: uniform01 maps one mt19937_64 output into the unit interval by its top bits", "[core][random]") {
  // The engine itself is the standard's: [rand.predef] fixes its 10000th output from the default seed.
  std::mt19937_64 standard;
  standard.discard(9999);
  REQUIRE(standard() == 9981545732273789042ull);

  std::mt19937_64 engine(1), copy(1);
  double const u = polygrain::uniform01(engine);
  std::uint64_t const word = copy();
  CHECK(u == std::ldexp(static_cast<double>(word >> 11), -53));
  CHECK(u == 0.13387664401253263);  // pinned: a change of the mapping changes every sample
  CHECK(engine() == copy());        // exactly one output consumed

  std::mt19937_64 f(1);
  float const uf = polygrain::uniform01<float>(f);
  CHECK(uf == std::ldexp(static_cast<float>(word >> 40), -24));

  std::mt19937_64 many(12345);
  double lo = 1, hi = 0, sum = 0;
  int const n = 20000;
  for (int k = 0; k < n; ++k) {
    double const x = polygrain::uniform01(many);
    REQUIRE(x >= 0);
    REQUIRE(x < 1);
    lo = std::min(lo, x);
    hi = std::max(hi, x);
    sum += x;
  }
  CHECK(lo < 1e-3);
  CHECK(hi > 1 - 1e-3);
  CHECK(sum / n == Approx(0.5).margin(0.01));  // SD of the mean: 0.002
}

TEST_CASE("voronoi_tessellation: cell statistics of 10 seeds of 40 x 40 match the paper", "[geometry][voronoi]") {
  double const ell = 1;
  int const n = 40, seeds = 10;
  double cells = 0, edges = 0, four_to_eight = 0, area_sum = 0, area_sq = 0;
  double cos2 = 0, cos4 = 0, edge_count = 0;  // per edge, NOT length-weighted (each edge counted from both sides)
  for (int s = 1; s <= seeds; ++s) {
    auto const t = voronoi_tessellation(n, n, ell, static_cast<std::uint64_t>(s));
    REQUIRE(t.size() == static_cast<std::size_t>(n * n));
    double total = 0;
    for (auto const& c : t.cells) {
      double const a = shoelace(c.vertices);
      total += a;
      area_sum += a;
      area_sq += a * a;
      cells += 1;
      edges += static_cast<double>(c.vertices.size());
      four_to_eight += (c.vertices.size() >= 4 && c.vertices.size() <= 8) ? 1 : 0;
      for (std::size_t k = 0; k < c.vertices.size(); ++k) {
        vec2<double> const d = c.vertices[(k + 1) % c.vertices.size()] - c.vertices[k];
        double const phi = std::atan2(d.y(), d.x());
        cos2 += std::cos(2 * phi);
        cos4 += std::cos(4 * phi);
        edge_count += 1;
      }
    }
    CHECK(total == Approx(n * n * ell * ell).epsilon(1e-12));
  }
  double const mean_area = area_sum / cells;
  double const sd_area = std::sqrt(area_sq / cells - mean_area * mean_area);
  INFO("mean edges " << edges / cells << ", 4-8 edges " << 100 * four_to_eight / cells << " %, area mean "
                     << mean_area << " SD " << sd_area << ", <cos 2phi> " << cos2 / edge_count << ", <cos 4phi> "
                     << cos4 / edge_count);
  CHECK(edges / cells == Approx(6).margin(0.005));  // Euler: exactly 6 on a torus with degree-3 vertices
  CHECK(100 * four_to_eight / cells == Approx(98.7).margin(0.7));
  CHECK(mean_area == Approx(ell * ell).epsilon(1e-12));
  CHECK(sd_area == Approx(0.245 * ell * ell).margin(0.02));
  CHECK(std::abs(cos2 / edge_count) < 0.01);
  // The jittered square lattice leaves a small 4-fold imprint: ⟨cos 4ϕ⟩ = 0.0083 ± 0.0001 over 1000 seeds of
  // 40 × 40 (0.029 if length-weighted); a block of 10 seeds scatters by ±0.0025 about it (these 10 give 0.0103).
  // So the bound is 0.015, not 0.01; a jitter over less than the whole cell would exceed it.
  CHECK(std::abs(cos4 / edge_count) < 0.015);
}

TEST_CASE("voronoi_tessellation: the cells tile the periodic rectangle", "[geometry][voronoi]") {
  int const nx = GENERATE(3, 7, 12);
  int const ny = 5;
  double const ell = 0.37;
  std::uint64_t const seed = GENERATE(1u, 99u);
  CAPTURE(nx, ny, seed);
  auto const t = voronoi_tessellation(nx, ny, ell, seed);
  REQUIRE(t.size() == static_cast<std::size_t>(nx * ny));
  CHECK(t.width() == Approx(nx * ell));
  CHECK(t.height() == Approx(ny * ell));
  double const tol = 1e-12 * ell;

  double total = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    auto const& c = t.cells[k];
    CAPTURE(k);
    REQUIRE(c.vertices.size() == c.edges.size());
    REQUIRE(c.vertices.size() >= 3);
    int const i = static_cast<int>(k) % nx, j = static_cast<int>(k) / nx;
    CHECK(c.seed.x() >= i * ell);
    CHECK(c.seed.x() <= (i + 1) * ell);
    CHECK(c.seed.y() >= j * ell);
    CHECK(c.seed.y() <= (j + 1) * ell);

    double const a = shoelace(c.vertices);
    CHECK(a > 0);  // counter-clockwise
    total += a;
    polygon<double> const poly(c.vertices);  // valid input: convex, not degenerate
    CHECK(poly.size() == c.vertices.size());
    CHECK(poly.area() == Approx(a).epsilon(1e-12));

    std::size_t const m = c.vertices.size();
    for (std::size_t e = 0; e < m; ++e) {
      auto const& edge = c.edges[e];
      vec2<double> const& v0 = c.vertices[e];
      vec2<double> const& v1 = c.vertices[(e + 1) % m];
      REQUIRE(edge.neighbour < t.size());
      CHECK(!(edge.neighbour == k && !edge.periodic()));
      // The seed lies strictly inside: on the inner side of every edge.
      CHECK(polygrain::cross(vec2<double>(v1 - v0), vec2<double>(c.seed - v0)) > 0);
      // The edge lies on the bisector of the seed and the labelled neighbour (image).
      vec2<double> const q = t.neighbour_seed(edge);
      CHECK(std::abs((v0 - c.seed).norm() - (v0 - q).norm()) < tol);
      CHECK(std::abs((v1 - c.seed).norm() - (v1 - q).norm()) < tol);
      // Symmetry: the neighbour has this cell across the same edge, with the opposite shift.
      auto const& other = t.cells[edge.neighbour];
      bool found = false;
      vec2<double> const back(edge.shift_x * t.width(), edge.shift_y * t.height());
      for (std::size_t f = 0; f < other.edges.size(); ++f) {
        auto const& oe = other.edges[f];
        if (oe.neighbour != k || oe.shift_x != -edge.shift_x || oe.shift_y != -edge.shift_y) continue;
        found = true;
        // Same segment, traversed the other way (both cells are counter-clockwise).
        vec2<double> const w0 = other.vertices[f] + back, w1 = other.vertices[(f + 1) % other.edges.size()] + back;
        CHECK((w0 - v1).norm() < tol);
        CHECK((w1 - v0).norm() < tol);
      }
      CHECK(found);
    }
  }
  CHECK(total == Approx(nx * ny * ell * ell).epsilon(1e-12));
}

TEST_CASE("voronoi_tessellation: neighbours agree with a brute-force empty-circle oracle", "[geometry][voronoi]") {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    int const n = seed % 2 == 0 ? 3 : 5;
    auto const t = voronoi_tessellation(n, n, 1.0, seed);
    for (std::size_t k = 0; k < t.size(); ++k) {
      std::set<std::tuple<std::size_t, int, int>> mine;
      for (auto const& e : t.cells[k].edges) mine.emplace(e.neighbour, e.shift_x, e.shift_y);
      CAPTURE(seed, n, k);
      CHECK(mine.size() == t.cells[k].edges.size());  // no (neighbour, image) twice
      CHECK(mine == brute_force_neighbours(t, k));
    }
  }
}

TEST_CASE("voronoi_tessellation: a seed gives one fixed tessellation and another seed another", "[geometry][voronoi]") {
  auto const a = voronoi_tessellation(6, 5, 1.0, 2024);
  auto const b = voronoi_tessellation(6, 5, 1.0, 2024);
  auto const c = voronoi_tessellation(6, 5, 1.0, 2025);
  REQUIRE(a.size() == b.size());
  bool bitwise_equal = true;
  for (std::size_t k = 0; k < a.size(); ++k) {
    bitwise_equal = bitwise_equal && a.cells[k].seed == b.cells[k].seed &&
                    a.cells[k].vertices == b.cells[k].vertices && a.cells[k].edges.size() == b.cells[k].edges.size();
    for (std::size_t e = 0; bitwise_equal && e < a.cells[k].edges.size(); ++e)
      bitwise_equal = a.cells[k].edges[e].neighbour == b.cells[k].edges[e].neighbour &&
                      a.cells[k].edges[e].shift_x == b.cells[k].edges[e].shift_x &&
                      a.cells[k].edges[e].shift_y == b.cells[k].edges[e].shift_y;
  }
  CHECK(bitwise_equal);
  CHECK(a.rng_seed == 2024u);

  // Expected hashes, stored. Seeds: exact bits (the RNG sequence and uniform01 are fixed, (i + u)·ℓ is one
  // rounding). Topology: edge counts, neighbours, shifts. Vertices: rounded to 2⁻³² ℓ, so a platform that
  // contracts multiply-adds (different last bits) still matches unless a vertex sits on a rounding boundary
  // (odds ~1e-3). Update these only in a commit that means to change every sample.
  fnv1a seeds, topology, vertices;
  for (auto const& cell : a.cells) {
    seeds.add_bits(cell.seed.x());
    seeds.add_bits(cell.seed.y());
    topology.add(cell.edges.size());
    for (auto const& e : cell.edges) {
      topology.add(e.neighbour);
      topology.add(static_cast<std::uint64_t>(static_cast<std::int64_t>(e.shift_x)));
      topology.add(static_cast<std::uint64_t>(static_cast<std::int64_t>(e.shift_y)));
    }
    for (auto const& v : cell.vertices) {
      vertices.add(static_cast<std::uint64_t>(std::llround(std::ldexp(v.x(), 32))));
      vertices.add(static_cast<std::uint64_t>(std::llround(std::ldexp(v.y(), 32))));
    }
  }
  CHECK(seeds.h == 0x1f24d9a02e987ddaull);
  CHECK(topology.h == 0x3a0c07b54413eda2ull);
  CHECK(vertices.h == 0x25cd6df34775a7a0ull);

  bool same_seeds = true;
  for (std::size_t k = 0; k < a.size(); ++k) same_seeds = same_seeds && a.cells[k].seed == c.cells[k].seed;
  CHECK(!same_seeds);
}

TEST_CASE("voronoi_tessellation: the seed points do not depend on the scalar type", "[geometry][voronoi]") {
  auto const d = voronoi_tessellation(8, 8, 1.0, 3);
  auto const f = voronoi_tessellation<float>(8, 8, 1.0f, 3);
  auto const l = voronoi_tessellation<long double>(8, 8, 1.0L, 3);
  REQUIRE(f.size() == d.size());
  float total = 0;
  for (std::size_t k = 0; k < d.size(); ++k) {
    // Same draws, computed in each type: equal up to the rounding of (i + u)·ℓ in that type.
    CHECK(std::abs(static_cast<double>(f.cells[k].seed.x()) - d.cells[k].seed.x()) < 1e-6);
    CHECK(std::abs(static_cast<double>(f.cells[k].seed.y()) - d.cells[k].seed.y()) < 1e-6);
    CHECK(std::abs(static_cast<double>(l.cells[k].seed.y() - static_cast<long double>(d.cells[k].seed.y()))) < 1e-15);
    polygon<float> const pf(f.cells[k].vertices);
    total += pf.area();
    CHECK(f.cells[k].edges.size() == d.cells[k].edges.size());
    CHECK(l.cells[k].edges.size() == d.cells[k].edges.size());
  }
  CHECK(total == Approx(64).epsilon(1e-5));
}

TEST_CASE("voronoi_tessellation: bad input is rejected with a message naming it", "[geometry][voronoi]") {
  using Catch::Matchers::Contains;
  using polygrain::invalid_argument;
  REQUIRE_THROWS_AS(voronoi_tessellation(2, 10, 1.0, 1), invalid_argument);
  REQUIRE_THROWS_WITH(voronoi_tessellation(2, 10, 1.0, 1), Contains("at least 3") && Contains("nx = 2"));
  REQUIRE_THROWS_WITH(voronoi_tessellation(10, 0, 1.0, 1), Contains("ny = 0"));
  REQUIRE_THROWS_WITH(voronoi_tessellation(-4, 10, 1.0, 1), Contains("nx = -4"));
  REQUIRE_THROWS_WITH(voronoi_tessellation(100000, 100000, 1.0, 1), Contains("10000000000 cells"));
  REQUIRE_THROWS_AS(voronoi_tessellation(5, 5, 0.0, 1), invalid_argument);
  REQUIRE_THROWS_WITH(voronoi_tessellation(5, 5, -1.5, 1), Contains("ell = -1.5") && Contains("finite and > 0"));
  REQUIRE_THROWS_WITH(voronoi_tessellation(5, 5, std::numeric_limits<double>::quiet_NaN(), 1), Contains("ell = nan"));
  REQUIRE_THROWS_WITH(voronoi_tessellation(5, 5, std::numeric_limits<double>::infinity(), 1), Contains("ell = inf"));
  REQUIRE_THROWS_WITH(voronoi_tessellation(5, 5, std::numeric_limits<double>::max(), 1), Contains("finite"));
  // Extreme but valid ℓ: accepted, and the result is checked in "a tessellation at ℓ = 1e-6 or 1e6 ..." below.
  CHECK(voronoi_tessellation(3, 3, 1e-6, 1).size() == 9);
  CHECK(voronoi_tessellation(3, 3, 1e6, 1).size() == 9);
}

namespace {
/// The checks of a tessellation at lattice spacing ell, in the scalar type S: the cells tile the rectangle (their
/// areas sum to nx·ny·ℓ², so the mean area is ℓ²), each is strictly convex and counter-clockwise, and it is the
/// ℓ = 1 tessellation of the same seed scaled by ℓ. Areas are summed in long double relative to each cell's first
/// vertex, so the only error measured is the tessellation's own. Tolerances: 2048 ε relative for the areas
/// (each vertex is a few ε·nx·ℓ off in world coordinates, the area of a cell ≈ ℓ²), 256 ε of nx·ℓ for the
/// vertex positions against the scaled unit tessellation.
template <class S>
void check_scaled_tessellation(int nx, int ny, S ell, std::uint64_t seed) {
  auto const t = voronoi_tessellation<S>(nx, ny, ell, seed);
  auto const unit = voronoi_tessellation<S>(nx, ny, S(1), seed);
  long double const eps = std::numeric_limits<S>::epsilon();
  REQUIRE(t.size() == std::size_t(nx * ny));
  REQUIRE(unit.size() == t.size());
  long double total = 0;
  double worst_vertex = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    auto const& c = t.cells[k];
    CAPTURE(k);
    std::size_t const m = c.vertices.size();
    REQUIRE(m >= 3);
    long double area = 0;
    long double const x0 = c.vertices[0].x(), y0 = c.vertices[0].y();
    bool convex = true;
    for (std::size_t e = 0; e < m; ++e) {
      auto const& p = c.vertices[e];
      auto const& q = c.vertices[(e + 1) % m];
      auto const& r = c.vertices[(e + 2) % m];
      area += ((long double)p.x() - x0) * ((long double)q.y() - y0) - ((long double)q.x() - x0) * ((long double)p.y() - y0);
      long double const turn = ((long double)q.x() - p.x()) * ((long double)r.y() - q.y()) -
                               ((long double)q.y() - p.y()) * ((long double)r.x() - q.x());
      convex = convex && turn > 0;
    }
    area /= 2;
    CHECK(convex);
    CHECK(area > 0);
    total += area;
    CHECK_NOTHROW(polygon<S>(c.vertices));  // polygon<S> accepts it as convex and non-degenerate
    // Same combinatorics as the unit tessellation, vertices scaled by ℓ.
    REQUIRE(unit.cells[k].vertices.size() == m);
    for (std::size_t e = 0; e < m; ++e) {
      double const d = double(std::hypot((long double)c.vertices[e].x() - (long double)ell * unit.cells[k].vertices[e].x(),
                                         (long double)c.vertices[e].y() - (long double)ell * unit.cells[k].vertices[e].y()));
      worst_vertex = std::max(worst_vertex, d);
      CHECK(c.edges[e].neighbour == unit.cells[k].edges[e].neighbour);
    }
  }
  long double const expected = (long double)nx * ny * (long double)ell * ell;
  CHECK(double(std::abs(total - expected) / expected) <= double(2048 * eps));
  CHECK(double(std::abs(total / (nx * ny) - (long double)ell * ell) / ((long double)ell * ell)) <= double(2048 * eps));
  CHECK(worst_vertex <= double(256 * eps) * nx * double(ell));
}
}  // namespace

TEST_CASE("voronoi_tessellation: a tessellation at ℓ = 1e-6 or 1e6 tiles its rectangle with mean area ℓ², convex cells",
          "[geometry][voronoi]") {
  double const ell = GENERATE(1e-6, 1e6);
  int const n = GENERATE(3, 8);
  CAPTURE(ell, n);
  SECTION("double") { check_scaled_tessellation<double>(n, n + 1, ell, 7); }
  SECTION("float") { check_scaled_tessellation<float>(n, n + 1, float(ell), 7); }
}
