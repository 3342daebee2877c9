// SPDX-License-Identifier: MIT
// Gear predictor–corrector, orders Q = 3…6, both corrector tables: coefficients, convergence orders on the
// harmonic and the damped oscillator, the startup limitation, rotation and independence of x/y/θ, fixed bodies,
// change of dt, and the stability limits quoted in docs/integrators.md.
#include "polygrain/integrate/gear.hpp"

#include <array>
#include <cmath>
#include <type_traits>
#include <vector>

#include "catch.hpp"
#include "oscillator_driver.hpp"

namespace pi = polygrain::integrate;
using P = pi::force_dependence;
using itest::start_kind;

TEST_CASE("gear: the paper's corrector tables", "[integrate][gear]") {
  // Velocity-dependent forces (damping, the paper's case) and position-only forces differ only in c0.
  std::array<double, 6> const velocity = {3.0 / 16, 251.0 / 360, 1, 11.0 / 18, 1.0 / 6, 1.0 / 60};
  std::array<double, 6> const position = {3.0 / 20, 251.0 / 360, 1, 11.0 / 18, 1.0 / 6, 1.0 / 60};
  CHECK(pi::gear5<>::corrector == velocity);
  CHECK(pi::gear<5, double, P::positions>::corrector == position);
  CHECK(pi::gear<4>::corrector[0] == 19.0 / 90);
  CHECK(pi::gear<4, double, P::positions>::corrector[0] == 19.0 / 120);
  CHECK(pi::gear<3>::corrector[0] == 1.0 / 4);
  CHECK(pi::gear<6, double, P::positions>::corrector[0] == 863.0 / 6048);
  CHECK(pi::gear<6>::corrector[0] == 863.0 / 5040);
}

namespace {
// One step of Gear on a force-free degree of freedom whose history is wrong is r ← A r with
// A = (1 − c e₂ᵀ)·Pascal. Gear's choice of c3…cQ makes A nilpotent on the higher derivatives: a perturbation
// of r2…rQ must vanish from r2…rQ after Q − 1 steps (it is left as a bounded offset of x and v). A wrong c_k
// for k ≥ 3 breaks this, so this checks those entries independently of any recalled table.
template <int Q, P D>
void check_higher_derivatives_die_out() {
  using G = pi::gear<Q, double, D>;
  for (int k = 2; k <= Q; ++k) {
    std::array<double, Q + 1> r{};
    r[k] = 1;
    for (int step = 0; step < Q - 1; ++step) {
      std::array<double, Q + 1> p{};
      for (int i = 0; i <= Q; ++i)
        for (int j = i; j <= Q; ++j) {
          double b = 1;  // C(j, i)
          for (int m = 1; m <= i; ++m) b = b * double(j - i + m) / m;
          p[i] += b * r[j];
        }
      double const delta = 0 - p[2];  // a = 0
      for (int i = 0; i <= Q; ++i) r[i] = p[i] + G::corrector[i] * delta;
    }
    CAPTURE(Q, k);
    for (int i = 2; i <= Q; ++i) CHECK(std::abs(r[i]) < 1e-12);
  }
}
}  // namespace

TEST_CASE("gear: an error in the higher derivatives dies out within Q − 1 steps", "[integrate][gear]") {
  check_higher_derivatives_die_out<3, P::positions>();
  check_higher_derivatives_die_out<4, P::positions>();
  check_higher_derivatives_die_out<5, P::positions_and_velocities>();
  check_higher_derivatives_die_out<6, P::positions_and_velocities>();
}

// Convergence at fixed final time T = 2 (ω = 1, 1.5, 0.7 on x, y, θ), error ratio when dt halves, with the
// geometric start that gives the r_k consistent values. Observed p: Q for both tables, with and without damping
// (e.g. Q = 5: 5.2 undamped / 5.0 damped; Q = 6: 6.1 / 6.05). Gear's global order is Q, one less than the
// per-step amplification order Q + 1 of the position-only table on position-only forces: the corrector leaves a
// non-accumulating O(dt^Q) error in x and v that dominates at fixed time (the accumulating phase error is
// t·dt^(Q+1) for the position-only table and t·dt^Q for the velocity-dependent one; over long runs
// (T = 10 here) the position-only table therefore shows p ≈ Q + 0.3 before reaching Q).
// n is chosen per Q to sit between the pre-asymptotic regime and round-off.
template <int Q>
using q_ = std::integral_constant<int, Q>;  // TEMPLATE_TEST_CASE takes types

