// SPDX-License-Identifier: MIT
// Conformance kit for integrators (docs/concepts/integrator.md): check_integrator(integrator, options) plays the
// engine on a tiny built-in scene and returns a report (contract, convergence order, variable step, fixed
// bodies, determinism, energy drift). Framework-agnostic: `auto r = check_integrator(i); INFO(r.summary());
// REQUIRE(r);`
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

#include "polygrain/core/body_store.hpp"
#include "polygrain/core/error.hpp"
#include "polygrain/detail/format.hpp"
#include "polygrain/integrate/integrator.hpp"
#include "polygrain/testing/report.hpp"

namespace polygrain::testing {

/// What check_integrator measures, and how strictly. The defaults suit double precision.
struct integrator_options {
  /// convergence_order passes when the measured order ≥ I::order − order_tolerance.
  double order_tolerance = 0.3;
  /// Damping ratio ζ of the test oscillators (x'' = −ω²x − 2ζω x'), 0 ≤ ζ < 1. Set it > 0 to check the declared
  /// order with velocity-dependent forces too.
  double zeta = 0;
  /// Simulated time of the convergence runs, in units of 1/ω_x (the oscillators have ω = 1, 1.5 and 0.7).
  double final_time = 10;
  /// Step counts of the convergence runs: coarsest_steps · 2^k for k = 0 … refinements.
  int coarsest_steps = 64;
  int refinements = 6;
  /// Length of the geometric start: the first steps are dt/2^ramp_levels, …, dt/2 (see docs/integrators.md;
  /// without it the unknown initial derivatives cap a multi-value method such as Gear at order 2).
  /// −1 = automatic: min(20, digits/2) halvings, so that the smallest step still moves x (double: 20, float: 12).
  int ramp_levels = -1;
  /// Errors below roundoff_factor · ε · n are roundoff, not truncation, and are not used for the order.
  /// With float, use coarser runs (e.g. coarsest_steps = 32, refinements = 3, roundoff_factor = 30, as the kit's
  /// own float test and docs/concepts/integrator.md do) so that errors stay above it.
  double roundoff_factor = 100;
  /// The method is symplectic: energy_drift then also requires that the energy error does not grow over the run
  /// (the bounded oscillation of a symplectic method), on top of what it requires of every integrator.
  bool symplectic = false;
  long energy_steps = 10000;
  double energy_omega_dt = 0.05;  ///< ω_max · dt of the energy run (and half of it for the energy order)
  /// Allowed max |E − E(t_ref)| / E(t_ref) over the energy run. Measured with the defaults: symplectic Euler
  /// 0.027 (the largest), velocity Verlet 4.6e-4, gear<3> 1.8e-3, gear<4…6> ≤ 1.3e-5; explicit Euler 3.6e10.
  double energy_tolerance = 0.05;
  /// symplectic: allowed max deviation over the 2nd half / max over the 1st half. Measured 1.00 for symplectic
  /// Euler and velocity Verlet (1.02 in float); Gear's linear drift gives 2.0, explicit Euler 2.6e5.
  double drift_ratio = 1.5;
  /// Steps of the fixed-body run.
  long fixed_body_steps = 1000;
};

namespace detail {

// One free body oscillating independently in x, y and θ (different ω, so that mixing the degrees of freedom
// shows), and two fixed bodies that receive bogus forces and torques (the engine accumulates contact forces on
// walls too): body 1 at rest, body 2 with a prescribed velocity and spin.
template <class S>
struct oscillator_scene {
  static constexpr double omega[3] = {1.0, 1.5, 0.7};
  static constexpr double x0[3] = {1.0, 0.0, 0.5};
  static constexpr double v0[3] = {0.5, 1.5, -0.35};
  double zeta = 0;

  body_store<S> make() const {
    body_store<S> b;
    b.add(vec2<S>(S(x0[0]), S(x0[1])), S(x0[2]), S(2), S(0.5), 0);
    b.v[0] = vec2<S>(S(v0[0]), S(v0[1]));
    b.omega[0] = S(v0[2]);
    b.add(vec2<S>(S(3), S(-1)), S(0.25), S(0), S(0), 0);
    b.add(vec2<S>(S(-2), S(4)), S(-1), S(0), S(0), 0);
    b.v[2] = vec2<S>(S(0.3), S(-0.2));
    b.omega[2] = S(0.1);
    return b;
  }

