// SPDX-License-Identifier: MIT
// Benchmark of the narrow phase: ns per pair of convex_overlap with convex_clipper (the default), with the
// Boost.Geometry reference and with a plain Sutherland–Hodgman area clipper (baseline), on the same 10⁵
// random cell pairs (half shallow, half deep), timed in one run and printed as a table with the ratios.

// Boost.Geometry in the configuration the oracle is tested in (see boost_geometry_overlap.hpp); this is the
// only translation unit of the executable, so the macro cannot clash with another one.
#define BOOST_GEOMETRY_NO_ROBUSTNESS

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "polygrain/geometry/boost_geometry_overlap.hpp"
#include "polygrain/geometry/convex_clipper.hpp"
#include "polygrain/geometry/convex_overlap.hpp"
#include "support/random_cells.hpp"

namespace {

using polygrain::vec2;
using point = vec2<double>;

/// The pairs in one flat vertex array (the layout of a polygon store): a_k = v[off[2k]..off[2k+1]),
/// b_k = v[off[2k+1]..off[2k+2]).
struct pair_store {
  std::vector<point> v;
  std::vector<std::uint32_t> off{0};
  std::size_t size() const { return (off.size() - 1) / 2; }
  point const* a(std::size_t k) const { return v.data() + off[2 * k]; }
  std::size_t na(std::size_t k) const { return off[2 * k + 1] - off[2 * k]; }
  point const* b(std::size_t k) const { return v.data() + off[2 * k + 1]; }
  std::size_t nb(std::size_t k) const { return off[2 * k + 2] - off[2 * k + 1]; }
};

/// Baseline: area only, a clipped by the half-planes of b (Sutherland–Hodgman), relative to a[0], on the stack.
struct sutherland_hodgman_area {
  double operator()(point const* a, std::size_t na, point const* b, std::size_t nb) const {
    point buf[2][40];
    std::size_t n = na;
    for (std::size_t k = 0; k < n; ++k) buf[0][k] = a[k] - a[0];
    int cur = 0;
    for (std::size_t e = 0; e < nb && n > 0; ++e) {
      point const q0 = b[e] - a[0];
      point const edge = b[e + 1 == nb ? 0 : e + 1] - b[e];
      point const* in = buf[cur];
      point* out = buf[1 - cur];
      std::size_t m = 0;
      double d0 = polygrain::cross(edge, point(in[n - 1] - q0));
      for (std::size_t k = 0; k < n; ++k) {  // edge (k−1, k)
        double const d1 = polygrain::cross(edge, point(in[k] - q0));
        point const& p0 = in[k == 0 ? n - 1 : k - 1];
        if ((d0 > 0) != (d1 > 0)) out[m++] = p0 + (d0 / (d0 - d1)) * (in[k] - p0);
        if (d1 > 0) out[m++] = in[k];
        d0 = d1;
      }
      n = m;
      cur = 1 - cur;
    }
    double a2 = 0;
    for (std::size_t k = 0; k < n; ++k) a2 += polygrain::cross(buf[cur][k], buf[cur][k + 1 == n ? 0 : k + 1]);
    return a2 / 2;
  }
};

/// ns per pair of one pass over all pairs; the sum of areas is returned through `checksum` so that the work
/// stays observable.
template <class Area>
double time_pass(pair_store const& s, Area const& area, double& checksum) {
  double sum = 0;
  auto const t0 = std::chrono::steady_clock::now();
  for (std::size_t k = 0; k < s.size(); ++k) sum += area(s.a(k), s.na(k), s.b(k), s.nb(k));
  auto const t1 = std::chrono::steady_clock::now();
  checksum = sum;
  return std::chrono::duration<double, std::nano>(t1 - t0).count() / double(s.size());
}

template <class Strategy>
auto strategy_area(Strategy strategy) {
  return [strategy](point const* a, std::size_t na, point const* b, std::size_t nb) {
    auto const o = strategy(a, na, b, nb);
    return o ? o->area : 0.0;
  };
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

double minimum(std::vector<double> const& v) { return *std::min_element(v.begin(), v.end()); }

}  // namespace

int main(int argc, char** argv) {
  // usage: polygrain_bench_convex_overlap [pairs]   (default 100000)
  char* end = nullptr;
  std::size_t const count = argc > 1 ? std::strtoul(argv[1], &end, 10) : 100000;
  if (argc > 2 || (argc > 1 && (end == argv[1] || *end != '\0' || count == 0))) {
    std::fprintf(stderr, "usage: %s [pairs]   (a positive number of polygon pairs, default 100000)\n", argv[0]);
    return 2;
  }
  auto const pairs = polygrain_test::random_pairs(20240601, count);
  pair_store store;
  std::size_t vertices = 0;
  for (auto const& p : pairs) {
    for (auto const* c : {&p.a, &p.b}) {
      store.v.insert(store.v.end(), c->begin(), c->end());
      store.off.push_back(std::uint32_t(store.v.size()));
      vertices += c->size();
    }
  }
  std::printf(
      "convex_overlap benchmark: %zu pairs (half shallow 0.5-2 %%, half deep 5-30 %%), %.2f vertices per cell\n", count,
      double(vertices) / double(2 * count));

  polygrain::geometry::convex_clipper const clipper{};
  polygrain::geometry::boost_geometry_overlap const oracle{};
  auto const clip = strategy_area(clipper);
  auto const bg = strategy_area(oracle);
  sutherland_hodgman_area const sh{};
  // Rounds interleave the strategies, so that a load change on the machine hits all of them alike, and the
  // ratio is taken within each round. A round: the fast ones 3 passes each (best kept), the reference one pass.
  // The warm start (geometry/clip_features.hpp) on pairs that have not moved since their features were recorded:
  // the engine's common case, and the lower bound of what it buys.
  std::vector<polygrain::geometry::clip_features<double>> features(store.size());
  for (std::size_t k = 0; k < store.size(); ++k)
    (void)clipper(store.a(k), store.na(k), store.b(k), store.nb(k), features[k], false);
  std::size_t warm_pair = 0;
  auto const warm = [&](point const* a, std::size_t na, point const* b, std::size_t nb) {
    auto const o = clipper(a, na, b, nb, features[warm_pair], true);
    warm_pair = warm_pair + 1 == store.size() ? 0 : warm_pair + 1;
    return o ? o->area : 0.0;
  };
  int const rounds = 7;
  std::vector<double> t_clip, t_warm, t_sh, t_bg, ratio_bg, ratio_sh, ratio_warm;
  double sum_clip = 0, sum_warm = 0, sum_sh = 0, sum_bg = 0;
  for (int r = 0; r < rounds; ++r) {
    double c = 1e300, h = 1e300, w = 1e300;
    for (int i = 0; i < 3; ++i) c = std::min(c, time_pass(store, clip, sum_clip));
    for (int i = 0; i < 3; ++i) w = std::min(w, time_pass(store, warm, sum_warm));
    t_warm.push_back(w), ratio_warm.push_back(c / w);
    for (int i = 0; i < 3; ++i) h = std::min(h, time_pass(store, sh, sum_sh));
    double const g = time_pass(store, bg, sum_bg);
    t_clip.push_back(c), t_sh.push_back(h), t_bg.push_back(g);
    ratio_bg.push_back(g / c), ratio_sh.push_back(c / h);
  }

  std::printf("\n%-42s %11s %11s %16s\n", "strategy (ns per pair)", "median", "min", "sum of areas");
  auto row = [](char const* name, std::vector<double> const& t, double sum) {
    std::printf("%-42s %11.1f %11.1f %16.9f\n", name, median(t), minimum(t), sum);
  };
  row("convex_clipper (full overlap<double>)", t_clip, sum_clip);
  row("convex_clipper, warm (features reused)", t_warm, sum_warm);
  row("Sutherland-Hodgman baseline (area only)", t_sh, sum_sh);
  row("boost_geometry_overlap (full overlap<double>)", t_bg, sum_bg);
  std::printf("\nratios within a round, median (min..max) over %d rounds:\n", rounds);
  std::printf("  boost_geometry_overlap / convex_clipper   %6.1fx (%.1f..%.1f)\n", median(ratio_bg), minimum(ratio_bg),
              *std::max_element(ratio_bg.begin(), ratio_bg.end()));
  std::printf("  convex_clipper / Sutherland-Hodgman       %6.2fx (%.2f..%.2f)\n", median(ratio_sh), minimum(ratio_sh),
              *std::max_element(ratio_sh.begin(), ratio_sh.end()));
  std::printf("  convex_clipper full / warm                %6.2fx (%.2f..%.2f)\n", median(ratio_warm),
              minimum(ratio_warm), *std::max_element(ratio_warm.begin(), ratio_warm.end()));
  std::printf("targets: convex_clipper <= 100 ns/pair (median): %s; >= 40x faster than Boost.Geometry: %s\n",
              median(t_clip) <= 100 ? "met" : "MISSED", median(ratio_bg) >= 40 ? "met" : "MISSED");
  return 0;
}
