// SPDX-License-Identifier: MIT
// polygon<S>: validation of user input, cleaning (orientation, duplicates, collinear vertices), body frame.
#include <cmath>
#include <limits>
#include <vector>

#include "catch.hpp"
#include "polygrain/geometry/polygon.hpp"

using polygrain::invalid_polygon;
using polygrain::vec2;
using polygrain::geometry::polygon;
using Catch::Matchers::Contains;
using v2 = vec2<double>;

namespace {
std::vector<v2> square() { return {{0, 0}, {2, 0}, {2, 1}, {0, 1}}; }
}  // namespace

TEST_CASE("geometry: polygon stores a CCW body-frame shape about its centroid", "[geometry][polygon]") {
  polygon<double> p(square());
  REQUIRE(p.size() == 4);
  CHECK(p.area() == Approx(2.0));
  CHECK(p.centroid().x() == Approx(1.0));
  CHECK(p.centroid().y() == Approx(0.5));
  v2 sum = v2::Zero();
  for (auto const& v : p.vertices()) sum += v;
  CHECK(sum.norm() < 1e-15);                      // body frame: centroid at the origin
  CHECK(p.radius() == Approx(std::sqrt(1.25)));  // half diagonal
  // Outward unit normals: edge 0 runs along +x at the bottom, so its normal is −y.
  CHECK(p.normal(0).x() == Approx(0.0).margin(1e-15));
  CHECK(p.normal(0).y() == Approx(-1.0));
  for (std::size_t k = 0; k < p.size(); ++k) {
    CHECK(p.normal(k).norm() == Approx(1.0));
    v2 const e = p.vertex((k + 1) % p.size()) - p.vertex(k);
    CHECK(std::abs(e.dot(p.normal(k))) < 1e-15);
    CHECK(polygrain::cross(e, v2(p.vertex((k + 2) % p.size()) - p.vertex(k))) > 0);  // CCW
  }
  auto const w = p.world_vertices();
  CHECK((w[0] - v2(0, 0)).norm() < 1e-15);
  CHECK((w[2] - v2(2, 1)).norm() < 1e-15);
}

TEST_CASE("geometry: polygon accepts clockwise input and reverses it", "[geometry][polygon]") {
  std::vector<v2> cw{{0, 0}, {0, 1}, {2, 1}, {2, 0}};
  polygon<double> p(cw);
  CHECK(p.area() == Approx(2.0));
  for (std::size_t k = 0; k < p.size(); ++k)
    CHECK(polygrain::cross(v2(p.vertex((k + 1) % 4) - p.vertex(k)), v2(p.vertex((k + 2) % 4) - p.vertex(k))) > 0);
}

TEST_CASE("geometry: polygon merges duplicate and collinear vertices within the tolerance", "[geometry][polygon]") {
  std::vector<v2> messy{{0, 0}, {1, 0}, {2, 0}, {2, 1e-13}, {2, 1}, {2, 1}, {1e-12, 1}, {0, 1}};
  polygon<double> p(messy);
  CHECK(p.size() == 4);
  CHECK(p.area() == Approx(2.0).epsilon(1e-11));
  // A genuine short edge (1e-6 of the size) is kept.
  std::vector<v2> short_edge{{0, 0}, {1, 0}, {1, 1}, {1 - 1e-6, 1 + 1e-6}, {0, 1}};
  CHECK(polygon<double>(short_edge).size() == 5);
}

TEST_CASE("geometry: polygon rejects bad input with a message naming the problem", "[geometry][polygon]") {
  double const nan = std::numeric_limits<double>::quiet_NaN();
  double const inf = std::numeric_limits<double>::infinity();
  REQUIRE_THROWS_WITH(polygon<double>(std::vector<v2>{{0, 0}, {1, 0}}), Contains("at least 3 vertices, got 2"));
  REQUIRE_THROWS_WITH(polygon<double>(std::vector<v2>{{0, 0}, {1, nan}, {0, 1}}),
                      Contains("vertex 1") && Contains("not finite"));
  REQUIRE_THROWS_AS(polygon<double>(std::vector<v2>{{0, 0}, {inf, 0}, {0, 1}}), invalid_polygon);
  REQUIRE_THROWS_WITH(polygon<double>(std::vector<v2>{{0, 0}, {1, 1}, {2, 2}}), Contains("collinear"));
  REQUIRE_THROWS_WITH(polygon<double>(std::vector<v2>{{1, 1}, {1, 1}, {1, 1}}), Contains("coincide"));
  REQUIRE_THROWS_WITH(polygon<double>(std::vector<v2>{{0, 0}, {2, 0}, {1, 0.2}, {2, 2}, {0, 2}}),
                      Contains("not convex") && Contains("(1, 0.2"));
  // A pentagram turns left at every vertex but winds twice.
  std::vector<v2> star;
  for (int k = 0; k < 5; ++k) star.emplace_back(std::cos(4 * M_PI * k / 5), std::sin(4 * M_PI * k / 5));
  REQUIRE_THROWS_WITH(polygon<double>(star), Contains("winds 2"));
  // Every error is a polygrain::error and a std::exception.
  REQUIRE_THROWS_AS(polygon<double>(std::vector<v2>{{0, 0}}), polygrain::error);
}

TEST_CASE("geometry: polygon of many vertices; inline storage up to 16", "[geometry][polygon]") {
  for (int n : {3, 12, 16, 17, 40}) {
    std::vector<v2> ring;
    for (int k = 0; k < n; ++k) ring.emplace_back(std::cos(2 * M_PI * k / n), std::sin(2 * M_PI * k / n));
    polygon<double> p(ring);
    CAPTURE(n);
    CHECK(p.size() == std::size_t(n));
    CHECK(p.vertices().is_inline() == (n <= 16));
    CHECK(p.area() == Approx(0.5 * n * std::sin(2 * M_PI / n)));
  }
}

TEST_CASE("geometry: polygon in float", "[geometry][polygon]") {
  std::vector<vec2<float>> sq{{0, 0}, {2, 0}, {2, 1}, {0, 1}};
  polygon<float> p(sq);
  CHECK(p.area() == Approx(2.0f));
  CHECK(p.second_moment() == Approx(2.0f * (4.0f + 1.0f) / 12.0f));
}
