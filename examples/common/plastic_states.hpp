// SPDX-License-Identifier: MIT
// The plastic response of every probed state of the shared grid (Figs. 10, 11, 14): φ, ψ, h by the
// truncated-cosine fit (the main numbers) and by the raw and interpolated argmax, over the full circle of probes —
// the paper's definition, Eq. (yd): the maximum of |dε^p| over all directions θ (docs/model.md §1.12) — and, as a
// named alternative, over the axial-loading half dq ≥ 0 only (see plastic_state::loading for why it is reported),
// and the coordination and sliding fraction of the reference with N0 = N of the q/p = 0 state at the same p
// (docs/model.md §1.13).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <exception>
#include <limits>
#include <string>
#include <vector>

#include "common/state_grid.hpp"
#include "polygrain/analysis/fabric.hpp"
#include "polygrain/core/error.hpp"
#include "polygrain/analysis/plastic_response.hpp"
#include "polygrain/analysis/state_flow_rule.hpp"
#include "polygrain/analysis/probe_response.hpp"
#include "polygrain/io/json_writer.hpp"
#include "polygrain/protocol/probe_result.hpp"

namespace examples {

/// One probed state as Figs. 10, 11 and 14 read it: the library's per-state extraction (analysis::flow_rule_of: φ,
/// ψ, h over the full circle and over the loading branch, the lobe ratio, the probe counts, the note), plus the
/// state's flags and fabric.
struct plastic_state : polygrain::analysis::state_flow_rule<double> {
  grid_point point;
  std::string name;
  bool relaxed =
      false;  ///< the reference is an equilibrium (false: flagged, dropped from every fit; model.md erratum 24)
  bool all_relaxed = false;  ///< ... and every intermediate relaxation of its preparation converged too
  // Fabric of the reference (interior polygons).
  bool fabric_ok = false;
  double N = std::numeric_limits<double>::quiet_NaN();    ///< coordination
  double N0 = std::numeric_limits<double>::quiet_NaN();   ///< N of the q/p = 0 state at this p (NaN if absent)
  double n_s = std::numeric_limits<double>::quiet_NaN();  ///< sliding fraction N_s/N (independent of N0)
  double a = std::numeric_limits<double>::quiet_NaN();    ///< internal variable 1 − N/N0

  /// Usable in the fits of Figs. 11 and 14 by `method` (see extraction_of): the reference relaxed and that
  /// extraction worked.
  bool usable(std::string const& method = "fit") const {
    return relaxed && (method == "fit_loading_branch" ? loading_ok : analysed);
  }
};

/// The probed states of `grid` (in grid order), each analysed; never throws for a state whose extraction fails
/// (the state gets analysed = false and a note).
inline std::vector<plastic_state> plastic_states(std::vector<grid_state> const& grid) {
  namespace analysis = polygrain::analysis;
  std::vector<plastic_state> out;
  for (auto const& g : grid) {
    if (!g.point.probed) continue;
    plastic_state s;
    s.point = g.point;
    s.name = g.point.name();
    s.relaxed = g.relaxed;
    s.all_relaxed = g.all_relaxed;
    static_cast<analysis::state_flow_rule<double>&>(s) = analysis::flow_rule_of(g.probes);
    try {
      auto const f = analysis::fabric<double>::from_records(g.contacts, g.on_contour, 1.0);
      s.N = f.coordination();
      s.n_s = f.sliding_fraction();
      s.fabric_ok = true;
    } catch (std::exception const& e) {
      s.note += (s.note.empty() ? "" : "; ") + std::string("fabric: ") + e.what();
    }
    out.push_back(std::move(s));
  }
  // N0 per pressure: the coordination of the q/p = 0 state at the same p.
  for (auto& s : out)
    for (auto const& z : out)
      if (z.point.p == s.point.p && z.point.q_over_p == 0 && z.fabric_ok && z.N > 0) {
        s.N0 = z.N;
        s.a = 1 - s.N / s.N0;
      }
  return out;
}

/// The extraction of `method`: "fit" (truncated cosine over the full circle: the primary numbers of Figs. 10, 11
/// and 14), "interpolated" and "raw" (argmaxes over the full circle), "fit_loading_branch" (truncated cosine over
/// the probes with dq ≥ 0: the alternative reading). Call only for a state with s.usable(method).
inline polygrain::analysis::plastic_response<double>::extraction const& extraction_of(plastic_state const& s,
                                                                                       std::string const& method) {
  if (method == "raw") return s.plastic.raw;
  if (method == "interpolated") return s.plastic.interpolated;
  if (method == "fit_loading_branch") return s.loading.fit;
  if (method != "fit") throw polygrain::invalid_argument("extraction_of: unknown method '" + method + "'");
  return s.plastic.fit;
}

/// The extractions Figs. 11 and 14 report: the primary first, then the argmaxes, then the alternative reading.
inline std::vector<std::string> const& extraction_methods() {
  static std::vector<std::string> const m = {"fit", "interpolated", "raw", "fit_loading_branch"};
  return m;
}

/// The state's note for outputs: the failure check (model.md erratum 24) and any extraction error.
inline std::string note_of(plastic_state const& s) {
  std::string n = s.relaxed ? "" : "reference did not relax (failure check, model.md erratum 24): dropped from fits";
  if (s.relaxed && !s.all_relaxed) n = "an intermediate relaxation of the preparation hit its cap (kept)";
  if (!s.note.empty()) n += (n.empty() ? "" : "; ") + s.note;
  return n;
}

/// "states": [ {name, p_Pa, q_over_p, relaxed, probes_unconverged, analysed, note, used_in_fit}, ... ].
template <class Used>
void write_state_list(polygrain::io::json_writer& j, std::vector<plastic_state> const& states, Used used) {
  j.key("states").begin_array();
  for (auto const& s : states)
    j.begin_object()
        .member("name", s.name)
        .member("p_Pa", s.point.p)
        .member("q_over_p", s.point.q_over_p)
        .member("relaxed", s.relaxed)
        .member("probes", s.probes)
        .member("all_relaxed", s.all_relaxed)
        .member("probes_unconverged", s.probes_unconverged)
        .member("probes_failed", s.probes_failed)
        .member("analysed", s.analysed)
        .member("loading_branch_analysed", s.loading_ok)
        .member("lobe_ratio", s.lobe_ratio)
        .member("phi_full_circle_deg", s.analysed ? s.plastic.fit.phi : std::numeric_limits<double>::quiet_NaN())
        .member("phi_loading_branch_deg", s.loading_ok ? s.loading.fit.phi : std::numeric_limits<double>::quiet_NaN())
        .member("used_in_fit", bool(used(s)))
        .member("note", note_of(s))
        .end_object();
  j.end_array();
}

}  // namespace examples
