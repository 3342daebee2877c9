// SPDX-License-Identifier: MIT
// contact_statistics: coordination number over interior bodies (each contact counted for both of its bodies)
// and the sliding fraction, on hand-built records.
#include <cstdint>
#include <vector>

#include "catch.hpp"
#include "polygrain/analysis/contact_statistics.hpp"
#include "polygrain/core/error.hpp"

using polygrain::analysis::contact_statistics;
using record = polygrain::engine::contact_record<double>;

namespace {
record make(std::uint32_t i, std::uint32_t j, bool sliding) {
  record r;
  // contact_geometry's Eigen members are not zeroed by `{}` (Eigen's default constructor leaves them
  // uninitialised): set them, so that copying the record reads no indeterminate values.
  r.geometry.normal = r.geometry.tangent = r.geometry.point = r.geometry.branch_i = r.geometry.branch_j =
      polygrain::vec2<double>::Zero();
  r.key = polygrain::contact::make_pair_key(i, j);
  r.force.sliding = sliding;
  return r;
}
}  // namespace

TEST_CASE("analysis: coordination number counts each contact for both interior bodies", "[analysis]") {
  // Bodies 0..4; 4 is on the contour. Contacts: 0-1, 1-2 (sliding), 2-0, 0-3, 3-4 (sliding), 2-4.
  std::vector<record> const rs = {make(0, 1, false), make(1, 2, true),  make(0, 2, false),
                                  make(0, 3, false), make(3, 4, true), make(2, 4, false)};
  std::vector<bool> const on_contour = {false, false, false, false, true};
  auto const s = contact_statistics::from_records(rs, on_contour);
  CHECK(s.counted_bodies == 4);
  // Ends on interior bodies: 0:3, 1:2, 2:3, 3:2 = 10 (the two ends on body 4 are not counted).
  CHECK(s.contact_ends == 10);
  CHECK(s.sliding_ends == 3);  // 1-2 twice, 3-4 once
  CHECK(s.coordination() == Approx(2.5));
  CHECK(s.sliding_fraction() == Approx(0.3));
  // With nobody excluded: 12 ends over 5 bodies, 4 sliding ends.
  std::vector<std::uint8_t> const none(5, 0);
  auto const all = contact_statistics::from_records(rs, none);
  CHECK(all.coordination() == Approx(12.0 / 5));
  CHECK(all.sliding_fraction() == Approx(4.0 / 12));
}

TEST_CASE("analysis: contact statistics of empty inputs and bad indices", "[analysis]") {
  std::vector<record> const empty;
  auto const s = contact_statistics::from_records(empty, std::vector<bool>{true, true});
  CHECK(s.counted_bodies == 0);
  CHECK(s.coordination() == 0);
  CHECK(s.sliding_fraction() == 0);
  std::vector<record> const rs = {make(0, 7, false)};
  REQUIRE_THROWS_WITH(contact_statistics::from_records(rs, std::vector<bool>(3, false)),
                      Catch::Matchers::Contains("names body 7"));
}
