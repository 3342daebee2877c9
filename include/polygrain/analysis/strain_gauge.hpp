// SPDX-License-Identifier: MIT
// strain_gauge<S>: the external contour of a reference state, remembered with its owners' poses, so that the
// Bagi boundary strain of any later state relative to it can be read off (docs/model.md §1.8).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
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

  /// The gauge of the current state of `sim` (any engine::simulation): its external contour.
  template <class Sim>
  static strain_gauge of(Sim const& sim) {
    return on_subset(sim, std::vector<bool>(sim.size(), true));
  }

  /// The gauge on the contour of the interior polygons: those that own no segment of the state's external contour
  /// (the contour of `of(sim)` minus its owners). It measures the strain of the bulk without the boundary layer, so
  /// a probe can tell how much of its plastic strain happens in the layer the stress is applied to (docs/protocol.md
  /// "Strain gauges"). An empty gauge (valid() false; strain() NaN) when no polygon is interior, e.g. a 3×3 sample.
  template <class Sim>
  static strain_gauge interior_of(Sim const& sim) {
    return interior_of(sim, of(sim));
  }
  /// The same, given the state's outer gauge `outer` = of(sim) (a probe has it already: no second contour pass).
  template <class Sim>
  static strain_gauge interior_of(Sim const& sim, strain_gauge const& outer) {
    std::vector<bool> keep(sim.size(), true);
    for (std::size_t i : outer.m_owner) keep[i] = false;
    if (std::none_of(keep.begin(), keep.end(), [](bool k) { return k; })) return strain_gauge{};
    return on_subset(sim, keep);
  }

  /// Bagi strain of `sim`'s current state relative to the reference (a 2×2 lab-frame tensor).
  template <class Sim>
  Eigen::Matrix<S, 2, 2> strain(Sim const& sim) const {
    if (!valid()) return Eigen::Matrix<S, 2, 2>::Constant(std::numeric_limits<S>::quiet_NaN());
    auto const& b = sim.bodies();
    std::vector<point_type> du(m_owner.size());
    for (std::size_t k = 0; k < m_owner.size(); ++k) {
      std::size_t const i = m_owner[k];
      du[k] = rigid_point_displacement<S>(point_type(b.x[i] - m_x[i]), b.theta[i] - m_theta[i], m_branch[k]);
    }
    return bagi_strain<S>(m_vectors, du, m_area);
  }

  /// False for the empty gauge of interior_of() on a sample without interior polygons.
  bool valid() const noexcept { return !m_owner.empty(); }
  S area() const noexcept { return m_area; }
  std::size_t segments() const noexcept { return m_owner.size(); }
  /// The reference segments' owners (the polygons on the contour, with repetitions).
  std::vector<std::size_t> const& owners() const noexcept { return m_owner; }

 private:
  // The external contour of the bodies i with keep[i] (the others are left out, as if removed from the sample).
  template <class Sim>
  static strain_gauge on_subset(Sim const& sim, std::vector<bool> const& keep) {
    auto const& b = sim.bodies();
    std::vector<std::size_t> index;  // subset position -> body
    for (std::size_t i = 0; i < sim.size(); ++i)
      if (keep[i]) index.push_back(i);
    std::size_t const n = index.size();
    std::vector<std::vector<point_type>> world(n);
    std::vector<S> radius(n);
    for (std::size_t k = 0; k < n; ++k) {
      auto const& shape = sim.shape_of(index[k]);
      world[k].resize(shape.size());
      shape.to_world(b.x[index[k]], b.theta[index[k]], world[k].begin());
      radius[k] = shape.radius();
    }
    std::vector<std::pair<std::size_t, std::size_t>> pairs;
    for (std::size_t k = 0; k < n; ++k)
      for (std::size_t l = k + 1; l < n; ++l)
        if ((b.x[index[k]] - b.x[index[l]]).squaredNorm() < (radius[k] + radius[l]) * (radius[k] + radius[l]))
          pairs.emplace_back(k, l);
    auto const contour =
        boundary::compute_external_contour<S>([&](std::size_t k) -> std::vector<point_type> const& { return world[k]; },
                                              n, pairs);
    strain_gauge g;
    g.m_area = contour.area;
    g.m_x = b.x;
    g.m_theta = b.theta;
    for (auto const& s : contour.segments) {
      std::size_t const i = index[s.owner];
      g.m_vectors.push_back(s.to - s.from);
      g.m_branch.push_back(point_type((s.from + s.to) / 2 - b.x[i]));
      g.m_owner.push_back(i);
    }
    return g;
  }

  S m_area{};
  std::vector<point_type> m_x;
  std::vector<S> m_theta;
  std::vector<point_type> m_vectors, m_branch;
  std::vector<std::size_t> m_owner;
};

}  // namespace polygrain::analysis
