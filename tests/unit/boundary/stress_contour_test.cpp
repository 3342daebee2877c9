// SPDX-License-Identifier: MIT
// stress_contour: the load of Eq. (fbound) on single polygons (zero net force and torque, boundary stress =
// diag(σ1, σ3) exactly), equilibrium under uniform pressure, a Voronoi sample that stays one closed loop, the two
// damping modes giving the same relaxed state, a sample that falls apart reported, and the input checks.
#include <cmath>
#include <vector>

#include "catch.hpp"
#include "polygrain/analysis/boundary_stress.hpp"
#include "polygrain/boundary/stress_contour.hpp"
#include "polygrain/contact/paper_law.hpp"
#include "polygrain/core/error.hpp"
#include "polygrain/engine/scene.hpp"
#include "polygrain/engine/simulation.hpp"
#include "polygrain/geometry/sample.hpp"
#include "polygrain/geometry/voronoi_tessellation.hpp"
#include "polygrain/integrate/velocity_verlet.hpp"

using polygrain::vec2;
using v2 = vec2<double>;
namespace boundary = polygrain::boundary;
using law_t = polygrain::contact::paper_law<double>;
using sim_t = polygrain::simulation<law_t, polygrain::integrate::velocity_verlet<double>, boundary::stress_contour<double>>;

namespace {

// Dimensionless paper law: kn = 1, ρ = ℓ = 1 (t_s = 1), ζ = 0.33, μ = 0.25, γn = 10, γt = 2.
law_t unit_law() { return polygrain::contact::make_paper_law<double>(1.0, 0.33, 0.25, 10.0, 2.0, 1e-9); }

sim_t single(std::vector<v2> vertices, double gamma_b = 0.5) {
  std::vector<polygrain::geometry::polygon<double>> p{polygrain::geometry::polygon<double>(std::move(vertices))};
  boundary::stress_contour_options<double> o;
  o.gamma_b = gamma_b;
  return sim_t(polygrain::engine::make_scene(std::move(p), 1.0), unit_law(), {}, boundary::stress_contour<double>(o));
}

v2 net_force(boundary::boundary_load<double> const& l) {
  v2 f = v2::Zero();
  for (std::size_t k = 0; k < l.segment_vectors.size(); ++k) f += l.forces[k];
  return f;
}

}  // namespace

TEST_CASE("stress_contour: one polygon under any principal stress feels no net force or torque", "[boundary]") {
  std::vector<std::vector<v2>> shapes{{{0, 0}, {1, 0}, {1, 1}, {0, 1}},
                                      {{0.1, 0.2}, {1.3, -0.1}, {2.0, 0.9}, {1.1, 1.7}, {0.2, 1.2}},
                                      {{0, 0}, {3, 0.4}, {0.5, 0.8}}};
  for (auto const& shape : shapes) {
    auto sim = single(shape);
    sim.boundary().set_stress(0.3, 0.1);
    sim.step(1e-3);
    auto const& l = sim.boundary().load();
    REQUIRE(l.segment_vectors.size() == shape.size());
    CHECK(net_force(l).norm() < 1e-15);
    // Torque of the pressure about the centroid: the body's tau holds nothing else (no contacts, at rest).
    CHECK(std::abs(sim.bodies().tau[0]) < 1e-15);
    CHECK(l.area == Approx(sim.shape_of(0).area()).epsilon(1e-13));
    auto const sigma = polygrain::analysis::boundary_stress(l.points, l.forces, l.area);
    CHECK(sigma(0, 0) == Approx(0.3).epsilon(1e-13));
    CHECK(sigma(1, 1) == Approx(0.1).epsilon(1e-13));
    CHECK(std::abs(sigma(0, 1)) < 1e-14);
    CHECK(std::abs(sigma(1, 0)) < 1e-14);
  }
}

