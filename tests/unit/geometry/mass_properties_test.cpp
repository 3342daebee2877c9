// SPDX-License-Identifier: MIT
// Mass properties against closed forms: rectangles, triangles, regular n-gons; invariance under rigid motion.
#include <cmath>
#include <vector>

#include "catch.hpp"
#include "polygrain/geometry/mass_properties.hpp"
#include "polygrain/geometry/polygon.hpp"

using polygrain::vec2;
using polygrain::geometry::compute_mass_properties;
using polygrain::geometry::polygon;
using Catch::Matchers::Contains;
using v2 = vec2<double>;

TEST_CASE("geometry: mass properties of a rectangle", "[geometry][mass]") {
  double const w = 3, h = 0.5, rho = 2650;
  std::vector<v2> r{{1, 2}, {1 + w, 2}, {1 + w, 2 + h}, {1, 2 + h}};
  auto const m = compute_mass_properties(r, rho);
  CHECK(m.area == Approx(w * h));
  CHECK(m.centroid.x() == Approx(1 + w / 2));
  CHECK(m.centroid.y() == Approx(2 + h / 2));
  CHECK(m.mass == Approx(rho * w * h));
  CHECK(m.inertia == Approx(rho * w * h * (w * w + h * h) / 12));
}

TEST_CASE("geometry: mass properties of triangles", "[geometry][mass]") {
  // Right triangle with legs a, b: I_c = m (a² + b²) / 18.
  double const a = 2, b = 5, rho = 1.5;
  auto const m = compute_mass_properties(std::vector<v2>{{0, 0}, {a, 0}, {0, b}}, rho);
  CHECK(m.area == Approx(a * b / 2));
  CHECK(m.centroid.x() == Approx(a / 3));
  CHECK(m.centroid.y() == Approx(b / 3));
  CHECK(m.inertia == Approx(m.mass * (a * a + b * b) / 18));
  // Equilateral triangle of side s: I_c = m s² / 12.
  double const s = 0.7;
  auto const e = compute_mass_properties(std::vector<v2>{{0, 0}, {s, 0}, {s / 2, s * std::sqrt(3.0) / 2}}, 1.0);
  CHECK(e.inertia == Approx(e.mass * s * s / 12));
}

TEST_CASE("geometry: mass properties of regular n-gons", "[geometry][mass]") {
  for (int n = 3; n <= 24; ++n) {
    double const R = 1.3, alpha = 2 * M_PI / n, rho = 3;
    std::vector<v2> v;
    for (int k = 0; k < n; ++k) v.emplace_back(5 + R * std::cos(alpha * k + 0.3), -2 + R * std::sin(alpha * k + 0.3));
    auto const m = compute_mass_properties(v, rho);
    CAPTURE(n);
    CHECK(m.area == Approx(0.5 * n * R * R * std::sin(alpha)));
    // Sum of n triangles (centre, v_k, v_k+1): J = n R⁴ sin α (2 + cos α) / 12.
    CHECK(m.inertia == Approx(rho * n * std::pow(R, 4) * std::sin(alpha) * (2 + std::cos(alpha)) / 12));
    CHECK((m.centroid - v2(5, -2)).norm() < 1e-13);
    polygon<double> p(v);  // the polygon class agrees
    CHECK(p.mass_properties_for(rho).inertia == Approx(m.inertia).epsilon(1e-13));
  }
}

TEST_CASE("geometry: mass properties do not lose accuracy far from the origin", "[geometry][mass]") {
  std::vector<v2> near{{0, 0}, {1, 0.1}, {1.2, 0.9}, {0.3, 1.1}, {-0.2, 0.5}};
  std::vector<v2> far;
  for (auto const& v : near) far.push_back(v + v2(1e6, -1e6));
  auto const a = compute_mass_properties(near, 1.0), b = compute_mass_properties(far, 1.0);
  CHECK(b.area == Approx(a.area).epsilon(1e-9));
  CHECK(b.inertia == Approx(a.inertia).epsilon(1e-8));
  CHECK((b.centroid - v2(1e6, -1e6) - a.centroid).norm() < 1e-9);
}

TEST_CASE("geometry: mass properties reject bad densities and clockwise input", "[geometry][mass]") {
  std::vector<v2> sq{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  REQUIRE_THROWS_WITH(compute_mass_properties(sq, -1.0), Contains("density") && Contains("-1"));
  REQUIRE_THROWS_WITH(compute_mass_properties(sq, std::nan("")), Contains("density"));
  std::vector<v2> cw{{0, 0}, {0, 1}, {1, 1}, {1, 0}};
  REQUIRE_THROWS_WITH(compute_mass_properties(cw, 1.0), Contains("signed area is -1"));
  REQUIRE_THROWS_AS(polygon<double>(sq).mass_properties_for(0.0), polygrain::invalid_argument);
}
