// SPDX-License-Identifier: MIT
// The energy ledger: closure to integrator accuracy where the area law is conservative (aligned squares), the
// measured imbalance of a damped, frictional Voronoi packing and its shrinking with dt, boundary and gravity work.
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "catch.hpp"
#include "support/two_squares.hpp"
#include "polygrain/contact/paper_law.hpp"
#include "polygrain/engine/energy_ledger.hpp"
#include "polygrain/engine/simulation.hpp"
#include "polygrain/geometry/sample.hpp"
#include "polygrain/geometry/voronoi_tessellation.hpp"
#include "polygrain/integrate/gear.hpp"

using polygrain::vec2;
namespace contact = polygrain::contact;
namespace engine = polygrain::engine;
namespace geometry = polygrain::geometry;
namespace integrate = polygrain::integrate;
using Catch::Matchers::Contains;

namespace {

using sim_type = polygrain::simulation<contact::paper_law<double>, integrate::gear5<double>>;

struct ledger_run {
  double imbalance;      // at the end
  double max_imbalance;  // largest |imbalance| over the run
  double relative;       // |imbalance| / reference energy, at the end
  double reference;
  double viscous, friction;
  double integration, normal_law, tangential;  // the residuals at the end
};

template <class Setup>
ledger_run run_with_ledger(sim_type sim, double dt, double duration, Setup setup) {
  engine::energy_ledger<double> ledger(engine::rates_of(sim.law()));
  setup(sim, ledger);
  auto const steps = std::size_t(std::llround(duration / dt));
  ledger_run out{};
  for (std::size_t k = 0; k < steps; ++k) {
    sim.step(dt);
    ledger.observe(sim, dt);
    out.max_imbalance = std::max(out.max_imbalance, std::abs(ledger.imbalance()));
  }
  out.imbalance = ledger.imbalance();
  out.relative = ledger.relative_imbalance();
  out.reference = ledger.reference_energy();
  out.viscous = ledger.viscous_dissipation();
  out.friction = ledger.frictional_dissipation();
  out.integration = ledger.integration_residual();
  out.normal_law = ledger.normal_law_residual();
  out.tangential = ledger.tangential_residual();
  return out;
}

void print(char const* what, double dt, ledger_run const& r) {
  std::printf("energy ledger %s: dt = %.4g  imbalance = %.3e  max|imbalance| = %.3e  relative = %.3e  (reference "
              "%.4g, D_visc %.4g, D_fric %.4g; residuals: integration %.3e, normal law %.3e, tangential %.3e)\n",
              what, dt, r.imbalance, r.max_imbalance, r.relative, r.reference, r.viscous, r.friction, r.integration,
              r.normal_law, r.tangential);
}

// Head-on collision of two aligned unit squares (masses 1, m_eff = 1/2, kn = 1: ω0 = √2), relative speed 0.2.
// The gap closes at t = gap/0.2; with gap = 0.016 that is t = 0.08, a step boundary for every dt used below.
ledger_run square_collision(double dt, double gamma_n, double gap, double duration) {
  auto law = contact::make_paper_law(1.0, 0.33, 0.25, gamma_n, 0.0, 1e-9);
  sim_type sim(polygrain_test::two_squares(gap, 0.0), law);
  sim.bodies().v[0] = vec2<double>(0.1, 0);
  sim.bodies().v[1] = vec2<double>(-0.1, 0);
  return run_with_ledger(sim, dt, duration, [](sim_type&, engine::energy_ledger<double>&) {});
}

// A 10 × 10 Voronoi sample shrunk by 0.5 % towards its centre (it starts compressed) with random velocities.
engine::scene<double> compressed_packing(std::uint64_t seed) {
  auto const t = geometry::voronoi_tessellation<double>(10, 10, 1.0, seed);
  auto sc = engine::make_scene(geometry::build_sample(t).polygons, 1.0);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  vec2<double> const centre(5, 5);
  for (std::size_t i = 0; i < sc.bodies.size(); ++i) {
    sc.bodies.x[i] = centre + 0.995 * (sc.bodies.x[i] - centre);
    sc.bodies.v[i] = vec2<double>(u(rng), u(rng)) * 0.05;
    sc.bodies.omega[i] = u(rng) * 0.05;
  }
  return sc;
}

// The paper's law in t_s = 1 units: kn = 1 and mean mass 1 (ℓ = 1, ρ = 1), ζ = 0.33, μ = 0.25, γn = 10, γt = 2.
ledger_run packing(double dt, double duration) {
  sim_type sim(compressed_packing(11), contact::make_paper_law(1.0, 0.33, 0.25, 10.0, 2.0, 1e-9));
  return run_with_ledger(sim, dt, duration, [](sim_type&, engine::energy_ledger<double>&) {});
}

}  // namespace

