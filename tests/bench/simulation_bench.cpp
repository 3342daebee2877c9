// SPDX-License-Identifier: MIT
// Whole-engine throughput: particle-steps per second of simulation<paper_law, gear5> (and velocity Verlet) on dense
// Voronoi packings (20×20, 63×63, 200×200) under slight compression, and of the virtual laboratory
// (protocol::lab_simulation: 20×20, paper's law, stress contour, velocity Verlet) on a state loaded to 160 kPa,
// each with a per-stage breakdown timed through the public API in the same process, and the cost ratio between
// sizes; --ordering times N = 40 000 in the sample's, Morton and random body order. Plain std::chrono loop; prints
// tables.  [--quick] [--lab-only] [--ordering]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "polygrain/broadphase/cell_list.hpp"
#include "polygrain/contact/contact_table.hpp"
#include "polygrain/contact/paper_law.hpp"
#include "polygrain/engine/scene.hpp"
#include "polygrain/engine/simulation.hpp"
#include "polygrain/geometry/convex_clipper.hpp"
#include "polygrain/geometry/sample.hpp"
#include "polygrain/geometry/voronoi_tessellation.hpp"
#include "polygrain/integrate/gear.hpp"
#include "polygrain/integrate/velocity_verlet.hpp"
#include "polygrain/protocol/lab_simulation.hpp"
#include "polygrain/protocol/prepare_state.hpp"
#include "polygrain/protocol/relax.hpp"
#include "polygrain/analysis/strain_gauge.hpp"
#include "support/cold_clipper.hpp"

namespace {

using polygrain::vec2;
using v2 = vec2<double>;
namespace contact = polygrain::contact;
namespace engine = polygrain::engine;
namespace geometry = polygrain::geometry;
namespace integrate = polygrain::integrate;

using law_t = contact::paper_law<double>;
using integrator_t = integrate::gear5<double>;
using sim_t = polygrain::simulation<law_t, integrator_t>;
using verlet_sim_t = polygrain::simulation<law_t, integrate::velocity_verlet<double>>;
using lab_t = polygrain::protocol::lab_simulation<double>;

// The baseline of the warm start, timed in the same process: a laboratory that clips every pair in full.
using polygrain_test::cold_clipper;
using lab_cold_t = polygrain::simulation<law_t, integrate::velocity_verlet<double>, polygrain::boundary::stress_contour<double>,
                                         polygrain::broadphase::cell_list<double>, double, cold_clipper>;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Best of `repeats` timings of `reps` calls of f, in ns per call.
template <class F>
double best_ns(int repeats, int reps, F&& f) {
  double best = 1e300;
  for (int r = 0; r < repeats; ++r) {
    auto const t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < reps; ++k) f();
    best = std::min(best, seconds_since(t0) * 1e9 / reps);
  }
  return best;
}

// The paper's law in units kn = 1, ℓ = 1, ρ = 1 (t_s = 1): α1 = 0.1, α2 = 0.5, ζ = 0.33, μ = 0.25.
law_t unit_paper_law() { return contact::make_paper_law<double>(1.0, 0.33, 0.25, 10.0, 2.0, 1e-9); }

// A Voronoi sample shrunk by 0.5 % about its centre: every pair of Voronoi neighbours overlaps a little.
engine::scene<double> compressed_packing(int n, std::uint64_t seed) {
  auto const t = geometry::voronoi_tessellation<double>(n, n, 1.0, seed);
  auto const smp = geometry::build_sample(t);
  auto sc = engine::make_scene(smp.polygons, 1.0);
  v2 const centre(0.5 * n, 0.5 * n);
  for (std::size_t i = 0; i < sc.bodies.size(); ++i) sc.bodies.x[i] = centre + 0.995 * (sc.bodies.x[i] - centre);
  return sc;
}

