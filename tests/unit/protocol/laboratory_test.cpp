// SPDX-License-Identifier: MIT
// The checks of issue 4 §4 on a prepared 10×10 sample at p = 160 kPa (quick protocol, α4 = 100): the relaxed
// boundary stress is diag(p, p) to 1e-6, the interior contact stress agrees within 2 %; the probe strain is
// homogeneous of degree 1 in |dσ|; Bardet's elastic strain agrees with Calvetti's no-slip strain.
// One test case on purpose: the preparation (~6·10⁴ steps) is shared by all checks.
#include <cmath>
#include <cstdio>
#include <vector>

#include "catch.hpp"
#include "polygrain/analysis/boundary_stress.hpp"
#include "polygrain/analysis/contact_stress.hpp"
#include "polygrain/geometry/voronoi_tessellation.hpp"
#include "polygrain/protocol/lab_simulation.hpp"
#include "polygrain/protocol/prepare_state.hpp"
#include "polygrain/protocol/probe.hpp"

namespace protocol = polygrain::protocol;

TEST_CASE("laboratory: the checks of a relaxed, isotropically compressed 10x10 sample", "[protocol][laboratory]") {
  protocol::protocol_parameters<double> prm;
  prm.alpha4 = 100;
  prm.relaxation.max_time = 2000;
  double const p = 160e3;
  auto const smp = polygrain::geometry::build_sample(polygrain::geometry::voronoi_tessellation<double>(10, 10, 1e-3, 1));
  auto sim = protocol::make_lab_simulation(smp, prm);
  auto const report = protocol::prepare_state(sim, p, 0.0, prm);
  REQUIRE(report.relaxation.converged);
  CHECK(report.all_relaxed);
  CHECK(report.stages == 10);

  // Boundary stress, damping included: diag(p, p) to 1e-6 relative.
  auto const& load = sim.boundary().load();
  auto const sigma = polygrain::analysis::boundary_stress(load.points, load.forces, load.area);
  CHECK(std::abs(sigma(0, 0) / p - 1) < 1e-6);
  CHECK(std::abs(sigma(1, 1) / p - 1) < 1e-6);
  CHECK(std::abs(sigma(0, 1)) / p < 1e-6);

  // Contact stress over the interior polygons (those owning no contour segment), over their area.
  auto const& on_contour = sim.boundary().on_contour();
  double interior_area = 0;
  for (std::size_t i = 0; i < sim.size(); ++i)
    if (!on_contour[i]) interior_area += sim.shape_of(i).area();
  std::vector<bool> interior(sim.size());
  for (std::size_t i = 0; i < sim.size(); ++i) interior[i] = !on_contour[i];
  auto const contact = polygrain::analysis::contact_stress(sim.contacts(), interior, interior_area);
  std::printf("laboratory: boundary stress (%.9g, %.9g, %.3g) kPa, interior contact stress (%.6g, %.6g, %.3g) kPa\n",
              sigma(0, 0) / 1e3, sigma(1, 1) / 1e3, sigma(0, 1) / 1e3, contact(0, 0) / 1e3, contact(1, 1) / 1e3,
              contact(0, 1) / 1e3);
  // The mean stress within 2 %; each component within 5 %: 61 interior polygons are a small average (over seeds
  // 1–6 the components scatter by −4.4 … +3.2 %, at 20×20 by 1 %; docs/protocol.md).
  CHECK(std::abs((contact(0, 0) + contact(1, 1)) / (2 * p) - 1) < 0.02);
  CHECK(std::abs(contact(0, 0) / p - 1) < 0.05);
  CHECK(std::abs(contact(1, 1) / p - 1) < 0.05);
  CHECK(std::abs(contact(0, 1)) / p < 0.02);

  // Homogeneity at q = 0: halving |dσ| halves dε within 5 % (isotropic compression and pure shear).
  protocol::reference_stress<double> const ref{p, p};
  for (double theta : {0.0, 90.0}) {
    auto const full = protocol::bardet_probe(sim, ref, theta, 1e3, prm);
    auto const half = protocol::bardet_probe(sim, ref, theta, 0.5e3, prm);
    REQUIRE(full.converged());
    REQUIRE(half.converged());
    double const ratio = half.total.magnitude() / full.total.magnitude();
    std::printf("laboratory: theta %g: |de| %.6g at 1 kPa, %.6g at 0.5 kPa, ratio %.4f\n", theta,
                full.total.magnitude(), half.total.magnitude(), ratio);
    CHECK(std::abs(ratio - 0.5) < 0.025);

    // Reversal plasticity: Bardet's dε^e against Calvetti's dε^ns.
    if (theta == 90.0) {
      auto const ns = protocol::calvetti_probe(sim, ref, theta, 1e3, prm);
      REQUIRE(ns.converged());
      double const de = full.elastic.de - ns.elastic.de, dg = full.elastic.dgamma - ns.elastic.dgamma;
      double const rel = std::hypot(de, dg) / ns.elastic.magnitude();
      std::printf("laboratory: |de_e(Bardet) - de_ns(Calvetti)| / |de_ns| = %.4f at theta 90\n", rel);
      CHECK(rel < 0.03);
    }
  }
}
