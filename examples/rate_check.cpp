// SPDX-License-Identifier: MIT
// rate_check: the paper's quasi-static criterion (docs/model.md §1.7, §3 last row, §5.1) as a tool. For a list of
// loading times α4 it prepares the same sample at (p, q) recording the axial-loading stress–strain curve, probes the
// state (Bardet) for E, ν, α, φ, ψ, h, and reports how much each changes against 2·α4 and the cheapest α4 under 5 %.
// Writes rate_check.csv, rate_changes.csv, rate_curves.csv, rate_probes.csv and summary.json into --out.
// Extra options (before the common ones are parsed): --qp X (q/p of the state, default 0.25) and
// --alpha4 a,b,c (increasing loading times; default by fidelity: at full the preset's α4 with its half and double),
// --directions N (probe directions, default the preset's, 12 at full; the 20×20 ladder of docs/reproduction.md:
// --fidelity full --directions 12 --alpha4 25,50,100,200,400,800).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <chrono>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "common/comparison.hpp"
#include "common/example_cli.hpp"
#include "common/lab_presets.hpp"
#include "polygrain/analysis/boundary_stress.hpp"
#include "polygrain/analysis/elastic_response.hpp"
#include "polygrain/analysis/plastic_response.hpp"
#include "polygrain/analysis/probe_response.hpp"
#include "polygrain/analysis/strain_gauge.hpp"
#include "polygrain/engine/state_hash.hpp"
#include "polygrain/io/csv_writer.hpp"
#include "polygrain/io/json_writer.hpp"
#include "polygrain/io/progress_meter.hpp"
#include "polygrain/protocol/lab_simulation.hpp"
#include "polygrain/protocol/prepare_state.hpp"
#include "polygrain/protocol/probe_set.hpp"
#include "polygrain/protocol/relax.hpp"
#include "polygrain/protocol/stress_path.hpp"

namespace protocol = polygrain::protocol;
namespace analysis = polygrain::analysis;
using sim_t = protocol::lab_simulation<double>;

