// SPDX-License-Identifier: MIT
// The stress contour at the edges of what the numbers resolve (docs/protocol.md, "Numerical resolution"): p/kn from
// 1e-7 to 1e-2 in double (the stress after relaxation is p) and in float (the right stress within the stated bound,
// or the named error), a sample 10⁶ ℓ from the origin (the same stress and strain as at the origin), and the loose
// corner polygon that used to be reported as "cracked or fallen apart" on a quiescent sample.
#include <cmath>
#include <string>
#include <vector>

#include "catch.hpp"
#include "support/busy_packing.hpp"
#include "polygrain/analysis/boundary_stress.hpp"
#include "polygrain/analysis/strain_gauge.hpp"
#include "polygrain/boundary/stress_contour.hpp"
#include "polygrain/core/error.hpp"
#include "polygrain/engine/simulation.hpp"
#include "polygrain/geometry/sample.hpp"
#include "polygrain/geometry/voronoi_tessellation.hpp"
#include "polygrain/integrate/velocity_verlet.hpp"
#include "polygrain/protocol/lab_simulation.hpp"
#include "polygrain/protocol/prepare_state.hpp"
#include "polygrain/protocol/relax.hpp"

namespace boundary = polygrain::boundary;
namespace protocol = polygrain::protocol;
using Catch::Matchers::Contains;
using polygrain::vec2;

namespace {

template <class S>
using contour_sim = polygrain::simulation<polygrain::contact::paper_law<S>, polygrain::integrate::velocity_verlet<S>,
                                          boundary::stress_contour<S>>;

// A seeded n×n Voronoi packing at rest and touching (no pre-compression, no velocities: a pressure of 1e-7 kn
// could not hold the busy packing's initial kinetic energy), shifted by `offset` ℓ along both axes; unit paper law
// (kn = 1, t_s = 1), γb = 1/t_s.
template <class S>
contour_sim<S> quiet_sample(int n, double offset = 0, S design_stress = 0, std::uint64_t seed = 1) {
  auto sc = polygrain_test::busy_packing<S>(seed, n, S(1), S(0));
  for (auto& x : sc.bodies.x) x += vec2<S>(S(offset), S(offset));
  boundary::stress_contour_options<S> o;
  o.gamma_b = 1;
  o.design_stress = design_stress;
  return contour_sim<S>(std::move(sc), polygrain_test::unit_paper_law<S>(), {}, boundary::stress_contour<S>(o));
}

// Ramps σ1 = σ3 from their current values to (s1, s3) over `ramp` t_s at Δt = 0.02 t_s.
template <class S>
void ramp_to(contour_sim<S>& sim, double s1, double s3, double ramp = 20) {
  double const a1 = double(sim.boundary().sigma1()), a3 = double(sim.boundary().sigma3());
  auto const n = long(ramp / 0.02);
  for (long k = 1; k <= n; ++k) {
    double const f = double(k) / double(n);
    sim.boundary().set_stress(S(a1 + f * (s1 - a1)), S(a3 + f * (s3 - a3)));
    sim.step(S(0.02));
  }
}

template <class S>
protocol::relaxation_result<S> hold(contour_sim<S>& sim, double max_time = 1000) {
  protocol::relaxation_criteria<S> c;
  c.window = 20;
  c.max_time = S(max_time);
  return protocol::relax(sim, S(0.02), S(1), c);
}

template <class S>
Eigen::Matrix<S, 2, 2> stress_of(contour_sim<S> const& sim) {
  auto const& l = sim.boundary().load();
  return polygrain::analysis::boundary_stress(l.points, l.forces, l.area);
}

}  // namespace

