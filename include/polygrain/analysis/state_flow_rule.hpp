// SPDX-License-Identifier: MIT
// state_flow_rule<S> and flow_rule_of(): the plastic response of one probed state from its Bardet probes in every
// direction: φ, ψ, h over the full circle (the paper's definition, Eq. (yd): the maximum of |dε^p| over all θ;
// docs/model.md §1.12) and, as a named alternative, over the axial-loading half dq ≥ 0 only, with the ratio of the
// two lobes. What a campaign's analysis does per state (docs/campaigns.md); Figs. 10, 11 and 14 add the fabric.
#pragma once

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <string>
#include <vector>

#include "polygrain/analysis/plastic_response.hpp"
#include "polygrain/analysis/probe_response.hpp"

namespace polygrain::analysis {

template <class S = double>
struct state_flow_rule {
  std::size_t probes = 0;              ///< probe directions (0: the state was not probed)
  std::size_t probes_unconverged = 0;  ///< of the probes analysed, those with a relaxation that hit its cap (kept)
  std::size_t probes_failed = 0;       ///< probes without finite strains (the sample collapsed): left out
  bool analysed = false;               ///< plastic_from_envelope succeeded on the full circle
  std::string note;                    ///< why not (its error message) and other remarks, empty otherwise
  /// The full circle of probes: the paper's definition of φ, ψ, h (Eq. yd), the primary reading. Valid iff analysed.
  plastic_response<S> plastic;
  /// The alternative reading "loading branch": the same analysis over the probes of the axial-loading half
  /// θ ∈ [0°, 180°] (dq ≥ 0) only. It equals the full-circle one wherever the unloading half is elastic (q > 0); at
  /// q = 0 the envelope can have a second lobe on the lateral-loading side (dq < 0, the mirror mechanism of an
  /// isotropic state), which the full circle may pick instead of the axial-loading one.
  plastic_response<S> loading;
  bool loading_ok = false;  ///< `loading` is valid
  /// max |dε^p|/|dσ| over the probes with dq < 0 divided by the max over dq ≥ 0: ≪ 1 with one lobe, ~1 with two.
  S lobe_ratio = std::numeric_limits<S>::quiet_NaN();
  std::vector<S> theta;         ///< θ of the probes analysed, in the order of plastic's profiles (degrees)
  std::vector<bool> converged;  ///< their convergence flags
};

/// Probe: as for elasticity_of. Never throws for a state whose extraction fails (analysed = false and a note).
template <class Probe>
auto flow_rule_of(std::vector<Probe> const& probes) {
  using S = decltype(response_of(probes.front()).magnitude);
  state_flow_rule<S> s;
  s.probes = probes.size();
  std::vector<probe_response<S>> responses, half;
  S max_up = 0, max_down = 0;
  for (auto const& pr : probes) {
    auto const r = response_of(pr);
    if (!std::isfinite(r.plastic.de) || !std::isfinite(r.plastic.dgamma) || !std::isfinite(r.total.de) ||
        !std::isfinite(r.total.dgamma)) {
      ++s.probes_failed;
      continue;
    }
    if (!pr.converged()) ++s.probes_unconverged;
    responses.push_back(r);
    S const t = detail::probe_wrap_360(r.theta_degrees), m = r.plastic.magnitude() / r.magnitude;
    if (t <= 180) {
      half.push_back(r);
      max_up = std::max(max_up, m);
    } else {
      max_down = std::max(max_down, m);
    }
    s.theta.push_back(r.theta_degrees);
    s.converged.push_back(pr.converged());
  }
  if (s.probes == 0) {
    s.note = "not probed";
  } else {
    try {
      s.plastic = plastic_from_envelope(responses);
      s.analysed = true;
    } catch (std::exception const& e) {
      s.note = e.what();
    }
    try {
      s.loading = plastic_from_envelope(half);
      s.loading_ok = true;
    } catch (std::exception const& e) {
      s.note += (s.note.empty() ? "" : "; ") + std::string("loading branch: ") + e.what();
    }
    if (max_up > 0) s.lobe_ratio = max_down / max_up;
  }
  if (s.probes_failed > 0)
    s.note += (s.note.empty() ? "" : "; ") + std::to_string(s.probes_failed) + " of " + std::to_string(s.probes) +
              " probes failed (no finite strain) and are left out";
  return s;
}

}  // namespace polygrain::analysis
