// SPDX-License-Identifier: MIT
// Fig. 13 of the paper: the fabric of the sliding contacts, Ω^s(ϕ) = (N0/2π)[c0 + c1 cos2ϕ + c2 cos4ϕ], against q/p
// at p = 160 kPa, with N_s = c0·N0 (sliding branch vectors per interior polygon) and n_s = N_s/N (docs/model.md §2
// Fig. 13, §1.13). Interior polygons only; N0 = N of the q/p = 0 state at the same p (the c's are normalised by it).
// Writes sliding_fabric_vs_qp.csv, summary.json, comparisons.tsv; examples/figures/fig13_sliding_fabric.gp draws it.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "common/comparison.hpp"
#include "common/fabric_figure.hpp"
#include "common/state_grid.hpp"
#include "polygrain/analysis/fabric.hpp"
#include "polygrain/io/csv_writer.hpp"
#include "polygrain/io/json_writer.hpp"

namespace analysis = polygrain::analysis;
using examples::comparison;

namespace {

double const kNaN = std::numeric_limits<double>::quiet_NaN();
double const low_q_over_p = 0.2;  // "low q/p" for the sign of c1: 0 < q/p ≤ 0.2

/// One row of sliding_fabric_vs_qp.csv.
struct row : examples::fabric_row_base {
  double N = kNaN, Ns = kNaN, ns = kNaN, a0 = kNaN;
  std::size_t bodies = 0, sliding_ends = 0;
  double c0 = kNaN, c1 = kNaN, c2 = kNaN, d1 = kNaN, d2 = kNaN;
  double se_c0 = kNaN, se_c1 = kNaN, se_c2 = kNaN, se_d1 = kNaN, se_d2 = kNaN;
  double sliding_fold_deg = kNaN;
};

}  // namespace

