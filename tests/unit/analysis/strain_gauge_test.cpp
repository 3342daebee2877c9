// SPDX-License-Identifier: MIT
// strain_gauge: zero strain for a rigid translation of a whole sample, (cos Δφ − 1)·I for a rigid rotation (the
// exact-rotation Bagi strain, docs/analysis.md), and the reference contour's area.
#include <cmath>

#include "catch.hpp"
#include "polygrain/analysis/strain_gauge.hpp"
#include "polygrain/contact/frictionless_law.hpp"
#include "polygrain/engine/scene.hpp"
#include "polygrain/engine/simulation.hpp"
#include "polygrain/geometry/sample.hpp"
#include "polygrain/geometry/voronoi_tessellation.hpp"
#include "polygrain/integrate/velocity_verlet.hpp"

using v2 = polygrain::vec2<double>;

TEST_CASE("strain_gauge: rigid motions of a whole sample", "[analysis]") {
  auto const smp = polygrain::geometry::build_sample(polygrain::geometry::voronoi_tessellation<double>(5, 5, 1.0, 4));
  polygrain::simulation<polygrain::contact::frictionless_law<double>, polygrain::integrate::velocity_verlet<double>> sim(
      polygrain::engine::make_scene(smp.polygons, 1.0), polygrain::contact::make_frictionless_law(1.0, 0.0));
  auto const gauge = polygrain::analysis::strain_gauge<double>::of(sim);
  CHECK(gauge.area() == Approx(25.0).epsilon(1e-12));
  CHECK(gauge.segments() >= 20);
  auto& b = sim.bodies();
  for (std::size_t i = 0; i < sim.size(); ++i) b.x[i] += v2(0.3, -0.7);
  CHECK(gauge.strain(sim).cwiseAbs().maxCoeff() < 1e-14);
  double const phi = 0.01;
  v2 const c(2.5, 2.5);
  for (std::size_t i = 0; i < sim.size(); ++i) {
    v2 const r = b.x[i] - v2(0.3, -0.7) - c;
    b.x[i] = c + v2(std::cos(phi) * r.x() - std::sin(phi) * r.y(), std::sin(phi) * r.x() + std::cos(phi) * r.y());
    b.theta[i] += phi;
  }
  auto const e = gauge.strain(sim);
  CHECK(e(0, 0) == Approx(std::cos(phi) - 1).epsilon(1e-8));
  CHECK(e(1, 1) == Approx(std::cos(phi) - 1).epsilon(1e-8));
  CHECK(std::abs(e(0, 1)) < 1e-14);
}