struct result {
  int n = 0;
  double warm_fraction = 0;  ///< of the timed run's clips, those that reused cached features
  std::size_t bodies = 0, steps = 0, contacts = 0, candidates = 0, rebuilds = 0;
  double total_ns = 0;  ///< per particle-step, whole step()
  double unguarded_ns = 0;  ///< the same with the blow-up guard switched off
  // Per particle-step, each stage timed on its own on the state reached by the run.
  double world_ns = 0, broad_filter_ns = 0, broad_rebuild_ns = 0, narrow_ns = 0, law_ns = 0, table_ns = 0,
         integrator_ns = 0, contour_ns = 0, checks_ns = 0;
  std::size_t contour_recomputations = 0;  ///< of the timed contour calls (lab only)
  double clip_cold_ns = 0, clip_warm_ns = 0;  ///< per candidate pair: the full clip, and the warm one on a frozen state
  double broad_amortised_ns() const {
    return broad_filter_ns + broad_rebuild_ns * double(rebuilds) / double(std::max<std::size_t>(steps, 1));
  }
  double stages_ns() const {
    return world_ns + broad_amortised_ns() + narrow_ns + law_ns + table_ns + integrator_ns + contour_ns + checks_ns;
  }
};

// Each stage of a step timed alone, `stage_repeats` times, on copies of the state `sim` reached: ns per
// particle-step into res. The code of each stage mirrors simulation::step() through the public API.
template <class Sim>
void time_stages(Sim const& sim, double dt, int stage_repeats, result& res, double window_steps) {
  double const per = 1.0 / double(res.bodies);
  int const reps = std::max(3, int(2e6 / double(res.bodies)));  // ~2·10⁶ particle-stages per timing
  auto const& b = sim.bodies();
  std::vector<std::uint32_t> offset(res.bodies + 1, 0);
  std::vector<double> radius(res.bodies);
  for (std::size_t i = 0; i < res.bodies; ++i) {
    offset[i + 1] = offset[i] + std::uint32_t(sim.shape_of(i).size());
    radius[i] = sim.shape_of(i).radius();
  }
  std::vector<v2> world(offset.back());
  res.world_ns = per * best_ns(stage_repeats, reps, [&] {
    for (std::size_t i = 0; i < res.bodies; ++i) sim.shape_of(i).to_world(b.x[i], b.theta[i], world.begin() + offset[i]);
  });

  polygrain::broadphase::cell_list<double> broad;
  std::vector<contact::pair_key> pairs;
  broad.find_pairs(b.x, radius, pairs);
  res.broad_filter_ns = per * best_ns(stage_repeats, reps, [&] { broad.find_pairs(b.x, radius, pairs); });
  res.broad_rebuild_ns = per * best_ns(stage_repeats, std::max(1, reps / 10), [&] {
    broad.invalidate();
    broad.find_pairs(b.x, radius, pairs);
  });
  res.candidates = pairs.size();

  // Narrow phase as the engine does it: overlap of every candidate pair, then the contact frame.
  geometry::convex_clipper const clipper{};
  std::vector<engine::contact_record<double>> records;
  std::vector<contact::pair_key> keys;
  res.narrow_ns = per * best_ns(stage_repeats, reps, [&] {
    records.clear();
    keys.clear();
    for (auto const key : pairs) {
      std::uint32_t const i = contact::first_of(key), j = contact::second_of(key);
      auto const ov = clipper(world.data() + offset[i], offset[i + 1] - offset[i], world.data() + offset[j],
                              offset[j + 1] - offset[j]);
      if (!ov) continue;
      engine::contact_record<double> r;
      r.key = key;
      r.geometry.area = ov->area;
      r.geometry.length = ov->contact_length();
      r.geometry.point = ov->centroid;
      r.geometry.branch_i = ov->centroid - b.x[i];
      r.geometry.branch_j = ov->centroid - b.x[j];
      v2 nrm = v2(ov->contact_line.y(), -ov->contact_line.x()) / r.geometry.length;
      if (nrm.dot(r.geometry.branch_i) < 0) nrm = -nrm;
      r.geometry.normal = nrm;
      r.geometry.tangent = polygrain::perp(nrm);
      records.push_back(r);
      keys.push_back(key);
    }
  });
  // The clips alone, full and warm (features recorded once, then reused: every pair warm, the frozen state's
  // lower bound of the warm start).
  std::vector<geometry::clip_features<double>> features(pairs.size());
  double area = 0;
  auto clips = [&](bool warm, bool reuse) {
    for (std::size_t p = 0; p < pairs.size(); ++p) {
      std::uint32_t const i = contact::first_of(pairs[p]), j = contact::second_of(pairs[p]);
      auto const* wi = world.data() + offset[i];
      auto const* wj = world.data() + offset[j];
      auto const ov = warm ? clipper(wi, offset[i + 1] - offset[i], wj, offset[j + 1] - offset[j], features[p], reuse)
                           : clipper(wi, offset[i + 1] - offset[i], wj, offset[j + 1] - offset[j]);
      if (ov) area += ov->area;
    }
  };
  clips(true, false);
  res.clip_cold_ns = best_ns(stage_repeats, reps, [&] { clips(false, false); }) / double(pairs.size());
  res.clip_warm_ns = best_ns(stage_repeats, reps, [&] { clips(true, true); }) / double(pairs.size());

  contact::contact_table<typename Sim::history_type> table = sim.contact_table();
  res.table_ns = per * best_ns(stage_repeats, reps, [&] { table.update(keys); });

  // The law on every contact, with the kinematics and the force/torque accumulation around it.
  auto const law = sim.law();
  std::vector<typename Sim::history_type> histories(records.size());
  polygrain::body_store<double> bodies = b;
  res.law_ns = per * best_ns(stage_repeats, reps, [&] {
    bodies.clear_forces();
    for (std::size_t c = 0; c < records.size(); ++c) {
      auto& r = records[c];
      std::uint32_t const i = contact::first_of(r.key), j = contact::second_of(r.key);
      auto const& g = r.geometry;
      v2 const vc = bodies.v[i] - bodies.v[j] + bodies.omega[i] * polygrain::perp(g.branch_i) -
                    bodies.omega[j] * polygrain::perp(g.branch_j);
      contact::contact_kinematics<double> k;
      k.vn = vc.dot(g.normal);
      k.vt = vc.dot(g.tangent);
      k.m_eff = 1 / (bodies.inv_mass[i] + bodies.inv_mass[j]);
      r.force = law(g, k, histories[c], dt);
      v2 const F = -r.force.fn * g.normal - r.force.ft * g.tangent;
      bodies.f[i] += F;
      bodies.tau[i] += polygrain::cross(g.branch_i, F);
      bodies.f[j] -= F;
      bodies.tau[j] -= polygrain::cross(g.branch_j, F);
    }
  });

  auto aux = sim.integrator_state();
  auto const integ = sim.integrator();
  res.integrator_ns = per * best_ns(stage_repeats, reps, [&] {
    integ.predict(bodies, aux, dt);
    integ.correct(bodies, aux, dt);
  });
  double sink = bodies.x[0].x() + double(table.size()) + world[0].x() + area;
  if constexpr (!std::is_same_v<typename Sim::boundary_type, polygrain::boundary::none>) {
    // The boundary's add_forces on a copy, as the engine calls it once per step: the contour is recomputed every
    // refresh_interval calls (no contact change happens on a frozen state, so this is a lower bound of the run).
    Sim copy = sim;
    std::size_t const before = copy.boundary().recomputations();
    int const contour_reps = std::max(10, reps / 10 * 10);
    res.contour_ns = per * best_ns(stage_repeats, contour_reps, [&] { copy.boundary().add_forces(copy); });
    res.contour_recomputations = (copy.boundary().recomputations() - before) / std::size_t(stage_repeats);
    // relax()'s checks, once per relaxation window (window_steps steps: 1000 at the defaults, 20 t_s / 0.02 t_s).
    auto gauge = polygrain::analysis::strain_gauge<double>::of(sim);
    double acc = 0;
    res.checks_ns = per / window_steps * best_ns(stage_repeats, std::max(3, reps / 10), [&] {
      auto const d = gauge.strain(sim);
      acc += d(0, 0) + polygrain::protocol::unbalanced_force_ratio(sim) +
             polygrain::protocol::kinetic_energy_ratio(sim) + polygrain::protocol::overlap_resolution(sim).ratio;
      gauge = polygrain::analysis::strain_gauge<double>::of(sim);
    });
    sink += acc;
  }
  volatile double keep = sink;
  (void)keep;
}