TEST_CASE("energy_ledger: closes on aligned squares, where the area law is a linear spring", "[engine][energy]") {
  // A plainly started gear5 is second order (docs/integrators.md); the contact starts on a step boundary, so
  // nothing else limits the order. Measured: imbalance ×1/4.00 per halving of dt, with and without damping.
  double const dts[] = {0.04, 0.02, 0.01, 0.005};
  for (double gamma_n : {0.0, 0.5}) {
    CAPTURE(gamma_n);
    std::vector<ledger_run> runs;
    for (double dt : dts) {
      runs.push_back(square_collision(dt, gamma_n, 0.016, 1.2));
      print(gamma_n > 0 ? "squares, gamma_n = 0.5, t = 1.2" : "squares, undamped, t = 1.2", dt, runs.back());
    }
    for (std::size_t k = 1; k < runs.size(); ++k) {
      double const order = std::log2(std::abs(runs[k - 1].imbalance / runs[k].imbalance));
      CAPTURE(k, order);
      CHECK(order > 1.8);
      CHECK(order < 2.2);
    }
    CHECK(runs[2].relative < 1e-4);  // dt = 0.01 = 0.014/ω0: measured 3.3e-5 (undamped), 3.8e-5 (damped)
  }
  // Through the whole collision (contact ends between steps, where the dashpot force jumps): the booked viscous
  // loss is the analytic restitution loss E0·(1 − e²), e = exp(−ζπ/√(1 − ζ²)), ζ = γn/(2ω0).
  auto const full = square_collision(0.005, 0.5, 0.01, 3.0);
  print("squares, gamma_n = 0.5, whole collision", 0.005, full);
  double const zeta = 0.5 / (2 * std::sqrt(2.0)), e = std::exp(-zeta * M_PI / std::sqrt(1 - zeta * zeta));
  CHECK(full.viscous == Approx(0.01 * (1 - e * e)).epsilon(2e-3));
  CHECK(full.relative < 1e-4);
}

TEST_CASE("energy_ledger: measured imbalance of a damped frictional Voronoi packing", "[engine][energy]") {
  // 100 polygons, ~256 contacts, 1.2 t_s. Measured (relative imbalance): 6.8e-4 at dt = 0.004, 9.0e-4 at 0.002,
  // 1.3e-3 at 0.001: the imbalance does not vanish with dt, because it is dominated by the normal law's
  // non-conservative work (−3.5e-5, the same at every dt), while the integration residual shrinks as dt² and
  // the tangential one as dt (docs/energy.md). Gear5 at dt = 0.004 is at its stability edge here: longer runs
  // (or seed 7 after t ≈ 0.25) go unstable, which the ledger shows as a relative imbalance of order 1.
  auto const coarse = packing(0.004, 1.2), fine = packing(0.002, 1.2);
  print("packing", 0.004, coarse);
  print("packing", 0.002, fine);
  for (auto const* r : {&coarse, &fine}) {
    CHECK(r->relative < 3e-3);
    CHECK(r->viscous > 0.5 * r->reference);  // the run really dissipates its energy
    CHECK(r->friction > 0);                  // and some contacts slide
  }
  // Each residual behaves as its source predicts.
  CHECK(std::abs(coarse.integration / fine.integration) > 2.8);  // ~dt²: measured ×3.7
  CHECK(std::abs(coarse.tangential / fine.tangential) > 1.5);    // ~dt: measured ×1.95
  CHECK(fine.normal_law < 0);
  CHECK(coarse.normal_law == Approx(fine.normal_law).epsilon(0.05));  // converged in dt: measured 1 %
}

TEST_CASE("energy_ledger: boundary work of a prescribed body and the work of gravity", "[engine][energy]") {
  SECTION("a prescribed square pushes a free one") {
    auto sc = polygrain_test::two_squares(0.01, 0.0);
    auto& b = sc.bodies;
    b.mass[0] = b.inertia[0] = b.inv_mass[0] = b.inv_inertia[0] = 0;
    b.v[0] = vec2<double>(0.1, 0);
    sim_type sim(sc, contact::make_paper_law(1.0, 0.33, 0.25, 0.5, 0.0, 1e-9));
    engine::energy_ledger<double> ledger(engine::rates_of(sim.law()));
    for (int k = 0; k < 300; ++k) {
      sim.step(0.01);
      ledger.observe(sim, 0.01);
    }
    // The driver moves at constant speed, so its work is its speed times the impulse it gave: 0.1·p.
    double const p = sim.bodies().mass[1] * sim.bodies().v[1].x();
    CAPTURE(ledger.boundary_work(), ledger.imbalance());
    CHECK(ledger.boundary_work() > 0);
    CHECK(ledger.boundary_work() == Approx(0.1 * p).epsilon(1e-3));
    CHECK(std::abs(ledger.imbalance()) < 1e-4 * ledger.boundary_work());
  }
  SECTION("a square falls onto a fixed one") {
    std::vector<geometry::polygon<double>> p;
    p.emplace_back(std::vector<vec2<double>>{{0, 0}, {1, 0}, {1, 1}, {0, 1}});
    p.emplace_back(std::vector<vec2<double>>{{0, 1.05}, {1, 1.05}, {1, 2.05}, {0, 2.05}});
    auto sc = engine::make_scene(std::move(p), 1.0);
    auto& b = sc.bodies;
    b.mass[0] = b.inertia[0] = b.inv_mass[0] = b.inv_inertia[0] = 0;
    sim_type sim(sc, contact::make_paper_law(1.0, 0.33, 0.25, 0.5, 0.0, 1e-9));
    vec2<double> const g(0, -0.1);
    sim.set_gravity(g);
    engine::energy_ledger<double> ledger(engine::rates_of(sim.law()));  // reads sim.gravity() itself
    double const y0 = sim.bodies().x[1].y();
    for (int k = 0; k < 800; ++k) {
      sim.step(0.01);
      ledger.observe(sim, 0.01);
      if (k == 0) REQUIRE_THROWS_WITH(ledger.set_gravity(g), Contains("before the first observation"));
      if (k == 0) CHECK(ledger.gravity_work() == 0);  // the reference state
    }
    CAPTURE(ledger.gravity_work(), ledger.viscous_dissipation(), ledger.imbalance());
    REQUIRE(sim.bodies().x[1].y() < 1.0 + 0.5);  // it landed
    CHECK(ledger.gravity_work() > 0);
    CHECK(ledger.viscous_dissipation() > 0.5 * ledger.gravity_work());
    CHECK(std::abs(ledger.gravity_work() - 0.1 * (y0 - sim.bodies().x[1].y())) < 0.1 * 0.01 * 0.01);
    CHECK(ledger.relative_imbalance() < 1e-4);
  }
}