template <int Q, P D>
double gear_order(double zeta, long n) {
  itest::oscillator osc;
  osc.zeta = zeta;
  return itest::observed_order<pi::gear<Q, double, D>>(osc, 2.0, n, start_kind::ramped);
}
constexpr long gear_n(int q) { return q == 3 ? 256 : q == 6 ? 64 : 128; }

TEMPLATE_TEST_CASE("gear: converges with order Q on the harmonic oscillator", "[integrate][gear][convergence]", q_<3>,
                   q_<4>, q_<5>, q_<6>) {
  constexpr int Q = TestType::value;
  double const p_pos = gear_order<Q, P::positions>(0, gear_n(Q));
  double const p_vel = gear_order<Q, P::positions_and_velocities>(0, gear_n(Q));
  CAPTURE(Q, p_pos, p_vel);
  CHECK(std::abs(p_pos - Q) < 0.3);
  CHECK(std::abs(p_vel - Q) < 0.3);
  static_assert(pi::gear<Q>::order == Q && pi::gear<Q, double, P::positions>::order == Q);
}

TEMPLATE_TEST_CASE("gear: converges with order Q on the damped oscillator", "[integrate][gear][convergence]", q_<3>,
                   q_<4>, q_<5>, q_<6>) {
  constexpr int Q = TestType::value;
  double const p_vel = gear_order<Q, P::positions_and_velocities>(0.3, gear_n(Q));  // the table made for damping
  double const p_pos = gear_order<Q, P::positions>(0.3, gear_n(Q));
  CAPTURE(Q, p_vel, p_pos);
  CHECK(std::abs(p_vel - Q) < 0.3);
  CHECK(std::abs(p_pos - Q) < 0.3);
}

// What c0 buys: the position-only table cancels one more term of the phase error for position-only forces, so
// on a long undamped run (t = 100, ω dt ≤ 0.0375) it is 4–13x more accurate than the velocity-dependent table
// (measured: Q = 3: 9.2e-6 vs 1.2e-4; Q = 5: 1.1e-8 vs 8.0e-8). Swapping the two c0 values fails this test.
// (The converse advantage of the velocity-dependent table did not show in any measurement: on damped and on
// strongly overdamped oscillators (ζ = 0.3 … 5) both tables give errors within 10 % and equal stability limits.)
TEMPLATE_TEST_CASE("gear: the position-only table accumulates less phase error on undamped runs",
                   "[integrate][gear][convergence]", q_<3>, q_<4>, q_<5>, q_<6>) {
  constexpr int Q = TestType::value;
  itest::oscillator osc;
  double const e_pos = itest::final_error<pi::gear<Q, double, P::positions>>(osc, 100, 4000, start_kind::ramped);
  double const e_vel = itest::final_error<pi::gear<Q>>(osc, 100, 4000, start_kind::ramped);
  CAPTURE(Q, e_pos, e_vel);
  CHECK(e_pos < e_vel / 3);
}

// The plain start (initialize: r2 = dt²/2·a, r3…rQ = 0) is what an engine does without a ramp. The missing
// jerk r3 = dt³/6·x''' is an O(dt³) error of r3 that the step transfers into an O(dt²) velocity offset
// (the r1 row of the spectral projector has weight 1/2 on r3), which never decays: observed p = 2 for every Q.
// When x'''(0) = 0 (all three oscillators start from rest, position-only forces) the first missing term is r4,
// whose error stays an O(dt⁴) offset of x: p = min(Q, 4).
TEMPLATE_TEST_CASE("gear: the plain start caps the order at 2 (or 4 when starting from rest)",
                   "[integrate][gear][convergence]", q_<3>, q_<4>, q_<5>, q_<6>) {
  constexpr int Q = TestType::value;
  using G = pi::gear<Q>;
  itest::oscillator moving;  // x'''(0) ≠ 0
  double const p_moving = itest::observed_order<G>(moving, 2.0, 200, start_kind::plain);
  itest::oscillator rest;
  rest.dof = {{{1.0, 1.0, 0.0}, {1.5, 0.8, 0.0}, {0.7, 0.5, 0.0}}};
  double const p_rest = itest::observed_order<G>(rest, 2.0, 200, start_kind::plain);
  CAPTURE(Q, p_moving, p_rest);
  CHECK(std::abs(p_moving - 2) < 0.3);
  CHECK(std::abs(p_rest - std::min(Q, 4)) < 0.3);
}

