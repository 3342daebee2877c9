// SPDX-License-Identifier: MIT
// bagi_strain: exact (round-off) for affine displacement fields on random closed contours, zero for rigid
// motions built with rigid_point_displacement, and the input checks.
#include <cmath>
#include <random>
#include <vector>

#include "catch.hpp"
#include "support/random_contour.hpp"
#include "polygrain/analysis/bagi_strain.hpp"
#include "polygrain/analysis/rigid_point_displacement.hpp"
#include "polygrain/core/error.hpp"
#include "polygrain/core/random.hpp"

using polygrain::vec2;
using polygrain::analysis::bagi_strain;
using polygrain::analysis::rigid_point_displacement;
using v2 = vec2<double>;
using m2 = Eigen::Matrix2d;


TEST_CASE("analysis: Bagi strain returns sym(G) for any affine field G·x + c", "[analysis]") {
  std::mt19937_64 rng(4242);
  auto u = [&] { return 2 * polygrain::uniform01(rng) - 1; };
  for (int trial = 0; trial < 50; ++trial) {
    auto const poly = polygrain_test::random_star(rng, 4 + trial % 30, v2(-2, -2), v2(2, 2));
    m2 G;
    G << u(), u(), u(), u();
    G *= 1e-3;
    v2 const c(u(), u());
    std::vector<v2> seg, du;
    for (std::size_t k = 0; k < poly.size(); ++k) {
      v2 const a = poly[k], b = poly[(k + 1) % poly.size()];
      seg.push_back(b - a);
      du.push_back(G * ((a + b) / 2) + c);
    }
    m2 const eps = bagi_strain(seg, du, polygrain_test::shoelace(poly));
    m2 const expected = (G + G.transpose()) / 2;
    CAPTURE(trial, G, eps);
    CHECK((eps - expected).cwiseAbs().maxCoeff() < 1e-14);
    CHECK(eps(0, 1) == eps(1, 0));
  }
}

TEST_CASE("analysis: Bagi strain of a uniaxial stretch of the unit square, by hand", "[analysis]") {
  // Δu = (0.01 x, 0): the right side moves by 0.01, the others by (0.005, 0) at the top/bottom midpoints.
  std::vector<v2> const seg = {v2(1, 0), v2(0, 1), v2(-1, 0), v2(0, -1)};
  std::vector<v2> const du = {v2(0.005, 0), v2(0.01, 0), v2(0.005, 0), v2(0, 0)};
  m2 const eps = bagi_strain(seg, du, 1.0);
  CHECK(eps(0, 0) == Approx(0.01));  // extension positive
  CHECK(eps(1, 1) == 0);
  CHECK(eps(0, 1) == 0);
}

TEST_CASE("analysis: Bagi strain of a rigidly moving contour, exact and linearised rotation", "[analysis]") {
  std::mt19937_64 rng(9);
  auto const poly = polygrain_test::random_star(rng, 12, v2(-2, -2), v2(2, 2));
  v2 centroid(0, 0);
  for (auto const& p : poly) centroid += p / double(poly.size());
  double const phi = 0.4;  // large, so that the second-order difference is far above round-off
  v2 const dx(0.3, -0.2);
  std::vector<v2> seg, du, du_linear;
  for (std::size_t k = 0; k < poly.size(); ++k) {
    v2 const a = poly[k], b = poly[(k + 1) % poly.size()];
    v2 const l = (a + b) / 2 - centroid;
    seg.push_back(b - a);
    du.push_back(rigid_point_displacement(dx, phi, l));
    du_linear.push_back(dx + phi * polygrain::perp(l));
  }
  double const A = polygrain_test::shoelace(poly);
  // Exact rotation: G = R(φ) − I, whose symmetric part is (cos φ − 1)·I (small strain is not objective).
  m2 const exact = bagi_strain(seg, du, A);
  CHECK(std::abs(exact(0, 0) - (std::cos(phi) - 1)) < 1e-14);
  CHECK(std::abs(exact(1, 1) - (std::cos(phi) - 1)) < 1e-14);
  CHECK(std::abs(exact(0, 1)) < 1e-14);
  // Linearised rotation: antisymmetric G, no strain.
  CHECK(bagi_strain(seg, du_linear, A).cwiseAbs().maxCoeff() < 1e-14);
}

TEST_CASE("analysis: rigid point displacement is Δx + (R(Δφ) − I)ℓ", "[analysis]") {
  v2 const quarter = rigid_point_displacement(v2(1, 2), 3.14159265358979323846 / 2, v2(1, 0));
  CHECK(quarter.x() == Approx(0.0).margin(1e-15));  // ℓ = x̂ → ŷ: (1, 2) + (−1, 1)
  CHECK(quarter.y() == Approx(3.0));
  v2 const none = rigid_point_displacement(v2(0.5, -0.25), 0.0, v2(3, 4));
  CHECK(none == v2(0.5, -0.25));
  // Small rotation: agrees with Δx + Δφ ẑ × ℓ to O(Δφ²).
  double const dphi = 1e-4;
  v2 const l(2, -1);
  v2 const small = rigid_point_displacement(v2(0, 0), dphi, l);
  CHECK((small - dphi * polygrain::perp(l)).norm() < dphi * dphi * l.norm());
  CHECK((small - dphi * polygrain::perp(l)).norm() > 0.1 * dphi * dphi * l.norm());
}

TEST_CASE("analysis: Bagi strain rejects mismatched inputs and a bad area", "[analysis]") {
  std::vector<v2> const two = {v2(1, 0), v2(-1, 0)};
  std::vector<v2> const one = {v2(0, 0)};
  REQUIRE_THROWS_WITH(bagi_strain(two, one, 1.0), Catch::Matchers::Contains("2 segments and 1 displacements"));
  REQUIRE_THROWS_AS(bagi_strain(two, two, -0.5), polygrain::invalid_argument);
}

TEST_CASE("analysis: Bagi strain does not depend on where the contour is (1e6 away: same strain)", "[analysis]") {
  // The inputs are segment vectors and displacements, both differences: a contour far from the origin gives the
  // same strain up to the round-off of forming those differences (ε·1e6 on unit segments).
  std::vector<v2> const square = {v2(0, 0), v2(1, 0), v2(1, 1), v2(0, 1)};
  Eigen::Matrix2d G;
  G << 1e-5, 2e-6, -3e-6, -4e-6;
  auto strain_at = [&](v2 const& shift) {
    std::vector<v2> seg, du;
    for (std::size_t k = 0; k < 4; ++k) {
      v2 const a = square[k] + shift, b = square[(k + 1) % 4] + shift;
      seg.push_back(b - a);
      v2 const m = (a + b) / 2;
      v2 const moved = m + G * (m - shift);  // the same affine field, about the contour
      du.push_back(moved - m);
    }
    return polygrain::analysis::bagi_strain(seg, du, 1.0);
  };
  auto const near = strain_at(v2(0, 0)), far = strain_at(v2(1e6, 1e6));
  Eigen::Matrix2d const sym = (G + G.transpose()) / 2;
  CHECK((near - sym).cwiseAbs().maxCoeff() < 1e-15);  // du formed from unit coordinates: ε
  CHECK((far - sym).cwiseAbs().maxCoeff() < 1e-9);  // du ~ 1e-5 formed from coordinates ~1e6: ε·1e6 = 2e-10
}