namespace {

constexpr double pi = 3.14159265358979323846;
constexpr double tolerance = 0.05;  // docs/model.md §3: "< 5 %"
constexpr int points_per_stage = 4;  // curve points recorded along each axial ramp

/// One point of the axial-loading curve: strains from the gauge of the relaxed isotropic state, compaction
/// positive (ε_a = −dε11 along σ1, ε_v = de = −(dε11 + dε22)).
struct curve_point {
  double q = 0, sigma1 = 0, eps_axial = 0, eps_vol = 0;
  bool relaxed = false;  ///< the final point, after the relaxation at (p, q)
};

struct run_result {
  double alpha4 = 0;
  std::vector<curve_point> curve;
  std::size_t stages = 0;
  bool prep_relaxed = true;       ///< every relaxation of the preparation converged
  double prep_stress_error = 0;   ///< max |σ_boundary − σ_applied| / p at the end of the preparation
  std::uint64_t prep_steps = 0, probe_steps = 0;
  double prep_cpu = 0, probe_cpu = 0, wall = 0;
  std::uint64_t hash = 0;
  std::vector<protocol::probe_result<double>> probes;
  std::size_t probes_converged = 0;
  analysis::elastic_response<double> elastic, elastic_ls;
  analysis::plastic_response<double> plastic;
  bool numbers_finite = false;
  bool completed = false;  ///< preparation, probes and analysis ran; else `failure` says why
  std::string failure;
};

double cpu_seconds() { return double(std::clock()) / CLOCKS_PER_SEC; }

[[noreturn]] void bad_option(char const* program, std::string const& what) {
  std::fprintf(stderr,
               "%s: %s\nextra options: --qp X (0 <= X < 1, default 0.25), --alpha4 a,b,... (increasing, > 0), "
               "--directions N (1 to 360)\n",
               program, what.c_str());
  std::exit(2);
}

double parse_double(char const* program, std::string const& opt, std::string const& v) {
  try {
    std::size_t used = 0;
    double const x = std::stod(v, &used);
    if (used != v.size() || !std::isfinite(x)) throw std::invalid_argument(v);
    return x;
  } catch (std::exception const&) {
    bad_option(program, "option " + opt + " expects a number, got '" + v + "'");
  }
}

/// The steps of protocol::follow_path (same count, same load per step), calling record() after steps
/// ceil(j·n/m), j = 1 … m, so that the curve has m points per ramp at any α4.
template <class Record>
std::uint64_t follow_path_recording(sim_t& sim, protocol::stress_path<double> const& path, double dt, int m,
                                    Record&& record) {
  auto const n = std::uint64_t(std::ceil(path.duration() / dt - 1e-9));
  int j = 1;
  for (std::uint64_t k = 1; k <= n; ++k) {
    auto const s = k == n ? path.to() : path.at(double(k) * dt);
    sim.boundary().set_stress(s.sigma1, s.sigma3);
    sim.step(dt);
    while (j <= m && k >= std::uint64_t(std::ceil(double(j) * double(n) / double(m) - 1e-9))) {
      record(s);
      ++j;
    }
  }
  return n;
}

/// prepare_state's two phases (the same stages, steps and relaxations, so the state is bitwise the one
/// protocol::prepare_state gives), with a strain gauge taken at the relaxed isotropic state and the axial curve
/// recorded along the ramps.
void prepare_recording(sim_t& sim, double p, double q, protocol::protocol_parameters<double> const& prm,
                       run_result& r, polygrain::io::progress_meter& meter) {
  double const dt = prm.time_step(), t0 = prm.loading_time(), stage = prm.stage_fraction * p;
  auto relax_now = [&] {
    auto const rr = protocol::relax(sim, dt, prm.t_s(), prm.relaxation);
    r.prep_steps += rr.steps;
    r.prep_relaxed = r.prep_relaxed && rr.converged;
  };
  analysis::strain_gauge<double> gauge;
  bool have_gauge = false;
  auto record = [&](protocol::principal_stress<double> const& s) {
    if (!have_gauge) return;
    auto const e = gauge.strain(sim);
    r.curve.push_back({s.q(), s.sigma1, -e(0, 0), -(e(0, 0) + e(1, 1)), false});
  };
  auto phase = [&](protocol::principal_stress<double> to, bool recording) {
    protocol::principal_stress<double> const from{sim.boundary().sigma1(), sim.boundary().sigma3()};
    double const change = std::max(std::abs(to.sigma1 - from.sigma1), std::abs(to.sigma3 - from.sigma3));
    auto const n = std::size_t(std::ceil(change / stage - 1e-9));
    for (std::size_t k = 1; k <= n; ++k) {
      double const f0 = double(k - 1) / double(n), f1 = double(k) / double(n);
      protocol::principal_stress<double> const a{from.sigma1 + f0 * (to.sigma1 - from.sigma1),
                                                 from.sigma3 + f0 * (to.sigma3 - from.sigma3)};
      protocol::principal_stress<double> const b =
          k == n ? to
                 : protocol::principal_stress<double>{from.sigma1 + f1 * (to.sigma1 - from.sigma1),
                                                      from.sigma3 + f1 * (to.sigma3 - from.sigma3)};
      auto const path = protocol::stress_path<double>::from_principal(a, b, t0, prm.shape);
      r.prep_steps += follow_path_recording(sim, path, dt, recording ? points_per_stage : 0, record);
      ++r.stages;
      if (!prm.relax_last_stage_only && k < n) relax_now();
      meter.add(prm.alpha4);
    }
    if (n > 0) relax_now();
  };
  phase({p - q, p - q}, false);
  gauge = analysis::strain_gauge<double>::of(sim);
  have_gauge = true;
  r.curve.push_back({0.0, p - q, 0.0, 0.0, false});
  phase({p + q, p - q}, true);
  auto const e = gauge.strain(sim);
  r.curve.push_back({q, p + q, -e(0, 0), -(e(0, 0) + e(1, 1)), true});
  auto const& load = sim.boundary().load();
  auto const sigma = analysis::boundary_stress(load.points, load.forces, load.area);
  r.prep_stress_error = std::max({std::abs(sigma(0, 0) - (p + q)), std::abs(sigma(1, 1) - (p - q)),
                                  std::abs(sigma(0, 1)), std::abs(sigma(1, 0))}) / p;
}

/// The relaxed end point of a completed run's curve (NaN otherwise).
double end_axial(run_result const& r) {
  return r.completed && !r.curve.empty() ? r.curve.back().eps_axial : std::numeric_limits<double>::quiet_NaN();
}
double end_vol(run_result const& r) {
  return r.completed && !r.curve.empty() ? r.curve.back().eps_vol : std::numeric_limits<double>::quiet_NaN();
}

std::vector<analysis::probe_response<double>> responses(std::vector<protocol::probe_result<double>> const& probes) {
  std::vector<analysis::probe_response<double>> out;
  for (auto const& pr : probes)
    out.push_back(analysis::probe_response<double>::from_strains(pr.theta, pr.dsigma.dp, pr.dsigma.dq, pr.total,
                                                                 pr.plastic));
  return out;
}

/// ε_a of `ref`'s ramp points at q, by linear interpolation (q increases along the ramps); NaN outside.
double axial_at(std::vector<curve_point> const& ref, double q, bool volumetric) {
  for (std::size_t k = 1; k < ref.size(); ++k) {
    if (ref[k].relaxed || ref[k - 1].relaxed) continue;
    double const q0 = ref[k - 1].q, q1 = ref[k].q;
    if (q >= q0 - 1e-9 * std::abs(q1) && q <= q1 + 1e-9 * std::abs(q1) && q1 > q0) {
      double const t = std::clamp((q - q0) / (q1 - q0), 0.0, 1.0);
      double const a = volumetric ? ref[k - 1].eps_vol : ref[k - 1].eps_axial;
      double const b = volumetric ? ref[k].eps_vol : ref[k].eps_axial;
      return a + t * (b - a);
    }
  }
  return std::numeric_limits<double>::quiet_NaN();
}

/// What changes from `a` (α4) to `b` (its reference, 2·α4). "Normalised" changes are compared with 5 %:
/// relative for the curve, E and h; absolute for ν and α (they enter the compliance as 1 ∓ ν, ∓α, so an
/// absolute 0.05 is a 5 % change of its entries, and they can be ~0); for φ and ψ the change of the unit vector,
/// 2 sin(|Δ|/2) ≈ |Δ| in radians (5 % = 2.87°).
struct change {
  double alpha4 = 0, alpha4_ref = 0;
  double curve = 0, curve_vol = 0, relaxed_end = 0;
  double E = 0, nu = 0, alpha = 0, phi_deg = 0, psi_deg = 0, h = 0;
  double worst = 0;
  std::string worst_name;
  bool pass = false;
};

double angle_diff(double a, double b) {
  double d = std::fmod(a - b, 360.0);
  if (d > 180) d -= 360;
  if (d <= -180) d += 360;
  return std::abs(d);
}

change compare(run_result const& a, run_result const& b) {
  change c;
  c.alpha4 = a.alpha4;
  c.alpha4_ref = b.alpha4;
  if (!a.completed || !b.completed) {  // a failed run changes "everything": no number, no pass
    double const nan = std::numeric_limits<double>::quiet_NaN();
    c.curve = c.curve_vol = c.relaxed_end = c.E = c.nu = c.alpha = c.phi_deg = c.psi_deg = c.h = c.worst = nan;
    c.worst_name = "failed run";
    return c;
  }
  auto range = [&](bool vol) {
    double lo = 0, hi = 0;
    for (auto const& pt : b.curve) {
      double const v = vol ? pt.eps_vol : pt.eps_axial;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    return hi - lo;
  };
  double const ra = range(false), rv = range(true);
  for (auto const& pt : a.curve) {
    if (pt.relaxed) continue;
    double const ea = axial_at(b.curve, pt.q, false), ev = axial_at(b.curve, pt.q, true);
    if (std::isfinite(ea)) c.curve = std::max(c.curve, std::abs(pt.eps_axial - ea) / ra);
    if (std::isfinite(ev)) c.curve_vol = std::max(c.curve_vol, std::abs(pt.eps_vol - ev) / rv);
  }
  c.relaxed_end = std::abs(end_axial(a) - end_axial(b)) / ra;
  c.curve = std::max(c.curve, c.relaxed_end);
  c.E = std::abs(a.elastic.E - b.elastic.E) / std::abs(b.elastic.E);
  c.nu = std::abs(a.elastic.nu - b.elastic.nu);
  c.alpha = std::abs(a.elastic.alpha - b.elastic.alpha);
  c.phi_deg = angle_diff(a.plastic.fit.phi, b.plastic.fit.phi);
  c.psi_deg = angle_diff(a.plastic.fit.psi, b.plastic.fit.psi);
  c.h = std::abs(a.plastic.fit.h - b.plastic.fit.h) / std::abs(b.plastic.fit.h);
  auto unit = [](double deg) { return 2 * std::sin(deg * pi / 360); };
  std::pair<double, char const*> const all[] = {{c.curve, "curve"}, {c.E, "E"},      {c.nu, "nu"},
                                                {c.alpha, "alpha"}, {unit(c.phi_deg), "phi"},
                                                {unit(c.psi_deg), "psi"}, {c.h, "h"}};
  c.worst = 0;
  c.worst_name = "none";
  bool finite = true;
  for (auto const& [v, name] : all) {
    finite = finite && std::isfinite(v);
    if (!(v <= c.worst)) {
      c.worst = v;
      c.worst_name = name;
    }
  }
  c.pass = finite && c.worst < tolerance;
  return c;
}

std::string list_string(std::vector<double> const& v) {
  std::ostringstream s;
  for (std::size_t k = 0; k < v.size(); ++k) s << (k ? "," : "") << v[k];
  return s.str();
}

}  // namespace

static int run_example(int argc, char** argv) {
  // Pull out this example's own options; the rest goes to the common parser.
  double qp = 0.25;
  std::size_t directions = 0;  // 0: the preset's
  std::vector<double> alpha4s;
  std::vector<char*> rest{argv[0]};
  for (int i = 1; i < argc; ++i) {
    std::string const arg = argv[i];
    if (arg == "--qp" || arg == "--alpha4" || arg == "--directions") {
      if (i + 1 >= argc) bad_option(argv[0], "option " + arg + " needs a value");
      std::string const v = argv[++i];
      if (arg == "--directions") {
        double const n = parse_double(argv[0], arg, v);
        if (!(n >= 1 && n <= 360 && n == std::floor(n)))
          bad_option(argv[0], "--directions expects a whole number from 1 to 360, got '" + v + "'");
        directions = std::size_t(n);
      } else if (arg == "--qp") {
        qp = parse_double(argv[0], arg, v);
        if (!(qp >= 0 && qp < 1)) bad_option(argv[0], "--qp expects 0 <= q/p < 1, got '" + v + "'");
      } else {
        alpha4s.clear();
        std::stringstream ss(v);
        std::string item;
        while (std::getline(ss, item, ',')) alpha4s.push_back(parse_double(argv[0], arg, item));
        if (alpha4s.size() < 2) bad_option(argv[0], "--alpha4 needs at least two values, got '" + v + "'");
        for (std::size_t k = 0; k < alpha4s.size(); ++k)
          if (!(alpha4s[k] > 0) || (k > 0 && !(alpha4s[k] > alpha4s[k - 1])))
            bad_option(argv[0], "--alpha4 expects increasing values > 0, got '" + v + "'");
      }
    } else {
      rest.push_back(argv[i]);
    }
  }
  auto const opt = examples::parse_options(int(rest.size()), rest.data(), "out/rate_check", examples::lattice_option::accepted);
  auto preset = examples::make_lab_preset(opt);
  // At full fidelity the check of the preset's α4 probes 12 directions, a third of the preset's cost: from 12 to 36
  // directions E, ν, h change by ≤ 0.02 % and φ by 0.7° at quick fidelity (docs/tradeoffs.md), well inside the
  // criterion's 5 % (2.9° for φ, ψ).
  if (directions == 0 && opt.fidelity == "full") directions = examples::study_directions;
  if (directions > 0) preset.directions = directions;
  if (alpha4s.empty())
    alpha4s = opt.smoke() ? std::vector<double>{10, 20}
              : opt.paper() ? std::vector<double>{1250, 2500, 5000, 10000}
              : opt.fidelity == "full"
                  ? std::vector<double>{examples::full_alpha4 / 2, examples::full_alpha4, 2 * examples::full_alpha4}
                                       : std::vector<double>{12.5, 25, 50, 100, 200};
  double const p = preset.pressure, q = qp * p;
  auto const smp = preset.sample();
  auto const thetas = protocol::probe_directions<double>(preset.directions);
  std::size_t const n_dir = thetas.size();
  bool const fourier = n_dir >= 5;

  // Progress in α4-weighted ramps (each ramp costs ∝ α4; relaxations are not counted).
  std::size_t const stages = protocol::preparation_stages(p, q, preset.protocol);
  double total = 0;
  for (double a : alpha4s) total += a * double(stages + 2 * n_dir);
  polygrain::io::progress_meter meter("rate_check (alpha4-weighted ramps)", total);
  std::fprintf(stderr,
               "rate_check: %s, %dx%d polygons, p = %g kPa, q/p = %g, %zu directions, alpha4 = %s, %u threads\n",
               opt.fidelity.c_str(), preset.lattice, preset.lattice, p / 1e3, qp, n_dir,
               list_string(alpha4s).c_str(), opt.threads);

  std::vector<run_result> runs;
  bool prep_matches_library = true, checked_library = false;
  for (std::size_t ia = 0; ia < alpha4s.size(); ++ia) {
    run_result r;
    r.alpha4 = alpha4s[ia];
    auto prm = preset.protocol;
    prm.alpha4 = r.alpha4;
    auto const wall0 = std::chrono::steady_clock::now();
    double c0 = cpu_seconds();
    try {
      auto sim = protocol::make_lab_simulation(smp, prm);
      prepare_recording(sim, p, q, prm, r, meter);
      r.prep_cpu = cpu_seconds() - c0;
      r.hash = polygrain::engine::state_hash(sim.bodies());
      if (!checked_library) {  // plumbing: the recording loop reproduces the library's preparation bit for bit
        auto lib = protocol::make_lab_simulation(smp, prm);
        protocol::prepare_state(lib, p, q, prm);
        prep_matches_library = polygrain::engine::state_hash(lib.bodies()) == r.hash;
        checked_library = true;
      }
      polygrain::io::progress_meter probe_meter("  probes at alpha4 = " + list_string({r.alpha4}), double(n_dir));
      c0 = cpu_seconds();
      r.probes = protocol::run_probes(sim, protocol::reference_stress<double>{p + q, p - q}, thetas,
                                      preset.magnitude, prm, protocol::probe_kind::bardet, opt.threads, &probe_meter);
      r.probe_cpu = cpu_seconds() - c0;
      for (auto const& pr : r.probes) {
        r.probe_steps += pr.steps;
        r.probes_converged += pr.converged() ? 1 : 0;
      }
      auto const resp = responses(r.probes);
      r.elastic_ls = analysis::elastic_from_least_squares(resp);
      r.elastic = fourier ? analysis::elastic_from_fourier(resp) : r.elastic_ls;
      r.plastic = analysis::plastic_from_envelope(resp);
      r.completed = true;
    } catch (polygrain::numerical_error const& e) {
      // The sample failed (e.g. the contour cracked in a fast ramp near failure): a result of this α4, flagged.
      (r.prep_cpu > 0 ? r.probe_cpu : r.prep_cpu) = cpu_seconds() - c0;
      r.failure = e.what();
      r.probes.clear();
      std::fprintf(stderr, "rate_check: alpha4 = %g FAILED: %s\n", r.alpha4, e.what());
    }
    r.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    meter.add(r.alpha4 * double(2 * n_dir));
    if (r.completed) {
      r.numbers_finite = std::isfinite(r.elastic.E) && std::isfinite(r.elastic.nu) &&
                         std::isfinite(r.elastic.alpha) && std::isfinite(r.plastic.fit.phi) &&
                         std::isfinite(r.plastic.fit.psi) && std::isfinite(r.plastic.fit.h);
      for (auto const& pt : r.curve)
        r.numbers_finite = r.numbers_finite && std::isfinite(pt.eps_axial) && std::isfinite(pt.eps_vol);
      std::fprintf(stderr,
                   "rate_check: alpha4 = %g: E = %.4g MPa, nu = %.4f, alpha = %.4f, phi = %.2f deg, psi = %.2f deg, "
                   "h = %.4g MPa; eps_a(end) = %.4g; %llu steps, %.1f cpu s (prep %.1f), probes converged %zu/%zu%s\n",
                   r.alpha4, r.elastic.E / 1e6, r.elastic.nu, r.elastic.alpha, r.plastic.fit.phi, r.plastic.fit.psi,
                   r.plastic.fit.h / 1e6, end_axial(r),
                   static_cast<unsigned long long>(r.prep_steps + r.probe_steps), r.prep_cpu + r.probe_cpu,
                   r.prep_cpu, r.probes_converged, n_dir, r.prep_relaxed ? "" : ", preparation NOT relaxed");
    }
    runs.push_back(std::move(r));
  }
  meter.finish();

  std::vector<change> changes;
  for (std::size_t k = 0; k + 1 < runs.size(); ++k) changes.push_back(compare(runs[k], runs[k + 1]));
  double const nan = std::numeric_limits<double>::quiet_NaN();
  // A failed run writes NaN for what it could not measure.
  auto num = [&](run_result const& r, double v) { return r.completed ? v : nan; };
  // Cheapest α4 under 5 % against its reference; and the cheapest from which every larger one passes too.
  double cheapest = std::numeric_limits<double>::quiet_NaN(), cheapest_stable = cheapest;
  for (auto const& c : changes)
    if (c.pass) {
      cheapest = c.alpha4;
      break;
    }
  for (std::size_t k = changes.size(); k-- > 0;) {
    if (!changes[k].pass) break;
    cheapest_stable = changes[k].alpha4;
  }

  {
    polygrain::io::csv_writer csv((opt.out / "rate_check.csv").string(),
                                  {"alpha4", "E_Pa", "nu", "alpha", "E_ls_Pa", "nu_ls", "alpha_ls", "phi_deg",
                                   "psi_deg", "h_Pa", "phi_err_deg", "psi_err_deg", "h_err_Pa", "plastic_fit_residual",
                                   "eps_axial_end", "eps_vol_end", "prep_steps", "probe_steps", "steps",
                                   "prep_cpu_s", "probe_cpu_s", "cpu_s", "wall_s", "prep_relaxed",
                                   "probes_converged", "probes", "all_converged", "completed"});
    for (auto const& r : runs)
      csv.row(r.alpha4, num(r, r.elastic.E), num(r, r.elastic.nu), num(r, r.elastic.alpha), num(r, r.elastic_ls.E),
              num(r, r.elastic_ls.nu), num(r, r.elastic_ls.alpha), num(r, r.plastic.fit.phi),
              num(r, r.plastic.fit.psi), num(r, r.plastic.fit.h), num(r, r.plastic.fit.phi_error),
              num(r, r.plastic.fit.psi_error), num(r, r.plastic.fit.h_error), num(r, r.plastic.fit_residual),
              num(r, end_axial(r)), num(r, end_vol(r)), r.prep_steps, r.probe_steps, r.prep_steps + r.probe_steps,
              r.prep_cpu, r.probe_cpu, r.prep_cpu + r.probe_cpu, r.wall, int(r.prep_relaxed), r.probes_converged,
              n_dir, int(r.completed && r.prep_relaxed && r.probes_converged == n_dir), int(r.completed));
  }
  {
    polygrain::io::csv_writer csv((opt.out / "rate_changes.csv").string(),
                                  {"alpha4", "alpha4_ref", "curve_rel", "curve_vol_rel", "relaxed_end_rel", "E_rel",
                                   "nu_abs", "alpha_abs", "phi_abs_deg", "psi_abs_deg", "h_rel", "worst_normalised",
                                   "worst", "pass"});
    for (auto const& c : changes)
      csv.row(c.alpha4, c.alpha4_ref, c.curve, c.curve_vol, c.relaxed_end, c.E, c.nu, c.alpha, c.phi_deg, c.psi_deg,
              c.h, c.worst, c.worst_name, int(c.pass));
  }
  {
    polygrain::io::csv_writer csv((opt.out / "rate_curves.csv").string(),
                                  {"alpha4", "point", "q_Pa", "sigma1_Pa", "eps_axial", "eps_vol", "relaxed"});
    for (auto const& r : runs)
      for (std::size_t k = 0; k < r.curve.size(); ++k)
        csv.row(r.alpha4, k, r.curve[k].q, r.curve[k].sigma1, r.curve[k].eps_axial, r.curve[k].eps_vol,
                int(r.curve[k].relaxed));
  }
  {
    polygrain::io::csv_writer csv((opt.out / "rate_probes.csv").string(),
                                  {"alpha4", "theta_deg", "de", "dgamma", "de_p", "dgamma_p", "de_e", "dgamma_e",
                                   "converged"});
    for (auto const& r : runs)
      for (auto const& pr : r.probes)
        csv.row(r.alpha4, pr.theta, pr.total.de, pr.total.dgamma, pr.plastic.de, pr.plastic.dgamma, pr.elastic.de,
                pr.elastic.dgamma, int(pr.converged()));
  }

  // Plumbing checks (not the paper): finite numbers, monotone α4 list compared pairwise, the measured boundary
  // stress equal to the applied one after a converged preparation, the recording loop = prepare_state.
  // A run in which the sample failed is a result (reported), not a broken program, as long as one comparison
  // between completed runs remains.
  bool finite = true, stress_ok = true;
  std::size_t compared = 0;
  for (auto const& r : runs) {
    if (!r.completed) continue;
    finite = finite && r.numbers_finite;
    if (r.prep_relaxed) stress_ok = stress_ok && r.prep_stress_error < 1e-3;
  }
  for (std::size_t k = 0; k < changes.size(); ++k)
    if (runs[k].completed && runs[k + 1].completed) {
      ++compared;
      finite = finite && std::isfinite(changes[k].curve) && std::isfinite(changes[k].E) && std::isfinite(changes[k].h);
    }
  bool const ok = finite && stress_ok && prep_matches_library && checked_library && compared > 0;

  auto verdict_of = [&](double a4) -> std::string {
    for (auto const& c : changes)
      if (std::abs(c.alpha4 - a4) <= 1e-9 * a4) return c.pass ? "MATCH" : "MISS";
    return "not compared";
  };
  std::string verdict;
  {
    std::ostringstream v;
    if (std::isfinite(cheapest_stable))
      v << "alpha4 = " << cheapest_stable << " is the cheapest from which every change against 2 alpha4 is < 5 % ";
    else
      v << "no alpha4 in the list changes by < 5 % against 2 alpha4 from there on ";
    v << "(q/p = " << qp << ", " << preset.lattice << "x" << preset.lattice << ", seed " << preset.seed << ")";
    verdict = v.str();
  }
  std::ofstream js(opt.out / "summary.json");
  polygrain::io::json_writer j(js);
  j.begin_object()
      .member("example", "rate_check: the quasi-static criterion (halving alpha4 changes the stress-strain curve "
                         "and E, nu, alpha, phi, psi, h by < 5 %), docs/model.md §1.7, 3, 5.1")
      .key("preset")
      .begin_object();
  preset.write(j);
  j.end_object()
      .member("q_over_p", qp)
      .member("p_Pa", p)
      .member("q_Pa", q)
      .member("threads", opt.threads)
      .member("elastic_method", fourier ? "fourier" : "least_squares (fewer than 5 directions)")
      .member("plastic_method", "truncated-cosine fit")
      .member("curve_points_per_axial_stage", points_per_stage)
      .key("alpha4")
      .begin_array();
  for (double a : alpha4s) j.value(a);
  j.end_array().key("runs").begin_array();
  for (auto const& r : runs) {
    j.begin_object()
        .member("alpha4", r.alpha4)
        .member("completed", r.completed)
        .member("failure", r.failure)
        .member("E_Pa", num(r, r.elastic.E))
        .member("nu", num(r, r.elastic.nu))
        .member("alpha", num(r, r.elastic.alpha))
        .member("phi_deg", num(r, r.plastic.fit.phi))
        .member("psi_deg", num(r, r.plastic.fit.psi))
        .member("h_Pa", num(r, r.plastic.fit.h))
        .member("eps_axial_end", num(r, end_axial(r)))
        .member("steps", static_cast<unsigned long long>(r.prep_steps + r.probe_steps))
        .member("cpu_s", r.prep_cpu + r.probe_cpu)
        .member("wall_s", r.wall)
        .member("prep_relaxed", r.prep_relaxed)
        .member("prep_stress_error_over_p", r.prep_stress_error)
        .member("probes_converged", static_cast<unsigned long long>(r.probes_converged))
        .member("probes", static_cast<unsigned long long>(n_dir))
        .end_object();
  }
  j.end_array().key("changes").begin_array();
  for (auto const& c : changes) {
    j.begin_object()
        .member("alpha4", c.alpha4)
        .member("alpha4_ref", c.alpha4_ref)
        .member("curve_rel", c.curve)
        .member("curve_vol_rel_info", c.curve_vol)
        .member("E_rel", c.E)
        .member("nu_abs", c.nu)
        .member("alpha_abs", c.alpha)
        .member("phi_abs_deg", c.phi_deg)
        .member("psi_abs_deg", c.psi_deg)
        .member("h_rel", c.h)
        .member("worst_normalised", c.worst)
        .member("worst", c.worst_name)
        .member("below_5_percent", c.pass ? "MATCH" : "MISS")
        .end_object();
  }
  j.end_array()
      .key("criterion")
      .begin_object()
      .member("tolerance", tolerance)
      .member("curve", "max over q of |eps_a(alpha4) - eps_a(2 alpha4)| / range of eps_a(2 alpha4), ramp points "
                       "and the relaxed end point")
      .member("E_h", "relative")
      .member("nu_alpha", "absolute (they can be ~0; 0.05 absolute = 5 % of the compliance entries 1 -/+ nu)")
      .member("phi_psi", "absolute, in degrees in the CSV; compared as 2 sin(|d|/2), the change of the unit vector "
                         "(5 % = 2.87 deg)")
      .end_object()
      .member("failed_runs", static_cast<unsigned long long>(std::count_if(
                                 runs.begin(), runs.end(), [](run_result const& r) { return !r.completed; })))
      .member("verdict", verdict)
      .member("cheapest_alpha4_below_5_percent", cheapest)
      .member("cheapest_alpha4_below_5_percent_and_all_larger", cheapest_stable)
      .member("preset_alpha4", preset.protocol.alpha4)
      .member("preset_alpha4_below_5_percent", verdict_of(preset.protocol.alpha4))
      .member("paper_alpha4_1e4_below_5_percent", verdict_of(1e4))
      .member("prep_matches_prepare_state", prep_matches_library)
      .member("numbers_finite", finite)
      .member("boundary_stress_equals_applied", stress_ok)
      .member("run_ok", ok);
  {
    using examples::comparison;
    // The preset's α4 if it was compared with 2α4, else the largest α4 that was.
    double a4 = std::numeric_limits<double>::quiet_NaN(), change_of_a4 = a4;
    for (auto const& c : changes)
      if (std::isfinite(c.worst) && (!std::isfinite(a4) || std::abs(c.alpha4 - preset.protocol.alpha4) <= 1e-9 * c.alpha4 ||
                                     (c.alpha4 > a4 && std::abs(a4 - preset.protocol.alpha4) > 1e-9 * a4))) {
        a4 = c.alpha4;
        change_of_a4 = c.worst;
      }
    char what[160];
    std::snprintf(what, sizeof what, "quasi-static: largest change of curve, E, nu, alpha, phi, psi, h from alpha4 = %g "
                                     "to 2 alpha4 (fraction)", a4);
    examples::write_comparisons(
        j, {comparison::holds("protocol.quasi_static", what, change_of_a4, change_of_a4 < 0.05,
                              "< 5 % (paper, at alpha4 = 1e4)", "< 0.05")
                .as(examples::row_class::diagnostic, "a check of our protocol by the paper's criterion, not a result "
                                                     "of the paper's material")},
        opt.out);
  }
  j.end_object();
  js << '\n';

  std::fprintf(stderr, "rate_check: changes against 2*alpha4 "
                       "(curve rel, E rel, nu abs, alpha abs, phi deg, psi deg, h rel):\n");
  for (auto const& c : changes)
    std::fprintf(stderr, "  %8g vs %-8g  %.4f  %.4f  %.4f  %.4f  %6.2f  %6.2f  %.4f  worst %s %.4f  %s\n", c.alpha4,
                 c.alpha4_ref, c.curve, c.E, c.nu, c.alpha, c.phi_deg, c.psi_deg, c.h, c.worst_name.c_str(), c.worst,
                 c.pass ? "< 5 %" : ">= 5 %");
  std::fprintf(stderr, "rate_check: cheapest alpha4 under 5 %%: %g (and every larger one: %g); wrote %s\n", cheapest,
               cheapest_stable, opt.out.string().c_str());
  return ok ? 0 : 1;
}

// An error (a bad option value aside, which exits with 2) ends the program with "rate_check: <what>" and exit code 1.
int main(int argc, char** argv) { return examples::main_reporting_errors("rate_check", argc, argv, run_example); }
