// SPDX-License-Identifier: MIT
// paper_law<S>: the contact law of the paper (corrected Eq. dm2, docs/model.md §1.4) as a composite of its parts:
// overlap-area normal spring, Cundall–Strack tangential spring with the return-mapping cap (or, on request, the
// literal Θ-gate of Eq. friction, docs/model.md erratum 14), viscous damping.
#pragma once

#include <cmath>
#include <limits>

#include "polygrain/contact/composite_law.hpp"
#include "polygrain/contact/cundall_strack.hpp"
#include "polygrain/contact/detail/validate.hpp"
#include "polygrain/contact/friction_reading.hpp"
#include "polygrain/contact/overlap_area_normal.hpp"
#include "polygrain/contact/paper_law_parameters.hpp"
#include "polygrain/contact/viscous_damping.hpp"

namespace polygrain::contact {

///     fn = kn·A/L_c + γn·m·v_n,   ft = kt·Δx_t + γt·m·v_t,   |kt·Δx_t| ≤ μ·kn·A/L_c
/// and the force on i is −fn·n̂ − ft·t̂. part<0>() is the normal spring, part<1>() the tangential spring (its
/// history: part_history<1>(h).xi_t = Δx_t), part<2>() the dampers. 8 bytes of history per contact (double).
/// rates() (composite_law) = {kn, kt, γn, γt}, what engine::rates_of(law) returns.
template <class S = double>
using paper_law = composite_law<overlap_area_normal<S>, cundall_strack<S>, viscous_damping<S>>;

/// From physical parameters: kn, kt (Pa), μ (≥ 0, +∞ = no-slip), γn, γt (1/s), the L_c guard (length;
/// pass 1e-9·ℓ) and the reading of Eq. (friction) (default: the return mapping). Throws invalid_argument naming
/// the first bad value.
template <class S>
paper_law<S> make_paper_law(S kn, S kt, S mu, S gamma_n, S gamma_t, S min_length = S(1e-9),
                            friction_reading friction = friction_reading::return_mapping) {
  return paper_law<S>(overlap_area_normal<S>(kn, min_length), cundall_strack<S>(kt, mu, friction),
                      viscous_damping<S>(gamma_n, gamma_t));
}

/// From the paper's dimensionless parameters: kt = ζ·kn, γn = 1/(α1·t_s), γt = 1/(α2·t_s), t_s = √(ρℓ²/kn),
/// L_c guard = 1e-9·ℓ, and p.friction for the tangential spring. `make_paper_law(paper_law_parameters<double>{})`
/// is the law of the paper.
template <class S>
paper_law<S> make_paper_law(paper_law_parameters<S> const& p) {
  char const* where = "make_paper_law(paper_law_parameters)";
  detail::require_positive(where, "kn", p.kn);
  detail::require_nonnegative(where, "zeta", p.zeta);
  detail::require_positive(where, "alpha1", p.alpha1);
  detail::require_positive(where, "alpha2", p.alpha2);
  detail::require_positive(where, "rho", p.rho);
  detail::require_positive(where, "ell", p.ell);
  detail::require_positive(where, "min_length_fraction", p.min_length_fraction);
  auto law = make_paper_law(p.kn, p.kt(), p.mu, p.gamma_n(), p.gamma_t(), p.min_length(), p.friction);
  if (p.bound_total_force) law.template part<2>() = law.template part<2>().with_total_mu(p.mu);
  return law;
}

/// The same law in Calvetti's no-slip mode (μ = +∞; docs/model.md §1.10): what a Calvetti probe runs on a clone.
/// Histories are compatible: a contact table carries over unchanged.
template <class S>
paper_law<S> make_no_slip(paper_law<S> law) {
  law.template part<1>() = law.template part<1>().with_mu(std::numeric_limits<S>::infinity());
  law.template part<2>() = law.template part<2>().with_total_mu(std::numeric_limits<S>::infinity());
  return law;
}

}  // namespace polygrain::contact
