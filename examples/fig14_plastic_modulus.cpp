// SPDX-License-Identifier: MIT
// Fig. 14 of the paper: the plastic modulus h against the sliding fraction n_s = N_s/N of the reference, over
// every probed state of every pressure, with the exponential fit h = h0 exp(−n_s/n0) by linear regression of ln h
// and by nonlinear least squares (docs/model.md §1.12–§1.14, §2). h is the truncated-cosine fit of
// plastic_from_envelope over the full circle of probes, the paper's definition (Eq. yd), as in Fig. 11; the raw and
// interpolated argmax and the loading-branch alternative (dq ≥ 0) are fitted and written beside. The fabric counts
// interior polygons with N0 = N of the q/p = 0 state at the same p. States whose reference did not relax are
// flagged and dropped from the fits (model.md erratum 24). The plot shows h in MPa (model.md erratum 18). Writes
// h_vs_ns.csv, h_fit.json, summary.json; examples/figures/fig14_plastic_modulus.gp draws it.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <fstream>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "common/comparison.hpp"
#include "common/example_cli.hpp"
#include "common/lab_presets.hpp"
#include "common/plastic_states.hpp"
#include "common/state_grid.hpp"
#include "polygrain/analysis/least_squares.hpp"
#include "polygrain/io/csv_writer.hpp"
#include "polygrain/io/json_writer.hpp"

namespace analysis = polygrain::analysis;

namespace {

double const nan_ = std::numeric_limits<double>::quiet_NaN();

/// One exponential fit (NaN with a note when it cannot be made).
struct h_fit {
  std::string kind, method;
  std::size_t n = 0;
  bool ok = false;
  std::string note;
  analysis::exponential_fit<double> e;

  double h0() const { return ok ? e.h0 : nan_; }
  double n0() const { return ok ? e.x0 : nan_; }
  void write(polygrain::io::json_writer& j) const {
    j.begin_object()
        .member("kind", kind)
        .member("h_method", method)
        .member("states", n)
        .member("ok", ok)
        .member("note", note)
        .member("h0_Pa", h0())
        .member("h0_se_Pa", ok ? e.se_h0 : nan_)
        .member("h0_GPa", h0() / 1e9)
        .member("h0_se_GPa", ok ? e.se_h0 / 1e9 : nan_)
        .member("n0", n0())
        .member("n0_se", ok ? e.se_x0 : nan_)
        .member("cov_h0_n0", ok ? e.cov_h0_x0 : nan_)
        .member("rss", ok ? e.rss : nan_)
        .member("r_squared", ok ? e.r_squared : nan_)
        .member("iterations", ok ? e.iterations : std::size_t(0))
        .end_object();
  }
};

h_fit fit_h(std::vector<examples::plastic_state> const& states, std::string const& kind, std::string const& method) {
  h_fit r;
  r.kind = kind;
  r.method = method;
  std::vector<double> ns, h;
  for (auto const& s : states) {
    if (!s.usable(method) || !s.fabric_ok) continue;
    ns.push_back(s.n_s);
    h.push_back(examples::extraction_of(s, method).h);
  }
  r.n = ns.size();
  if (r.n < 3) {
    r.note = "only " + std::to_string(r.n) + " usable states (relaxed, analysed, fabric): the fit needs >= 3";
    return r;
  }
  try {
    r.e = kind == "log-linear" ? analysis::fit_exponential_log(ns, h) : analysis::fit_exponential_nonlinear(ns, h);
    r.ok = std::isfinite(r.e.h0) && std::isfinite(r.e.x0);
    if (!r.ok) r.note = "non-finite coefficients";
  } catch (std::exception const& ex) {
    r.note = ex.what();
  }
  return r;
}

}  // namespace

