// SPDX-License-Identifier: MIT
// Tests of the wall-law policy of boundary::biaxial_walls: the default law reproduces the former built-in
// frictionless wall bit for bit (a copy of the former driver, support/legacy_biaxial_walls.hpp, run beside it);
// the paper's law at the walls: the geometry and kinematics handed to the law, the tangential history carried
// from step to step, committed once per step and reset when the contact opens, the Coulomb bound; a block on a
// frictional floor under tilted gravity sticks below μ and slides above it; checkpoints with a copy of the
// driver continue bit for bit.
#include <cmath>
#include <cstdint>
#include <cstddef>
#include <cstring>
#include <limits>
#include <sstream>
#include <type_traits>
#include <vector>

#include "catch.hpp"
#include "polygrain/boundary/biaxial_walls.hpp"
#include "polygrain/contact/frictionless_law.hpp"
#include "polygrain/contact/paper_law.hpp"
#include "polygrain/core/body_store.hpp"
#include "polygrain/engine/scene.hpp"
#include "polygrain/engine/simulation.hpp"
#include "polygrain/geometry/polygon.hpp"
#include "polygrain/geometry/sample.hpp"
#include "polygrain/geometry/voronoi_tessellation.hpp"
#include "polygrain/integrate/velocity_verlet.hpp"
#include "unit/boundary/support/legacy_biaxial_walls.hpp"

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
using pt = vec2<double>;

template <class S>
bool same_bits(S a, S b) {
  static_assert(std::is_same_v<S, float> || std::is_same_v<S, double>);
  return std::memcmp(&a, &b, sizeof a) == 0;
}
template <class S>
bool same_bits(vec2<S> const& a, vec2<S> const& b) {
  return same_bits(a.x(), b.x()) && same_bits(a.y(), b.y());
}

// A 5 × 5 Voronoi sample cut to [0, 5]² (ρ = ℓ = 1), with the paper's law between the grains (kn = 1,
// kt = 0.33, μ = 0.25, γn = 10, γt = 2: t_s = 1), driven by walls of type Walls.
template <class S, class Walls>
polygrain::simulation<contact::paper_law<S>, integrate::velocity_verlet<S>, Walls> voronoi_box(Walls walls) {
  auto const t = geometry::voronoi_tessellation<S>(5, 5, S(1), 11u);
  geometry::sample_options options;
  options.clip_to_rectangle = true;
  auto const smp = geometry::build_sample(t, options);
  return polygrain::simulation<contact::paper_law<S>, integrate::velocity_verlet<S>, Walls>(
      engine::make_scene(smp.polygons, S(1)), contact::make_paper_law<S>(1, S(0.33), S(0.25), 10, 2, S(1e-9)), {},
      std::move(walls));
}

// Compares everything the two drivers and the two simulations hold, bit for bit.
template <class SimA, class SimB>
void require_identical(SimA const& a, SimB const& b) {
  auto const &ba = a.bodies(), &bb = b.bodies();
  for (std::size_t i = 0; i < ba.size(); ++i) {
    INFO("body " << i);
    REQUIRE(same_bits(ba.x[i], bb.x[i]));
    REQUIRE(same_bits(ba.v[i], bb.v[i]));
    REQUIRE(same_bits(ba.theta[i], bb.theta[i]));
    REQUIRE(same_bits(ba.omega[i], bb.omega[i]));
    REQUIRE(same_bits(ba.f[i], bb.f[i]));
    REQUIRE(same_bits(ba.tau[i], bb.tau[i]));
  }
  auto const &wa = a.boundary(), &wb = b.boundary();
  for (auto const side : polygrain::boundary::wall_sides) {
    INFO(polygrain::boundary::to_string(side));
    REQUIRE(same_bits(wa.position(side), wb.position(side)));
    REQUIRE(same_bits(wa.velocity(side), wb.velocity(side)));
    REQUIRE(same_bits(wa.force(side), wb.force(side)));
    REQUIRE(same_bits(wa.elastic_force(side), wb.elastic_force(side)));
    REQUIRE(wa.contact_count(side) == wb.contact_count(side));
  }
  REQUIRE(wa.contacts().size() == wb.contacts().size());
  for (std::size_t c = 0; c < wa.contacts().size(); ++c) {
    auto const &ca = wa.contacts()[c], &cb = wb.contacts()[c];
    REQUIRE(ca.body == cb.body);
    REQUIRE(ca.side == cb.side);
    REQUIRE(same_bits(ca.area, cb.area));
    REQUIRE(same_bits(ca.length, cb.length));
    REQUIRE(same_bits(ca.point, cb.point));
    REQUIRE(same_bits(ca.fn_elastic, cb.fn_elastic));
    REQUIRE(same_bits(ca.fn, cb.fn));
  }
  REQUIRE(same_bits(wa.power(a), wb.power(b)));
}

