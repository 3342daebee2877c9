// SPDX-License-Identifier: MIT
// Must not compile: a law whose history has no default constructor, so the engine cannot create the state of a
// fresh contact as history_type{} (expected: "ContactLaw: history_type must be default-constructible ...").
// The history is still trivially copyable and the call is valid, so this is the only message.
#include "polygrain/contact/contact_law.hpp"

namespace {
struct law_with_required_history_argument {
  using scalar_type = double;
  struct history_type {
    explicit history_type(double start) : xi_t(start) {}
    double xi_t;
  };
  polygrain::contact::contact_force<double> operator()(polygrain::contact::contact_geometry<double> const&,
                                                       polygrain::contact::contact_kinematics<double> const& k,
                                                       history_type& h, double dt) const {
    h.xi_t += k.vt * dt;
    return {};
  }
};
}  // namespace

static_assert(polygrain::contact::check_contact_law<law_with_required_history_argument>());
