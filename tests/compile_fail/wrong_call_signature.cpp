// SPDX-License-Identifier: MIT
// Must not compile: a law whose call operator is not const and takes the history by value, so it could not
// update it (expected: "ContactLaw: needs a const call ...").
#include "polygrain/contact/contact_law.hpp"

namespace {
struct law_with_wrong_call {
  using scalar_type = double;
  struct history_type {
    double xi_t = 0;
  };
  polygrain::contact::contact_force<double> operator()(polygrain::contact::contact_geometry<double> const&,
                                                       polygrain::contact::contact_kinematics<double> const&,
                                                       history_type h, double dt) {
    h.xi_t += dt;
    return {};
  }
};
}  // namespace

static_assert(polygrain::contact::check_contact_law<law_with_wrong_call>());