// A stand-in for the simulation with one body, whose time and state the test sets: what the hooks read.
struct scripted_sim {
  polygrain::body_store<double> b;
  std::vector<geometry::polygon<double>> shapes;
  std::vector<pt> world;
  double t = 0;

  explicit scripted_sim(std::vector<pt> const& outline) {
    shapes.emplace_back(outline);
    auto const m = shapes[0].mass_properties_for(1.0);
    b.add(shapes[0].centroid(), 0.0, m.mass, m.inertia, 0);
    place(shapes[0].centroid());
  }
  void place(pt const& x) {
    b.x[0] = x;
    world.resize(shapes[0].size());
    shapes[0].to_world(x, b.theta[0], world.begin());
  }
  polygrain::body_store<double>& bodies() { return b; }
  polygrain::body_store<double> const& bodies() const { return b; }
  geometry::polygon<double> const& shape_of(std::size_t) const { return shapes[0]; }
  engine::vertex_span<double> world_vertices(std::size_t) const { return {world.data(), world.size()}; }
  double time() const { return t; }
  std::uint64_t step_count() const { return 0; }  // named by the walls' error messages
};

// The wide block [0, 2] × [0, 0.5] (mass 1 at density 1).
std::vector<pt> block() { return {{0, 0}, {2, 0}, {2, 0.5}, {0, 0.5}}; }

}  // namespace

TEST_CASE("biaxial_walls: the default law reproduces the former frictionless wall bit for bit", "[boundary][walls]") {
  // Servo walls (right, top), a strain-controlled left wall and a fixed floor around a 5 × 5 Voronoi sample:
  // every body state, wall state and wall contact after every step, for 1500 steps (30 t_s: loading, contact
  // changes at the walls, servo motion), is the same bit for bit as with the former driver.
  auto configure = [](auto& walls) {
    using control = wall_control<double>;
    walls.set_control(wall_side::right, control::servo(1e-3, 1.0));
    walls.set_control(wall_side::top, control::servo(2e-3, 0.5));
    walls.set_control(wall_side::left, control::prescribed_velocity(1e-3));
  };
  biaxial_walls<double> current(pt(0, 0), pt(5, 5), 1.0, 10.0, 1e-9);
  polygrain_test::legacy_biaxial_walls<double> former(pt(0, 0), pt(5, 5), 1.0, 10.0, 1e-9);
  STATIC_REQUIRE(std::is_same_v<decltype(current), biaxial_walls<double, contact::frictionless_law<double>>>);
  configure(current);
  configure(former);
  auto a = voronoi_box<double>(current);
  auto b = voronoi_box<double>(former);
  std::size_t wall_contacts = 0;
  for (int k = 0; k < 1500; ++k) {
    a.step(0.02);
    b.step(0.02);
    INFO("step " << k);
    require_identical(a, b);
    wall_contacts += a.boundary().contacts().size();
  }
  CAPTURE(wall_contacts);
  CHECK(wall_contacts > 1500 * 10);  // the walls were busy
  for (auto const& c : a.boundary().contacts()) {
    CHECK(c.ft == 0);
    CHECK(c.ft_elastic == 0);
    CHECK_FALSE(c.sliding);
  }
  CHECK(a.boundary().kn() == 1.0);
  CHECK(a.boundary().gamma_n() == 10.0);
  CHECK(a.boundary().min_length() == 1e-9);
  CHECK(a.boundary().tangential_force(wall_side::bottom) == 0);
}

