// SPDX-License-Identifier: MIT
// Must not compile: a law over an integer scalar (expected: "ContactLaw: scalar_type must be a floating-point
// type ..."). Everything else about the law is valid, so this is the only message.
#include "polygrain/contact/contact_law.hpp"

namespace {
struct integer_law {
  using scalar_type = int;
  struct history_type {
    int xi_t = 0;
  };
  polygrain::contact::contact_force<int> operator()(polygrain::contact::contact_geometry<int> const& g,
                                                    polygrain::contact::contact_kinematics<int> const&, history_type&,
                                                    int) const {
    return {g.area, 0, g.area, 0, false};
  }
};
}  // namespace

static_assert(polygrain::contact::check_contact_law<integer_law>());
