// SPDX-License-Identifier: MIT
// h0_checks: candidate explanations of our plastic modulus h0 = 3.6 GPa against the paper's 80 GPa (Fig. 14,
// ln h = ln h0 − n_s/n0; docs/reproduction.md), each measured on a real simulation (docs/examples/h0_checks.md).
// At the Fig. 3 state (p, q) = (160, 40) kPa and at q = 0 (p = 160 kPa), with Bardet probes:
//   (a) h(|dσ|) = |dσ|/|dε^p(θ)| for |dσ| = 0.25, 0.5, 1, 2, 4 kPa at θ = 0°, 90°, 270°, and h by the paper's
//       definition (1/h = max over the circle of |dε^p|/|dσ|, plastic_from_envelope on N directions at 1 kPa);
//   (b) n_s at the Coulomb tolerances 1e-9, 1e-3, 1e-2 of μ·F_n^e (and the law's flag), over all polygons and over
//       the interior ones, with the h0 each n_s implies through ln h = ln h0 − n_s/n0 at n0 = 0.071;
//   (c) all of it again for each model variant (`variants` below: the literal Θ-gate of Eq. friction, the Coulomb
//       bound on the total forces, no tangential dashpot, the two literal readings of γb, the boundary damping per
//       segment, a 100× stricter relaxation), states prepared with the variant;
//   (d) for each, h from the strain of the interior polygons only (strain_gauge::interior_of) beside the contour's,
//       and the probes whose contour changed its topology;
//   (e) the slip of one contact on a load–unload cycle under each reading of Eq. (friction) (h0_contact_cycle.csv);
//   at 10×10 (quick) or 20×20 (paper fidelity or --side 20; α4 = 100 either way, not the paper's 10⁴).
// Writes h0_sweep.csv, h0_circle.csv, h0_sliding.csv, h0_table.csv, h0_contact_cycle.csv and summary.json into
// --out; progress on stderr. Extra options (handled before the common parser): --side N (lattice N×N), --circle N
// (directions of the circle; default smoke 5, quick and paper 12), --variants a,b,... (which variants, in that
// order; default all at quick and paper, the four at the preset's Δt at smoke).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "common/example_cli.hpp"
#include "common/lab_presets.hpp"
#include "common/plastic_states.hpp"
#include "common/state_grid.hpp"
#include "polygrain/analysis/boundary_stress.hpp"
#include "polygrain/analysis/contact_statistics.hpp"
#include "polygrain/contact/cundall_strack.hpp"
#include "polygrain/contact/friction_reading.hpp"
#include "polygrain/io/csv_writer.hpp"
#include "polygrain/io/json_writer.hpp"
#include "polygrain/io/progress_meter.hpp"
#include "polygrain/protocol/lab_simulation.hpp"
#include "polygrain/protocol/parallel_for.hpp"
#include "polygrain/protocol/prepare_state.hpp"
#include "polygrain/protocol/probe.hpp"
#include "polygrain/protocol/probe_set.hpp"

namespace protocol = polygrain::protocol;
namespace analysis = polygrain::analysis;
using polygrain::contact::friction_reading;
using sim_t = protocol::lab_simulation<double>;