TEST_CASE("biaxial_walls: the default law reproduces the former wall bit for bit in float", "[boundary][walls]") {
  using v2 = vec2<float>;
  biaxial_walls<float> current(v2(0, 0), v2(5, 5), 1.0f, 10.0f, 1e-6f);
  polygrain_test::legacy_biaxial_walls<float> former(v2(0, 0), v2(5, 5), 1.0f, 10.0f, 1e-6f);
  current.set_control(wall_side::top, wall_control<float>::servo(1e-3f, 1.0f));
  former.set_control(wall_side::top, wall_control<float>::servo(1e-3f, 1.0f));
  auto a = voronoi_box<float>(current);
  auto b = voronoi_box<float>(former);
  for (int k = 0; k < 500; ++k) {
    a.step(0.02f);
    b.step(0.02f);
    INFO("step " << k);
    require_identical(a, b);
  }
}

TEST_CASE("biaxial_walls: a polygon-wall contact reaches the law in the pair's frame, the wall as body j",
          "[boundary][walls]") {
  // The block [0, 2] × [0, 0.5] pushed 0.01 into the floor, moving at (0.3, −0.2) and turning at ω = 0.1,
  // against a fixed floor, under a law that records what it was handed.
  struct recording_law {
    using scalar_type = double;
    using history_type = contact::empty_history;
    mutable contact::contact_geometry<double> g{};
    mutable contact::contact_kinematics<double> k{};
    mutable double dt = -1;
    contact::contact_force<double> operator()(contact::contact_geometry<double> const& geo,
                                              contact::contact_kinematics<double> const& kin, history_type&,
                                              double step) const {
      g = geo;
      k = kin;
      dt = step;
      return {2.0, 0.5, 1.5, 0.25, false};
    }
  };
  scripted_sim sim(block());
  sim.place(pt(1, 0.24));  // bottom edge at y = −0.01
  sim.b.v[0] = pt(0.3, -0.2);
  sim.b.omega[0] = 0.1;
  biaxial_walls<double, recording_law> walls(pt(-5, 0), pt(5, 5), recording_law{}, 1e-9);
  walls.add_forces(sim);
  REQUIRE(walls.contacts().size() == 1);
  auto const& g = walls.law().g;
  auto const& k = walls.law().k;
  // n̂ = the floor's outward normal −ŷ, t̂ = ẑ × n̂ = +x̂, A = 2 × 0.01, L = 2, x_c = (1, −0.005).
  CHECK(same_bits(g.normal, pt(0, -1)));
  CHECK(same_bits(g.tangent, pt(1, 0)));
  CHECK(g.area == Approx(0.02).epsilon(1e-12));
  CHECK(g.length == Approx(2.0).epsilon(1e-14));
  CHECK((g.point - pt(1, -0.005)).norm() < 1e-13);
  CHECK((g.branch_i - pt(0, -0.245)).norm() < 1e-13);
  CHECK((g.branch_j - pt(0, -0.005)).norm() < 1e-13);  // from the foot of x_c on the line y = 0
  // v^c = v + ω ẑ × ℓ_i = (0.3 + 0.1·0.245, −0.2): v_n = v^c·n̂ = 0.2 (approaching), v_t = v^c·t̂ = 0.3245.
  CHECK(k.vn == Approx(0.2).epsilon(1e-14));
  CHECK(k.vt == Approx(0.3245).epsilon(1e-13));
  CHECK(same_bits(k.m_eff, sim.b.mass[0]));
  CHECK(walls.law().dt == 0);  // the driver's first evaluation: no previous step to take dt from
  // The force on the body is −fn n̂ − ft t̂ = (−0.5, 2) at x_c; the wall records what the law returned.
  auto const& c = walls.contacts()[0];
  CHECK(c.fn == 2.0);
  CHECK(c.fn_elastic == 1.5);
  CHECK(c.ft == 0.5);
  CHECK(c.ft_elastic == 0.25);
  CHECK(same_bits(sim.b.f[0], pt(-0.5, 2.0)));
  CHECK(sim.b.tau[0] == Approx(polygrain::cross(g.branch_i, pt(-0.5, 2.0))).epsilon(1e-14));
  CHECK(walls.force(wall_side::bottom) == 2.0);
  CHECK(walls.elastic_force(wall_side::bottom) == 1.5);
  CHECK(walls.tangential_force(wall_side::bottom) == 0.5);
  // The power of the wall force on the body at its contact-point velocity.
  CHECK(walls.power(sim) == Approx(pt(-0.5, 2.0).dot(pt(0.3245, -0.2))).epsilon(1e-14));
  // dt for the next evaluation is the time since this one.
  sim.t = 0.125;
  sim.b.f[0].setZero();
  walls.add_forces(sim);
  CHECK(walls.law().dt == 0.125);
}

