// SPDX-License-Identifier: MIT
// relaxation_criteria<S>: when a sample held at constant boundary stress counts as relaxed (docs/model.md §4): boundary
// strain drift, unbalanced force and kinetic energy below thresholds, with a cap on the time spent.
#pragma once

namespace polygrain::protocol {

/// Times are in units of t_s. All three criteria must hold at a check, at least min_time after the start.
/// Defaults follow docs/model.md §4 where it gives numbers; the drift tolerance is absolute (a strain), to be set
/// ≪ the smallest plastic strain being measured (§4: 1e-3 × min |dε^p|). relax() applies each of the three at
/// least at its round-off floor (protocol::relaxation_floors: ε of the scalar type, the coordinates' magnitude X,
/// the mean body size ℓ and the mean overlap depth), so the absolute drift bound becomes max(strain_drift,
/// 8 ε·X/ℓ): 1.8e-14 in double at X = 10 ℓ, 9.5e-6 in float.
template <class S = double>
struct relaxation_criteria {
  S min_time = 0;           ///< relax at least this long (t_s)
  S window = 20;            ///< the drift window and the interval between checks (t_s)
  S strain_drift = 1e-9;    ///< max |Δε_ij| of the boundary strain over the last window
  S unbalanced_force = 1e-6;  ///< max_i |F_i| / ⟨f_n⟩ (F_i: the net force on body i)
  S kinetic_energy = 1e-12;   ///< kinetic energy / elastic energy estimate Σ_c ½ f_n A/L_c
  S max_time = 1e5;         ///< the cap (t_s): stop there and flag the result as not converged
  /// relax() refuses (numerical_error) a state whose contact forces the scalar type resolves only to a relative
  /// error above this (boundary::stress_error_factor·ε·X/δ̄; boundary/stress_resolution.hpp).
  S max_stress_error = S(1e-2);
};

}  // namespace polygrain::protocol
