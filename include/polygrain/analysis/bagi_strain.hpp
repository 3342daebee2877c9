// SPDX-License-Identifier: MIT
// bagi_strain: the incremental strain of the material inside a closed contour from the displacements of its
// segments' midpoints (Bagi 1996; docs/model.md §1.8, errata 11): dε_ij = (1/2A) Σ_b (Δu_i^b N_j^b + Δu_j^b N_i^b).
#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "polygrain/core/error.hpp"
#include "polygrain/core/vec2.hpp"
#include "polygrain/detail/format.hpp"

namespace polygrain::analysis {

/// dε = (1/2A) Σ_b (Δu^b ⊗ N^b + N^b ⊗ Δu^b), extension positive (a lab-frame tensor; strain_vector turns
/// it into the compaction-positive (de, dγ)). Inputs, all at the reference (start) state of the increment:
/// `segment_vectors[b]` = end − start of segment b for a counter-clockwise traversal of the contour, and
/// `area` = A > 0 inside it; `midpoint_displacements[b]` = Δu^b of the segment's midpoint over the
/// increment. N^b = (Δx2, −Δx1) is the outward normal of b times its length (docs/model.md erratum 11). Exact (up to
/// round-off) for any affine Δu = G·x + c on a closed contour: it returns sym(G).
template <class S>
Eigen::Matrix<S, 2, 2> bagi_strain(std::vector<vec2<S>> const& segment_vectors,
                                   std::vector<vec2<S>> const& midpoint_displacements, S area) {
  if (segment_vectors.size() != midpoint_displacements.size())
    throw invalid_argument(polygrain::detail::concat("bagi_strain: expected one midpoint displacement per segment, "
                                                     "got ", segment_vectors.size(), " segments and ",
                                                     midpoint_displacements.size(), " displacements"));
  if (!(area > 0) || !std::isfinite(area))
    throw invalid_argument(
        polygrain::detail::concat("bagi_strain: the reference area must be finite and > 0, got ", area));
  Eigen::Matrix<S, 2, 2> sum = Eigen::Matrix<S, 2, 2>::Zero();
  for (std::size_t b = 0; b < segment_vectors.size(); ++b) {
    vec2<S> const normal(segment_vectors[b].y(), -segment_vectors[b].x());  // outward for CCW
    sum.noalias() += midpoint_displacements[b] * normal.transpose();
  }
  return (sum + sum.transpose()) / (2 * area);
}

}  // namespace polygrain::analysis
