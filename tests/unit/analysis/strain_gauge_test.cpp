// SPDX-License-Identifier: MIT
// strain_gauge: zero strain for a rigid translation of a whole sample, (cos Δφ − 1)·I for a rigid rotation (the
// exact-rotation Bagi strain, docs/analysis.md), and the reference contour's area.
// The interior gauge (interior_of): disjoint from the contour's owners, the same rigid-motion identities, and
// empty (NaN) on a sample without interior polygons.
#include <algorithm>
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

namespace {

// Translates every body of `sim` by (0.3, −0.7) (the gauge must read 0), then turns the whole sample by φ about `c`
// (it must read the exact-rotation Bagi strain (cos φ − 1)·I).
template <class Sim>
void check_rigid_motions(Sim& sim, polygrain::analysis::strain_gauge<double> const& gauge, double phi, v2 const& c) {
  auto& b = sim.bodies();
  for (std::size_t i = 0; i < sim.size(); ++i) b.x[i] += v2(0.3, -0.7);
  CHECK(gauge.strain(sim).cwiseAbs().maxCoeff() < 1e-14);
  for (std::size_t i = 0; i < sim.size(); ++i) {
    v2 const r = b.x[i] - c;
    b.x[i] = c + v2(std::cos(phi) * r.x() - std::sin(phi) * r.y(), std::sin(phi) * r.x() + std::cos(phi) * r.y());
    b.theta[i] += phi;
  }
  auto const e = gauge.strain(sim);
  CHECK(e(0, 0) == Approx(std::cos(phi) - 1).epsilon(1e-8));
  CHECK(e(1, 1) == Approx(std::cos(phi) - 1).epsilon(1e-8));
  CHECK(std::abs(e(0, 1)) < 1e-14);
}

}  // namespace

TEST_CASE("strain_gauge: rigid motions of a whole sample", "[analysis]") {
  auto const smp = polygrain::geometry::build_sample(polygrain::geometry::voronoi_tessellation<double>(5, 5, 1.0, 4));
  polygrain::simulation<polygrain::contact::frictionless_law<double>, polygrain::integrate::velocity_verlet<double>> sim(
      polygrain::engine::make_scene(smp.polygons, 1.0), polygrain::contact::make_frictionless_law(1.0, 0.0));
  auto const gauge = polygrain::analysis::strain_gauge<double>::of(sim);
  CHECK(gauge.area() == Approx(25.0).epsilon(1e-12));
  CHECK(gauge.segments() >= 20);
  check_rigid_motions(sim, gauge, 0.01, v2(2.5, 2.5));
}

TEST_CASE("strain_gauge: the interior gauge leaves out the contour's owners and measures the same rigid motions",
          "[analysis]") {
  auto const smp = polygrain::geometry::build_sample(polygrain::geometry::voronoi_tessellation<double>(6, 6, 1.0, 4));
  polygrain::simulation<polygrain::contact::frictionless_law<double>, polygrain::integrate::velocity_verlet<double>> sim(
      polygrain::engine::make_scene(smp.polygons, 1.0), polygrain::contact::make_frictionless_law(1.0, 0.0));
  using gauge_t = polygrain::analysis::strain_gauge<double>;
  auto const outer = gauge_t::of(sim);
  auto const inner = gauge_t::interior_of(sim);
  REQUIRE(inner.valid());
  // No owner of the outer contour owns a segment of the inner one, and the inner one encloses less.
  for (std::size_t i : inner.owners())
    CHECK(std::find(outer.owners().begin(), outer.owners().end(), i) == outer.owners().end());
  CHECK(inner.area() > 0);
  CHECK(inner.area() < 0.75 * outer.area());  // the outer ring holds about 20 of the 36 unit cells
  // The same translation and rigid rotation read the same on the interior gauge (exact-rotation Bagi strain).
  check_rigid_motions(sim, inner, 0.02, v2(3.3, 2.3));
}

TEST_CASE("strain_gauge: a sample without interior polygons has an empty interior gauge that reads NaN", "[analysis]") {
  // A 3×3 sample less its interior polygons: every polygon left is on the contour.
  auto smp = polygrain::geometry::build_sample(polygrain::geometry::voronoi_tessellation<double>(3, 3, 1.0, 4));
  using law_t = polygrain::contact::frictionless_law<double>;
  using sim_t = polygrain::simulation<law_t, polygrain::integrate::velocity_verlet<double>>;
  sim_t const full(polygrain::engine::make_scene(smp.polygons, 1.0), polygrain::contact::make_frictionless_law(1.0, 0.0));
  auto const owners = polygrain::analysis::strain_gauge<double>::interior_of(full).owners();
  REQUIRE_FALSE(owners.empty());
  decltype(smp.polygons) ring;
  for (std::size_t i = 0; i < smp.polygons.size(); ++i)
    if (std::find(owners.begin(), owners.end(), i) == owners.end()) ring.push_back(smp.polygons[i]);
  sim_t const sim(polygrain::engine::make_scene(ring, 1.0), polygrain::contact::make_frictionless_law(1.0, 0.0));
  auto const inner = polygrain::analysis::strain_gauge<double>::interior_of(sim);
  CHECK_FALSE(inner.valid());
  CHECK(inner.segments() == 0);
  CHECK(std::isnan(inner.strain(sim)(0, 0)));
}
