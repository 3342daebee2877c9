// SPDX-License-Identifier: MIT
// The simulation: analytic two-body collision, conservation laws on a free packing, clones, checkpoints
// (bitwise continuation and every error), determinism hashes per scalar type, time-step validation.
#include <cmath>
#include <cstdint>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "catch.hpp"
#include "support/busy_packing.hpp"
#include "support/two_squares.hpp"
#include "polygrain/contact/frictionless_law.hpp"
#include "polygrain/contact/paper_law.hpp"
#include "polygrain/engine/checkpoint.hpp"
#include "polygrain/engine/simulation.hpp"
#include "polygrain/engine/state_hash.hpp"
#include "polygrain/geometry/sample.hpp"
#include "polygrain/geometry/voronoi_tessellation.hpp"
#include "polygrain/integrate/gear.hpp"
#include "polygrain/integrate/velocity_verlet.hpp"

using polygrain::vec2;
namespace contact = polygrain::contact;
namespace engine = polygrain::engine;
namespace geometry = polygrain::geometry;
namespace integrate = polygrain::integrate;
using Catch::Matchers::Contains;

namespace {

// gear5 with the paper's damping (γn·t_s = 10) needs dt ≤ ~0.002 t_s in a Voronoi packing: the damping of a
// body's contacts adds up, most of all on the rotation of light elongated polygons (docs/integrators.md,
// docs/energy.md). The tests use t_s = 1 and dt = 0.0015 (stable: measured limit 0.003; the advisor's
// conservative estimate is 0.0008).
constexpr double dt_packing = 0.0015;

using polygrain_test::busy_packing;
using polygrain_test::unit_paper_law;

template <class S>
using paper_sim = polygrain::simulation<contact::paper_law<S>, integrate::gear5<S>>;

template <class Sim>
vec2<double> momentum(Sim const& sim) {
  vec2<double> p = vec2<double>::Zero();
  for (std::size_t i = 0; i < sim.size(); ++i) p += double(sim.bodies().mass[i]) * sim.bodies().v[i].template cast<double>();
  return p;
}
template <class Sim>
double angular_momentum(Sim const& sim) {
  double l = 0;
  for (std::size_t i = 0; i < sim.size(); ++i) {
    auto const& b = sim.bodies();
    l += double(b.mass[i]) * double(polygrain::cross(b.x[i], b.v[i])) + double(b.inertia[i]) * double(b.omega[i]);
  }
  return l;
}

}  // namespace

TEST_CASE("engine: head-on collision of two squares matches the analytic restitution", "[engine]") {
  // Overlap-area law on two aligned squares (collinear top and bottom edges: the clipper's degenerate case):
  // A = δ·1, L_c = 1, so fn = kn·δ (a linear spring) plus the dashpot γn·m·vn: e = exp(−ζπ/√(1−ζ²)) with
  // ω0 = √(kn/m), ζ = γn/(2ω0), m = m_eff. (Offset squares would also spin: the force acts off-centre.)
  double const kn = 1e4, gamma_n = 20;
  auto law = contact::make_frictionless_law(kn, gamma_n, 1e-9);
  polygrain::simulation<contact::frictionless_law<double>, integrate::gear5<double>> sim(
      polygrain_test::two_squares(0.01, 0.0), law);
  double const v0 = 0.1;
  sim.bodies().v[0] = vec2<double>(v0 / 2, 0);
  sim.bodies().v[1] = vec2<double>(-v0 / 2, 0);
  double const m_eff = 0.5, w0 = std::sqrt(kn / m_eff), zeta = gamma_n / (2 * w0);
  double const dt = 0.002 / w0;
  bool touched = false;
  for (int k = 0; k < 200000 && !(touched && sim.contacts().empty()); ++k) {
    sim.step(dt);
    touched = touched || !sim.contacts().empty();
  }
  REQUIRE(touched);
  double const v_rel = sim.bodies().v[1].x() - sim.bodies().v[0].x();
  double const e = v_rel / v0;
  double const expected = std::exp(-zeta * M_PI / std::sqrt(1 - zeta * zeta));
  CAPTURE(zeta, e, expected);
  CHECK(e == Approx(expected).epsilon(2e-3));
  CHECK(std::abs(sim.bodies().v[0].y()) < 1e-15);  // no friction, no spurious tangential force
  CHECK(std::abs(sim.bodies().omega[0]) < 1e-15);
}

