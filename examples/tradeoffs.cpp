// SPDX-License-Identifier: MIT
// tradeoffs: what each knob of the virtual laboratory costs and what it changes (docs/tradeoffs.md). Around a
// baseline (the quick preset: 10×10, Δt = 0.02 t_s, velocity Verlet, α4 = 100, 12 directions, the default relaxation
// tolerances, double, the fast clipper, seed 1) one knob at a time is moved, and for every setting the CPU seconds of
// the protocol (two preparations and their probes) and the constants E0, ν0, N0 (q = 0) and φ, ψ, h (q/p = 0.3) are
// measured. The deviation of each constant from its knob's most accurate affordable setting against the cost is the
// work–precision plot; the seeds give the spread a numerical error should stay below.
//   tradeoffs [--fidelity smoke|quick|full] [--seed N] [--threads N] [--out DIR] [--knobs dt,integrator,...]
// Knobs: dt, integrator, alpha4, relaxation, directions, scalar, roundoff, overlap, size, seed (default: all). At
// full (20×20) the study is dt, relaxation, directions, roundoff, overlap and 3 seeds, at 12 directions but for the
// directions knob (make_settings says why the others are left to the quick study, the α4 ladder and the size study).
// Every run is cached in <out>/runs/ (one file per setting, written atomically) and reused: a killed study resumes.
// Writes into --out: tradeoffs.csv and tradeoffs.md (one row per setting), tradeoffs_spread.csv (the seed spread), expected_error.md
// (the baseline preset's deviation per knob: the table scripts/report.sh quotes) and summary.json (the same numbers,
// exact); examples/figures/tradeoffs.gp draws tradeoffs.png.
// The Boost.Geometry strategy is one of the knobs: it needs BOOST_GEOMETRY_NO_ROBUSTNESS in every translation unit of
// the program (geometry/boost_geometry_overlap.hpp), and this program is one; Boost 1.74's area.hpp includes a
// deprecated header that would print a #pragma message otherwise.
#define BOOST_GEOMETRY_NO_ROBUSTNESS
#define BOOST_ALLOW_DEPRECATED_HEADERS

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "common/atomic_file.hpp"
#include "common/example_cli.hpp"
#include "common/lab_presets.hpp"
#include "common/probed_state.hpp"
#include "polygrain/analysis/fabric.hpp"
#include "polygrain/analysis/state_elasticity.hpp"
#include "polygrain/analysis/state_flow_rule.hpp"
#include "polygrain/boundary/stress_contour.hpp"
#include "polygrain/broadphase/cell_list.hpp"
#include "polygrain/contact/paper_law.hpp"
#include "polygrain/engine/scene.hpp"
#include "polygrain/engine/simulation.hpp"
#include "polygrain/geometry/boost_geometry_overlap.hpp"
#include "polygrain/geometry/convex_clipper.hpp"
#include "polygrain/geometry/sample.hpp"
#include "polygrain/geometry/voronoi_tessellation.hpp"
#include "polygrain/integrate/gear.hpp"
#include "polygrain/integrate/velocity_verlet.hpp"
#include "polygrain/io/json_writer.hpp"
#include "polygrain/protocol/lab_simulation.hpp"
#include "polygrain/protocol/prepare_state.hpp"
#include "polygrain/protocol/probe_set.hpp"

namespace protocol = polygrain::protocol;
namespace analysis = polygrain::analysis;
namespace fs = std::filesystem;

