// SPDX-License-Identifier: MIT
// h0_checks: candidate explanations of our plastic modulus h0 = 3.6 GPa against the paper's 80 GPa (Fig. 14,
// ln h = ln h0 − n_s/n0; docs/reproduction.md), each measured on a real simulation (docs/examples/h0_checks.md).
// At the Fig. 3 state (p, q) = (160, 40) kPa and at q = 0 (p = 160 kPa), with Bardet probes:
//   (a) h(|dσ|) = |dσ|/|dε^p(θ)| for |dσ| = 0.25, 0.5, 1, 2, 4 kPa at θ = 0°, 90°, 270°, and h by the paper's
//       definition (1/h = max over the circle of |dε^p|/|dσ|, plastic_from_envelope on N directions at 1 kPa);
//   (b) n_s at the Coulomb tolerances 1e-9, 1e-3, 1e-2 of μ·F_n^e (and the law's flag), over all polygons and over
//       the interior ones, with the h0 each n_s implies through ln h = ln h0 − n_s/n0 at n0 = 0.071;
//   (c) all of it again with the literal Θ-gate reading of Eq. (friction) (states prepared with that reading);
//   (d) at 10×10 (quick) or 20×20 (paper fidelity or --side 20; α4 = 100 either way, not the paper's 10⁴).
// Writes h0_sweep.csv, h0_circle.csv, h0_sliding.csv, h0_table.csv and summary.json into --out; progress on stderr.
// Extra options (handled before the common parser): --side N (lattice N×N), --circle N (directions of the circle;
// default smoke 5, quick and paper 12), --readings return_mapping,theta_gate (which readings to run, in that order).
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

char const* name_of(friction_reading r) { return r == friction_reading::theta_gate ? "theta_gate" : "return_mapping"; }

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

[[noreturn]] void bad_option(char const* program, std::string const& what) {
  std::fprintf(stderr,
               "%s: %s\nextra options: --side N (lattice N x N, N >= 3), --circle N (directions, >= 5), "
               "--readings return_mapping,theta_gate\n",
               program, what.c_str());
  std::exit(2);
}

struct extra_options {
  int side = 0;            ///< 0: the fidelity's (smoke 5, quick 10, paper 20)
  std::size_t circle = 0;  ///< 0: the preset's directions (smoke 6, quick and paper 12)
  std::vector<friction_reading> readings{friction_reading::return_mapping, friction_reading::theta_gate};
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
  friction_reading reading{};
  state_spec spec{};
  protocol::preparation_report<double> prep;
  double prep_wall = 0, probe_wall = 0;
  double sigma11 = not_a_number, sigma22 = not_a_number;
  examples::grid_state grid;                           ///< contacts, flags and the circle probes (plastic_states)
  std::vector<protocol::probe_result<double>> probes;  ///< all probes of the state: circle first, then the sweep
  std::vector<sweep_entry> sweep;
  std::vector<sliding_count> sliding;
  examples::plastic_state plastic;  ///< the circle's analysis (full circle and loading branch)
  bool plastic_ok = false;
  std::string note;
};