TEST_CASE("stress_contour: a polygon under uniform pressure stays in equilibrium", "[boundary]") {
  auto sim = single({{0.1, 0.2}, {1.3, -0.1}, {2.0, 0.9}, {1.1, 1.7}, {0.2, 1.2}});
  v2 const x0 = sim.bodies().x[0];
  sim.boundary().set_stress(2.0, 2.0);
  sim.run(0.01, 2000);
  CHECK((sim.bodies().x[0] - x0).norm() < 1e-13);
  CHECK(std::abs(sim.bodies().theta[0]) < 1e-13);
  // Recomputed at least every 10 steps.
  CHECK(sim.boundary().recomputations() >= 200);
  CHECK(sim.boundary().topology_changes() == 0);
}

TEST_CASE("stress_contour: a Voronoi sample under pressure relaxes with one closed contour", "[boundary]") {
  auto const smp = polygrain::geometry::build_sample(polygrain::geometry::voronoi_tessellation<double>(6, 6, 1.0, 3));
  boundary::stress_contour_options<double> o;
  o.gamma_b = 1;
  sim_t sim(polygrain::engine::make_scene(smp.polygons, 1.0), unit_law(), {}, boundary::stress_contour<double>(o));
  double const p = 1e-3, dt = 0.02;
  for (int k = 1; k <= 5000; ++k) {
    double const s = p * std::min(1.0, k / 2500.0);  // ramp over 50 t_s
    sim.boundary().set_stress(s, s);
    sim.step(dt);
    // One closed loop around the whole sample (inner pores may open: loop_count counts them too).
    auto const& c = sim.boundary().contour();
    for (std::size_t s_k = 0; s_k < c.size(); ++s_k)
      REQUIRE((c.segments[s_k].to - c.segments[(s_k + 1) % c.size()].from).norm() < 1e-4);
    REQUIRE(c.area > 0.99 * 36);
  }
  CHECK(sim.boundary().rejected_recomputations() == 0);
  // Under a small deformation the contour is owned by the polygons the sample builder put on it.
  for (std::size_t i = 0; i < sim.size(); ++i) CHECK(sim.boundary().on_contour()[i] == smp.on_contour[i]);
  sim.run(dt, 10000);
  auto const& l = sim.boundary().load();
  auto const sigma = polygrain::analysis::boundary_stress(l.points, l.forces, l.area);
  CHECK(sigma(0, 0) == Approx(p).epsilon(1e-6));
  CHECK(sigma(1, 1) == Approx(p).epsilon(1e-6));
  CHECK(std::abs(sigma(0, 1)) < 1e-6 * p);
  // The sample got denser (area lost to overlaps ~ p/kn) but not by more than a few p/kn.
  double total = 0;
  for (std::size_t i = 0; i < sim.size(); ++i) total += sim.shape_of(i).area();
  CHECK(l.area < total);
  CHECK(l.area > total * (1 - 20 * p));
  // Every contour polygon is marked, and only those own segments.
  for (auto const i : l.owners) CHECK(sim.boundary().on_contour()[i]);
  // The contour refreshes at least every 10 steps.
  CHECK(sim.boundary().recomputations() >= 1500);
}

TEST_CASE("stress_contour: damping per polygon and per segment give the same relaxed state", "[boundary]") {
  auto const smp = polygrain::geometry::build_sample(polygrain::geometry::voronoi_tessellation<double>(5, 5, 1.0, 8));
  auto relaxed_area = [&](boundary::boundary_damping mode) {
    boundary::stress_contour_options<double> o;
    o.gamma_b = 1;
    o.damping = mode;
    sim_t sim(polygrain::engine::make_scene(smp.polygons, 1.0), unit_law(), {}, boundary::stress_contour<double>(o));
    for (int k = 1; k <= 10000; ++k) {
      double const s = 2e-3 * std::min(1.0, k / 2500.0);
      sim.boundary().set_stress(s, 0.5 * s);
      sim.step(0.02);
    }
    return sim.boundary().load().area;
  };
  double const a = relaxed_area(boundary::boundary_damping::per_polygon);
  double const b = relaxed_area(boundary::boundary_damping::per_segment);
  double const total = 25;  // the 5×5 lattice cells have unit mean area
  // Both lost ~1e-3 of their area to overlaps; the two agree to 1 % of that loss.
  CHECK(total - a > 1e-4 * total);
  CHECK(std::abs(a - b) < 0.01 * (total - a));
}