  // Clears and recomputes f, τ at the current state, as the engine's force stage does.
  void forces(body_store<S>& b) const {
    b.clear_forces();
    S const m = b.mass[0], inertia = b.inertia[0];
    auto spring = [&](int d, S q, S qd) {
      S const w = S(omega[d]);
      return -(w * w * q + S(2 * zeta) * w * qd);
    };
    b.f[0] = vec2<S>(m * spring(0, b.x[0].x(), b.v[0].x()), m * spring(1, b.x[0].y(), b.v[0].y()));
    b.tau[0] = inertia * spring(2, b.theta[0], b.omega[0]);
    b.f[1] = vec2<S>(S(7), S(-3));
    b.tau[1] = S(2);
    b.f[2] = vec2<S>(S(-5), S(1));
    b.tau[2] = S(-4);
  }

  // Exact solution of degree of freedom d at time t (underdamped).
  void exact(int d, double t, double& x, double& v) const {
    double const w = omega[d], wd = w * std::sqrt(1 - zeta * zeta);
    double const a = x0[d], c = (v0[d] + zeta * w * x0[d]) / wd;
    double const e = std::exp(-zeta * w * t), cs = std::cos(wd * t), sn = std::sin(wd * t);
    x = e * (a * cs + c * sn);
    v = -zeta * w * x + e * wd * (-a * sn + c * cs);
  }

  // Energy of the free body (undamped part).
  S energy(body_store<S> const& b) const {
    S const m = b.mass[0], inertia = b.inertia[0];
    auto w2 = [](int d) { return S(omega[d] * omega[d]); };
    return S(0.5) * (m * (b.v[0].squaredNorm() + w2(0) * b.x[0].x() * b.x[0].x() + w2(1) * b.x[0].y() * b.x[0].y()) +
                     inertia * (b.omega[0] * b.omega[0] + w2(2) * b.theta[0] * b.theta[0]));
  }
};

// Plays the engine: initialize once, then predict → forces at the predicted state → correct.
template <class I>
struct engine_driver {
  using S = typename I::scalar_type;
  I integrator;
  oscillator_scene<S> scene;
  body_store<S> bodies;
  std::vector<typename I::per_body_type> aux;

  engine_driver(I const& i, oscillator_scene<S> const& sc) : integrator(i), scene(sc), bodies(sc.make()) {
    aux.resize(bodies.size());
  }
  void start(S dt) {
    scene.forces(bodies);
    integrator.initialize(bodies, aux, dt);
  }
  void step(S dt) {
    integrator.predict(bodies, aux, dt);
    scene.forces(bodies);
    integrator.correct(bodies, aux, dt);
  }
  // n steps over [0, t_end] with a geometric start: K = max(n/8, 4) steps split over dt/2^m … dt/2 (2K at the
  // finest level, K at the others, together exactly K·dt), then n − K steps of dt. The ramp spans the same
  // fraction of t_end for every n, so its error term is a smooth function of dt.
  void run_ramped(double t_end, long n, int levels) {
    double const dt = t_end / double(n);
    long const k = std::max(n / 8, 4L);
    start(S(std::ldexp(dt, -levels)));
    for (long s = 0; s < 2 * k; ++s) step(S(std::ldexp(dt, -levels)));
    for (int l = levels - 1; l >= 1; --l)
      for (long s = 0; s < k; ++s) step(S(std::ldexp(dt, -l)));
    for (long s = k; s < n; ++s) step(S(dt));
  }
  void run_constant(double dt, long n) {
    start(S(dt));
    for (long s = 0; s < n; ++s) step(S(dt));
  }
  // Error of degree of freedom d against the exact solution at time t: max(|δx|, |δv|/ω).
  double error(int d, double t) const {
    double xe, ve;
    scene.exact(d, t, xe, ve);
    double const x = d == 0 ? double(bodies.x[0].x()) : d == 1 ? double(bodies.x[0].y()) : double(bodies.theta[0]);
    double const v = d == 0 ? double(bodies.v[0].x()) : d == 1 ? double(bodies.v[0].y()) : double(bodies.omega[0]);
    double const e = std::max(std::abs(x - xe), std::abs(v - ve) / oscillator_scene<S>::omega[d]);
    return std::isfinite(e) ? e : std::numeric_limits<double>::infinity();
  }
};

template <class S>
bool same_bits(S a, S b) {
  return std::memcmp(&a, &b, sizeof(S)) == 0;
}

template <class S>
bool same_state(body_store<S> const& a, body_store<S> const& b) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!same_bits(a.x[i].x(), b.x[i].x()) || !same_bits(a.x[i].y(), b.x[i].y())) return false;
    if (!same_bits(a.v[i].x(), b.v[i].x()) || !same_bits(a.v[i].y(), b.v[i].y())) return false;
    if (!same_bits(a.theta[i], b.theta[i]) || !same_bits(a.omega[i], b.omega[i])) return false;
  }
  return true;
}

