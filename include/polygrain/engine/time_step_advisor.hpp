// SPDX-License-Identifier: MIT
// advise_time_step(): the largest stable time step of a packing, estimated from the contact stiffnesses and
// damping rates, the lightest body and the integrator's measured stability interval. simulation::
// set_time_step_limit() makes step() refuse (or warn about) a dt beyond it.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "polygrain/contact/contact_law.hpp"
#include "polygrain/contact/contact_rates.hpp"
#include "polygrain/contact/paper_law.hpp"  // not needed here; kept for code that reached paper_law through this header
#include "polygrain/core/body_store.hpp"
#include "polygrain/core/vec2.hpp"
#include "polygrain/core/error.hpp"
#include "polygrain/detail/format.hpp"
#include "polygrain/integrate/stability_limits.hpp"

namespace polygrain::engine {

/// The rates of a linear(ised) contact (kn, kt, γn, γt): contact/contact_rates.hpp. Also named here, where it
/// was first defined, so that engine::contact_rates<S> keeps working.
using contact::contact_rates;

template <class S>
struct time_step_advice {
  S omega_max{};            ///< estimated highest angular frequency of the contact network, 1/s
  S gamma_max{};            ///< estimated highest decay rate of its dampers, 1/s
  S dt_critical{};          ///< min(ω·dt limit / ω_max, γ·dt limit / γ_max)
  bool damping_bound = false;  ///< true when the dampers, not the springs, set dt_critical
  bool from_contacts = false;  ///< estimated from the contact network (else from bounding radii)
  /// The dt to run at: dt_critical from bounding radii (already conservative), half of it from the contact
  /// network, whose rates grow as contacts close during a run (measured: docs/integrators.md).
  S dt_recommended{};
  std::string summary() const {
    return polygrain::detail::concat("dt_critical = ", dt_critical, ", dt_recommended = ", dt_recommended, " (", damping_bound ? "damping" : "stiffness",
                                     "-bound: omega_max = ", omega_max, " 1/s, gamma_max = ", gamma_max, " 1/s; ",
                                     from_contacts ? "from the contact network" : "from bounding radii", ")");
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
namespace detail {

template <class S>
void check_rates(contact_rates<S> const& rates, S coordination) {
  if (!(rates.kn >= 0 && rates.kt >= 0 && rates.gamma_n >= 0 && rates.gamma_t >= 0 && coordination > 0))
    throw invalid_argument(polygrain::detail::concat("advise_time_step: rates must be >= 0 and coordination > 0, got kn = ",
                                                     rates.kn, ", kt = ", rates.kt, ", gamma_n = ", rates.gamma_n,
                                                     ", gamma_t = ", rates.gamma_t, ", z = ", coordination));
}

/// dt_recommended / dt_critical for the network estimate: the worst measured ratio of the largest dt stable
/// for 40 t_s to the network's limit at t = 0 was 0.53 (21 cases, docs/integrators.md); 0.5 is below all, by 6 % in the worst case.
inline constexpr double network_safety = 0.5;

template <class Integrator, class S>
time_step_advice<S> finish_advice(S omega2, S gamma, bool from_contacts) {
  time_step_advice<S> a;
  a.omega_max = std::sqrt(omega2);
  a.gamma_max = gamma;
  using limits = integrate::stability_limits<Integrator>;
  S const by_stiffness = a.omega_max > 0 ? S(limits::omega_dt) / a.omega_max : S(INFINITY);
  S const by_damping = a.gamma_max > 0 ? S(limits::gamma_dt) / a.gamma_max : S(INFINITY);
  a.dt_critical = std::min(by_stiffness, by_damping);
  a.damping_bound = by_damping < by_stiffness;
  a.from_contacts = from_contacts;
  a.dt_recommended = from_contacts ? a.dt_critical * S(network_safety) : a.dt_critical;
  return a;
}

}  // namespace detail

/// One contact as the network estimate sees it: the pair and its geometry (normal n̂ from i to j, branch
/// vectors from each centroid to the contact point).
template <class S>
struct contact_lever {
  std::uint32_t i{}, j{};
  vec2<S> normal{}, branch_i{}, branch_j{};
};

/// The estimate from the contact network: the highest frequency and decay rate of the linearised packing,
/// the largest eigenvalues of M⁻¹K and M⁻¹C with K = Σ_c kn J_nᵀJ_n + kt J_tᵀJ_t and
/// C = Σ_c m_eff (γn J_nᵀJ_n + γt J_tᵀJ_t), J_n (J_t) the row that maps the 3 + 3 velocities of the pair to
/// the relative normal (tangential) velocity at the contact point, with the real lever arms ℓ × n̂, ℓ × t̂,
/// and m_eff = 1/(1/m_i + 1/m_j) as the engine's dashpots use. Both eigenvalues come from power iteration on
/// the mass-scaled symmetric matrices (Rayleigh quotient converged to 1e-6, at most 2000 products of O(contacts)
/// each). Prescribed degrees of freedom (inv_mass or inv_inertia 0) do not move and drop out.
///
/// This is the limit of the network as it is now, not a bound for the whole run: contacts that close later
/// (compression, rearrangement) raise the rates. Measured on 7 packings and 3 integrators, the largest dt
/// stable for 40 t_s is 0.53–1.00 × this estimate (docs/integrators.md, "The time-step advisor"):
/// dt_recommended is half of it, and the blow-up guard (engine/blow_up_guard.hpp) catches what the network
/// does later.
template <class Integrator, class S>
time_step_advice<S> advise_time_step(body_store<S> const& bodies, std::vector<contact_lever<S>> const& contacts,
                                     contact_rates<S> const& rates) {
  detail::check_rates(rates, S(1));
  // One row per contact and direction: the 6 entries of u = M^(−1/2) Jᵀ on the dofs 3i, 3i+1, 3i+2, 3j, ...
  struct row {
    std::array<std::size_t, 6> dof;
    std::array<S, 6> u;
    S k, g;
  };
  std::vector<row> rows;
  rows.reserve(2 * contacts.size());
  for (auto const& c : contacts) {
    if (c.i >= bodies.size() || c.j >= bodies.size())
      throw invalid_argument(polygrain::detail::concat("advise_time_step: contact (", c.i, ", ", c.j,
                                                       ") names a body beyond the ", bodies.size(), " of the store"));
    S const sm_i = std::sqrt(bodies.inv_mass[c.i]), sm_j = std::sqrt(bodies.inv_mass[c.j]);
    S const si_i = std::sqrt(bodies.inv_inertia[c.i]), si_j = std::sqrt(bodies.inv_inertia[c.j]);
    S const inv = bodies.inv_mass[c.i] + bodies.inv_mass[c.j];
    S const m_eff = inv > 0 ? 1 / inv : S(0);
    std::size_t const a = 3 * std::size_t(c.i), b = 3 * std::size_t(c.j);
    for (int d = 0; d < 2; ++d) {
      vec2<S> const e = d == 0 ? c.normal : perp(c.normal);
      rows.push_back({{a, a + 1, a + 2, b, b + 1, b + 2},
                      {e.x() * sm_i, e.y() * sm_i, cross(c.branch_i, e) * si_i, -e.x() * sm_j, -e.y() * sm_j,
                       -cross(c.branch_j, e) * si_j},
                      d == 0 ? rates.kn : rates.kt,
                      m_eff * (d == 0 ? rates.gamma_n : rates.gamma_t)});
    }
  }
  auto largest = [&](bool damping) {
    std::size_t const n = 3 * bodies.size();
    std::vector<S> x(n), y(n);
    for (std::size_t k = 0; k < n; ++k) x[k] = S(1) + S(k % 7) / S(7);  // deterministic, not orthogonal to much
    S lambda = 0;
    for (int it = 0; it < 2000; ++it) {
      S norm2 = 0;
      for (S v : x) norm2 += v * v;
      if (!(norm2 > 0)) return S(0);
      S const scale = 1 / std::sqrt(norm2);
      for (S& v : x) v *= scale;
      std::fill(y.begin(), y.end(), S(0));
      for (auto const& r : rows) {
        S dot = 0;
        for (int q = 0; q < 6; ++q) dot += r.u[q] * x[r.dof[q]];
        S const w = (damping ? r.g : r.k) * dot;
        for (int q = 0; q < 6; ++q) y[r.dof[q]] += w * r.u[q];
      }
      S rayleigh = 0;
      for (std::size_t k = 0; k < n; ++k) rayleigh += x[k] * y[k];
      bool const converged = std::abs(rayleigh - lambda) <= S(1e-6) * rayleigh;
      lambda = rayleigh;
      x.swap(y);
      if (converged && it > 10) break;
    }
    return lambda;
  };
  return detail::finish_advice<Integrator>(largest(false), largest(true), true);
}

/// The estimate before any contact exists, from bounding radii (conservative; see below).
template <class Integrator, class S>
time_step_advice<S> advise_time_step(body_store<S> const& bodies, std::vector<S> const& radii,
                                     contact_rates<S> const& rates, S coordination = S(6)) {
  detail::check_rates(rates, coordination);
  S omega2 = 0, gamma = 0;
  S const k = rates.kn + rates.kt, g = coordination / 2 * (rates.gamma_n + rates.gamma_t);
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    if (bodies.inv_mass[i] == 0) continue;
    S const r = i < radii.size() ? radii[i] : S(0);
    S const lever = bodies.inv_inertia[i] > 0 ? bodies.mass[i] * r * r * bodies.inv_inertia[i] : S(0);  // m r²/I
    omega2 = std::max(omega2, coordination * k * bodies.inv_mass[i] * std::max(S(1), lever));
    gamma = std::max(gamma, g * std::max(S(1), lever));
  }
  return detail::finish_advice<Integrator>(omega2, gamma, false);
}

/// The rates of any law that reports them: law.rates(), the optional member of the ContactLaw contract
/// (docs/concepts/contact_law.md, "Optional: rates"; detected by contact::has_rates_v<Law>). The library's laws
/// have it: paper_law gives {kn, kt, γn, γt} of its parts, frictionless_law {kn, 0, γn, 0}, and any
/// composite_law whose parts all have rates() the sum of theirs. A law without it fails to compile here with
/// the message below; build contact_rates<S>{kn, kt, gamma_n, gamma_t} by hand for such a law instead.
template <class Law>
auto rates_of(Law const& law) {
  static_assert(contact::has_rates_v<Law>,
                "rates_of(law): the law has no member `contact_rates<S> rates() const` (S = its scalar_type); add "
                "one returning its kn, kt, gamma_n, gamma_t (docs/concepts/contact_law.md, section \"Optional: "
                "rates\"), give every part of a composite_law a rates() member, or pass "
                "contact_rates<S>{kn, kt, gamma_n, gamma_t} by hand");
  if constexpr (contact::has_rates_v<Law>)
    return law.rates();
  else
    return contact_rates<double>{};  // not reached: keeps the static_assert the only error
}

}  // namespace polygrain::engine