TEST_CASE("gear: x, y and theta are independent degrees of freedom", "[integrate][gear]") {
  // The x trajectory is bitwise the same whether y and θ move or not; a body at rest stays exactly at rest.
  itest::oscillator all, x_only;
  x_only.dof[1] = {1.5, 0, 0};
  x_only.dof[2] = {0.7, 0, 0};
  itest::driver<pi::gear5<>> a(all.make()), b(x_only.make());
  auto fa = [&](itest::bodies_t& s) { all.forces(s); };
  auto fb = [&](itest::bodies_t& s) { x_only.forces(s); };
  a.start(fa, 0.05);
  b.start(fb, 0.05);
  for (int k = 0; k < 500; ++k) {
    a.step(fa, 0.05);
    b.step(fb, 0.05);
  }
  CHECK(a.bodies.x[0].x() == b.bodies.x[0].x());
  CHECK(a.bodies.v[0].x() == b.bodies.v[0].x());
  CHECK(b.bodies.x[0].y() == 0);
  CHECK(b.bodies.theta[0] == 0);
  CHECK(b.bodies.omega[0] == 0);
  // and the rotation follows its own oscillator (torque −k θ, ω_θ = 0.7)
  double th, om;
  all.exact(2, 25.0, th, om);
  CHECK(a.bodies.theta[0] == Approx(th).margin(1e-3));
}

TEST_CASE("gear: fixed bodies keep their prescribed motion and ignore forces", "[integrate][gear]") {
  itest::bodies_t b;
  b.add({1, 2}, 0.5, 0, 0, 0);  // fixed, at rest
  b.add({-1, 0}, 0, 0, 0, 0);   // fixed, prescribed velocity and spin
  b.v[1] = {0.25, -0.5};
  b.omega[1] = 0.125;
  b.add({0, 0}, 0, 2, 1, 0);  // translates freely, rotation blocked (a user may zero one inverse only)
  b.inv_inertia[2] = 0;
  b.omega[2] = -0.5;
  itest::driver<pi::gear5<>> drv(b);
  auto bogus = [](itest::bodies_t& s) {
    s.clear_forces();
    for (std::size_t i = 0; i < s.size(); ++i) {
      s.f[i] = {3, -7};
      s.tau[i] = 11;
    }
  };
  double const dt = 1.0 / 64;  // exact in binary: x0 + n·dt·v is then exact too
  drv.start(bogus, dt);
  for (int k = 0; k < 640; ++k) drv.step(bogus, dt);
  auto const& s = drv.bodies;
  CHECK((s.x[0].x() == 1 && s.x[0].y() == 2 && s.theta[0] == 0.5 && s.v[0].x() == 0 && s.v[0].y() == 0));
  CHECK((s.v[1].x() == 0.25 && s.v[1].y() == -0.5 && s.omega[1] == 0.125));
  CHECK(s.x[1].x() == Approx(-1 + 10 * 0.25).margin(1e-13));
  CHECK(s.x[1].y() == Approx(10 * -0.5).margin(1e-13));
  CHECK(s.theta[1] == Approx(10 * 0.125).margin(1e-13));
  CHECK(s.omega[2] == -0.5);
  CHECK(s.theta[2] == Approx(-5.0).margin(1e-12));
  // The free translation of body 2 under the constant force (3, −7)/2: x = a t²/2, exact for Gear.
  CHECK(s.x[2].x() == Approx(0.75 * 100).epsilon(1e-12));
  CHECK(s.x[2].y() == Approx(-1.75 * 100).epsilon(1e-12));
}

