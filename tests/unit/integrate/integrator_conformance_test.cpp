// SPDX-License-Identifier: MIT
// The integrator conformance kit: every library integrator passes it, and deliberately broken integrators are
// rejected by the check that targets their defect; each test names the complete set of failing checks, so a
// check that starts or stops firing where it should not shows up. Also the generic report type shared by all
// kits.
#include "polygrain/testing/integrator_conformance.hpp"

#include <cmath>
#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "catch.hpp"
#include "polygrain/integrate/gear.hpp"
#include "polygrain/integrate/symplectic_euler.hpp"
#include "polygrain/integrate/velocity_verlet.hpp"
#include "polygrain/testing/report.hpp"

namespace pi = polygrain::integrate;
namespace pt = polygrain::testing;
using P = pi::force_dependence;
using bodies_t = polygrain::body_store<double>;

namespace {

std::set<std::string> failing(pt::report const& r) {
  std::set<std::string> names;
  for (auto const& e : r.entries())
    if (!e.passed) names.insert(e.name);
  return names;
}
using names = std::set<std::string>;

// --- broken integrators -------------------------------------------------------------------------------------

/// Semi-implicit Euler that claims second order.
struct claims_second_order : pi::symplectic_euler<double> {
  static constexpr int order = 2;
};

/// Treats a zero inverse mass as "unit mass": walls get pushed around by contact forces.
struct moves_fixed_bodies : pi::symplectic_euler<double> {
  void predict(bodies_t& b, std::vector<per_body_type>&, double dt) const {
    for (std::size_t i = 0; i < b.size(); ++i) {
      double const im = b.inv_mass[i] != 0 ? b.inv_mass[i] : 1, ii = b.inv_inertia[i] != 0 ? b.inv_inertia[i] : 1;
      b.v[i] += dt * im * b.f[i];
      b.omega[i] += dt * ii * b.tau[i];
      b.x[i] += dt * b.v[i];
      b.theta[i] += dt * b.omega[i];
    }
  }
};

/// Forgets the angular degree of freedom.
struct ignores_rotation : pi::symplectic_euler<double> {
  void predict(bodies_t& b, std::vector<per_body_type>&, double dt) const {
    for (std::size_t i = 0; i < b.size(); ++i) {
      b.v[i] += dt * b.inv_mass[i] * b.f[i];
      b.x[i] += dt * b.v[i];
    }
  }
};

/// Explicit (forward) Euler, energy-increasing, but someone flagged it symplectic.
struct explicit_euler : pi::symplectic_euler<double> {
  void predict(bodies_t& b, std::vector<per_body_type>&, double dt) const {
    for (std::size_t i = 0; i < b.size(); ++i) {
      b.x[i] += dt * b.v[i];
      b.theta[i] += dt * b.omega[i];
      b.v[i] += dt * b.inv_mass[i] * b.f[i];
      b.omega[i] += dt * b.inv_inertia[i] * b.tau[i];
    }
  }
};

/// Velocity Verlet that perturbs the state from a hidden global generator: runs are not reproducible.
struct nondeterministic : pi::velocity_verlet<double> {
  void correct(bodies_t& b, std::vector<per_body_type>& aux, double dt) const {
    static std::uint32_t state = 1;
    state = state * 1664525u + 1013904223u;  // period 2^32: never in step with the kit's runs
    pi::velocity_verlet<double>::correct(b, aux, dt);
    if (!b.v.empty()) b.v[0].x() += 1e-16 * double(state >> 28);
  }
};

/// Gear that does not rescale its scaled derivatives when dt changes.
struct gear_without_rescaling : pi::gear5<double> {
  void predict(bodies_t& b, std::vector<per_body_type>& aux, double dt) const {
    for (auto& a : aux) a.h = dt;  // pretend the r_k were scaled with the new dt
    pi::gear5<double>::predict(b, aux, dt);
  }
};

}  // namespace

TEST_CASE("integrator kit: the library's integrators conform", "[integrate][conformance]") {
  pt::integrator_options symplectic;
  symplectic.symplectic = true;
  pt::integrator_options damped;
  damped.zeta = 0.3;
  auto const r_euler = pt::check_integrator(pi::symplectic_euler<>{}, symplectic);
  auto const r_vv = pt::check_integrator(pi::velocity_verlet<>{}, symplectic);
  auto const r_vvp = pt::check_integrator(pi::velocity_verlet<double, P::positions_and_velocities>{}, damped);
  auto const r_euler_damped = pt::check_integrator(pi::symplectic_euler<>{}, damped);
  auto const r_g3 = pt::check_integrator(pi::gear<3, double, P::positions>{});
  auto const r_g4 = pt::check_integrator(pi::gear<4>{}, damped);
  auto const r_g5 = pt::check_integrator(pi::gear5<>{});
  auto const r_g5d = pt::check_integrator(pi::gear5<>{}, damped);
  auto const r_g6 = pt::check_integrator(pi::gear<6>{});
  auto const r_g3v = pt::check_integrator(pi::gear<3>{});
  auto const r_g6p = pt::check_integrator(pi::gear<6, double, P::positions>{});
  for (auto const* r : {&r_euler, &r_vv, &r_vvp, &r_euler_damped, &r_g3, &r_g4, &r_g5, &r_g5d, &r_g6, &r_g3v, &r_g6p}) {
    INFO(r->summary());
    CHECK(*r);
    CHECK(r->size() == 6);
    CHECK_THAT(r->find("models_concept")->message, Catch::Matchers::Contains("is_integrator_v<I> = 1"));
    // The energy error is resolved above round-off for every library integrator in double, so its order is
    // checked, not skipped.
    CHECK_THAT(r->find("energy_drift")->message, Catch::Matchers::Contains("order "));
  }
}

