// SPDX-License-Identifier: MIT
// Fig. 4 of the paper: the branch-vector network (one segment centroid → contact point per contact end, flagged
// interior / boundary / sliding) and the 36-bin orientation rose Ω(ϕ) with its fit a0, a1, a2, at q/p = 0 and at the
// paper's q/p = 0.7 at p = preset.pressure, or, when that state did not relax, the largest relaxed q/p drawn in its
// place and labelled so: the loss of contacts ⟂ to the load makes the rose elongated along x̂1, i.e. a1 > 0
// (docs/model.md §2, §1.13).
// Writes network_qp<q/p>.csv, rose_qp<q/p>.csv and summary.json; examples/figures/fig04_branch_network.gp draws it.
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
#include "polygrain/io/csv_writer.hpp"
#include "polygrain/io/json_writer.hpp"

namespace analysis = polygrain::analysis;
namespace contact = polygrain::contact;
using fabric = analysis::fabric<double>;

namespace {

constexpr std::size_t rose_bins = 36;

std::string qp_label(double qp) {
  char b[32];
  std::snprintf(b, sizeof b, "qp%.2f", qp);
  return b;
}

// Segment flags of the network file.
enum segment_kind { interior = 0, boundary = 1, sliding = 2 };
char const* kind_name(int k) { return k == interior ? "interior" : k == boundary ? "boundary" : "sliding"; }

/// One segment per contact end: from the centroid of the body to the contact point. Returns the segment count.
/// Coordinates in units of ℓ.
std::size_t write_network(std::string const& path, examples::grid_state const& s, double ell) {
  polygrain::io::csv_writer csv(path, {"body", "other", "x0_l", "y0_l", "x1_l", "y1_l", "flag", "kind", "phi_deg"});
  std::size_t n = 0;
  for (auto const& r : s.contacts) {
    std::uint32_t const ends[2] = {contact::first_of(r.key), contact::second_of(r.key)};
    polygrain::vec2<double> const* const branch[2] = {&r.geometry.branch_i, &r.geometry.branch_j};
    for (int e = 0; e < 2; ++e) {
      std::size_t const k = ends[e];
      int const kind = s.on_contour.at(k) ? boundary : r.force.sliding ? sliding : interior;
      double const x0 = s.x.at(k), y0 = s.y.at(k);
      double phi = std::atan2(branch[e]->y(), branch[e]->x()) * 180 / fabric::pi;
      if (phi < 0) phi += 360;
      csv.row(k, ends[1 - e], x0 / ell, y0 / ell, (x0 + branch[e]->x()) / ell, (y0 + branch[e]->y()) / ell, kind,
              kind_name(kind), phi);
      ++n;
    }
  }
  return n;
}

/// The 36-bin full-turn rose of all and of sliding branch vectors with the fitted 3-term series at the bin centre.
void write_rose(std::string const& path, examples::grid_state const& s, fabric const& f) {
  auto const all = fabric::histogram(s.contacts, s.on_contour, rose_bins, analysis::rose_range::full_turn);
  auto const sl = fabric::histogram(s.contacts, s.on_contour, rose_bins, analysis::rose_range::full_turn, true);
  polygrain::io::csv_writer csv(path, {"phi_lo_deg", "phi_hi_deg", "phi_mid_deg", "omega", "omega_sliding",
                                       "omega_fit", "omega_sliding_fit"});
  double const w = 360.0 / double(rose_bins);
  for (std::size_t k = 0; k < rose_bins; ++k) {
    double const mid = (double(k) + 0.5) * w;
    csv.row(double(k) * w, double(k + 1) * w, mid, all[k], sl[k], f.omega(mid), f.omega_sliding(mid));
  }
}

bool finite_fabric(fabric const& f) {
  return std::isfinite(f.a0) && std::isfinite(f.a1) && std::isfinite(f.a2) && std::isfinite(f.N0);
}

void write_state(polygrain::io::json_writer& j, examples::grid_state const& s, fabric const& f, std::size_t segments,
                 std::string const& role) {
  j.begin_object()
      .member("role", role)
      .member("state", s.point.name())
      .member("p_Pa", s.point.p)
      .member("q_over_p", s.point.q_over_p)
      .member("probed", s.point.probed)
      .member("relaxed", s.relaxed)
      .member("sigma11_Pa", s.sigma11)
      .member("sigma22_Pa", s.sigma22)
      .member("sigma12_Pa", s.sigma12)
      .member("bodies", static_cast<unsigned long long>(s.x.size()))
      .member("counted_bodies", static_cast<unsigned long long>(f.counted_bodies))
      .member("contacts", static_cast<unsigned long long>(s.contacts.size()))
      .member("counted_contacts", static_cast<unsigned long long>(f.counted_contacts))
      .member("network_segments", static_cast<unsigned long long>(segments))
      .member("coordination_N", f.coordination())
      .member("a0", f.a0)
      .member("a0_se", f.se_a0)
      .member("a1", f.a1)
      .member("a1_se", f.se_a1)
      .member("a2", f.a2)
      .member("a2_se", f.se_a2)
      .member("b1_sin2", f.b1)
      .member("b1_se", f.se_b1)
      .member("b2_sin4", f.b2)
      .member("b2_se", f.se_b2)
      .member("anisotropy_a", f.anisotropy_variable())
      .member("sliding_fraction_ns", f.sliding_fraction())
      .member("fit_rms", f.fit_rms)
      .member("noise_rms", f.noise_rms)
      .member("mean_folded_deg", f.mean_folded_deg)
      .end_object();
}

}  // namespace

