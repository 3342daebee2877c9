// SPDX-License-Identifier: MIT
// energy_ledger<S>: an observer, called after every step, that books the energy of a run: kinetic and elastic
// energy (state functions), viscous and frictional dissipation and external work (path integrals), and the
// imbalance of the sum, split into its sources (integration, non-conservative normal law, tangential update).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "polygrain/contact/contact_table.hpp"
#include "polygrain/core/error.hpp"
#include "polygrain/core/vec2.hpp"
#include "polygrain/detail/format.hpp"
#include "polygrain/engine/time_step_advisor.hpp"

namespace polygrain::engine {

/// Books, per observation (after each step, docs/energy.md):
///
///     E_kin  = Σ ½ m v² + ½ I ω²                 over the free degrees of freedom (state function)
///     E_n    = Σ_c (F_n^e)² / (2 kn)             = ½ kn (A/L_c)² for the paper's law (state function)
///     E_t    = Σ_c (F_t^e)² / (2 kt)             = ½ kt Δx_t² (state function)
///     D_visc = ∫ Σ_c (fn − F_n^e) v_n + (ft − F_t^e) v_t dt          (trapezoidal rule)
///     D_fric = Σ_steps Σ_sliding ½ kt (ξ*² − ξ²),  ξ* = ξ_prev + v_t dt the trial, ξ the capped Δx_t
///     W_ext  = W_grav + W_bnd + W_user: gravity (−ΔΦ, exact), the work the prescribed degrees of freedom do
///              through the contacts, and ∫ of the power the caller passes to observe() (trapezoidal)
///
/// and imbalance = [E_kin + E_n + E_t + D_visc + D_fric − W_ext](now) − (same at the first observation).
///
/// What a law must provide: fn_elastic and ft_elastic in its contact_force (the ledger takes the viscous part
/// as the rest of fn, ft), an elastic normal force linear in an effective depth with slope kn (E_n above is
/// its energy only then), a tangential spring F_t^e = kt·ξ whose history ξ is updated as ξ += v_t dt and capped
/// by return mapping (the sliding flag marks the capped steps), and the rates kn, kt (contact_rates; for the
/// paper's law rates_of(sim.law())). Everything is read from simulation::contacts() and bodies(): the ledger
/// does not need the law's history type.
///
/// The reference is the first observation: call observe() right after the first step (or any step) and then
/// after every step; a skipped step is an error. Gravity is read from simulation::gravity() at the first
/// observation (set_gravity() is for fields applied some other way, e.g. by a driver).
template <class S = double>
class energy_ledger {
 public:
  using scalar_type = S;
  using point_type = vec2<S>;

  /// Needs kn > 0 and kt ≥ 0 (kt = 0: no tangential spring), finite. Throws invalid_argument otherwise.
  explicit energy_ledger(contact_rates<S> const& rates) : m_kn(rates.kn), m_kt(rates.kt) {
    if (!(m_kn > 0) || !std::isfinite(m_kn))
      throw invalid_argument(polygrain::detail::concat("energy_ledger: kn must be finite and > 0, got ", m_kn));
    if (!(m_kt >= 0) || !std::isfinite(m_kt))
      throw invalid_argument(polygrain::detail::concat("energy_ledger: kt must be finite and >= 0, got ", m_kt));
  }

  /// A uniform field not set through simulation::set_gravity (which the ledger reads by itself). Before the
  /// first observation only: its work is booked as −ΔΦ from the first observed positions.
  void set_gravity(point_type const& g) {
    if (!g.allFinite()) throw invalid_argument("energy_ledger::set_gravity: the field must be finite");
    if (m_observations > 0)
      throw invalid_argument("energy_ledger::set_gravity: set the field before the first observation");
    m_extra_gravity = g;
  }

