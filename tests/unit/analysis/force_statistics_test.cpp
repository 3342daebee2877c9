// SPDX-License-Identifier: MIT
// force_statistics: normalisation by ⟨f_n⟩ over the contacts with an interior body, the Coulomb-line test on the
// elastic parts, the orientation column, the summary numbers by hand, and the input checks.
#include "polygrain/analysis/force_statistics.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "catch.hpp"
#include "polygrain/core/error.hpp"
#include "polygrain/core/random.hpp"

using polygrain::analysis::force_statistics;
using record = polygrain::engine::contact_record<double>;
using v2 = polygrain::vec2<double>;

namespace {
record make(std::uint32_t i, std::uint32_t j, double fn, double ft, bool sliding, v2 bi = v2(1, 0), v2 bj = v2(-1, 0)) {
  record r;
  r.key = polygrain::contact::make_pair_key(i, j);
  r.geometry.branch_i = bi;
  r.geometry.branch_j = bj;
  r.force.fn = r.force.fn_elastic = fn;
  r.force.ft = r.force.ft_elastic = ft;
  r.force.sliding = sliding;
  return r;
}
}  // namespace

TEST_CASE("force statistics: a hand-built set of contacts", "[analysis][force_statistics]") {
  // Bodies 0..5; 3 and 5 are on the contour. (3, 5) has no interior body and is left out; (3, 4) is kept
  // (body 4 is interior) and its orientation is that of 4's branch vector.
  double const mu = 0.25;
  std::vector<record> rs = {
      make(0, 1, 2, 0.5, false, v2(-1, -1)),           // 225° → 45°
      make(1, 2, 4, -1, true, v2(0, -2)),              // on the Coulomb line: |ft| = μ fn; 270° → 90°
      make(3, 5, 100, 25, true),                       // both on the contour
      make(3, 4, 6, 0.3, false, v2(5, 5), v2(-1, 0)),  // body 4's branch (−1, 0): 180° → 0°
  };
  rs[2].geometry.branch_i = v2(std::nan(""), 0);  // never looked at
  std::vector<bool> const on_contour = {false, false, false, true, false, true};
  auto const s = force_statistics<>::from_records(rs, on_contour, mu);
  REQUIRE(s.contacts() == 3);
  CHECK(s.mean_fn == Approx(4));  // (2 + 4 + 6)/3
  CHECK(s.rows[0].fn == Approx(0.5));
  CHECK(s.rows[1].fn == Approx(1));
  CHECK(s.rows[2].fn == Approx(1.5));
  CHECK(s.rows[0].ft == Approx(0.125));
  CHECK(s.rows[1].ft == Approx(-0.25));
  CHECK(s.rows[2].ft == Approx(0.075));
  CHECK(s.rows[2].i == 3);
  CHECK(s.rows[2].j == 4);
  CHECK(s.rows[0].phi_deg == Approx(45));
  CHECK(s.rows[1].phi_deg == Approx(90));
  CHECK(s.rows[2].phi_deg == Approx(0).margin(1e-12));
  CHECK(s.rows[1].coulomb_ratio == Approx(1));
  CHECK(std::abs(s.rows[1].ft) == Approx(mu * s.rows[1].fn));  // on the line |f_t| = μ f_n, normalised
  CHECK(s.rows[0].coulomb_ratio == Approx(1.0));               // 0.5/(0.25·2): also on the line
  CHECK(s.rows[2].coulomb_ratio == Approx(0.3 / 1.5));
  CHECK(s.max_fn == Approx(1.5));
  CHECK(s.max_abs_ft == Approx(0.25));
  CHECK(s.mean_abs_ft == Approx((0.5 + 1 + 0.3) / 3 / 4));
  CHECK(s.sliding_fraction == Approx(1.0 / 3));
  CHECK(s.coulomb_fraction == Approx(2.0 / 3));
  CHECK(s.rows[0].sliding == false);
  CHECK(s.rows[1].sliding == true);
}

