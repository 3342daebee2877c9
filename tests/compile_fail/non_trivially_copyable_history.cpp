// SPDX-License-Identifier: MIT
// Must not compile: a law whose history owns heap memory, so the engine could not copy or checkpoint it as
// bytes (expected: "ContactLaw: history_type must be trivially copyable ...").
#include <vector>

#include "polygrain/contact/contact_law.hpp"

namespace {
struct law_with_vector_history {
  using scalar_type = double;
  struct history_type {
    std::vector<double> past_forces;
  };
  polygrain::contact::contact_force<double> operator()(polygrain::contact::contact_geometry<double> const& g,
                                                       polygrain::contact::contact_kinematics<double> const&,
                                                       history_type& h, double) const {
    h.past_forces.push_back(g.area);
    return {};
  }
};
}  // namespace

static_assert(polygrain::contact::check_contact_law<law_with_vector_history>());
