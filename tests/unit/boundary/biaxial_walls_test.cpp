// SPDX-License-Identifier: MIT
// Tests of boundary::biaxial_walls: the analytic force kn·A/L of a squeezed square and of clipped hexagons
// (against an independent clip), a square pushed out of a wall, a square at rest under gravity (float and double),
// servo walls bringing a Voronoi sample to a target stress, prescribed wall motion, and every error.
#include <cmath>
#include <cstddef>
#include <limits>
#include <polygrain/boundary/biaxial_walls.hpp>
#include <polygrain/contact/frictionless_law.hpp>
#include <polygrain/contact/paper_law.hpp>
#include <polygrain/core/error.hpp>
#include <polygrain/engine/scene.hpp>
#include <polygrain/engine/simulation.hpp>
#include <polygrain/geometry/sample.hpp>
#include <polygrain/geometry/voronoi_tessellation.hpp>
#include <polygrain/integrate/velocity_verlet.hpp>
#include <sstream>
#include <vector>

#include "catch.hpp"

namespace {

using polygrain::vec2;
using polygrain::boundary::biaxial_walls;
using polygrain::boundary::wall_control;
using polygrain::boundary::wall_side;
namespace contact = polygrain::contact;
namespace engine = polygrain::engine;
namespace geometry = polygrain::geometry;
namespace integrate = polygrain::integrate;
using Catch::Matchers::Contains;

template <class S>
using walled_sim = polygrain::simulation<contact::frictionless_law<S>, integrate::velocity_verlet<S>, biaxial_walls<S>>;

// One polygon of density 1 (its vertices given in the world frame, CCW).
template <class S>
engine::scene<S> one_polygon(std::vector<vec2<S>> const& vertices) {
  std::vector<geometry::polygon<S>> p;
  p.emplace_back(vertices);
  return engine::make_scene(std::move(p), S(1));
}

// The unit square [0, 1]² (mass 1, centroid (0.5, 0.5)).
template <class S>
engine::scene<S> unit_square() {
  return one_polygon<S>({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
}

template <class S>
walled_sim<S> make_sim(engine::scene<S> sc, biaxial_walls<S> walls) {
  return walled_sim<S>(std::move(sc), contact::make_frictionless_law<S>(S(1), S(0)), {}, std::move(walls));
}

// The forces of the walls alone at the current state (the hook called by hand).
template <class Sim>
void wall_forces_only(Sim& sim) {
  sim.bodies().clear_forces();
  sim.boundary().add_forces(sim);
}

using pt = vec2<double>;

// The part of polygon a with coordinate `axis` beyond `line` (sign·(p[axis] − line) > 0), by Sutherland–Hodgman
// written independently of the driver; also returns the two points where the line crosses a's outline.
struct clipped {
  std::vector<pt> part;
  std::vector<pt> crossings;
};
clipped clip_beyond(std::vector<pt> const& a, int axis, double sign, double line) {
  clipped out;
  auto depth = [&](pt const& p) { return sign * (p[axis] - line); };
  for (std::size_t k = 0; k < a.size(); ++k) {
    pt const p = a[k], q = a[(k + 1) % a.size()];
    if (depth(p) > 0) out.part.push_back(p);
    if ((depth(p) > 0) != (depth(q) > 0)) {
      pt const x = p + (depth(p) / (depth(p) - depth(q))) * (q - p);
      out.part.push_back(x);
      out.crossings.push_back(x);
    }
  }
  return out;
}

double area_of(std::vector<pt> const& v) {
  double a = 0;
  for (std::size_t k = 0; k < v.size(); ++k) a += polygrain::cross(v[k], v[(k + 1) % v.size()]);
  return a / 2;
}

pt centroid_of(std::vector<pt> const& v) {
  pt s = pt::Zero();
  for (std::size_t k = 0; k < v.size(); ++k) {
    pt const p = v[k] - v[0], q = v[(k + 1) % v.size()] - v[0];
    s += (p + q) * polygrain::cross(p, q);
  }
  return pt(v[0] + s / (6 * area_of(v)));
}

// A 5 × 5 Voronoi sample cut to the rectangle [0, 5]² (ρ = ℓ = 1: mean polygon mass 1), with the paper's law in
// dimensionless units (kn = 1, ζ = 0.33, μ = 0.25, α1 = 0.1, α2 = 0.5: t_s = 1).
using paper_walled_sim =
    polygrain::simulation<contact::paper_law<double>, integrate::velocity_verlet<double>, biaxial_walls<double>>;

paper_walled_sim voronoi_box(biaxial_walls<double> walls) {
  auto const t = geometry::voronoi_tessellation<double>(5, 5, 1.0, 11u);
  geometry::sample_options options;
  options.clip_to_rectangle = true;
  auto const smp = geometry::build_sample(t, options);
  return paper_walled_sim(engine::make_scene(smp.polygons, 1.0),
                          contact::make_paper_law<double>(1.0, 0.33, 0.25, 10.0, 2.0, 1e-9), {}, std::move(walls));
}

double kinetic_energy(paper_walled_sim const& sim) {
  auto const& b = sim.bodies();
  double e = 0;
  for (std::size_t i = 0; i < b.size(); ++i)
    e += 0.5 * b.mass[i] * b.v[i].squaredNorm() + 0.5 * b.inertia[i] * b.omega[i] * b.omega[i];
  return e;
}

}  // namespace

TEST_CASE("biaxial_walls: a square squeezed between two walls feels kn A / L from each", "[boundary][walls]") {
  // Unit square [0, 1]²; the left wall at x = 0.1 cuts a 0.1 × 1 strip, the right wall at x = 0.95 a 0.05 × 1
  // strip; bottom and top are far. A = 0.1 and 0.05, L = 1: fn = kn·A/L = 0.2 and 0.1 for kn = 2.
  double const kn = 2;
  auto sim = make_sim(unit_square<double>(), biaxial_walls<double>(pt(0.1, -1), pt(0.95, 2), kn, 0.0));
  wall_forces_only(sim);
  auto const& w = sim.boundary();
  REQUIRE(w.contacts().size() == 2);
  CHECK(w.contact_count(wall_side::left) == 1);
  CHECK(w.contact_count(wall_side::right) == 1);
  CHECK(w.contact_count(wall_side::bottom) == 0);
  CHECK(w.contact_count(wall_side::top) == 0);
  auto const& left = w.contacts()[0];
  CHECK(left.side == wall_side::left);
  CHECK(left.area == Approx(0.1).epsilon(1e-14));
  CHECK(left.length == 1.0);
  CHECK(left.point.x() == Approx(0.05).epsilon(1e-14));
  CHECK(left.point.y() == Approx(0.5).epsilon(1e-14));
  CHECK(w.force(wall_side::left) == Approx(kn * 0.1).epsilon(1e-14));
  CHECK(w.force(wall_side::right) == Approx(kn * 0.05).epsilon(1e-14));
  CHECK(w.force(wall_side::bottom) == 0);
  // Stress = force / the current length of the box side (height 3 for left and right).
  CHECK(w.length(wall_side::left) == 3.0);
  CHECK(w.stress(wall_side::left) == Approx(kn * 0.1 / 3).epsilon(1e-14));
  // Net force kn·(0.1 − 0.05) along +x̂ (out of the deeper wall), no torque on the centred square.
  CHECK(sim.bodies().f[0].x() == Approx(kn * 0.05).epsilon(1e-13));
  CHECK(sim.bodies().f[0].y() == 0);
  CHECK(std::abs(sim.bodies().tau[0]) < 1e-15);
  // No wall moves: the power of their forces on a body at rest is 0.
  CHECK(w.power(sim) == 0);
}

TEST_CASE("biaxial_walls: force and torque on clipped hexagons match an independent clip", "[boundary][walls]") {
  // A regular hexagon (circumradius 1) rotated by various angles and pushed into each wall by 0.2: the force is
  // kn·A/L along the inward normal at the centroid of the clipped part, and its torque about the centroid.
  double const kn = 3;
  for (double const angle : {0.0, 0.1, 0.37, 0.9}) {
    std::vector<pt> hex;
    for (int k = 0; k < 6; ++k) {
      double const phi = angle + k * M_PI / 3;
      hex.emplace_back(std::cos(phi), std::sin(phi));
    }
    for (auto const side : polygrain::boundary::wall_sides) {
      int const axis = int(polygrain::boundary::wall_axis(side));
      double const sign = polygrain::boundary::wall_outward_sign(side);
      // The hexagon at the origin; the wall's line 0.2 inside its extent along the outward normal.
      double extent = 0;
      for (auto const& v : hex) extent = std::max(extent, sign * v[axis]);
      double const line = sign * (extent - 0.2);
      pt lower(-10, -10), upper(10, 10);
      (sign < 0 ? lower : upper)[axis] = line;
      auto sim = make_sim(one_polygon<double>(hex), biaxial_walls<double>(lower, upper, kn, 0.0));
      wall_forces_only(sim);
      auto const ref = clip_beyond(hex, axis, sign, line);
      REQUIRE(ref.crossings.size() == 2);
      double const A = area_of(ref.part), L = (ref.crossings[1] - ref.crossings[0]).norm();
      pt const c = centroid_of(ref.part);
      pt F = pt::Zero();
      F[axis] = -sign * kn * A / L;
      double const tau = polygrain::cross(pt(c - sim.bodies().x[0]), F);
      CAPTURE(angle, polygrain::boundary::to_string(side), A, L, tau);
      auto const& w = sim.boundary();
      REQUIRE(w.contacts().size() == 1);
      CHECK(w.contacts()[0].area == Approx(A).epsilon(1e-12));
      CHECK(w.contacts()[0].length == Approx(L).epsilon(1e-12));
      CHECK((w.contacts()[0].point - c).norm() < 1e-12);
      CHECK((sim.bodies().f[0] - F).norm() < 1e-12 * F.norm());
      CHECK(sim.bodies().tau[0] == Approx(tau).margin(1e-13));
    }
  }
}

TEST_CASE("biaxial_walls: a square is pushed out of a wall with the energy of the overlap", "[boundary][walls]") {
  // Overlap δ = 0.1 with the left wall, L = 1: a linear spring kn·δ; without damping the square leaves with
  // ½ m v² = ½ kn δ², v = δ·√(kn/m) (m = 1), and does not turn.
  double const kn = 2, delta = 0.1;
  auto sim = make_sim(unit_square<double>(), biaxial_walls<double>(pt(delta, -5), pt(10, 5), kn, 0.0));
  double const dt = 0.005;
  int k = 0;
  for (; k < 10000 && (k == 0 || sim.boundary().contact_count(wall_side::left) > 0); ++k) sim.step(dt);
  for (int extra = 0; extra < 10; ++extra) sim.step(dt);
  CHECK(sim.boundary().contacts().empty());
  double const expected = delta * std::sqrt(kn);
  CAPTURE(k, sim.bodies().v[0].x(), expected);
  CHECK(sim.bodies().v[0].x() == Approx(expected).epsilon(1e-4));
  CHECK(std::abs(sim.bodies().v[0].y()) < 1e-15);
  CHECK(std::abs(sim.bodies().omega[0]) < 1e-13);
}

TEMPLATE_TEST_CASE("biaxial_walls: a square under gravity rests on the floor at A = F L / kn", "[boundary][walls]",
                   float, double) {
  // m = 1, g = 0.01, kn = 1, L = 1: rest at A = m·g·L/kn = 0.01 (depth 0.01). γn = 2 = 2√(kn/m): critically
  // damped, so after 40 time units the transient is e^−40·40 ~ 1e-16 of the initial one.
  using S = TestType;
  using v2 = vec2<S>;
  S const kn = 1, g = S(0.01);
  auto sim = make_sim(unit_square<S>(), biaxial_walls<S>(v2(-5, 0), v2(5, 10), kn, S(2)));
  sim.set_gravity(v2(0, -g));
  sim.run(S(0.01), 4000);
  auto const& w = sim.boundary();
  REQUIRE(w.contact_count(wall_side::bottom) == 1);
  // In float the position stalls once v·dt < ½ ulp(y) ≈ 1.5e-8 while the dashpot still balances the remaining
  // spring deficit (v up to ~1e-6): the rest depth is then only good to ~1e-4 relative (measured 1.3e-4).
  bool const is_float = std::is_same_v<S, float>;
  double const area = double(w.contacts()[0].area), expected = double(g) * 1 / double(kn);
  CAPTURE(area, expected, double(w.force(wall_side::bottom)), double(w.contacts()[0].length),
          double(sim.bodies().theta[0]), double(sim.bodies().x[0].y()));
  CHECK(double(w.contacts()[0].length) == 1.0);
  CHECK(area == Approx(expected).epsilon(is_float ? 1e-3 : 1e-6));
  CHECK(double(S(0.5) - sim.bodies().x[0].y()) == Approx(expected).epsilon(is_float ? 1e-3 : 1e-6));
  CHECK(double(w.force(wall_side::bottom)) == Approx(double(g)).epsilon(is_float ? 1e-6 : 1e-9));
  CHECK(double(sim.bodies().v[0].norm()) < (is_float ? 2e-6 : 1e-12));
  CHECK(std::abs(double(sim.bodies().omega[0])) < 1e-9);
}

TEST_CASE("biaxial_walls: servo walls bring a Voronoi sample to the target stress", "[boundary][walls]") {
  // Left and bottom walls fixed on the sample's rectangle, right and top walls servo-controlled to σ = 1e-3 kn
  // (the paper's p/kn). Gain 1 ℓ/(kn·t_s): g·kn·dt/ℓ = 0.02, far below the measured instability (~1–2).
  double const sigma = 1e-3, gain = 1.0;
  biaxial_walls<double> walls(pt(0, 0), pt(5, 5), 1.0, 10.0);
  walls.set_control(wall_side::right, wall_control<double>::servo(sigma, gain));
  walls.set_control(wall_side::top, wall_control<double>::servo(sigma, gain));
  auto sim = voronoi_box(walls);
  double const dt = 0.02;
  sim.run(dt, 5000);  // 100 t_s
  auto const& w = sim.boundary();
  for (auto const side : polygrain::boundary::wall_sides) {
    CAPTURE(polygrain::boundary::to_string(side), w.stress(side), w.position(side), w.velocity(side),
            w.contact_count(side));
    CHECK(w.stress(side) == Approx(sigma).epsilon(0.01));
    CHECK(w.elastic_stress(side) == Approx(sigma).epsilon(0.01));
    CHECK(std::abs(w.velocity(side)) < 1e-4 * gain * sigma);  // = servo error < 1e-4
  }
  // Equilibrium: the fixed walls carry what the servos push, and the grains are at rest.
  CHECK(w.force(wall_side::left) == Approx(w.force(wall_side::right)).epsilon(1e-4));
  CHECK(w.force(wall_side::bottom) == Approx(w.force(wall_side::top)).epsilon(1e-4));
  CAPTURE(w.width(), w.height(), kinetic_energy(sim));
  CHECK(kinetic_energy(sim) < 1e-12);
  CHECK(w.width() < 5);
  CHECK(w.height() < 5);
  // A new target (what a protocol ramp does) is followed.
  sim.boundary().set_target_stress(wall_side::top, 2 * sigma);
  CHECK(sim.boundary().control(wall_side::top).target_stress() == 2 * sigma);
  sim.run(dt, 5000);
  CHECK(w.stress(wall_side::top) == Approx(2 * sigma).epsilon(0.01));
  CHECK(w.stress(wall_side::bottom) == Approx(2 * sigma).epsilon(0.01));
  CHECK(w.stress(wall_side::right) == Approx(sigma).epsilon(0.01));
}

TEST_CASE("biaxial_walls: a strain-controlled wall moves exactly as prescribed", "[boundary][walls]") {
  biaxial_walls<double> walls(pt(-1, -1), pt(2, 3), 1.0, 1.0);
  double const v = -0.01;
  walls.set_control(wall_side::top, wall_control<double>::prescribed_velocity(v));
  auto sim = make_sim(unit_square<double>(), walls);
  double const dt = 0.01;
  sim.run(dt, 100);
  auto const& w = sim.boundary();
  // The walls lag one step: the clock is the start time of the last step.
  CHECK(w.time() == Approx(sim.time() - dt).epsilon(1e-14));
  CHECK(w.position(wall_side::top) == 3 + v * w.time());
  CHECK(w.velocity(wall_side::top) == v);
  CHECK(w.position(wall_side::left) == -1);
  CHECK(w.position(wall_side::right) == 2);
  CHECK(w.position(wall_side::bottom) == -1);
  CHECK(w.height() == Approx(4 + v * w.time()).epsilon(1e-14));
  // A new velocity continues from where the wall is.
  double const y_switch = w.position(wall_side::top), t_switch = w.time();
  sim.boundary().set_control(wall_side::top, wall_control<double>::prescribed_velocity(0.02));
  sim.run(dt, 50);
  CHECK(w.position(wall_side::top) == y_switch + 0.02 * (w.time() - t_switch));
  CHECK(w.time() - t_switch == Approx(50 * dt).epsilon(1e-12));
  // Fixed again: it stays.
  double const y_stop = w.position(wall_side::top);
  sim.boundary().set_control(wall_side::top, wall_control<double>::fixed());
  sim.run(dt, 10);
  CHECK(w.position(wall_side::top) == y_stop);
  CHECK(w.velocity(wall_side::top) == 0);
}

TEST_CASE("biaxial_walls: a moving wall pushes a square along at its own speed", "[boundary][walls]") {
  // The left wall advances at 0.01 into a free square at rest against it. Relative to the wall the square is a
  // critically damped oscillator (γn = 2√(kn/m)) started at zero overlap with velocity −v_w: the overlap goes
  // as v_w·t·e^−t, so after 30 time units the square rides on the wall at the wall's speed.
  biaxial_walls<double> walls(pt(0, -5), pt(20, 5), 1.0, 2.0);
  walls.set_control(wall_side::left, wall_control<double>::prescribed_velocity(0.01));
  auto sim = make_sim(unit_square<double>(), walls);
  sim.run(0.01, 3000);
  double const gap = sim.bodies().x[0].x() - 0.5 - sim.boundary().position(wall_side::left);
  CAPTURE(sim.bodies().v[0].x(), gap);
  CHECK(sim.bodies().v[0].x() == Approx(0.01).epsilon(1e-6));
  CHECK(std::abs(gap) < 1e-6);
  CHECK(sim.boundary().contact_count(wall_side::left) <= 1);
}

TEST_CASE("biaxial_walls: bad input is rejected with a message naming the value", "[boundary][walls]") {
  using E = polygrain::invalid_argument;
  double const inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(biaxial_walls<double>(pt(1, 0), pt(1, 2), 1.0, 0.0),
                    Contains("lower < upper") && Contains("(1, 0)"));
  CHECK_THROWS_AS(biaxial_walls<double>(pt(2, 0), pt(1, 2), 1.0, 0.0), E);
  CHECK_THROWS_AS(biaxial_walls<double>(pt(0, 3), pt(1, 2), 1.0, 0.0), E);
  CHECK_THROWS_AS(biaxial_walls<double>(pt(0, nan), pt(1, 2), 1.0, 0.0), E);
  CHECK_THROWS_AS(biaxial_walls<double>(pt(0, 0), pt(inf, 2), 1.0, 0.0), E);
  CHECK_THROWS_WITH(biaxial_walls<double>(pt(0, 0), pt(1, 1), -1.0, 0.0), Contains("kn") && Contains("-1"));
  CHECK_THROWS_WITH(biaxial_walls<double>(pt(0, 0), pt(1, 1), 0.0, 0.0), Contains("kn"));
  CHECK_THROWS_WITH(biaxial_walls<double>(pt(0, 0), pt(1, 1), 1.0, -0.5), Contains("gamma_n") && Contains("-0.5"));
  CHECK_THROWS_WITH(biaxial_walls<double>(pt(0, 0), pt(1, 1), 1.0, 0.0, 0.0), Contains("min_length"));
  CHECK_THROWS_WITH(wall_control<double>::servo(1.0, -2.0), Contains("gain") && Contains("-2"));
  CHECK_THROWS_WITH(wall_control<double>::servo(1.0, 0.0), Contains("gain"));
  CHECK_THROWS_WITH(wall_control<double>::servo(-1.0, 1.0), Contains("target_stress") && Contains("-1"));
  CHECK_THROWS_WITH(wall_control<double>::servo(nan, 1.0), Contains("target_stress"));
  CHECK_THROWS_WITH(wall_control<double>::servo(1.0, 1.0, 0.0), Contains("max_speed"));
  CHECK_THROWS_WITH(wall_control<double>::prescribed_velocity(inf), Contains("velocity") && Contains("inf"));
  CHECK_NOTHROW(wall_control<double>::servo(0.0, 1.0, 0.5));
  biaxial_walls<double> walls(pt(0, 0), pt(1, 1), 1.0, 0.0);
  CHECK_THROWS_WITH(walls.set_target_stress(wall_side::top, 1.0), Contains("top") && Contains("not servo"));
  walls.set_control(wall_side::top, wall_control<double>::servo(1.0, 1.0));
  CHECK_THROWS_WITH(walls.set_target_stress(wall_side::top, -3.0), Contains("-3"));
  CHECK_NOTHROW(walls.set_target_stress(wall_side::top, 3.0));
}

TEST_CASE("biaxial_walls: escaped polygons, a collapsed box and a clock going backwards are errors",
          "[boundary][walls]") {
  // The square [0, 1]² lies wholly beyond a left wall at x = 2.
  auto escaped = make_sim(unit_square<double>(), biaxial_walls<double>(pt(2, -5), pt(5, 5), 1.0, 0.0));
  CHECK_THROWS_AS(escaped.step(0.01), polygrain::numerical_error);
  CHECK_THROWS_WITH(escaped.step(0.01), Contains("biaxial_walls::add_forces: body 0 at (0.5, 0.5) lies wholly beyond "
                                                 "the left wall (at 2) at step 1 (t = 0); it escaped the box"));

  // Walls closing on a fixed body (which walls ignore) until they cross.
  engine::scene<double> fixed_body;
  fixed_body.shapes.emplace_back(std::vector<pt>{{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  fixed_body.bodies.add(pt(0.5, 0.5), 0.0, 0.0, 0.0, 0);
  biaxial_walls<double> closing(pt(-1, -1), pt(2, 2), 1.0, 0.0);
  closing.set_control(wall_side::right, wall_control<double>::prescribed_velocity(-1.0));
  auto collapse = make_sim(std::move(fixed_body), closing);
  collapse.run(0.1, 30);  // the right wall reaches x = −0.9 + … > −1 at t = 2.9
  CHECK(collapse.boundary().contacts().empty());
  CHECK_THROWS_WITH(collapse.run(0.1, 2), Contains("collapsed"));

  // A checkpoint restores the bodies and the time but not the walls: their clock is then ahead.
  auto sim = make_sim(unit_square<double>(), biaxial_walls<double>(pt(-1, -1), pt(2, 2), 1.0, 0.0));
  sim.run(0.01, 5);
  std::stringstream checkpoint;
  sim.save(checkpoint);
  auto const walls_at_save = sim.boundary();
  sim.run(0.01, 5);
  sim.load(checkpoint);
  CHECK_THROWS_WITH(sim.step(0.01), Contains("before the walls' clock"));
  sim.boundary() = walls_at_save;
  CHECK_NOTHROW(sim.step(0.01));
}
