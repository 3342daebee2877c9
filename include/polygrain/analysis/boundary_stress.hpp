// SPDX-License-Identifier: MIT
// boundary_stress: the average stress inside a closed contour from the forces its segments carry (docs/model.md
// §1.8, docs/model.md erratum 10): σ_ij = −(1/A) Σ_b x_i^b f_j^b, compression positive.
#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "polygrain/core/error.hpp"
#include "polygrain/core/vec2.hpp"
#include "polygrain/detail/format.hpp"

namespace polygrain::analysis {

/// σ = −(1/A) Σ_b x^b ⊗ f^b, with x^b the midpoint of boundary segment b, f^b the force the outside applies
/// to the enclosed material through b, and A > 0 the area inside the contour. The minus sign makes
/// compression positive (the paper's Eq. (stress1) without the sign gives diag(−σ1, −σ3), docs/model.md erratum 10).
/// The result is independent of the origin when Σ f^b = 0 (equilibrium), and symmetric when the moment of
/// the f^b vanishes; it is not symmetrised here, so that an unbalanced contour remains visible.
template <class S>
Eigen::Matrix<S, 2, 2> boundary_stress(std::vector<vec2<S>> const& midpoints, std::vector<vec2<S>> const& forces,
                                       S area) {
  if (midpoints.size() != forces.size())
    throw invalid_argument(polygrain::detail::concat("boundary_stress: expected one force per segment midpoint, got ",
                                                     midpoints.size(), " midpoints and ", forces.size(), " forces"));
  if (!(area > 0) || !std::isfinite(area))
    throw invalid_argument(
        polygrain::detail::concat("boundary_stress: the enclosed area must be finite and > 0, got ", area));
  Eigen::Matrix<S, 2, 2> sum = Eigen::Matrix<S, 2, 2>::Zero();
  for (std::size_t b = 0; b < midpoints.size(); ++b) sum.noalias() += midpoints[b] * forces[b].transpose();
  return -sum / area;
}

}  // namespace polygrain::analysis