TEST_CASE("stress_contour: a sample that falls apart is reported, not loaded", "[boundary]") {
  auto const smp = polygrain::geometry::build_sample(polygrain::geometry::voronoi_tessellation<double>(4, 4, 1.0, 2));
  sim_t sim(polygrain::engine::make_scene(smp.polygons, 1.0), unit_law(), {}, boundary::stress_contour<double>());
  sim.boundary().set_stress(0.5, 0.5);  // a stress of kn/2 with dt = 0.5 t_s: the integrator explodes
  auto run = [&] {
    for (int k = 0; k < 2000; ++k) sim.step(0.5);
  };
  REQUIRE_THROWS_AS(run(), polygrain::error);
}

TEST_CASE("stress_contour: bad options and stresses are rejected with the value", "[boundary]") {
  using Catch::Matchers::Contains;
  boundary::stress_contour_options<double> o;
  o.gamma_b = -1;
  CHECK_THROWS_WITH(boundary::stress_contour<double>(o), Contains("gamma_b") && Contains("-1"));
  o.gamma_b = 0;
  o.refresh_interval = 0;
  CHECK_THROWS_AS(boundary::stress_contour<double>(o), polygrain::invalid_argument);
  boundary::stress_contour<double> d;
  CHECK_THROWS_WITH(d.set_stress(std::nan(""), 1), Contains("finite"));
  CHECK_THROWS_AS(d.set_gamma_b(std::numeric_limits<double>::infinity()), polygrain::invalid_argument);
}

TEST_CASE("stress_contour: a design stress the scalar type cannot resolve is refused at the first step",
          "[boundary]") {
  using Catch::Matchers::Contains;
  auto const smp = polygrain::geometry::build_sample(polygrain::geometry::voronoi_tessellation<double>(4, 4, 1.0, 2));
  auto make = [&](double design) {
    boundary::stress_contour_options<double> o;
    o.design_stress = design;
    return sim_t(polygrain::engine::make_scene(smp.polygons, 1.0), unit_law(), {}, boundary::stress_contour<double>(o));
  };
  // kn = 1 from the law; X ≈ 4.4, ℓ = 1: the bound 8 ε·X/(σ/kn·ℓ) is ~8e-3 at 1e-12, ~8e-2 at 1e-13.
  auto ok = make(1e-12);
  ok.step(0.01);
  CHECK(ok.boundary().kn() == 1);
  CHECK(ok.boundary().length_scale() == Approx(1));
  ok.boundary().set_stress(1e-3, 1e-3);
  CHECK(ok.boundary().stress_error() == Approx(8 * 2.220446049250313e-16 * ok.boundary().coordinate_magnitude() / 1e-3));
  auto bad = make(1e-13);
  REQUIRE_THROWS_WITH(bad.step(0.01), Contains("stress_contour: stress/kn = ") && Contains("overlap depth") &&
                                          Contains("below what double resolves"));
  // Unknown before the first step.
  CHECK(std::isnan(make(0).boundary().stress_error()));
  boundary::stress_contour_options<double> o;
  o.max_stress_error = 0;
  REQUIRE_THROWS_AS(boundary::stress_contour<double>(o), polygrain::invalid_argument);
  o.max_stress_error = 1e-2;
  o.design_stress = -1;
  REQUIRE_THROWS_AS(boundary::stress_contour<double>(o), polygrain::invalid_argument);
}