TEST_CASE("engine: a free packing conserves momentum and angular momentum", "[engine]") {
  paper_sim<double> sim(busy_packing<double>(7), unit_paper_law<double>());
  auto const p0 = momentum(sim);
  double const l0 = angular_momentum(sim);
  std::size_t max_contacts = 0;
  for (int k = 0; k < 400; ++k) {
    sim.step(dt_packing);
    max_contacts = std::max(max_contacts, sim.contacts().size());
  }
  CHECK(max_contacts > 150);  // the sample is really in contact
  CHECK((momentum(sim) - p0).norm() < 1e-14);
  // Gear's predictor–corrector does not conserve x × v exactly (x and v get different corrector weights):
  // measured |ΔL|/|L| = 4.4e-9 here; the bound leaves a margin of ~20. Velocity Verlet does, to round-off:
  // contact forces are equal, opposite and act at the same point x_c, so the torques cancel about any origin.
  double const drift = std::abs(angular_momentum(sim) - l0) / std::abs(l0);
  CAPTURE(drift);
  CHECK(drift < 1e-7);
  polygrain::simulation<contact::paper_law<double>, integrate::velocity_verlet<double>> verlet(
      busy_packing<double>(7), unit_paper_law<double>());
  for (int k = 0; k < 400; ++k) verlet.step(dt_packing);
  CHECK((momentum(verlet) - p0).norm() < 1e-14);
  CHECK(std::abs(angular_momentum(verlet) - l0) < 1e-12);
}

TEST_CASE("engine: a copy is an independent clone", "[engine]") {
  paper_sim<double> a(busy_packing<double>(3), unit_paper_law<double>());
  a.run(dt_packing, 50);
  auto b = a;
  a.run(dt_packing, 50);
  b.run(dt_packing, 50);
  CHECK(engine::state_hash(a.bodies()) == engine::state_hash(b.bodies()));
  auto c = a;
  c.bodies().v[0] += vec2<double>(0.1, 0);
  c.run(dt_packing, 10);
  a.run(dt_packing, 10);
  CHECK(engine::state_hash(a.bodies()) != engine::state_hash(c.bodies()));
  auto d = b;  // b was not disturbed by c
  d.run(dt_packing, 10);
  CHECK(engine::state_hash(a.bodies()) == engine::state_hash(d.bodies()));
}

TEST_CASE("engine: determinism hash of a seeded 100-polygon packing", "[engine][determinism]") {
  // Update these only in a commit that means to change results (and say so in its message).
  paper_sim<double> d(busy_packing<double>(11), unit_paper_law<double>());
  std::size_t max_contacts = 0;
  for (int k = 0; k < 300; ++k) {
    d.step(dt_packing);
    max_contacts = std::max(max_contacts, d.contacts().size());
  }
  polygrain::simulation<contact::paper_law<float>, integrate::gear5<float>> f(busy_packing<float>(11),
                                                                              unit_paper_law<float>());
  f.run(float(dt_packing), 300);
  std::printf("determinism: double %016llx float %016llx\n", (unsigned long long)engine::state_hash(d.bodies()),
              (unsigned long long)engine::state_hash(f.bodies()));
  CHECK(max_contacts > 200);
  CHECK(engine::state_hash(d.bodies()) == 0x42546f046301f1acull);
  CHECK(engine::state_hash(f.bodies()) == 0x809e2b5154e5917eull);
}

