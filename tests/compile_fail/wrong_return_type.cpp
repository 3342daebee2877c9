// SPDX-License-Identifier: MIT
// Must not compile: a const call with the right parameters that returns the force in another scalar type, so
// the engine would silently convert it (expected: "ContactLaw: needs a const call ... returning
// contact_force<S>").
#include "polygrain/contact/contact_law.hpp"

namespace {
struct law_returning_float_force {
  using scalar_type = double;
  struct history_type {
    double xi_t = 0;
  };
  polygrain::contact::contact_force<float> operator()(polygrain::contact::contact_geometry<double> const&,
                                                      polygrain::contact::contact_kinematics<double> const& k,
                                                      history_type& h, double dt) const {
    h.xi_t += k.vt * dt;
    return {};
  }
};
}  // namespace

static_assert(polygrain::contact::check_contact_law<law_returning_float_force>());