namespace {
// Error after t = 20 with dt for the first half and dt·factor for the second half; `rescale` false tampers
// with the recorded step to emulate an implementation that forgets the (dt_new/dt_old)^k rescaling.
double changed_step_error(double dt, double factor, bool rescale) {
  itest::oscillator osc;
  osc.zeta = 0.1;
  itest::driver<pi::gear5<>> drv(osc.make());
  auto force = [&](itest::bodies_t& s) { osc.forces(s); };
  long const n1 = std::lround(10 / dt), n2 = std::lround(10 / (dt * factor));
  drv.start(force, dt);
  for (long k = 0; k < n1; ++k) drv.step(force, dt);
  if (!rescale)
    for (auto& a : drv.aux) a.h = dt * factor;
  for (long k = 0; k < n2; ++k) drv.step(force, dt * factor);
  return osc.error(drv.bodies, 20);
}
double constant_step_error(double dt) {
  itest::oscillator osc;
  osc.zeta = 0.1;
  itest::driver<pi::gear5<>> drv(osc.make());
  auto force = [&](itest::bodies_t& s) { osc.forces(s); };
  drv.start(force, dt);
  for (long k = 0, n = std::lround(20 / dt); k < n; ++k) drv.step(force, dt);
  return osc.error(drv.bodies, 20);
}
}  // namespace

TEST_CASE("gear: a change of dt rescales the scaled derivatives", "[integrate][gear]") {
  double const dt = 0.05;
  double const coarse = constant_step_error(dt);  // the plain start dominates: O(dt²) ≈ 1e-4
  double const halved = changed_step_error(dt, 0.5, true);
  double const doubled = changed_step_error(dt, 2.0, true);
  double const halved_broken = changed_step_error(dt, 0.5, false);
  double const doubled_broken = changed_step_error(dt, 2.0, false);
  CAPTURE(coarse, halved, doubled, halved_broken, doubled_broken);
  CHECK(halved <= 1.5 * coarse);
  CHECK(doubled <= 1.5 * constant_step_error(2 * dt));
  // Without rescaling, r2 keeps dt_old² scaling: the acceleration seen after the change is 4x (or 1/4x) off.
  CHECK(halved_broken > 100 * halved);
  CHECK(doubled_broken > 100 * doubled);
}

TEST_CASE("gear: a body added mid-run starts from value-initialised derivatives", "[integrate][gear]") {
  itest::oscillator osc;
  itest::driver<pi::gear5<>> drv(osc.make());
  auto force = [&](itest::bodies_t& s) { osc.forces(s); };  // forces on body 0 only
  drv.start(force, 0.01);
  for (int k = 0; k < 100; ++k) drv.step(force, 0.01);
  drv.bodies.add({5, 5}, 1, 1, 1, 0);
  drv.bodies.v[1] = {0.5, 0};
  drv.aux.emplace_back();  // what the engine does when it inserts a body: h = 0, r_k = 0
  for (int k = 0; k < 100; ++k) drv.step(force, 0.01);
  CHECK(drv.bodies.x[1].x() == Approx(5.5).epsilon(1e-14));
  CHECK(drv.bodies.x[1].y() == 5);
  CHECK(drv.aux[1].h == 0.01);
  CHECK(osc.error(drv.bodies, 2.0) < 1e-4);
}

// Stability limits (first instability of bounded growth over 2000 steps), values of docs/integrators.md:
// pure drag v' = −γ v: γ·dt < 6/11, 0.3, 0.1633, 5/57 for Q = 3…6 (the same for both tables: c0 does not
// enter), i.e. Gear's real stability interval shrinks quickly with Q; strongly damped oscillator ζ = 5 (the
// paper's γn = 10/t_s on a contact with a fixed body): ω·dt < 0.0545, 0.0300, 0.0163, 0.0088.
TEST_CASE("gear: stability limits under strong damping", "[integrate][gear][stability]") {
  CHECK(itest::stability_limit<pi::gear<3>>(0, true, 2000) == Approx(6.0 / 11).epsilon(0.01));
  CHECK(itest::stability_limit<pi::gear<4>>(0, true, 2000) == Approx(0.3).epsilon(0.01));
  CHECK(itest::stability_limit<pi::gear5<>>(0, true, 2000) == Approx(0.1633).epsilon(0.01));
  CHECK(itest::stability_limit<pi::gear<6>>(0, true, 2000) == Approx(5.0 / 57).epsilon(0.02));
  CHECK(itest::stability_limit<pi::gear5<>>(5, false, 2000) == Approx(0.0163).epsilon(0.02));
  CHECK(itest::stability_limit<pi::gear<5, double, P::positions>>(5, false, 2000) == Approx(0.0163).epsilon(0.02));
  CHECK(itest::stability_limit<pi::gear<3>>(5, false, 2000) == Approx(0.0545).epsilon(0.02));
}
