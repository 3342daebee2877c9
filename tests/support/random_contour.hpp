// SPDX-License-Identifier: MIT
// Random closed contours for the analysis tests: star-shaped (generally non-convex) CCW polygons around a
// random centre in [lo, hi], and their signed area.
#pragma once

#include <cmath>
#include <random>
#include <vector>

#include "polygrain/core/random.hpp"
#include "polygrain/core/vec2.hpp"

namespace polygrain_test {

inline std::vector<polygrain::vec2<double>> random_star(std::mt19937_64& rng, int n, polygrain::vec2<double> const& lo,
                                                        polygrain::vec2<double> const& hi) {
  using v2 = polygrain::vec2<double>;
  std::vector<v2> p;
  double const two_pi = 6.283185307179586;
  double const cx = lo.x() + (hi.x() - lo.x()) * polygrain::uniform01(rng);
  double const cy = lo.y() + (hi.y() - lo.y()) * polygrain::uniform01(rng);
  v2 const centre(cx, cy);
  for (int k = 0; k < n; ++k) {
    double const a = two_pi * (k + 0.8 * polygrain::uniform01(rng)) / n;
    double const r = 0.5 + 2 * polygrain::uniform01(rng);
    p.push_back(centre + r * v2(std::cos(a), std::sin(a)));
  }
  return p;
}

inline double shoelace(std::vector<polygrain::vec2<double>> const& p) {
  double a = 0;
  for (std::size_t k = 0; k < p.size(); ++k) a += polygrain::cross(p[k], p[(k + 1) % p.size()]);
  return a / 2;
}

}  // namespace polygrain_test
