// SPDX-License-Identifier: MIT
// The isotropy limit of Figs. 5 and 6, one definition for both (docs/model.md §3): walking up in q/p from q = 0
// over the relaxed states at one pressure, a state is isotropic while both criteria hold, a = 1 − a0 < 0.01 (almost
// no open contacts, Fig. 5) *and* |α| < 0.02 (the elastic envelopes collapse, Fig. 6). The limit is where the first
// criterion to fail crosses its threshold, interpolated linearly between the last isotropic state and the first
// one that is not.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "common/comparison.hpp"
#include "common/elastic_states.hpp"

namespace examples {

struct isotropy_limit {
  static constexpr double a_threshold = 0.01;      ///< a < 0.01 below the limit
  static constexpr double alpha_threshold = 0.02;  ///< |α| < 0.02 below the limit

  double last_isotropic = nan_value;  ///< largest q/p of the unbroken run of isotropic states from q = 0
  double first_departed = nan_value;  ///< the next usable q/p (NaN when every state is isotropic)
  double interpolated = nan_value;    ///< q/p where the first criterion to fail crosses its threshold
  std::string failed_by;              ///< "a", "alpha" or "a and alpha": which criterion the departed state fails
  bool reached = false;               ///< some state departs (else interpolated = last_isotropic, a lower bound)
  std::size_t states = 0;             ///< usable states walked over
  std::string note;
};

/// `states`: the states of one pressure (any order). Uses those that relaxed and have α and a.
inline isotropy_limit isotropy_limit_of(std::vector<elastic_state> const& states) {
  std::vector<elastic_state const*> usable;
  for (auto const& s : states)
    if (s.relaxed && s.has_elastic && std::isfinite(s.a)) usable.push_back(&s);
  std::stable_sort(usable.begin(), usable.end(),
                   [](auto const* x, auto const* y) { return x->point.q_over_p < y->point.q_over_p; });
  isotropy_limit L;
  L.states = usable.size();
  if (usable.empty()) {
    L.note = "no relaxed state with a and alpha";
    return L;
  }
  if (std::abs(usable.front()->point.q_over_p) > 1e-12) L.note = "no usable q = 0 state; the walk starts higher";
  auto const a_ok = [](elastic_state const* s) { return s->a < isotropy_limit::a_threshold; };
  auto const alpha_ok = [](elastic_state const* s) { return std::abs(s->alpha()) < isotropy_limit::alpha_threshold; };
  for (std::size_t k = 0; k < usable.size(); ++k) {
    auto const* s = usable[k];
    if (a_ok(s) && alpha_ok(s)) {
      L.last_isotropic = s->point.q_over_p;
      continue;
    }
    L.reached = true;
    L.first_departed = s->point.q_over_p;
    L.failed_by = !a_ok(s) && !alpha_ok(s) ? "a and alpha" : !a_ok(s) ? "a" : "alpha";
    if (k == 0) {
      L.interpolated = s->point.q_over_p;
      L.note += std::string(L.note.empty() ? "" : "; ") + "the lowest state is already anisotropic";
      return L;
    }
    auto const* r = usable[k - 1];
    double const q0 = r->point.q_over_p, q1 = s->point.q_over_p;
    auto const crossing = [&](double y0, double y1, double threshold) {
      return q0 + (threshold - y0) / (y1 - y0) * (q1 - q0);
    };
    double limit = q1;
    if (!a_ok(s)) limit = std::min(limit, crossing(r->a, s->a, isotropy_limit::a_threshold));
    if (!alpha_ok(s)) {
      double const target = s->alpha() > 0 ? isotropy_limit::alpha_threshold : -isotropy_limit::alpha_threshold;
      limit = std::min(limit, crossing(r->alpha(), s->alpha(), target));
    }
    L.interpolated = limit;
    return L;
  }
  L.interpolated = L.last_isotropic;
  L.note += std::string(L.note.empty() ? "" : "; ") + "every relaxed state is isotropic: the limit is above them";
  return L;
}

/// The row both Figs. 5 and 6 show (one id: counted once).
inline comparison isotropy_limit_row(isotropy_limit const& L) {
  auto c = comparison::between("isotropy.limit", "isotropy limit q/p (a < 0.01 and |alpha| < 0.02, interpolated)",
                               L.interpolated, 0.3, 0.5, "0.4");
  if (L.reached) c.basis = "first departed at q/p = " + comparison::number(L.first_departed) + " by " + L.failed_by;
  else if (L.states > 0) c.basis = "a lower bound: every relaxed state is isotropic";
  return c;
}

/// max |α| over the paper's window q/p ≤ 0.4: its isotropy limit, not ours, so a diagnostic beside the limit.
inline comparison alpha_below_04_row(double max_alpha_04) {
  return comparison::holds("isotropy.alpha_paper_window", "max |alpha| over q/p <= 0.4 (the paper's window)",
                           max_alpha_04, std::isfinite(max_alpha_04) && max_alpha_04 < isotropy_limit::alpha_threshold,
                           "alpha = 0 for q/p <= 0.4", "< 0.02")
      .as(row_class::diagnostic, "the window is the paper's isotropy limit; isotropy.limit is the comparison");
}

}  // namespace examples
