// SPDX-License-Identifier: MIT
// The cost of the paper's probes, the unit of every campaign: one Bardet probe (load–unload, |dσ| = 1 kPa) on a
// 20×20 laboratory at p = 160 kPa, q/p = 0.4, for loading times α4 = 25 and 100 (the quick presets' range); its step
// count split into ramps and relaxations, so that the cost at α4 = 10⁴ follows (the ramps scale with α4, the
// relaxations do not); the cost of relax()'s criteria within a relaxation; and the thread speed-up of a sweep of
// probes on 1 and 2 threads (run_probes: each probe on its own clone). Plain std::chrono; prints a table.  [--quick]
#include <chrono>
#include <cstdio>
#include <cstring>
#include <thread>
#include <vector>

#include "polygrain/analysis/strain_gauge.hpp"
#include "polygrain/geometry/sample.hpp"
#include "polygrain/geometry/voronoi_tessellation.hpp"
#include "polygrain/protocol/lab_simulation.hpp"
#include "polygrain/protocol/prepare_state.hpp"
#include "polygrain/protocol/probe.hpp"
#include "polygrain/protocol/probe_set.hpp"
#include "polygrain/protocol/relax.hpp"

namespace {

namespace protocol = polygrain::protocol;
namespace geometry = polygrain::geometry;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  bool const quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  int const n = quick ? 10 : 20;
  double const p = 160e3, q = 0.4 * p, magnitude = 1e3;
  protocol::protocol_parameters<double> prm;  // the library's defaults: dt = 0.02 t_s, relaxation windows of 20 t_s
  prm.alpha4 = 25;
  prm.relaxation.max_time = 2000;
  auto const smp = geometry::build_sample(geometry::voronoi_tessellation<double>(n, n, prm.material.ell, 1));
  auto lab = protocol::make_lab_simulation(smp, prm);
  auto t0 = std::chrono::steady_clock::now();
  auto const prep = protocol::prepare_state(lab, p, q, prm);
  std::fprintf(stderr, "prepared %dx%d at q/p = 0.4: %llu steps in %.1f s (relaxed: %s)\n", n, n,
               static_cast<unsigned long long>(prep.steps), seconds_since(t0), prep.all_relaxed ? "yes" : "no");
  protocol::reference_stress<double> const ref = protocol::principal_stress<double>::from_pq(p, q);

  std::printf("Bardet probe, %dx%d laboratory, p = 160 kPa, q/p = 0.4, |dsigma| = 1 kPa, theta = 45 deg, one thread\n\n",
              n, n);
  std::printf("%8s %10s %12s %12s %10s %12s\n", "alpha4", "steps", "ramp steps", "relax steps", "seconds", "us/step");
  double per_step = 0;
  std::uint64_t relax_steps = 0;
  for (double alpha4 : {25.0, 100.0}) {
    auto prm_a = prm;
    prm_a.alpha4 = alpha4;
    t0 = std::chrono::steady_clock::now();
    auto const r = protocol::bardet_probe(lab, ref, 45.0, magnitude, prm_a);
    double const s = seconds_since(t0);
    std::uint64_t const ramps = 2 * std::uint64_t(std::llround(prm_a.loading_time() / prm_a.time_step()));
    relax_steps = r.steps - ramps;
    per_step = s / double(r.steps);
    std::printf("%8g %10llu %12llu %12llu %10.2f %12.1f\n", alpha4, static_cast<unsigned long long>(r.steps),
                static_cast<unsigned long long>(ramps), static_cast<unsigned long long>(relax_steps), s,
                1e6 * per_step);
  }
  double const ramps_paper = 2 * 1e4 / prm.dt;  // two ramps of 10⁴ t_s at dt = 0.02 t_s
  std::printf("  at alpha4 = 1e4 (the paper's): 2 ramps of %.0f steps + ~%llu relaxation steps = %.3g steps, about %.1f "
              "min per probe at the step cost above\n",
              ramps_paper / 2, static_cast<unsigned long long>(relax_steps), ramps_paper + double(relax_steps),
              (ramps_paper + double(relax_steps)) * per_step / 60);

  // relax()'s criteria: measured once per window (20 t_s = 1000 steps), against the steps of that window.
  {
    auto sim = lab;
    int const reps = 200;
    auto gauge = polygrain::analysis::strain_gauge<double>::of(sim);
    double acc = 0;
    t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < reps; ++k) {
      auto const d = gauge.strain(sim);
      acc += d(0, 0) + protocol::unbalanced_force_ratio(sim) + protocol::kinetic_energy_ratio(sim) +
             protocol::overlap_resolution(sim).ratio;
      gauge = polygrain::analysis::strain_gauge<double>::of(sim);
    }
    double const check = seconds_since(t0) / reps;
    double const window = prm.relaxation.window / prm.dt;
    std::printf("  relax()'s criteria: %.1f us per check, once per %.0f steps: %.4f %% of a relaxation (%.1f)\n",
                1e6 * check, window, 100 * check / (window * per_step), acc > 0 ? 1.0 : 0.0);
  }

  // A sweep: 8 directions, Bardet, on 1 and on 2 threads (results are bitwise the same; checked).
  auto const thetas = protocol::probe_directions<double>(quick ? 4 : 8);
  double time1 = 0, time2 = 0;
  std::vector<protocol::probe_result<double>> r1, r2;
  for (unsigned threads : {1u, 2u}) {
    t0 = std::chrono::steady_clock::now();
    auto r = protocol::run_probes(lab, ref, thetas, magnitude, prm, protocol::probe_kind::bardet, threads);
    (threads == 1 ? time1 : time2) = seconds_since(t0);
    (threads == 1 ? r1 : r2) = std::move(r);
  }
  bool same = r1.size() == r2.size();
  for (std::size_t k = 0; same && k < r1.size(); ++k) same = r1[k].steps == r2[k].steps && r1[k].loaded == r2[k].loaded && r1[k].unloaded == r2[k].unloaded;
  std::printf("\nsweep of %zu Bardet probes at alpha4 = %g: %.1f s on 1 thread, %.1f s on 2 threads: speed-up %.2fx "
              "(hardware threads: %u; results identical: %s)\n",
              thetas.size(), prm.alpha4, time1, time2, time1 / time2, std::thread::hardware_concurrency(),
              same ? "yes" : "NO");
  return same ? 0 : 1;
}
