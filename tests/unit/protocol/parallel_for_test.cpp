// SPDX-License-Identifier: MIT
// parallel_for: every index exactly once for any thread count, the lowest failing index's exception rethrown.
#include <atomic>
#include <stdexcept>
#include <vector>

#include "catch.hpp"
#include "polygrain/core/error.hpp"
#include "polygrain/protocol/parallel_for.hpp"

using polygrain::protocol::parallel_for;

TEST_CASE("parallel_for: every index runs exactly once, whatever the thread count", "[protocol]") {
  for (unsigned threads : {1u, 2u, 3u, 8u, 64u}) {
    std::vector<std::atomic<int>> hits(257);
    parallel_for(hits.size(), threads, [&](std::size_t k) { hits[k].fetch_add(1); });
    for (auto const& h : hits) CHECK(h.load() == 1);
  }
  parallel_for(0, 4, [](std::size_t) { FAIL("no index to run"); });
}

TEST_CASE("parallel_for: an exception stops the loop and the lowest failing index is rethrown", "[protocol]") {
  for (unsigned threads : {1u, 4u}) {
    auto body = [](std::size_t k) {
      if (k == 3 || k == 5) throw std::runtime_error("index " + std::to_string(k));
    };
    CHECK_THROWS_WITH(parallel_for(6, threads, body), "index 3");
  }
  CHECK_THROWS_AS(parallel_for(3, 0, [](std::size_t) {}), polygrain::invalid_argument);
}