TEST_CASE("engine: invalid time steps and blow-ups are reported", "[engine]") {
  paper_sim<double> sim(busy_packing<double>(2), unit_paper_law<double>());
  REQUIRE_THROWS_WITH(sim.step(0.0), Contains("dt must be finite and > 0, got 0"));
  REQUIRE_THROWS_WITH(sim.step(std::nan("")), Contains("dt must be finite"));
  REQUIRE_THROWS_WITH(sim.step(-1.0), Contains("got -1"));
  // The advisor, from the contact network: gear5 with the paper's damping is damping-bound, the fastest mode is
  // a light polygon's rotation against its contacts (measured here: γ_max = 38/t_s, dt_critical = 0.163/38).
  auto const advice = sim.advise_time_step(engine::rates_of(sim.law()));
  INFO(advice.summary());
  CHECK(advice.from_contacts);
  CHECK(advice.damping_bound);
  CHECK(advice.dt_critical == Approx(0.163 / advice.gamma_max));
  CHECK(advice.gamma_max > 30);
  CHECK(advice.gamma_max < 50);
  CHECK(sim.contacts().empty());  // the advisor leaves the engine's caches alone
  sim.set_time_step_limit(advice.dt_critical);
  REQUIRE_THROWS_WITH(sim.step(0.01), Contains("dt = 0.01 exceeds the stability limit 0.004"));
  sim.step(advice.dt_critical / 2);
  // Real blow-ups, stopped by the guard with the step, the time, dt and the advisor's limit (for the network
  // at the failing step) named, long before any NaN. At the paper's dt = 0.01 t_s a body moves 0.17 of its
  // size in one step at step 29. At 0.0051 (above this packing's measured limit, 0.003) the first energy
  // window (steps 2–101) has created 5.8 × the energy present; with the energy criterion off, an overlap
  // reaches a quarter of the smaller body at step 146.
  paper_sim<double> wild(busy_packing<double>(2), unit_paper_law<double>());
  REQUIRE_THROWS_WITH(wild.run(0.01, 1000),
                      Contains("blow-up at step 29") && Contains("dt = 0.01") && Contains("advisor's limit is 0.00") &&
                          Contains("of its bounding radius in one step"));
  paper_sim<double> edge(busy_packing<double>(2), unit_paper_law<double>());
  REQUIRE_THROWS_WITH(edge.run(0.0051, 4000), Contains("blow-up at step 101") && Contains("mechanical energy grew"));
  paper_sim<double> deep(busy_packing<double>(2), unit_paper_law<double>());
  engine::blow_up_guard_options<double> no_energy;
  no_energy.max_energy_gain = INFINITY;
  deep.set_blow_up_guard(no_energy);
  REQUIRE_THROWS_WITH(deep.run(0.0051, 4000), Contains("blow-up at step 146") && Contains("overlap of bodies"));
  // Switched off, the same run goes on silently (what the guard is for).
  paper_sim<double> off(busy_packing<double>(2), unit_paper_law<double>());
  engine::blow_up_guard_options<double> none;
  none.enabled = false;
  off.set_blow_up_guard(none);
  REQUIRE_NOTHROW(off.run(0.0051, 400));
  engine::blow_up_guard_options<double> bad;
  bad.max_energy_gain = -1;
  REQUIRE_THROWS_WITH(off.set_blow_up_guard(bad), Contains("max_energy_gain = -1"));
  // A non-finite state (injected: the guard would stop a real divergence first) names the body and the step.
  paper_sim<double> nan(busy_packing<double>(2), unit_paper_law<double>());
  nan.run(dt_packing, 3);
  nan.bodies().v[17].x() = std::nan("");
  REQUIRE_THROWS_WITH(nan.step(dt_packing), Contains("body 17 reached a non-finite state at step 4"));
}

TEST_CASE("engine: the blow-up guard stays quiet on stable runs and books dissipation", "[engine]") {
  // Seeds 1, 3, 5 at dt_packing for 9 t_s: every energy window must show a loss (the dampers and friction
  // take). Measured worst gain over seeds 1–5: −0.013 within these 9 t_s (each window loses ≥ 1.3 % of the
  // energy present), −4e-4 within 20 t_s (a packing nearly at rest has little left to lose).
  for (std::uint64_t seed : {1, 3, 5}) {
    paper_sim<double> sim(busy_packing<double>(seed), unit_paper_law<double>());
    double worst = -INFINITY;
    auto const first_window = sim.guard().options().window + 1;
    for (std::uint64_t k = 1; k <= 6000; ++k) {
      sim.step(dt_packing);
      if (k >= first_window) worst = std::max(worst, sim.guard().last_energy_gain());
    }
    CAPTURE(seed, worst);
    CHECK(worst < 0);
  }
}

TEST_CASE("engine: float, double and long double runs agree within their precision", "[engine]") {
  auto run = [](auto zero) {
    using S = decltype(zero);
    auto sc = busy_packing<S>(3);
    polygrain::simulation<contact::paper_law<S>, integrate::gear5<S>> sim(sc, unit_paper_law<S>());
    sim.run(S(dt_packing), 200);
    std::vector<double> x;
    for (std::size_t i = 0; i < sim.size(); ++i) x.push_back(double(sim.bodies().x[i].x()));
    return x;
  };
  auto const f = run(0.0f), d = run(0.0), l = run(0.0L);
  double worst_f = 0, worst_l = 0;
  for (std::size_t i = 0; i < d.size(); ++i) {
    worst_f = std::max(worst_f, std::abs(f[i] - d[i]));
    worst_l = std::max(worst_l, std::abs(l[i] - d[i]));
  }
  CAPTURE(worst_f, worst_l);
  CHECK(worst_f < 1e-4);   // float: ~1e-6 of the 10-cell sample
  CHECK(worst_l < 1e-11);  // long double agrees with double to double's round-off, amplified by the dynamics
}