static int run(int argc, char** argv) {
  auto const opt = examples::parse_options(argc, argv, "out/fig14_plastic_modulus", examples::lattice_option::accepted);
  auto const preset = examples::make_lab_preset(opt);
  auto const grid = examples::load_or_run_grid(preset, examples::grid_points(preset), opt);
  auto const states = examples::plastic_states(grid);

  bool finite = false;
  std::map<double, double> N0_of;  // per pressure
  {
    polygrain::io::csv_writer csv((opt.out / "h_vs_ns.csv").string(),
                                  {"p", "q_over_p", "n_s", "h", "h_se", "h_raw", "h_interpolated", "N", "N0", "a",
                                   "relaxed", "used_in_fit", "probes_unconverged", "h_loading_branch", "lobe_ratio"});
    for (auto const& s : states) {
      N0_of[s.point.p] = s.N0;
      if (!s.analysed) continue;
      csv.row(s.point.p, s.point.q_over_p, s.n_s, s.plastic.fit.h, s.plastic.fit.h_error, s.plastic.raw.h,
              s.plastic.interpolated.h, s.N, s.N0, s.a, int(s.relaxed), int(s.usable() && s.fabric_ok),
              s.probes_unconverged, s.loading_ok ? s.loading.fit.h : nan_, s.lobe_ratio);
    }
    finite = std::any_of(states.begin(), states.end(), [](auto const& s) { return s.analysed; });
    for (auto const& s : states)
      if (s.analysed) finite = finite && std::isfinite(s.plastic.fit.h) && s.plastic.fit.h > 0 && std::isfinite(s.n_s);
  }

  std::vector<h_fit> fits = {fit_h(states, "log-linear", "fit"), fit_h(states, "nonlinear", "fit"),
                             fit_h(states, "log-linear", "interpolated"), fit_h(states, "log-linear", "raw"),
                             fit_h(states, "log-linear", "fit_loading_branch")};
  for (auto const& f : fits)
    if (f.ok) finite = finite && std::isfinite(f.e.se_h0) && std::isfinite(f.e.se_x0);
  auto const& L = fits[0];
  auto const& NL = fits[1];
  auto const& LB = fits[4];

  auto write_states = [&](polygrain::io::json_writer& j) {
    examples::write_state_list(j, states, [](examples::plastic_state const& s) { return s.usable() && s.fabric_ok; });
    j.key("N0_per_pressure").begin_array();
    for (auto const& [p, n0] : N0_of) j.begin_object().member("p_Pa", p).member("N0", n0).end_object();
    j.end_array();
  };
  {
    std::ofstream fj(opt.out / "h_fit.json");
    polygrain::io::json_writer j(fj);
    j.begin_object()
        .member("model", "h = h0 exp(-n_s/n0); log-linear = regression of ln h on n_s (analysis::fit_exponential_log), "
                         "nonlinear = least squares in h started from it (analysis::fit_exponential_nonlinear)")
        .member("n_s", "sliding fraction N_s/N of the reference, interior polygons (analysis::fabric)")
        .member("main", "fits[0]: log-linear with the truncated-cosine h over the full circle of probes (Eq. yd), "
                        "relaxed states of all pressures; fits[4]: the loading-branch alternative (dq >= 0)");
    j.key("fits").begin_array();
    for (auto const& f : fits) f.write(j);
    j.end_array();
    write_states(j);
    j.end_object();
    fj << '\n';
  }

  using examples::comparison;
  using examples::row_class;
  // The paper fits "an exponential" without saying how; the regression of ln h is the primary reading because it
  // weights every state's relative error equally (h spans a decade), the nonlinear fit stands beside it.
  std::vector<comparison> list = {
      comparison::between("hardening.h0", "h0 (GPa), log-linear fit, full-circle h", L.h0() / 1e9, 40, 160,
                          "80.0 ± 0.4"),
      comparison::between("hardening.n0", "n0, log-linear fit, full-circle h", L.n0(), 0.045, 0.09, "0.066 ± 0.002"),
      comparison::between("hardening.h0.nonlinear", "h0 (GPa), nonlinear fit", NL.h0() / 1e9, 40, 160, "80.0 ± 0.4")
          .as(row_class::alternative, "beside hardening.h0: least squares in h instead of ln h"),
      comparison::between("hardening.n0.nonlinear", "n0, nonlinear fit", NL.n0(), 0.045, 0.09, "0.066 ± 0.002")
          .as(row_class::alternative, "beside hardening.n0: least squares in h instead of ln h"),
      comparison::between("hardening.h0.loading_branch", "h0 (GPa), log-linear fit, loading-branch h", LB.h0() / 1e9,
                          40, 160, "80.0 ± 0.4")
          .as(row_class::alternative, "beside hardening.h0: h from the probes with dq >= 0 only"),
      comparison::between("hardening.n0.loading_branch", "n0, log-linear fit, loading-branch h", LB.n0(), 0.045, 0.09,
                          "0.066 ± 0.002")
          .as(row_class::alternative, "beside hardening.n0: h from the probes with dq >= 0 only"),
  };

  // A miss of h0 is a known one, measured and not explained by any candidate of the model (issue 15): the report
  // says where, so that a reader does not take it for an undiagnosed failure of this run.
  for (auto& c : list)
    if (c.id == "hardening.h0" && c.result == examples::verdict::miss)
      c = std::move(c).noting("cause not found: the model-level candidates and their measured effect on h are in "
                              "docs/reproduction.md, 'The h0 gap'");
  double const N0_main = N0_of.count(preset.pressure) ? N0_of[preset.pressure] : nan_;
  std::ofstream js(opt.out / "summary.json");
  polygrain::io::json_writer j(js);
  j.begin_object().member("example", "fig14_plastic_modulus: plastic modulus h vs sliding fraction n_s, all pressures");
  preset.write(j);
  j.member("h_method", "truncated-cosine least-squares fit (docs/model.md §1.12) over the full circle of probes (Eq. "
                       "yd); raw and interpolated argmax and the loading-branch alternative (dq >= 0) in h_vs_ns.csv")
      .member("plot_units", "h in MPa on the plot (docs/model.md erratum 18), Pa in the files")
      .member("fit_ok", L.ok)
      .member("fit_note", L.note)
      .member("fit_states", L.n)
      .member("h0_Pa", L.h0())
      .member("h0_se_Pa", L.ok ? L.e.se_h0 : nan_)
      .member("n0", L.n0())
      .member("n0_se", L.ok ? L.e.se_x0 : nan_)
      .member("r_squared_ln_h", L.ok ? L.e.r_squared : nan_)
      .member("nonlinear_h0_Pa", NL.h0())
      .member("nonlinear_h0_se_Pa", NL.ok ? NL.e.se_h0 : nan_)
      .member("nonlinear_n0", NL.n0())
      .member("nonlinear_n0_se", NL.ok ? NL.e.se_x0 : nan_)
      .member("nonlinear_note", NL.note)
      .member("N0_main_pressure", N0_main)
      .member("N0_close_to_6", std::isfinite(N0_main) && std::abs(N0_main - 6) <= 0.1);
  j.key("fits").begin_array();
  for (auto const& f : fits) f.write(j);
  j.end_array();
  write_states(j);
  examples::write_comparisons(j, list, opt.out);
  j.end_object();
  js << '\n';

  std::fprintf(stderr, "fig14: %zu probed states, %zu in the fit\n", states.size(), L.n);
  for (auto const& s : states)
    if (s.analysed)
      std::fprintf(stderr,
                   "  p = %3.0f kPa, q/p = %.2f%s: n_s = %.4f, h = %.3g Pa (raw %.3g, interp %.3g, loading branch "
                   "%.3g), N = %.3f, N0 = %.3f\n",
                   s.point.p / 1e3, s.point.q_over_p, s.relaxed ? "" : " (not relaxed, dropped)", s.n_s,
                   s.plastic.fit.h, s.plastic.raw.h, s.plastic.interpolated.h, s.loading_ok ? s.loading.fit.h : nan_,
                   s.N, s.N0);
    else
      std::fprintf(stderr, "  p = %3.0f kPa, q/p = %.2f: not analysed: %s\n", s.point.p / 1e3, s.point.q_over_p,
                   examples::note_of(s).c_str());
  for (auto const& f : fits)
    if (f.ok)
      std::fprintf(stderr, "fig14: %s (%s h): h0 = %.3g ± %.2g GPa, n0 = %.4f ± %.4f, R2 = %.3f [paper 80.0 GPa, 0.066]\n",
                   f.kind.c_str(), f.method.c_str(), f.e.h0 / 1e9, f.e.se_h0 / 1e9, f.e.x0, f.e.se_x0, f.e.r_squared);
    else
      std::fprintf(stderr, "fig14: %s (%s h): no fit: %s\n", f.kind.c_str(), f.method.c_str(), f.note.c_str());
  return finite ? 0 : 1;
}

int main(int argc, char** argv) { return examples::main_reporting_errors("fig14_plastic_modulus", argc, argv, run); }
