// SPDX-License-Identifier: MIT
// Fig. 10 of the paper: the plastic profiles κ1 = h dε^p·ψ̂/|dσ| and κ2 = h dε^p·ψ̂⊥/|dσ| against θ − φ, superposed
// over every probed state at p = preset.pressure, with the truncated cosine ⟨cos(θ − φ)⟩ that κ1 should collapse
// onto (docs/model.md §1.12, §2 Fig. 10, errata 20). φ, ψ, h are the truncated-cosine fit of plastic_from_envelope; the
// raw and interpolated argmax are written beside. Writes kappa_profiles.csv, kappa_rms.csv, summary.json;
// examples/figures/fig10_kappa_profiles.gp draws it.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "common/comparison.hpp"
#include "common/example_cli.hpp"
#include "common/lab_presets.hpp"
#include "common/plastic_states.hpp"
#include "common/state_grid.hpp"
#include "polygrain/io/csv_writer.hpp"
#include "polygrain/io/json_writer.hpp"

static int run(int argc, char** argv) {
  auto const opt = examples::parse_options(argc, argv, "out/fig10_kappa_profiles", examples::lattice_option::accepted);
  auto const preset = examples::make_lab_preset(opt);
  auto const grid = examples::load_or_run_grid(preset, examples::grid_points(preset), opt);
  auto const all = examples::plastic_states(grid);
  double const pi = 3.14159265358979323846;

  std::vector<examples::plastic_state const*> states;  // the probed states at the main pressure
  for (auto const& s : all)
    if (s.point.p == preset.pressure) states.push_back(&s);

  bool finite = !states.empty();
  std::size_t analysed = 0;
  {
    polygrain::io::csv_writer prof((opt.out / "kappa_profiles.csv").string(),
                                   {"p", "q_over_p", "theta", "theta_minus_phi", "kappa1", "kappa2", "cos_model",
                                    "relaxed", "probe_converged"});
    polygrain::io::csv_writer rms((opt.out / "kappa_rms.csv").string(),
                                  {"p", "q_over_p", "phi_fit", "psi_fit", "h_fit", "phi_se", "psi_se", "h_se",
                                   "phi_raw", "psi_raw", "h_raw", "phi_interpolated", "psi_interpolated",
                                   "h_interpolated", "fit_residual", "rms_kappa1_minus_cos", "rms_kappa2", "relaxed",
                                   "probes_unconverged", "phi_loading_branch", "psi_loading_branch", "lobe_ratio"});
    for (auto const* s : states) {
      if (!s->analysed) continue;
      ++analysed;
      auto const& pl = s->plastic;
      for (std::size_t k = 0; k < pl.kappa1.size(); ++k) {
        double const t = pl.theta_minus_phi[k];
        prof.row(s->point.p, s->point.q_over_p, s->theta[k], t, pl.kappa1[k], pl.kappa2[k],
                 std::max(0.0, std::cos(t * pi / 180)), int(s->relaxed), int(s->converged[k]));
        finite = finite && std::isfinite(t) && std::isfinite(pl.kappa1[k]) && std::isfinite(pl.kappa2[k]);
      }
      prof.blank_line();
      rms.row(s->point.p, s->point.q_over_p, pl.fit.phi, pl.fit.psi, pl.fit.h, pl.fit.phi_error, pl.fit.psi_error,
              pl.fit.h_error, pl.raw.phi, pl.raw.psi, pl.raw.h, pl.interpolated.phi, pl.interpolated.psi,
              pl.interpolated.h, pl.fit_residual, pl.kappa1_rms_misfit, pl.kappa2_rms, int(s->relaxed),
              s->probes_unconverged, s->loading_ok ? s->loading.fit.phi : std::nan(""),
              s->loading_ok ? s->loading.fit.psi : std::nan(""), s->lobe_ratio);
      finite = finite && std::isfinite(pl.fit.phi) && std::isfinite(pl.fit.psi) && std::isfinite(pl.fit.h) &&
               std::isfinite(pl.kappa1_rms_misfit) && std::isfinite(pl.kappa2_rms);
    }
  }
  finite = finite && analysed > 0;

  // The comparisons (docs/model.md §3, defaults): per relaxed analysed state RMS(κ1 − ⟨cos(θ − φ)⟩) < 0.15 and
  // RMS(κ2) < 0.2. They are residuals of the very truncated-cosine fit that gives φ, ψ, h (Figs. 11, 14), so they
  // are diagnostics, listed and not counted. An unrelaxed reference is never probed (state_grid), so none appears.
  using examples::comparison;
  using examples::row_class;
  std::vector<comparison> list;
  double worst1 = 0, worst2 = 0;
  std::size_t counted = 0;
  for (auto const* s : states) {
    if (!s->analysed || !s->relaxed) continue;  // in per_state with its note, not compared
    char q[32], id[48];
    std::snprintf(q, sizeof q, "q/p = %.2f", s->point.q_over_p);
    std::snprintf(id, sizeof id, "p%.0f_qp%.2f", s->point.p / 1e3, s->point.q_over_p);
    double const r1 = s->plastic.kappa1_rms_misfit;
    double const r2 = s->plastic.kappa2_rms;
    std::string const why = "a residual of the fit that gives phi, psi, h";
    list.push_back(comparison::holds(std::string("kappa.rms1.") + id,
                                     std::string("RMS(kappa1 - <cos(theta - phi)>), ") + q, r1, r1 < 0.15,
                                     "kappa1 collapses onto the truncated cosine", "< 0.15")
                       .as(row_class::diagnostic, why));
    list.push_back(comparison::holds(std::string("kappa.rms2.") + id, std::string("RMS(kappa2), ") + q, r2, r2 < 0.2,
                                     "kappa2 at noise level", "< 0.2")
                       .as(row_class::diagnostic, why));
    worst1 = std::max(worst1, r1);
    worst2 = std::max(worst2, r2);
    ++counted;
  }
  if (counted == 0) worst1 = worst2 = std::nan("");

  std::ofstream js(opt.out / "summary.json");
  polygrain::io::json_writer j(js);
  j.begin_object().member(
      "example", "fig10_kappa_profiles: plastic profiles kappa1, kappa2 vs theta - phi over the probed states");
  preset.write(j);
  j.member("phi_method",
           "truncated-cosine least-squares fit (docs/model.md §1.12) over the full circle of probes; raw and "
           "interpolated argmax and the loading-branch fit of Figs. 11, 14 in kappa_rms.csv")
      .member("two_lobes_note",
              "lobe_ratio = max |de^p| over dq < 0 / max over dq >= 0; ~1 at q = 0 (axial- and "
              "lateral-loading lobes): there the single-lobe model is an approximation and phi "
              "may fall on the dq < 0 lobe (phi > 180)")
      .member("kappa_definition",
              "kappa = h (de^p . psi_hat, de^p . psi_hat_perp) / |dsigma| with the fit's phi, psi, h")
      .member("states_analysed", analysed)
      .member("worst_rms_kappa1_minus_cos_relaxed", worst1)
      .member("worst_rms_kappa2_relaxed", worst2);
  j.key("per_state").begin_array();
  for (auto const* s : states) {
    j.begin_object().member("name", s->name).member("q_over_p", s->point.q_over_p).member("relaxed", s->relaxed);
    j.member("analysed", s->analysed).member("probes_unconverged", s->probes_unconverged);
    j.member("all_relaxed", s->all_relaxed)
        .member("probes_failed", s->probes_failed)
        .member("lobe_ratio", s->lobe_ratio);
    if (s->analysed) {
      auto const& pl = s->plastic;
      j.member("phi_deg", pl.fit.phi)
          .member("phi_se_deg", pl.fit.phi_error)
          .member("psi_deg", pl.fit.psi)
          .member("psi_se_deg", pl.fit.psi_error)
          .member("h_Pa", pl.fit.h)
          .member("h_se_Pa", pl.fit.h_error)
          .member("phi_raw_deg", pl.raw.phi)
          .member("phi_interpolated_deg", pl.interpolated.phi)
          .member("psi_raw_deg", pl.raw.psi)
          .member("psi_interpolated_deg", pl.interpolated.psi)
          .member("fit_residual", pl.fit_residual)
          .member("rms_kappa1_minus_cos", pl.kappa1_rms_misfit)
          .member("rms_kappa2", pl.kappa2_rms);
    }
    j.member("note", examples::note_of(*s)).end_object();
  }
  j.end_array();
  examples::write_comparisons(j, list, opt.out);
  j.end_object();
  js << '\n';

  std::fprintf(stderr, "fig10: %zu of %zu states at p = %.0f kPa analysed\n", analysed, states.size(),
               preset.pressure / 1e3);
  for (auto const* s : states)
    if (s->analysed)
      std::fprintf(stderr, "  q/p = %.2f%s: phi = %.1f, psi = %.1f deg, RMS(k1 - cos) = %.3f, RMS(k2) = %.3f\n",
                   s->point.q_over_p, s->relaxed ? "" : " (not relaxed)", s->plastic.fit.phi, s->plastic.fit.psi,
                   s->plastic.kappa1_rms_misfit, s->plastic.kappa2_rms);
    else
      std::fprintf(stderr, "  q/p = %.2f: not analysed: %s\n", s->point.q_over_p, examples::note_of(*s).c_str());
  return finite ? 0 : 1;
}

int main(int argc, char** argv) { return examples::main_reporting_errors("fig10_kappa_profiles", argc, argv, run); }
