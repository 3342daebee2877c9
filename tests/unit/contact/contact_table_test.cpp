// SPDX-License-Identifier: MIT
// contact_table: canonical pair keys, the O(n) merge that carries histories (persisting keys keep theirs,
// new keys start fresh, vanished keys are dropped), input validation, and 0 bytes for an empty history.
#include "polygrain/contact/contact_table.hpp"

#include <cstdint>
#include <type_traits>
#include <vector>

#include "catch.hpp"
#include "polygrain/contact/frictionless_law.hpp"
#include "polygrain/contact/paper_law.hpp"
#include "polygrain/core/error.hpp"

namespace pc = polygrain::contact;
using Catch::Matchers::Contains;
using pc::make_pair_key;

namespace {
struct counter_history {
  int value = 0;
  double weight = 0;
};
}  // namespace

TEST_CASE("contact: pair keys are canonical and sort by (i, j)", "[contact][contact_table]") {
  CHECK(make_pair_key(3, 7) == make_pair_key(7, 3));
  CHECK(pc::first_of(make_pair_key(7, 3)) == 3u);
  CHECK(pc::second_of(make_pair_key(7, 3)) == 7u);
  CHECK(make_pair_key(1, 0xffffffffu) < make_pair_key(2, 3));
  CHECK(make_pair_key(2, 3) < make_pair_key(2, 4));
  CHECK(pc::second_of(make_pair_key(0, 0xfffffffeu)) == 0xfffffffeu);
}

TEST_CASE("contact: contact_table carries histories across updates", "[contact][contact_table]") {
  pc::contact_table<counter_history> table;
  CHECK(table.size() == 0);
  table.update({make_pair_key(0, 1), make_pair_key(0, 2), make_pair_key(1, 3)});
  REQUIRE(table.size() == 3);
  for (std::size_t c = 0; c < table.size(); ++c) {
    CHECK(table.history(c).value == 0);  // fresh
    table.history(c).value = int(10 + c);
    table.history(c).weight = 0.5 * double(c);
  }
  // (0,1) ends, (0,2) and (1,3) persist, (2,5) and (0,0xff..) are new; the merge is by key, not by position.
  table.update({make_pair_key(0, 2), make_pair_key(1, 3), make_pair_key(2, 5)});
  REQUIRE(table.size() == 3);
  CHECK(table.key(0) == make_pair_key(0, 2));
  CHECK(table.history(0).value == 11);
  CHECK(table.history(0).weight == 0.5);
  CHECK(table.history(1).value == 12);
  CHECK(table.history(1).weight == 1.0);
  CHECK(table.history(2).value == 0);
  CHECK(table.history(2).weight == 0);
  // A pair that separated and touches again is a fresh contact.
  table.update({make_pair_key(0, 1), make_pair_key(2, 5)});
  CHECK(table.history(0).value == 0);
  CHECK(table.history(1).value == 0);
  table.history(1).value = 99;
  // Emptying and an identical update.
  table.update({make_pair_key(0, 1), make_pair_key(2, 5)});
  CHECK(table.history(1).value == 99);
  table.update({});
  CHECK(table.size() == 0);
  table.update({make_pair_key(2, 5)});
  CHECK(table.history(0).value == 0);
}

TEST_CASE("contact: contact_table merge matches a map on a long random sequence", "[contact][contact_table]") {
  pc::contact_table<counter_history> table;
  std::vector<int> alive_since(64 * 64, -1);  // reference: step at which each pair's current contact began
  std::uint32_t state = 12345;
  auto rnd = [&] { return state = state * 1664525u + 1013904223u; };
  for (int step = 0; step < 200; ++step) {
    std::vector<pc::pair_key> keys;
    for (std::uint32_t i = 0; i < 64; ++i)
      for (std::uint32_t j = i + 1; j < 64; j += 1 + (rnd() >> 29)) {
        bool const persist = alive_since[i * 64 + j] >= 0 && (rnd() >> 28) != 0;  // 15/16 survive
        bool const born = alive_since[i * 64 + j] < 0 && (rnd() >> 27) == 0;
        if (persist || born) keys.push_back(make_pair_key(i, j));
      }
    std::vector<int> next(64 * 64, -1);
    for (auto k : keys) {
      auto const idx = pc::first_of(k) * 64 + pc::second_of(k);
      next[idx] = alive_since[idx] >= 0 ? alive_since[idx] : step;
    }
    alive_since = next;
    table.update(keys);
    REQUIRE(table.size() == keys.size());
    for (std::size_t c = 0; c < table.size(); ++c) {
      auto const idx = pc::first_of(table.key(c)) * 64 + pc::second_of(table.key(c));
      if (table.history(c).value == 0) table.history(c).value = step + 1;  // stamp fresh contacts with now
      CAPTURE(step, c);
      REQUIRE(table.history(c).value == alive_since[idx] + 1);
    }
  }
}

TEST_CASE("contact: contact_table rejects unsorted or duplicate keys and stays unchanged", "[contact][contact_table]") {
  pc::contact_table<counter_history> table;
  table.update({make_pair_key(0, 1), make_pair_key(2, 3)});
  table.history(0).value = 7;
  CHECK_THROWS_AS(table.update({make_pair_key(2, 3), make_pair_key(0, 1)}), polygrain::invalid_argument);
  CHECK_THROWS_WITH(table.update({make_pair_key(2, 3), make_pair_key(0, 1)}), Contains("sorted"));
  CHECK_THROWS_WITH(table.update({make_pair_key(0, 1), make_pair_key(4, 5), make_pair_key(4, 5)}),
                    Contains("unique") && Contains("(4, 5)"));
  REQUIRE(table.size() == 2);
  CHECK(table.history(0).value == 7);
}

TEST_CASE("contact: an empty history costs 0 bytes per contact", "[contact][contact_table]") {
  using free_table = pc::contact_table<pc::frictionless_law<double>::history_type>;
  using paper_table = pc::contact_table<pc::paper_law<double>::history_type>;
  static_assert(free_table::history_bytes_per_contact() == 0);
  static_assert(pc::contact_table<pc::empty_history>::history_bytes_per_contact() == 0);
  static_assert(paper_table::history_bytes_per_contact() == sizeof(double));
  static_assert(pc::contact_table<pc::paper_law<float>::history_type>::history_bytes_per_contact() == 4);
  static_assert(std::is_empty_v<pc::frictionless_law<float>::history_type>);
  // It still behaves as a table: keys merge, history(c) is a usable (stateless) object.
  free_table table;
  table.update({make_pair_key(0, 1), make_pair_key(1, 2)});
  table.update({make_pair_key(1, 2), make_pair_key(2, 3)});
  REQUIRE(table.size() == 2);
  CHECK(table.key(1) == make_pair_key(2, 3));
  auto const law = pc::make_frictionless_law(1.0, 0.0);
  pc::contact_geometry<double> g;
  g.area = 0.5;
  g.length = 1;
  CHECK(law(g, {}, table.history(0), 0.1).fn == 0.5);
}
