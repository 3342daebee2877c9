// SPDX-License-Identifier: MIT
// stress_path and follow_path: ramp values and profiles, (p, q) end points, the exact end stress, input checks.
#include <cmath>

#include "catch.hpp"
#include "polygrain/core/error.hpp"
#include "polygrain/protocol/follow_path.hpp"
#include "polygrain/protocol/stress_path.hpp"

using polygrain::protocol::principal_stress;
using polygrain::protocol::ramp_shape;
using path = polygrain::protocol::stress_path<double>;

TEST_CASE("stress_path: linear and smooth ramps between two states", "[protocol]") {
  auto const lin = path::from_principal({100, 50}, {300, 10}, 4.0);
  CHECK(lin.at(-1).sigma1 == 100);
  CHECK(lin.at(1).sigma1 == Approx(150));
  CHECK(lin.at(1).sigma3 == Approx(40));
  CHECK(lin.at(4).sigma1 == 300);
  CHECK(lin.at(9).sigma3 == 10);
  auto const smooth = path::from_principal({0, 0}, {2, 2}, 1.0, ramp_shape::smooth);
  CHECK(smooth.at(0.5).sigma1 == Approx(1));
  CHECK(smooth.at(0.25).sigma1 == Approx(1 - std::sqrt(0.5)));
  // Zero rate at both ends: the slope over a tiny step is second order.
  CHECK(smooth.at(1e-4).sigma1 < 1e-7);
}

TEST_CASE("stress_path: (p, q) end points are the principal stresses p ± q", "[protocol]") {
  auto const r = path::from_pq(160, 0, 160, 40, 1.0);
  CHECK(r.from().sigma1 == 160);
  CHECK(r.to().sigma1 == 200);
  CHECK(r.to().sigma3 == 120);
  CHECK(r.to().p() == 160);
  CHECK(r.to().q() == 40);
  CHECK(principal_stress<double>::from_pq(160, 40).sigma3 == 120);
}

TEST_CASE("stress_path: bad loading times and stresses are rejected with the value", "[protocol]") {
  using Catch::Matchers::Contains;
  CHECK_THROWS_WITH(path::from_principal({0, 0}, {1, 1}, 0.0), Contains("loading time") && Contains("0"));
  CHECK_THROWS_AS(path::from_principal({0, 0}, {1, 1}, -1.0), polygrain::invalid_argument);
  CHECK_THROWS_AS(path::from_principal({0, std::nan("")}, {1, 1}, 1.0), polygrain::invalid_argument);
}

namespace {
// A stand-in for a simulation: records the stress of every step.
struct recorder {
  struct boundary_type {
    double s1 = 0, s3 = 0;
    void set_stress(double a, double b) { s1 = a, s3 = b; }
  } b;
  std::vector<double> seen;
  boundary_type& boundary() { return b; }
  void step(double) { seen.push_back(b.s1); }
};
}  // namespace

TEST_CASE("follow_path: one step per dt, each at the stress of its end, the last exactly the target", "[protocol]") {
  recorder r;
  auto const n = polygrain::protocol::follow_path(r, path::from_principal({0, 0}, {1, 0.5}, 1.0), 0.3);
  REQUIRE(n == 4);  // ceil(1/0.3)
  CHECK(r.seen[0] == Approx(0.3));
  CHECK(r.seen[2] == Approx(0.9));
  CHECK(r.seen[3] == 1.0);
  CHECK(r.b.s3 == 0.5);
  recorder r2;
  CHECK(polygrain::protocol::follow_path(r2, path::from_principal({0, 0}, {1, 1}, 1.0), 0.25) == 4);
  CHECK_THROWS_AS(polygrain::protocol::follow_path(r2, path::from_principal({0, 0}, {1, 1}, 1.0), 0.0),
                  polygrain::invalid_argument);
}