// Times `steps` steps of dt from `start`, best of `repeats`, with and without the blow-up guard (interleaved repeat
// by repeat), then the stages on the state reached. Every repeat restarts from the same state: a free packing
// relaxes, and a longer run would measure a looser packing with fewer contacts.
template <class Sim>
void time_run(Sim const& start, double dt, std::size_t steps, int repeats, result& res, double window_steps = 1000) {
  Sim sim = start;
  res.bodies = sim.size();
  engine::blow_up_guard_options<double> off;
  off.enabled = false;
  double best = 1e300, best_off = 1e300;
  for (int r = 0; r < repeats; ++r) {
    sim = start;
    std::size_t const rebuilds0 = sim.broad_phase().rebuild_count();
    auto const t0 = std::chrono::steady_clock::now();
    sim.run(dt, steps);
    best = std::min(best, seconds_since(t0));
    res.rebuilds += sim.broad_phase().rebuild_count() - rebuilds0;
    Sim unguarded = start;
    unguarded.set_blow_up_guard(off);
    auto const t1 = std::chrono::steady_clock::now();
    unguarded.run(dt, steps);
    best_off = std::min(best_off, seconds_since(t1));
  }
  res.steps = steps * std::size_t(repeats);
  res.total_ns = best * 1e9 / (double(steps) * double(res.bodies));
  res.unguarded_ns = best_off * 1e9 / (double(steps) * double(res.bodies));
  res.contacts = sim.contacts().size();
  res.warm_fraction = double(sim.warm_clip_count() - start.warm_clip_count()) /
                      double(std::max<std::uint64_t>(1, sim.clip_count() - start.clip_count()));
  time_stages(sim, dt, std::min(repeats, 5), res, window_steps);
}

