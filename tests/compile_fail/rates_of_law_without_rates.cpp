// SPDX-License-Identifier: MIT
// Must not compile: engine::rates_of on a valid law that has no rates() member (expected: "rates_of(law): the law
// has no member `contact_rates<S> rates() const` ..."; docs/concepts/contact_law.md, "Optional: rates").
#include "polygrain/contact/contact_law.hpp"
#include "polygrain/contact/empty_history.hpp"
#include "polygrain/engine/time_step_advisor.hpp"

namespace {
struct law_without_rates {
  using scalar_type = double;
  using history_type = polygrain::contact::empty_history;
  polygrain::contact::contact_force<double> operator()(polygrain::contact::contact_geometry<double> const& g,
                                                       polygrain::contact::contact_kinematics<double> const&,
                                                       history_type&, double) const {
    return {g.area / g.length, 0, g.area / g.length, 0, false};
  }
};
static_assert(polygrain::contact::check_contact_law<law_without_rates>());  // a valid law: only rates() is missing
}  // namespace

double advisor_input() {
  auto const rates = polygrain::engine::rates_of(law_without_rates{});
  return rates.kn;
}
