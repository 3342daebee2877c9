// SPDX-License-Identifier: MIT
// contact_force<S>: what a contact law returns. The force on body i is −fn·n̂ − ft·t̂ (on j the opposite),
// applied at x_c; the engine computes the torques from the branch vectors.
#pragma once

namespace polygrain::contact {

template <class S>
struct contact_force {
  S fn{};                ///< normal component, > 0 repulsive (elastic plus viscous)
  S ft{};                ///< tangential component (elastic plus viscous); the force on i is −ft·t̂
  S fn_elastic{};        ///< elastic part of fn (kn·A/L_c for the paper's law): the Coulomb bound's reference
  S ft_elastic{};        ///< elastic part of ft (kt·Δx_t for the paper's law)
  bool sliding = false;  ///< the Coulomb cap was active this step
};

}  // namespace polygrain::contact
