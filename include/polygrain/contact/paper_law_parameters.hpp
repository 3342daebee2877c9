// SPDX-License-Identifier: MIT
// paper_law_parameters<S>: the contact parameters of the paper in its own dimensionless form (kn, ζ, μ, α1, α2,
// plus ρ and ℓ, which fix t_s), with the paper's values as defaults (docs/model.md §1.7, §3; errata 2, 3), and
// the reading of Eq. (friction) (docs/model.md erratum 14).
#pragma once

#include <cmath>

#include "polygrain/contact/friction_reading.hpp"

namespace polygrain::contact {

/// Defaults are the paper's: kn = 160 MPa, ζ = kt/kn = 0.33 (kt = 52.8 MPa), μ = 0.25, α1 = t_n/t_s = 0.1 and
/// α2 = t_t/t_s = 0.5 (the paper's "α2 = 0.1 and α2 = 0.5", docs/model.md erratum 2), and the default material ρ = 2650
/// kg/m³, ℓ = 1 mm (docs/model.md §4). t_s = √(ρℓ²/kn) (errata 3: the paper's √(kn/ρℓ²) has units 1/s; no 2π).
template <class S = double>
struct paper_law_parameters {
  S kn = S(160e6);                  ///< normal stiffness, Pa
  S zeta = S(0.33);                 ///< ζ = kt/kn
  S mu = S(0.25);                   ///< Coulomb friction coefficient (+∞: Calvetti's no-slip mode)
  S alpha1 = S(0.1);                ///< α1 = t_n/t_s, with γn = 1/t_n
  S alpha2 = S(0.5);                ///< α2 = t_t/t_s, with γt = 1/t_t
  S rho = S(2650);                  ///< density, kg/m³ (mass per unit thickness of a mean polygon: ρℓ²)
  S ell = S(1e-3);                  ///< lattice length ℓ, m
  S min_length_fraction = S(1e-9);  ///< guard L_c ≥ fraction·ℓ (docs/model.md §1.3)
  /// The reading of Eq. (friction): the return mapping (default, docs/model.md erratum 14) or the literal Θ-gate, for
  /// checks (contact/cundall_strack.hpp).
  friction_reading friction = friction_reading::return_mapping;
  /// Where the Coulomb bound acts: on the elastic forces only (false: the paper's |f_t^e| ≤ μ f_n^e, the default) or
  /// also on the totals with the dashpots (true: |ft| ≤ μ·max(fn, 0), viscous_damping's total_mu), for checks.
  bool bound_total_force = false;

  /// t_s = √(ρℓ²/kn): the inverse angular frequency of a mean polygon (mass ρℓ²) on a contact kn.
  S characteristic_time() const { return std::sqrt(rho * ell * ell / kn); }
  S kt() const { return zeta * kn; }
  S gamma_n() const { return S(1) / (alpha1 * characteristic_time()); }
  S gamma_t() const { return S(1) / (alpha2 * characteristic_time()); }
  S min_length() const { return min_length_fraction * ell; }
};

}  // namespace polygrain::contact
