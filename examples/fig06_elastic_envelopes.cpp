// SPDX-License-Identifier: MIT
// Fig. 6 of the paper: the elastic envelopes dε^e(θ) of every q/p of the grid at p = preset.pressure, with the
// ellipse of Eq. hooke2 drawn from E, ν, α (Fourier sums of targets §1.11; least squares with errors beside), and
// the isotropy limit: the envelopes collapse (|α| < 0.02) below q/p ≈ 0.4 (targets §2 Fig. 6, §3).
// Writes elastic_env_p160.csv, elastic_ellipse_p160.csv, elastic_constants_p160.csv, summary.json;
// examples/figures/fig06_elastic_envelopes.gp draws it.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "common/comparison.hpp"
#include "common/elastic_states.hpp"
#include "common/example_cli.hpp"
#include "common/lab_presets.hpp"
#include "common/state_grid.hpp"
#include "polygrain/analysis/elastic_response.hpp"
#include "polygrain/io/csv_writer.hpp"
#include "polygrain/io/json_writer.hpp"
#include "polygrain/protocol/probe_result.hpp"

namespace analysis = polygrain::analysis;
using examples::nan_value;

namespace {

constexpr double alpha_limit = 0.02;  // targets §3: |α| < 0.02 below the isotropy limit
constexpr double a_limit = 0.01;      // and a < 0.01
constexpr double pi = 3.14159265358979323846;

/// Where the envelopes stop collapsing: walking up in q/p from 0 over the usable states, the last q/p with
/// |α| < 0.02 before the first with |α| ≥ 0.02, and where α, interpolated linearly between the two, reaches ±0.02.
struct isotropy_limit {
  double last_collapsed = nan_value;  ///< largest grid q/p of the unbroken run of |α| < 0.02 from q = 0
  double first_departed = nan_value;  ///< the next usable q/p (NaN when every state collapses)
  double interpolated = nan_value;    ///< q/p where |α| crosses 0.02 (last_collapsed when none departs)
  bool reached = false;               ///< some state departs
  std::string note;
};

isotropy_limit find_isotropy_limit(std::vector<examples::elastic_state const*> const& usable) {
  isotropy_limit L;
  if (usable.empty()) {
    L.note = "no usable state";
    return L;
  }
  if (std::abs(usable.front()->point.q_over_p) > 1e-12) L.note = "no usable q = 0 state; the walk starts higher";
  for (std::size_t k = 0; k < usable.size(); ++k) {
    double const a = std::abs(usable[k]->alpha());
    if (a < alpha_limit) {
      L.last_collapsed = usable[k]->point.q_over_p;
      continue;
    }
    L.reached = true;
    L.first_departed = usable[k]->point.q_over_p;
    if (k == 0) {
      L.interpolated = usable[k]->point.q_over_p;
      L.note += std::string(L.note.empty() ? "" : "; ") + "the lowest state already has |alpha| >= 0.02";
    } else {
      // α linear between the two states; the first q/p where it reaches ±0.02 (the sign of the departed one).
      double const al0 = usable[k - 1]->alpha(), al1 = usable[k]->alpha();
      double const q0 = usable[k - 1]->point.q_over_p, q1 = usable[k]->point.q_over_p;
      double const target = al1 > 0 ? alpha_limit : -alpha_limit;
      L.interpolated = q0 + (target - al0) / (al1 - al0) * (q1 - q0);
    }
    return L;
  }
  L.interpolated = L.last_collapsed;
  L.note += std::string(L.note.empty() ? "" : "; ") + "every state has |alpha| < 0.02: the limit is above the grid";
  return L;
}

}  // namespace

