// SPDX-License-Identifier: MIT
// Probes as pure functions: a probe on a clone equals the same probe on a state restored from a checkpoint
// (bitwise), run_probes gives the same bits for 1 and 2 threads, and bad parameters are rejected.
#include <cmath>
#include <cstring>
#include <sstream>
#include <vector>

#include "catch.hpp"
#include "polygrain/core/error.hpp"
#include "polygrain/geometry/voronoi_tessellation.hpp"
#include "polygrain/protocol/lab_simulation.hpp"
#include "polygrain/protocol/prepare_state.hpp"
#include "polygrain/protocol/probe_set.hpp"

namespace protocol = polygrain::protocol;
using params_t = protocol::protocol_parameters<double>;

namespace {

// A 4×4 sample and a very short protocol (α4 = 10, relaxation capped at 60 t_s): a test of determinism and
// plumbing, not of physics (tests/unit/protocol/laboratory_test.cpp does that on 10×10).
params_t tiny_params() {
  params_t p;
  p.alpha4 = 10;
  p.stage_fraction = 0.5;
  p.relaxation.window = 10;
  p.relaxation.max_time = 60;
  return p;
}

auto tiny_reference(params_t const& prm) {
  auto const smp = polygrain::geometry::build_sample(polygrain::geometry::voronoi_tessellation<double>(4, 4, 1e-3, 5));
  auto sim = protocol::make_lab_simulation(smp, prm);
  protocol::prepare_state(sim, 160e3, 32e3, prm);
  return sim;
}

bool same_bits(protocol::probe_result<double> const& a, protocol::probe_result<double> const& b) {
  return std::memcmp(a.loaded.data(), b.loaded.data(), sizeof(double) * 4) == 0 &&
         std::memcmp(a.unloaded.data(), b.unloaded.data(), sizeof(double) * 4) == 0 && a.steps == b.steps;
}

}  // namespace

TEST_CASE("probe: a probe on a clone and on the restored checkpoint give the same bits", "[protocol]") {
  auto const prm = tiny_params();
  auto const reference = tiny_reference(prm);
  protocol::reference_stress<double> const ref{192e3, 128e3};
  std::stringstream checkpoint;
  reference.save(checkpoint);
  // A fresh simulation of the same sample, then the reference state loaded into it.
  auto const smp = polygrain::geometry::build_sample(polygrain::geometry::voronoi_tessellation<double>(4, 4, 1e-3, 5));
  auto restored = protocol::make_lab_simulation(smp, prm);
  restored.load(checkpoint);
  auto const a = protocol::bardet_probe(reference, ref, 60.0, 1e3, prm);
  auto const b = protocol::bardet_probe(restored, ref, 60.0, 1e3, prm);
  CHECK(same_bits(a, b));
  CHECK(a.total.magnitude() > 0);
  auto const c = protocol::calvetti_probe(reference, ref, 60.0, 1e3, prm);
  auto const d = protocol::calvetti_probe(restored, ref, 60.0, 1e3, prm);
  CHECK(same_bits(c, d));
  CHECK(c.kind == protocol::probe_kind::calvetti);
  // The reference itself is untouched by its probes (they run on copies).
  std::stringstream again;
  reference.save(again);
  CHECK(again.str() == checkpoint.str());
}

TEST_CASE("probe: the interior gauge's strains and the contour's topology changes are recorded", "[protocol]") {
  auto const prm = tiny_params();
  auto const reference = tiny_reference(prm);
  protocol::reference_stress<double> const ref{192e3, 128e3};
  auto const a = protocol::bardet_probe(reference, ref, 60.0, 1e3, prm);
  // A 4×4 sample has interior polygons: their gauge reads a finite strain of the same order as the contour's.
  REQUIRE(polygrain::analysis::strain_gauge<double>::interior_of(reference).valid());
  CHECK(std::isfinite(a.interior_total.de));
  CHECK(std::isfinite(a.interior_plastic.dgamma));
  CHECK(a.interior_total.magnitude() > 0.1 * a.total.magnitude());
  CHECK(a.interior_total.magnitude() < 10 * a.total.magnitude());
  CHECK(a.contour_changes != protocol::probe_result<double>::unknown_count);
  auto const b = protocol::bardet_probe(reference, ref, 60.0, 1e3, prm);
  CHECK(std::memcmp(&a.interior_plastic, &b.interior_plastic, sizeof a.interior_plastic) == 0);
  CHECK(a.contour_changes == b.contour_changes);
  auto const c = protocol::calvetti_probe(reference, ref, 60.0, 1e3, prm);
  CHECK(std::isfinite(c.interior_total.de));
  CHECK(c.interior_plastic.magnitude() == 0);
}

TEST_CASE("probe: run_probes gives the same bits with 1 and 2 threads, in direction order", "[protocol]") {
  auto const prm = tiny_params();
  auto const reference = tiny_reference(prm);
  protocol::reference_stress<double> const ref{192e3, 128e3};
  auto const thetas = protocol::probe_directions<double>(4, 22.5);
  CHECK(thetas[1] == 112.5);
  auto const one = protocol::run_probes(reference, ref, thetas, 1e3, prm, protocol::probe_kind::bardet, 1);
  auto const two = protocol::run_probes(reference, ref, thetas, 1e3, prm, protocol::probe_kind::bardet, 2);
  REQUIRE(one.size() == 4);
  for (std::size_t k = 0; k < 4; ++k) {
    CHECK(one[k].theta == thetas[k]);
    CHECK(same_bits(one[k], two[k]));
  }
}

TEST_CASE("probe: bad protocol parameters are rejected with the value", "[protocol]") {
  using Catch::Matchers::Contains;
  params_t p;
  p.dt = -1;
  CHECK_THROWS_WITH(p.validate(), Contains("dt") && Contains("-1"));
  p = params_t{};
  p.stage_fraction = 2;
  CHECK_THROWS_AS(p.validate(), polygrain::invalid_argument);
  p = params_t{};
  auto const smp = polygrain::geometry::build_sample(polygrain::geometry::voronoi_tessellation<double>(3, 3, 1e-3, 1));
  auto sim = protocol::make_lab_simulation(smp, p);
  CHECK_THROWS_WITH(protocol::prepare_state(sim, 160e3, 200e3, p), Contains("|q| <= p"));
  CHECK_THROWS_AS(protocol::prepare_state(sim, -1.0, 0.0, p), polygrain::invalid_argument);
}
