// SPDX-License-Identifier: MIT
// The isotropy limit of Figs. 5 and 6, one definition for both (analysis::isotropy_limit, docs/model.md §3): over
// the relaxed states of one pressure with elastic constants and a, a < 0.01 and |α| < 0.02 walking up from q = 0;
// and the two rows both figures show.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "common/comparison.hpp"
#include "common/elastic_states.hpp"
#include "polygrain/analysis/isotropy_limit.hpp"

namespace examples {

inline constexpr double isotropy_a_threshold = 0.01;      ///< a < 0.01 below the limit
inline constexpr double isotropy_alpha_threshold = 0.02;  ///< |α| < 0.02 below the limit

/// The limit and what the figures say about it.
struct isotropy_walk : polygrain::analysis::isotropy_limit<double> {
  std::string note;  ///< remarks for the figure's notes ("" when there are none)
};

/// `states`: the states of one pressure (any order). Uses those that relaxed and have α and a.
inline isotropy_walk isotropy_limit_of(std::vector<elastic_state> const& states) {
  std::vector<double> qp, a, alpha;
  for (auto const& s : states)
    if (s.relaxed && s.has_elastic && std::isfinite(s.a)) {
      qp.push_back(s.point.q_over_p);
      a.push_back(s.a);
      alpha.push_back(s.alpha());
    }
  isotropy_walk w;
  if (qp.empty()) {
    w.note = "no relaxed state with a and alpha";
    return w;
  }
  static_cast<polygrain::analysis::isotropy_limit<double>&>(w) = polygrain::analysis::isotropy_limit<double>::from(
      qp, a, alpha, isotropy_a_threshold, isotropy_alpha_threshold);
  auto add = [&](char const* what) { w.note += std::string(w.note.empty() ? "" : "; ") + what; };
  if (std::abs(*std::min_element(qp.begin(), qp.end())) > 1e-12) add("no usable q = 0 state; the walk starts higher");
  if (w.reached && std::isnan(w.last_isotropic)) add("the lowest state is already anisotropic");
  if (!w.reached) add("every relaxed state is isotropic: the limit is above them");
  return w;
}

/// The row both Figs. 5 and 6 show (one id: counted once).
inline comparison isotropy_limit_row(isotropy_walk const& L) {
  auto c = comparison::between("isotropy.limit", "isotropy limit q/p (a < 0.01 and |alpha| < 0.02, interpolated)",
                               L.interpolated, 0.3, 0.5, "0.4");
  if (L.reached)
    c.basis = "first departed at q/p = " + comparison::number(L.first_departed) + " by " + L.failed_by;
  else if (L.states > 0)
    c.basis = "a lower bound: every relaxed state is isotropic";
  return c;
}

/// max |α| over the paper's window q/p ≤ 0.4: its isotropy limit, not ours, so a diagnostic beside the limit.
inline comparison alpha_below_04_row(double max_alpha_04) {
  return comparison::holds("isotropy.alpha_paper_window", "max |alpha| over q/p <= 0.4 (the paper's window)",
                           max_alpha_04, std::isfinite(max_alpha_04) && max_alpha_04 < isotropy_alpha_threshold,
                           "alpha = 0 for q/p <= 0.4", "< 0.02")
      .as(row_class::diagnostic, "the window is the paper's isotropy limit; isotropy.limit is the comparison");
}

}  // namespace examples
