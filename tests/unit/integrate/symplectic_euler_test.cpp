// SPDX-License-Identifier: MIT
// Semi-implicit (symplectic) Euler: order 1 with and without damping, bounded energy, stability, fixed bodies.
#include "polygrain/integrate/symplectic_euler.hpp"

#include <cmath>

#include "catch.hpp"
#include "oscillator_driver.hpp"

namespace pi = polygrain::integrate;
using euler = pi::symplectic_euler<>;
using itest::start_kind;

TEST_CASE("symplectic_euler: first order, undamped and damped", "[integrate][euler][convergence]") {
  itest::oscillator osc;
  double const p = itest::observed_order<euler>(osc, 10, 2048, start_kind::plain);
  osc.zeta = 0.3;
  double const p_damped = itest::observed_order<euler>(osc, 10, 2048, start_kind::plain);
  CAPTURE(p, p_damped);
  CHECK(std::abs(p - 1) < 0.3);
  CHECK(std::abs(p_damped - 1) < 0.3);
}

TEST_CASE("symplectic_euler: kick then drift, energy bounded without drift", "[integrate][euler]") {
  // One step by hand: v ← v + dt a(x), then x ← x + dt v_new.
  itest::bodies_t b;
  b.add({1, 0}, 0.5, 2, 0.5, 0);
  itest::driver<euler> one(b);
  auto spring = [](itest::bodies_t& s) {
    s.clear_forces();
    s.f[0] = -s.mass[0] * s.x[0];
    s.tau[0] = -s.inertia[0] * s.theta[0];
  };
  one.start(spring, 0.1);
  one.step(spring, 0.1);
  CHECK(one.bodies.v[0].x() == Approx(-0.1));
  CHECK(one.bodies.x[0].x() == Approx(1 - 0.01));
  CHECK(one.bodies.omega[0] == Approx(-0.05));
  CHECK(one.bodies.theta[0] == Approx(0.5 - 0.005));

  itest::driver<euler> drv(b);
  drv.start(spring, 0.05);
  auto energy = [](itest::bodies_t const& s) {
    return 0.5 * s.mass[0] * (s.v[0].squaredNorm() + s.x[0].squaredNorm()) +
           0.5 * s.inertia[0] * (s.omega[0] * s.omega[0] + s.theta[0] * s.theta[0]);
  };
  double const e0 = energy(drv.bodies);
  double first = 0, second = 0;
  for (int k = 0; k < 20000; ++k) {
    drv.step(spring, 0.05);
    double& m = k < 10000 ? first : second;
    m = std::max(m, std::abs(energy(drv.bodies) - e0) / e0);
  }
  CAPTURE(first, second);
  CHECK(second < 0.03);  // |ΔE|/E ≈ ω dt / 2: an oscillation, not a drift
  CHECK(second < 1.1 * first);
}

TEST_CASE("symplectic_euler: stability limits", "[integrate][euler][stability]") {
  CHECK(itest::stability_limit<euler>(0, false, 2000) == Approx(2).epsilon(0.015));  // ω dt < 2
  CHECK(itest::stability_limit<euler>(0, true, 2000) == Approx(2).epsilon(0.01));    // γ dt < 2
}

TEST_CASE("symplectic_euler: fixed bodies keep their prescribed motion", "[integrate][euler]") {
  auto const s = itest::run_fixed_bodies_under_bogus_forces<euler>();
  CHECK((s.x[0].x() == 1 && s.x[0].y() == 2 && s.theta[0] == 0.5 && s.v[0].isZero(0) && s.omega[0] == 0));
  CHECK((s.v[1].x() == 0.25 && s.v[1].y() == -0.5 && s.x[1].x() == 2.5 && s.x[1].y() == -5 && s.theta[1] == 1.25));
}
