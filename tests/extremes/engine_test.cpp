// SPDX-License-Identifier: MIT
// The engine at its extremes (docs/engine.md, "The blow-up guard"; docs/integrators.md, "The time-step
// advisor"): a dt ladder around each integrator's limit, μ = 0 and 10⁶, kt/kn from 1e-3 to 1, float and
// double, and the two-polygon blow-ups at the paper's dt. Each case asserts the physical outcome (energy
// decays, Coulomb holds, the guard stays quiet) or the named error.
#include <cmath>
#include <string>
#include <vector>

#include "catch.hpp"
#include "support/busy_packing.hpp"
#include "polygrain/engine/simulation.hpp"
#include "polygrain/integrate/gear.hpp"
#include "polygrain/integrate/symplectic_euler.hpp"
#include "polygrain/integrate/velocity_verlet.hpp"

using polygrain::vec2;
namespace contact = polygrain::contact;
namespace engine = polygrain::engine;
namespace geometry = polygrain::geometry;
namespace integrate = polygrain::integrate;
using Catch::Matchers::Contains;
using polygrain_test::busy_packing;
using polygrain_test::unit_paper_law;

namespace {

template <class Sim>
double mechanical_energy(Sim const& sim) {
  double e = 0;
  auto const& b = sim.bodies();
  for (std::size_t i = 0; i < sim.size(); ++i)
    e += 0.5 * double(b.mass[i]) * double(b.v[i].squaredNorm()) + 0.5 * double(b.inertia[i] * b.omega[i] * b.omega[i]);
  for (auto const& c : sim.contacts())
    e += 0.5 * double(c.force.fn_elastic) * double(c.geometry.area / c.geometry.length);
  return e;
}

// Runs for t_end at dt_recommended: the guard must book a loss in every energy window (after its first), and
// the mechanical energy must end below half its start. Returns the advice.
template <class Sim>
auto check_relaxes(Sim& sim, double t_end) {
  auto const advice = sim.advise_time_step(engine::rates_of(sim.law()));
  auto const dt = advice.dt_recommended;
  sim.step(dt);
  double const e0 = mechanical_energy(sim);
  double worst = -INFINITY;
  auto const first = sim.guard().options().window + 1;
  auto const steps = std::uint64_t(std::ceil(t_end / double(dt)));
  for (std::uint64_t k = 2; k <= steps; ++k) {
    sim.step(dt);
    if (k >= first) worst = std::max(worst, double(sim.guard().last_energy_gain()));
  }
  CAPTURE(advice.summary(), worst, e0, mechanical_energy(sim));
  CHECK(worst < 0);
  CHECK(mechanical_energy(sim) < 0.5 * e0);
  return advice;
}

// At dt_recommended the packing relaxes: the guard books a loss in every window and the mechanical energy
// ends below its start. At 2.5 × dt_critical (above every measured limit: 0.53–1.00 × dt_critical) the
// guard stops the run with the named error.
template <class I>
void ladder(char const* name) {
  using sim_type = engine::simulation<contact::paper_law<double>, I>;
  CAPTURE(name);
  sim_type stable(busy_packing<double>(2), unit_paper_law<double>());
  auto const advice = check_relaxes(stable, 4.0);
  sim_type wild(busy_packing<double>(2), unit_paper_law<double>());
  REQUIRE_THROWS_AS(wild.run(2.5 * advice.dt_critical, 4000), polygrain::numerical_error);
  sim_type again(busy_packing<double>(2), unit_paper_law<double>());
  REQUIRE_THROWS_WITH(again.run(2.5 * advice.dt_critical, 4000),
                      Contains("blow-up at step") && Contains("advisor's limit is"));
}

geometry::polygon<double> regular(int n, double r, vec2<double> c, double phase) {
  std::vector<vec2<double>> v;
  for (int k = 0; k < n; ++k) {
    double const a = phase + 2 * M_PI * k / n;
    v.push_back(c + r * vec2<double>(std::cos(a), std::sin(a)));
  }
  return geometry::polygon<double>(v);
}

geometry::polygon<double> needle(double length, double width, vec2<double> c, double angle) {
  vec2<double> const ex(std::cos(angle), std::sin(angle)), ey(-std::sin(angle), std::cos(angle));
  std::vector<vec2<double>> v;
  for (auto s : {vec2<double>(-1, -1), vec2<double>(1, -1), vec2<double>(1, 1), vec2<double>(-1, 1)})
    v.push_back(c + s.x() * length / 2 * ex + s.y() * width / 2 * ey);
  return geometry::polygon<double>(v);
}

// Two bodies 0.04–0.1 apart, approaching at 0.1: two triangles tip to edge, or a needle (aspect 100) nearly
// flat on a hexagon.
engine::scene<double> two_bodies(bool with_needle) {
  std::vector<geometry::polygon<double>> p;
  if (with_needle) {
    p.push_back(regular(6, 0.6, {0, 0}, 0));
    p.push_back(needle(1.2, 0.012, {0.1, 0.6}, 0.05));
  } else {
    p.push_back(regular(3, 0.6, {0, 0}, M_PI / 2));
    p.push_back(regular(3, 0.6, {0, -0.97}, -M_PI / 2 + 0.3));
  }
  auto sc = engine::make_scene(std::move(p), 1.0);
  sc.bodies.v[1] = vec2<double>(0, with_needle ? -0.1 : 0.1);
  return sc;
}

}  // namespace

