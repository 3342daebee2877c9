// SPDX-License-Identifier: MIT
// coordination_references(): the grid's states sorted by (p, q/p) and, per pressure, the reference coordination N0 =
// N (interior polygons) of the q/p = 0 state at that pressure (docs/model.md §1.13), shared by the fabric figures.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "common/comparison.hpp"
#include "common/state_grid.hpp"
#include "polygrain/analysis/contact_statistics.hpp"

namespace examples {

struct coordination_reference_set {
  std::vector<grid_state const*> order;          ///< the states sorted by (p, q/p)
  std::vector<std::pair<double, double>> N0_at;  ///< (p, N0), NaN where the pressure has no q/p = 0 state

  static bool same_pressure(double a, double b) {
    return std::abs(a - b) <= 1e-9 * std::max(std::abs(a), std::abs(b));
  }
  double N0_of(double p) const {
    for (auto const& [pp, n0] : N0_at)
      if (same_pressure(pp, p)) return n0;
    return std::numeric_limits<double>::quiet_NaN();
  }
};

/// Appends to `notes` which N0 come from an unrelaxed state and which pressures have none.
inline coordination_reference_set coordination_references(std::vector<grid_state> const& grid,
                                                          std::vector<std::string>& notes) {
  using set = coordination_reference_set;
  set r;
  for (auto const& s : grid) r.order.push_back(&s);
  std::stable_sort(r.order.begin(), r.order.end(), [](auto const* a, auto const* b) {
    return a->point.p != b->point.p ? a->point.p < b->point.p : a->point.q_over_p < b->point.q_over_p;
  });
  for (auto const* s : r.order) {
    if (!r.N0_at.empty() && set::same_pressure(r.N0_at.back().first, s->point.p)) continue;
    double N0 = std::numeric_limits<double>::quiet_NaN();
    for (auto const* z : r.order)
      if (set::same_pressure(z->point.p, s->point.p) && z->point.q_over_p == 0) {
        if (!z->relaxed) notes.push_back("N0 at " + z->point.name() + " comes from a state that did not relax");
        N0 = polygrain::analysis::contact_statistics::from_records(z->contacts, z->on_contour).coordination();
        break;
      }
    if (!std::isfinite(N0))
      notes.push_back("no q/p = 0 state at p = " + comparison::number(s->point.p / 1e3) +
                      " kPa: no N0, no fabric there");
    r.N0_at.emplace_back(s->point.p, N0);
  }
  return r;
}

}  // namespace examples