TEST_CASE("energy_ledger: the tangential energy it books is the contact table's history", "[engine][energy]") {
  sim_type sim(compressed_packing(11), contact::make_paper_law(1.0, 0.33, 0.25, 10.0, 2.0, 1e-9));
  engine::energy_ledger<double> ledger(engine::rates_of(sim.law()));
  sim.run(0.002, 50);
  ledger.observe(sim, 0.002);
  double const kt = sim.law().part<1>().kt();
  double from_table = 0;
  REQUIRE(sim.contact_table().size() == sim.contacts().size());
  for (std::size_t c = 0; c < sim.contact_table().size(); ++c) {
    double const xi = contact::paper_law<double>::part_history<1>(sim.contact_table().history(c)).xi_t;
    from_table += 0.5 * kt * xi * xi;
  }
  CHECK(from_table > 0);
  CHECK(ledger.elastic_tangential() == Approx(from_table).epsilon(1e-12));
}

TEST_CASE("energy_ledger: misuse is reported", "[engine][energy]") {
  REQUIRE_THROWS_WITH(engine::energy_ledger<double>(engine::contact_rates<double>{0.0, 1.0, 0.0, 0.0}),
                      Contains("kn must be finite and > 0, got 0"));
  REQUIRE_THROWS_WITH(engine::energy_ledger<double>(engine::contact_rates<double>{1.0, -1.0, 0.0, 0.0}),
                      Contains("kt must be finite and >= 0, got -1"));
  sim_type sim(polygrain_test::two_squares(0.01, 0.0), contact::make_paper_law(1.0, 0.33, 0.25, 0.5, 0.0, 1e-9));
  engine::energy_ledger<double> ledger(engine::rates_of(sim.law()));
  sim.step(0.01);
  ledger.observe(sim, 0.01);
  REQUIRE_THROWS_WITH(ledger.observe(sim, 0.0), Contains("dt must be finite and > 0, got 0"));
  sim.run(0.01, 2);
  REQUIRE_THROWS_WITH(ledger.observe(sim, 0.01), Contains("the last one was after step 1, this one after step 3"));
  ledger.reset();
  ledger.observe(sim, 0.01);  // a reset ledger starts over
  CHECK(ledger.observations() == 1);
  CHECK(ledger.imbalance() == 0);
}

TEST_CASE("energy_ledger: after reset() the simulation's gravity is booked once, like a fresh ledger's",
          "[engine][energy]") {
  // reset() used to keep the field with sim.gravity() already added, and add it again at the next observation.
  sim_type sim(polygrain_test::two_squares(0.01, 0.0), contact::make_paper_law(1.0, 0.33, 0.25, 0.5, 0.0, 1e-9));
  sim.set_gravity({0.0, -0.1});
  engine::energy_ledger<double> reset_one(engine::rates_of(sim.law()));
  reset_one.set_gravity({0.02, 0.0});  // a field the simulation does not know, kept across the reset
  sim.step(0.01);
  reset_one.observe(sim, 0.01);
  sim.step(0.01);
  reset_one.observe(sim, 0.01);
  reset_one.reset();
  engine::energy_ledger<double> fresh(engine::rates_of(sim.law()));
  fresh.set_gravity({0.02, 0.0});
  sim.step(0.01);
  reset_one.observe(sim, 0.01);
  fresh.observe(sim, 0.01);
  for (int k = 0; k < 50; ++k) {
    sim.step(0.01);
    reset_one.observe(sim, 0.01);
    fresh.observe(sim, 0.01);
  }
  CHECK(fresh.gravity_work() != 0);
  CHECK(reset_one.gravity_work() == fresh.gravity_work());
  CHECK(reset_one.imbalance() == fresh.imbalance());
}
