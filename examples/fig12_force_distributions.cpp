// SPDX-License-Identifier: MIT
// Fig. 12 of the paper: contact forces and orientation roses at p = preset.pressure for q/p = 0.1, 0.35, 0.65: the
// scatter f_t/⟨f_n⟩ against f_n/⟨f_n⟩ with
// the Coulomb lines |f_t| = μ f_n, the rose Ω(ϕ) of all and Ω^s(ϕ) of sliding branch vectors, the sliding fraction
// n_s and the mean folded orientation of the sliding branch vectors, from which the paper derives a crude flow
// direction ψ = atan2(1 + tan(90° − m), 1 − tan(90° − m)) ≈ 97° (docs/model.md §2, §1.13, §3). Only equilibria
// are used: a state of the grid that did not relax is a panel "not reached" with no data and no comparison; when
// the preset's grid lacks a q/p (smoke), the nearest relaxed state is drawn in its place, named in the panel title,
// and its comparisons are NOT REACHED.
// Writes forces_qp<target>.csv, roses_qp<target>.csv, fig12_states.csv and summary.json;
// examples/figures/fig12_force_distributions.gp draws it.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "common/comparison.hpp"
#include "common/example_cli.hpp"
#include "common/lab_presets.hpp"
#include "common/state_grid.hpp"
#include "polygrain/analysis/fabric.hpp"
#include "polygrain/analysis/force_statistics.hpp"
#include "polygrain/io/csv_writer.hpp"
#include "polygrain/io/json_writer.hpp"

namespace analysis = polygrain::analysis;
using fabric = analysis::fabric<double>;
using forces = analysis::force_statistics<double>;

namespace {

constexpr std::size_t rose_bins = 36;
constexpr double deg = fabric::pi / 180;

std::string qp_label(double qp) {
  char b[32];
  std::snprintf(b, sizeof b, "qp%.2f", qp);
  return b;
}

/// The paper's crude flow direction from the mean folded sliding orientation m (degrees from x̂1): sliding at
/// 90° − m from the vertical gives ψ = atan2(1 + tan(90° − m), 1 − tan(90° − m)) (docs/model.md §2: m = 38° → 97°).
double crude_psi_deg(double m) {
  double const t = std::tan((90 - m) * deg);
  return std::atan2(1 + t, 1 - t) / deg;
}

struct panel {
  double target = 0;
  examples::grid_state const* state = nullptr;  ///< what is drawn: a relaxed state, or nullptr ("not reached")
  bool reached = false;                         ///< state is the target itself (and relaxed)
  std::string why_not;                          ///< why the target is not reached (empty when it is)
  forces f;
  fabric fab;
  double coulomb_on_line = 0;  ///< fraction of sliding contacts with |ft_e| = μ fn_e (to 1e-6): plumbing check
  double crude_psi = 0;
};

}  // namespace

