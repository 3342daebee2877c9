// SPDX-License-Identifier: MIT
// Property test: cell_list returns exactly the pairs of brute_force on random packings and along random
// motions that trigger and skip Verlet-list rebuilds.
#include <cstdint>
#include <random>
#include <vector>

#include "catch.hpp"
#include "polygrain/broadphase/brute_force.hpp"
#include "polygrain/broadphase/cell_list.hpp"

using polygrain::vec2;
using v2 = vec2<double>;

TEST_CASE("broadphase: cell_list gives the pairs of brute_force", "[broadphase]") {
  std::mt19937_64 rng(3);
  auto u = [&] { return double(rng() >> 11) * 0x1.0p-53; };
  for (int trial = 0; trial < 20; ++trial) {
    std::size_t const n = 20 + std::size_t(rng() % 400);
    double const box = std::sqrt(double(n)) * (0.8 + 0.6 * u());
    std::vector<v2> x(n);
    std::vector<double> r(n);
    for (std::size_t i = 0; i < n; ++i) {
      x[i] = v2(box * u(), box * u());
      r[i] = 0.4 + 0.4 * u();
    }
    polygrain::broadphase::cell_list<double> cells(0.3);
    polygrain::broadphase::brute_force<double> brute;
    std::vector<polygrain::contact::pair_key> a, b;
    for (int step = 0; step < 40; ++step) {
      cells.find_pairs(x, r, a);
      brute.find_pairs(x, r, b);
      CAPTURE(trial, step);
      REQUIRE(a == b);
      for (auto& p : x) p += 0.02 * v2(u() - 0.5, u() - 0.5);  // a random walk: a few rebuilds, most steps reuse
    }
    CHECK(cells.rebuild_count() >= 1);
    CHECK(cells.rebuild_count() < 40);
  }
}

TEST_CASE("broadphase: degenerate inputs", "[broadphase]") {
  polygrain::broadphase::cell_list<double> cells;
  std::vector<polygrain::contact::pair_key> out;
  cells.find_pairs({}, {}, out);
  CHECK(out.empty());
  cells.find_pairs({v2(0, 0)}, {1.0}, out);
  CHECK(out.empty());
  // All bodies at one point: every pair.
  cells.find_pairs(std::vector<v2>(5, v2(1, 1)), std::vector<double>(5, 0.5), out);
  CHECK(out.size() == 10);
  REQUIRE_THROWS_AS(cells.find_pairs({v2(0, 0), v2(std::nan(""), 0)}, {1.0, 1.0}, out), polygrain::numerical_error);
  REQUIRE_THROWS_AS(polygrain::broadphase::cell_list<double>(-1.0), polygrain::invalid_argument);
}
