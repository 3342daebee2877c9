// SPDX-License-Identifier: MIT
// advise_time_step(): the largest stable time step of a packing, estimated from the contact stiffnesses and
// damping rates, the lightest body and the integrator's measured stability interval. simulation::
// set_time_step_limit() makes step() refuse (or warn about) a dt beyond it.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>

#include "polygrain/contact/paper_law.hpp"
#include "polygrain/core/body_store.hpp"
#include "polygrain/core/error.hpp"
#include "polygrain/detail/format.hpp"
#include "polygrain/integrate/stability_limits.hpp"

namespace polygrain::engine {

/// The rates of a linear(ised) contact: stiffnesses (force per unit thickness per unit displacement) and the
/// damping rates of the dashpots γ·m_eff·v.
template <class S>
struct contact_rates {
  S kn{}, kt{}, gamma_n{}, gamma_t{};
};

template <class S>
struct time_step_advice {
  S omega_max{};            ///< estimated highest angular frequency of the contact network, 1/s
  S gamma_max{};            ///< estimated highest decay rate of its dampers, 1/s
  S dt_critical{};          ///< min(ω·dt limit / ω_max, γ·dt limit / γ_max)
  bool damping_bound = false;  ///< true when the dampers, not the springs, set dt_critical
  std::string summary() const {
    return polygrain::detail::concat("dt_critical = ", dt_critical, " (", damping_bound ? "damping" : "stiffness",
                                     "-bound: omega_max = ", omega_max, " 1/s, gamma_max = ", gamma_max, " 1/s)");
  }
};

/// Estimates for a packing whose bodies have up to `coordination` contacts z (6 in a Voronoi packing). For
/// each free body (mass m, inertia I, bounding radius r) the fastest modes move it against its neighbours:
///   translation  ω² ≈ z(kn + kt)/m,            γ ≈ (z/2)(γn + γt)
///   rotation     ω² ≈ z(kn + kt)·r²/I,         γ ≈ (z/2)(γn + γt)·m·r²/I
/// (contacts at distance ≤ r from the centroid, effective mass m/2). The rotational damping term is the one
/// that binds in Voronoi packings with the paper's damping: light, elongated polygons whose contacts sit far
/// from their centroid. Measured on 10×10 packings with gear5 and t_s = 1: unstable at 0.003–0.004, stable
/// at 0.002 (docs/energy.md); the estimate gives 0.0008 there, because the bounding radius overstates the
/// real lever arms: conservative by ~2.5×. dt_critical divides the integrator's measured stability interval
/// (integrate::stability_limits) by the largest rate.
template <class Integrator, class S>
time_step_advice<S> advise_time_step(body_store<S> const& bodies, std::vector<S> const& radii,
                                     contact_rates<S> const& rates, S coordination = S(6)) {
  if (!(rates.kn >= 0 && rates.kt >= 0 && rates.gamma_n >= 0 && rates.gamma_t >= 0 && coordination > 0))
    throw invalid_argument(polygrain::detail::concat("advise_time_step: rates must be >= 0 and coordination > 0, got kn = ",
                                                     rates.kn, ", kt = ", rates.kt, ", gamma_n = ", rates.gamma_n,
                                                     ", gamma_t = ", rates.gamma_t, ", z = ", coordination));
  S omega2 = 0, gamma = 0;
  S const k = rates.kn + rates.kt, g = coordination / 2 * (rates.gamma_n + rates.gamma_t);
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    if (bodies.inv_mass[i] == 0) continue;
    S const r = i < radii.size() ? radii[i] : S(0);
    S const lever = bodies.inv_inertia[i] > 0 ? bodies.mass[i] * r * r * bodies.inv_inertia[i] : S(0);  // m r²/I
    omega2 = std::max(omega2, coordination * k * bodies.inv_mass[i] * std::max(S(1), lever));
    gamma = std::max(gamma, g * std::max(S(1), lever));
  }
  time_step_advice<S> a;
  a.omega_max = std::sqrt(omega2);
  a.gamma_max = gamma;
  using limits = integrate::stability_limits<Integrator>;
  S const by_stiffness = a.omega_max > 0 ? S(limits::omega_dt) / a.omega_max : S(INFINITY);
  S const by_damping = a.gamma_max > 0 ? S(limits::gamma_dt) / a.gamma_max : S(INFINITY);
  a.dt_critical = std::min(by_stiffness, by_damping);
  a.damping_bound = by_damping < by_stiffness;
  return a;
}

/// The rates of the paper's law (kn, kt, γn, γt of its parts).
template <class S>
contact_rates<S> rates_of(contact::paper_law<S> const& law) {
  return {law.template part<0>().kn(), law.template part<1>().kt(), law.template part<2>().gamma_n(),
          law.template part<2>().gamma_t()};
}

}  // namespace polygrain::engine
