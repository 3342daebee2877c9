// SPDX-License-Identifier: MIT
// Harness of the docs code blocks marked `<!-- doc-test: paper_packing -->`: the block is the body of run(),
// which receives what such a block names: `sim`, a settling 5 × 5 Voronoi packing under gravity with the
// paper's law in reduced units (kn = 1, t_s = 1; tests/support/busy_packing.hpp), the gear5 integrator, and
// `dt`, the advisor's recommended step; `namespace engine` is polygrain::engine.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <vector>

#include <polygrain/polygrain.hpp>

#include "support/busy_packing.hpp"

namespace engine = polygrain::engine;
using paper_simulation = polygrain::simulation<polygrain::contact::paper_law<double>, polygrain::integrate::gear5<double>>;

void run(paper_simulation& sim, double const dt) {
// [snippet]
}

int main() {
  paper_simulation sim(polygrain_test::busy_packing<double>(3, 5), polygrain_test::unit_paper_law<double>());
  polygrain::vec2<double> const g(0, -1e-3);
  sim.set_gravity(g);
  double const dt = sim.advise_time_step(polygrain::engine::rates_of(sim.law())).dt_recommended;
  run(sim, dt);
  return 0;
}