namespace {

constexpr double nan_ = std::numeric_limits<double>::quiet_NaN();
constexpr double pi = 3.14159265358979323846;
constexpr double shear_qp = 0.3;  // the anisotropic state of φ, ψ, h: one lobe, well inside the stable range

/// One setting of the laboratory: the baseline with one knob moved.
struct setting {
  std::string knob, label;
  int lattice = 10;
  double dt = 0.02, alpha4 = 100, tolerance = 1;  ///< tolerance: factor on the three relaxation criteria
  std::size_t directions = 12;
  bool gear5 = false, single = false, boost = false;
  bool centred = false;  ///< the sample translated so that its lattice rectangle is centred on the origin
  unsigned long long seed = 1;
  bool reference = false;  ///< the knob's most accurate setting: the others' deviations are measured from it
  /// The file name of its run: every field that changes the result.
  std::string key() const {
    char b[256];
    std::snprintf(b, sizeof b, "L%d_dt%g_a%g_tol%g_d%zu_%s_%s_%s_s%llu%s", lattice, dt, alpha4, tolerance, directions,
                  gear5 ? "gear5" : "verlet", single ? "float" : "double", boost ? "boost" : "clipper", seed,
                  centred ? "_centred" : "");
    return b;
  }
};

/// The constants of one setting and what they cost.
struct constants {
  std::size_t directions = 0;
  double cpu = nan_;        ///< CPU seconds of both preparations and the probes used (all threads)
  double steps = nan_;      ///< time steps, same scope
  double N0 = nan_, E0 = nan_, nu0 = nan_, phi = nan_, psi = nan_, h = nan_;
  std::size_t unconverged = 0;  ///< probes or preparations whose relaxation hit its cap (kept, flagged)
};

struct run_outcome {
  std::vector<constants> entries;  ///< the setting's; a 36-direction run also its subsets (every 2nd, 3rd, …)
  std::string failure;             ///< why the run stopped (a numerical_error of the model), "" when it ran
};

template <class S>
protocol::protocol_parameters<S> convert(protocol::protocol_parameters<double> const& d) {
  protocol::protocol_parameters<S> p;
  auto& m = p.material;
  auto const& md = d.material;
  m.kn = S(md.kn), m.zeta = S(md.zeta), m.mu = S(md.mu), m.alpha1 = S(md.alpha1), m.alpha2 = S(md.alpha2);
  m.rho = S(md.rho), m.ell = S(md.ell), m.min_length_fraction = S(md.min_length_fraction), m.friction = md.friction;
  p.dt = S(d.dt), p.alpha4 = S(d.alpha4), p.gamma_b = S(d.gamma_b), p.damping = d.damping, p.shape = d.shape;
  p.stage_fraction = S(d.stage_fraction), p.relax_last_stage_only = d.relax_last_stage_only;
  auto& r = p.relaxation;
  auto const& rd = d.relaxation;
  r.min_time = S(rd.min_time), r.window = S(rd.window), r.strain_drift = S(rd.strain_drift);
  r.unbalanced_force = S(rd.unbalanced_force), r.kinetic_energy = S(rd.kinetic_energy);
  r.max_time = S(rd.max_time), r.max_stress_error = S(rd.max_stress_error);
  return p;
}

/// The laboratory of protocol/lab_simulation.hpp with the overlap strategy as a knob too (lab_simulation fixes the
/// fast clipper).
template <class S, class Integrator, class Overlap>
auto make_simulation(polygrain::geometry::sample<S> const& smp, protocol::protocol_parameters<S> const& p) {
  if constexpr (std::is_same_v<Overlap, polygrain::geometry::convex_clipper>) {
    return protocol::make_lab_simulation<S, Integrator>(smp, p);
  } else {
    p.validate();
    polygrain::boundary::stress_contour_options<S> o;
    o.gamma_b = p.gamma_b / p.t_s();
    o.damping = p.damping;
    using sim_t = polygrain::engine::simulation<polygrain::contact::paper_law<S>, Integrator,
                                                polygrain::boundary::stress_contour<S>,
                                                polygrain::broadphase::cell_list<S>, S, Overlap>;
    return sim_t(polygrain::engine::make_scene(smp.polygons, p.material.rho),
                 polygrain::contact::make_paper_law(p.material), Integrator{},
                 polygrain::boundary::stress_contour<S>(o), polygrain::broadphase::cell_list<S>{}, Overlap{});
  }
}

template <class S, class Integrator, class Overlap>
examples::probed_state<S> run_state(setting const& st, examples::lab_preset const& preset, double qp, unsigned threads) {
  auto prm = convert<S>(preset.protocol);
  auto smp = polygrain::geometry::build_sample(
      polygrain::geometry::voronoi_tessellation<S>(st.lattice, st.lattice, prm.material.ell, st.seed));
  if (st.centred) {  // float resolves overlaps relative to the coordinates' magnitude: halve it
    polygrain::vec2<S> const shift(smp.width / 2, smp.height / 2);
    for (auto& poly : smp.polygons) {
      auto w = poly.world_vertices();
      for (auto& v : w) v -= shift;
      poly = polygrain::geometry::polygon<S>(w.data(), w.size());
    }
  }
  S const p = S(preset.pressure);
  double const c0 = examples::process_cpu_seconds();
  auto sim = make_simulation<S, Integrator, Overlap>(smp, prm);
  double const build = examples::process_cpu_seconds() - c0;  // the simulation's construction counts as preparation
  // A setting at 20×20 runs for minutes: its ramps and probes are counted on stderr.
  auto r = examples::prepare_and_probe(sim, p, S(qp) * p, prm, st.directions, S(preset.magnitude), threads,
                                       "tradeoffs " + st.knob + " " + st.label);
  r.prep_cpu += build;
  return r;
}

/// The constants from every `stride`-th probe of both states (stride 1: all of them). The cost of the probes left
/// out is removed in proportion to their steps.
template <class S>
constants analyse(examples::probed_state<S> const& iso, examples::probed_state<S> const& shear, std::size_t stride) {
  constants c;
  double cpu = iso.prep_cpu + shear.prep_cpu, steps = iso.prep_steps + shear.prep_steps;
  auto subset = [&](examples::probed_state<S> const& s) {
    std::vector<protocol::probe_result<S>> out;
    double used = 0, all = 0;
    for (std::size_t k = 0; k < s.probes.size(); ++k) {
      all += s.probe_steps[k];
      if (k % stride != 0) continue;
      out.push_back(s.probes[k]);
      used += s.probe_steps[k];
      if (!s.probes[k].converged()) ++c.unconverged;
    }
    cpu += all > 0 ? s.probe_cpu * used / all : 0.0;
    steps += used;
    return out;
  };
  auto const pi_ = subset(iso), ps = subset(shear);
  c.directions = pi_.size();
  c.unconverged += (iso.prep_relaxed ? 0 : 1) + (shear.prep_relaxed ? 0 : 1);
  c.cpu = cpu;
  c.steps = steps;
  c.N0 = iso.N;
  auto const el = analysis::elasticity_of(pi_);
  c.E0 = double(el.E());
  c.nu0 = double(el.nu());
  auto const fr = analysis::flow_rule_of(ps);
  if (fr.analysed) {
    c.phi = double(fr.plastic.fit.phi);
    c.psi = double(fr.plastic.fit.psi);
    c.h = double(fr.plastic.fit.h);
  }
  return c;
}

template <class S, class Integrator, class Overlap>
run_outcome run_typed(setting const& st, examples::lab_preset preset, unsigned threads) {
  preset.protocol.dt = st.dt;
  preset.protocol.alpha4 = st.alpha4;
  preset.protocol.relaxation.strain_drift *= st.tolerance;
  preset.protocol.relaxation.unbalanced_force *= st.tolerance;
  preset.protocol.relaxation.kinetic_energy *= st.tolerance;
  run_outcome out;
  auto const iso = run_state<S, Integrator, Overlap>(st, preset, 0.0, threads);
  auto const shear = run_state<S, Integrator, Overlap>(st, preset, shear_qp, threads);
  out.entries.push_back(analyse(iso, shear, 1));
  if (st.knob == "directions" && st.reference)  // the subsets the directions knob compares with the full circle
    for (std::size_t stride : {2, 3, 4, 6})
      if (st.directions % stride == 0) out.entries.push_back(analyse(iso, shear, stride));
  return out;
}

run_outcome run_setting(setting const& st, examples::lab_preset const& preset, unsigned threads) {
  using polygrain::geometry::boost_geometry_overlap;
  using polygrain::geometry::convex_clipper;
  namespace in = polygrain::integrate;
  try {
    if (st.single) return run_typed<float, in::velocity_verlet<float>, convex_clipper>(st, preset, threads);
    if (st.boost) return run_typed<double, in::velocity_verlet<double>, boost_geometry_overlap>(st, preset, threads);
    if (st.gear5) return run_typed<double, in::gear5<double>, convex_clipper>(st, preset, threads);
    return run_typed<double, in::velocity_verlet<double>, convex_clipper>(st, preset, threads);
  } catch (polygrain::numerical_error const& e) {
    run_outcome o;
    o.failure = e.what();
    return o;
  }
}

// The cache: one text file per setting, numbers in hexfloat (exact), written to a temporary name and renamed.
constexpr char const* cache_magic = "polygrain-tradeoffs-run 1";

void write_cache(fs::path const& file, std::string const& key, run_outcome const& o) {
  std::ostringstream f;
  f << cache_magic << '\n' << "key " << key << '\n';
  for (auto const& c : o.entries) {
    char b[1024];
    std::snprintf(b, sizeof b, "entry %zu %a %a %a %a %a %a %a %a %zu\n", c.directions, c.cpu, c.steps, c.N0, c.E0,
                  c.nu0, c.phi, c.psi, c.h, c.unconverged);
    f << b;
  }
  std::string failure = o.failure;  // one line: the reader takes the rest of the line
  std::replace(failure.begin(), failure.end(), '\n', ' ');
  if (!failure.empty()) f << "failure " << failure << '\n';
  examples::write_file_atomically(file, f.str(), "tradeoffs");
}

/// The cached run of `key`, or false when there is none (a damaged or foreign file is reported and recomputed).
bool read_cache(fs::path const& file, std::string const& key, run_outcome& o) {
  std::ifstream f(file);
  if (!f) return false;
  std::string line;
  bool ok = std::getline(f, line) && line == cache_magic && std::getline(f, line) && line == "key " + key;
  run_outcome r;
  while (ok && std::getline(f, line)) {
    if (line.rfind("failure ", 0) == 0) {
      r.failure = line.substr(8);
      continue;
    }
    std::istringstream ss(line);
    std::string tag, v[8];
    constants c;
    ss >> tag >> c.directions >> v[0] >> v[1] >> v[2] >> v[3] >> v[4] >> v[5] >> v[6] >> v[7] >> c.unconverged;
    if (tag != "entry" || !ss) {
      ok = false;
      break;
    }
    double* dst[8] = {&c.cpu, &c.steps, &c.N0, &c.E0, &c.nu0, &c.phi, &c.psi, &c.h};
    for (int k = 0; k < 8; ++k) *dst[k] = std::strtod(v[k].c_str(), nullptr);
    r.entries.push_back(c);
  }
  if (!ok || (r.entries.empty() && r.failure.empty())) {
    std::fprintf(stderr, "tradeoffs: ignoring the damaged or foreign cache file '%s' (recomputed)\n",
                 file.string().c_str());
    return false;
  }
  o = std::move(r);
  return true;
}

/// Which study: the smoke plumbing, the quick preset's full study, or the full preset's study at 20×20 (the knobs
/// whose cost there is affordable; the others are answered by the quick study, the 20×20 α4 ladder and the size
/// study, docs/tradeoffs.md).
enum class study { smoke, quick, full };

/// The knobs and their settings around the baseline. The reference of each knob is its most accurate setting this
/// machine affords in minutes (scalar and overlap: the baseline itself; seed: none, it gives the spread). The full
/// study leaves out the knobs that are measured elsewhere at 20×20 (each says where).
std::vector<setting> make_settings(study which, setting const& base) {
  std::vector<setting> s;
  auto add = [&](std::string knob, std::string label, auto&& change, bool reference = false) {
    setting x = base;
    x.knob = std::move(knob);
    x.label = std::move(label);
    change(x);
    x.reference = reference;
    s.push_back(x);
  };
  auto num = [](double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%g", v);
    return std::string(b);
  };
  bool const smoke = which == study::smoke, full = which == study::full;
  using list = std::vector<double>;
  // At 20×20 a run costs ~7× the quick one: Δt goes down to 0.01 t_s only (Verlet's error at 0.02 was 10⁻⁵ at 10×10).
  list const dts = smoke ? list{0.02, 0.0025} : full ? list{0.04, 0.02, 0.01} : list{0.04, 0.02, 0.01, 0.005, 0.0025};
  for (double dt : dts) add("dt", num(dt), [&](setting& x) { x.dt = dt; }, dt == dts.back());
  if (!full) {  // at 20×20 gear5 at Δt ≤ 0.003 t_s would cost ~50 CPU-minutes for what 10×10 already shows (≤ 2·10⁻⁶)
    // gear5 is stable only below ~0.003 t_s (docs/integrators.md): it is compared with Verlet at its own Δt.
    double const gear_dt = std::min(dts.back(), 0.0025);
    add("integrator", "verlet " + num(gear_dt), [&](setting& x) { x.dt = gear_dt; }, true);
    add("integrator", "gear5 " + num(gear_dt), [&](setting& x) { x.dt = gear_dt, x.gear5 = true; });
    // At 20×20 the α4 knob is the ladder of scripts/alpha4_ladder.sh (docs/reproduction.md), not rerun here.
    list const a4 = smoke ? list{10, 20} : list{25, 50, 100, 200, 400};
    for (double a : a4) add("alpha4", num(a), [&](setting& x) { x.alpha4 = a; }, a == a4.back());
  }
  list const tol = smoke ? list{1, 0.1} : full ? list{10, 1, 0.1} : list{100, 10, 1, 0.1, 0.01};
  for (double t : tol) add("relaxation", num(t), [&](setting& x) { x.tolerance = t; }, t == tol.back());
  std::size_t const full_circle = smoke ? 12 : 36;
  add("directions", std::to_string(full_circle), [&](setting& x) { x.directions = full_circle; }, true);
  if (!full) {  // float fails at 10×10 (its drift floor is above the probes' strains); it cannot do better at 20×20
    add("scalar", "double", [](setting&) {}, true);
    add("scalar", "float", [](setting& x) { x.single = true; });
    // At the sample's corner float cannot resolve p/kn = 1e-3 (prepare_state refuses it, naming why); centred, it can.
    add("scalar", "float centred", [](setting& x) { x.single = true, x.centred = true; });
  }
  // The round-off floor: the same sample in double, translated. Deviations below this one are chaos, not the knob.
  add("roundoff", "double", [](setting&) {}, true);
  add("roundoff", "double centred", [](setting& x) { x.centred = true; });
  add("overlap", "clipper", [](setting&) {}, true);
  add("overlap", "boost", [](setting& x) { x.boost = true; });
  if (!full) {  // at 20×20 the size knob is the size study (examples/size_study.cpp), with several seeds per size
    std::vector<int> const sizes = smoke ? std::vector<int>{4, 5} : std::vector<int>{6, 8, 10, 14, 20};
    for (int n : sizes)
      add("size", std::to_string(n) + "x" + std::to_string(n), [&](setting& x) { x.lattice = n; }, n == sizes.back());
  }
  unsigned long long const seeds = smoke ? 2 : full ? 3 : 5;  // the size study's count at 20×20
  for (unsigned long long k = 1; k <= seeds; ++k) add("seed", std::to_string(k), [&](setting& x) { x.seed = k; });
  return s;
}

struct row {
  setting st;
  constants c;
  std::string failure;
  bool baseline = false;  ///< this entry is the baseline's own value of the knob
};

// Deviation of a constant from the reference: relative for E0, N0, h; absolute for ν0 (it can be ~0); for φ and ψ
// the change of the unit vector, 2 sin(|Δ|/2) (as rate_check, docs/examples/rate_check.md).
constexpr int n_constants = 6;
char const* const constant_names[n_constants] = {"N0", "E0", "nu0", "phi", "psi", "h"};
double value_of(constants const& c, int k) {
  double const v[n_constants] = {c.N0, c.E0, c.nu0, c.phi, c.psi, c.h};
  return v[k];
}
double deviation(double x, double ref, int k) {
  if (!std::isfinite(x) || !std::isfinite(ref)) return nan_;
  if (k == 2) return std::abs(x - ref);
  if (k == 3 || k == 4) return 2 * std::abs(std::sin((x - ref) * pi / 360));
  return std::abs(x - ref) / std::abs(ref);
}

/// A deviation in readable units: % for N0, E0, h; absolute for ν0; degrees for φ, ψ (back from 2 sin(|Δ|/2)).
std::string readable_deviation(double d, int k) {
  char b[64];
  if (!std::isfinite(d)) return "n/a";
  if (k == 2)
    std::snprintf(b, sizeof b, "%.2g", d);
  else if (k == 3 || k == 4)
    std::snprintf(b, sizeof b, "%.2g°", 2 * std::asin(std::min(1.0, d / 2)) * 180 / pi);
  else
    std::snprintf(b, sizeof b, "%.2g %%", 100 * d);
  return b;
}

}  // namespace

