// SPDX-License-Identifier: MIT
// viscous_damping<S>: the paper's viscous contact forces γn·m·v_n (normal) and γt·m·v_t (tangential), with
// m the effective mass of the pair (docs/model.md §1.4, errata 1), a contact-law part without history.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "polygrain/contact/contact_force.hpp"
#include "polygrain/contact/contact_geometry.hpp"
#include "polygrain/contact/contact_kinematics.hpp"
#include "polygrain/contact/contact_rates.hpp"
#include "polygrain/contact/detail/validate.hpp"
#include "polygrain/contact/empty_history.hpp"

namespace polygrain::contact {

/// Adds γn·m·v_n to fn and γt·m·v_t to ft (not to the elastic parts): the dashpots act while sticking and while
/// sliding alike, since only the elastic tangential force is capped by Coulomb. γ are rates (1/s): the paper
/// sets γn = 1/t_n, γt = 1/t_t. With v_n > 0 when approaching, the normal dashpot resists approach and, during
/// separation, pulls (fn may then be briefly negative: the paper's linear dashpot is not clipped).
///
/// With a finite `total_mu` (default +∞: off, the paper's reading), the Coulomb bound is applied to the total forces
/// as well: after the dashpot, |ft| ≤ total_mu·max(fn, 0) with fn and ft the totals (elastic + viscous), and a contact
/// held at that bound is flagged sliding. It is the alternative reading of where the Coulomb bound acts (docs/model.md
/// §1.4), kept to measure its effect (examples/h0_checks.cpp), not a recommended model: the paper bounds the elastic
/// part only (|f_t^e| ≤ μ f_n^e), which cundall_strack implements. The elastic history is left as the spring made it.
template <class S = double>
class viscous_damping {
 public:
  using scalar_type = S;
  using history_type = empty_history;

  /// Throws invalid_argument unless both rates are finite and ≥ 0 and total_mu ≥ 0 (+∞ allowed).
  viscous_damping(S gamma_n, S gamma_t, S total_mu = std::numeric_limits<S>::infinity())
      : m_gamma_n(detail::require_nonnegative("viscous_damping", "gamma_n", gamma_n)),
        m_gamma_t(detail::require_nonnegative("viscous_damping", "gamma_t", gamma_t)),
        m_total_mu(detail::require_friction_coefficient("viscous_damping", "total_mu", total_mu, "no bound")) {}

  S gamma_n() const noexcept { return m_gamma_n; }
  S gamma_t() const noexcept { return m_gamma_t; }
  /// The Coulomb coefficient of the bound on the total forces (+∞: no such bound).
  S total_mu() const noexcept { return m_total_mu; }
  /// A copy with another bound on the total forces (+∞ removes it, as a Calvetti clone needs).
  viscous_damping with_total_mu(S total_mu) const { return viscous_damping(m_gamma_n, m_gamma_t, total_mu); }

  /// Its share of the contact's rates (contact_rates.hpp): the damping rates γn, γt, no stiffness.
  contact_rates<S> rates() const noexcept { return {S(0), S(0), m_gamma_n, m_gamma_t}; }

  void contribute(contact_geometry<S> const&, contact_kinematics<S> const& k, history_type&, S,
                  contact_force<S>& f) const noexcept {
    f.fn += m_gamma_n * k.m_eff * k.vn;
    f.ft += m_gamma_t * k.m_eff * k.vt;
    if (m_total_mu != std::numeric_limits<S>::infinity()) {
      S const cap = m_total_mu * std::max(f.fn, S(0));
      if (std::abs(f.ft) > cap) {
        f.ft = std::copysign(cap, f.ft);
        f.sliding = true;
      }
    }
  }

  template <class T>
  viscous_damping<T> with_scalar() const {
    return viscous_damping<T>(T(m_gamma_n), T(m_gamma_t), T(m_total_mu));
  }

 private:
  S m_gamma_n;
  S m_gamma_t;
  S m_total_mu;
};

}  // namespace polygrain::contact