// A free packing n×n, 200 steps (0.4 t_s: it stays compressed) at dt = 0.002 t_s (below the measured limits of
// such packings, 0.0025–0.0034: docs/integrators.md); the cost per step does not depend on dt.
template <class Sim>
result measure(int n, std::size_t steps, int repeats) {
  result res;
  res.n = n;
  double const dt = 0.002;
  Sim start(compressed_packing(n, 1), unit_paper_law());
  start.run(dt, 5);  // warm-up: initialisation, first broad-phase build
  time_run(start, dt, steps, repeats, res);
  return res;
}

// The virtual laboratory as the protocols run it: make_lab_simulation on a 20×20 sample (seed 1), loaded
// isotropically to 160 kPa (p/kn = 1e-3) in stages over α4 = 10 t_s each and relaxed for at most 200 t_s
// (a cheap stand-in for the presets' α4 = 100 … 10⁴: the cost of a step depends on the contacts, not on how slowly
// they were made), then timed at the protocols' dt = 0.02 t_s.
// The same state in a laboratory whose narrow phase takes no warm start (lab_cold_t): cold.front() gets its timing.
result measure_lab(int n, std::size_t steps, int repeats, std::vector<result>& cold) {
  result res;
  res.n = n;
  polygrain::protocol::protocol_parameters<double> prm;
  prm.alpha4 = 10;
  prm.relaxation.max_time = 200;
  auto const smp = geometry::build_sample(geometry::voronoi_tessellation<double>(n, n, prm.material.ell, 1));
  lab_t start = polygrain::protocol::make_lab_simulation(smp, prm);
  auto const t0 = std::chrono::steady_clock::now();
  auto const prep = polygrain::protocol::prepare_state(start, 160e3, 0.0, prm);
  std::fprintf(stderr, "lab %dx%d prepared: %llu steps in %.1f s\n", n, n,
               static_cast<unsigned long long>(prep.steps), seconds_since(t0));
  double const window_steps = prm.relaxation.window / prm.dt;
  time_run(start, prm.time_step(), steps, repeats, res, window_steps);
  polygrain::boundary::stress_contour_options<double> o;
  o.gamma_b = prm.gamma_b / prm.t_s();
  o.damping = prm.damping;
  lab_cold_t baseline(engine::make_scene(smp.polygons, prm.material.rho), polygrain::contact::make_paper_law(prm.material),
                      {}, polygrain::boundary::stress_contour<double>(o));
  baseline.restore(start.state());
  baseline.boundary().set_stress(start.boundary().sigma1(), start.boundary().sigma3());
  baseline.run(prm.time_step(), 20);  // its first contour and broad phase
  result c;
  c.n = n;
  time_run(baseline, prm.time_step(), steps, repeats, c, window_steps);
  cold.push_back(c);
  return res;
}

