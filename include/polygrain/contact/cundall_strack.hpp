// SPDX-License-Identifier: MIT
// cundall_strack<S>: the tangential spring of Cundall & Strack with the return-mapping Coulomb cap (targets
// §1.4, errata 13–14), a contact-law part. Its history is the scalar elastic displacement Δx_t along t̂.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "polygrain/contact/contact_force.hpp"
#include "polygrain/contact/contact_geometry.hpp"
#include "polygrain/contact/contact_kinematics.hpp"
#include "polygrain/contact/detail/validate.hpp"
#include "polygrain/core/error.hpp"
#include "polygrain/detail/format.hpp"

namespace polygrain::contact {

/// Per step, with F_n^e the elastic normal force added by the normal part before this one:
///
///     Δx_t ← Δx_t + v_t·dt
///     if kt·|Δx_t| > μ·F_n^e:  Δx_t ← sign(Δx_t)·μ·F_n^e / kt        (return mapping: the contact slides)
///     ft_elastic = kt·Δx_t;   sliding ⇔ clamped or |kt·Δx_t| ≥ (1 − ε_s)·μ·F_n^e
///
/// The paper's literal Θ-gate (add v_t·dt only while kt|Δx_t| < μF_n^e) would leave a sliding contact frozen
/// at the cap when v_t reverses, so it could never re-stick (errata 14); the return mapping unloads at once.
/// The cap uses the magnitude F_n^e ≥ 0 (errata 13; a negative F_n^e, from a cohesive normal part, caps at 0).
/// ε_s = 1e-9 (targets §1.4), raised to 8 ulps for float, where 1 − 1e-9 rounds to 1.
///
/// μ = +∞ is the no-slip mode of Calvetti et al. (targets §1.10): the cap is skipped (no ∞·0 = NaN when
/// F_n^e = 0), sliding is always false, and the histories are kept, so a clone of a state can switch modes.
///
/// Swap rule: Δx_t is a scalar along t̂. Swapping i and j reverses both v^c and t̂, so v_t, Δx_t and ft are
/// unchanged while the force vector −ft·t̂ flips, as it must: the history needs no transform.
template <class S = double>
class cundall_strack {
 public:
  using scalar_type = S;
  struct history_type {
    S xi_t{};  ///< Δx_t: elastic tangential displacement along t̂ (0 at a fresh contact)
  };
  static constexpr bool has_friction = true;

  /// Tolerance of the sliding flag.
  static constexpr S sliding_tolerance = std::max(S(1e-9), 8 * std::numeric_limits<S>::epsilon());

  /// Throws invalid_argument unless kt is finite and ≥ 0 and μ ≥ 0 (μ = +∞: the no-slip mode).
  cundall_strack(S kt, S mu) : m_kt(detail::require_nonnegative("cundall_strack", "kt", kt)), m_mu(check_mu(mu)) {}

  S kt() const noexcept { return m_kt; }
  S mu() const noexcept { return m_mu; }
  /// Calvetti's mode: μ = +∞, never slides.
  bool no_slip() const noexcept { return m_mu == std::numeric_limits<S>::infinity(); }

  /// A copy with another friction coefficient (e.g. +∞ for a Calvetti probe on a clone).
  cundall_strack with_mu(S mu) const { return cundall_strack(m_kt, mu); }

  void contribute(contact_geometry<S> const&, contact_kinematics<S> const& k, history_type& h, S dt,
                  contact_force<S>& f) const noexcept {
    h.xi_t += k.vt * dt;
    bool sliding = false;
    if (!no_slip()) {
      S const cap = m_mu * std::max(f.fn_elastic, S(0));
      if (m_kt * std::abs(h.xi_t) > cap) {  // implies kt > 0 and xi_t ≠ 0: the division is safe
        h.xi_t = std::copysign(cap / m_kt, h.xi_t);
        sliding = true;
      } else {
        sliding = std::abs(m_kt * h.xi_t) >= (S(1) - sliding_tolerance) * cap;
      }
    }
    S const fe = m_kt * h.xi_t;
    f.ft_elastic += fe;
    f.ft += fe;
    f.sliding = f.sliding || sliding;
  }

  template <class T>
  cundall_strack<T> with_scalar() const {
    return cundall_strack<T>(T(m_kt), T(m_mu));
  }

 private:
  static S check_mu(S mu) {
    if (!(mu >= S(0)))  // also rejects NaN
      throw invalid_argument(
          polygrain::detail::concat("cundall_strack: mu must be >= 0 (or +inf for the no-slip mode), got ", mu));
    return mu;
  }

  S m_kt;
  S m_mu;
};

}  // namespace polygrain::contact
