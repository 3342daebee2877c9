// SPDX-License-Identifier: MIT
// Test support for the integrator suites: a tiny driver that plays the engine (initialize; then predict → forces
// at the predicted state → correct) on one body whose x, y and θ are independent damped oscillators, with the
// exact solution to measure errors and convergence orders. Independent of the conformance kit's own scene.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "polygrain/core/body_store.hpp"

namespace itest {

using bodies_t = polygrain::body_store<double>;

/// One degree of freedom: q'' = −ω² q − 2ζω q', q(0) = q0, q'(0) = v0.
struct dof_spec {
  double omega, q0, v0;
};

/// Body 0 carries three independent oscillators (x, y, θ) with different ω, so that mixing them shows.
struct oscillator {
  std::array<dof_spec, 3> dof{{{1.0, 1.0, 0.5}, {1.5, 0.0, 1.5}, {0.7, 0.5, -0.35}}};
  double zeta = 0;
  double mass = 2, inertia = 0.5;

  bodies_t make() const {
    bodies_t b;
    b.add({dof[0].q0, dof[1].q0}, dof[2].q0, mass, inertia, 0);
    b.v[0] = {dof[0].v0, dof[1].v0};
    b.omega[0] = dof[2].v0;
    return b;
  }
  double accel(int d, double q, double qd) const {
    double const w = dof[d].omega;
    return -(w * w * q + 2 * zeta * w * qd);
  }
  /// The force stage: clears and recomputes f, τ of body 0 at the current state (other bodies get nothing).
  void forces(bodies_t& b) const {
    b.clear_forces();
    b.f[0] = {b.mass[0] * accel(0, b.x[0].x(), b.v[0].x()), b.mass[0] * accel(1, b.x[0].y(), b.v[0].y())};
    b.tau[0] = b.inertia[0] * accel(2, b.theta[0], b.omega[0]);
  }
  /// Exact q, q' of degree of freedom d at time t (underdamped, ζ < 1).
  void exact(int d, double t, double& q, double& v) const {
    double const w = dof[d].omega, wd = w * std::sqrt(1 - zeta * zeta);
    double const a = dof[d].q0, c = (dof[d].v0 + zeta * w * dof[d].q0) / wd;
    double const e = std::exp(-zeta * w * t);
    q = e * (a * std::cos(wd * t) + c * std::sin(wd * t));
    v = -zeta * w * q + e * wd * (-a * std::sin(wd * t) + c * std::cos(wd * t));
  }
  /// max over x, y, θ of max(|δq|, |δq'|/ω) at time t.
  double error(bodies_t const& b, double t) const {
    double const q[3] = {b.x[0].x(), b.x[0].y(), b.theta[0]};
    double const v[3] = {b.v[0].x(), b.v[0].y(), b.omega[0]};
    double e = 0;
    for (int d = 0; d < 3; ++d) {
      double qe, ve;
      exact(d, t, qe, ve);
      e = std::max({e, std::abs(q[d] - qe), std::abs(v[d] - ve) / dof[d].omega});
    }
    return std::isfinite(e) ? e : std::numeric_limits<double>::infinity();
  }
};

/// Plays the engine loop of docs/concepts/integrator.md with a force callable `force(bodies)`.
template <class I>
struct driver {
  I integrator{};
  bodies_t bodies;
  std::vector<typename I::per_body_type> aux;

  explicit driver(bodies_t b, I i = I{}) : integrator(i), bodies(std::move(b)), aux(bodies.size()) {}