// The same scene with its bodies (and their shapes, so that both stream in the same order) renumbered: new body k is
// old body order[k].
engine::scene<double> reordered(engine::scene<double> const& sc, std::vector<std::uint32_t> const& order) {
  engine::scene<double> out = sc;
  auto& b = out.bodies;
  auto const& a = sc.bodies;
  for (std::size_t k = 0; k < order.size(); ++k) {
    std::uint32_t const o = order[k];
    b.x[k] = a.x[o], b.theta[k] = a.theta[o], b.v[k] = a.v[o], b.omega[k] = a.omega[o], b.f[k] = a.f[o];
    b.tau[k] = a.tau[o], b.mass[k] = a.mass[o], b.inertia[k] = a.inertia[o], b.inv_mass[k] = a.inv_mass[o];
    b.inv_inertia[k] = a.inv_inertia[o];
    out.shapes[k] = sc.shapes[a.shape[o]];
    b.shape[k] = std::uint32_t(k);
  }
  return out;
}

// Z-order (Morton) of the bodies' positions, 16 bits per axis.
std::vector<std::uint32_t> morton_order(engine::scene<double> const& sc) {
  auto const& x = sc.bodies.x;
  v2 lo = x[0], hi = x[0];
  for (auto const& p : x) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  auto spread = [](std::uint32_t v) {  // the 16 bits of v to the even bits of a 32-bit word
    v = (v | (v << 8)) & 0x00ff00ffu;
    v = (v | (v << 4)) & 0x0f0f0f0fu;
    v = (v | (v << 2)) & 0x33333333u;
    return (v | (v << 1)) & 0x55555555u;
  };
  std::vector<std::uint32_t> code(x.size()), order(x.size());
  for (std::size_t k = 0; k < x.size(); ++k) {
    v2 const u = (x[k] - lo).cwiseQuotient(hi - lo) * 65535.0;
    code[k] = spread(std::uint32_t(u.x())) | (spread(std::uint32_t(u.y())) << 1);
    order[k] = std::uint32_t(k);
  }
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t l, std::uint32_t r) { return code[l] < code[r]; });
  return order;
}

// --ordering: what the numbering of the bodies costs at N = n²: the sample's own row-by-row order, Morton order and a
// random order, timed interleaved in one process (gear5, the packing of measure()).
void measure_ordering(int n, std::size_t steps, int repeats) {
  auto const base = compressed_packing(n, 1);
  std::vector<std::uint32_t> identity(base.bodies.size()), shuffled;
  for (std::size_t k = 0; k < identity.size(); ++k) identity[k] = std::uint32_t(k);
  shuffled = identity;
  std::mt19937_64 rng(7);
  std::shuffle(shuffled.begin(), shuffled.end(), rng);
  char const* names[] = {"row by row (the sample's)", "Morton (Z-order)", "random"};
  std::vector<sim_t> starts;
  for (auto const& order : {identity, morton_order(base), shuffled}) {
    starts.emplace_back(reordered(base, order), unit_paper_law());
    starts.back().run(0.002, 5);
  }
  std::vector<double> best(starts.size(), 1e300);
  for (int r = 0; r < repeats; ++r)
    for (std::size_t k = 0; k < starts.size(); ++k) {
      sim_t sim = starts[k];
      auto const t0 = std::chrono::steady_clock::now();
      sim.run(0.002, steps);
      best[k] = std::min(best[k], seconds_since(t0) * 1e9 / (double(steps) * double(sim.size())));
    }
  std::printf("\nbody numbering at N = %zu (gear5, %zu steps, best of %d, interleaved):\n", base.bodies.size(), steps,
              repeats);
  for (std::size_t k = 0; k < starts.size(); ++k)
    std::printf("  %-28s %8.1f ns per particle-step (%.3f x the sample's order)\n", names[k], best[k], best[k] / best[0]);
}

