// SPDX-License-Identifier: MIT
// Velocity Verlet: order 2, the order-1 penalty of the half-step velocity under damping and its fix,
// time reversibility, bounded energy, the stability limit ω·dt < 2, fixed bodies.
#include "polygrain/integrate/velocity_verlet.hpp"

#include <cmath>

#include "catch.hpp"
#include "oscillator_driver.hpp"

namespace pi = polygrain::integrate;
using P = pi::force_dependence;
using itest::start_kind;
using textbook = pi::velocity_verlet<>;
using predicted = pi::velocity_verlet<double, P::positions_and_velocities>;

TEST_CASE("velocity_verlet: second order on the harmonic oscillator", "[integrate][verlet][convergence]") {
  itest::oscillator osc;
  double const p = itest::observed_order<textbook>(osc, 10, 1024, start_kind::plain);
  double const p_pred = itest::observed_order<predicted>(osc, 10, 1024, start_kind::plain);
  CAPTURE(p, p_pred);
  CHECK(std::abs(p - 2) < 0.3);
  CHECK(std::abs(p_pred - 2) < 0.3);
}

// The engine evaluates forces after predict, when the textbook scheme holds v(t + dt/2) in the store: a damping
// force −γ m v lags half a step, the damping part becomes explicit Euler, and the global order drops to 1
// (error ∝ ζ ω dt). velocity_verlet<S, positions_and_velocities> hands the force stage v(t) + dt·a(t) instead
// and keeps order 2.
TEST_CASE("velocity_verlet: damping costs the textbook scheme one order; the predicted velocity restores it",
          "[integrate][verlet][convergence]") {
  itest::oscillator osc;
  osc.zeta = 0.3;
  double const p = itest::observed_order<textbook>(osc, 10, 1024, start_kind::plain);
  double const p_pred = itest::observed_order<predicted>(osc, 10, 1024, start_kind::plain);
  CAPTURE(p, p_pred);
  CHECK(std::abs(p - 1) < 0.3);
  CHECK(std::abs(p_pred - 2) < 0.3);
  CHECK(itest::final_error<predicted>(osc, 10, 1024, start_kind::plain) <
        0.05 * itest::final_error<textbook>(osc, 10, 1024, start_kind::plain));
}

TEST_CASE("velocity_verlet: both variants give the same trajectory for position-only forces", "[integrate][verlet]") {
  itest::oscillator osc;
  itest::driver<textbook> a(osc.make());
  itest::driver<predicted> b(osc.make());
  auto force = [&](itest::bodies_t& s) { osc.forces(s); };
  a.start(force, 0.1);
  b.start(force, 0.1);
  for (int k = 0; k < 300; ++k) {
    a.step(force, 0.1);
    b.step(force, 0.1);
  }
  CHECK(a.bodies.x[0] == b.bodies.x[0]);
  CHECK(a.bodies.v[0] == b.bodies.v[0]);
  CHECK(a.bodies.theta[0] == b.bodies.theta[0]);
  CHECK(a.bodies.omega[0] == b.bodies.omega[0]);
}

TEST_CASE("velocity_verlet: time reversible and energy-bounded", "[integrate][verlet]") {
  itest::oscillator osc;
  itest::driver<textbook> drv(osc.make());
  auto force = [&](itest::bodies_t& s) { osc.forces(s); };
  auto const start = drv.bodies;
  drv.start(force, 0.05);
  auto energy = [&](itest::bodies_t const& b) {
    double e = 0.5 * b.mass[0] * b.v[0].squaredNorm() + 0.5 * b.inertia[0] * b.omega[0] * b.omega[0];
    e += 0.5 * b.mass[0] * (b.x[0].x() * b.x[0].x() + 2.25 * b.x[0].y() * b.x[0].y());
    return e + 0.5 * b.inertia[0] * 0.49 * b.theta[0] * b.theta[0];
  };
  double const e0 = energy(drv.bodies);
  double first = 0, second = 0;
  for (int k = 0; k < 20000; ++k) {
    drv.step(force, 0.05);
    (k < 10000 ? first : second) = std::max(k < 10000 ? first : second, std::abs(energy(drv.bodies) - e0) / e0);
  }
  CAPTURE(first, second);
  CHECK(second < 2e-3);         // |ΔE|/E ≈ (ω dt)²/8 at most
  CHECK(second < 1.1 * first);  // no secular drift
  // Reverse the velocities and step back: the start comes back to round-off.
  drv.bodies.v[0] = -drv.bodies.v[0];
  drv.bodies.omega[0] = -drv.bodies.omega[0];
  for (int k = 0; k < 20000; ++k) drv.step(force, 0.05);
  CHECK(drv.bodies.x[0].x() == Approx(start.x[0].x()).margin(1e-9));
  CHECK(drv.bodies.x[0].y() == Approx(start.x[0].y()).margin(1e-9));
  CHECK(drv.bodies.theta[0] == Approx(start.theta[0]).margin(1e-9));
  CHECK(-drv.bodies.v[0].x() == Approx(start.v[0].x()).margin(1e-9));
}

TEST_CASE("velocity_verlet: stability limits", "[integrate][verlet][stability]") {
  // Undamped: ω dt < 2 exactly (the amplitude stays bounded; 10x is reached at 1.99). Pure drag: γ dt < 2 for
  // the textbook scheme, γ dt < 1 when the force sees the predicted full-step velocity.
  CHECK(itest::stability_limit<textbook>(0, false, 2000) == Approx(2).epsilon(0.01));
  CHECK(itest::stability_limit<textbook>(0, true, 2000) == Approx(2).epsilon(0.01));
  CHECK(itest::stability_limit<predicted>(0, true, 2000) == Approx(1).epsilon(0.01));
  CHECK(itest::stability_limit<textbook>(5, false, 2000) == Approx(0.198).epsilon(0.02));
}

TEST_CASE("velocity_verlet: fixed bodies keep their prescribed motion", "[integrate][verlet]") {
  auto const s = itest::run_fixed_bodies_under_bogus_forces<predicted>();
  CHECK((s.x[0].x() == 1 && s.x[0].y() == 2 && s.theta[0] == 0.5 && s.v[0].isZero(0) && s.omega[0] == 0));
  CHECK((s.v[1].x() == 0.25 && s.v[1].y() == -0.5 && s.omega[1] == 0.125));
  CHECK((s.x[1].x() == 2.5 && s.x[1].y() == -5 && s.theta[1] == 1.25));  // exact in binary
}
