// SPDX-License-Identifier: MIT
// The time-step advisor against measured stability limits (docs/integrators.md, "The time-step advisor").
// For each packing and integrator: the advisor's dt_critical from the contact network and from bounding
// radii, and the largest stable dt found by bisection, where a run is unstable if the blow-up guard (default
// thresholds) or the non-finite check stops it within T = 40 t_s. Prints one row per case and the margins
// (measured / advised, > 1 means the advice is on the safe side). ~6 min on one core.
//
//   polygrain_bench_time_step_margins [--quick]     --quick: 10×10 packings only, 4 bisection steps
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "support/busy_packing.hpp"
#include "polygrain/engine/simulation.hpp"
#include "polygrain/integrate/gear.hpp"
#include "polygrain/integrate/symplectic_euler.hpp"
#include "polygrain/integrate/velocity_verlet.hpp"

namespace engine = polygrain::engine;
namespace integrate = polygrain::integrate;

namespace {

struct packing {
  std::uint64_t seed;
  int n;
  double shrink;
};

template <class I>
bool stable(packing const& p, double dt, double t_end) {
  engine::simulation<polygrain::contact::paper_law<double>, I> sim(
      polygrain_test::busy_packing<double>(p.seed, p.n, p.shrink), polygrain_test::unit_paper_law<double>());
  auto const steps = std::size_t(std::ceil(t_end / dt));
  try {
    sim.run(dt, steps);
  } catch (polygrain::numerical_error const&) {
    return false;
  }
  return true;
}

template <class I>
void measure(char const* name, packing const& p, int bisections, double& worst, double& best) {
  engine::simulation<polygrain::contact::paper_law<double>, I> sim(
      polygrain_test::busy_packing<double>(p.seed, p.n, p.shrink), polygrain_test::unit_paper_law<double>());
  auto const rates = engine::rates_of(sim.law());
  auto const advice = sim.advise_time_step(rates);
  double const network = advice.dt_critical, recommended = advice.dt_recommended;
  std::vector<double> r(sim.size());
  for (std::size_t i = 0; i < sim.size(); ++i) r[i] = sim.shape_of(i).radius();
  double const bounding = engine::advise_time_step<I>(sim.bodies(), r, rates).dt_critical;
  double const t_end = 40;
  double lo = network, hi = network;
  if (!stable<I>(p, lo, t_end)) {
    while (lo > network / 64 && !stable<I>(p, lo, t_end)) lo /= 2;
    hi = 2 * lo;
  } else {
    while (stable<I>(p, hi, t_end) && hi < 64 * network) hi *= 2;
    lo = hi / 2;
  }
  for (int k = 0; k < bisections; ++k) {
    double const mid = std::sqrt(lo * hi);
    (stable<I>(p, mid, t_end) ? lo : hi) = mid;
  }
  double const margin = lo / network;
  worst = std::min(worst, margin);
  best = std::max(best, margin);
  std::printf("| %-22s | %2dx%-2d seed %llu shrink %.3f | %.3g | %.3g | %.3g | %.3g–%.3g | %.2f | %.2f | %.2f |\n", name,
              p.n, p.n, (unsigned long long)p.seed, p.shrink, network, recommended, bounding, lo, hi, margin,
              lo / recommended, lo / bounding);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  bool const quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  std::vector<packing> packings = {{1, 10, 0.995}, {2, 10, 0.995}, {3, 10, 0.995}, {4, 10, 0.995}, {5, 10, 0.995},
                                   {6, 10, 0.98}};
  if (!quick) packings.push_back({7, 20, 0.995});
  int const bisections = quick ? 4 : 6;
  std::printf("| integrator | packing | dt_critical (network) | dt_recommended | dt_critical (radii) | measured limit | "
              "limit / network | limit / recommended | limit / radii |\n|---|---|---|---|---|---|---|---|---|\n");
  double worst[3] = {1e300, 1e300, 1e300}, best[3] = {0, 0, 0};
  for (auto const& p : packings) {
    measure<integrate::gear5<double>>("gear5", p, bisections, worst[0], best[0]);
    measure<integrate::velocity_verlet<double, integrate::force_dependence::positions_and_velocities>>(
        "velocity_verlet (p&v)", p, bisections, worst[1], best[1]);
    measure<integrate::symplectic_euler<double>>("symplectic_euler", p, bisections, worst[2], best[2]);
  }
  char const* names[3] = {"gear5", "velocity_verlet (p&v)", "symplectic_euler"};
  for (int k = 0; k < 3; ++k)
    std::printf("%s: measured/advised (network) from %.2f to %.2f over %zu packings\n", names[k], worst[k], best[k],
                packings.size());
}