static int run_example(int argc, char** argv) {
  // 1. The grid; its states sorted by (p, q/p); N0 per pressure = N (interior polygons) of the q/p = 0 state there.
  examples::fabric_figure fig(argc, argv, "out/fig13_sliding_fabric");
  auto const& opt = fig.opt;
  auto const& preset = fig.preset;
  auto& notes = fig.notes;

  // 2. The sliding fabric of every state.
  auto const rows = fig.rows<row>([](row& r, examples::grid_state const& s) {
    auto const f = analysis::fabric<double>::from_records(s.contacts, s.on_contour, r.N0);
    r.N = f.coordination();
    r.bodies = f.counted_bodies;
    r.sliding_ends = f.sliding_branch_vectors;
    r.Ns = double(f.sliding_branch_vectors) / double(f.counted_bodies);
    r.ns = f.sliding_fraction();
    r.a0 = f.a0;
    r.c0 = f.c0, r.c1 = f.c1, r.c2 = f.c2, r.d1 = f.d1, r.d2 = f.d2;
    r.se_c0 = f.se_c0, r.se_c1 = f.se_c1, r.se_c2 = f.se_c2, r.se_d1 = f.se_d1, r.se_d2 = f.se_d2;
    r.sliding_fold_deg = f.sliding_mean_folded_deg;
  });

  {
    std::string const file = (opt.out / "sliding_fabric_vs_qp.csv").string();
    // clang-format off
    polygrain::io::csv_writer csv(file, {"p", "q_over_p", "main", "relaxed", "all_relaxed", "interior_polygons",
                                         "sliding_ends", "N0", "N", "N_s", "n_s", "c0", "se_c0", "c1", "se_c1", "c2",
                                         "se_c2", "d1", "se_d1", "d2", "se_d2", "sliding_mean_folded_deg"});
    // clang-format on
    for (auto const& r : rows)
      csv.row(r.state->point.p, r.qp(), int(r.main), int(r.state->relaxed), int(r.state->all_relaxed), r.bodies,
              r.sliding_ends, r.N0, r.N, r.Ns, r.ns, r.c0, r.se_c0, r.c1, r.se_c1, r.c2, r.se_c2, r.d1, r.se_d1, r.d2,
              r.se_d2, r.sliding_fold_deg);
  }

  // 3. The paper's expectations, on the relaxed states at p = preset.pressure.
  std::vector<row const*> main;
  for (auto const& r : rows)
    if (r.main && r.state->relaxed && std::isfinite(r.c0)) main.push_back(&r);
  // c1 < 0 at low q/p: the largest c1 over the states with 0 < q/p ≤ 0.2 that have sliding contacts.
  double max_c1_low = kNaN;
  std::size_t low_states = 0;
  for (auto const* r : main)
    if (r->qp() > 0 && r->qp() <= low_q_over_p + 1e-9 && r->sliding_ends > 0) {
      max_c1_low = low_states++ == 0 ? r->c1 : std::max(max_c1_low, r->c1);
    }
  if (low_states == 0) notes.push_back("no relaxed state with 0 < q/p <= 0.2 and sliding contacts: c1 check is NaN");
  // c0 rises with q/p: least-squares slope over all relaxed states at the main pressure (chord for 2 states).
  double c0_slope = kNaN, c0_slope_se = kNaN;
  {
    std::vector<double> x, y;
    for (auto const* r : main) {
      x.push_back(r->qp());
      y.push_back(r->c0);
    }
    auto const c0 = examples::slope_of(x, y);
    c0_slope = c0.slope;
    c0_slope_se = c0.se;
    if (!c0.failure.empty()) notes.push_back("c0 slope: fit failed (" + c0.failure + ")");
    if (x.size() < 3) notes.push_back("fewer than 3 relaxed states: the c0 slope is a chord or NaN");
  }
  // c0 (sliding contacts per particle) is the paper's literal "number of the sliding contacts" increasing: the
  // measured row. c1 < 0 restates fig12's "sliding branch vectors perpendicular to the load at low q/p" with
  // another statistic, so it stands beside that row and is not counted again.
  using examples::row_class;
  std::vector<comparison> comparisons{
      comparison::holds("sliding.count_grows", "c0 rises with q/p: slope dc0/d(q/p)", c0_slope, c0_slope > 0, "rises",
                        "> 0"),
      comparison::holds("sliding.c1_negative_low_qp",
                        "c1 at low q/p (max over our window 0 < q/p <= 0.2): sliding branch vectors perpendicular to "
                        "the load",
                        max_c1_low, max_c1_low < 0, "c1 < 0", "< 0")
          .as(row_class::alternative, "beside forces.sliding_perpendicular_qp010 (fig12): the cos 2phi coefficient "
                                      "instead of the folded mean"),
  };

  // 4. Summary.
  double const N0_main = fig.N0_of(preset.pressure);
  bool finite = std::isfinite(N0_main);
  for (auto const& r : rows)
    if (r.main && r.state->failure.empty() &&
        (!std::isfinite(r.c0) || !std::isfinite(r.c1) || !std::isfinite(r.c2) || !std::isfinite(r.ns)))
      finite = false;
  std::ofstream js(opt.out / "summary.json");
  polygrain::io::json_writer j(js);
  fig.begin_summary(j, "fig13_sliding_fabric: fabric c0, c1, c2 of the sliding contacts vs q/p",
                    "N of the q/p = 0 state at the same p (docs/model.md §1.13); c0, c1, c2 are divided by it");
  j.member("max_c1_low_q_over_p", max_c1_low)
      .member("slope_c0", c0_slope)
      .member("slope_c0_se", c0_slope_se);
  j.key("states").begin_array();
  for (auto const& r : rows) {
    examples::fabric_figure::begin_state(j, r, r.main && r.state->relaxed && std::isfinite(r.c0));
    j.member("N", r.N)
        .member("N_s", r.Ns)
        .member("n_s", r.ns)
        .member("c0", r.c0)
        .member("c0_se", r.se_c0)
        .member("c1", r.c1)
        .member("c1_se", r.se_c1)
        .member("c2", r.c2)
        .member("c2_se", r.se_c2)
        .member("d1", r.d1)
        .member("d2", r.d2)
        .member("sliding_mean_folded_deg", r.sliding_fold_deg)
        .end_object();
  }
  j.end_array();
  fig.end_summary(j, comparisons);
  js << '\n';

  for (auto const* r : main)
    std::fprintf(stderr, "fig13: q/p = %.2f  N_s = %.3f  n_s = %.3f  c0 = %.4f  c1 = %+.4f (%.4f)  c2 = %+.4f (%.4f)\n",
                 r->qp(), r->Ns, r->ns, r->c0, r->c1, r->se_c1, r->c2, r->se_c2);
  std::fprintf(stderr, "fig13: max c1 at 0 < q/p <= 0.2 = %+.4f (paper: < 0), slope dc0/d(q/p) = %.4f (paper: > 0)\n",
               max_c1_low, c0_slope);
  return finite ? 0 : 1;
}

// An error (a bad option value aside, which exits with 2) ends the program with "fig13_sliding_fabric: <what>" and exit code 1.
int main(int argc, char** argv) { return examples::main_reporting_errors("fig13_sliding_fabric", argc, argv, run_example); }