  /// Books the step that sim has just taken with time step dt. external_power: the power (W per unit
  /// thickness) of forces the ledger does not see at the observed state — a boundary driver's add_forces, a
  /// user force — integrated with the trapezoidal rule (pass the same callback's value every step).
  template <class Sim>
  void observe(Sim const& sim, S dt, S external_power = S(0)) {
    if (!(dt > 0) || !std::isfinite(dt))
      throw invalid_argument(polygrain::detail::concat("energy_ledger::observe: dt must be finite and > 0, got ", dt));
    if (!std::isfinite(external_power))
      throw invalid_argument(polygrain::detail::concat("energy_ledger::observe: external_power must be finite, got ",
                                                       external_power));
    std::uint64_t const steps = sim.step_count();
    if (m_observations > 0 && steps != m_last_step + 1)
      throw invalid_argument(polygrain::detail::concat(
          "energy_ledger::observe: expected an observation after every step: the last one was after step ",
          m_last_step, ", this one after step ", steps));
    if (m_observations == 0) m_gravity = m_extra_gravity + sim.gravity().value_or(point_type::Zero());
    auto const& b = sim.bodies();
    auto const& contacts = sim.contacts();

    // State functions.
    S kinetic = 0, weight = 0;  // weight: Σ m g·x over free translations, the gravity potential is −weight
    for (std::size_t i = 0; i < b.size(); ++i) {
      if (b.inv_mass[i] != 0) {
        kinetic += S(0.5) * b.mass[i] * b.v[i].squaredNorm();
        weight += b.mass[i] * m_gravity.dot(b.x[i]);
      }
      if (b.inv_inertia[i] != 0) kinetic += S(0.5) * b.inertia[i] * b.omega[i] * b.omega[i];
    }
    S elastic_n = 0, elastic_t = 0;
    // Powers at the observed state, and the frictional loss of this step.
    S p_n = 0, p_t = 0, p_visc = 0, p_bnd = 0, friction = 0;
    m_next_keys.clear();
    m_next_xi.clear();
    std::size_t previous = 0;
    for (auto const& r : contacts) {
      std::uint32_t const i = contact::first_of(r.key), j = contact::second_of(r.key);
      auto const& g = r.geometry;
      auto const& f = r.force;
      // The engine's formula for v^c (velocity of i relative to j at x_c); here with the corrected velocities.
      point_type const vi = b.v[i] + b.omega[i] * perp(g.branch_i);
      point_type const vj = b.v[j] + b.omega[j] * perp(g.branch_j);
      point_type const vc = vi - vj;
      S const vn = vc.dot(g.normal), vt = vc.dot(g.tangent);
      elastic_n += f.fn_elastic * f.fn_elastic / (2 * m_kn);
      p_n += f.fn_elastic * vn;
      p_t += f.ft_elastic * vt;
      p_visc += (f.fn - f.fn_elastic) * vn + (f.ft - f.ft_elastic) * vt;
      // Contact force on i (−fn n̂ − ft t̂ at x_c) and on j (the opposite): the power it puts into the
      // prescribed degrees of freedom is taken out of the system by the driver of those bodies.
      point_type const F = -f.fn * g.normal - f.ft * g.tangent;
      p_bnd += prescribed_power(b, i, F, g.branch_i) + prescribed_power(b, j, point_type(-F), g.branch_j);
      if (m_kt > 0) {
        S const xi = f.ft_elastic / m_kt;
        elastic_t += S(0.5) * m_kt * xi * xi;
        while (previous < m_keys.size() && m_keys[previous] < r.key) ++previous;
        S const xi_prev = (previous < m_keys.size() && m_keys[previous] == r.key) ? m_xi[previous] : S(0);
        if (f.sliding && m_observations > 0) {
          S const trial = xi_prev + vt * dt;
          friction += S(0.5) * m_kt * (trial * trial - xi * xi);
        }
        m_next_keys.push_back(r.key);
        m_next_xi.push_back(xi);
      }
    }
    p_bnd = -p_bnd;

    if (m_observations == 0) {
      m_kinetic0 = kinetic;
      m_elastic_n0 = elastic_n;
      m_elastic_t0 = elastic_t;
      m_weight0 = weight;
    } else {
      S const h = dt / 2;
      m_work_n += h * (m_p_n + p_n);
      m_work_t += h * (m_p_t + p_t);
      m_viscous += h * (m_p_visc + p_visc);
      m_boundary += h * (m_p_bnd + p_bnd);
      m_user += h * (m_p_user + external_power);
      m_friction += friction;
    }
    m_kinetic = kinetic;
    m_elastic_n = elastic_n;
    m_elastic_t = elastic_t;
    m_gravity_work = weight - m_weight0;
    m_p_n = p_n;
    m_p_t = p_t;
    m_p_visc = p_visc;
    m_p_bnd = p_bnd;
    m_p_user = external_power;
    m_keys.swap(m_next_keys);
    m_xi.swap(m_next_xi);
    m_last_step = steps;
    ++m_observations;
  }

  /// Forgets every observation: the next one becomes the reference (and reads sim.gravity() again). Keeps the
  /// rates and the field given to set_gravity().
  void reset() {
    S const kn = m_kn, kt = m_kt;
    point_type const extra = m_extra_gravity;
    *this = energy_ledger(contact_rates<S>{kn, kt, S(0), S(0)});
    m_extra_gravity = extra;
  }

  std::uint64_t observations() const noexcept { return m_observations; }

