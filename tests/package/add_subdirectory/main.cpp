// SPDX-License-Identifier: MIT
// Uses polygrain pulled in with add_subdirectory: mass properties of a rectangle and a triangle against hand
// values, and the error raised for a degenerate outline. Exits non-zero on any mismatch.
#include <cmath>
#include <cstdio>
#include <polygrain/polygrain.hpp>
#include <vector>

namespace {

int failures = 0;

void expect_near(char const* what, double got, double want) {
  if (std::abs(got - want) > 1e-12 * (1 + std::abs(want))) {
    std::printf("FAIL %s: got %.17g, expected %.17g\n", what, got, want);
    ++failures;
  }
}

}  // namespace

int main() {
  namespace geo = polygrain::geometry;
  using v = polygrain::vec2<double>;
  double const rho = 2.0;

  // Rectangle 3 × 2 with a corner at (10, 20): A = 6, m = ρA = 12, I = m(w² + h²)/12 = 13.
  std::vector<v> const rect{v(10, 20), v(13, 20), v(13, 22), v(10, 22)};
  auto const r = geo::compute_mass_properties(rect, rho);
  expect_near("rectangle area", r.area, 6);
  expect_near("rectangle centroid x", r.centroid.x(), 11.5);
  expect_near("rectangle centroid y", r.centroid.y(), 21);
  expect_near("rectangle mass", r.mass, 12);
  expect_near("rectangle inertia", r.inertia, 13);

  // Right triangle with legs 3 (given clockwise, which polygon accepts): A = 9/2, centroid (1, 1),
  // ∫|r − c|² dA = ab(a² + b²)/36 = 9/2, so I = ρ · 9/2 = 9.
  geo::polygon<double> const tri{v(0, 0), v(0, 3), v(3, 0)};
  auto const t = tri.mass_properties_for(rho);
  expect_near("triangle area", t.area, 4.5);
  expect_near("triangle centroid x", t.centroid.x(), 1);
  expect_near("triangle centroid y", t.centroid.y(), 1);
  expect_near("triangle mass", t.mass, 9);
  expect_near("triangle inertia", t.inertia, 9);
  if (tri.size() != 3) {
    std::printf("FAIL triangle has %zu vertices, expected 3\n", tri.size());
    ++failures;
  }

  // Three collinear points are not a body: polygrain says so with its own exception type.
  try {
    geo::polygon<double> const line{v(0, 0), v(1, 0), v(2, 0)};
    std::printf("FAIL collinear outline accepted with area %g\n", line.area());
    ++failures;
  } catch (polygrain::invalid_polygon const& e) {
    std::printf("collinear outline refused: %s\n", e.what());
  }

  std::printf("%s\n", failures == 0 ? "mass properties: all hand values match" : "mass properties: MISMATCH");
  return failures == 0 ? 0 : 1;
}
