// SPDX-License-Identifier: MIT
// Whole-engine throughput: particle-steps per second of simulation<paper_law, gear5> on dense Voronoi packings
// (20×20, 63×63, 200×200) under slight compression, with a per-stage breakdown timed through the public API in
// the same process, and the cost ratio between sizes. Plain std::chrono loop; prints tables.  [--quick]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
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
  std::size_t bodies = 0, steps = 0, contacts = 0, candidates = 0, rebuilds = 0;
  double total_ns = 0;  ///< per particle-step, whole step()
  double unguarded_ns = 0;  ///< the same with the blow-up guard switched off
  // Per particle-step, each stage timed on its own on the state reached by the run.
  double world_ns = 0, broad_filter_ns = 0, broad_rebuild_ns = 0, narrow_ns = 0, law_ns = 0, table_ns = 0,
         integrator_ns = 0;
  double broad_amortised_ns() const {
    return broad_filter_ns + broad_rebuild_ns * double(rebuilds) / double(std::max<std::size_t>(steps, 1));
  }
  double stages_ns() const { return world_ns + broad_amortised_ns() + narrow_ns + law_ns + table_ns + integrator_ns; }
};

result measure(int n, std::size_t steps, int repeats) {
  result res;
  res.n = n;
  // 200 steps from a fixed state at dt = 0.002 t_s (below the measured limits of such packings, 0.0025–0.0034:
  // docs/integrators.md); the cost per step does not depend on dt.
  double const dt = 0.002;
  sim_t start(compressed_packing(n, 1), unit_paper_law());
  start.run(dt, 5);  // warm-up: initialisation, first broad-phase build
  // Every repeat restarts from the same compressed state: a free packing relaxes, and a longer run would
  // measure a looser packing with fewer contacts. The guard's cost: the same run with the blow-up guard
  // switched off, interleaved repeat by repeat.
  sim_t sim = start;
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
    sim_t unguarded = start;
    unguarded.set_blow_up_guard(off);
    auto const t1 = std::chrono::steady_clock::now();
    unguarded.run(dt, steps);
    best_off = std::min(best_off, seconds_since(t1));
  }
  res.steps = steps * std::size_t(repeats);
  res.total_ns = best * 1e9 / (double(steps) * double(res.bodies));
  res.unguarded_ns = best_off * 1e9 / (double(steps) * double(res.bodies));
  res.contacts = sim.contacts().size();

  // ---- the stages, on a copy of the run's state
  double const per = 1.0 / double(res.bodies);
  int const reps = std::max(3, int(2e6 / double(res.bodies)));  // ~2·10⁶ particle-stages per timing
  int const stage_repeats = std::min(repeats, 5);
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

  contact::contact_table<law_t::history_type> table = sim.contact_table();
  res.table_ns = per * best_ns(stage_repeats, reps, [&] { table.update(keys); });

  // The law on every contact, with the kinematics and the force/torque accumulation around it.
  law_t const law = sim.law();
  std::vector<law_t::history_type> histories(records.size());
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
  integrator_t const integ = sim.integrator();
  res.integrator_ns = per * best_ns(stage_repeats, reps, [&] {
    integ.predict(bodies, aux, dt);
    integ.correct(bodies, aux, dt);
  });
  volatile double sink = bodies.x[0].x() + double(table.size()) + world[0].x();
  (void)sink;
  return res;
}

}  // namespace

int main(int argc, char** argv) {
  bool const quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  std::vector<int> const sizes = {20, 63, 200};
  std::vector<result> results;
  for (int n : sizes) {
    std::size_t const bodies = std::size_t(n) * std::size_t(n);
    // 200 steps (0.4 t_s: the packing stays compressed), best of several repeats (more for the small samples).
    std::size_t const steps = quick ? 50 : 200;
    int const repeats = quick ? 1 : std::max(3, int(2e5 / double(bodies)));
    results.push_back(measure(n, steps, repeats));
    std::fprintf(stderr, "measured %d x %d\n", n, n);
  }
  std::printf("simulation<paper_law, gear5>, dense Voronoi packing shrunk by 0.5 %%, dt = 0.002 t_s, one thread\n\n");
  std::printf("%-9s %7s %6s %9s %9s %8s %13s %12s\n", "sample", "N", "timed", "contacts", "contact/N", "cand/N",
              "ns/part-step", "part-steps/s");
  for (auto const& r : results)
    std::printf("%-9s %7zu %6zu %9zu %9.2f %8.2f %13.1f %12.3g\n",
                (std::to_string(r.n) + "x" + std::to_string(r.n)).c_str(), r.bodies, r.steps,
                r.contacts, double(r.contacts) / double(r.bodies), double(r.candidates) / double(r.bodies),
                r.total_ns, 1e9 / r.total_ns);
  std::printf("\nper-stage breakdown, ns per particle-step (each stage timed alone on the final state)\n");
  std::printf("%-9s %8s %10s %12s %9s %8s %8s %9s %9s %9s\n", "sample", "world", "broad", "(rebuild)", "narrow", "law",
              "table", "gear5", "sum", "step()");
  for (auto const& r : results)
    std::printf("%-9s %8.1f %10.1f %12.1f %9.1f %8.1f %8.1f %9.1f %9.1f %9.1f\n",
                (std::to_string(r.n) + "x" + std::to_string(r.n)).c_str(), r.world_ns, r.broad_amortised_ns(),
                r.broad_rebuild_ns, r.narrow_ns, r.law_ns, r.table_ns, r.integrator_ns, r.stages_ns(), r.total_ns);
  std::printf("  broad = filter of the Verlet list + rebuild cost x (%s); law includes kinematics and "
              "force/torque accumulation;\n  table = contact_table::update (history matching); step() - sum = "
              "bookkeeping (records, check_finite)\n",
              "rebuilds per step");
  for (auto const& r : results)
    std::printf("  %dx%d: %zu broad-phase rebuilds in %zu timed steps; narrow phase %.1f ns per candidate pair\n", r.n,
                r.n, r.rebuilds, r.steps, r.narrow_ns * double(r.bodies) / double(std::max<std::size_t>(r.candidates, 1)));
  std::printf("\nthe blow-up guard: step() with it / without it (same process, interleaved repeats)\n");
  for (auto const& r : results)
    std::printf("  %dx%d: %.1f / %.1f ns per particle-step = %.4f\n", r.n, r.n, r.total_ns, r.unguarded_ns,
                r.total_ns / r.unguarded_ns);
  std::printf("\ncost per particle-step relative to N = %zu:\n", results.front().bodies);
  for (auto const& r : results)
    std::printf("  N = %6zu: %.2f\n", r.bodies, r.total_ns / results.front().total_ns);
  double const rate400 = 1e9 / results.front().total_ns;
  double const ratio = results.back().total_ns / results.front().total_ns;
  std::printf("\ntargets: >= 5e6 particle-steps/s at N = 400: %.3g (%s); cost ratio N = 40000 / 400 <= 1.5: %.2f (%s)\n",
              rate400, rate400 >= 5e6 ? "met" : "NOT met", ratio, ratio <= 1.5 ? "met" : "NOT met");
  return 0;
}
