// SPDX-License-Identifier: MIT
// Control, must compile: engine::rates_of on the library's laws and on a user law with the optional member
// `contact_rates<S> rates() const` (docs/concepts/contact_law.md, "Optional: rates"), and contact::has_rates_v
// telling them from a law without it.
#include "polygrain/contact/contact_law.hpp"
#include "polygrain/contact/empty_history.hpp"
#include "polygrain/contact/frictionless_law.hpp"
#include "polygrain/contact/paper_law.hpp"
#include "polygrain/engine/time_step_advisor.hpp"

namespace {
template <bool with_rates>
struct user_law {
  using scalar_type = float;
  using history_type = polygrain::contact::empty_history;
  polygrain::contact::contact_force<float> operator()(polygrain::contact::contact_geometry<float> const& g,
                                                      polygrain::contact::contact_kinematics<float> const&,
                                                      history_type&, float) const {
    return {2 * g.area / g.length, 0, 2 * g.area / g.length, 0, false};
  }
  template <bool b = with_rates, std::enable_if_t<b, int> = 0>
  polygrain::contact::contact_rates<float> rates() const {
    return {2.0f, 0.0f, 0.0f, 0.0f};
  }
};
}  // namespace

static_assert(polygrain::contact::has_rates_v<polygrain::contact::paper_law<double>>);
static_assert(polygrain::contact::has_rates_v<polygrain::contact::frictionless_law<float>>);
static_assert(polygrain::contact::has_rates_v<user_law<true>>);
static_assert(!polygrain::contact::has_rates_v<user_law<false>>);

float advisor_input() {
  polygrain::engine::contact_rates<float> const r = polygrain::engine::rates_of(user_law<true>{});
  auto const p = polygrain::engine::rates_of(polygrain::contact::make_paper_law<double>(1, 0.5, 0.25, 10, 2));
  auto const f = polygrain::engine::rates_of(polygrain::contact::make_frictionless_law<float>(1, 10));
  return r.kn + float(p.kt) + f.gamma_n;
}