TEST_CASE("biaxial_walls: the paper's law at the walls carries its tangential history and resets it on opening",
          "[boundary][walls]") {
  // kn = 1, kt = 0.5, μ = 0.3, no dashpots; the block pressed 0.01 into the floor (A = 0.02, L = 2: fn = 0.01)
  // slides along it at v_t = 0.01. The history Δx_t grows by v_t·dt per evaluation until kt·Δx_t reaches
  // μ·fn = 0.003 (Δx_t = 0.006), then stays on the cap while sliding.
  double const kn = 1, kt = 0.5, mu = 0.3, vt = 0.01;
  auto const law = contact::make_paper_law<double>(kn, kt, mu, 0.0, 0.0, 1e-9);
  using walls_type = biaxial_walls<double, contact::paper_law<double>>;
  walls_type walls(pt(-5, 0), pt(5, 5), law);
  scripted_sim sim(block());
  sim.place(pt(1, 0.24));
  sim.b.v[0] = pt(vt, 0);
  auto xi = [&walls] { return contact::paper_law<double>::part_history<1>(walls.history(0)).xi_t; };
  auto evaluate = [&](double t) {
    sim.t = t;
    sim.b.clear_forces();
    walls.add_forces(sim);
    REQUIRE(walls.contacts().size() == 1);
  };
  double const dt = 0.1;
  evaluate(0);
  CHECK(xi() == 0);  // the first evaluation has dt = 0
  double const fn = walls.contacts()[0].fn_elastic;
  CHECK(fn == Approx(kn * 0.01).epsilon(1e-12));
  double expected = 0;
  for (int k = 1; k <= 3; ++k) {
    evaluate(k * dt);
    expected += vt * dt;
    CHECK(xi() == Approx(expected).epsilon(1e-12));
    CHECK(walls.contacts()[0].ft_elastic == Approx(kt * expected).epsilon(1e-12));
    CHECK_FALSE(walls.contacts()[0].sliding);
    // A second evaluation of the same step (the engine's initial evaluation) commits nothing more.
    evaluate(k * dt);
    CHECK(xi() == Approx(expected).epsilon(1e-12));
  }
  // The friction on the body opposes the slip (−ft t̂ with t̂ = +x̂, ft > 0).
  CHECK(sim.b.f[0].x() < 0);
  CHECK(walls.tangential_force(wall_side::bottom) == walls.contacts()[0].ft);
  // On to the cap: Δx_t = 0.006 after 6 evaluations; then |ft| = μ fn and sliding.
  for (int k = 4; k <= 10; ++k) {
    evaluate(k * dt);
    auto const& c = walls.contacts()[0];
    CAPTURE(k, c.ft_elastic, mu * c.fn_elastic);
    CHECK(std::abs(c.ft) <= mu * c.fn * (1 + 1e-12));
    CHECK(std::abs(c.ft_elastic) <= mu * c.fn_elastic * (1 + 1e-12));
    if (k >= 7) {
      CHECK(c.sliding);
      CHECK(c.ft_elastic == Approx(mu * c.fn_elastic).epsilon(1e-12));
    }
  }
  CHECK(xi() == Approx(mu * fn / kt).epsilon(1e-12));
  // The contact opens for one evaluation (the block lifted off the floor): its history is gone.
  sim.place(pt(1, 0.3));
  sim.t = 1.1;
  sim.b.clear_forces();
  walls.add_forces(sim);
  CHECK(walls.contacts().empty());
  CHECK(sim.b.f[0].norm() == 0);
  // Back on the floor: a fresh contact, one increment v_t·dt.
  sim.place(pt(1, 0.24));
  evaluate(1.2);
  CHECK(xi() == Approx(vt * dt).epsilon(1e-9));
  CHECK_FALSE(walls.contacts()[0].sliding);
}

