// SPDX-License-Identifier: MIT
// Fig. 11 of the paper: the yield direction φ and the flow direction ψ against q/p at p = preset.pressure, with
// the stress–dilatancy lines φ = φ0 + φ'0 q/p and ψ = ψ0 + ψ'0 q/p by least squares with standard errors
// (docs/model.md §1.12, §1.14, §2). φ, ψ, h are the truncated-cosine fit of plastic_from_envelope over the full
// circle of probes, the paper's definition (Eq. yd: the maximum over all θ); the raw and interpolated argmax and
// the alternative reading over the axial-loading branch only (dq ≥ 0; see common/plastic_states.hpp) are fitted
// too and written beside. States whose reference did not relax are flagged and dropped from the fits
// (model.md erratum 24). Writes phi_psi_vs_qp.csv, stress_dilatancy_fit.json,
// summary.json; examples/figures/fig11_flow_rule.gp draws it.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "common/comparison.hpp"
#include "common/example_cli.hpp"
#include "common/lab_presets.hpp"
#include "common/plastic_states.hpp"
#include "common/state_grid.hpp"
#include "polygrain/analysis/taylor_fits.hpp"
#include "polygrain/io/csv_writer.hpp"
#include "polygrain/io/json_writer.hpp"

namespace analysis = polygrain::analysis;

namespace {

double const nan_ = std::numeric_limits<double>::quiet_NaN();

/// One stress–dilatancy fit and the numbers derived from it (NaN with a note when it cannot be made).
struct flow_fit {
  std::string method, scope;
  std::size_t n = 0;
  bool ok = false;
  std::string note;
  analysis::stress_dilatancy_fits<double> f;
  double qp_psi90 = nan_, qp_psi90_se = nan_;  ///< q/p where the fitted ψ = 90° (contractancy → dilatancy)
  double psi_065 = nan_, psi_065_se = nan_;    ///< fitted ψ at q/p = 0.65

  void write(polygrain::io::json_writer& j) const {
    j.begin_object()
        .member("method", method)
        .member("scope", scope)
        .member("states", n)
        .member("ok", ok)
        .member("note", note)
        .member("phi0_deg", ok ? f.phi0 : nan_)
        .member("phi0_se_deg", ok ? f.se_phi0 : nan_)
        .member("phi1_deg", ok ? f.phi1 : nan_)
        .member("phi1_se_deg", ok ? f.se_phi1 : nan_)
        .member("psi0_deg", ok ? f.psi0 : nan_)
        .member("psi0_se_deg", ok ? f.se_psi0 : nan_)
        .member("psi1_deg", ok ? f.psi1 : nan_)
        .member("psi1_se_deg", ok ? f.se_psi1 : nan_)
        .member("r_squared_phi", ok ? f.r_squared_phi : nan_)
        .member("r_squared_psi", ok ? f.r_squared_psi : nan_)
        .member("q_over_p_at_psi90", qp_psi90)
        .member("q_over_p_at_psi90_se", qp_psi90_se)
        .member("psi_at_qp065_deg", psi_065)
        .member("psi_at_qp065_se_deg", psi_065_se)
        .end_object();
  }
};

flow_fit fit_states(std::vector<examples::plastic_state const*> const& states, std::string const& method,
                    std::string const& scope) {
  flow_fit r;
  r.method = method;
  r.scope = scope;
  std::vector<double> qp, phi, psi;
  for (auto const* s : states) {
    if (!s->usable(method)) continue;
    auto const& e = examples::extraction_of(*s, method);
    qp.push_back(s->point.q_over_p);
    phi.push_back(e.phi);
    psi.push_back(e.psi);
  }
  r.n = qp.size();
  if (r.n < 3) {
    r.note = "only " + std::to_string(r.n) + " usable states (relaxed and analysed): a line with errors needs >= 3";
    return r;
  }
  try {
    r.f = analysis::stress_dilatancy_fits<double>::from(qp, phi, psi);
    r.ok = true;
    r.qp_psi90 = r.f.q_over_p_at_psi(90);
    r.qp_psi90_se = r.f.q_over_p_at_psi_se(90);
    auto const& c = r.f.psi_fit.covariance;
    double const x = 0.65;
    r.psi_065 = r.f.psi0 + r.f.psi1 * x;
    r.psi_065_se = std::sqrt(std::max(0.0, c(0, 0) + 2 * x * c(0, 1) + x * x * c(1, 1)));
  } catch (std::exception const& e) {
    r.note = e.what();
  }
  return r;
}

}  // namespace

