// SPDX-License-Identifier: MIT
// isotropy_limit<S>: the stress ratio below which a sample stays isotropic (docs/model.md §3, Figs. 5 and 6).
// Walking up in q/p from q = 0, a state is isotropic while both criteria hold: a = 1 − a0 < a_threshold (almost no
// contact lost, Fig. 5) and |α| < alpha_threshold (the elastic envelopes collapse, Fig. 6). The limit is where the
// first criterion to fail crosses its threshold, interpolated linearly between the last isotropic state and the
// first one that is not.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numeric>
#include <string>
#include <vector>

#include "polygrain/core/error.hpp"
#include "polygrain/detail/format.hpp"

namespace polygrain::analysis {

template <class S = double>
struct isotropy_limit {
  S last_isotropic = std::numeric_limits<S>::quiet_NaN();  ///< largest q/p of the unbroken run of isotropic states from the lowest one
  S first_departed = std::numeric_limits<S>::quiet_NaN();  ///< the next q/p (NaN when every state is isotropic)
  S interpolated = std::numeric_limits<S>::quiet_NaN();    ///< where the first criterion to fail crosses its threshold
  std::string failed_by;            ///< "a", "alpha" or "a and alpha": what the first departed state fails
  bool reached = false;             ///< some state departs; else interpolated = last_isotropic, a lower bound
  std::size_t states = 0;           ///< states walked over

  /// The states (q/p, a, α) in any order, one entry each; the thresholds of docs/model.md §3 by default. Throws
  /// invalid_argument for vectors of different lengths, no state, a non-finite value or a threshold that is not
  /// finite and > 0. When the lowest state already fails, interpolated is its q/p.
  static isotropy_limit from(std::vector<S> const& q_over_p, std::vector<S> const& a, std::vector<S> const& alpha,
                             S a_threshold = S(0.01), S alpha_threshold = S(0.02)) {
    if (a.size() != q_over_p.size() || alpha.size() != q_over_p.size())
      throw invalid_argument(polygrain::detail::concat("isotropy_limit: ", q_over_p.size(), " values of q/p but ",
                                                       a.size(), " of a and ", alpha.size(), " of alpha"));
    if (q_over_p.empty()) throw invalid_argument("isotropy_limit: no state");
    if (!(std::isfinite(a_threshold) && a_threshold > 0 && std::isfinite(alpha_threshold) && alpha_threshold > 0))
      throw invalid_argument(polygrain::detail::concat("isotropy_limit: thresholds must be finite and > 0, got a ",
                                                       a_threshold, " and alpha ", alpha_threshold));
    for (std::size_t k = 0; k < q_over_p.size(); ++k)
      if (!(std::isfinite(q_over_p[k]) && std::isfinite(a[k]) && std::isfinite(alpha[k])))
        throw invalid_argument(polygrain::detail::concat("isotropy_limit: state ", k, " is not finite: q/p ",
                                                         q_over_p[k], ", a ", a[k], ", alpha ", alpha[k]));
    std::vector<std::size_t> order(q_over_p.size());
    std::iota(order.begin(), order.end(), std::size_t(0));
    std::stable_sort(order.begin(), order.end(), [&](auto i, auto j) { return q_over_p[i] < q_over_p[j]; });

    isotropy_limit L;
    L.states = order.size();
    auto const a_ok = [&](std::size_t i) { return a[i] < a_threshold; };
    auto const alpha_ok = [&](std::size_t i) { return std::abs(alpha[i]) < alpha_threshold; };
    for (std::size_t k = 0; k < order.size(); ++k) {
      std::size_t const s = order[k];
      if (a_ok(s) && alpha_ok(s)) {
        L.last_isotropic = q_over_p[s];
        continue;
      }
      L.reached = true;
      L.first_departed = q_over_p[s];
      L.failed_by = !a_ok(s) && !alpha_ok(s) ? "a and alpha" : !a_ok(s) ? "a" : "alpha";
      if (k == 0) {
        L.interpolated = q_over_p[s];
        return L;
      }
      std::size_t const r = order[k - 1];
      S const q0 = q_over_p[r], q1 = q_over_p[s];
      // The previous state is below both thresholds and this one is at or above the failing one, so y1 ≠ y0.
      auto const crossing = [&](S y0, S y1, S threshold) { return q0 + (threshold - y0) / (y1 - y0) * (q1 - q0); };
      S limit = q1;
      if (!a_ok(s)) limit = std::min(limit, crossing(a[r], a[s], a_threshold));
      if (!alpha_ok(s)) {
        S const target = alpha[s] > 0 ? alpha_threshold : -alpha_threshold;  // the side α departs to
        limit = std::min(limit, crossing(alpha[r], alpha[s], target));
      }
      L.interpolated = limit;
      return L;
    }
    L.interpolated = L.last_isotropic;
    return L;
  }
};

}  // namespace polygrain::analysis
