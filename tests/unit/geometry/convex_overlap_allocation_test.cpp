// SPDX-License-Identifier: MIT
// The narrow phase must not allocate: polygon construction may, convex_overlap of polygons with ≤ 16
// vertices may not. The global allocation functions of the test executable are replaced by counting ones that
// forward to malloc / aligned_alloc and free. Every replaceable form is replaced (plain, array, nothrow, aligned
// and sized), so that no memory can come from one allocator and go back to another: the rest of the suite and the
// runtime (Catch, the sanitizers' own nothrow and aligned forms) see a consistent pair. Before, only
// new(size_t) and two deletes were replaced, and AddressSanitizer reported alloc-dealloc-mismatch at shutdown.
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <new>
#include <vector>

#include "catch.hpp"
#include "polygrain/geometry/convex_overlap.hpp"
#include "polygrain/geometry/polygon.hpp"

namespace {
std::atomic<long> allocations{0};

void* counted_malloc(std::size_t n) noexcept {
  allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(n ? n : 1);
}
void* counted_aligned(std::size_t n, std::align_val_t al) noexcept {
  allocations.fetch_add(1, std::memory_order_relaxed);
  auto const a = static_cast<std::size_t>(al);
  std::size_t const rounded = (n ? n : 1) + a - 1;  // aligned_alloc wants a multiple of the alignment
  return std::aligned_alloc(a, rounded - rounded % a);
}
void* or_throw(void* p) {
  if (p == nullptr) throw std::bad_alloc();
  return p;
}
}  // namespace

// clang-format off
void* operator new(std::size_t n) { return or_throw(counted_malloc(n)); }
void* operator new[](std::size_t n) { return or_throw(counted_malloc(n)); }
void* operator new(std::size_t n, std::nothrow_t const&) noexcept { return counted_malloc(n); }
void* operator new[](std::size_t n, std::nothrow_t const&) noexcept { return counted_malloc(n); }
void* operator new(std::size_t n, std::align_val_t al) { return or_throw(counted_aligned(n, al)); }
void* operator new[](std::size_t n, std::align_val_t al) { return or_throw(counted_aligned(n, al)); }
void* operator new(std::size_t n, std::align_val_t al, std::nothrow_t const&) noexcept {
  return counted_aligned(n, al);
}
void* operator new[](std::size_t n, std::align_val_t al, std::nothrow_t const&) noexcept {
  return counted_aligned(n, al);
}
// malloc and aligned_alloc memory both go back through free.
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::nothrow_t const&) noexcept { std::free(p); }
void operator delete[](void* p, std::nothrow_t const&) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t, std::nothrow_t const&) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t, std::nothrow_t const&) noexcept { std::free(p); }
// clang-format on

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

TEST_CASE("geometry: the counting allocator counts every form of new", "[geometry][overlap]") {
  struct alignas(64) wide {
    double x[8];
  };
  long const before = allocations.load();
  delete new int(1);
  delete[] new int[3];
  delete new (std::nothrow) int(2);
  delete[] new (std::nothrow) int[2];
  auto* w = new wide();  // the aligned form
  bool const aligned = reinterpret_cast<std::uintptr_t>(w) % 64 == 0;
  delete w;
  delete[] new wide[2];
  long const used = allocations.load() - before;
  CHECK(used == 6);
  CHECK(aligned);
}