TEST_CASE("biaxial_walls: corner contacts with two walls keep separate histories", "[boundary][walls]") {
  // The unit square in the corner of the floor and the left wall, overlapping each by 0.01, moving at (−0.02,
  // −0.01): along the floor (t̂ = +x̂) v_t = −0.02, along the left wall (n̂ = −x̂, t̂ = −ŷ) v_t = +0.01.
  auto const law = contact::make_paper_law<double>(1.0, 0.5, 10.0, 0.0, 0.0, 1e-9);
  biaxial_walls<double, contact::paper_law<double>> walls(pt(0, 0), pt(5, 5), law);
  scripted_sim sim({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  sim.place(pt(0.49, 0.49));
  sim.b.v[0] = pt(-0.02, -0.01);
  for (double t : {0.0, 0.1, 0.2}) {
    sim.t = t;
    sim.b.clear_forces();
    walls.add_forces(sim);
  }
  REQUIRE(walls.contacts().size() == 2);
  using law_type = contact::paper_law<double>;
  CHECK(walls.contacts()[0].side == wall_side::left);
  CHECK(walls.contacts()[1].side == wall_side::bottom);
  CHECK(law_type::part_history<1>(walls.history(0)).xi_t == Approx(2 * 0.1 * 0.01).epsilon(1e-12));
  CHECK(law_type::part_history<1>(walls.history(1)).xi_t == Approx(2 * 0.1 * -0.02).epsilon(1e-12));
}

TEST_CASE("biaxial_walls: a block on a frictional floor sticks below mu and slides above it", "[boundary][walls]") {
  // The block [0, 2] × [0, 0.5] (m = 1) on the floor of a box, the paper's law at the floor (kn = 1, kt = 0.5,
  // μ = 0.3, γn = 2: critically damped), gravity g = 0.01 tilted by gx/g: an inclined plane. Resting,
  // fn ≈ m·g and the floor must hold m·gx by friction if gx/g < μ.
  double const g = 0.01, kn = 1, kt = 0.5, mu = 0.3;
  using walls_type = biaxial_walls<double, contact::paper_law<double>>;
  using sim_type = polygrain::simulation<contact::frictionless_law<double>, integrate::velocity_verlet<double>,
                                         walls_type>;
  auto make = [&](double gamma_t) {
    std::vector<geometry::polygon<double>> p;
    p.emplace_back(block());
    walls_type walls(pt(-50, 0), pt(50, 10), contact::make_paper_law<double>(kn, kt, mu, 2.0, gamma_t, 1e-9));
    return sim_type(engine::make_scene(std::move(p), 1.0), contact::make_frictionless_law<double>(kn, 2.0), {},
                    walls);
  };
  double const dt = 0.01;

  SECTION("gx/g = 0.2 < mu: it sticks, the floor holding m gx with |ft| below mu fn") {
    auto sim = make(1.0);  // γt = 1 damps the tangential spring
    sim.set_gravity(pt(0.2 * g, -g));
    sim.run(dt, 20000);  // 200 t: the slowest mode, the block rocking on the floor, decays e-fold in ~20 t
    double const x_settled = sim.bodies().x[0].x();
    double worst_ratio = 0;
    for (int k = 0; k < 5000; ++k) {
      sim.step(dt);
      auto const& w = sim.boundary();
      REQUIRE(w.contacts().size() == 1);
      auto const& c = w.contacts()[0];
      REQUIRE_FALSE(c.sliding);
      worst_ratio = std::max(worst_ratio, std::abs(c.ft) / (mu * c.fn));
    }
    auto const& c = sim.boundary().contacts()[0];
    CAPTURE(c.fn, c.ft, c.ft_elastic, worst_ratio, sim.bodies().x[0].x() - 1);
    CHECK(worst_ratio < 0.7);  // 0.2/0.3: the bound is not reached
    CHECK(c.fn == Approx(g).epsilon(1e-6));
    CHECK(c.ft_elastic == Approx(0.2 * g).epsilon(1e-6));  // the history holds the whole load, step after step
    CHECK(std::abs(sim.bodies().x[0].x() - x_settled) < 1e-8);  // 50 t under a sideways load: no creep
    CHECK(sim.bodies().v[0].norm() < 1e-9);
    // The spring's stretch is Δx_t = ft/kt: the block moved that far (plus its small tilt) and no further.
    CHECK(std::abs(sim.bodies().x[0].x() - 1) < 0.01);
  }

  SECTION("gx/g = 0.5 > mu: it slides with |ft| = mu fn, accelerating at gx - mu g") {
    auto sim = make(0.0);  // no tangential dashpot: ft = ft_elastic exactly
    sim.set_gravity(pt(0.5 * g, -g));
    sim.run(dt, 2000);  // 20 t: sliding from the first steps on
    double const v0 = sim.bodies().v[0].x(), t0 = sim.time();
    for (int k = 0; k < 2000; ++k) {
      sim.step(dt);
      auto const& c = sim.boundary().contacts()[0];
      REQUIRE(c.sliding);
      REQUIRE(std::abs(c.ft) <= mu * c.fn_elastic * (1 + 1e-12));
      REQUIRE(c.ft == Approx(mu * c.fn_elastic).epsilon(1e-12));
    }
    double const a = (sim.bodies().v[0].x() - v0) / (sim.time() - t0);
    CAPTURE(a, sim.boundary().contacts()[0].fn, sim.bodies().v[0].x());
    CHECK(a == Approx(0.5 * g - mu * g).epsilon(1e-3));
    // The rocking of the block is not damped while it slides: fn oscillates by ~0.3 % about m·g.
    CHECK(sim.boundary().contacts()[0].fn == Approx(g).epsilon(0.01));
    CHECK(sim.boundary().tangential_force(wall_side::bottom) ==
          Approx(mu * sim.boundary().contacts()[0].fn_elastic).epsilon(1e-12));
  }
}

TEST_CASE("biaxial_walls: a checkpoint with a copy of frictional walls continues bit for bit", "[boundary][walls]") {
  // The Voronoi sample in a box whose floor and left wall carry the paper's law (frictional walls) and whose
  // top is a servo: a run of 400 steps against 200 steps, a checkpoint with a copy of the driver, 100 steps
  // thrown away, the checkpoint and the driver restored, 200 steps.
  auto const law = contact::make_paper_law<double>(1.0, 0.33, 0.25, 10.0, 2.0, 1e-9);
  biaxial_walls walls(pt(0, 0), pt(5, 5), law);
  STATIC_REQUIRE(std::is_same_v<decltype(walls), biaxial_walls<double, contact::paper_law<double>>>);
  walls.set_control(wall_side::top, wall_control<double>::servo(2e-3, 1.0));
  auto reference = voronoi_box<double>(walls);
  auto resumed = voronoi_box<double>(walls);
  reference.run(0.02, 400);
  resumed.run(0.02, 200);
  std::stringstream checkpoint;
  resumed.save(checkpoint);
  auto const saved_walls = resumed.boundary();
  resumed.run(0.02, 100);
  resumed.load(checkpoint);
  resumed.boundary() = saved_walls;
  resumed.run(0.02, 200);
  require_identical(reference, resumed);
  bool any_friction = false;
  for (auto const& c : reference.boundary().contacts()) any_friction = any_friction || c.ft_elastic != 0;
  CHECK(any_friction);
  for (std::size_t c = 0; c < reference.boundary().contacts().size(); ++c)
    CHECK(same_bits(contact::paper_law<double>::part_history<1>(reference.boundary().history(c)).xi_t,
                    contact::paper_law<double>::part_history<1>(resumed.boundary().history(c)).xi_t));
}

TEST_CASE("biaxial_walls: bad input with a law at the walls is rejected naming the value", "[boundary][walls]") {
  auto const law = contact::make_paper_law<double>(1.0, 0.33, 0.25, 10.0, 2.0, 1e-9);
  using walls_type = biaxial_walls<double, contact::paper_law<double>>;
  CHECK_THROWS_WITH(walls_type(pt(0, 0), pt(1, 1), law, 0.0), Contains("min_length") && Contains("0"));
  CHECK_THROWS_WITH(walls_type(pt(0, 0), pt(1, 1), law, -1.0), Contains("min_length") && Contains("-1"));
  CHECK_THROWS_WITH(walls_type(pt(1, 0), pt(0, 1), law), Contains("lower < upper"));
  walls_type const walls(pt(0, 0), pt(1, 1), law);
  CHECK(walls.kn() == 1.0);
  CHECK(walls.gamma_n() == 10.0);
  // Time going backwards between two evaluations (a checkpoint loaded without restoring the driver).
  scripted_sim sim(block());
  walls_type w = walls;
  sim.t = 1;
  w.add_forces(sim);
  sim.t = 0.5;
  CHECK_THROWS_WITH(w.add_forces(sim), Contains("before the walls' last force evaluation") && Contains("0.5"));
}
