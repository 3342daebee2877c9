// SPDX-License-Identifier: MIT
// Must not compile: a law whose call operator is not const (the engine calls a const law, the law's parameters
// being shared by every contact); everything else, the history taken by reference included, is valid
// (expected: "ContactLaw: needs a const call ..."). A history taken by value or by const& is allowed, see
// history_by_value_or_const_ref.cpp.
#include "polygrain/contact/contact_law.hpp"

namespace {
struct law_with_non_const_call {
  using scalar_type = double;
  struct history_type {
    double xi_t = 0;
  };
  polygrain::contact::contact_force<double> operator()(polygrain::contact::contact_geometry<double> const&,
                                                       polygrain::contact::contact_kinematics<double> const& k,
                                                       history_type& h, double dt) {
    h.xi_t += k.vt * dt;
    return {};
  }
};
}  // namespace

static_assert(polygrain::contact::check_contact_law<law_with_non_const_call>());