  template <class Force>
  void start(Force const& force, double dt) {
    force(bodies);
    integrator.initialize(bodies, aux, dt);
  }
  template <class Force>
  void step(Force const& force, double dt) {
    integrator.predict(bodies, aux, dt);
    force(bodies);  // forces (and, in the engine, contact history) at the predicted state, once per step
    integrator.correct(bodies, aux, dt);
  }
};

enum class start_kind {
  plain,  ///< initialize at dt, then n steps of dt
  ramped  ///< geometric start: K = n/8 steps spread over dt/2^20 … dt/2 (span K·dt), then n − K steps of dt
};

/// Final error at t_end after n steps of the oscillator `osc`.
template <class I>
double final_error(oscillator const& osc, double t_end, long n, start_kind start, I const& integ = I{}) {
  driver<I> drv(osc.make(), integ);
  auto force = [&](bodies_t& b) { osc.forces(b); };
  double const dt = t_end / double(n);
  if (start == start_kind::plain) {
    drv.start(force, dt);
    for (long s = 0; s < n; ++s) drv.step(force, dt);
  } else {
    int const levels = 20;
    long const k = std::max(n / 8, 4L);
    drv.start(force, std::ldexp(dt, -levels));
    for (long s = 0; s < 2 * k; ++s) drv.step(force, std::ldexp(dt, -levels));
    for (int l = levels - 1; l >= 1; --l)
      for (long s = 0; s < k; ++s) drv.step(force, std::ldexp(dt, -l));
    for (long s = k; s < n; ++s) drv.step(force, dt);
  }
  return osc.error(drv.bodies, t_end);
}

/// Observed order log2(e(n)/e(2n)) at fixed final time.
template <class I>
double observed_order(oscillator const& osc, double t_end, long n, start_kind start, I const& integ = I{}) {
  return std::log2(final_error<I>(osc, t_end, n, start, integ) / final_error<I>(osc, t_end, 2 * n, start, integ));
}

/// Largest s = ω·dt (or γ·dt for pure drag, ω = 0) for which `steps` steps of q'' = −ω²q − γ q' from
/// (q, q') = (1, 0) (drag: (0, 1)) keep the amplitude below 10: scan in steps of 0.005, then bisect the first
/// unstable interval. Bounded growth over a long run, as docs/integrators.md defines the stability limit.
template <class I>
double stability_limit(double zeta, bool pure_drag, long steps, double s_max = 4) {
  auto stable = [&](double s) {
    bodies_t b;
    b.add({pure_drag ? 0.0 : 1.0, 0.0}, 0, 1.0, 1.0, 0);
    double const w = pure_drag ? 0 : 1, g = pure_drag ? 1 : 2 * zeta;
    if (pure_drag) b.v[0] = {1, 0};
    driver<I> drv(b);
    auto force = [&](bodies_t& st) {
      st.clear_forces();
      st.f[0].x() = -(w * w * st.x[0].x() + g * st.v[0].x());
    };
    drv.start(force, s);
    for (long k = 0; k < steps; ++k) {
      drv.step(force, s);
      double const amp =
          pure_drag ? std::abs(drv.bodies.v[0].x()) : std::hypot(drv.bodies.x[0].x(), drv.bodies.v[0].x());
      if (!(amp <= 10)) return false;
    }
    return true;
  };
  double last = 0, s = 0.005;
  while (s < s_max && stable(s)) {
    last = s;
    s += 0.005;
  }
  if (s >= s_max) return s_max;
  double lo = last, hi = s;
  for (int it = 0; it < 25; ++it) {
    double const mid = 0.5 * (lo + hi);
    (stable(mid) ? lo : hi) = mid;
  }
  return lo;
}

/// A fixed body (inverse mass and inertia 0) ignores forces; a moving one keeps its prescribed velocities.
/// Runs 640 steps of 1/64 under bogus forces; returns the final bodies for the caller's CHECKs.
template <class I>
bodies_t run_fixed_bodies_under_bogus_forces() {
  bodies_t b;
  b.add({1, 2}, 0.5, 0, 0, 0);
  b.add({0, 0}, 0, 0, 0, 0);
  b.v[1] = {0.25, -0.5};
  b.omega[1] = 0.125;
  driver<I> drv(b);
  auto bogus = [](bodies_t& s) {
    s.clear_forces();
    for (std::size_t i = 0; i < s.size(); ++i) s.f[i] = {3, -7}, s.tau[i] = 11;
  };
  drv.start(bogus, 1.0 / 64);
  for (int k = 0; k < 640; ++k) drv.step(bogus, 1.0 / 64);
  return drv.bodies;
}

}  // namespace itest