static int run_example(int argc, char** argv) {
  std::vector<std::string> knobs;
  std::vector<char*> rest{argv[0]};
  for (int i = 1; i < argc; ++i) {
    if (std::string(argv[i]) == "--knobs") {
      if (i + 1 >= argc) examples::usage_error(argv[0], "--knobs needs a comma-separated list");
      std::stringstream ss(argv[++i]);
      std::string k;
      while (std::getline(ss, k, ',')) knobs.push_back(k);
    } else {
      rest.push_back(argv[i]);
    }
  }
  auto const opt = examples::parse_options(int(rest.size()), rest.data(), "out/tradeoffs");
  if (opt.fidelity != "smoke" && opt.fidelity != "quick" && opt.fidelity != "full")
    examples::usage_error(argv[0], "tradeoffs runs around the smoke, quick or full preset, got --fidelity " + opt.fidelity);
  study const which = opt.smoke() ? study::smoke : opt.fidelity == "full" ? study::full : study::quick;
  auto const preset = examples::make_lab_preset(opt);
  setting base;
  base.lattice = preset.lattice;
  base.dt = preset.protocol.dt;
  base.alpha4 = preset.protocol.alpha4;
  // At full every knob but the directions runs at 12 directions (a third of the cost of the preset's 36; no knob but
  // the directions depends on them), and the preset's 36 is the directions knob's reference.
  base.directions = which == study::full ? examples::study_directions : preset.directions;
  base.seed = opt.seed;
  auto settings = make_settings(which, base);
  static char const* const all_knobs[] = {"dt", "integrator", "alpha4", "relaxation", "directions",
                                          "scalar", "roundoff", "overlap", "size", "seed"};
  for (auto const& k : knobs) {
    if (std::find(std::begin(all_knobs), std::end(all_knobs), k) == std::end(all_knobs))
      examples::usage_error(argv[0], "unknown knob '" + k + "' (dt, integrator, alpha4, relaxation, directions, "
                                     "scalar, roundoff, overlap, size, seed)");
    if (std::none_of(settings.begin(), settings.end(), [&](setting const& s) { return s.knob == k; }))
      examples::usage_error(argv[0], "the knob '" + k + "' is not part of the " + opt.fidelity +
                                         " study (docs/tradeoffs.md says where it is measured)");
  }
  if (!knobs.empty())
    settings.erase(std::remove_if(settings.begin(), settings.end(),
                                  [&](setting const& s) { return std::find(knobs.begin(), knobs.end(), s.knob) == knobs.end(); }),
                   settings.end());

  fs::create_directories(opt.out / "runs");
  std::fprintf(stderr, "tradeoffs: %zu settings around the %s preset (%dx%d, dt %g t_s, alpha4 %g, %zu directions), %u threads\n",
               settings.size(), opt.fidelity.c_str(), base.lattice, base.lattice, base.dt, base.alpha4, base.directions,
               opt.threads);
  auto const wall0 = std::chrono::steady_clock::now();
  std::vector<row> rows;
  std::vector<std::pair<std::string, run_outcome>> done;  // runs shared by several settings (the baseline)
  for (std::size_t k = 0; k < settings.size(); ++k) {
    auto const& st = settings[k];
    std::string const key = st.key();
    run_outcome o;
    auto const hit = std::find_if(done.begin(), done.end(), [&](auto const& d) { return d.first == key; });
    fs::path const file = opt.out / "runs" / (key + ".txt");
    char const* how = "cached";
    if (hit != done.end()) {
      o = hit->second;
    } else if (!read_cache(file, key, o)) {
      how = "ran";
      o = run_setting(st, preset, opt.threads);
      write_cache(file, key, o);
    }
    done.emplace_back(key, o);
    double const elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    if (!o.failure.empty()) {
      std::fprintf(stderr, "[%zu/%zu] %s %s: FAILED (%s): %s; elapsed %.0f s\n", k + 1, settings.size(),
                   st.knob.c_str(), st.label.c_str(), how, o.failure.c_str(), elapsed);
      rows.push_back({st, constants{}, o.failure, false});
      continue;
    }
    for (auto const& c : o.entries) {
      row r{st, c, "", false};
      if (c.directions != st.directions) {  // a subset of the full circle: its own setting of the directions knob
        r.st.label = std::to_string(c.directions);
        r.st.directions = c.directions;
        r.st.reference = false;
      }
      r.baseline = r.st.key() == base.key();
      rows.push_back(r);
    }
    auto const& c = o.entries.front();
    std::fprintf(stderr,
                 "[%zu/%zu] %s %s (%s): %.1f cpu s, N0 %.4f, E0 %.4g MPa, nu0 %.4f, phi %.2f, psi %.2f, h %.4g MPa%s; "
                 "elapsed %.0f s\n",
                 k + 1, settings.size(), st.knob.c_str(), st.label.c_str(), how, c.cpu, c.N0, c.E0 / 1e6, c.nu0, c.phi,
                 c.psi, c.h / 1e6, c.unconverged ? " (some probes or preparations at a relaxation cap)" : "", elapsed);
  }

  // Deviations from each knob's reference, and the seed spread.
  auto reference_of = [&](std::string const& knob) -> row const* {
    for (auto const& r : rows)
      if (r.st.knob == knob && r.st.reference && r.failure.empty()) return &r;
    return nullptr;
  };
  // Per knob, its reference and the baseline's own row, where they differ (seed has no reference).
  struct knob_pair {
    char const* knob;
    row const* reference;
    row const* baseline;
  };
  std::vector<knob_pair> pairs;
  for (auto const* knob : all_knobs) {
    row const* ref = reference_of(knob);
    row const* b = nullptr;
    for (auto const& r : rows)
      if (r.st.knob == knob && r.baseline && r.failure.empty()) b = &r;
    if (ref && b && ref->st.key() != b->st.key() && std::string(knob) != "seed") pairs.push_back({knob, ref, b});
  }
  double spread[n_constants];
  std::size_t spread_seeds = 0;
  for (auto const& r : rows)
    if (r.st.knob == "seed" && r.failure.empty() && r.c.unconverged == 0) ++spread_seeds;
  for (int k = 0; k < n_constants; ++k) {
    std::vector<double> v;
    for (auto const& r : rows)
      // Equilibrium states only: a seed whose relaxations hit their caps is listed, not part of the spread.
      if (r.st.knob == "seed" && r.failure.empty() && r.c.unconverged == 0 && std::isfinite(value_of(r.c, k)))
        v.push_back(value_of(r.c, k));
    double m = 0, s2 = 0;
    for (double x : v) m += x;
    m /= double(v.size());
    for (double x : v) s2 += (x - m) * (x - m);
    double const sd = v.size() > 1 ? std::sqrt(s2 / double(v.size() - 1)) : nan_;
    // In the units of the deviations: relative for N0, E0, h; absolute for ν0; the unit-vector change for φ, ψ.
    spread[k] = (k == 2) ? sd : (k == 3 || k == 4) ? 2 * std::sin(sd * pi / 360) : sd / std::abs(m);
  }

  {
    std::vector<std::string> cols{"knob", "setting", "reference", "baseline", "lattice", "dt_ts", "integrator",
                                  "alpha4", "tolerance_factor", "directions", "scalar", "overlap", "seed", "cpu_s",
                                  "steps", "unconverged"};
    for (auto n : constant_names) cols.push_back(n);
    for (auto n : constant_names) cols.push_back(std::string("dev_") + n);
    cols.push_back("centred");
    cols.push_back("failure");
    std::ofstream csv(opt.out / "tradeoffs.csv");
    auto write_line = [&csv](std::vector<std::string> const& cells) {
      for (std::size_t k = 0; k < cells.size(); ++k) csv << (k ? "," : "") << cells[k];
      csv << '\n';
    };
    write_line(cols);
    for (auto const& r : rows) {
      row const* ref = reference_of(r.st.knob);
      std::vector<std::string> cells;
      auto cell = [&](double v) {
        char b[64];
        std::snprintf(b, sizeof b, "%.17g", v);
        cells.push_back(std::isfinite(v) ? b : "nan");
      };
      cells.push_back(r.st.knob);
      cells.push_back(r.st.label);
      cells.push_back(r.st.reference ? "1" : "0");
      cells.push_back(r.baseline ? "1" : "0");
      cells.push_back(std::to_string(r.st.lattice));
      cell(r.st.dt);
      cells.push_back(r.st.gear5 ? "gear5" : "velocity_verlet");
      cell(r.st.alpha4);
      cell(r.st.tolerance);
      cells.push_back(std::to_string(r.st.directions));
      cells.push_back(r.st.single ? "float" : "double");
      cells.push_back(r.st.boost ? "boost_geometry" : "convex_clipper");
      cells.push_back(std::to_string(r.st.seed));
      cell(r.c.cpu);
      cell(r.c.steps);
      cells.push_back(std::to_string(r.c.unconverged));
      for (int k = 0; k < n_constants; ++k) cell(value_of(r.c, k));
      for (int k = 0; k < n_constants; ++k)
        cell(ref && r.st.knob != "seed" ? deviation(value_of(r.c, k), value_of(ref->c, k), k) : nan_);
      cells.push_back(r.st.centred ? "1" : "0");
      std::string f = r.failure;
      std::replace(f.begin(), f.end(), '"', '\'');
      cells.push_back(f.empty() ? "" : "\"" + f + "\"");
      write_line(cells);
    }
  }

  {  // the seed spread for the figure (a horizontal line per panel)
    std::ofstream f(opt.out / "tradeoffs_spread.csv");
    for (int k = 0; k < n_constants; ++k) f << (k ? "," : "") << constant_names[k];
    f << '\n';
    for (int k = 0; k < n_constants; ++k) {
      char b[64];
      std::snprintf(b, sizeof b, "%.17g", spread[k]);
      f << (k ? "," : "") << (std::isfinite(spread[k]) ? b : "nan");
    }
    f << '\n';
  }
  // Every setting as a markdown table (docs/tradeoffs.md quotes it).
  {
    std::ofstream md(opt.out / "tradeoffs.md");
    md << "| knob | setting | CPU s | N0 | E0 (MPa) | ν0 | φ (°) | ψ (°) | h (MPa) | ΔN0 | ΔE0 | Δν0 | Δφ | Δψ | Δh | note |\n"
       << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (auto const& r : rows) {
      row const* ref = reference_of(r.st.knob);
      auto num = [](double v, char const* spec) {  // a number of the table, "–" where there is none
        char b[64];
        if (!std::isfinite(v)) return std::string("–");
        std::snprintf(b, sizeof b, spec, v);
        return std::string(b);
      };
      auto const& c = r.c;
      std::string const mark = r.st.reference ? "**" : "";
      std::string line = "| " + r.st.knob + " | " + mark + r.st.label + mark + " | " + num(c.cpu, "%.1f") + " | " +
                         num(c.N0, "%.4f") + " | " + num(c.E0 / 1e6, "%.2f") + " | " + num(c.nu0, "%.4f") + " | " +
                         num(c.phi, "%.2f") + " | " + num(c.psi, "%.2f") + " | " + num(c.h / 1e6, "%.4g") + " |";
      for (int k = 0; k < n_constants; ++k) {
        bool const has = ref && r.st.knob != "seed" && !r.st.reference && r.failure.empty();
        line += " " + (has ? readable_deviation(deviation(value_of(c, k), value_of(ref->c, k), k), k) : std::string()) +
                " |";
      }
      std::string note = !r.failure.empty() ? "failed: " + r.failure
                         : c.unconverged    ? std::to_string(c.unconverged) + " of the probes and preparations at a relaxation cap"
                                            : "";
      std::replace(note.begin(), note.end(), '|', '/');
      line += " " + note + " |";
      md << line << '\n';
    }
  }
  // The preset's expected error from each knob, in readable units (the table scripts/report.sh puts in the report).
  {
    std::ofstream md(opt.out / "expected_error.md");
    md << "| knob | the preset's setting against | N0 | E0 | ν0 | φ | ψ | h | CPU of that setting / the preset's |\n"
       << "|---|---|---|---|---|---|---|---|---|\n";
    // The numerical knobs are summed; the size row is a size effect plus sample variation (one seed), shown apart.
    double total[n_constants] = {};
    std::string size_row, md_rows;
    for (auto const& [knob, ref, b] : pairs) {
      bool const size = std::string(knob) == "size";
      // At full the study's baseline probes 12 directions and the preset the reference's 36: the row is what 12
      // would cost the preset, not its error, and stays out of the sum.
      bool const study_only = std::string(knob) == "directions" && base.directions != preset.directions;
      std::ostringstream line;
      line << "| "
           << (size         ? std::string("size (one seed: a size effect plus sample variation, not in the sum)")
               : study_only ? "directions (the study's " + std::to_string(base.directions) + " against the preset's " +
                                  std::to_string(preset.directions) + ", its reference: the preset's error is 0, not in the sum)"
                            : std::string(knob))
           << " | " << ref->st.label << " |";
      for (int k = 0; k < n_constants; ++k) {
        double const d = deviation(value_of(b->c, k), value_of(ref->c, k), k);
        if (!size && !study_only) total[k] += d;
        line << ' ' << readable_deviation(d, k) << " |";
      }
      char ratio[32];
      std::snprintf(ratio, sizeof ratio, "%.1f×", ref->c.cpu / b->c.cpu);
      line << ' ' << ratio << " |\n";
      (size || study_only ? size_row : md_rows) += line.str();
    }
    md << md_rows << "| **sum of the numerical knobs** (an upper estimate: their errors need not add) | |";
    for (int k = 0; k < n_constants; ++k) md << ' ' << readable_deviation(total[k], k) << " |";
    md << " |\n" << size_row << "| seed spread (one SD over the " << spread_seeds << " seeds whose relaxations all converged) | |";
    for (int k = 0; k < n_constants; ++k) md << ' ' << readable_deviation(spread[k], k) << " |";
    md << " |\n";
  }
  std::ofstream js(opt.out / "summary.json");
  polygrain::io::json_writer j(js);
  j.begin_object().member("example", "tradeoffs").member("fidelity", opt.fidelity).member("threads", opt.threads);
  j.key("baseline").begin_object();
  preset.write(j);
  j.end_object();
  j.member("states", "E0, nu0, N0 at q = 0; phi, psi, h at q/p = 0.3; p = preset p")
      .member("deviation", "relative for N0, E0, h; absolute for nu0; 2 sin(|dtheta|/2) for phi, psi");
  j.member("seed_spread_seeds", static_cast<unsigned long long>(spread_seeds));
  j.key("seed_spread").begin_object();
  for (int k = 0; k < n_constants; ++k) j.member(constant_names[k], spread[k]);
  j.end_object();
  // The baseline's deviation from each knob's reference: the expected error of the preset from that knob.
  j.key("baseline_deviation").begin_object();
  bool all_finite = true;
  for (auto const& [knob, ref, b] : pairs) {
    j.key(knob).begin_object();
    j.member("reference", ref->st.label).member("cpu_ratio_reference_to_baseline", ref->c.cpu / b->c.cpu);
    for (int k = 0; k < n_constants; ++k) {
      double const d = deviation(value_of(b->c, k), value_of(ref->c, k), k);
      j.member(constant_names[k], d);
    }
    j.end_object();
  }
  j.end_object();
  std::size_t failures = 0;
  for (auto const& r : rows) {
    if (!r.failure.empty()) ++failures;
    if (r.failure.empty() && r.st.knob != "scalar")
      for (int k = 0; k < n_constants; ++k) all_finite = all_finite && std::isfinite(value_of(r.c, k));
  }
  // Plumbing: the baseline's directions taken from the full circle are the baseline run itself, bit for bit.
  bool subset_matches = false, subset_compared = false;
  for (auto const& a : rows)
    for (auto const& b : rows)
      if (a.baseline && b.baseline && a.st.knob == "directions" && b.st.knob != "directions" && a.failure.empty() &&
          b.failure.empty()) {
        subset_compared = true;
        subset_matches = a.c.E0 == b.c.E0 && a.c.nu0 == b.c.nu0 && a.c.h == b.c.h && a.c.phi == b.c.phi;
      }
  j.member("directions_subset_matches_baseline_run", subset_compared ? (subset_matches ? "yes" : "NO") : "not compared");
  j.member("settings", static_cast<unsigned long long>(rows.size()))
      .member("failed_settings", static_cast<unsigned long long>(failures))
      .member("double_settings_finite", all_finite)
      .member("wall_s", std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count());
  j.end_object();
  js << '\n';
  std::fprintf(stderr, "tradeoffs: %zu settings, %zu failed; wrote %s\n", rows.size(), failures, opt.out.string().c_str());
  return 0;
}

int main(int argc, char** argv) { return examples::main_reporting_errors("tradeoffs", argc, argv, run_example); }
