// SPDX-License-Identifier: MIT
// Fig. 6 of the paper: the elastic envelopes dε^e(θ) of every q/p of the grid at p = preset.pressure, with the
// ellipse of Eq. hooke2 drawn from E, ν, α (Fourier sums of docs/model.md §1.11; least squares with errors beside),
// and the isotropy limit: the envelopes collapse below q/p ≈ 0.4 (docs/model.md §2, §3; common/isotropy_limit.hpp).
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
#include "common/isotropy_limit.hpp"
#include "common/lab_presets.hpp"
#include "common/state_grid.hpp"
#include "polygrain/analysis/elastic_response.hpp"
#include "polygrain/io/csv_writer.hpp"
#include "polygrain/io/json_writer.hpp"
#include "polygrain/protocol/probe_result.hpp"

namespace analysis = polygrain::analysis;
using examples::nan_value;

namespace {

constexpr double pi = 3.14159265358979323846;

}  // namespace

static int run_example(int argc, char** argv) {
  auto const opt = examples::parse_options(argc, argv, "out/fig06_elastic_envelopes", examples::lattice_option::accepted);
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

  // 2. The isotropy limit (relaxed states with elastic constants only; the others are flagged and skipped), by the
  // definition Fig. 5 shares: a < 0.01 and |α| < 0.02 (common/isotropy_limit.hpp).
  std::vector<std::string> notes;
  for (auto const& s : states)
    if (!(s.relaxed && s.has_elastic))
      notes.push_back("skipped " + s.point.name() + " in the isotropy limit: " + s.note);
  auto const limit = examples::isotropy_limit_of(states);
  if (!limit.note.empty()) notes.push_back(limit.note);
  // Over the paper's window q/p ≤ 0.4 (its isotropy limit, so a diagnostic, not a comparison): max |α| and the
  // relative spread of E.
  double max_alpha_04 = nan_value;
  double Emin = nan_value, Emax = nan_value, Esum = 0;
  int nE = 0;
  for (auto const& s : states) {
    if (!(s.relaxed && s.has_elastic) || s.point.q_over_p > 0.4 + 1e-9) continue;
    max_alpha_04 = std::isfinite(max_alpha_04) ? std::max(max_alpha_04, std::abs(s.alpha())) : std::abs(s.alpha());
    Emin = std::isfinite(Emin) ? std::min(Emin, s.E()) : s.E();
    Emax = std::isfinite(Emax) ? std::max(Emax, s.E()) : s.E();
    Esum += s.E();
    ++nE;
  }
  double const E_spread_04 = nE > 0 ? (Emax - Emin) / (Esum / nE) : nan_value;

  // 3. summary.json.
  std::ofstream js(opt.out / "summary.json");
  polygrain::io::json_writer j(js);
  j.begin_object().member("example", "fig06_elastic_envelopes: elastic envelopes de^e(theta) for every q/p at p");
  preset.write(j);
  j.member("elastic_method",
           "Fourier sums of R(theta) (docs/model.md §1.11); least-squares compliance fit with errors beside")
      .member("isotropy_rule", "a < 0.01 and |alpha| < 0.02 (docs/model.md §3), walking up in q/p from q = 0")
      .member("isotropy_limit_last_isotropic_qp", limit.last_isotropic)
      .member("isotropy_limit_first_departed_qp", limit.first_departed)
      .member("isotropy_limit_interpolated_qp", limit.interpolated)
      .member("isotropy_limit_failed_by", limit.failed_by)
      .member("isotropy_limit_reached", limit.reached)
      .member("max_abs_alpha_qp_le_0.4", max_alpha_04)
      .member("E_relative_spread_qp_le_0.4", E_spread_04);
  j.key("notes").begin_array();
  for (auto const& n : notes) j.value(n);
  j.end_array();
  examples::write_N0_members(j, states);
  examples::write_states_members(j, states);
  using examples::comparison;
  using examples::row_class;
  examples::write_comparisons(j, {examples::isotropy_limit_row(limit), examples::alpha_below_04_row(max_alpha_04)},
                              opt.out);
  j.end_object();
  js << '\n';

  for (auto const& s : states)
    std::fprintf(stderr, "fig06: q/p = %.2f: E = %.4g MPa (LS %.4g +- %.2g), nu = %.4f +- %.2g, alpha = %+.4f +- %.2g, "
                 "a = %.4f%s%s\n",
                 s.point.q_over_p, s.E() / 1e6, s.has_elastic ? s.least_squares.E / 1e6 : nan_value, s.E_se() / 1e6,
                 s.nu(), s.nu_se(), s.alpha(), s.alpha_se(), s.a, s.relaxed ? "" : " [NOT RELAXED]",
                 s.probes_unconverged ? " [probe caps]" : "");
  std::fprintf(stderr, "fig06: isotropy limit q/p = %.3f (last isotropic %.2f, first departed %.2f by %s; paper 0.4, "
               "0.3-0.5); max |alpha| for q/p <= 0.4: %.4f\n",
               limit.interpolated, limit.last_isotropic, limit.first_departed, limit.failed_by.c_str(), max_alpha_04);
  for (auto const& n : notes) std::fprintf(stderr, "fig06: note: %s\n", n.c_str());
  bool const finite = examples::relaxed_states_finite(states) && limit.states > 0 && std::isfinite(limit.interpolated);
  return finite ? 0 : 1;
}

// An error (a bad option value aside, which exits with 2) ends the program with "fig06_elastic_envelopes: <what>" and exit code 1.
int main(int argc, char** argv) { return examples::main_reporting_errors("fig06_elastic_envelopes", argc, argv, run_example); }
