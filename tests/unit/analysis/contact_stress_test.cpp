// SPDX-License-Identifier: MIT
// contact_stress: hand values for two squares pressed together, the sign convention, symmetry under torque
// balance, and the antisymmetric part equal to minus the total contact torque per area.
#include <cmath>
#include <random>
#include <vector>

#include "catch.hpp"
#include "polygrain/analysis/contact_stress.hpp"
#include "polygrain/core/error.hpp"
#include "polygrain/core/random.hpp"

using polygrain::vec2;
using polygrain::analysis::contact_stress;
using v2 = vec2<double>;
using record = polygrain::engine::contact_record<double>;

namespace {
record make(std::uint32_t i, std::uint32_t j, v2 xi, v2 xj, v2 xc, v2 n, double fn, double ft) {
  record r;
  r.key = polygrain::contact::make_pair_key(i, j);
  r.geometry.normal = n.normalized();
  r.geometry.tangent = polygrain::perp(r.geometry.normal);
  r.geometry.point = xc;
  r.geometry.branch_i = xc - xi;
  r.geometry.branch_j = xc - xj;
  r.geometry.area = 1e-3;
  r.geometry.length = 1;
  r.force.fn = fn;
  r.force.ft = ft;
  return r;
}
}  // namespace

TEST_CASE("analysis: contact stress of two squares pressed along x̂ is the hand value", "[analysis]") {
  // Unit squares centred at (0,0) and (0.99,0); overlap centroid at (0.495, 0); repulsive fn = F along n̂ = x̂.
  // By hand: ℓ_i ⊗ f_i + ℓ_j ⊗ f_j = (0.495)(−F) + (−0.495)(F) = −0.99 F in xx, so σ = diag(0.99 F / A, 0).
  double const F = 7, A = 2.0;
  std::vector<record> const rs = {make(0, 1, v2(0, 0), v2(0.99, 0), v2(0.495, 0), v2(1, 0), F, 0)};
  auto const s = contact_stress(rs, A);
  CHECK(s(0, 0) == Approx(0.99 * F / A));  // compression positive
  CHECK(s(1, 1) == 0);
  CHECK(s(0, 1) == 0);
  CHECK(s(1, 0) == 0);
  // The result does not depend on where along the contact line the force acts (only x_j − x_i matters).
  std::vector<record> const shifted = {make(0, 1, v2(0, 0), v2(0.99, 0), v2(0.495, 0.2), v2(1, 0), F, 0)};
  auto const s2 = contact_stress(shifted, A);
  CHECK(s2(0, 0) == Approx(0.99 * F / A));
  CHECK(std::abs(s2(1, 0)) < 1e-15);
  CHECK(std::abs(s2(0, 1)) < 1e-15);
  // Stacked vertically: the same value in the yy component.
  std::vector<record> const stacked = {make(0, 1, v2(0, 0), v2(0, 0.99), v2(0, 0.495), v2(0, 1), F, 0)};
  CHECK(contact_stress(stacked, A)(1, 1) == Approx(0.99 * F / A));
  CHECK(std::abs(contact_stress(stacked, A)(0, 0)) < 1e-15);
}

TEST_CASE("analysis: contact stress is symmetric when the contact torques balance", "[analysis]") {
  // Tilted normal n̂ = (cos a, sin a) with fn = F cos a, ft = −F sin a: the force on j is F x̂, parallel to
  // x_j − x_i, so neither body feels a net torque from the pair although ft ≠ 0.
  double const a = 0.3, F = 5, A = 1.5;
  std::vector<record> const rs = {
      make(0, 1, v2(0, 0), v2(1, 0), v2(0.5, 0.1), v2(std::cos(a), std::sin(a)), F * std::cos(a), -F * std::sin(a))};
  auto const s = contact_stress(rs, A);
  CHECK(s(0, 0) == Approx(F / A));
  CHECK(std::abs(s(0, 1)) < 1e-14);
  CHECK(std::abs(s(1, 0)) < 1e-14);
  CHECK(std::abs(s(1, 1)) < 1e-14);
  // Dropping the tangential force unbalances the torque: the tensor must then be asymmetric.
  std::vector<record> unbalanced = rs;
  unbalanced[0].force.ft = 0;
  auto const u = contact_stress(unbalanced, A);
  CHECK(std::abs(u(0, 1) - u(1, 0)) > 0.1 * F / A);
}

TEST_CASE("analysis: contact stress antisymmetry equals minus the total contact torque per area", "[analysis]") {
  std::mt19937_64 rng(77);
  auto u = [&] { return 2 * polygrain::uniform01(rng) - 1; };
  std::vector<v2> x;
  for (int k = 0; k < 6; ++k) x.push_back(v2(u(), u()));
  std::vector<record> rs;
  double torque = 0;
  for (std::uint32_t i = 0; i < 6; ++i)
    for (std::uint32_t j = i + 1; j < 6; j += 2) {
      v2 const xc = (x[i] + x[j]) / 2 + 0.1 * v2(u(), u());
      rs.push_back(make(i, j, x[i], x[j], xc, x[j] - x[i] + 0.3 * v2(u(), u()), 1 + u(), u()));
      auto const& r = rs.back();
      v2 const fi = -r.force.fn * r.geometry.normal - r.force.ft * r.geometry.tangent;
      torque += polygrain::cross(r.geometry.branch_i, fi) + polygrain::cross(r.geometry.branch_j, v2(-fi));
    }
  double const A = 2.5;
  auto const s = contact_stress(rs, A);
  CHECK((s(0, 1) - s(1, 0)) == Approx(-torque / A).margin(1e-14));
  CHECK(std::abs(torque) > 1e-3);  // the random forces really are unbalanced
}

TEST_CASE("analysis: contact stress rejects a bad area and is zero without contacts", "[analysis]") {
  std::vector<record> const none;
  CHECK(contact_stress(none, 1.0).isZero());
  REQUIRE_THROWS_WITH(contact_stress(none, -1.0), Catch::Matchers::Contains("got -1"));
}
