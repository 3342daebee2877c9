// SPDX-License-Identifier: MIT
// Table I of the paper (corrected): stress-increment directions, principal components and loading modes.
#include <cmath>

#include "catch.hpp"
#include "polygrain/protocol/loading_mode.hpp"
#include "polygrain/protocol/stress_increment.hpp"

using polygrain::protocol::loading_mode;
using polygrain::protocol::principal_loading_mode;
using inc = polygrain::protocol::stress_increment<double>;

TEST_CASE("protocol: Table I rows, with 135° and 315° corrected", "[protocol][table1]") {
  double const m = 2;
  auto const s0 = inc::from_direction(0, m);
  CHECK((s0.dp > 0 && s0.dq == 0));
  auto const s45 = inc::from_direction(45, m);
  CHECK((s45.dsigma1 > 0 && s45.dsigma3 == 0));  // exactly zero
  auto const s90 = inc::from_direction(90, m);
  CHECK((s90.dp == 0 && s90.dq > 0));
  auto const s135 = inc::from_direction(135, m);
  CHECK((s135.dsigma1 == 0 && s135.dsigma3 < 0));  // lateral stretching (paper: "loading", docs/model.md erratum 6)
  CHECK(principal_loading_mode(135.0) == loading_mode::lateral_stretching);
  auto const s180 = inc::from_direction(180, m);
  CHECK((s180.dp < 0 && s180.dq == 0));
  auto const s225 = inc::from_direction(225, m);
  CHECK((s225.dsigma1 < 0 && s225.dsigma3 == 0));
  auto const s270 = inc::from_direction(270, m);
  CHECK((s270.dp == 0 && s270.dq < 0));
  auto const s315 = inc::from_direction(315, m);
  CHECK((s315.dsigma1 == 0 && s315.dsigma3 > 0));  // lateral loading
  CHECK(principal_loading_mode(315.0) == loading_mode::lateral_loading);
  CHECK(principal_loading_mode(-45.0) == loading_mode::lateral_loading);
  CHECK(principal_loading_mode(720.0) == loading_mode::isotropic_compression);
}

TEST_CASE("protocol: stress increments are consistent in every direction", "[protocol]") {
  for (double theta = 0; theta < 360; theta += 7.5) {
    auto const s = inc::from_direction(theta, 1.5);
    CAPTURE(theta);
    CHECK(s.magnitude() == Approx(1.5));
    CHECK(s.direction_degrees() == Approx(theta).margin(1e-12));
    CHECK(s.dsigma1 == Approx(s.dp + s.dq));
    CHECK(s.dsigma3 == Approx(s.dp - s.dq));
    auto const back = inc::from_principal(s.dsigma1, s.dsigma3);
    CHECK(back.dp == Approx(s.dp).margin(1e-15));
    CHECK(back.dq == Approx(s.dq).margin(1e-15));
  }
  // Direction cosines from the exact table agree with cos/sin to 1 ulp.
  CHECK(inc::from_direction(45, 1).dp == Approx(std::cos(M_PI / 4)).epsilon(1e-15));
}

TEST_CASE("protocol: bad directions and magnitudes are rejected", "[protocol]") {
  REQUIRE_THROWS_WITH(inc::from_direction(std::nan(""), 1), Catch::Matchers::Contains("finite direction"));
  REQUIRE_THROWS_WITH(inc::from_direction(0, -1), Catch::Matchers::Contains("|dσ| = -1"));
  REQUIRE_THROWS_WITH(principal_loading_mode(10.0), Catch::Matchers::Contains("multiple of 45°, got 10"));
}