extra_options parse_extra(int& argc, char** argv, std::vector<char*>& rest) {
  extra_options x;
  rest.assign(argv, argv + 1);
  for (int i = 1; i < argc; ++i) {
    std::string const arg = argv[i];
    if (arg == "--side" || arg == "--circle" || arg == "--readings") {
      if (i + 1 >= argc) bad_option(argv[0], "option " + arg + " needs a value");
      std::string const v = argv[++i];
      if (arg == "--readings") {
        x.readings.clear();
        std::stringstream ss(v);
        std::string item;
        while (std::getline(ss, item, ',')) {
          if (item == "return_mapping")
            x.readings.push_back(friction_reading::return_mapping);
          else if (item == "theta_gate")
            x.readings.push_back(friction_reading::theta_gate);
          else
            bad_option(argv[0], "--readings expects return_mapping and/or theta_gate, got '" + item + "'");
        }
        if (x.readings.empty()) bad_option(argv[0], "--readings needs at least one reading");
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

h_values h_of(state_run const& s) {
  h_values h;
  if (s.plastic.analysed) {
    h.raw_full = s.plastic.plastic.raw.h;
    h.interpolated_full = s.plastic.plastic.interpolated.h;
    h.fit_full = s.plastic.plastic.fit.h;
  }
  if (s.plastic.loading_ok) {
    h.fit_loading = s.plastic.loading.fit.h;
    h.raw_loading = s.plastic.loading.raw.h;
  }
  return h;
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

void write_outputs(examples::example_options const& opt, examples::lab_preset const& preset, extra_options const& x,
                   std::size_t circle, std::vector<state_run> const& runs, double wall, bool complete) {
  {
    polygrain::io::csv_writer c((opt.out / "h0_sweep.csv").string(),
                                {"reading", "state", "theta", "dsigma_Pa", "de", "dgamma", "de_p", "dgamma_p",
                                 "total_per_Pa", "plastic_per_Pa", "h_theta_Pa", "converged"});
    for (auto const& s : runs)
      for (auto const& e : s.sweep) {
        auto const& pr = s.probes[e.probe];
        c.row(name_of(s.reading), s.spec.name, e.theta, e.magnitude, pr.total.de, pr.total.dgamma, pr.plastic.de,
              pr.plastic.dgamma, pr.total.magnitude() / e.magnitude, pr.plastic.magnitude() / e.magnitude,
              sweep_h(s, e), int(pr.converged()));
      }
  }
  {
    polygrain::io::csv_writer c(
        (opt.out / "h0_circle.csv").string(),
        {"reading", "state", "theta", "dsigma_Pa", "de", "dgamma", "de_p", "dgamma_p", "plastic_per_Pa", "converged"});
    for (auto const& s : runs)
      for (auto const& pr : s.grid.probes)
        c.row(name_of(s.reading), s.spec.name, pr.theta, pr.dsigma.magnitude(), pr.total.de, pr.total.dgamma,
              pr.plastic.de, pr.plastic.dgamma, pr.plastic.magnitude() / pr.dsigma.magnitude(), int(pr.converged()));
  }
  {
    // h0 implied by each n_s: a state on the line ln h = ln h0 − n_s/n0 gives h0 = h·exp(n_s/n0) (n0 = 0.071), and
    // a uniform change of n_s from the law's flag to this criterion scales the fitted h0 by exp(Δn_s/n0).
    polygrain::io::csv_writer c((opt.out / "h0_sliding.csv").string(),
                                {"reading", "state", "criterion", "tolerance", "population", "contact_ends",
                                 "sliding_ends", "n_s", "h_fit_loading_Pa", "h0_implied_Pa", "h0_factor_vs_flag"});
    for (auto const& s : runs) {
      double const h = h_of(s).fit_loading;
      for (auto const& k : s.sliding) {
        double const flag = sliding_of(s, not_a_number, k.interior);
        c.row(name_of(s.reading), s.spec.name, criterion_name(k.tolerance), k.tolerance,
              k.interior ? "interior" : "all", k.ends, k.sliding_ends, k.n_s, h, h * std::exp(k.n_s / n0_ours),
              std::exp((k.n_s - flag) / n0_ours));
      }
    }
  }
  {
    polygrain::io::csv_writer c((opt.out / "h0_table.csv").string(),
                                {"reading", "state", "relaxed", "probes_converged", "probes", "h_raw_full_Pa",
                                 "h_interpolated_full_Pa", "h_fit_full_Pa", "h_fit_loading_Pa", "h_raw_loading_Pa",
                                 "h90_1kPa_Pa", "n_s_flag_interior", "prep_wall_s", "probe_wall_s"});
    for (auto const& s : runs) {
      auto const h = h_of(s);
      std::size_t conv = 0;
      for (auto const& pr : s.probes) conv += pr.converged() ? 1 : 0;
      double h90 = not_a_number;
      for (auto const& e : s.sweep)
        if (e.theta == 90 && e.magnitude == 1e3) h90 = sweep_h(s, e);
      c.row(name_of(s.reading), s.spec.name, int(s.prep.relaxation.converged), conv, s.probes.size(), h.raw_full,
            h.interpolated_full, h.fit_full, h.fit_loading, h.raw_loading, h90, sliding_of(s, not_a_number, true),
            s.prep_wall, s.probe_wall);
    }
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
        .member("reading", name_of(s.reading))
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

  std::vector<state_run> runs;
  for (auto const reading : x.readings) {
    auto prm = preset.protocol;
    prm.material.friction = reading;
    auto const sample = preset.sample();
    std::vector<state_run> batch(std::size(states));
    std::vector<sim_t> sims;
    for (std::size_t s = 0; s < batch.size(); ++s) {
      batch[s].reading = reading;
      batch[s].spec = states[s];
      sims.push_back(protocol::make_lab_simulation(sample, prm));
    }
    // 1. The references, in parallel.
    double stages = 0;
    for (auto const& st : states) stages += double(protocol::preparation_stages(st.p, st.q, prm));
    polygrain::io::progress_meter prep(std::string("h0_checks: ") + name_of(reading) + ": preparing", stages);
    protocol::parallel_for(batch.size(), opt.threads, [&](std::size_t s) {
      auto const t0 = std::chrono::steady_clock::now();
      batch[s].prep = protocol::prepare_state(sims[s], states[s].p, states[s].q, prm, &prep);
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
    polygrain::io::progress_meter probes(std::string("h0_checks: ") + name_of(reading) + ": probes",
                                         double(tasks.size()));
    protocol::parallel_for(tasks.size(), opt.threads, [&](std::size_t k) {
      auto const t0 = std::chrono::steady_clock::now();
      auto const& t = tasks[k];
      auto const& ref = states[t.state];
      batch[t.state].probes[k - first[t.state]] = protocol::bardet_probe(
          sims[t.state], protocol::reference_stress<double>{ref.p + ref.q, ref.p - ref.q}, t.theta, t.magnitude, prm);
      task_wall[k] = seconds_since(t0);
      probes.add(1);
    });
    probes.finish();
    for (std::size_t k = 0; k < tasks.size(); ++k) batch[tasks[k].state].probe_wall += task_wall[k];
    // 3. The circle's analysis with the figures' own helper (full circle and loading branch; N0 from q = 0).
    std::vector<examples::grid_state> grid;
    for (auto& b : batch) {
      b.grid.probes.assign(b.probes.begin(), b.probes.begin() + std::ptrdiff_t(circle));
      grid.push_back(b.grid);
    }
    auto const analysed = examples::plastic_states(grid);
    for (std::size_t s = 0; s < batch.size() && s < analysed.size(); ++s) {
      batch[s].plastic = analysed[s];
      batch[s].plastic_ok = analysed[s].analysed;
    }
    for (auto& b : batch) {
      auto const h = h_of(b);
      double const ns = sliding_of(b, not_a_number, true);
      std::fprintf(stderr,
                   "h0_checks: %s %s: relaxed %d; h = %.4g Pa (loading-branch fit), %.4g Pa (max over the full "
                   "circle); n_s = %.4f (flag, interior); h(90 deg, 0.25/1/4 kPa) = ",
                   name_of(reading), b.spec.name, int(b.grid.relaxed), h.fit_loading, h.raw_full, ns);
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
  for (auto const& s : runs) finite = finite && std::isfinite(h_of(s).raw_full);
  std::fprintf(stderr, "h0_checks: done in %.1f s wall; outputs in %s\n", wall, opt.out.string().c_str());
  return finite ? 0 : 1;
}

// An error (a bad option value aside, which exits with 2) ends the program with "h0_checks: <what>" and exit code 1.
int main(int argc, char** argv) { return examples::main_reporting_errors("h0_checks", argc, argv, run_example); }
