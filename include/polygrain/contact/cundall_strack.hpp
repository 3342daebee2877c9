// SPDX-License-Identifier: MIT
// cundall_strack<S>: the tangential spring of Cundall & Strack with the return-mapping Coulomb cap (docs/model.md
// §1.4, errata 13–14), a contact-law part; optionally the paper's literal Θ-gate reading (friction_reading). Its
// history is the scalar elastic displacement Δx_t along t̂.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "polygrain/contact/contact_force.hpp"
#include "polygrain/contact/contact_geometry.hpp"
#include "polygrain/contact/contact_kinematics.hpp"
#include "polygrain/contact/contact_rates.hpp"
#include "polygrain/contact/detail/validate.hpp"
#include "polygrain/contact/friction_reading.hpp"
#include "polygrain/core/error.hpp"
#include "polygrain/detail/format.hpp"

namespace polygrain::contact {

/// Per step, with F_n^e the elastic normal force added by the normal part before this one:
///
///     Δx_t ← Δx_t + v_t·dt
///     if kt·|Δx_t| > μ·F_n^e:  Δx_t ← sign(Δx_t)·μ·F_n^e / kt        (return mapping: the contact slides)
///     ft_elastic = kt·Δx_t;   sliding ⇔ clamped or |kt·Δx_t| ≥ (1 − ε_s)·μ·F_n^e
///
/// This is friction_reading::return_mapping, the default (docs/model.md erratum 14): a sliding contact unloads as
/// soon as v_t reverses.
///
/// friction_reading::theta_gate is the paper's Eq. (friction) read literally, Δx_t = ∫ v_t Θ(μF_n^e − |f_t^e|) dt'
/// with Θ the Heaviside step and the gate evaluated on the state at the start of the step (f_t^e = kt·Δx_t of
/// the previous step, F_n^e of this step):
///
///     if kt·|Δx_t| < μ·F_n^e:   Δx_t ← Δx_t + v_t·dt                          (gate open: integrate)
///                               if kt·|Δx_t| > μ·F_n^e:  Δx_t ← sign(Δx_t)·μ·F_n^e / kt   (stop at the cap)
///     else (gate closed):       if kt·|Δx_t| > μ·F_n^e:  Δx_t ← sign(Δx_t)·μ·F_n^e / kt   (F_n^e shrank)
///                               v_t·dt is NOT added, whatever its sign
///
/// Why this is the literal reading: the integrand is v_t·Θ(μf_n^e − |f_t^e|), so v_t contributes only while
/// |f_t^e| < μf_n^e, with no condition on the sign of v_t. Once |f_t^e| = μf_n^e the integrand is zero for either
/// sign of v_t, so nothing in the equation lets Δx_t decrease again: the text's "keeping this force constant when
/// |f_t^e| = μf_n^e" taken at its word. A step that crosses the cap inside the gate is stopped at the cap, which
/// is where the continuous integral stops (the integrand switches off there). The only way back below the cap is
/// a rise of F_n^e, which reopens the gate; a fall of F_n^e lowers the cap and clamps Δx_t to it, so that the
/// force never exceeds μF_n^e (|f_t^e| ≤ μf_n^e is the paper's own bound). Θ(0) = 0: a contact exactly on the
/// cap is held (the "sliding condition ... when |f_t^e| = μ f_n^e"). While the contact sticks (kt|Δx_t| stays
/// below the cap) both readings are the same arithmetic, bit for bit; they differ only after the cap is reached.
/// Consequence (docs/model.md erratum 14): a contact that reached the cap keeps pushing in the old direction when
/// its slip reverses and never re-sticks at constant F_n^e. The conformance kit's slide_saturates check rejects it.
///
/// Both readings: the sliding flag is "clamped or |kt·Δx_t| ≥ (1 − ε_s)·μ·F_n^e" after the update (a held
/// contact is on the cap, so it slides).
/// The cap uses the magnitude F_n^e ≥ 0 (docs/model.md erratum 13; a negative F_n^e, from a cohesive normal part,
/// caps at 0).
/// ε_s = 1e-9 (docs/model.md §1.4), raised to 8 ulps for float, where 1 − 1e-9 rounds to 1.
///
/// μ = +∞ is the no-slip mode of Calvetti et al. (docs/model.md §1.10): the cap is skipped (no ∞·0 = NaN when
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
  cundall_strack(S kt, S mu, friction_reading reading = friction_reading::return_mapping)
      : m_kt(detail::require_nonnegative("cundall_strack", "kt", kt)), m_mu(detail::require_friction_coefficient("cundall_strack", "mu", mu, "the no-slip mode")), m_reading(reading) {}

  S kt() const noexcept { return m_kt; }
  S mu() const noexcept { return m_mu; }
  friction_reading reading() const noexcept { return m_reading; }
  /// Its share of the contact's rates (contact_rates.hpp): the tangential stiffness kt of the sticking spring
  /// (a sliding contact is softer, so kt bounds the stiffness from above, which is what the advisor needs).
  contact_rates<S> rates() const noexcept { return {S(0), m_kt, S(0), S(0)}; }
  /// Calvetti's mode: μ = +∞, never slides.
  bool no_slip() const noexcept { return m_mu == std::numeric_limits<S>::infinity(); }

  /// A copy with another friction coefficient (e.g. +∞ for a Calvetti probe on a clone), same reading.
  cundall_strack with_mu(S mu) const { return cundall_strack(m_kt, mu, m_reading); }
  /// A copy with another reading of Eq. (friction), same kt and μ.
  cundall_strack with_reading(friction_reading reading) const { return cundall_strack(m_kt, m_mu, reading); }

  void contribute(contact_geometry<S> const&, contact_kinematics<S> const& k, history_type& h, S dt,
                  contact_force<S>& f) const noexcept {
    bool sliding = false;
    if (no_slip()) {
      h.xi_t += k.vt * dt;
    } else {
      S const cap = m_mu * std::max(f.fn_elastic, S(0));
      // Θ-gate: integrate only while below the cap (checked on the history before the update, Θ(0) = 0).
      if (m_reading == friction_reading::return_mapping || m_kt * std::abs(h.xi_t) < cap) h.xi_t += k.vt * dt;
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
    return cundall_strack<T>(T(m_kt), T(m_mu), m_reading);
  }

 private:
  S m_kt;
  S m_mu;
  friction_reading m_reading;
};

}  // namespace polygrain::contact