static int run_example(int argc, char** argv) {
  auto const opt = examples::parse_options(argc, argv, "out/fig12_force_distributions", examples::lattice_option::accepted);
  auto const preset = examples::make_lab_preset(opt);
  auto const grid = examples::load_or_run_grid(preset, examples::grid_points(preset), opt);
  double const mu = preset.protocol.material.mu;

  // The states at the main pressure; N0 := N at q = 0 there (docs/model.md §1.13).
  std::vector<examples::grid_state const*> at_p;
  examples::grid_state const* zero = nullptr;
  for (auto const& s : grid) {
    if (std::abs(s.point.p - preset.pressure) > 1e-9 * preset.pressure) continue;
    at_p.push_back(&s);
    if (s.point.q_over_p == 0 && zero == nullptr) zero = &s;
  }
  if (zero == nullptr) {
    std::fprintf(stderr, "fig12: the grid has no q/p = 0 state at p = %g Pa\n", preset.pressure);
    return 1;
  }
  double const N0 = fabric::from_records(zero->contacts, zero->on_contour, 1.0).coordination();

  std::vector<panel> panels;
  std::string notes;
  for (double target : {0.1, 0.35, 0.65}) {
    panel pn;
    pn.target = target;
    examples::grid_state const* exact = nullptr;
    for (auto const* s : at_p)
      if (std::abs(s->point.q_over_p - target) < 1e-9) exact = s;
    if (exact != nullptr) {
      if (exact->relaxed) {
        pn.state = exact;
        pn.reached = true;
      } else if (!exact->failure.empty()) {
        pn.why_not = "q/p = " + examples::comparison::number(target) + ": its preparation failed (not reached): " +
                     exact->failure;
      } else {
        pn.why_not = "q/p = " + examples::comparison::number(target) + " did not relax (not reached)";
      }
    } else {
      for (auto const* s : at_p)
        if (s->relaxed && (pn.state == nullptr || std::abs(s->point.q_over_p - target) <
                                                      std::abs(pn.state->point.q_over_p - target) - 1e-12))
          pn.state = s;
      pn.why_not = "q/p = " + examples::comparison::number(target) + " is not in this preset's grid";
      if (pn.state != nullptr) pn.why_not += "; the nearest relaxed state is drawn in its place";
    }
    if (!pn.reached) notes += pn.why_not + "; ";
    if (pn.state == nullptr) {
      panels.push_back(std::move(pn));
      continue;
    }
    auto const& s = *pn.state;
    pn.f = forces::from_records(s.contacts, s.on_contour, mu);
    pn.fab = fabric::from_records(s.contacts, s.on_contour, N0, rose_bins / 2);
    std::size_t sliding = 0, on_line = 0;
    for (auto const& r : pn.f.rows)
      if (r.sliding) {
        ++sliding;
        if (std::abs(r.coulomb_ratio - 1) <= 1e-6) ++on_line;
      }
    pn.coulomb_on_line = sliding == 0 ? std::numeric_limits<double>::quiet_NaN() : double(on_line) / double(sliding);
    pn.crude_psi = crude_psi_deg(pn.fab.sliding_mean_folded_deg);
    panels.push_back(std::move(pn));
  }

  // Outputs, named after the paper's q/p (the state actually used is in fig12_states.csv and summary.json).
  polygrain::io::csv_writer idx((opt.out / "fig12_states.csv").string(),
                                {"label", "target_q_over_p", "state_q_over_p", "relaxed", "mu", "N0", "a0", "a1",
                                 "a2", "c0", "c1", "c2", "n_s", "sliding_mean_folded_deg", "mean_fn_N_per_m",
                                 "drawn", "reached"});
  double const nan = std::numeric_limits<double>::quiet_NaN();
  for (auto const& pn : panels) {
    std::string const label = qp_label(pn.target);
    if (pn.state == nullptr) {  // not reached: the panel says so, no data
      idx.row(label, pn.target, nan, 0, mu, N0, nan, nan, nan, nan, nan, nan, nan, nan, nan, 0, 0);
      continue;
    }
    auto const& s = *pn.state;
    {
      polygrain::io::csv_writer csv((opt.out / ("forces_" + label + ".csv")).string(),
                                    {"i", "j", "fn_over_mean", "ft_over_mean", "sliding", "phi_deg", "coulomb_ratio"});
      for (auto const& r : pn.f.rows) csv.row(r.i, r.j, r.fn, r.ft, int(r.sliding), r.phi_deg, r.coulomb_ratio);
    }
    {
      auto const all = fabric::histogram(s.contacts, s.on_contour, rose_bins, analysis::rose_range::full_turn);
      auto const sl = fabric::histogram(s.contacts, s.on_contour, rose_bins, analysis::rose_range::full_turn, true);
      polygrain::io::csv_writer csv((opt.out / ("roses_" + label + ".csv")).string(),
                                    {"phi_lo_deg", "phi_hi_deg", "phi_mid_deg", "omega", "omega_sliding", "omega_fit",
                                     "omega_sliding_fit"});
      double const w = 360.0 / double(rose_bins);
      for (std::size_t k = 0; k < rose_bins; ++k) {
        double const mid = (double(k) + 0.5) * w;
        csv.row(double(k) * w, double(k + 1) * w, mid, all[k], sl[k], pn.fab.omega(mid), pn.fab.omega_sliding(mid));
      }
    }
    idx.row(label, pn.target, s.point.q_over_p, int(s.relaxed), mu, N0, pn.fab.a0, pn.fab.a1, pn.fab.a2, pn.fab.c0,
            pn.fab.c1, pn.fab.c2, pn.fab.sliding_fraction(), pn.fab.sliding_mean_folded_deg, pn.f.mean_fn, 1,
            int(pn.reached));
  }

  // Comparisons (docs/model.md §3): the mean folded sliding orientation near failure 38° ± 5° (and the crude ψ
  // 97° ± 8° derived from it); at low q/p the sliding branch vectors are ⟂ to the load (folded mean > 45°); n_s
  // grows with q/p over the reached states (beside fig13's count c0, the paper's literal "number of sliding
  // contacts"). A comparison needs its state reached.
  auto const& lo = panels[0];
  auto const& hi = panels[2];
  using examples::comparison;
  using examples::row_class;
  double const m_hi = hi.reached ? hi.fab.sliding_mean_folded_deg : nan;
  double const m_lo = lo.reached ? lo.fab.sliding_mean_folded_deg : nan;
  std::vector<double> ns;  // n_s of the reached panels, in q/p order
  std::string ns_at;
  for (auto const& pn : panels)
    if (pn.reached) {
      ns.push_back(pn.fab.sliding_fraction());
      ns_at += (ns_at.empty() ? "" : ", ") + examples::comparison::number(pn.target);
    }
  bool increasing = ns.size() >= 2;
  for (std::size_t k = 1; k < ns.size(); ++k) increasing = increasing && ns[k - 1] < ns[k];
  std::vector<comparison> comparisons = {
      comparison::within("forces.sliding_orientation_qp065",
                         "mean folded orientation of sliding branch vectors at q/p = 0.65 (deg from x1)", m_hi, 38, 5)
          .needs_state(hi.reached, hi.why_not),
      comparison::holds("forces.sliding_perpendicular_qp010",
                        "sliding branch vectors perpendicular to the load at q/p = 0.1: folded mean (deg)", m_lo,
                        m_lo > 45, "perpendicular to load", "> 45")
          .needs_state(lo.reached, lo.why_not),
      comparison::within("forces.crude_psi_qp065",
                         "crude flow direction psi = atan2(1 + tan(90 - m), 1 - tan(90 - m)) at q/p = 0.65 "
                         "(deg)",
                         hi.reached ? hi.crude_psi : nan, 97, 8)
          .as(row_class::derived, "forces.sliding_orientation_qp065 through the paper's formula")
          .needs_state(hi.reached, hi.why_not),
      comparison::holds("forces.ns_grows", "n_s grows with q/p over the reached states (q/p = " + ns_at + ")",
                        ns.empty() ? nan : ns.back(), increasing, "n_s grows with q/p", "strictly increasing")
          .as(row_class::alternative, "beside sliding.count_grows (fig13): the fraction N_s/N instead of the count"),
  };
  comparisons.back() = std::move(comparisons.back()).needs_state(ns.size() >= 2, "fewer than 2 states reached");

  bool finite = std::isfinite(N0);
  for (auto const& pn : panels)
    if (pn.state != nullptr)
      finite = finite && std::isfinite(pn.f.mean_fn) && std::isfinite(pn.fab.a0) && std::isfinite(pn.fab.c0) &&
             std::isfinite(pn.fab.sliding_fraction());
  std::ofstream js(opt.out / "summary.json");
  polygrain::io::json_writer j(js);
  j.begin_object().member("example", "fig12_force_distributions: force scatter and roses at q/p = 0.1, 0.35, 0.65");
  preset.write(j);
  j.member("mu", mu)
      .member("N0", N0)
      .member("N0_definition", "coordination of the interior polygons at q/p = 0, same p (docs/model.md §1.13)")
      .member("rose_bins", static_cast<unsigned long long>(rose_bins))
      .member("orientation_definition",
              "phi_fold = min(|phi mod 180|, 180 - |phi mod 180|) averaged over the interior ends of sliding contacts")
      .member("crude_psi_definition", "atan2(1 + tan(90 deg - m), 1 - tan(90 deg - m)), m = mean folded orientation")
      .member("note", notes);
  j.key("states").begin_array();
  for (auto const& pn : panels) {
    if (pn.state == nullptr) {
      j.begin_object()
          .member("target_q_over_p", pn.target)
          .member("reached", false)
          .member("note", pn.why_not)
          .end_object();
      continue;
    }
    auto const& s = *pn.state;
    j.begin_object()
        .member("target_q_over_p", pn.target)
        .member("reached", pn.reached)
        .member("note", pn.why_not)
        .member("state", s.point.name())
        .member("state_q_over_p", s.point.q_over_p)
        .member("probed", s.point.probed)
        .member("relaxed", s.relaxed)
        .member("sigma11_Pa", s.sigma11)
        .member("sigma22_Pa", s.sigma22)
        .member("contacts_selected", static_cast<unsigned long long>(pn.f.contacts()))
        .member("mean_fn_N_per_m", pn.f.mean_fn)
        .member("mean_abs_ft_over_mean_fn", pn.f.mean_abs_ft)
        .member("max_fn_over_mean", pn.f.max_fn)
        .member("sliding_contact_fraction", pn.f.sliding_fraction)
        .member("coulomb_fraction", pn.f.coulomb_fraction)
        .member("sliding_on_coulomb_line_fraction", pn.coulomb_on_line)
        .member("n_s", pn.fab.sliding_fraction())
        .member("a0", pn.fab.a0)
        .member("a1", pn.fab.a1)
        .member("a1_se", pn.fab.se_a1)
        .member("a2", pn.fab.a2)
        .member("a2_se", pn.fab.se_a2)
        .member("c0", pn.fab.c0)
        .member("c0_se", pn.fab.se_c0)
        .member("c1", pn.fab.c1)
        .member("c1_se", pn.fab.se_c1)
        .member("c2", pn.fab.c2)
        .member("c2_se", pn.fab.se_c2)
        .member("sliding_branch_vectors", static_cast<unsigned long long>(pn.fab.sliding_branch_vectors))
        .member("mean_folded_deg", pn.fab.mean_folded_deg)
        .member("sliding_mean_folded_deg", pn.fab.sliding_mean_folded_deg)
        .member("crude_psi_deg", pn.crude_psi)
        .end_object();
  }
  j.end_array();
  examples::write_comparisons(j, comparisons, opt.out);
  j.end_object();
  js << '\n';

  for (auto const& pn : panels)
    if (pn.state != nullptr)
      std::fprintf(stderr,
                 "fig12: q/p = %.2f (state %.2f%s): %zu contacts, n_s = %.3f, c1 = %.3f, sliding mean folded = %.1f "
                 "deg, crude psi = %.1f deg, sliding on the Coulomb line %.0f %%\n",
                 pn.target, pn.state->point.q_over_p, pn.state->relaxed ? "" : ", not relaxed", pn.f.contacts(),
                 pn.fab.sliding_fraction(), pn.fab.c1, pn.fab.sliding_mean_folded_deg, pn.crude_psi,
                 100 * pn.coulomb_on_line);
  if (!notes.empty()) std::fprintf(stderr, "fig12: %s\n", notes.c_str());
  return finite ? 0 : 1;
}

// An error (a bad option value aside, which exits with 2) ends the program with "fig12_force_distributions: <what>" and exit code 1.
int main(int argc, char** argv) { return examples::main_reporting_errors("fig12_force_distributions", argc, argv, run_example); }