TEST_CASE("extremes: dt ladder, gear5: quiet and dissipative at dt_recommended, stopped at 2.5 dt_critical",
          "[extremes][engine]") {
  ladder<integrate::gear5<double>>("gear5");
}

TEST_CASE("extremes: dt ladder, velocity Verlet and symplectic Euler", "[extremes][engine]") {
  ladder<integrate::velocity_verlet<double, integrate::force_dependence::positions_and_velocities>>("verlet");
  ladder<integrate::symplectic_euler<double>>("symplectic Euler");
}

TEST_CASE("extremes: two polygons at the paper's dt = 0.01 t_s are stopped; at dt_recommended they lose energy",
          "[extremes][engine]") {
  // Without the guard, gear5 at 0.01 t_s ends these collisions with 25× (triangles) and 306× (needle) the
  // energy they started with (measured); the guard stops them at steps 301 and 101, at the end of the
  // first energy window in which the collision happens. Separated, they have no contact yet: the advisor
  // falls back on bounding radii (dt_recommended = dt_critical = 0.0011 and 0.0015).
  for (bool with_needle : {false, true}) {
    CAPTURE(with_needle);
    engine::simulation<contact::paper_law<double>, integrate::gear5<double>> wild(two_bodies(with_needle),
                                                                                 unit_paper_law<double>());
    REQUIRE_THROWS_WITH(wild.run(0.01, 2000), Contains("blow-up at step") && Contains("mechanical energy grew"));
    engine::simulation<contact::paper_law<double>, integrate::gear5<double>> calm(two_bodies(with_needle),
                                                                                 unit_paper_law<double>());
    double const e0 = mechanical_energy(calm);
    double const dt = calm.advise_time_step(engine::rates_of(calm.law())).dt_recommended;
    double peak = e0;
    bool touched = false;
    for (int k = 0; k < int(20 / dt); ++k) {
      calm.step(dt);
      peak = std::max(peak, mechanical_energy(calm));
      touched = touched || !calm.contacts().empty();
    }
    CAPTURE(dt, e0, peak, mechanical_energy(calm));
    CHECK(touched);
    CHECK(peak <= e0 * (1 + 1e-3));  // never more than the kinetic energy it came in with
    CHECK(mechanical_energy(calm) < 0.9 * e0);
  }
}

TEST_CASE("extremes: mu = 0 and mu = 1e6: Coulomb holds exactly, the packing relaxes", "[extremes][engine]") {
  for (double mu : {0.0, 1e6}) {
    CAPTURE(mu);
    engine::simulation<contact::paper_law<double>, integrate::gear5<double>> sim(busy_packing<double>(4),
                                                                                unit_paper_law<double>(mu));
    double const dt = sim.advise_time_step(engine::rates_of(sim.law())).dt_recommended;
    sim.step(dt);
    double const e0 = mechanical_energy(sim);
    std::size_t sliding = 0, contacts = 0;
    double worst_ratio = 0;
    for (int k = 0; k < int(3 / dt); ++k) {
      sim.step(dt);
      for (auto const& c : sim.contacts()) {
        ++contacts;
        sliding += c.force.sliding;
        if (c.force.fn_elastic > 0)
          worst_ratio = std::max(worst_ratio, std::abs(c.force.ft_elastic) / c.force.fn_elastic);
      }
    }
    CAPTURE(worst_ratio, sliding, contacts);
    CHECK(contacts > 100000);
    if (mu == 0) {
      CHECK(worst_ratio == 0);  // the spring is capped at μ·fn = 0 on every contact
    } else {
      CHECK(sliding == 0);      // nothing reaches 10⁶·fn
      CHECK(worst_ratio <= mu);
    }
    CHECK(mechanical_energy(sim) < 0.5 * e0);
  }
}

TEST_CASE("extremes: kt/kn from 1e-3 to 1: the advisor's dt is stable and the packing relaxes",
          "[extremes][engine]") {
  for (double ratio : {1e-3, 0.33, 1.0}) {
    CAPTURE(ratio);
    engine::simulation<contact::paper_law<double>, integrate::gear5<double>> sim(busy_packing<double>(5),
                                                                                unit_paper_law<double>(0.25, ratio));
    check_relaxes(sim, 3.0);
  }
}

TEST_CASE("extremes: float runs at dt_recommended like double, and is stopped by name beyond the limit",
          "[extremes][engine]") {
  engine::simulation<contact::paper_law<float>, integrate::gear5<float>> sim(busy_packing<float>(3),
                                                                            unit_paper_law<float>());
  auto const advice = check_relaxes(sim, 3.0);
  engine::simulation<contact::paper_law<float>, integrate::gear5<float>> wild(busy_packing<float>(3),
                                                                             unit_paper_law<float>());
  REQUIRE_THROWS_WITH(wild.run(2.5f * advice.dt_critical, 4000), Contains("blow-up at step"));
}