  // State functions at the last observation.
  S kinetic() const noexcept { return m_kinetic; }
  S elastic_normal() const noexcept { return m_elastic_n; }
  S elastic_tangential() const noexcept { return m_elastic_t; }
  /// E_kin + E_n + E_t at the last observation.
  S mechanical() const noexcept { return m_kinetic + m_elastic_n + m_elastic_t; }
  /// The same at the first observation.
  S initial_mechanical() const noexcept { return m_kinetic0 + m_elastic_n0 + m_elastic_t0; }

  // Path integrals since the first observation.
  S viscous_dissipation() const noexcept { return m_viscous; }
  S frictional_dissipation() const noexcept { return m_friction; }
  S gravity_work() const noexcept { return m_gravity_work; }
  S boundary_work() const noexcept { return m_boundary; }
  S user_work() const noexcept { return m_user; }
  S external_work() const noexcept { return m_gravity_work + m_boundary + m_user; }
  /// ∫ Σ F_n^e v_n dt and ∫ Σ F_t^e v_t dt: the work the elastic forces took from the bodies.
  S normal_elastic_work() const noexcept { return m_work_n; }
  S tangential_elastic_work() const noexcept { return m_work_t; }

  /// [E_kin + E_n + E_t + D_visc + D_fric − W_ext] − its value at the first observation; 0 for an exact
  /// integration of a conservative law. It is the sum of the three residuals below.
  S imbalance() const noexcept {
    return mechanical() - initial_mechanical() + m_viscous + m_friction - external_work();
  }
  /// ΔE_kin + W_n + W_t + D_visc − W_ext: the work–kinetic-energy theorem, violated only by the integrator,
  /// the trapezoidal quadrature and the predicted-vs-corrected state of the contacts.
  S integration_residual() const noexcept {
    return m_kinetic - m_kinetic0 + m_work_n + m_work_t + m_viscous - external_work();
  }
  /// ΔE_n − W_n: what the normal law is short of a potential (0 if kn·A/L_c were a gradient), plus the
  /// energy left in contacts when they open.
  S normal_law_residual() const noexcept { return m_elastic_n - m_elastic_n0 - m_work_n; }
  /// ΔE_t + D_fric − W_t: the error of the one-sided update Δx_t += v_t dt, plus the energy left in tangential
  /// springs when contacts open.
  S tangential_residual() const noexcept { return m_elastic_t - m_elastic_t0 + m_friction - m_work_t; }

  /// The scale of the relative imbalance: the larger of the mechanical energy at the first observation and
  /// the energy dissipated or exchanged since (D_visc + D_fric + |W_ext|).
  S reference_energy() const noexcept {
    S const exchanged = m_viscous + m_friction + std::abs(external_work());
    return std::max(initial_mechanical(), exchanged);
  }
  /// |imbalance| / reference_energy() (0 when nothing has been booked).
  S relative_imbalance() const noexcept {
    S const ref = reference_energy();
    return ref > 0 ? std::abs(imbalance()) / ref : S(0);
  }

 private:
  // Power of force F applied at branch ℓ of body k into k's prescribed degrees of freedom.
  template <class Bodies>
  static S prescribed_power(Bodies const& b, std::uint32_t k, point_type const& F, point_type const& branch) noexcept {
    S p = 0;
    if (b.inv_mass[k] == 0) p += F.dot(b.v[k]);
    if (b.inv_inertia[k] == 0) p += cross(branch, F) * b.omega[k];
    return p;
  }

  S m_kn, m_kt;
  point_type m_extra_gravity = point_type::Zero();  // set_gravity(): a field not set through the simulation
  point_type m_gravity = point_type::Zero();        // the whole field, fixed at the first observation
  std::uint64_t m_observations = 0, m_last_step = 0;
  S m_kinetic = 0, m_elastic_n = 0, m_elastic_t = 0;
  S m_kinetic0 = 0, m_elastic_n0 = 0, m_elastic_t0 = 0, m_weight0 = 0;
  S m_viscous = 0, m_friction = 0, m_gravity_work = 0, m_boundary = 0, m_user = 0, m_work_n = 0, m_work_t = 0;
  S m_p_n = 0, m_p_t = 0, m_p_visc = 0, m_p_bnd = 0, m_p_user = 0;  // powers at the last observation
  std::vector<contact::pair_key> m_keys, m_next_keys;            // sliding-contact bookkeeping, key order
  std::vector<S> m_xi, m_next_xi;                                // Δx_t = F_t^e / kt at the last observation
};

}  // namespace polygrain::engine

namespace polygrain {
using engine::energy_ledger;
}