TEST_CASE("extremes: double holds p/kn from 1e-7 to 1e-2: boundary stress = p to 1e-6 after relaxation",
          "[extremes][contour]") {
  for (double const p : {1e-7, 1e-6, 1e-5, 1e-4, 1e-3, 1e-2}) {
    auto sim = quiet_sample<double>(6, 0, p);  // design_stress = p: resolvable in double, no error
    ramp_to(sim, p, p);
    auto const r = hold(sim);
    auto const sigma = stress_of(sim);
    CAPTURE(p, r.time, r.unbalanced_force, r.kinetic_energy, sigma / p, sim.boundary().stress_error());
    CHECK(r.converged);
    CHECK(std::abs(sigma(0, 0) / p - 1) < 1e-6);
    CHECK(std::abs(sigma(1, 1) / p - 1) < 1e-6);
    CHECK(std::abs(sigma(0, 1)) < 1e-6 * p);
    CHECK(r.unbalanced_force < 1e-6);  // the contacts carry the load
    CHECK(sim.boundary().stress_error() < 1e-6);
    CHECK(sim.boundary().rejected_recomputations() == 0);
  }
}

TEST_CASE("extremes: float refuses p/kn <= 1e-4 at the contour's first step, naming the reason",
          "[extremes][contour]") {
  // 6×6 sample at [0, 6]²: X = 6.6 ℓ, ε·X = 7.9e-7 ℓ; the bound 8 ε·X/(p/kn·ℓ) is 6.3e-2 at 1e-4 (> 1e-2).
  for (float const p : {1e-7f, 1e-6f, 1e-5f, 1e-4f}) {
    auto sim = quiet_sample<float>(6, 0, p);
    sim.boundary().set_stress(p, p);
    CAPTURE(p);
    REQUIRE_THROWS_AS(sim.step(0.02f), polygrain::numerical_error);
    REQUIRE_THROWS_WITH(quiet_sample<float>(6, 0, p).step(0.02f), Contains("below what float resolves") &&
                                                                     Contains("overlap depth"));
  }
}

TEST_CASE("extremes: float at p/kn = 1e-3 and 1e-2 holds p within the stated bound", "[extremes][contour]") {
  // Measured: |σ/p − 1| ≤ 1.4e-3 at 1e-3 and ≤ 3e-4 at 1e-2; the bound stress_error() = 6.3e-3 and 6.3e-4.
  for (float const p : {1e-3f, 1e-2f}) {
    auto sim = quiet_sample<float>(6, 0, p);
    ramp_to(sim, double(p), double(p));
    auto const r = hold(sim);
    auto const sigma = stress_of(sim);
    float const bound = sim.boundary().stress_error();
    CAPTURE(p, r.time, r.unbalanced_force, r.kinetic_energy, sigma / p, bound);
    CHECK(bound < 1e-2f);
    CHECK(bound > 0);
    CHECK(r.converged);
    CHECK(r.floored);  // converged at float's floors, not at double's thresholds
    CHECK(std::abs(sigma(0, 0) / p - 1) <= bound);
    CHECK(std::abs(sigma(1, 1) / p - 1) <= bound);
    CHECK(std::abs(sigma(0, 1)) <= bound * p);
    CHECK(r.unbalanced_force <= r.unbalanced_force_threshold);
  }
}

TEST_CASE("extremes: float loaded without a design stress is refused by relax, not measured", "[extremes][contour]") {
  // No design_stress: the contour cannot know the target, the ramp runs; relax() refuses the unresolved state.
  auto sim = quiet_sample<float>(6, 0);
  ramp_to(sim, 1e-5, 1e-5);
  REQUIRE_THROWS_WITH(hold(sim), Contains("relax: the state") && Contains("below what float resolves"));
}

TEST_CASE("extremes: prepare_state refuses a pressure float cannot resolve before the first step",
          "[extremes][contour]") {
  protocol::protocol_parameters<float> prm;  // kn = 160 MPa, ℓ = 1 mm
  auto const smp = polygrain::geometry::build_sample(polygrain::geometry::voronoi_tessellation<float>(6, 6, 1e-3f, 1));
  auto sim = protocol::make_lab_simulation(smp, prm);
  REQUIRE_THROWS_WITH(protocol::prepare_state(sim, 1e-5f * prm.material.kn, 0.0f, prm),
                      Contains("prepare_state") && Contains("below what float resolves"));
  CHECK(sim.step_count() == 0);
}