static int run_example(int argc, char** argv) {
  auto const opt = examples::parse_options(argc, argv, "out/fig04_branch_network", examples::lattice_option::accepted);
  auto const preset = examples::make_lab_preset(opt);
  auto const grid = examples::load_or_run_grid(preset, examples::grid_points(preset), opt);

  // The states at the main pressure: q = 0, and the paper's second state q/p = 0.7 (σ1 = 272, σ3 = 48 kPa). If that
  // one did not relax (or the preset's grid does not reach it), it is not drawn as if it were an equilibrium: the
  // largest relaxed q/p is drawn in its place, labelled as such, and the paper's comparison at 0.7 is NOT REACHED.
  double const paper_high = 0.7;
  examples::grid_state const* zero = nullptr;
  examples::grid_state const* target = nullptr;
  examples::grid_state const* high = nullptr;  // what is drawn on the right
  for (auto const& s : grid) {
    if (std::abs(s.point.p - preset.pressure) > 1e-9 * preset.pressure) continue;
    if (s.point.q_over_p == 0 && zero == nullptr) zero = &s;
    if (std::abs(s.point.q_over_p - paper_high) < 1e-9) target = &s;
    if (s.relaxed && s.point.q_over_p > 0 && (high == nullptr || s.point.q_over_p > high->point.q_over_p)) high = &s;
  }
  if (zero == nullptr) {
    std::fprintf(stderr, "fig04: the grid has no q/p = 0 state at p = %g Pa\n", preset.pressure);
    return 1;
  }
  if (!zero->relaxed) {
    std::fprintf(stderr, "fig04: the q/p = 0 state at p = %g Pa did not relax: no figure\n", preset.pressure);
    return 1;
  }
  bool const reached = target != nullptr && target->relaxed;
  std::string why_not;  // empty when the paper's state is drawn
  if (!reached)
    why_not = target == nullptr ? "q/p = 0.7 is not in this preset's grid" : "q/p = 0.7 did not relax (not reached)";
  if (reached) high = target;
  if (high == nullptr) {
    std::fprintf(stderr, "fig04: no state with q/p > 0 relaxed at p = %g Pa: nothing to draw on the right\n",
                 preset.pressure);
    return 1;
  }
  std::string const note =
      reached ? "" : why_not + "; the largest relaxed q/p (" + examples::comparison::number(high->point.q_over_p) +
                         ") is drawn in its place";

  // N0 := N of the q = 0 state at the same p (interior polygons; docs/model.md §1.13).
  double const N0 = fabric::from_records(zero->contacts, zero->on_contour, 1.0).coordination();
  auto const f0 = fabric::from_records(zero->contacts, zero->on_contour, N0, rose_bins / 2);
  auto const fh = fabric::from_records(high->contacts, high->on_contour, N0, rose_bins / 2);

  double const ell = preset.protocol.material.ell;
  std::string const l0 = qp_label(zero->point.q_over_p), lh = qp_label(high->point.q_over_p);
  std::size_t const seg0 = write_network((opt.out / ("network_" + l0 + ".csv")).string(), *zero, ell);
  std::size_t const segh = write_network((opt.out / ("network_" + lh + ".csv")).string(), *high, ell);
  write_rose((opt.out / ("rose_" + l0 + ".csv")).string(), *zero, f0);
  write_rose((opt.out / ("rose_" + lh + ".csv")).string(), *high, fh);
  {  // which files the figure script draws
    polygrain::io::csv_writer idx((opt.out / "fig04_states.csv").string(),
                                  {"role", "label", "q_over_p", "relaxed", "a0", "a1", "a2", "N", "N0",
                                   "in_place_of_q_over_p"});
    double const nan = std::numeric_limits<double>::quiet_NaN();
    idx.row("zero", l0, zero->point.q_over_p, int(zero->relaxed), f0.a0, f0.a1, f0.a2, f0.coordination(), N0, nan);
    idx.row("high", lh, high->point.q_over_p, int(high->relaxed), fh.a0, fh.a1, fh.a2, fh.coordination(), N0,
            reached ? nan : paper_high);
  }

  // Comparisons: N0 ≈ 6 (model.md §3: 5.9–6.1); a1 ≈ 0 at q = 0 (our rule: within 2 standard errors); a1 > 0 at
  // q/p = 0.7, or NOT REACHED with the replacement state listed beside.
  bool const a1_zero = std::abs(f0.a1) <= 2 * f0.se_a1;
  using examples::comparison;
  using examples::row_class;
  std::string const high_text = "a1 at q/p = 0.7 (rose elongated along x1: contacts perpendicular to the load lost)";
  std::vector<comparison> comparisons = {
      comparison::between("fabric.N0", "initial coordination N0 (interior polygons, q/p = 0)", N0, 5.9, 6.1, "6.0"),
      comparison::holds("fabric.a1_qp0", "a1 at q/p = 0 (isotropic rose)", f0.a1, a1_zero, "a1 = 0", "|a1| <= 2 SE")
          .as(row_class::project_rule, "2 SE is our criterion for a1 = 0"),
      comparison::holds("fabric.a1_qp070", high_text, fh.a1, fh.a1 > 0, "a1 > 0", "> 0").needs_state(reached, why_not),
  };
  if (!reached)
    comparisons.push_back(comparison::holds("fabric.a1_replacement",
                                            "a1 at q/p = " + comparison::number(high->point.q_over_p) +
                                                ", drawn in place of 0.7",
                                            fh.a1, fh.a1 > 0, "a1 > 0 (at 0.7)", "> 0")
                              .as(row_class::diagnostic, "not the paper's state: " + why_not));

  bool const finite = finite_fabric(f0) && finite_fabric(fh) && std::isfinite(f0.se_a1) && N0 > 0;
  std::ofstream js(opt.out / "summary.json");
  polygrain::io::json_writer j(js);
  j.begin_object().member("example", "fig04_branch_network: branch-vector network and orientation rose");
  preset.write(j);
  j.member("N0", N0)
      .member("N0_definition", "coordination of the interior polygons at q/p = 0, same p (docs/model.md §1.13)")
      .member("rose_bins", static_cast<unsigned long long>(rose_bins))
      .member("rose_range", "full turn, 10 deg bins, per counted polygon and radian (fabric::histogram)")
      .member("high_state_q_over_p", high->point.q_over_p)
      .member("paper_high_state_q_over_p", paper_high)
      .member("paper_high_state_reached", reached)
      .member("note", note);
  j.key("states").begin_array();
  write_state(j, *zero, f0, seg0, "q = 0");
  write_state(j, *high, fh, segh, reached ? "the paper's q/p = 0.7" : "largest relaxed q/p, in place of 0.7");
  j.end_array();
  examples::write_comparisons(j, comparisons, opt.out);
  j.end_object();
  js << '\n';

  std::fprintf(stderr,
               "fig04: N0 = %.3f (paper 6.0); q/p = 0: a0 = %.3f, a1 = %.3f +- %.3f, a2 = %.3f; q/p = %.2f%s: "
               "a0 = %.3f, a1 = %.3f +- %.3f, a2 = %.3f%s%s\n",
               N0, f0.a0, f0.a1, f0.se_a1, f0.a2, high->point.q_over_p, high->relaxed ? "" : " (not relaxed)", fh.a0,
               fh.a1, fh.se_a1, fh.a2, note.empty() ? "" : "\nfig04: ", note.c_str());
  return finite ? 0 : 1;
}

// An error (a bad option value aside, which exits with 2) ends the program with "fig04_branch_network: <what>" and exit code 1.
int main(int argc, char** argv) { return examples::main_reporting_errors("fig04_branch_network", argc, argv, run_example); }
