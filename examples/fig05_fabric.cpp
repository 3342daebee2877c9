// SPDX-License-Identifier: MIT
// Fig. 5 of the paper: the fabric coefficients a0, a1, a2 of the branch-vector distribution
// Ω(ϕ) = (N0/2π)[a0 + a1 cos2ϕ + a2 cos4ϕ] against q/p at p = 160 kPa (docs/model.md §2, §1.13), with the sin terms
// b1, b2 (coaxiality) and the residual of the 3-term form (and of the 2-term form, to show that a2 is needed).
// Interior polygons only; N0 = N of the q/p = 0 state at the same p. States come from the shared state grid.
// Writes fabric_vs_qp.csv, summary.json, comparisons.tsv; examples/figures/fig05_fabric.gp draws it.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "common/comparison.hpp"
#include "common/elastic_states.hpp"
#include "common/fabric_figure.hpp"
#include "common/isotropy_limit.hpp"
#include "common/state_grid.hpp"
#include "polygrain/analysis/fabric.hpp"
#include "polygrain/io/csv_writer.hpp"
#include "polygrain/io/json_writer.hpp"

namespace analysis = polygrain::analysis;
using examples::comparison;

namespace {

double const kNaN = std::numeric_limits<double>::quiet_NaN();
double const pi = 3.14159265358979323846;
std::size_t const residual_bins = 36;
double const paper_isotropy_q_over_p = 0.4;  // the paper's isotropy limit: "almost no open contacts for q < 0.4p"

/// One row of fabric_vs_qp.csv.
struct row : examples::fabric_row_base {
  double N = kNaN;
  std::size_t bodies = 0, contacts = 0;
  double a0 = kNaN, a1 = kNaN, a2 = kNaN, b1 = kNaN, b2 = kNaN;
  double se_a0 = kNaN, se_a1 = kNaN, se_a2 = kNaN, se_b1 = kNaN, se_b2 = kNaN;
  double fit_rms = kNaN, fit_rms_2term = kNaN, noise_rms = kNaN;
  double a() const { return 1 - a0; }
};

/// RMS over the half-turn bins of (histogram − bin average of (N0/2π)(a0 + a1 cos2ϕ)): the residual without a2,
/// computed exactly as fabric::fit_rms is for the 3-term form.
double two_term_residual(examples::grid_state const& s, analysis::fabric<double> const& f) {
  auto const h =
      analysis::fabric<double>::histogram(s.contacts, s.on_contour, residual_bins, analysis::rose_range::half_turn);
  double const w = pi / double(residual_bins);
  double r2 = 0;
  for (std::size_t k = 0; k < residual_bins; ++k) {
    double const lo = double(k) * w, hi = lo + w;
    double const cos2 = (std::sin(2 * hi) - std::sin(2 * lo)) / (2 * w);
    double const d = h[k] - f.N0 / (2 * pi) * (f.a0 + f.a1 * cos2);
    r2 += d * d;
  }
  return std::sqrt(r2 / double(residual_bins));
}

}  // namespace

