// SPDX-License-Identifier: MIT
// Fig. 2 of the paper: a "pathological" contact. The sharp vertex of a triangle is driven through a flat
// hexagon and back, so the overlap goes through 0 → 2 → 4 → 2 → 0 boundary crossings. Per step we record the
// crossings C_k, the contact line C, L_c = |C|, the overlap area A, its centroid and the elastic normal force
// kn·A/L_c, and check the paper's claim that the contact line (hence the force) changes continuously when a
// pair of crossings is born or dies. Writes fig02_steps.csv, fig02_shapes.csv, summary.json.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <vector>

#include "common/example_cli.hpp"
#include "polygrain/geometry/convex_overlap.hpp"
#include "polygrain/geometry/polygon.hpp"
#include "polygrain/io/csv_writer.hpp"
#include "polygrain/io/json_writer.hpp"

using polygrain::vec2;
using v2 = vec2<double>;
namespace geo = polygrain::geometry;

namespace {

struct step_record {
  double depth = 0;
  std::size_t crossings = 0;
  double area = 0, length = 0, force = 0;
  v2 line = v2::Zero(), tangent = v2::Zero(), centroid = v2::Zero();
  std::vector<v2> points;
};

}  // namespace

static int run_example(int argc, char** argv) {
  auto const opt = examples::parse_options(argc, argv, "out/fig02_contact_line");
  int const steps = opt.paper_scale() ? 6000 : 600;  // steps of the down-and-up stroke
  double const kn = 160e6;                     // Pa (paper)
  double const ell = 1e-3;                     // m: the lattice length; shapes below are in units of ℓ

  // A flat hexagon (0.4 ℓ thick) and a triangle whose apex (half-angle ≈ 19°) points down at it, slightly
  // tilted and off-centre so that no crossing is a symmetric special case.
  geo::polygon<double> const plate(std::vector<v2>{
      {-1.0 * ell, -0.2 * ell}, {1.0 * ell, -0.2 * ell}, {1.2 * ell, 0.0}, {1.0 * ell, 0.2 * ell}, {-1.0 * ell, 0.2 * ell}, {-1.2 * ell, 0.0}});
  geo::polygon<double> const tip(std::vector<v2>{{0.0, 0.0}, {0.35 * ell, 1.0 * ell}, {-0.35 * ell, 1.0 * ell}});
  double const tilt = 0.08;  // rad
  auto const plate_world = plate.world_vertices();
  // Apex from 0.1 ℓ above the plate's top to 0.25 ℓ below its bottom, and back.
  double const y_start = 0.3 * ell, y_lowest = -0.45 * ell;
  v2 const apex_body = tip.vertex(0);
  auto apex_depth_to_position = [&](double y_apex) {
    double const c = std::cos(tilt), s = std::sin(tilt);
    v2 const r(c * apex_body.x() - s * apex_body.y(), s * apex_body.x() + c * apex_body.y());
    return v2(v2(0.13 * ell, y_apex) - r);
  };

  std::vector<step_record> rec;
  rec.reserve(steps + 1);
  for (int k = 0; k <= steps; ++k) {
    double const phase = double(k) / steps;  // 0 → 1: down for the first half, up for the second
    double const y_apex = phase <= 0.5 ? y_start + (y_lowest - y_start) * 2 * phase
                                       : y_lowest + (y_start - y_lowest) * (2 * phase - 1);
    auto const tip_world = tip.world_vertices(apex_depth_to_position(y_apex), tilt);
    step_record r;
    r.depth = (0.2 * ell - y_apex) / ell;
    if (auto const o = geo::convex_overlap(plate_world, tip_world)) {
      r.crossings = o->crossing_count();
      r.area = o->area;
      r.line = o->contact_line;
      r.length = o->contact_length();
      r.centroid = o->centroid;
      r.force = kn * o->area / r.length;
      // Orientation rule of docs/model.md §1.3: n̂ ⟂ C from the plate (i) towards the tip (j), t̂ = ẑ × n̂.
      v2 n = v2(r.line.y(), -r.line.x()) / r.length;
      if (n.dot(v2(o->centroid - plate.centroid())) < 0) n = -n;
      r.tangent = polygrain::perp(n);
      r.points.assign(o->points.begin(), o->points.end());
    }
    rec.push_back(r);
  }

  // Per-step changes of |C| and f_n, split into the steps where the crossing count changes (a pair is born or
  // dies) and all the other steps with a contact on both sides.
  double jump_c_transition = 0, jump_f_transition = 0, jump_c_away = 0, jump_f_away = 0;
  double min_tangent_dot = 1;
  int transitions = 0, max_crossings = 0;
  for (int k = 1; k <= steps; ++k) {
    auto const &a = rec[k - 1], &b = rec[k];
    max_crossings = std::max(max_crossings, int(b.crossings));
    if (a.crossings == 0 || b.crossings == 0) continue;  // contact birth/death: not the claim under test
    double const dc = std::abs(b.length - a.length) / ell, df = std::abs(b.force - a.force) / (kn * ell);
    if (a.crossings != b.crossings) {
      ++transitions;
      jump_c_transition = std::max(jump_c_transition, dc);
      jump_f_transition = std::max(jump_f_transition, df);
    } else {
      jump_c_away = std::max(jump_c_away, dc);
      jump_f_away = std::max(jump_f_away, df);
    }
    min_tangent_dot = std::min(min_tangent_dot, a.tangent.dot(b.tangent));
  }

  {
    polygrain::io::csv_writer csv((opt.out / "fig02_steps.csv").string(),
                                  {"step", "apex_depth_ell", "crossings", "area_ell2", "Cx_ell", "Cy_ell", "Lc_ell",
                                   "xc_ell", "yc_ell", "fn_over_kn_ell", "tx", "ty", "C1x", "C1y", "C2x", "C2y",
                                   "C3x", "C3y", "C4x", "C4y", "C5x", "C5y", "C6x", "C6y"});
    for (int k = 0; k <= steps; ++k) {
      auto const& r = rec[k];
      csv.field(k).field(r.depth).field(r.crossings).field(r.area / (ell * ell)).field(r.line.x() / ell);
      csv.field(r.line.y() / ell).field(r.length / ell).field(r.centroid.x() / ell).field(r.centroid.y() / ell);
      csv.field(r.force / (kn * ell)).field(r.tangent.x()).field(r.tangent.y());
      for (std::size_t i = 0; i < 6; ++i) {
        if (i < r.points.size())
          csv.field(r.points[i].x() / ell).field(r.points[i].y() / ell);
        else
          csv.field("nan").field("nan");
      }
      csv.end_row();
    }
  }
  {
    // Outlines before and after the formation of the pathological contact (the two panels of Fig. 2):
    // halfway through the 2-crossing phase before the first step with 4, and the deepest point of the stroke.
    int first4 = -1;
    for (int k = 0; k <= steps && first4 < 0; ++k)
      if (rec[k].crossings == 4) first4 = k;
    polygrain::io::csv_writer csv((opt.out / "fig02_shapes.csv").string(), {"panel", "step", "shape", "x_ell", "y_ell"});
    for (int panel = 0; panel < 2 && first4 > 0; ++panel) {
      int const k = panel == 0 ? (first4 + steps / 15) / 2 : steps / 2;
      double const phase = double(k) / steps;
      double const y_apex = phase <= 0.5 ? y_start + (y_lowest - y_start) * 2 * phase
                                         : y_lowest + (y_start - y_lowest) * (2 * phase - 1);
      auto const tip_world = tip.world_vertices(apex_depth_to_position(y_apex), tilt);
      for (std::size_t i = 0; i <= plate_world.size(); ++i)
        csv.row(panel, k, "plate", plate_world[i % plate_world.size()].x() / ell, plate_world[i % plate_world.size()].y() / ell);
      for (std::size_t i = 0; i <= tip_world.size(); ++i)
        csv.row(panel, k, "tip", tip_world[i % tip_world.size()].x() / ell, tip_world[i % tip_world.size()].y() / ell);
      for (auto const& p : rec[k].points) csv.row(panel, k, "crossing", p.x() / ell, p.y() / ell);
      v2 const c0 = rec[k].centroid - rec[k].line / 2, c1 = rec[k].centroid + rec[k].line / 2;
      csv.row(panel, k, "C_from", c0.x() / ell, c0.y() / ell);
      csv.row(panel, k, "C_to", c1.x() / ell, c1.y() / ell);
    }
  }

  // Acceptance (docs/model.md §2, Fig. 2): the jump at a transition is no larger than the per-step change away
  // from it, and t̂ never flips.
  bool const continuous_c = jump_c_transition <= jump_c_away * (1 + 1e-9);
  bool const continuous_f = jump_f_transition <= jump_f_away * (1 + 1e-9);
  bool const no_flip = min_tangent_dot > 0;
  std::ofstream js(opt.out / "summary.json");
  polygrain::io::json_writer j(js);
  j.begin_object()
      .member("figure", "Fig. 2: pathological contact (2 -> 4 -> 2 crossings)")
      .member("fidelity", opt.fidelity)
      .member("steps", steps)
      .member("kn_Pa", kn)
      .member("ell_m", ell)
      .member("max_crossings", max_crossings)
      .member("crossing_transitions", transitions)
      .member("max_step_jump_Lc_at_transition_ell", jump_c_transition)
      .member("max_step_change_Lc_elsewhere_ell", jump_c_away)
      .member("max_step_jump_fn_at_transition_kn_ell", jump_f_transition)
      .member("max_step_change_fn_elsewhere_kn_ell", jump_f_away)
      .member("min_tangent_dot_between_steps", min_tangent_dot)
      .member("Lc_continuous", continuous_c ? "MATCH" : "MISS")
      .member("fn_continuous", continuous_f ? "MATCH" : "MISS")
      .member("tangent_never_flips", no_flip ? "MATCH" : "MISS")
      .member("paper_claim", "the contact line, and therefore the contact force, changes continuously")
      .end_object();
  js << '\n';
  std::fprintf(stderr,
               "fig02: %d transitions, max crossings %d; |C| jump at transitions %.3g vs %.3g elsewhere; "
               "fn jump %.3g vs %.3g; min t.t' %.6f\n",
               transitions, max_crossings, jump_c_transition, jump_c_away, jump_f_transition, jump_f_away,
               min_tangent_dot);
  return (max_crossings >= 4 && continuous_c && continuous_f && no_flip) ? 0 : 1;
}

// An error (a bad option value aside, which exits with 2) ends the program with "fig02_contact_line: <what>" and exit code 1.
int main(int argc, char** argv) { return examples::main_reporting_errors("fig02_contact_line", argc, argv, run_example); }
