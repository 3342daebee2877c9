// SPDX-License-Identifier: MIT
// campaign_state<S>: one stress state of a probe campaign (docs/campaigns.md): where to prepare the sample, and the
// load–unload probes to run from it.
#pragma once

#include <cctype>
#include <cmath>
#include <string>
#include <vector>

#include "polygrain/core/error.hpp"
#include "polygrain/detail/format.hpp"
#include "polygrain/protocol/probe.hpp"
#include "polygrain/protocol/probe_result.hpp"

namespace polygrain::campaign {

template <class S = double>
struct campaign_state {
  /// The state's name in the store: its folder, and the task ids. Unique in a campaign; letters, digits, '.', '_'
  /// and '-' only (it becomes a file name on every file system a cluster may use).
  std::string label;
  S p{}, q{};  ///< prepare_state(sim, p, q): σ1 = p + q (axial), σ3 = p − q, compression positive (Pa)
  /// The principal stresses the probes start from: the state's, as the boundary applies them. Given apart from
  /// (p, q) because p·(1 + q/p) and p + p·(q/p) may differ in the last bit, and a probe's bits depend on it.
  protocol::reference_stress<S> reference{};
  std::vector<S> directions;  ///< θ of the probes, degrees (empty: the state is prepared only)
  S magnitude{};              ///< |dσ| of every probe, Pa
  protocol::probe_kind probe = protocol::probe_kind::bardet;

  /// Throws invalid_argument naming the state and what is wrong.
  void validate() const {
    auto fail = [&](auto const&... what) {
      throw invalid_argument(polygrain::detail::concat("campaign_state '", label, "': ", what...));
    };
    if (label.empty()) fail("the label is empty");
    for (char c : label)
      if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-'))
        fail("the label may hold letters, digits, '.', '_' and '-' only");
    if (label == "." || label == "..") fail("the label is not a folder name");
    if (!(p > 0) || !std::isfinite(p) || !std::isfinite(q) || !(std::abs(q) <= p))
      fail("expected p > 0 and |q| <= p, got p = ", p, ", q = ", q);
    S const tolerance = S(1e-9) * p;
    if (!(std::abs(reference.sigma1 - (p + q)) <= tolerance) || !(std::abs(reference.sigma3 - (p - q)) <= tolerance))
      fail("the reference stress (", reference.sigma1, ", ", reference.sigma3, ") is not (p + q, p - q)");
    if (!directions.empty() && (!(magnitude > 0) || !std::isfinite(magnitude)))
      fail("the probe magnitude must be finite and > 0, got ", magnitude);
    for (S theta : directions)
      if (!std::isfinite(theta)) fail("a probe direction is not finite");
  }
};

/// The state (p, q = p·q_over_p) with the reference stress (p(1 + q/p), p(1 − q/p)), probed in `directions` by
/// `magnitude`: the way the paper's grid is written.
template <class S>
campaign_state<S> state_at(std::string label, S p, S q_over_p, std::vector<S> directions = {}, S magnitude = S(0),
                           protocol::probe_kind probe = protocol::probe_kind::bardet) {
  campaign_state<S> s;
  s.label = std::move(label);
  s.p = p;
  s.q = p * q_over_p;
  s.reference = {p * (1 + q_over_p), p * (1 - q_over_p)};
  s.directions = std::move(directions);
  s.magnitude = magnitude;
  s.probe = probe;
  s.validate();
  return s;
}

}  // namespace polygrain::campaign