inline char const* dof_name(int d) { return d == 0 ? "x" : d == 1 ? "y" : "theta"; }

// Short numbers for messages ("3.07", "1.2e-09"): the report is read by people.
inline std::string num(double v, int digits = 3) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

}  // namespace detail

/// Runs every check of the integrator kit on a copy of `integrator`; see integrator_options and
/// docs/concepts/integrator.md ("Conformance checks"). Does not compile unless I models Integrator.
template <class I>
report check_integrator(I const& integrator, integrator_options const& options = {}) {
  static_assert(integrate::check_integrator<I>(), "check_integrator: the type does not model Integrator");
  using S = typename I::scalar_type;
  using polygrain::detail::concat;
  if (!(options.zeta >= 0 && options.zeta < 1))
    throw invalid_argument(concat("check_integrator: options.zeta = ", options.zeta, " must be in [0, 1)"));
  if (options.coarsest_steps < 8 || options.refinements < 1 || options.ramp_levels < -1)
    throw invalid_argument(concat("check_integrator: coarsest_steps = ", options.coarsest_steps,
                                  " (needs ≥ 8), refinements = ", options.refinements,
                                  " (needs ≥ 1), ramp_levels = ", options.ramp_levels, " (needs ≥ −1)"));
  int const ramp_levels =
      options.ramp_levels >= 0 ? options.ramp_levels : std::min(20, std::numeric_limits<S>::digits / 2);

  report r(concat("integrator conformance (declared order ", I::order, ")"));
  detail::oscillator_scene<S> scene;
  scene.zeta = options.zeta;
  double const eps = std::numeric_limits<S>::epsilon();

  // The static_assert above stops a type that does not model Integrator; the entry records the concept's value.
  constexpr bool models = integrate::is_integrator_v<I>;
  r.add("models_concept", models,
        concat("integrate::is_integrator_v<I> = ", models, " (check_integrator<I>() passed at compile time); order ",
               I::order, ", per_body_type ",
               std::is_empty_v<typename I::per_body_type> ? 0 : sizeof(typename I::per_body_type), " bytes"));

  // --- convergence_order: error at final_time for n, 2n, 4n … steps; order from the finest pair above roundoff.
  {
    std::vector<long> steps;
    std::vector<std::array<double, 3>> errors;
    for (int k = 0; k <= options.refinements; ++k) {
      long const n = long(options.coarsest_steps) << k;
      detail::engine_driver<I> drv(integrator, scene);
      drv.run_ramped(options.final_time, n, ramp_levels);
      steps.push_back(n);
      errors.push_back(
          {drv.error(0, options.final_time), drv.error(1, options.final_time), drv.error(2, options.final_time)});
    }
    double measured = std::numeric_limits<double>::infinity();
    bool ok = true;
    std::string msg;
    for (int d = 0; d < 3; ++d) {
      int pair = -1;
      for (std::size_t k = 0; k + 1 < steps.size(); ++k) {
        double const floor = options.roundoff_factor * eps * double(steps[k + 1]);
        if (std::isfinite(errors[k][d]) && errors[k + 1][d] > floor && errors[k][d] > floor) pair = int(k);
      }
      msg += concat(d ? "; " : "", detail::dof_name(d), ": ");
      if (pair < 0) {
        ok = false;
        measured = std::min(measured, 0.0);
        msg += concat("no usable pair of runs (errors ", detail::num(errors.front()[d]), " … ",
                      detail::num(errors.back()[d]), " are non-finite or at round-off; use fewer coarsest_steps)");
        continue;
      }
      double const p = std::log2(errors[pair][d] / errors[pair + 1][d]);
      measured = std::min(measured, p);
      msg += concat("p = ", detail::num(p), " (error ", detail::num(errors[pair][d]), " -> ",
                    detail::num(errors[pair + 1][d]), " at n = ", steps[pair], " -> ", steps[pair + 1], ")");
    }
    ok = ok && measured >= I::order - options.order_tolerance;
    msg = concat("measured order ", detail::num(measured), ", declared ", I::order, " (tolerance ",
                 detail::num(options.order_tolerance), ", zeta = ", detail::num(options.zeta), "): ", msg);
    if (measured > I::order + 0.7 && std::isfinite(measured))
      msg += concat("; higher than declared: consider declaring order ", int(std::floor(measured + 0.3)));
    r.add("convergence_order", ok, msg);
  }

  // --- variable_step: halving dt at mid-run must not cost accuracy (multi-value methods must rescale their
  // history). Compared with the constant-dt run of the same start.
  {
    long const n = long(options.coarsest_steps) * 4;
    double const dt = options.final_time / double(n);
    detail::engine_driver<I> constant(integrator, scene), varying(integrator, scene);
    constant.run_constant(dt, n);
    varying.start(S(dt));
    for (long s = 0; s < n / 2; ++s) varying.step(S(dt));
    for (long s = 0; s < n; ++s) varying.step(S(dt / 2));
    double ec = 0, ev = 0;
    for (int d = 0; d < 3; ++d) {
      ec = std::max(ec, constant.error(d, options.final_time));
      ev = std::max(ev, varying.error(d, options.final_time));
    }
    double const floor = options.roundoff_factor * eps * double(2 * n);
    bool const ok = ev <= 2 * ec + floor;
    r.add("variable_step", ok,
          concat("error with dt halved at mid-run ", detail::num(ev), " vs constant dt ", detail::num(ec),
                 " (must be <= 2x + round-off ", detail::num(floor),
                 "; an integrator with history must handle a change of dt)"));
  }

  // --- fixed_bodies: bodies with inv_mass = inv_inertia = 0 ignore forces: one stays bitwise at rest, the other
  // moves with its prescribed v, ω (bitwise unchanged) and x = x0 + t v.
  {
    long const n = options.fixed_body_steps;
    double const dt = 0.01;
    detail::engine_driver<I> drv(integrator, scene);
    body_store<S> const initial = drv.bodies;
    drv.run_constant(dt, n);
    auto const& b = drv.bodies;
    bool const rest_ok =
        detail::same_bits(b.x[1].x(), initial.x[1].x()) && detail::same_bits(b.x[1].y(), initial.x[1].y()) &&
        detail::same_bits(b.theta[1], initial.theta[1]) && b.v[1].x() == 0 && b.v[1].y() == 0 && b.omega[1] == 0;
    bool const vel_ok = detail::same_bits(b.v[2].x(), initial.v[2].x()) &&
                        detail::same_bits(b.v[2].y(), initial.v[2].y()) &&
                        detail::same_bits(b.omega[2], initial.omega[2]);
    double const t = dt * double(n);
    double const dx = std::abs(double(b.x[2].x()) - (double(initial.x[2].x()) + t * double(initial.v[2].x())));
    double const dy = std::abs(double(b.x[2].y()) - (double(initial.x[2].y()) + t * double(initial.v[2].y())));
    double const dth = std::abs(double(b.theta[2]) - (double(initial.theta[2]) + t * double(initial.omega[2])));
    // n additions of dt·v to |x| + t|v| ≤ 8: at most ε·n·8 of round-off. Measured 2.2e-13 for every library
    // integrator in double (n = 1000, so 8× below this; the factor was 10, i.e. 80× looser than measured).
    double const tol = eps * double(n) * 8;
    bool const pos_ok = dx <= tol && dy <= tol && dth <= tol;
    r.add("fixed_bodies", rest_ok && vel_ok && pos_ok,
          concat("resting body ", rest_ok ? "untouched" : "MOVED", "; moving body: v, omega ",
                 vel_ok ? "unchanged" : "CHANGED", ", |x - (x0 + t v)| = ", detail::num(std::max(dx, dy)),
                 ", theta error ", detail::num(dth), " (tolerance ", detail::num(tol), ") after ", n,
                 " steps with bogus forces on both"));
  }

  // --- determinism: two runs from the same state give bitwise-equal states.
  {
    detail::engine_driver<I> a(integrator, scene), b(integrator, scene);
    a.run_ramped(options.final_time, options.coarsest_steps, ramp_levels);
    b.run_ramped(options.final_time, options.coarsest_steps, ramp_levels);
    bool const ok = detail::same_state(a.bodies, b.bodies);
    r.add("determinism", ok, ok ? "two identical runs are bitwise equal" : "two identical runs DIFFER");
  }

  // --- energy_drift: undamped oscillators, energy_steps steps at ω_max dt = energy_omega_dt, and the same time at
  // half the step. The energy error is measured against the energy at 1 % of the run, after the start-up
  // transient (a multi-value method started from unknown higher derivatives, as Gear is here, takes an O(dt²)
  // energy offset in its first Q − 1 steps: that is convergence_order's business, not drift). Every integrator
  // must keep that error small (≤ energy_tolerance) and shrink it at its declared order when dt halves (a
  // symplectic method's bounded oscillation and a Gear method's secular drift both do: the drift of gear<Q> grows
  // linearly in time with a rate ∝ dt^Q or faster); a symplectic one (options.symplectic) must also show no
  // secular growth (max over the 2nd half ≤ drift_ratio × max over the 1st).
  {
    detail::oscillator_scene<S> undamped = scene;
    undamped.zeta = 0;
    struct drift_run {
      double max = 0, first = 0, second = 0;
    };
    auto measure = [&](double dt, long n) {
      detail::engine_driver<I> drv(integrator, undamped);
      long const ref = std::max(n / 100, 1L);
      drv.start(S(dt));
      drift_run d;
      double e_ref = 0;
      for (long s = 0; s < n; ++s) {
        drv.step(S(dt));
        double const e = double(undamped.energy(drv.bodies));
        if (s + 1 == ref) e_ref = e;
        if (s + 1 <= ref) continue;
        double const dev = std::abs(e - e_ref) / e_ref;
        double& m = s < n / 2 ? d.first : d.second;
        m = std::isfinite(dev) ? std::max(m, dev) : std::numeric_limits<double>::infinity();
        d.max = std::max(d.max, m);
      }
      return d;
    };
    double const dt = options.energy_omega_dt / 1.5;
    long const n = options.energy_steps;
    drift_run const coarse = measure(dt, n), fine = measure(dt / 2, 2 * n);
    bool const bounded = coarse.max <= options.energy_tolerance;
    // Round-off in the energy accumulates like a random walk: below roundoff_factor·ε·√n the order is not assessed.
    double const floor = options.roundoff_factor * eps * std::sqrt(double(2 * n));
    bool const resolved = fine.max > floor && coarse.max > floor && std::isfinite(coarse.max);
    double const p = resolved ? std::log2(coarse.max / fine.max) : std::numeric_limits<double>::quiet_NaN();
    bool const order_ok = !resolved || p >= I::order - options.order_tolerance;
    bool const no_growth = coarse.second <= options.drift_ratio * coarse.first + 100 * eps;
    bool const ok = bounded && order_ok && (!options.symplectic || no_growth);
    std::string msg = concat("max |E - E(t_ref)|/E(t_ref) = ", detail::num(coarse.max), " over ", n,
                             " steps at omega dt = ", detail::num(options.energy_omega_dt), " (allowed ",
                             detail::num(options.energy_tolerance), bounded ? "" : ": EXCEEDED", "), ",
                             detail::num(fine.max), " at half the step: ");
    if (resolved)
      msg += concat("order ", detail::num(p), ", declared ", I::order, order_ok ? "" : ": TOO LOW");
    else
      msg += concat("at round-off (", detail::num(floor), "), order not assessed");
    msg += concat("; 2nd half / 1st half = ", detail::num(coarse.second / coarse.first),
                  options.symplectic ? (no_growth ? " (symplectic: no secular growth)"
                                                  : concat(" (symplectic: SECULAR GROWTH, allowed ",
                                                           detail::num(options.drift_ratio), ")"))
                                     : " (not symplectic: growth allowed)");
    r.add("energy_drift", ok, msg);
  }
  return r;
}

}  // namespace polygrain::testing
