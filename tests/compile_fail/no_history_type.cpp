// SPDX-License-Identifier: MIT
// Must not compile: a law without a nested history_type (expected: "ContactLaw: needs nested types ...").
#include "polygrain/contact/contact_law.hpp"

namespace {
struct law_without_history {
  using scalar_type = double;
  polygrain::contact::contact_force<double> operator()(polygrain::contact::contact_geometry<double> const&,
                                                       polygrain::contact::contact_kinematics<double> const&,
                                                       double dt) const {
    return {dt, 0, 0, 0, false};
  }
};
}  // namespace

static_assert(polygrain::contact::check_contact_law<law_without_history>());
