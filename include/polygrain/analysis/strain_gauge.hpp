// SPDX-License-Identifier: MIT
// strain_gauge<S>: the external contour of a reference state, remembered with its owners' poses, so that the
// Bagi boundary strain of any later state relative to it can be read off (docs/model.md §1.8).
#pragma once

#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "polygrain/analysis/bagi_strain.hpp"
#include "polygrain/analysis/rigid_point_displacement.hpp"
#include "polygrain/boundary/external_contour.hpp"
#include "polygrain/core/vec2.hpp"

namespace polygrain::analysis {

/// dε(state) = bagi_strain over the reference contour, with Δu^b = the exact rigid displacement of segment b's
/// midpoint by its owner between the reference and the state (rigid_point_displacement). A and the segments are
/// those of the reference (§1.8). Extension positive; strain_vector::from_tensor gives (de, dγ).
///
/// The reference contour is computed from the bodies' poses alone (shapes placed at x, θ; all pairs whose
/// bounding circles overlap), never from a driver's cache or a broad phase's history: a gauge is a pure function
/// of the state it is taken on, so a probe started from a clone and one started from a checkpoint agree bitwise.
template <class S = double>
class strain_gauge {
 public:
  using point_type = vec2<S>;

  /// The gauge of the current state of `sim` (any engine::simulation).
  template <class Sim>
  static strain_gauge of(Sim const& sim) {
    auto const& b = sim.bodies();
    std::size_t const n = sim.size();
    std::vector<std::vector<point_type>> world(n);
    std::vector<S> radius(n);
    for (std::size_t i = 0; i < n; ++i) {
      auto const& shape = sim.shape_of(i);
      world[i].resize(shape.size());
      shape.to_world(b.x[i], b.theta[i], world[i].begin());
      radius[i] = shape.radius();
    }
    std::vector<std::pair<std::size_t, std::size_t>> pairs;
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j)
        if ((b.x[i] - b.x[j]).squaredNorm() < (radius[i] + radius[j]) * (radius[i] + radius[j])) pairs.emplace_back(i, j);
    auto const contour =
        boundary::compute_external_contour<S>([&](std::size_t i) -> std::vector<point_type> const& { return world[i]; },
                                              n, pairs);
    strain_gauge g;
    g.m_area = contour.area;
    g.m_x = b.x;
    g.m_theta = b.theta;
    for (auto const& s : contour.segments) {
      g.m_vectors.push_back(s.to - s.from);
      g.m_branch.push_back(point_type((s.from + s.to) / 2 - b.x[s.owner]));
      g.m_owner.push_back(s.owner);
    }
    return g;
  }

  /// Bagi strain of `sim`'s current state relative to the reference (a 2×2 lab-frame tensor).
  template <class Sim>
  Eigen::Matrix<S, 2, 2> strain(Sim const& sim) const {
    auto const& b = sim.bodies();
    std::vector<point_type> du(m_owner.size());
    for (std::size_t k = 0; k < m_owner.size(); ++k) {
      std::size_t const i = m_owner[k];
      du[k] = rigid_point_displacement<S>(point_type(b.x[i] - m_x[i]), b.theta[i] - m_theta[i], m_branch[k]);
    }
    return bagi_strain<S>(m_vectors, du, m_area);
  }

  S area() const noexcept { return m_area; }
  std::size_t segments() const noexcept { return m_owner.size(); }
  /// The reference segments' owners (the polygons on the contour, with repetitions).
  std::vector<std::size_t> const& owners() const noexcept { return m_owner; }

 private:
  S m_area{};
  std::vector<point_type> m_x;
  std::vector<S> m_theta;
  std::vector<point_type> m_vectors, m_branch;
  std::vector<std::size_t> m_owner;
};

}  // namespace polygrain::analysis
