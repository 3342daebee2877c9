// SPDX-License-Identifier: MIT
// The engine's narrow-phase warm start (geometry/clip_features.hpp, docs/geometry.md "Warm start"): every contact of
// a moving, compressed packing, over more than 10⁶ contact-steps, has the area, centroid, contact length and crossing
// count of the full clip of its world vertices, bit for bit; and a whole run with the warm start is bitwise the run
// without it (same state hash), in a free packing and inside the stress contour.
#include <cstdint>
#include <cstring>
#include <optional>

#include "catch.hpp"
#include "support/busy_packing.hpp"
#include "support/cold_clipper.hpp"
#include "polygrain/boundary/stress_contour.hpp"
#include "polygrain/contact/paper_law.hpp"
#include "polygrain/engine/simulation.hpp"
#include "polygrain/engine/state_hash.hpp"
#include "polygrain/geometry/convex_clipper.hpp"
#include "polygrain/integrate/velocity_verlet.hpp"

using namespace polygrain;
using polygrain_test::busy_packing;
using polygrain_test::unit_paper_law;

namespace {

using polygrain_test::cold_clipper;

template <class Overlap, class Boundary = boundary::none>
using verlet_sim = engine::simulation<contact::paper_law<double>, integrate::velocity_verlet<double>, Boundary,
                                      broadphase::cell_list<double>, double, Overlap>;

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace

TEST_CASE("warm start: 10^6 engine contacts equal their full clip bit for bit", "[engine][warm]") {
  // Shrunk by 1 % with random velocities: contacts form, slide and break, so features are recorded, reused and
  // refused throughout.
  verlet_sim<geometry::convex_clipper> sim(busy_packing<double>(7, 10, 0.99, 0.1), unit_paper_law<double>());
  geometry::convex_clipper const full{};
  std::size_t compared = 0, steps = 0;
  while (compared < 1'000'000) {
    sim.step(0.01);
    ++steps;
    for (auto const& c : sim.contacts()) {
      std::uint32_t const i = contact::first_of(c.key), j = contact::second_of(c.key);
      auto const wi = sim.world_vertices(i), wj = sim.world_vertices(j);
      auto const ov = full(wi.data, wi.count, wj.data, wj.count);
      REQUIRE(ov);
      bool const same = same_bits(ov->area, c.geometry.area) && same_bits(ov->centroid.x(), c.geometry.point.x()) &&
                        same_bits(ov->centroid.y(), c.geometry.point.y()) &&
                        same_bits(ov->contact_length(), c.geometry.length) && ov->crossing_count() == c.crossings;
      if (!same) FAIL("step " << steps << ", contact " << i << "-" << j << ": area " << c.geometry.area << " vs "
                              << ov->area);
      ++compared;
    }
  }
  INFO(steps << " steps, " << sim.clip_count() << " clips, " << sim.warm_clip_count() << " warm");
  CHECK(sim.warm_clip_count() > sim.clip_count() / 2);  // the warm path is the common case (measured: 0.62)
}

TEST_CASE("warm start: a run with it is bitwise the run without it", "[engine][warm]") {
  SECTION("free packing") {
    auto const scene = busy_packing<double>(3, 10, 0.99, 0.1);
    verlet_sim<geometry::convex_clipper> warm(scene, unit_paper_law<double>());
    verlet_sim<cold_clipper> cold(scene, unit_paper_law<double>());
    warm.run(0.01, 3000);
    cold.run(0.01, 3000);
    CHECK(cold.warm_clip_count() == 0);
    CHECK(warm.warm_clip_count() > warm.clip_count() / 2);
    CHECK(engine::state_hash(warm.bodies()) == engine::state_hash(cold.bodies()));
  }
  SECTION("inside the stress contour, under load") {
    auto const scene = busy_packing<double>(5, 8, 1.0, 0.0);
    boundary::stress_contour_options<double> o;
    o.gamma_b = 1;
    boundary::stress_contour<double> contour(o);
    contour.set_stress(2e-3, 1e-3);
    verlet_sim<geometry::convex_clipper, boundary::stress_contour<double>> warm(scene, unit_paper_law<double>(), {},
                                                                               contour);
    verlet_sim<cold_clipper, boundary::stress_contour<double>> cold(scene, unit_paper_law<double>(), {}, contour);
    warm.run(0.02, 4000);
    cold.run(0.02, 4000);
    CHECK(warm.warm_clip_count() > warm.clip_count() / 2);
    CHECK(engine::state_hash(warm.bodies()) == engine::state_hash(cold.bodies()));
    CHECK(warm.contacts().size() > 100);
  }
}