int main(int argc, char** argv) {
  auto const opt = examples::parse_options(argc, argv, "out/fig06_elastic_envelopes");
  auto const preset = examples::make_lab_preset(opt);
  auto const grid = examples::load_or_run_grid(preset, examples::grid_points(preset), opt);
  auto states = examples::elastic_states(grid, preset.pressure);
  std::stable_sort(states.begin(), states.end(), [](auto const& x, auto const& y) {
    return x.point.q_over_p < y.point.q_over_p;
  });
  auto const grid_of = [&](examples::grid_point const& pt) -> examples::grid_state const& {
    for (auto const& g : grid)
      if (g.point.name() == pt.name() && g.point.probed) return g;
    throw polygrain::error("fig06: state " + pt.name() + " is not in the grid");
  };
  char tag[32];
  std::snprintf(tag, sizeof tag, "p%.0f", preset.pressure / 1e3);
  std::string const suffix = std::string("_") + tag + ".csv";

  // 1. The measured envelopes and R(θ), the Hooke ellipses, the constants per q/p.
  {
    polygrain::io::csv_writer env((opt.out / ("elastic_env" + suffix)).string(),
                                  {"q_over_p", "theta", "de_e", "dgamma_e", "R", "dp", "dq", "R_model",
                                   "probe_converged", "relaxed"});
    polygrain::io::csv_writer ell((opt.out / ("elastic_ellipse" + suffix)).string(),
                                  {"q_over_p", "theta", "de_e", "dgamma_e", "R"});
    polygrain::io::csv_writer cst((opt.out / ("elastic_constants" + suffix)).string(),
                                  {"q_over_p", "a", "a_se", "E", "E_se", "nu", "nu_se", "alpha", "alpha_se", "K", "G",
                                   "E_ls", "nu_ls", "alpha_ls", "asymmetry_ls", "asymmetry_se", "strain_residual",
                                   "R_residual", "relaxed", "probes_converged"});
    bool first_env = true, first_ell = true;  // a blank line between the blocks of two states (gnuplot polylines)
    for (auto const& s : states) {
      auto const& g = grid_of(s.point);
      if (!g.probes.empty()) {
        if (!first_env) env.blank_line();
        first_env = false;
      }
      Eigen::Matrix2d const C = s.has_elastic ? polygrain::analysis::elastic_response<double>::hooke_compliance(
                                                     s.E(), s.nu(), s.alpha())
                                               : Eigen::Matrix2d::Constant(nan_value);
      for (auto const& pr : g.probes) {
        auto const r = polygrain::protocol::response_of(pr);
        Eigen::Vector2d const ds(r.dp, r.dq);
        env.row(s.point.q_over_p, r.theta_degrees, r.elastic.de, r.elastic.dgamma,
                analysis::directional_compliance(r), r.dp, r.dq, ds.dot(C * ds) / (r.magnitude * r.magnitude),
                int(pr.converged()), int(s.relaxed));
      }
      if (s.has_elastic) {
        if (!first_ell) ell.blank_line();
        first_ell = false;
        for (int k = 0; k <= 72; ++k) {
          double const t = 5.0 * k, tr = t * pi / 180;
          Eigen::Vector2d const ds(preset.magnitude * std::cos(tr), preset.magnitude * std::sin(tr));
          Eigen::Vector2d const de = C * ds;
          ell.row(s.point.q_over_p, t, de(0), de(1), ds.dot(de) / (preset.magnitude * preset.magnitude));
        }
      }
      bool const ls = s.has_elastic;
      cst.row(s.point.q_over_p, s.a, s.a_se, s.E(), s.E_se(), s.nu(), s.nu_se(), s.alpha(), s.alpha_se(), s.K(),
              s.G(), ls ? s.least_squares.E : nan_value, ls ? s.least_squares.nu : nan_value,
              ls ? s.least_squares.alpha : nan_value, ls ? s.least_squares.asymmetry : nan_value,
              ls ? s.least_squares.asymmetry_error : nan_value, ls ? s.primary().strain_residual : nan_value,
              ls ? s.primary().R_residual : nan_value, int(s.relaxed), int(s.probes_unconverged == 0));
    }
  }

  // 2. The isotropy limit (relaxed states with elastic constants only; the others are flagged and skipped).
  std::vector<examples::elastic_state const*> usable;
  std::vector<std::string> notes;
  for (auto const& s : states) {
    if (s.relaxed && s.has_elastic)
      usable.push_back(&s);
    else
      notes.push_back("skipped " + s.point.name() + " in the isotropy limit: " + s.note);
  }
  auto const limit = find_isotropy_limit(usable);
  if (!limit.note.empty()) notes.push_back(limit.note);
  double max_alpha_04 = nan_value, max_a_collapsed = nan_value;  // max |α| for q/p ≤ 0.4; max a below the limit
  double Emin = nan_value, Emax = nan_value, Esum = 0;
  int nE = 0;
  for (auto const* s : usable) {
    if (s->point.q_over_p <= 0.4 + 1e-9) {
      max_alpha_04 = std::isfinite(max_alpha_04) ? std::max(max_alpha_04, std::abs(s->alpha())) : std::abs(s->alpha());
      Emin = std::isfinite(Emin) ? std::min(Emin, s->E()) : s->E();
      Emax = std::isfinite(Emax) ? std::max(Emax, s->E()) : s->E();
      Esum += s->E();
      ++nE;
    }
    if (std::isfinite(limit.last_collapsed) && s->point.q_over_p <= limit.last_collapsed + 1e-9 && std::isfinite(s->a))
      max_a_collapsed = std::isfinite(max_a_collapsed) ? std::max(max_a_collapsed, s->a) : s->a;
  }
  double const E_spread_04 = nE > 0 ? (Emax - Emin) / (Esum / nE) : nan_value;

  // 3. summary.json.
  std::ofstream js(opt.out / "summary.json");
  polygrain::io::json_writer j(js);
  j.begin_object().member("example", "fig06_elastic_envelopes: elastic envelopes de^e(theta) for every q/p at p");
  preset.write(j);
  j.member("elastic_method", "Fourier sums of R(theta) (targets 1.11); least-squares compliance fit with errors beside")
      .member("isotropy_rule", "|alpha| < 0.02 (targets 3), walking up in q/p from q = 0")
      .member("isotropy_limit_last_collapsed_qp", limit.last_collapsed)
      .member("isotropy_limit_first_departed_qp", limit.first_departed)
      .member("isotropy_limit_interpolated_qp", limit.interpolated)
      .member("isotropy_limit_reached", limit.reached)
      .member("max_abs_alpha_qp_le_0.4", max_alpha_04)
      .member("max_a_collapsed_states", max_a_collapsed)
      .member("E_relative_spread_qp_le_0.4", E_spread_04);
  j.key("notes").begin_array();
  for (auto const& n : notes) j.value(n);
  j.end_array();
  examples::write_N0_members(j, states);
  examples::write_states_members(j, states);
  using examples::comparison;
  examples::write_comparisons(
      j,
      {comparison::between("isotropy limit q/p (|alpha| crosses 0.02, interpolated)", limit.interpolated, 0.3, 0.5,
                           "0.4"),
       comparison::holds("max |alpha| over q/p <= 0.4 (envelopes collapse)", max_alpha_04,
                         std::isfinite(max_alpha_04) && max_alpha_04 < alpha_limit, "alpha = 0 for q/p <= 0.4",
                         "< 0.02"),
       comparison::holds("max a over the collapsed states", max_a_collapsed,
                         std::isfinite(max_a_collapsed) && max_a_collapsed < a_limit, "a = 0 below the isotropy limit",
                         "< 0.01")},
      opt.out);
  j.end_object();
  js << '\n';

  for (auto const& s : states)
    std::fprintf(stderr, "fig06: q/p = %.2f: E = %.4g MPa (LS %.4g +- %.2g), nu = %.4f +- %.2g, alpha = %+.4f +- %.2g, "
                 "a = %.4f%s%s\n",
                 s.point.q_over_p, s.E() / 1e6, s.has_elastic ? s.least_squares.E / 1e6 : nan_value, s.E_se() / 1e6,
                 s.nu(), s.nu_se(), s.alpha(), s.alpha_se(), s.a, s.relaxed ? "" : " [NOT RELAXED]",
                 s.probes_unconverged ? " [probe caps]" : "");
  std::fprintf(stderr, "fig06: isotropy limit q/p = %.3f (last collapsed %.2f, first departed %.2f; paper 0.4, "
               "0.3-0.5); max |alpha| for q/p <= 0.4: %.4f\n",
               limit.interpolated, limit.last_collapsed, limit.first_departed, max_alpha_04);
  for (auto const& n : notes) std::fprintf(stderr, "fig06: note: %s\n", n.c_str());
  bool const finite = examples::relaxed_states_finite(states) && !usable.empty() && std::isfinite(limit.interpolated);
  return finite ? 0 : 1;
}