std::string label(result const& r) { return std::to_string(r.n) + "x" + std::to_string(r.n); }

void print_breakdown(char const* title, std::vector<result> const& results, char const* integrator, bool lab) {
  std::printf("\n%s: per-stage breakdown, ns per particle-step (each stage timed alone on the final state)\n", title);
  std::printf("%-9s %8s %10s %12s %9s %8s %8s %9s", "sample", "world", "broad", "(rebuild)", "narrow", "law", "table",
              integrator);
  if (lab) std::printf(" %9s %8s", "contour", "checks");
  std::printf(" %9s %9s\n", "sum", "step()");
  for (auto const& r : results) {
    std::printf("%-9s %8.1f %10.1f %12.1f %9.1f %8.1f %8.1f %9.1f", label(r).c_str(), r.world_ns,
                r.broad_amortised_ns(), r.broad_rebuild_ns, r.narrow_ns, r.law_ns, r.table_ns, r.integrator_ns);
    if (lab) std::printf(" %9.1f %8.2f", r.contour_ns, r.checks_ns);
    std::printf(" %9.1f %9.1f\n", r.stages_ns(), r.total_ns);
  }
  for (auto const& r : results) {
    std::printf("  %s: %zu broad-phase rebuilds in %zu timed steps; narrow phase %.1f ns per candidate pair, "
                "%.1f ns per contact; guard %.1f / %.1f ns = %.4f\n",
                label(r).c_str(), r.rebuilds, r.steps,
                r.narrow_ns * double(r.bodies) / double(std::max<std::size_t>(r.candidates, 1)),
                r.narrow_ns * double(r.bodies) / double(std::max<std::size_t>(r.contacts, 1)), r.total_ns,
                r.unguarded_ns, r.total_ns / r.unguarded_ns);
    std::printf("  %s: clip per candidate pair %.1f ns full, %.1f ns warm (frozen state: all reused) = %.2fx; in the run "
                "%.1f %% of the clips were warm, and step() - the other stages = %.1f ns per contact for the narrow phase\n",
                label(r).c_str(), r.clip_cold_ns, r.clip_warm_ns, r.clip_cold_ns / r.clip_warm_ns, 100 * r.warm_fraction,
                (r.total_ns - (r.stages_ns() - r.narrow_ns)) * double(r.bodies) / double(std::max<std::size_t>(r.contacts, 1)));
    if (lab)
      std::printf("  %s: the contour is %.1f %% of a step (%zu recomputations per %d calls); relax()'s checks %.2f %%\n",
                  label(r).c_str(), 100 * r.contour_ns / r.total_ns, r.contour_recomputations,
                  std::max(10, int(2e6 / double(r.bodies)) / 10 * 10), 100 * r.checks_ns / r.total_ns);
  }
}