namespace {

constexpr double not_a_number = std::numeric_limits<double>::quiet_NaN();
// The |dσ| sweep (Pa; docs/model.md §4: 0.25 … 4 kPa) at θ = 0° (isotropic compression), 90° (pure shear
// loading, dq > 0) and 270° (pure shear unloading, dq < 0; Table I); smoke fidelity runs only θ = 90° at 0.25, 1,
// 4 kPa, to stay within seconds.
std::vector<double> const magnitudes_full{250, 500, 1e3, 2e3, 4e3}, magnitudes_smoke{250, 1e3, 4e3};
std::vector<double> const sweep_thetas_full{0, 90, 270}, sweep_thetas_smoke{90};
constexpr double tolerances[] = {1e-9, 1e-3, 1e-2};  // Coulomb tolerances of the sliding count
// The slope that turns a change of n_s into a factor on h0: our n0 of the quick Fig. 14 fit with the loading-branch
// h (0.071; the full-circle fit gives 0.082, docs/reproduction.md). An input of this diagnostic, written to the
// summary as n0_used; the paper's 0.066 would change the factors by < 8 % in the exponent.
constexpr double n0_ours = 0.071;
constexpr double h0_paper = 80e9;                    // the paper's h0 (Pa)

/// One model variant: a named change of the protocol parameters, everything else at the preset's values. Each is an
/// alternative reading the paper leaves open (docs/model.md), measured for its effect on h, never a new default.
struct variant {
  char const* name;
  char const* what;
  bool sweep;  ///< also run the |dσ| sweep (the reference, the Θ-gate, the strict relaxation; others: the circle)
  bool smoke;  ///< part of the smoke default (runs at the preset's Δt)
  void (*apply)(protocol::protocol_parameters<double>&);
};

variant const variants[] = {
    {"return_mapping", "the reference: the library's defaults", true, true, [](auto&) {}},
    {"theta_gate", "Eq. (friction) read literally: the Θ-gate (docs/model.md erratum 14)", true, true,
     [](auto& p) { p.material.friction = friction_reading::theta_gate; }},
    {"total_bound", "Coulomb bound on the total forces |ft| <= mu max(fn, 0), dashpots included (§1.4)", false, true,
     [](auto& p) { p.material.bound_total_force = true; }},
    // α2 must be finite (paper_law_parameters): 1e9 makes γt = 1e-9/t_s, no dashpot to any measurable extent.
    {"no_tangential_damping", "no tangential dashpot: gamma_t = 1e-9/t_s (alpha2 = 1e9)", false, false,
     [](auto& p) { p.material.alpha2 = 1e9; }},
    // γb·Δt must stay well below the velocity-Verlet damping limit 2: 1000/t_s needs Δt = 0.001 t_s (20x the cost).
    {"gamma_b_1000",
     "alpha3 = t_b/t_s = 0.001 read as gamma_b = 1000/t_s (docs/model.md erratum 5), at dt = 0.001 t_s", false,
     false, [](auto& p) { p.gamma_b = 1000, p.dt = 0.001; }},
    {"gamma_b_0.001", "alpha3 read as gamma_b = 0.001/t_s (docs/model.md erratum 5)", false, false,
     [](auto& p) { p.gamma_b = 1e-3; }},
    {"per_segment", "boundary damping once per contour segment, the literal Eq. (fbound) (docs/model.md erratum 26)",
     false, true, [](auto& p) { p.damping = polygrain::boundary::boundary_damping::per_segment; }},
    // With the sweep: the relaxation end point is the candidate for the amplitude dependence of h at θ = 270°.
    {"drift_1e-11", "relaxation end point 100x stricter: strain drift 1e-11 per window, unbalanced force 1e-7",
     true, false, [](auto& p) { p.relaxation.strain_drift = 1e-11, p.relaxation.unbalanced_force = 1e-7; }},
};

variant const* find_variant(std::string const& name) {
  for (auto const& v : variants)
    if (name == v.name) return &v;
  return nullptr;
}

std::string variant_names() {
  std::string s;
  for (auto const& v : variants) s += std::string(s.empty() ? "" : ", ") + v.name;
  return s;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

[[noreturn]] void bad_option(char const* program, std::string const& what) {
  std::fprintf(stderr,
               "%s: %s\nextra options: --side N (lattice N x N, N >= 3), --circle N (directions, >= 5), "
               "--variants a,b,... (of: %s)\n",
               program, what.c_str(), variant_names().c_str());
  std::exit(2);
}

struct extra_options {
  int side = 0;            ///< 0: the fidelity's (smoke 5, quick 10, paper 20)
  std::size_t circle = 0;  ///< 0: the preset's directions (smoke 6, quick and paper 12)
  std::vector<variant const*> chosen;  ///< empty: the default of the fidelity
};

struct state_spec {
  char const* name;
  double p, q;
};

/// One sliding count: the law's flag (tolerance NaN) or the Coulomb test at a tolerance, over a population.
struct sliding_count {
  double tolerance = not_a_number;
  bool interior = true;
  std::size_t ends = 0, sliding_ends = 0;
  double n_s = not_a_number;
};

/// One probe of the |dσ| sweep (an index into the state's probe list).
struct sweep_entry {
  double theta = 0, magnitude = 0;
  std::size_t probe = 0;
};

struct state_run {
  variant const* model = nullptr;
  state_spec spec{};
  protocol::preparation_report<double> prep;
  double prep_wall = 0, probe_wall = 0;
  double sigma11 = not_a_number, sigma22 = not_a_number;
  examples::grid_state grid;                           ///< contacts, flags and the circle probes (plastic_states)
  std::vector<protocol::probe_result<double>> probes;  ///< all probes of the state: circle first, then the sweep
  std::vector<sweep_entry> sweep;
  std::vector<sliding_count> sliding;
  examples::plastic_state plastic;  ///< the circle's analysis (full circle and loading branch)
  examples::plastic_state interior;  ///< the same from the interior polygons' strain gauge
  bool plastic_ok = false;
  std::size_t changed_probes = 0, contour_changes = 0;  ///< circle probes whose contour changed topology; total changes
  std::string note;
  std::string failure;  ///< non-empty: the preparation stopped with this numerical_error (no probes)
};

extra_options parse_extra(int& argc, char** argv, std::vector<char*>& rest) {
  extra_options x;
  rest.assign(argv, argv + 1);
  for (int i = 1; i < argc; ++i) {
    std::string const arg = argv[i];
    if (arg == "--side" || arg == "--circle" || arg == "--variants") {
      if (i + 1 >= argc) bad_option(argv[0], "option " + arg + " needs a value");
      std::string const v = argv[++i];
      if (arg == "--variants") {
        x.chosen.clear();
        std::stringstream ss(v);
        std::string item;
        while (std::getline(ss, item, ',')) {
          auto const* found = find_variant(item);
          if (!found) bad_option(argv[0], "--variants: unknown variant '" + item + "'");
          x.chosen.push_back(found);
        }
        if (x.chosen.empty()) bad_option(argv[0], "--variants needs at least one variant");
        continue;
      }
      char* end = nullptr;
      long const n = std::strtol(v.c_str(), &end, 10);
      if (end == v.c_str() || *end != '\0')
        bad_option(argv[0], "option " + arg + " expects an integer, got '" + v + "'");
      if (arg == "--side") {
        if (n < 3 || n > 200) bad_option(argv[0], "--side expects 3 <= N <= 200, got '" + v + "'");
        x.side = int(n);
      } else {
        if (n < 5 || n > 360) bad_option(argv[0], "--circle expects 5 <= N <= 360, got '" + v + "'");
        x.circle = std::size_t(n);
      }
    } else {
      rest.push_back(argv[i]);
    }
  }
  return x;
}

std::vector<sliding_count> count_sliding(sim_t const& sim, double mu) {
  using cs = analysis::contact_statistics;
  auto const& records = sim.contacts();
  auto const& on_contour = sim.boundary().on_contour();
  auto const all = cs::count_all(sim.size());
  std::vector<sliding_count> out;
  for (bool interior : {false, true}) {
    auto const add = [&](double tol, cs const& s) {
      out.push_back({tol, interior, s.contact_ends, s.sliding_ends, s.sliding_fraction()});
    };
    add(not_a_number, interior ? cs::from_records(records, on_contour) : cs::from_records(records, all));
    for (double tol : tolerances)
      add(tol, interior ? cs::from_records_coulomb(records, on_contour, mu, tol)
                        : cs::from_records_coulomb(records, all, mu, tol));
  }
  return out;
}

/// The h extractions of a state, by name (NaN where the analysis failed).
struct h_values {
  double raw_full = not_a_number, interpolated_full = not_a_number, fit_full = not_a_number, fit_loading = not_a_number,
         raw_loading = not_a_number;
};

h_values h_of(examples::plastic_state const& p) {
  h_values h;
  if (p.analysed) {
    h.raw_full = p.plastic.raw.h;
    h.interpolated_full = p.plastic.interpolated.h;
    h.fit_full = p.plastic.fit.h;
  }
  if (p.loading_ok) {
    h.fit_loading = p.loading.fit.h;
    h.raw_loading = p.loading.raw.h;
  }
  return h;
}
h_values h_of(state_run const& s) { return h_of(s.plastic); }

/// |dε^p| of the interior gauge over the contour's, at the circle probe nearest θ = 90° (NaN if not measured).
double interior_share_90(state_run const& s) {
  auto const& probes = s.grid.probes;
  if (probes.empty()) return not_a_number;
  auto const nearest = std::min_element(probes.begin(), probes.end(), [](auto const& a, auto const& b) {
    return std::abs(a.theta - 90) < std::abs(b.theta - 90);
  });
  return nearest->interior_plastic.magnitude() / nearest->plastic.magnitude();
}

/// The probes of a grid state with the interior gauge's strains in place of the contour's (for plastic_states).
examples::grid_state with_interior_strains(examples::grid_state g) {
  for (auto& pr : g.probes) {
    pr.total = pr.interior_total;
    pr.plastic = pr.interior_plastic;
    pr.elastic = {pr.total.de - pr.plastic.de, pr.total.dgamma - pr.plastic.dgamma, pr.total.d12 - pr.plastic.d12};
  }
  return g;
}

double sweep_h(state_run const& s, sweep_entry const& e) {
  auto const& pr = s.probes[e.probe];
  double const m = pr.plastic.magnitude();
  return m > 0 && std::isfinite(m) ? e.magnitude / m : not_a_number;
}

double sliding_of(state_run const& s, double tol, bool interior) {
  for (auto const& c : s.sliding)
    if (c.interior == interior && (std::isnan(tol) ? std::isnan(c.tolerance) : c.tolerance == tol)) return c.n_s;
  return not_a_number;
}

std::string criterion_name(double tol) {
  if (std::isnan(tol)) return "law_flag";
  char b[32];
  std::snprintf(b, sizeof b, "coulomb_tol_%g", tol);
  return b;
}

/// One contact, the tangential spring alone (contact::cundall_strack) at a constant elastic normal force F: from an
/// elastic displacement Δx0 = preload·U_c (U_c = μF/kt, where sliding starts), the tangential displacement goes
/// 0 → U → 0 in 2·steps equal steps. A probe does this to a contact at a fraction of U_c (|dσ|/σ ~ 1/160).
struct cycle_row {
  friction_reading reading{};
  double preload = 0, amplitude = 0;  ///< Δx0/U_c and U/U_c
  double net_slip = 0;                ///< displacement not carried back elastically, −(Δx_end − Δx0), over U
  double travelled_slip = 0;          ///< Σ |v dt − dΔx| over the cycle, over U
  double force_change = 0;            ///< kt(Δx_end − Δx0)/(μF): the tangential force the cycle leaves
};

std::vector<cycle_row> contact_cycles(polygrain::contact::paper_law_parameters<double> const& m) {
  std::vector<cycle_row> out;
  double const fn = 1.0, steps = 1000;
  double const u_c = m.mu * fn / m.kt();
  for (auto const reading : {friction_reading::return_mapping, friction_reading::theta_gate})
    for (double preload : {0.0, 0.5, 0.9, 0.99, 0.999})
      for (double amplitude : {2e-3, 2e-2, 0.2, 2.0}) {  // no preload + amplitude lands exactly on the cap
        polygrain::contact::cundall_strack<double> const spring(m.kt(), m.mu, reading);
        polygrain::contact::cundall_strack<double>::history_type h{preload * u_c};
        polygrain::contact::contact_geometry<double> const g{};
        double const du = amplitude * u_c / steps, x0 = h.xi_t;
        double travelled = 0;
        for (int leg = 0; leg < 2; ++leg)
          for (int k = 0; k < int(steps); ++k) {
            polygrain::contact::contact_kinematics<double> kin{};
            kin.vt = leg == 0 ? du : -du;  // dt = 1
            polygrain::contact::contact_force<double> f{};
            f.fn = f.fn_elastic = fn;
            double const before = h.xi_t;
            spring.contribute(g, kin, h, 1.0, f);
            double const slip = std::abs(kin.vt - (h.xi_t - before));
            travelled += slip > 1e-12 * u_c ? slip : 0;  // below: the round-off of xi_t + v dt, not a slip
          }
        double const u = amplitude * u_c;
        out.push_back({reading, preload, amplitude, -(h.xi_t - x0) / u, travelled / u,
                       m.kt() * (h.xi_t - x0) / (m.mu * fn)});
      }
  return out;
}

void write_outputs(examples::example_options const& opt, examples::lab_preset const& preset, extra_options const& x,
                   std::size_t circle, std::vector<state_run> const& runs, double wall, bool complete) {
  {
    polygrain::io::csv_writer c((opt.out / "h0_sweep.csv").string(),
                                {"variant", "state", "theta", "dsigma_Pa", "de", "dgamma", "de_p", "dgamma_p",
                                 "total_per_Pa", "plastic_per_Pa", "h_theta_Pa", "converged"});
    for (auto const& s : runs)
      for (auto const& e : s.sweep) {
        auto const& pr = s.probes[e.probe];
        c.row(s.model->name, s.spec.name, e.theta, e.magnitude, pr.total.de, pr.total.dgamma, pr.plastic.de,
              pr.plastic.dgamma, pr.total.magnitude() / e.magnitude, pr.plastic.magnitude() / e.magnitude,
              sweep_h(s, e), int(pr.converged()));
      }
  }
  {
    polygrain::io::csv_writer c(
        (opt.out / "h0_circle.csv").string(),
        {"variant", "state", "theta", "dsigma_Pa", "de", "dgamma", "de_p", "dgamma_p", "plastic_per_Pa", "converged",
         "interior_de", "interior_dgamma", "interior_de_p", "interior_dgamma_p", "contour_changes"});
    for (auto const& s : runs)
      for (auto const& pr : s.grid.probes)
        c.row(s.model->name, s.spec.name, pr.theta, pr.dsigma.magnitude(), pr.total.de, pr.total.dgamma,
              pr.plastic.de, pr.plastic.dgamma, pr.plastic.magnitude() / pr.dsigma.magnitude(), int(pr.converged()),
              pr.interior_total.de, pr.interior_total.dgamma, pr.interior_plastic.de, pr.interior_plastic.dgamma,
              pr.contour_changes);
  }
  {
    // h0 implied by each n_s: a state on the line ln h = ln h0 − n_s/n0 gives h0 = h·exp(n_s/n0) (n0 = 0.071), and
    // a uniform change of n_s from the law's flag to this criterion scales the fitted h0 by exp(Δn_s/n0).
    polygrain::io::csv_writer c((opt.out / "h0_sliding.csv").string(),
                                {"variant", "state", "criterion", "tolerance", "population", "contact_ends",
                                 "sliding_ends", "n_s", "h_fit_loading_Pa", "h0_implied_Pa", "h0_factor_vs_flag"});
    for (auto const& s : runs) {
      double const h = h_of(s).fit_loading;
      for (auto const& k : s.sliding) {
        double const flag = sliding_of(s, not_a_number, k.interior);
        c.row(s.model->name, s.spec.name, criterion_name(k.tolerance), k.tolerance,
              k.interior ? "interior" : "all", k.ends, k.sliding_ends, k.n_s, h, h * std::exp(k.n_s / n0_ours),
              std::exp((k.n_s - flag) / n0_ours));
      }
    }
  }
  {
    polygrain::io::csv_writer c((opt.out / "h0_table.csv").string(),
                                {"variant", "state", "relaxed", "probes_converged", "probes", "h_raw_full_Pa",
                                 "h_interpolated_full_Pa", "h_fit_full_Pa", "h_fit_loading_Pa", "h_raw_loading_Pa",
                                 "h90_1kPa_Pa", "n_s_flag_interior", "h_fit_loading_interior_gauge_Pa",
                                 "h_raw_full_interior_gauge_Pa", "interior_plastic_share_90", "probes_contour_changed",
                                 "contour_changes", "prep_wall_s", "probe_wall_s"});
    for (auto const& s : runs) {
      auto const h = h_of(s);
      auto const hi = h_of(s.interior);
      std::size_t conv = 0;
      for (auto const& pr : s.probes) conv += pr.converged() ? 1 : 0;
      double h90 = not_a_number;
      for (auto const& e : s.sweep)
        if (e.theta == 90 && e.magnitude == 1e3) h90 = sweep_h(s, e);
      c.row(s.model->name, s.spec.name, int(s.prep.relaxation.converged), conv, s.probes.size(), h.raw_full,
            h.interpolated_full, h.fit_full, h.fit_loading, h.raw_loading, h90, sliding_of(s, not_a_number, true),
            hi.fit_loading, hi.raw_full, interior_share_90(s), s.changed_probes, s.contour_changes, s.prep_wall,
            s.probe_wall);
    }
  }
  {
    polygrain::io::csv_writer c((opt.out / "h0_contact_cycle.csv").string(),
                                {"reading", "preload_of_cap", "amplitude_of_cap_displacement", "net_slip_of_amplitude",
                                 "travelled_slip_of_amplitude", "residual_force_of_cap"});
    for (auto const& r : contact_cycles(preset.protocol.material))
      c.row(r.reading == friction_reading::theta_gate ? "theta_gate" : "return_mapping", r.preload, r.amplitude,
            r.net_slip, r.travelled_slip, r.force_change);
  }
  std::ofstream js(opt.out / "summary.json");
  polygrain::io::json_writer j(js);
  j.begin_object().member("example", "h0_checks: candidate explanations of h0 = 3.6 GPa against the paper's 80 GPa");
  preset.write(j);
  j.member("circle_directions", static_cast<unsigned long long>(circle))
      .member("side_option", x.side)
      .member("complete", complete)
      .member("wall_s", wall)
      .member("threads", opt.threads)
      .member("n0_used", n0_ours)
      .member("h0_paper_Pa", h0_paper);
  j.key("runs").begin_array();
  for (auto const& s : runs) {
    auto const h = h_of(s);
    j.begin_object()
        .member("variant", s.model->name)
        .member("variant_description", s.model->what)
        .member("state", s.spec.name)
        .member("p_Pa", s.spec.p)
        .member("q_Pa", s.spec.q)
        .member("reference_sigma11_Pa", s.sigma11)
        .member("reference_sigma22_Pa", s.sigma22)
        .member("preparation_relaxed", s.prep.relaxation.converged)
        .member("preparation_all_relaxed", s.prep.all_relaxed)
        .member("preparation_time_ts", s.prep.time)
        .member("preparation_wall_s", s.prep_wall)
        .member("probes_wall_s", s.probe_wall)
        .member("h_raw_full_circle_Pa", h.raw_full)
        .member("h_interpolated_full_circle_Pa", h.interpolated_full)
        .member("h_fit_full_circle_Pa", h.fit_full)
        .member("h_fit_loading_branch_Pa", h.fit_loading)
        .member("h_raw_loading_branch_Pa", h.raw_loading)
        .member("phi_fit_loading_branch_deg", s.plastic.loading_ok ? s.plastic.loading.fit.phi : not_a_number)
        .member("phi_raw_full_circle_deg", s.plastic.analysed ? s.plastic.plastic.raw.phi : not_a_number)
        .member("lobe_ratio", s.plastic.lobe_ratio)
        .member("h_fit_loading_branch_interior_gauge_Pa", h_of(s.interior).fit_loading)
        .member("h_raw_full_circle_interior_gauge_Pa", h_of(s.interior).raw_full)
        .member("interior_plastic_share_90", interior_share_90(s))
        .member("circle_probes_contour_changed", static_cast<unsigned long long>(s.changed_probes))
        .member("circle_contour_changes", static_cast<unsigned long long>(s.contour_changes))
        .member("note", s.note + (s.plastic.note.empty() ? "" : "; " + s.plastic.note));
    j.key("sweep").begin_array();
    for (auto const& e : s.sweep) {
      auto const& pr = s.probes[e.probe];
      j.begin_object()
          .member("theta_deg", e.theta)
          .member("dsigma_Pa", e.magnitude)
          .member("total_per_Pa", pr.total.magnitude() / e.magnitude)
          .member("plastic_per_Pa", pr.plastic.magnitude() / e.magnitude)
          .member("h_Pa", sweep_h(s, e))
          .member("converged", pr.converged())
          .end_object();
    }
    j.end_array();
    j.key("sliding").begin_array();
    for (auto const& k : s.sliding)
      j.begin_object()
          .member("criterion", criterion_name(k.tolerance))
          .member("population", k.interior ? "interior" : "all")
          .member("contact_ends", static_cast<unsigned long long>(k.ends))
          .member("sliding_ends", static_cast<unsigned long long>(k.sliding_ends))
          .member("n_s", k.n_s)
          .member("h0_implied_Pa", h.fit_loading * std::exp(k.n_s / n0_ours))
          .member("h0_factor_vs_flag", std::exp((k.n_s - sliding_of(s, not_a_number, k.interior)) / n0_ours))
          .end_object();
    j.end_array();
    j.end_object();
  }
  j.end_array();
  j.end_object();
  js << '\n';
}

}  // namespace

static int run_example(int argc, char** argv) {
  auto const wall0 = std::chrono::steady_clock::now();
  std::vector<char*> rest;
  auto const x = parse_extra(argc, argv, rest);
  auto const opt = examples::parse_options(int(rest.size()), rest.data(), "out/h0_checks");
  // The presets: smoke and quick as everywhere; "full" and "paper" here mean the quick protocol (α4 = 100, its
  // relaxation limits) on a 20×20 sample, not the paper's α4 = 10⁴ (rate_check: h changes by < 0.4 % from α4 = 50
  // to 200).
  examples::example_options base = opt;
  if (opt.paper_scale()) base.fidelity = "quick";
  auto preset = examples::make_lab_preset(base);
  preset.fidelity = opt.fidelity;
  if (opt.paper_scale()) preset.lattice = 20;
  if (x.side != 0) preset.lattice = x.side;
  std::size_t const circle = x.circle != 0 ? x.circle : opt.smoke() ? 5 : preset.directions;
  preset.directions = circle;
  double const mu = preset.protocol.material.mu;
  state_spec const states[] = {{"p160_q40", 160e3, 40e3}, {"p160_q0", 160e3, 0.0}};
  std::fprintf(stderr, "h0_checks: %dx%d, seed %llu, alpha4 = %g, %zu circle directions, %u thread(s)\n",
               preset.lattice, preset.lattice, preset.seed, preset.protocol.alpha4, circle, opt.threads);

  std::vector<variant const*> chosen = x.chosen;
  if (chosen.empty())
    for (auto const& v : variants)
      if (!opt.smoke() || v.smoke) chosen.push_back(&v);
  std::vector<state_run> runs;
  for (auto const* model : chosen) {
    auto prm = preset.protocol;
    model->apply(prm);
    auto const sample = preset.sample();
    std::vector<state_run> batch(std::size(states));
    std::vector<sim_t> sims;
    for (std::size_t s = 0; s < batch.size(); ++s) {
      batch[s].model = model;
      batch[s].spec = states[s];
      sims.push_back(protocol::make_lab_simulation(sample, prm));
    }
    // 1. The references, in parallel.
    double stages = 0;
    for (auto const& st : states) stages += double(protocol::preparation_stages(st.p, st.q, prm));
    polygrain::io::progress_meter prep(std::string("h0_checks: ") + model->name + ": preparing", stages);
    protocol::parallel_for(batch.size(), opt.threads, [&](std::size_t s) {
      auto const t0 = std::chrono::steady_clock::now();
      // A variant can break the sample (an unstable damping, say): that state is then reported as failed, with
      // the reason, and the other states and variants go on.
      try {
        batch[s].prep = protocol::prepare_state(sims[s], states[s].p, states[s].q, prm, &prep);
      } catch (polygrain::numerical_error const& e) {
        batch[s].failure = e.what();
      }
      batch[s].prep_wall = seconds_since(t0);
    });
    prep.finish();
    // 2. The probes of every state on one pool: the circle at 1 kPa, then the sweep where the circle lacks it.
    struct task {
      std::size_t state;
      double theta, magnitude;
    };
    std::vector<task> tasks;
    auto const thetas = protocol::probe_directions<double>(circle);
    for (std::size_t s = 0; s < batch.size(); ++s) {
      auto& b = batch[s];
      if (!b.failure.empty()) {
        b.note = "the preparation failed: " + b.failure;
        continue;
      }
      auto const& load = sims[s].boundary().load();
      auto const sigma = analysis::boundary_stress(load.points, load.forces, load.area);
      b.sigma11 = sigma(0, 0);
      b.sigma22 = sigma(1, 1);
      b.sliding = count_sliding(sims[s], mu);
      b.grid.point = {states[s].p, states[s].q / states[s].p, true};
      b.grid.relaxed = b.prep.relaxation.converged;
      b.grid.all_relaxed = b.prep.all_relaxed;
      b.grid.contacts = sims[s].contacts();
      b.grid.on_contour = sims[s].boundary().on_contour();
      if (!b.grid.relaxed) b.note = "the reference did not relax (probed anyway, flagged)";
      std::size_t k = 0;
      for (double t : thetas) tasks.push_back({s, t, 1e3}), ++k;
      if (model->sweep)
        for (double t : opt.smoke() ? sweep_thetas_smoke : sweep_thetas_full)
          for (double m : opt.smoke() ? magnitudes_smoke : magnitudes_full) {
            std::size_t found = k;
            for (std::size_t c = 0; c < thetas.size(); ++c)
              if (m == 1e3 && std::abs(thetas[c] - t) < 1e-9) found = c;
            if (found == k) tasks.push_back({s, t, m}), ++k;
            b.sweep.push_back({t, m, found});
          }
      b.probes.resize(k);
    }
    std::vector<std::size_t> first(batch.size(), tasks.size());
    for (std::size_t k = tasks.size(); k-- > 0;) first[tasks[k].state] = k;
    std::vector<double> task_wall(tasks.size(), 0);
    polygrain::io::progress_meter probes(std::string("h0_checks: ") + model->name + ": probes",
                                         double(tasks.size()));
    protocol::parallel_for(tasks.size(), opt.threads, [&](std::size_t k) {
      auto const t0 = std::chrono::steady_clock::now();
      auto const& t = tasks[k];
      auto const& ref = states[t.state];
      auto& slot = batch[t.state].probes[k - first[t.state]];
      try {
        slot = protocol::bardet_probe(sims[t.state], protocol::reference_stress<double>{ref.p + ref.q, ref.p - ref.q},
                                      t.theta, t.magnitude, prm);
      } catch (polygrain::numerical_error const&) {  // not converged, strains NaN: flagged in every output
        slot.theta = t.theta;
        slot.dsigma = protocol::stress_increment<double>::from_direction(t.theta, t.magnitude);
        slot.total = slot.plastic = slot.elastic = {not_a_number, not_a_number, not_a_number};
      }
      task_wall[k] = seconds_since(t0);
      probes.add(1);
    });
    probes.finish();
    for (std::size_t k = 0; k < tasks.size(); ++k) batch[tasks[k].state].probe_wall += task_wall[k];
    // 3. The circle's analysis with the figures' own helper (full circle and loading branch; N0 from q = 0).
    std::vector<examples::grid_state> grid;
    std::vector<std::size_t> in_grid;  // grid position -> batch index (a failed preparation has no probes)
    for (std::size_t s = 0; s < batch.size(); ++s) {
      auto& b = batch[s];
      if (!b.failure.empty()) continue;
      b.grid.probes.assign(b.probes.begin(), b.probes.begin() + std::ptrdiff_t(circle));
      grid.push_back(b.grid);
      in_grid.push_back(s);
    }
    auto const analysed = examples::plastic_states(grid);
    for (auto& g : grid) g = with_interior_strains(std::move(g));
    auto const interior = examples::plastic_states(grid);
    for (std::size_t g = 0; g < in_grid.size() && g < analysed.size(); ++g) {
      auto& b = batch[in_grid[g]];
      b.plastic = analysed[g];
      b.plastic_ok = analysed[g].analysed;
      if (g < interior.size()) b.interior = interior[g];
      for (auto const& pr : b.grid.probes) {
        b.changed_probes += pr.contour_changes > 0 ? 1 : 0;
        b.contour_changes += pr.contour_changes;
      }
    }
    for (auto& b : batch) {
      auto const h = h_of(b);
      double const ns = sliding_of(b, not_a_number, true);
      std::fprintf(stderr,
                   "h0_checks: %s %s: relaxed %d; h = %.4g Pa (loading-branch fit), %.4g Pa (max over the full "
                   "circle), interior gauge %.4g / %.4g Pa; n_s = %.4f (flag, interior); probes with a contour "
                   "change %zu of %zu; h(90 deg, 0.25/1/4 kPa) = ",
                   model->name, b.spec.name, int(b.grid.relaxed), h.fit_loading, h.raw_full,
                   h_of(b.interior).fit_loading, h_of(b.interior).raw_full, ns, b.changed_probes,
                   b.grid.probes.size());
      for (auto const& e : b.sweep)
        if (e.theta == 90 && (e.magnitude == 250 || e.magnitude == 1e3 || e.magnitude == 4e3))
          std::fprintf(stderr, "%.4g ", sweep_h(b, e));
      std::fprintf(stderr, "Pa\n");
      runs.push_back(std::move(b));
    }
    write_outputs(opt, preset, x, circle, runs, seconds_since(wall0), false);
  }
  double const wall = seconds_since(wall0);
  write_outputs(opt, preset, x, circle, runs, wall, true);
  bool finite = true;
  for (auto const& s : runs) finite = finite && (!s.failure.empty() || std::isfinite(h_of(s).raw_full));
  std::fprintf(stderr, "h0_checks: done in %.1f s wall; outputs in %s\n", wall, opt.out.string().c_str());
  return finite ? 0 : 1;
}

// An error (a bad option value aside, which exits with 2) ends the program with "h0_checks: <what>" and exit code 1.
int main(int argc, char** argv) { return examples::main_reporting_errors("h0_checks", argc, argv, run_example); }
