// SPDX-License-Identifier: MIT
// frictionless_law<S>: the paper's normal force (overlap-area spring plus normal dashpot) without any
// tangential force. It keeps no per-contact state: contact_table<its history> stores 0 bytes per contact.
#pragma once

#include "polygrain/contact/composite_law.hpp"
#include "polygrain/contact/overlap_area_normal.hpp"
#include "polygrain/contact/viscous_damping.hpp"

namespace polygrain::contact {

///     fn = kn·A/L_c + γn·m·v_n,   ft = 0.   contact_law_traits: has_friction = false.
/// rates() (composite_law) = {kn, 0, γn, 0}, what engine::rates_of(law) returns.
template <class S = double>
using frictionless_law = composite_law<overlap_area_normal<S>, viscous_damping<S>>;

/// Throws invalid_argument unless kn > 0, γn ≥ 0 and min_length > 0 (all finite).
template <class S>
frictionless_law<S> make_frictionless_law(S kn, S gamma_n, S min_length = S(1e-9)) {
  return frictionless_law<S>(overlap_area_normal<S>(kn, min_length), viscous_damping<S>(gamma_n, S(0)));
}

}  // namespace polygrain::contact
