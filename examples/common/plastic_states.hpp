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
#include "polygrain/analysis/probe_response.hpp"
#include "polygrain/io/json_writer.hpp"
#include "polygrain/protocol/probe_result.hpp"

namespace examples {

/// One probed state as Figs. 10, 11 and 14 read it.
struct plastic_state {
  grid_point point;
  std::string name;
  bool relaxed =
      false;  ///< the reference is an equilibrium (false: flagged, dropped from every fit; model.md erratum 24)
  bool all_relaxed = false;  ///< ... and every intermediate relaxation of its preparation converged too
  std::size_t probes = 0;    ///< probe directions in the grid (0: the grid did not probe an unrelaxed reference)
  std::size_t probes_unconverged = 0;  ///< probes with a relaxation that hit its cap (flagged, kept)
  std::size_t probes_failed = 0;       ///< probes without finite strains (the sample collapsed): left out
  bool analysed = false;              ///< plastic_from_envelope succeeded on the full circle
  std::string note;                   ///< why not (its error message) and other remarks, empty otherwise
  /// The full circle of probes: the paper's definition of φ, ψ, h (Eq. yd), the primary reading of Figs. 10, 11
  /// and 14. Valid iff analysed.
  polygrain::analysis::plastic_response<double> plastic;
  /// The alternative reading "loading branch": the same analysis over the probes of the axial-loading half
  /// θ ∈ [0°, 180°] (dq ≥ 0) only. It equals the full-circle one wherever the unloading half is elastic (q > 0); at
  /// q = 0 the envelope can have a second lobe on the lateral-loading side (dq < 0, the mirror mechanism of an
  /// isotropic state), which the full circle may pick instead of the axial-loading one. Reported beside the
  /// primary so that the effect of that choice is visible; it is never the one compared first.
  polygrain::analysis::plastic_response<double> loading;
  bool loading_ok = false;  ///< `loading` is valid
  /// max |dε^p|/|dσ| over the probes with dq < 0 divided by the max over dq ≥ 0: ≪ 1 with one lobe, ~1 with two.
  double lobe_ratio = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> theta;      ///< θ of the probes analysed, in the order of plastic's profiles (degrees)
  std::vector<bool> converged;    ///< their convergence flags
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
    s.probes = g.probes.size();
    std::vector<analysis::probe_response<double>> responses, half;
    double max_up = 0, max_down = 0;
    for (auto const& pr : g.probes) {
      auto const r = polygrain::protocol::response_of(pr);
      if (!std::isfinite(r.plastic.de) || !std::isfinite(r.plastic.dgamma) || !std::isfinite(r.total.de) ||
          !std::isfinite(r.total.dgamma)) {
        ++s.probes_failed;
        continue;
      }
      if (!pr.converged()) ++s.probes_unconverged;
      responses.push_back(r);
      double const t = analysis::detail::probe_wrap_360(pr.theta), m = r.plastic.magnitude() / r.magnitude;
      if (t <= 180) {
        half.push_back(r);
        max_up = std::max(max_up, m);
      } else {
        max_down = std::max(max_down, m);
      }
      s.theta.push_back(pr.theta);
      s.converged.push_back(pr.converged());
    }
    if (s.probes == 0) {
      s.note = "not probed";
    } else {
      try {
        s.plastic = analysis::plastic_from_envelope(responses);
        s.analysed = true;
      } catch (std::exception const& e) {
        s.note = e.what();
      }
      try {
        s.loading = analysis::plastic_from_envelope(half);
        s.loading_ok = true;
      } catch (std::exception const& e) {
        s.note += (s.note.empty() ? "" : "; ") + std::string("loading branch: ") + e.what();
      }
      if (max_up > 0) s.lobe_ratio = max_down / max_up;
    }
    if (s.probes_failed > 0)
      s.note += (s.note.empty() ? "" : "; ") + std::to_string(s.probes_failed) + " of " + std::to_string(s.probes) +
                " probes failed (no finite strain) and are left out";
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