TEST_CASE("force statistics: the Coulomb test uses the elastic parts", "[analysis][force_statistics]") {
  std::vector<bool> const interior(3, false);
  std::vector<record> rs = {make(0, 1, 1, 0.1, true), make(1, 2, 1, 0.1, false), make(0, 2, 1, 0.3, false)};
  // Contact 0: viscous parts on top of an elastic force on the cap: still on the line.
  rs[0].force.fn = 1.2;
  rs[0].force.ft_elastic = 0.25;
  rs[0].force.fn_elastic = 1.0;
  // Contact 1: no elastic normal force but a tangential one: the cap is 0, ratio +∞.
  rs[1].force.fn_elastic = 0;
  rs[1].force.ft_elastic = 0.05;
  auto const s = force_statistics<>::from_records(rs, interior, 0.25);
  CHECK(s.rows[0].coulomb_ratio == Approx(1));
  CHECK(s.rows[1].coulomb_ratio == std::numeric_limits<double>::infinity());
  CHECK(s.rows[2].coulomb_ratio == Approx(1.2));  // 0.3/(0.25·1): beyond the cap (not the paper's law)
  CHECK(s.coulomb_fraction == Approx(1));
  // μ = ∞ (the no-slip mode): nothing is on a Coulomb line.
  auto const ns = force_statistics<>::from_records(rs, interior, std::numeric_limits<double>::infinity());
  CHECK(ns.coulomb_fraction == 0);
  for (auto const& r : ns.rows) CHECK(r.coulomb_ratio == 0);
  // A tolerance admits a contact just below the cap.
  std::vector<record> near = {make(0, 1, 1, 0.25 * (1 - 1e-8), false), make(1, 2, 1, 0.2, false)};
  CHECK(force_statistics<>::from_records(near, interior, 0.25).coulomb_fraction == Approx(0.5));
  CHECK(force_statistics<>::from_records(near, interior, 0.25, 0.0).coulomb_fraction == 0);
}

TEST_CASE("force statistics: normalised forces of a random set have mean 1", "[analysis][force_statistics]") {
  std::mt19937_64 rng(11);
  std::uint32_t const np = 50;
  std::vector<bool> on_contour(np, false);
  for (std::uint32_t k = 0; k < 10; ++k) on_contour[k] = true;
  std::vector<record> rs;
  double sum_fn_selected = 0;
  std::size_t selected = 0;
  for (std::uint32_t c = 0; c < 400; ++c) {
    std::uint32_t const i = c % np, j = (c * 13 + 7) % np;
    if (i == j) continue;
    double const fn = -3 * std::log(1 - polygrain::uniform01(rng));  // exponential, mean 3
    double const ft = (2 * polygrain::uniform01(rng) - 1) * 0.25 * fn;
    rs.push_back(make(i, j, fn, ft, false));
    if (!on_contour[i] || !on_contour[j]) {
      sum_fn_selected += fn;
      ++selected;
    }
  }
  auto const s = force_statistics<>::from_records(rs, on_contour, 0.25);
  REQUIRE(s.contacts() == selected);
  CHECK(s.mean_fn == Approx(sum_fn_selected / double(selected)).epsilon(1e-14));
  double mean = 0;
  for (auto const& r : s.rows) {
    mean += r.fn / double(s.contacts());
    CHECK(std::abs(r.ft) <= 0.25 * r.fn * (1 + 1e-12));
    CHECK(r.phi_deg >= 0);
    CHECK(r.phi_deg < 180);
  }
  CHECK(mean == Approx(1).epsilon(1e-13));
}

TEST_CASE("force statistics: bad inputs are rejected with a clear error", "[analysis][force_statistics]") {
  using Catch::Matchers::Contains;
  std::vector<bool> const interior(2, false);
  std::vector<record> const rs = {make(0, 1, 1, 0, false)};
  REQUIRE_THROWS_WITH(force_statistics<>::from_records(rs, interior, -0.1), Contains("mu must be >= 0"));
  REQUIRE_THROWS_WITH(force_statistics<>::from_records(rs, interior, std::nan("")), Contains("mu"));
  REQUIRE_THROWS_WITH(force_statistics<>::from_records(rs, interior, 0.25, 1.0), Contains("tolerance"));
  REQUIRE_THROWS_WITH(force_statistics<>::from_records(rs, std::vector<bool>(2, true), 0.25),
                      Contains("no contact has a body off the contour"));
  REQUIRE_THROWS_WITH(force_statistics<>::from_records(rs, std::vector<bool>(1, false), 0.25),
                      Contains("names body 1"));
  std::vector<record> const bad = {make(0, 1, std::nan(""), 0, false)};
  REQUIRE_THROWS_WITH(force_statistics<>::from_records(bad, interior, 0.25), Contains("non-finite force"));
  std::vector<record> const pulling = {make(0, 1, -1, 0, false)};
  REQUIRE_THROWS_AS(force_statistics<>::from_records(pulling, interior, 0.25), polygrain::numerical_error);
}
