// SPDX-License-Identifier: MIT
// contact_kinematics<S>: the relative motion at a contact point, in the pair's canonical frame.
#pragma once

namespace polygrain::contact {

/// v^c = v_i − v_j + ω_i × ℓ_i − ω_j × ℓ_j (docs/model.md §1.4, errata 12): the velocity of i relative to j at x_c.
template <class S>
struct contact_kinematics {
  S vn{};     ///< v^c·n̂: > 0 when the bodies approach
  S vt{};     ///< v^c·t̂
  S m_eff{};  ///< effective mass m = (1/m_i + 1/m_j)⁻¹ (m_i for a contact with a fixed body)
};

}  // namespace polygrain::contact
