// SPDX-License-Identifier: MIT
// Test scene shared by the engine and extremes tests: a seeded 10 × 10 Voronoi sample of unit cells, shrunk
// by 0.5 % towards its centre so that it starts compressed, with small random velocities (100 polygons), and
// the paper's law in units where kn = 1 and the mean polygon mass is 1 (t_s = 1).
#pragma once

#include <cstdint>
#include <random>

#include "polygrain/contact/paper_law.hpp"
#include "polygrain/engine/scene.hpp"
#include "polygrain/geometry/sample.hpp"
#include "polygrain/geometry/voronoi_tessellation.hpp"

namespace polygrain_test {

template <class S>
polygrain::engine::scene<S> busy_packing(std::uint64_t seed, int n = 10, S shrink = S(0.995), S speed = S(0.05)) {
  using polygrain::vec2;
  auto const t = polygrain::geometry::voronoi_tessellation<S>(n, n, S(1), seed);
  auto const smp = polygrain::geometry::build_sample(t);
  auto sc = polygrain::engine::make_scene(smp.polygons, S(1));
  std::mt19937_64 rng(seed);
  auto u = [&] { return S(double(rng() >> 11) * 0x1.0p-53); };
  vec2<S> const centre(S(n) / 2, S(n) / 2);
  for (std::size_t i = 0; i < sc.bodies.size(); ++i) {
    sc.bodies.x[i] = centre + shrink * (sc.bodies.x[i] - centre);
    sc.bodies.v[i] = vec2<S>(u() - S(0.5), u() - S(0.5)) * speed;
    sc.bodies.omega[i] = (u() - S(0.5)) * speed;
  }
  return sc;
}

/// The paper's law with kn = 1 and t_s = 1: kt/kn = ζ = 0.33, μ = 0.25, γn = 10 (α1 = 0.1), γt = 2 (α2 = 0.5).
template <class S>
polygrain::contact::paper_law<S> unit_paper_law(S mu = S(0.25), S kt_over_kn = S(0.33)) {
  return polygrain::contact::make_paper_law<S>(S(1), kt_over_kn, mu, S(10), S(2), S(1e-9));
}

}  // namespace polygrain_test
