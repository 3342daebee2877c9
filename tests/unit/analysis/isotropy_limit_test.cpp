// SPDX-License-Identifier: MIT
// analysis::isotropy_limit: the walk up in q/p with both criteria (a < 0.01 and |α| < 0.02), on synthetic states
// whose crossings are known by hand.
#include <cmath>
#include <vector>

#include "catch.hpp"
#include "polygrain/analysis/isotropy_limit.hpp"
#include "polygrain/core/error.hpp"

using limit = polygrain::analysis::isotropy_limit<double>;

TEST_CASE("isotropy_limit: a fails first, interpolated where a reaches 0.01", "[analysis][isotropy]") {
  // a crosses 0.01 halfway between 0.2 (a = 0.005) and 0.3 (a = 0.015); α stays small.
  auto const L = limit::from({0.0, 0.1, 0.2, 0.3, 0.4}, {0.0, 0.002, 0.005, 0.015, 0.05}, {0.0, 0.01, -0.01, 0.015, 0.1});
  CHECK(L.reached);
  CHECK(L.failed_by == "a");
  CHECK(L.last_isotropic == 0.2);
  CHECK(L.first_departed == 0.3);
  CHECK(L.interpolated == Approx(0.25).margin(1e-15));
  CHECK(L.states == 5);
}

TEST_CASE("isotropy_limit: a negative alpha departing crosses -0.02", "[analysis][isotropy]") {
  // α: −0.01 at 0.2, −0.04 at 0.4: reaches −0.02 one third of the way.
  auto const L = limit::from({0.4, 0.0, 0.2}, {0.0, 0.0, 0.0}, {-0.04, 0.0, -0.01});  // unsorted on purpose
  CHECK(L.failed_by == "alpha");
  CHECK(L.last_isotropic == 0.2);
  CHECK(L.interpolated == Approx(0.2 + 0.2 / 3).epsilon(1e-14));
}

TEST_CASE("isotropy_limit: when both fail, the earlier crossing is the limit", "[analysis][isotropy]") {
  // Between 0.3 and 0.5: a (0 → 0.04) crosses 0.01 at 0.35, α (0 → 0.03) crosses 0.02 at 0.4333.
  auto const L = limit::from({0.0, 0.3, 0.5}, {0.0, 0.0, 0.04}, {0.0, 0.0, 0.03});
  CHECK(L.failed_by == "a and alpha");
  CHECK(L.interpolated == Approx(0.35).epsilon(1e-14));
}

TEST_CASE("isotropy_limit: every state isotropic gives a lower bound, the lowest failing gives itself",
          "[analysis][isotropy]") {
  auto const all = limit::from({0.0, 0.1, 0.2}, {0.0, 0.001, 0.009}, {0.0, 0.019, -0.019});
  CHECK_FALSE(all.reached);
  CHECK(all.interpolated == 0.2);
  CHECK(std::isnan(all.first_departed));
  auto const first = limit::from({0.1, 0.2}, {0.02, 0.03}, {0.0, 0.0});
  CHECK(first.reached);
  CHECK(first.interpolated == 0.1);
  CHECK(std::isnan(first.last_isotropic));
  // The thresholds are strict: a state exactly at a = 0.01 is not isotropic.
  CHECK(limit::from({0.0, 0.1}, {0.0, 0.01}, {0.0, 0.0}).interpolated == Approx(0.1));
}

TEST_CASE("isotropy_limit: bad input is refused with what is wrong", "[analysis][isotropy]") {
  using polygrain::invalid_argument;
  CHECK_THROWS_AS(limit::from({}, {}, {}), invalid_argument);
  CHECK_THROWS_WITH(limit::from({0.0, 0.1}, {0.0}, {0.0, 0.0}), Catch::Contains("2 values of q/p but 1 of a"));
  CHECK_THROWS_WITH(limit::from({0.0, 0.1}, {0.0, std::nan("")}, {0.0, 0.0}), Catch::Contains("state 1 is not finite"));
  CHECK_THROWS_WITH(limit::from({0.0}, {0.0}, {0.0}, 0.0, 0.02), Catch::Contains("thresholds must be finite and > 0"));
}