static int run_example(int argc, char** argv) {
  // 1. The grid; its states sorted by (p, q/p); N0 per pressure = N (interior polygons) of the q/p = 0 state there.
  examples::fabric_figure fig(argc, argv, "out/fig05_fabric");
  auto const& opt = fig.opt;
  auto const& preset = fig.preset;
  auto& notes = fig.notes;

  // 2. The fabric of every state.
  auto const rows = fig.rows<row>([](row& r, examples::grid_state const& s) {
    auto const f = analysis::fabric<double>::from_records(s.contacts, s.on_contour, r.N0, residual_bins);
    r.N = f.coordination();
    r.bodies = f.counted_bodies;
    r.contacts = f.counted_contacts;
    r.a0 = f.a0, r.a1 = f.a1, r.a2 = f.a2, r.b1 = f.b1, r.b2 = f.b2;
    r.se_a0 = f.se_a0, r.se_a1 = f.se_a1, r.se_a2 = f.se_a2, r.se_b1 = f.se_b1, r.se_b2 = f.se_b2;
    r.fit_rms = f.fit_rms;
    r.noise_rms = f.noise_rms;
    r.fit_rms_2term = two_term_residual(s, f);
  });

  {
    std::string const file = (opt.out / "fabric_vs_qp.csv").string();
    // clang-format off
    polygrain::io::csv_writer csv(file, {"p", "q_over_p", "main", "relaxed", "all_relaxed", "interior_polygons",
                                         "contacts", "N0", "N", "a", "a0", "se_a0", "a1", "se_a1", "a2", "se_a2", "b1",
                                         "se_b1", "b2", "se_b2", "fit_rms", "fit_rms_2term", "noise_rms"});
    // clang-format on
    for (auto const& r : rows)
      csv.row(r.state->point.p, r.qp(), int(r.main), int(r.state->relaxed), int(r.state->all_relaxed), r.bodies,
              r.contacts, r.N0, r.N, r.a(), r.a0, r.se_a0, r.a1, r.se_a1, r.a2, r.se_a2, r.b1, r.se_b1, r.b2, r.se_b2,
              r.fit_rms, r.fit_rms_2term, r.noise_rms);
  }

  // 3. The paper's statements, on the relaxed states at p = preset.pressure.
  std::vector<row const*> main;
  for (auto const& r : rows)
    if (r.main && r.state->relaxed && std::isfinite(r.a0)) main.push_back(&r);
  double const N0_main = fig.N0_of(preset.pressure);
  // The isotropy limit, by the definition Fig. 6 shares (a < 0.01 and |α| < 0.02; common/isotropy_limit.hpp).
  auto const limit = examples::isotropy_limit_of(examples::elastic_states(fig.grid, preset.pressure));
  if (!limit.note.empty()) notes.push_back("isotropy limit: " + limit.note);
  double const our_limit = limit.interpolated;
  // Over the paper's window 0 < q/p < 0.4: max |a| (a diagnostic: the window is the paper's result). Below our own
  // limit: the largest |a1|/SE (a1 ≈ 0 within noise, our 2-SE rule).
  double max_a_below = kNaN, max_a1_below = kNaN, max_a1_sigma_below = kNaN;
  for (auto const* r : main) {
    if (r->qp() > 0 && r->qp() < paper_isotropy_q_over_p - 1e-9)
      max_a_below = std::isfinite(max_a_below) ? std::max(max_a_below, std::abs(r->a())) : std::abs(r->a());
    if (r->qp() > 0 && r->qp() < our_limit - 1e-9) {
      max_a1_below = std::isfinite(max_a1_below) ? std::max(max_a1_below, std::abs(r->a1)) : std::abs(r->a1);
      double const z = std::abs(r->a1) / r->se_a1;
      max_a1_sigma_below = std::isfinite(max_a1_sigma_below) ? std::max(max_a1_sigma_below, z) : z;
    }
  }
  if (!std::isfinite(max_a1_sigma_below)) notes.push_back("no relaxed state with 0 < q/p below our isotropy limit");
  // Above our limit: slopes of a0 and a1 against q/p over the relaxed states with q/p ≥ the limit.
  std::vector<double> x_hi, a0_hi, a1_hi;
  for (auto const* r : main)
    if (std::isfinite(our_limit) && r->qp() >= our_limit - 1e-9) {
      x_hi.push_back(r->qp());
      a0_hi.push_back(r->a0);
      a1_hi.push_back(r->a1);
    }
  auto const a0_slope = examples::slope_of(x_hi, a0_hi), a1_slope = examples::slope_of(x_hi, a1_hi);
  if (x_hi.size() < 3)
    notes.push_back("fewer than 3 relaxed states above our isotropy limit: the slopes above it are chords or NaN");
  row const* top = main.empty() ? nullptr : main.back();
  double const a2_sigma_top = top ? std::abs(top->a2) / top->se_a2 : kNaN;
  std::string const above = "above our isotropy limit (q/p >= " + comparison::number(our_limit) + ", " +
                            std::to_string(x_hi.size()) + " states)";

  using examples::row_class;
  std::vector<comparison> comparisons{
      comparison::between("fabric.N0", "initial coordination N0 (interior polygons, q/p = 0)", N0_main, 5.9, 6.1,
                          "6.0"),
      examples::isotropy_limit_row(limit),
      comparison::holds("fabric.a0_decreases", "a0 decreases " + above + ": slope da0/d(q/p)", a0_slope.slope,
                        a0_slope.slope < 0, "decreases", "< 0"),
      comparison::holds("fabric.a1_grows", "a1 grows " + above + ": slope da1/d(q/p)", a1_slope.slope,
                        a1_slope.slope > 0, "grows", "> 0"),
      comparison::holds("fabric.a1_noise_below_limit", "a1 ~ 0 below our isotropy limit: max |a1|/SE",
                        max_a1_sigma_below, max_a1_sigma_below < 2, "a1 ~ 0", "< 2 standard errors")
          .as(row_class::project_rule, "2 SE is our criterion for a1 ~ 0")
          .needs_state(std::isfinite(max_a1_sigma_below), "no relaxed state with 0 < q/p below our isotropy limit"),
      comparison::holds("fabric.a2_needed", "a2 needed: |a2|/SE at the highest relaxed q/p", a2_sigma_top,
                        a2_sigma_top > 2, "a2 needed for an accurate fit", "> 2 standard errors")
          .as(row_class::project_rule, "2 SE is our criterion for 'needed'"),
      comparison::between("fabric.a_paper_window", "a = 1 - a0, max |a| over 0 < q/p < 0.4 (the paper's window)",
                          max_a_below, 0, examples::isotropy_a_threshold, "a0 ~ 1")
          .as(row_class::diagnostic, "the window is the paper's isotropy limit; isotropy.limit is the comparison"),
  };

  // 4. Summary.
  bool finite = std::isfinite(N0_main);
  for (auto const& r : rows)
    if (r.main && r.state->failure.empty() && (!std::isfinite(r.a0) || !std::isfinite(r.a1) || !std::isfinite(r.a2) || !std::isfinite(r.N)))
      finite = false;
  std::ofstream js(opt.out / "summary.json");
  polygrain::io::json_writer j(js);
  fig.begin_summary(j, "fig05_fabric: fabric coefficients a0, a1, a2 of the branch vectors vs q/p",
                    "N of the q/p = 0 state at the same p (docs/model.md §1.13)");
  j.member("residual_bins", static_cast<unsigned long long>(residual_bins))
      .member("max_abs_a_below_0.4", max_a_below)
      .member("max_abs_a1_below_our_limit", max_a1_below)
      .member("max_abs_a1_over_se_below_our_limit", max_a1_sigma_below)
      .member("isotropy_rule", "a < 0.01 and |alpha| < 0.02 (docs/model.md §3), walking up in q/p from q = 0")
      .member("isotropy_limit_q_over_p", our_limit)
      .member("isotropy_limit_failed_by", limit.failed_by)
      .member("slope_a0_above_our_limit", a0_slope.slope)
      .member("slope_a0_above_our_limit_se", a0_slope.se)
      .member("slope_a1_above_our_limit", a1_slope.slope)
      .member("slope_a1_above_our_limit_se", a1_slope.se);
  j.key("states").begin_array();
  for (auto const& r : rows) {
    examples::fabric_figure::begin_state(j, r, r.main && r.state->relaxed && std::isfinite(r.a0));
    j.member("N0", r.N0)
        .member("N", r.N)
        .member("a0", r.a0)
        .member("a0_se", r.se_a0)
        .member("a1", r.a1)
        .member("a1_se", r.se_a1)
        .member("a2", r.a2)
        .member("a2_se", r.se_a2)
        .member("b1", r.b1)
        .member("b2", r.b2)
        .member("fit_rms", r.fit_rms)
        .member("fit_rms_2term", r.fit_rms_2term)
        .member("noise_rms", r.noise_rms)
        .end_object();
  }
  j.end_array();
  fig.end_summary(j, comparisons);
  js << '\n';

  for (auto const* r : main)
    std::fprintf(stderr, "fig05: q/p = %.2f  N = %.3f  a0 = %.4f  a1 = %+.4f (%.4f)  a2 = %+.4f (%.4f)  b1 = %+.4f\n",
                 r->qp(), r->N, r->a0, r->a1, r->se_a1, r->a2, r->se_a2, r->b1);
  std::fprintf(stderr, "fig05: N0 = %.3f (paper 6.0), isotropy limit q/p = %.3f (paper 0.4)\n", N0_main, our_limit);
  return finite ? 0 : 1;
}

// An error (a bad option value aside, which exits with 2) ends the program with "fig05_fabric: <what>" and exit code 1.
int main(int argc, char** argv) { return examples::main_reporting_errors("fig05_fabric", argc, argv, run_example); }