void print_throughput(char const* title, std::vector<result> const& results) {
  std::printf("\n%s\n", title);
  std::printf("%-9s %7s %6s %9s %9s %8s %13s %12s %10s\n", "sample", "N", "timed", "contacts", "contact/N", "cand/N",
              "ns/part-step", "part-steps/s", "us/step");
  for (auto const& r : results)
    std::printf("%-9s %7zu %6zu %9zu %9.2f %8.2f %13.1f %12.3g %10.1f\n", label(r).c_str(), r.bodies, r.steps,
                r.contacts, double(r.contacts) / double(r.bodies), double(r.candidates) / double(r.bodies), r.total_ns,
                1e9 / r.total_ns, r.total_ns * double(r.bodies) * 1e-3);
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false, lab_only = false, ordering = false;
  for (int k = 1; k < argc; ++k) {
    if (std::strcmp(argv[k], "--quick") == 0) quick = true;
    else if (std::strcmp(argv[k], "--lab-only") == 0) lab_only = true;
    else if (std::strcmp(argv[k], "--ordering") == 0) ordering = true;
    else {
      std::fprintf(stderr, "usage: %s [--quick] [--lab-only] [--ordering]\n", argv[0]);
      return 2;
    }
  }
  if (ordering) {
    measure_ordering(quick ? 63 : 200, quick ? 50 : 100, quick ? 2 : 3);
    return 0;
  }
  std::size_t const steps = quick ? 50 : 200;
  std::vector<result> lab_cold;
  std::vector<result> lab{measure_lab(20, quick ? 100 : 500, quick ? 1 : 5, lab_cold)};
  std::fprintf(stderr, "measured the 20 x 20 laboratory\n");
  print_throughput("protocol::lab_simulation<double> (paper's law, stress contour, velocity Verlet), 20x20 at "
                   "p = 160 kPa, dt = 0.02 t_s, one thread", lab);
  print_breakdown("lab_simulation", lab, "verlet", true);
  print_breakdown("the same without the narrow phase's warm start (baseline)", lab_cold, "verlet", true);
  std::printf("  warm start: %.1f %% of the clips reused cached features; a lab step costs %.1f us with it, %.1f us "
              "without: %.3fx\n",
              100 * lab[0].warm_fraction, lab[0].total_ns * 0.4, lab_cold[0].total_ns * 0.4,
              lab_cold[0].total_ns / lab[0].total_ns);
  std::printf("  target: <= 120 us per lab step: %.1f us (%s); contour <= 10 %%: %.1f %% (%s)\n",
              lab[0].total_ns * 400 * 1e-3, lab[0].total_ns * 400 * 1e-3 <= 120 ? "met" : "NOT met",
              100 * lab[0].contour_ns / lab[0].total_ns, lab[0].contour_ns <= 0.1 * lab[0].total_ns ? "met" : "NOT met");
  if (lab_only) return 0;

  std::vector<int> const sizes = {20, 63, 200};
  std::vector<result> gear, verlet;
  for (int n : sizes) {
    std::size_t const bodies = std::size_t(n) * std::size_t(n);
    int const repeats = quick ? 1 : std::max(3, int(2e5 / double(bodies)));
    gear.push_back(measure<sim_t>(n, steps, repeats));
    verlet.push_back(measure<verlet_sim_t>(n, steps, repeats));
    std::fprintf(stderr, "measured %d x %d\n", n, n);
  }
  print_throughput("simulation<paper_law, gear5>, dense Voronoi packing shrunk by 0.5 %, dt = 0.002 t_s, one thread",
                   gear);
  print_throughput("simulation<paper_law, velocity_verlet>, the same packings and dt", verlet);
  print_breakdown("gear5", gear, "gear5", false);
  print_breakdown("velocity_verlet", verlet, "verlet", false);
  for (auto const* set : {&gear, &verlet}) {
    auto const& results = *set;
    std::printf("\n%s: cost per particle-step relative to N = %zu:", set == &gear ? "gear5" : "velocity_verlet",
                results.front().bodies);
    for (auto const& r : results) std::printf("  N = %zu: %.2f", r.bodies, r.total_ns / results.front().total_ns);
    double const rate400 = 1e9 / results.front().total_ns;
    double const ratio = results.back().total_ns / results.front().total_ns;
    std::printf("\n  targets: >= 5e6 particle-steps/s at N = 400: %.3g (%s); cost ratio N = 40000 / 400 <= 1.3: "
                "%.2f (%s)\n",
                rate400, rate400 >= 5e6 ? "met" : "NOT met", ratio, ratio <= 1.3 ? "met" : "NOT met");
  }
  return 0;
}
