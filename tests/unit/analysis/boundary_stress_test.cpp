// SPDX-License-Identifier: MIT
// boundary_stress: a closed CCW contour of random shape loaded by the principal stresses returns diag(σ1, σ3)
// to round-off; the sign convention (compression positive) and the input checks.
#include <cmath>
#include <random>
#include <vector>

#include "catch.hpp"
#include "support/random_contour.hpp"
#include "polygrain/analysis/boundary_stress.hpp"
#include "polygrain/core/error.hpp"
#include "polygrain/core/random.hpp"

using polygrain::vec2;
using polygrain::analysis::boundary_stress;
using v2 = vec2<double>;


TEST_CASE("analysis: boundary stress of a principal-stress load is diag(σ1, σ3) on any contour", "[analysis]") {
  std::mt19937_64 rng(20240611);
  for (int trial = 0; trial < 50; ++trial) {
    auto const poly = polygrain_test::random_star(rng, 5 + trial % 40, v2(-1, 2), v2(2, 7));
    double const s1 = 1e5 * (4 * polygrain::uniform01(rng) - 1), s3 = 1e5 * (4 * polygrain::uniform01(rng) - 1);
    std::vector<v2> mid, force;
    for (std::size_t k = 0; k < poly.size(); ++k) {
      v2 const a = poly[k], b = poly[(k + 1) % poly.size()];
      v2 const d = b - a;
      mid.push_back((a + b) / 2);
      force.push_back(v2(-s1 * d.y(), s3 * d.x()));  // compressive pressure on a CCW contour (Eq. fbound)
    }
    auto const sigma = boundary_stress(mid, force, polygrain_test::shoelace(poly));
    double const tol = 1e-11 * (std::abs(s1) + std::abs(s3));
    CAPTURE(trial, s1, s3, sigma);
    CHECK(std::abs(sigma(0, 0) - s1) < tol);
    CHECK(std::abs(sigma(1, 1) - s3) < tol);
    CHECK(std::abs(sigma(0, 1)) < tol);
    CHECK(std::abs(sigma(1, 0)) < tol);
  }
}

TEST_CASE("analysis: boundary stress is compression positive on a unit square", "[analysis]") {
  // Square [0,1]², CCW; a pressure P pushes every side inwards: σ = diag(P, P).
  double const P = 3;
  std::vector<v2> const mid = {v2(0.5, 0), v2(1, 0.5), v2(0.5, 1), v2(0, 0.5)};
  std::vector<v2> const f = {v2(0, P), v2(-P, 0), v2(0, -P), v2(P, 0)};
  auto const sigma = boundary_stress(mid, f, 1.0);
  CHECK(sigma(0, 0) == Approx(P));
  CHECK(sigma(1, 1) == Approx(P));
  CHECK(sigma(0, 1) == 0);
  CHECK(sigma(1, 0) == 0);
  // Outward pulls (tension) come out negative.
  std::vector<v2> pull;
  for (auto const& x : f) pull.push_back(-x);
  CHECK(boundary_stress(mid, pull, 1.0)(0, 0) == Approx(-P));
}

TEST_CASE("analysis: boundary stress rejects mismatched inputs and a bad area", "[analysis]") {
  std::vector<v2> const mid = {v2(0, 0), v2(1, 0)};
  std::vector<v2> const f = {v2(0, 1)};
  REQUIRE_THROWS_AS(boundary_stress(mid, f, 1.0), polygrain::invalid_argument);
  REQUIRE_THROWS_WITH(boundary_stress(mid, mid, 0.0), Catch::Matchers::Contains("got 0"));
  REQUIRE_THROWS_AS(boundary_stress(mid, mid, std::nan("")), polygrain::invalid_argument);
}

TEST_CASE("analysis: boundary stress is measured about a local origin: a contour 1e6 away gives the same stress",
          "[analysis]") {
  // An unbalanced load (Σ f ≠ 0, as while the boundary damping still acts): about the world origin the stress of
  // a contour 1e6 away would change by 1e6·|Σ f|/A; about the midpoints' centroid it is the same as at the origin.
  std::mt19937_64 rng(7);
  auto const poly = polygrain_test::random_star(rng, 30, v2(-1, 2), v2(2, 7));
  std::vector<v2> mid, force, far_mid;
  for (std::size_t k = 0; k < poly.size(); ++k) {
    v2 const a = poly[k], b = poly[(k + 1) % poly.size()];
    v2 const d = b - a;
    mid.push_back((a + b) / 2);
    far_mid.push_back((a + b) / 2 + v2(1e6, -1e6));
    force.push_back(v2(-d.y(), 0.5 * d.x()) + v2(1e-3, 2e-3));  // σ = diag(1, 0.5) plus a net force
  }
  double const area = polygrain_test::shoelace(poly);
  auto const near = boundary_stress(mid, force, area), far = boundary_stress(far_mid, force, area);
  CAPTURE(near, far);
  // Round-off of the shifted midpoints: ε·1e6 = 2.2e-10 per coordinate.
  CHECK((near - far).cwiseAbs().maxCoeff() < 1e-8);
  // About an explicit origin: the same as shifting the points.
  auto const o = polygrain::analysis::local_origin(mid);
  CHECK((boundary_stress(mid, force, area, o) - near).cwiseAbs().maxCoeff() < 1e-14);
  // About the world origin, far away, the net force shows up ×1e6.
  CHECK((boundary_stress(far_mid, force, area, v2(0, 0)) - near).cwiseAbs().maxCoeff() > 1);
  REQUIRE_THROWS_AS(boundary_stress(mid, force, area, v2(std::nan(""), 0)), polygrain::invalid_argument);
}