static int run(int argc, char** argv) {
  auto const opt = examples::parse_options(argc, argv, "out/fig11_flow_rule", examples::lattice_option::accepted);
  auto const preset = examples::make_lab_preset(opt);
  auto const grid = examples::load_or_run_grid(preset, examples::grid_points(preset), opt);
  auto const all = examples::plastic_states(grid);

  std::vector<examples::plastic_state const*> main_states, every;
  for (auto const& s : all) {
    every.push_back(&s);
    if (s.point.p == preset.pressure) main_states.push_back(&s);
  }
  auto const& methods = examples::extraction_methods();

  bool finite = false;
  {
    polygrain::io::csv_writer csv((opt.out / "phi_psi_vs_qp.csv").string(),
                                  {"p", "q_over_p", "phi", "psi", "h", "method", "phi_se", "psi_se", "h_se", "relaxed",
                                   "used_in_fit", "main_pressure"});
    for (auto const& method : methods)
      for (auto const* s : every) {
        if (!(method == "fit_loading_branch" ? s->loading_ok : s->analysed)) continue;
        auto const& e = examples::extraction_of(*s, method);
        bool const main = s->point.p == preset.pressure;
        csv.row(s->point.p, s->point.q_over_p, e.phi, e.psi, e.h, method, e.phi_error, e.psi_error, e.h_error,
                int(s->relaxed), int(main && s->usable(method)), int(main));
      }
    finite = std::any_of(main_states.begin(), main_states.end(), [](auto const* s) { return s->analysed; });
    for (auto const* s : every)
      if (s->analysed)
        finite = finite && std::isfinite(s->plastic.fit.phi) && std::isfinite(s->plastic.fit.psi) &&
                 std::isfinite(s->plastic.fit.h);
  }

  // The fits: the primary method at the main pressure (the paper's), the argmaxes and the loading-branch reading
  // beside, and all pressures pooled.
  std::vector<flow_fit> fits;
  for (auto const& method : methods) fits.push_back(fit_states(main_states, method, "main pressure"));
  fits.push_back(fit_states(every, "fit", "all pressures pooled"));
  auto const& F = fits.front();
  auto const& B = fits[3];  // the loading-branch reading
  // The grid's probed q/p at the main pressure: how far the fit is an extrapolation at 0.65.
  double qp_top = nan_;
  for (auto const* s : main_states)
    if (s->usable()) qp_top = std::isfinite(qp_top) ? std::max(qp_top, s->point.q_over_p) : s->point.q_over_p;
  // A fit that had enough points must give finite numbers.
  for (auto const& f : fits)
    if (f.ok)
      finite = finite && std::isfinite(f.f.phi0) && std::isfinite(f.f.phi1) && std::isfinite(f.f.psi0) &&
               std::isfinite(f.f.psi1);

  // Measured (not fitted) numbers: ψ at the lowest q/p of the grid (q = 0: "plastic flow already under isotropic
  // stress"), the mean over q/p ≤ 0.1 beside, and min(φ − ψ) over the usable states.
  double psi_lowest = nan_, qp_lowest = std::numeric_limits<double>::infinity(), psi_low_mean = 0;
  double min_gap = std::numeric_limits<double>::infinity();
  std::size_t n_low = 0, n_gap = 0;
  for (auto const* s : main_states) {
    if (!s->usable()) continue;
    if (s->point.q_over_p < qp_lowest) {
      qp_lowest = s->point.q_over_p;
      psi_lowest = s->plastic.fit.psi;
    }
    if (s->point.q_over_p <= 0.1 + 1e-9) {
      psi_low_mean += s->plastic.fit.psi;
      ++n_low;
    }
    min_gap = std::min(min_gap, s->plastic.fit.phi - s->plastic.fit.psi);
    ++n_gap;
  }
  psi_low_mean = n_low ? psi_low_mean / double(n_low) : nan_;
  if (n_gap == 0) min_gap = qp_lowest = nan_;

  {
    std::ofstream fj(opt.out / "stress_dilatancy_fit.json");
    polygrain::io::json_writer j(fj);
    j.begin_object()
        .member("model", "phi = phi0 + phi1 q/p, psi = psi0 + psi1 q/p (degrees), ordinary least squares "
                         "(analysis::stress_dilatancy_fits); standard errors from sigma^2 (X^T X)^-1")
        .member("p_Pa", preset.pressure)
        .member("main_method", "fit")
        .member("main", "fits[0]: truncated-cosine phi, psi over the full circle of probes (Eq. yd) at the main "
                        "pressure, relaxed states only; fits[3]: the loading-branch alternative (probes with dq >= 0)");
    j.key("fits").begin_array();
    for (auto const& f : fits) f.write(j);
    j.end_array();
    examples::write_state_list(j, all, [&](examples::plastic_state const& s) {
      return s.point.p == preset.pressure && s.usable();
    });
    j.end_object();
    fj << '\n';
  }

  using examples::comparison;
  using examples::row_class;
  std::string const why_branch =
      "the half circle dq >= 0 only: at q = 0 it keeps the axial-loading lobe where the full circle may pick the "
      "lateral one";
  std::vector<comparison> list = {
      comparison::within("flow.psi0", "psi0 (deg), stress-dilatancy fit, full circle", F.ok ? F.f.psi0 : nan_, 46, 5,
                         "46 ± 0.75"),
      comparison::within("flow.psi1", "psi'0 (deg), stress-dilatancy fit, full circle", F.ok ? F.f.psi1 : nan_, 88.3,
                         15, "88.3 ± 0.6"),
      comparison::within("flow.phi0", "phi0 (deg), stress-dilatancy fit, full circle", F.ok ? F.f.phi0 : nan_, 78.9, 5,
                         "78.9 ± 0.2"),
      comparison::within("flow.phi1", "phi'0 (deg), stress-dilatancy fit, full circle", F.ok ? F.f.phi1 : nan_, 59.1,
                         15, "59.1 ± 0.4"),
      comparison::holds("flow.non_associated", "non-associated flow: min over q/p of phi - psi (deg), measured",
                        min_gap, std::isfinite(min_gap) && min_gap > 5, "phi != psi for all q/p", "> 5"),
      comparison::between("flow.qp_psi90", "contractancy -> dilatancy: q/p at fitted psi = 90 deg", F.qp_psi90, 0.4,
                          0.6, "0.498 (≈ 0.5)")
          .as(row_class::derived, "flow.psi0, flow.psi1: (90 - psi0)/psi'0"),
      comparison::between("flow.psi_low_qp", "psi at q = 0 (deg), measured at the lowest q/p of the grid", psi_lowest,
                          40, 52, "≈ 45")
          .as(row_class::derived, "the paper's number is its psi0 (flow.psi0), not a separate measurement"),
      comparison::within("flow.psi_at_065", "psi(q/p = 0.65) from the fit (deg)", F.psi_065, 103.4, 8)
          .as(row_class::derived, "flow.psi0 + 0.65 flow.psi1; an extrapolation beyond the highest relaxed q/p " +
                                      comparison::number(qp_top)),
      comparison::within("flow.psi0.loading_branch", "psi0 (deg), loading branch", B.ok ? B.f.psi0 : nan_, 46, 5,
                         "46 ± 0.75")
          .as(row_class::alternative, "beside flow.psi0: " + why_branch),
      comparison::within("flow.psi1.loading_branch", "psi'0 (deg), loading branch", B.ok ? B.f.psi1 : nan_, 88.3, 15,
                         "88.3 ± 0.6")
          .as(row_class::alternative, "beside flow.psi1"),
      comparison::within("flow.phi0.loading_branch", "phi0 (deg), loading branch", B.ok ? B.f.phi0 : nan_, 78.9, 5,
                         "78.9 ± 0.2")
          .as(row_class::alternative, "beside flow.phi0"),
      comparison::within("flow.phi1.loading_branch", "phi'0 (deg), loading branch", B.ok ? B.f.phi1 : nan_, 59.1, 15,
                         "59.1 ± 0.4")
          .as(row_class::alternative, "beside flow.phi1"),
  };

  std::ofstream js(opt.out / "summary.json");
  polygrain::io::json_writer j(js);
  j.begin_object().member("example", "fig11_flow_rule: yield and flow directions vs q/p with stress-dilatancy fits");
  preset.write(j);
  j.member("phi_method", "truncated-cosine least-squares fit (docs/model.md §1.12) over the full circle of probes (Eq. "
                         "yd); raw and interpolated argmax and the loading-branch alternative (dq >= 0) beside")
      .member("fit_ok", F.ok)
      .member("fit_note", F.note)
      .member("fit_states", F.n)
      .member("phi0_deg", F.ok ? F.f.phi0 : nan_)
      .member("phi0_se_deg", F.ok ? F.f.se_phi0 : nan_)
      .member("phi1_deg", F.ok ? F.f.phi1 : nan_)
      .member("phi1_se_deg", F.ok ? F.f.se_phi1 : nan_)
      .member("psi0_deg", F.ok ? F.f.psi0 : nan_)
      .member("psi0_se_deg", F.ok ? F.f.se_psi0 : nan_)
      .member("psi1_deg", F.ok ? F.f.psi1 : nan_)
      .member("psi1_se_deg", F.ok ? F.f.se_psi1 : nan_)
      .member("r_squared_phi", F.ok ? F.f.r_squared_phi : nan_)
      .member("r_squared_psi", F.ok ? F.f.r_squared_psi : nan_)
      .member("q_over_p_at_psi90", F.qp_psi90)
      .member("q_over_p_at_psi90_se", F.qp_psi90_se)
      .member("psi_at_qp065_deg", F.psi_065)
      .member("psi_at_qp065_se_deg", F.psi_065_se)
      .member("psi_lowest_qp_measured_deg", psi_lowest)
      .member("lowest_qp", qp_lowest)
      .member("psi_mean_qp_le_0.1_measured_deg", psi_low_mean)
      .member("min_phi_minus_psi_measured_deg", min_gap);
  j.key("fits").begin_array();
  for (auto const& f : fits) f.write(j);
  j.end_array();
  examples::write_state_list(j, all, [&](examples::plastic_state const& s) {
    return s.point.p == preset.pressure && s.usable();
  });
  examples::write_comparisons(j, list, opt.out);
  j.end_object();
  js << '\n';

  std::fprintf(stderr, "fig11: %zu usable states at p = %.0f kPa\n", F.n, preset.pressure / 1e3);
  for (auto const* s : main_states)
    if (s->analysed)
      std::fprintf(stderr,
                   "  q/p = %.2f%s: phi = %.1f (raw %.1f, interp %.1f, loading branch %.1f), psi = %.1f (raw %.1f, "
                   "interp %.1f, loading branch %.1f), lobe ratio %.3f\n",
                   s->point.q_over_p, s->relaxed ? "" : " (not relaxed, dropped)", s->plastic.fit.phi,
                   s->plastic.raw.phi, s->plastic.interpolated.phi, s->loading_ok ? s->loading.fit.phi : nan_,
                   s->plastic.fit.psi, s->plastic.raw.psi, s->plastic.interpolated.psi,
                   s->loading_ok ? s->loading.fit.psi : nan_, s->lobe_ratio);
    else
      std::fprintf(stderr, "  q/p = %.2f: not analysed: %s\n", s->point.q_over_p, examples::note_of(*s).c_str());
  if (F.ok)
    std::fprintf(stderr,
                 "fig11: phi = %.1f(%.1f) + %.1f(%.1f) q/p [paper 78.9 + 59.1], psi = %.1f(%.1f) + %.1f(%.1f) q/p "
                 "[paper 46 + 88.3]; psi = 90 at q/p = %.3f; psi(0.65) = %.1f\n",
                 F.f.phi0, F.f.se_phi0, F.f.phi1, F.f.se_phi1, F.f.psi0, F.f.se_psi0, F.f.psi1, F.f.se_psi1,
                 F.qp_psi90, F.psi_065);
  else
    std::fprintf(stderr, "fig11: no stress-dilatancy fit: %s\n", F.note.c_str());
  return finite ? 0 : 1;
}

int main(int argc, char** argv) { return examples::main_reporting_errors("fig11_flow_rule", argc, argv, run); }
