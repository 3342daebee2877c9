// SPDX-License-Identifier: MIT
// engine/scene.hpp: make_scene places one body per polygon at its centroid with mass ρA and inertia ρJ, and
// refuses a bad density by its own name and the value (not as a polygon error).
#include <cmath>
#include <limits>
#include <vector>

#include "catch.hpp"
#include "polygrain/engine/scene.hpp"
#include "polygrain/geometry/polygon.hpp"

namespace geometry = polygrain::geometry;
using Catch::Matchers::Contains;

TEST_CASE("scene: make_scene gives each polygon its body, mass rho*A at the centroid, at rest", "[engine][scene]") {
  std::vector<geometry::polygon<double>> polygons{geometry::polygon<double>{{0, 0}, {2, 0}, {2, 1}, {0, 1}},
                                                  geometry::polygon<double>{{3, 0}, {4, 0}, {3, 1}}};
  auto const sc = polygrain::engine::make_scene(polygons, 2.5);
  REQUIRE(sc.bodies.size() == 2);
  CHECK(sc.bodies.mass[0] == Approx(2.5 * 2.0));
  CHECK(sc.bodies.mass[1] == Approx(2.5 * 0.5));
  CHECK(sc.bodies.x[0].isApprox(polygrain::vec2<double>(1, 0.5)));
  CHECK(sc.bodies.inertia[0] == Approx(2.5 * 2.0 * (4.0 + 1.0) / 12));  // ρ·A·(a² + b²)/12 for a 2 × 1 rectangle
  CHECK(sc.bodies.v[1].isZero());
  CHECK(sc.bodies.shape[1] == 1);
}

TEST_CASE("scene: make_scene names itself and the value for a bad density", "[engine][scene]") {
  std::vector<geometry::polygon<double>> polygons{geometry::polygon<double>{{0, 0}, {1, 0}, {0, 1}}};
  double const nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  REQUIRE_THROWS_WITH(polygrain::engine::make_scene(polygons, -1.0),
                      Contains("make_scene: the density rho must be finite and > 0, got -1"));
  REQUIRE_THROWS_WITH(polygrain::engine::make_scene(polygons, 0.0), Contains("make_scene") && Contains("got 0"));
  REQUIRE_THROWS_WITH(polygrain::engine::make_scene(polygons, nan), Contains("make_scene") && Contains("nan"));
  REQUIRE_THROWS_WITH(polygrain::engine::make_scene(polygons, inf), Contains("make_scene") && Contains("inf"));
  REQUIRE_THROWS_AS(polygrain::engine::make_scene(polygons, -1.0), polygrain::invalid_argument);
}