TEST_CASE("extremes: a sample 1e6 l from the origin gives the stress and strain of the sample at the origin",
          "[extremes][contour]") {
  double const p = 1e-3;
  struct outcome {
    Eigen::Matrix2d sigma, world_origin_sigma, strain;
    double error;
  };
  auto run = [&](double offset) {
    auto sim = quiet_sample<double>(6, offset, p);
    ramp_to(sim, p, p);
    REQUIRE(hold(sim).converged);
    outcome o;
    o.sigma = stress_of(sim);
    auto const& l = sim.boundary().load();
    o.world_origin_sigma = polygrain::analysis::boundary_stress(l.points, l.forces, l.area, vec2<double>(0, 0));
    // A probe: σ1 raised by 1 % of p, the Bagi strain of the increment.
    auto const gauge = polygrain::analysis::strain_gauge<double>::of(sim);
    ramp_to(sim, 1.01 * p, p);
    REQUIRE(hold(sim).converged);
    o.strain = gauge.strain(sim);
    o.error = sim.boundary().stress_error();
    return o;
  };
  outcome const at0 = run(0), far = run(1e6);
  CAPTURE(at0.sigma / p, far.sigma / p, far.world_origin_sigma / p, at0.strain, far.strain, far.error);
  // The round-off bound of the contact forces at X = 1e6 ℓ: 8 ε·X/(p/kn·ℓ) = 1.8e-6 (at the origin 1.2e-11).
  CHECK(far.error < 2e-6);
  // Stress (about the contour's centroid): the same as at the origin to that bound (measured 1.1e-6 p); about the
  // world origin it is 1.7e-3 p off on this 6×6 sample at rest (on the 10×10 busy packing 3.1 p and 4.1 p at
  // t = 100 t_s, still moving, 2.5e-3 p at rest).
  CHECK((far.sigma - at0.sigma).cwiseAbs().maxCoeff() < far.error * p);
  CHECK(std::abs(far.sigma(0, 0) / p - 1) < far.error);
  CHECK(std::abs(far.sigma(1, 1) / p - 1) < far.error);
  // Strain of the probe (|dε| ~ 7e-6): the same to 2e-3 of its magnitude (measured 7e-4; two trajectories that
  // differ by round-off from the first step on).
  double const magnitude = at0.strain.cwiseAbs().maxCoeff();
  CHECK(magnitude > 1e-6);
  CHECK((far.strain - at0.strain).cwiseAbs().maxCoeff() < 2e-3 * magnitude);
}

TEST_CASE("extremes: a loose corner polygon on a quiescent sample is not 'cracked or fallen apart'",
          "[extremes][contour]") {
  // The seeded 10×10 busy packing, seed 1, at p/kn = 1e-3 ramped over 50 t_s: corner polygon 0 loses its last
  // contact and the union's outer loop no longer goes around it (an island: the area drops by its 0.84 ℓ²). The
  // old detector rejected that contour as a lost way 101 times in a row and threw at t = 110 t_s with a
  // kinetic/elastic energy of 4e-8; now the contour that comes back the same 10 times is applied.
  auto sc = polygrain_test::busy_packing<double>(1);
  boundary::stress_contour_options<double> o;
  o.gamma_b = 1;
  contour_sim<double> sim(std::move(sc), polygrain_test::unit_paper_law<double>(), {}, boundary::stress_contour<double>(o));
  double const p = 1e-3;
  ramp_to(sim, p, p, 50);
  sim.run(0.02, 4000);  // to t = 130 t_s, past the old false alarm
  CHECK(sim.boundary().confirmed_jumps() >= 1);
  auto const r = hold(sim);
  auto const sigma = stress_of(sim);
  CAPTURE(r.time, r.unbalanced_force, r.kinetic_energy, sigma / p, sim.boundary().confirmed_jumps());
  CHECK(r.converged);
  CHECK(std::abs(sigma(0, 0) / p - 1) < 1e-6);
  CHECK(std::abs(sigma(1, 1) / p - 1) < 1e-6);
  double total = 0;
  for (std::size_t i = 0; i < sim.size(); ++i) total += sim.shape_of(i).area();
  CHECK(sim.boundary().load().area > 0.98 * total);  // the sample, less at most the loose polygon
}
