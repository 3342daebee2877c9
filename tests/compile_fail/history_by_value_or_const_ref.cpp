// SPDX-License-Identifier: MIT
// Control, must compile: the contract allows a law to take its history by value or by const& (it is called with
// an lvalue history_type, which both accept; docs/concepts/contact_law.md, "Valid expressions"). Such a law
// cannot update its history, which is right for a law without state (an empty history) and, for a law that
// needs one, is caught by the conformance kit's physical checks rather than by the compiler.
#include <type_traits>

#include "polygrain/contact/contact_law.hpp"
#include "polygrain/contact/empty_history.hpp"

namespace {
template <bool by_value>
struct stateless_law {
  using scalar_type = double;
  using history_type = polygrain::contact::empty_history;
  using history_parameter = std::conditional_t<by_value, history_type, history_type const&>;
  polygrain::contact::contact_force<double> operator()(polygrain::contact::contact_geometry<double> const& g,
                                                       polygrain::contact::contact_kinematics<double> const&,
                                                       history_parameter, double) const {
    return {g.area / g.length, 0, g.area / g.length, 0, false};
  }
};
}  // namespace

static_assert(polygrain::contact::check_contact_law<stateless_law<true>>());
static_assert(polygrain::contact::check_contact_law<stateless_law<false>>());
static_assert(polygrain::contact::is_contact_law_v<stateless_law<true>> &&
              polygrain::contact::is_contact_law_v<stateless_law<false>>);
