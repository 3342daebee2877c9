// SPDX-License-Identifier: MIT
// contact_rates<S>: the stiffnesses and damping rates of a linear(ised) contact, what a law reports through its
// optional rates() member (docs/concepts/contact_law.md, "Optional: rates") and what the time-step advisor, the
// energy ledger and the blow-up guard read.
#pragma once

namespace polygrain::contact {

/// For a contact whose force is (or is linearised as)
///     fn = kn·δ + γn·m_eff·v_n,   ft = kt·Δx_t + γt·m_eff·v_t      (δ = A/L_c, the mean overlap depth)
/// kn, kt are stiffnesses (force per unit thickness per unit displacement: Pa in 2D) and γn, γt the rates (1/s)
/// of the dashpots γ·m_eff·v. All ≥ 0; kt = 0 and γ = 0 mean "no such spring / dashpot". A nonlinear law
/// reports the slopes at the deformation it expects (the advisor's limit scales as 1/√k, so the stiffest
/// slope of the run is the safe choice).
template <class S>
struct contact_rates {
  S kn{}, kt{}, gamma_n{}, gamma_t{};
};

}  // namespace polygrain::contact
