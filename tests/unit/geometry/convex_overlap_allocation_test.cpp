// SPDX-License-Identifier: MIT
// The narrow phase must not allocate: polygon construction may, convex_overlap of polygons with ≤ 16
// vertices may not. The global operator new of the test executable is replaced by a counting one (it
// forwards to malloc, so the rest of the suite is unaffected).
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <vector>

#include "catch.hpp"
#include "polygrain/geometry/convex_overlap.hpp"
#include "polygrain/geometry/polygon.hpp"

namespace {
std::atomic<long> allocations{0};
}

void* operator new(std::size_t n) {
  allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

using polygrain::vec2;
using v2 = vec2<double>;

TEST_CASE("geometry: convex_overlap does not allocate for polygons of up to 16 vertices", "[geometry][overlap]") {
  auto regular = [](int n, double r, v2 c, double phase) {
    std::vector<v2> p;
    for (int k = 0; k < n; ++k) p.push_back(c + r * v2(std::cos(phase + 2 * M_PI * k / n), std::sin(phase + 2 * M_PI * k / n)));
    return polygrain::geometry::polygon<double>(p);
  };
  for (int n : {3, 6, 12, 16}) {
    auto const a = regular(n, 1.0, v2(0, 0), 0.1), b = regular(n, 0.9, v2(1.2, 0.3), 0.7);
    auto const wa = a.world_vertices(), wb = b.world_vertices();
    long const before = allocations.load();
    double area = 0;
    for (int rep = 0; rep < 100; ++rep) {
      auto const o = polygrain::geometry::convex_overlap(wa, wb);
      area += o ? o->area : 0;
      auto const inside = polygrain::geometry::convex_overlap(wa, wa);  // containment path
      area += inside ? inside->area : 0;
    }
    long const used = allocations.load() - before;  // read before CAPTURE, which allocates
    CAPTURE(n);
    CHECK(used == 0);
    CHECK(area > 0);
  }
  // Beyond the inline capacity it still works (and may allocate).
  auto const big_a = regular(40, 1.0, v2(0, 0), 0), big_b = regular(40, 1.0, v2(0.5, 0), 0.05);
  auto const o = polygrain::geometry::convex_overlap(big_a.world_vertices(), big_b.world_vertices());
  REQUIRE(o);
  CHECK(o->crossing_count() == 2);
}
