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

/// Estimates for a packing whose bodies have up to `coordination` contacts (6 in a Voronoi packing). The
/// fastest mode of such a network moves neighbours against each other; with the lightest body (mass m,
/// inertia I, bounding radius r) on every side it has ω² ≈ (z/2)(kn + kt)·2/m, and its tangential springs
/// turn the body with ω_rot² ≈ (z/2)·kt·r²·2/I; its dampers decay at γ ≈ (z/2)(γn + γt). Checked against the
/// measured limit of a damped triangular lattice with the paper's parameters (docs/integrators.md): the
/// estimate is ~10 % below it for gear5 (0.0046 t_s against 0.0051 t_s).
template <class Integrator, class S>
time_step_advice<S> advise_time_step(body_store<S> const& bodies, std::vector<S> const& radii,
                                     contact_rates<S> const& rates, S coordination = S(6)) {
  if (!(rates.kn >= 0 && rates.kt >= 0 && rates.gamma_n >= 0 && rates.gamma_t >= 0 && coordination > 0))
    throw invalid_argument(polygrain::detail::concat("advise_time_step: rates must be >= 0 and coordination > 0, got kn = ",
                                                     rates.kn, ", kt = ", rates.kt, ", gamma_n = ", rates.gamma_n,
                                                     ", gamma_t = ", rates.gamma_t, ", z = ", coordination));
  S omega2 = 0;
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    if (bodies.inv_mass[i] == 0) continue;
    S const r = i < radii.size() ? radii[i] : S(0);
    omega2 = std::max(omega2, coordination * (rates.kn + rates.kt) * bodies.inv_mass[i]);
    omega2 = std::max(omega2, coordination * rates.kt * r * r * bodies.inv_inertia[i]);
  }
  time_step_advice<S> a;
  a.omega_max = std::sqrt(omega2);
  a.gamma_max = coordination / 2 * (rates.gamma_n + rates.gamma_t);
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
