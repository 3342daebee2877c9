// SPDX-License-Identifier: MIT
// The sliding fraction n_s at a Coulomb tolerance (analysis::contact_statistics::from_records_coulomb): a contact
// slides when |ft_elastic| ≥ (1 − tol)·μ·F_n^e, counted over the interior bodies or over all of them (count_all),
// on a hand-built contact list with a known answer. The count at tol = 1e-9 is the law's own flag.
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "catch.hpp"
#include "polygrain/analysis/contact_statistics.hpp"
#include "polygrain/core/error.hpp"

using polygrain::analysis::contact_statistics;
using record = polygrain::engine::contact_record<double>;

namespace {

record make(std::uint32_t i, std::uint32_t j, double fn_e, double ft_e, bool flag) {
  record r;
  r.geometry.normal = r.geometry.tangent = r.geometry.point = r.geometry.branch_i = r.geometry.branch_j =
      polygrain::vec2<double>::Zero();
  r.key = polygrain::contact::make_pair_key(i, j);
  r.force.fn_elastic = r.force.fn = fn_e;
  r.force.ft_elastic = ft_e;
  r.force.ft = ft_e + 0.7;  // a viscous part: the test must read the elastic part only
  r.force.sliding = flag;
  return r;
}

// Bodies 0–5; 4 and 5 are on the contour. μ = 0.5 and F_n^e = 10: the cap is 5. The Coulomb ratio |ft_e|/cap of
// each contact, and the law's flag, as a relaxed state would have them:
std::vector<record> const contacts{
    make(0, 1, 10, 5.0, true),      // 1        on the cap
    make(1, 2, 10, -4.999, false),  // 0.9998   within 1e-3 of it
    make(2, 3, 10, 4.96, false),    // 0.992    within 1e-2
    make(0, 4, 10, 4.0, false),     // 0.8      one interior end
    make(3, 4, 10, -5.0, true),     // 1        one interior end
    make(4, 5, 10, 5.0, true),      // 1        contour–contour: not counted over the interior
};
std::vector<bool> const on_contour{false, false, false, false, true, true};

}  // namespace

TEST_CASE("contact statistics: n_s at Coulomb tolerances over the interior bodies", "[analysis][sliding_tolerance]") {
  // Interior ends: 2 + 2 + 2 + 1 + 1 = 8 over Np = 4 bodies.
  auto const flag = contact_statistics::from_records(contacts, on_contour);
  CHECK(flag.counted_bodies == 4);
  CHECK(flag.contact_ends == 8);
  CHECK(flag.sliding_ends == 3);  // 0-1 twice, 3-4 once
  struct expected {
    double tol;
    std::size_t sliding_ends;
  };
  for (auto const e : {expected{1e-9, 3}, expected{0.0, 3}, expected{1e-3, 5}, expected{1e-2, 7}, expected{0.25, 8}}) {
    CAPTURE(e.tol);
    auto const s = contact_statistics::from_records_coulomb(contacts, on_contour, 0.5, e.tol);
    CHECK(s.counted_bodies == 4);
    CHECK(s.contact_ends == 8);
    CHECK(s.sliding_ends == e.sliding_ends);
    CHECK(s.sliding_fraction() == Approx(double(e.sliding_ends) / 8));
    CHECK(s.coordination() == Approx(2.0));
  }
}

TEST_CASE("contact statistics: n_s at Coulomb tolerances over all bodies", "[analysis][sliding_tolerance]") {
  auto const all = contact_statistics::count_all(on_contour.size());
  REQUIRE(all.size() == 6);
  // Every contact has two counted ends: 12 over 6 bodies; sliding ends are twice the sliding contacts.
  auto const flag = contact_statistics::from_records(contacts, all);
  CHECK(flag.counted_bodies == 6);
  CHECK(flag.contact_ends == 12);
  CHECK(flag.sliding_ends == 6);  // 0-1, 3-4, 4-5
  CHECK(flag.sliding_fraction() == Approx(0.5));
  auto const at = [&](double tol) { return contact_statistics::from_records_coulomb(contacts, all, 0.5, tol); };
  CHECK(at(1e-9).sliding_ends == 6);
  CHECK(at(1e-3).sliding_ends == 8);
  CHECK(at(1e-2).sliding_ends == 10);
  CHECK(at(1e-2).sliding_fraction() == Approx(10.0 / 12));
  CHECK(at(0.25).sliding_ends == 12);
  CHECK(at(1e-2).coordination() == Approx(2.0));
}

TEST_CASE("contact statistics: the Coulomb count's edge cases and errors", "[analysis][sliding_tolerance]") {
  double const inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  // μ = ∞ (Calvetti): nothing slides. A smaller μ moves every contact onto its cap.
  CHECK(contact_statistics::from_records_coulomb(contacts, on_contour, inf, 1e-2).sliding_ends == 0);
  CHECK(contact_statistics::from_records_coulomb(contacts, on_contour, 0.4, 1e-9).sliding_ends == 8);
  // A zero cap (F_n^e ≤ 0) counts as sliding, as the law flags it.
  std::vector<record> const zero{make(0, 1, 0.0, 0.0, true), make(1, 2, -1.0, 0.0, true)};
  CHECK(contact_statistics::from_records_coulomb(zero, std::vector<bool>(3, false), 0.5, 1e-9).sliding_ends == 4);
  // Bad μ and tolerances, non-finite elastic forces of counted contacts, bad body indices.
  CHECK_THROWS_AS(contact_statistics::from_records_coulomb(contacts, on_contour, -0.1, 1e-3),
                  polygrain::invalid_argument);
  CHECK_THROWS_AS(contact_statistics::from_records_coulomb(contacts, on_contour, nan, 1e-3),
                  polygrain::invalid_argument);
  CHECK_THROWS_AS(contact_statistics::from_records_coulomb(contacts, on_contour, 0.5, 1.0),
                  polygrain::invalid_argument);
  CHECK_THROWS_AS(contact_statistics::from_records_coulomb(contacts, on_contour, 0.5, -1e-3),
                  polygrain::invalid_argument);
  auto bad = contacts;
  bad[0].force.ft_elastic = nan;
  CHECK_THROWS_AS(contact_statistics::from_records_coulomb(bad, on_contour, 0.5, 1e-3), polygrain::invalid_argument);
  bad = contacts;
  bad[5].force.ft_elastic = nan;  // contour–contour: not counted, not looked at
  CHECK(contact_statistics::from_records_coulomb(bad, on_contour, 0.5, 1e-3).sliding_ends == 5);
  CHECK_THROWS_AS(contact_statistics::from_records_coulomb(contacts, std::vector<bool>(5, false), 0.5, 1e-3),
                  polygrain::invalid_argument);
}
