// SPDX-License-Identifier: MIT
// The warm start of convex_clipper (geometry/clip_features.hpp): while the relative motion since the features were
// recorded moves no vertex by half their slack, the warm clip equals the full one bit for bit: area, centroid,
// contact line and every crossing. Random convex pairs (shallow and deep, sharing an edge, separated), moved by
// random rigid motions drawn right up to the slack; and the rules that make the cache safe to hand back.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

#include "catch.hpp"
#include "polygrain/geometry/clip_features.hpp"
#include "polygrain/geometry/convex_clipper.hpp"

using polygrain::vec2;
using v2 = vec2<double>;
using ring = std::vector<v2>;
using features = polygrain::geometry::clip_features<double>;
using polygrain::geometry::convex_clipper;

namespace {

// A convex CCW polygon: n points at sorted random angles on an ellipse, about the origin (the body frame).
ring random_convex(std::mt19937_64& rng, int n, double rx, double ry) {
  std::uniform_real_distribution<double> u(0, 2 * M_PI);
  std::vector<double> angles(static_cast<std::size_t>(n));
  for (auto& a : angles) a = u(rng);
  std::sort(angles.begin(), angles.end());
  ring r;
  for (double a : angles) r.push_back(v2(rx * std::cos(a), ry * std::sin(a)));
  return r;
}

ring placed(ring const& body, v2 const& x, double theta) {
  double const c = std::cos(theta), s = std::sin(theta);
  ring w;
  for (auto const& p : body) w.push_back(x + v2(c * p.x() - s * p.y(), s * p.x() + c * p.y()));
  return w;
}

double radius(ring const& body) {
  double r = 0;
  for (auto const& p : body) r = std::max(r, p.norm());
  return r;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool same_bits(v2 const& a, v2 const& b) { return same_bits(a.x(), b.x()) && same_bits(a.y(), b.y()); }

template <class O>
bool identical(O const& cold, O const& warm) {
  if (bool(cold) != bool(warm)) return false;
  if (!cold) return true;
  if (!same_bits(cold->area, warm->area) || !same_bits(cold->centroid, warm->centroid) ||
      !same_bits(cold->contact_line, warm->contact_line) || cold->line_kind != warm->line_kind ||
      cold->points.size() != warm->points.size())
    return false;
  for (std::size_t k = 0; k < cold->points.size(); ++k)
    if (!same_bits(cold->points[k], warm->points[k])) return false;
  return true;
}

// The engine's bound (simulation::motion_bound) of how far a vertex of one polygon moves relative to the other.
double motion_bound(v2 const& d0, double ta0, double tb0, v2 const& d1, double ta1, double tb1, double r) {
  auto l1 = [](v2 const& v) { return std::abs(v.x()) + std::abs(v.y()); };
  double const dta = ta1 - ta0, dtb = tb1 - tb0, reach = std::max(l1(d0), l1(d1));
  return l1(v2(d1 - d0)) + std::max(std::abs(dta), std::abs(dtb)) * reach + std::abs(dta - dtb) * r +
         8 * 2.220446049250313e-16 * (l1(d1) + r + reach);
}

}  // namespace

TEST_CASE("clip_features: the warm clip equals the full clip bit for bit within the slack",
          "[geometry][overlap][warm]") {
  std::mt19937_64 rng(20261217);
  std::uniform_real_distribution<double> u(0, 1);
  convex_clipper const clip{};
  std::size_t compared = 0, reused = 0, overlapping = 0, separated = 0;
  for (int pair = 0; pair < 600; ++pair) {
    ring const a = random_convex(rng, 3 + int(u(rng) * 10), 0.5 + 0.5 * u(rng), 0.5 + 0.5 * u(rng));
    ring const b = random_convex(rng, 3 + int(u(rng) * 10), 0.5 + 0.5 * u(rng), 0.5 + 0.5 * u(rng));
    double const r = std::max(radius(a), radius(b));
    // Centres 0.4 … 1.1 of the two radii apart: deep, shallow and separated pairs.
    double const phi = 2 * M_PI * u(rng), gap = (0.4 + 0.7 * u(rng)) * (radius(a) + radius(b));
    v2 const xa(3 * u(rng), 3 * u(rng));
    v2 xb = xa + gap * v2(std::cos(phi), std::sin(phi));
    double ta = 2 * M_PI * u(rng), tb = 2 * M_PI * u(rng);
    features f;
    v2 d0 = xa - xb;
    double ta0 = ta, tb0 = tb;
    {
      ring const wa = placed(a, xa, ta), wb = placed(b, xb, tb);
      (void)clip(wa.data(), wa.size(), wb.data(), wb.size(), f, false);
      REQUIRE(f.fresh);
    }
    for (int step = 0; step < 40; ++step) {
      // A random motion of b, scaled so that the bound lands anywhere in (0, slack) half the time: the cases
      // at the edge of the certificate are the ones worth trying.
      double const reach = std::isfinite(f.slack) ? f.slack : 1e-3;
      double const scale = reach * (u(rng) < 0.5 ? 0.05 : 2.0) * u(rng);
      v2 const dx = scale * v2(u(rng) - 0.5, u(rng) - 0.5);
      double const dtb = scale * (u(rng) - 0.5) / (r + 1), dta = scale * (u(rng) - 0.5) / (r + 1);
      xb += dx;
      ta += dta;
      tb += dtb;
      ring const wa = placed(a, xa, ta), wb = placed(b, xb, tb);
      auto const cold = clip(wa.data(), wa.size(), wb.data(), wb.size());
      bool const reuse = 2 * motion_bound(d0, ta0, tb0, xa - xb, ta, tb, r) < f.slack;
      auto const warm = clip(wa.data(), wa.size(), wb.data(), wb.size(), f, reuse);
      INFO("pair " << pair << " step " << step << " reuse " << reuse << " slack " << f.slack);
      REQUIRE(identical(cold, warm));
      ++compared;
      if (reuse && !f.fresh) {
        ++reused;
        if (f.state == features::kind::separated) ++separated;
        if (warm) ++overlapping;
      }
      if (f.fresh) d0 = xa - xb, ta0 = ta, tb0 = tb;
    }
  }
  // The warm path must actually have been taken, on overlapping and on separated pairs.
  CHECK(compared == 24000);
  CHECK(reused > compared / 4);  // measured: 8092 of 24000, 6751 overlapping, 1341 separated
  CHECK(overlapping > 1000);
  CHECK(separated > 100);
}

TEST_CASE("clip_features: what the cache holds and when it is refused", "[geometry][overlap][warm]") {
  convex_clipper const clip{};
  ring const a = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  ring const b = {{0.98, 0.2}, {1.9, 0.2}, {1.9, 0.8}, {0.98, 0.8}};  // a shallow overlap across a's right edge
  features f;
  auto const first = clip(a.data(), a.size(), b.data(), b.size(), f, false);
  REQUIRE(first);
  CHECK(f.fresh);
  CHECK(f.state == features::kind::clipped);
  CHECK((f.relevant >> 1 & 1u) == 1u);  // a's right edge crosses b
  CHECK((f.relevant >> 3 & 1u) == 0u);  // a's left edge cannot: all of b is inside its half-plane
  CHECK((f.active >> 3 & 1u) == 1u);    // b's left edge holds a vertex of a outside it
  CHECK((f.active >> 1 & 1u) == 0u);    // b's right edge has all of a inside
  CHECK(f.slack == Approx(0.2));        // the nearest excluded edge: a's bottom edge, 0.2 below b
  auto const again = clip(a.data(), a.size(), b.data(), b.size(), f, true);
  CHECK_FALSE(f.fresh);  // reused
  CHECK(identical(first, again));

  // Moved right by 0.05 (within half the slack): the cached edges find no crossing, and the full clip runs again.
  ring const moved = {{1.03, 0.2}, {1.95, 0.2}, {1.95, 0.8}, {1.03, 0.8}};
  features shifted = f;
  CHECK_FALSE(clip(a.data(), a.size(), moved.data(), moved.size(), shifted, true));
  CHECK(shifted.fresh);
  CHECK(shifted.state == features::kind::none);  // the bounding boxes are disjoint now: nothing worth caching

  // Separated by an edge although the boxes overlap: recorded as such, and the warm call answers at once.
  ring const far = {{0.8, 1.6}, {1.6, 0.8}, {1.7, 0.9}, {0.9, 1.7}};  // beyond the line x + y = 2.4
  features g;
  CHECK_FALSE(clip(a.data(), a.size(), far.data(), far.size(), g, false));
  CHECK(g.state == features::kind::separated);
  CHECK(g.slack == Approx(0.2));  // (0.4/√2 of distance)·|e| / (|e_x| + |e_y|)
  CHECK_FALSE(clip(a.data(), a.size(), far.data(), far.size(), g, true));
  CHECK_FALSE(g.fresh);

  // Containment has no crossing: not cached, so a warm call runs the full clip.
  ring const inner = {{0.4, 0.4}, {0.6, 0.4}, {0.6, 0.6}, {0.4, 0.6}};
  features h;
  auto const contained = clip(a.data(), a.size(), inner.data(), inner.size(), h, false);
  REQUIRE(contained);
  CHECK(h.state == features::kind::none);
  auto const rerun = clip(a.data(), a.size(), inner.data(), inner.size(), h, true);
  CHECK(identical(contained, rerun));
  CHECK(h.fresh);

  // Above 16 vertices the stack path is not used: nothing is cached.
  ring big;
  for (int k = 0; k < 20; ++k) big.push_back(v2(0.5 + 0.45 * std::cos(2 * M_PI * k / 20), 0.5 + 0.45 * std::sin(2 * M_PI * k / 20)));
  features m;
  auto const many = clip(a.data(), a.size(), big.data(), big.size(), m, false);
  CHECK(many);
  CHECK(m.state == features::kind::none);
  CHECK(m.fresh);
}
