// SPDX-License-Identifier: MIT
// Must not compile: engine::rates_of on a composite_law one of whose parts has no rates() member, so that the
// composite cannot know its stiffness (expected: the same "rates_of(law): the law has no member ..." message).
#include "polygrain/contact/composite_law.hpp"
#include "polygrain/contact/empty_history.hpp"
#include "polygrain/contact/viscous_damping.hpp"
#include "polygrain/engine/time_step_advisor.hpp"

namespace {
// A nonlinear (Hertz-like) normal part without rates(): its stiffness depends on the depth.
struct hertz_normal_without_rates {
  using scalar_type = double;
  using history_type = polygrain::contact::empty_history;
  void contribute(polygrain::contact::contact_geometry<double> const& g,
                  polygrain::contact::contact_kinematics<double> const&, history_type&, double,
                  polygrain::contact::contact_force<double>& f) const {
    double const depth = g.area / g.length;
    f.fn_elastic += depth * depth;
    f.fn += depth * depth;
  }
};
using law = polygrain::contact::composite_law<hertz_normal_without_rates, polygrain::contact::viscous_damping<double>>;
}  // namespace

double advisor_input() {
  law const l(hertz_normal_without_rates{}, polygrain::contact::viscous_damping<double>(1.0, 0.0));
  auto const rates = polygrain::engine::rates_of(l);
  return rates.kn;
}
