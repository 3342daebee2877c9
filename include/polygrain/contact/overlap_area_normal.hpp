// SPDX-License-Identifier: MIT
// overlap_area_normal<S>: the paper's elastic normal force F_n^e = kn·A/L_c (Tillemans & Herrmann; docs/model.md
// §1.4), a contact-law part. A is the overlap area, L_c the length of the contact line, guarded from below.
#pragma once

#include <algorithm>

#include "polygrain/contact/contact_force.hpp"
#include "polygrain/contact/contact_geometry.hpp"
#include "polygrain/contact/contact_kinematics.hpp"
#include "polygrain/contact/contact_rates.hpp"
#include "polygrain/contact/detail/validate.hpp"
#include "polygrain/contact/empty_history.hpp"

namespace polygrain::contact {

/// Elastic normal part: adds F_n^e = kn·A / max(L_c, L_min) to fn and fn_elastic. Never negative for A ≥ 0.
///
/// kn is a 2D stiffness (Pa: force per unit thickness per unit overlap depth, since A/L_c is a depth).
/// L_min guards the division (docs/model.md §1.3: L_c ≥ 1e-9 ℓ). convex_overlap already floors L_c at a fraction of
/// the overlap's principal length, so the guard only catches what slips through that (a hand-built geometry,
/// a degenerate overlap); it must be set relative to the lattice length ℓ, because the law cannot know ℓ:
/// make_paper_law() uses 1e-9 ℓ, the default 1e-9 assumes ℓ = 1 in the caller's length unit.
template <class S = double>
class overlap_area_normal {
 public:
  using scalar_type = S;
  using history_type = empty_history;

  /// Throws invalid_argument unless kn > 0 and min_length > 0, both finite.
  explicit overlap_area_normal(S kn, S min_length = S(1e-9))
      : m_kn(detail::require_positive("overlap_area_normal", "kn", kn)),
        m_min_length(detail::require_positive("overlap_area_normal", "min_length", min_length)) {}

  S kn() const noexcept { return m_kn; }
  S min_length() const noexcept { return m_min_length; }

  /// Its share of the contact's rates (contact_rates.hpp): the normal stiffness kn, nothing else. Exact, not a
  /// linearisation: F_n^e is linear in the mean depth A/L_c.
  contact_rates<S> rates() const noexcept { return {m_kn, S(0), S(0), S(0)}; }

  /// F_n^e = kn·A / max(L_c, L_min).
  S elastic_force(S area, S length) const noexcept { return m_kn * area / std::max(length, m_min_length); }

  void contribute(contact_geometry<S> const& g, contact_kinematics<S> const&, history_type&, S,
                  contact_force<S>& f) const noexcept {
    S const fe = elastic_force(g.area, g.length);
    f.fn_elastic += fe;
    f.fn += fe;
  }

  /// The same part in another scalar type (used by the conformance kit's float/double comparison).
  template <class T>
  overlap_area_normal<T> with_scalar() const {
    return overlap_area_normal<T>(T(m_kn), T(m_min_length));
  }

 private:
  S m_kn;
  S m_min_length;
};

}  // namespace polygrain::contact