TEST_CASE("integrator kit: the textbook velocity Verlet is first order under damping", "[integrate][conformance]") {
  pt::integrator_options damped;
  damped.zeta = 0.3;
  auto const r = pt::check_integrator(pi::velocity_verlet<>{}, damped);
  INFO(r.summary());
  CHECK_FALSE(r);
  CHECK(failing(r) == names{"convergence_order"});  // the energy run is undamped: second order there
}

TEST_CASE("integrator kit: float models pass with options suited to single precision", "[integrate][conformance]") {
  pt::integrator_options opt;
  opt.coarsest_steps = 32;
  opt.refinements = 3;
  opt.roundoff_factor = 30;
  opt.symplectic = true;
  auto const r_vv = pt::check_integrator(pi::velocity_verlet<float>{}, opt);
  auto const r_se = pt::check_integrator(pi::symplectic_euler<float>{}, opt);
  INFO(r_vv.summary() << r_se.summary());
  CHECK(r_vv);
  CHECK(r_se);
  // Gear's high order cannot be resolved above float round-off, but everything else holds.
  opt.symplectic = false;
  auto const r_g = pt::check_integrator(pi::gear5<float>{}, opt);
  INFO(r_g.summary());
  CHECK(failing(r_g) == names{"convergence_order"});
  CHECK_THAT(r_g.find("energy_drift")->message, Catch::Matchers::Contains("at round-off"));
}

TEST_CASE("integrator kit: rejects broken integrators with the check that targets the defect",
          "[integrate][conformance]") {
  pt::integrator_options opt;
  opt.symplectic = true;
  SECTION("a first-order method claiming order 2") {
    auto const r = pt::check_integrator(claims_second_order{}, opt);
    INFO(r.summary());
    CHECK_FALSE(r);
    // Its energy error, too, only halves with dt (order 1.00, declared 2).
    CHECK(failing(r) == names{"convergence_order", "energy_drift"});
    CHECK_THAT(r.find("convergence_order")->message, Catch::Matchers::Contains("declared 2"));
    CHECK_THAT(r.find("energy_drift")->message, Catch::Matchers::Contains("TOO LOW"));
  }
  SECTION("a method that moves fixed bodies") {
    auto const r = pt::check_integrator(moves_fixed_bodies{}, opt);
    INFO(r.summary());
    CHECK(failing(r) == names{"fixed_bodies"});
  }
  SECTION("a method that ignores rotation") {
    auto const r = pt::check_integrator(ignores_rotation{}, opt);
    INFO(r.summary());
    // The prescribed spin of the fixed body is lost too.
    CHECK(failing(r) == names{"convergence_order", "fixed_bodies"});
    CHECK_THAT(r.find("convergence_order")->message, Catch::Matchers::Contains("theta"));
  }
  SECTION("explicit Euler flagged symplectic") {
    auto const r = pt::check_integrator(explicit_euler{}, opt);
    INFO(r.summary());
    CHECK(failing(r) == names{"energy_drift"});
  }
  SECTION("explicit Euler, not flagged symplectic: its energy still explodes") {
    // The energy check applies to every integrator: explicit Euler is first order over the short convergence
    // runs, but its energy grows by a factor 1 + (ω dt)² per step (3.6e10 over the energy run).
    auto const r = pt::check_integrator(explicit_euler{});
    INFO(r.summary());
    CHECK(failing(r) == names{"energy_drift"});
    CHECK_THAT(r.find("energy_drift")->message, Catch::Matchers::Contains("EXCEEDED"));
  }
  SECTION("a non-deterministic method") {
    auto const r = pt::check_integrator(nondeterministic{}, opt);
    INFO(r.summary());
    CHECK(failing(r) == names{"determinism"});
  }
  SECTION("Gear that forgets to rescale on a change of dt") {
    auto const r = pt::check_integrator(gear_without_rescaling{});
    INFO(r.summary());
    CHECK(failing(r) == names{"variable_step", "convergence_order"});  // the geometric start changes dt, too
  }
}

TEST_CASE("integrator kit: rejects options it cannot honour", "[integrate][conformance]") {
  pt::integrator_options opt;
  opt.zeta = 1.5;
  REQUIRE_THROWS_WITH(pt::check_integrator(pi::gear5<>{}, opt), Catch::Matchers::Contains("zeta = 1.5"));
  opt = {};
  opt.coarsest_steps = 2;
  REQUIRE_THROWS_AS(pt::check_integrator(pi::gear5<>{}, opt), polygrain::invalid_argument);
}

TEST_CASE("report: a generic list of named checks", "[integrate][conformance][report]") {
  pt::report r("widget");
  CHECK(r);  // empty passes
  r.add("first", true, "measured 1.0");
  r.add_skipped("second", "not applicable");
  CHECK(r);
  CHECK(r.failures() == 0);
  r.add("third", false, "measured 3.0, expected 2.0");
  CHECK_FALSE(r);
  CHECK_FALSE(r.passed());
  CHECK(r.failures() == 1);
  CHECK(r.size() == 3);
  REQUIRE(r.find("second") != nullptr);
  CHECK(r.find("second")->passed);
  CHECK(r.find("missing") == nullptr);
  std::string const s = r.summary();
  CHECK_THAT(s, Catch::Matchers::Contains("widget: 2/3 checks passed"));
  CHECK_THAT(s, Catch::Matchers::Contains("PASS first: measured 1.0"));
  CHECK_THAT(s, Catch::Matchers::Contains("PASS second: skipped: not applicable"));
  CHECK_THAT(s, Catch::Matchers::Contains("FAIL third: measured 3.0, expected 2.0"));
  CHECK(r.entries().front().name == "first");
}
