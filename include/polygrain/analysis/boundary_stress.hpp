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

/// σ = −(1/A) Σ_b (x^b − o) ⊗ f^b, with x^b the midpoint of boundary segment b, f^b the force the outside applies
/// to the enclosed material through b, A > 0 the area inside the contour and o the origin of the lever arms. The
/// minus sign makes compression positive (the paper's Eq. (stress1) without the sign gives diag(−σ1, −σ3),
/// docs/model.md erratum 10). The result is independent of o when Σ f^b = 0 (equilibrium), and symmetric when the
/// moment of the f^b vanishes; it is not symmetrised here, so that an unbalanced contour remains visible.
///
/// Why an origin: Σ f^b is zero only to the contour's closure and to the damping forces still acting, and each
/// unit of it is multiplied by |x^b|: about the world origin a sample 10⁶ ℓ away measured 7.5·p for a load of p
/// (docs/model.md §1.8; docs/analysis.md). Any o within the sample removes that; o must be near the contour.
template <class S>
Eigen::Matrix<S, 2, 2> boundary_stress(std::vector<vec2<S>> const& midpoints, std::vector<vec2<S>> const& forces,
                                       S area, vec2<S> const& origin) {
  if (midpoints.size() != forces.size())
    throw invalid_argument(polygrain::detail::concat("boundary_stress: expected one force per segment midpoint, got ",
                                                     midpoints.size(), " midpoints and ", forces.size(), " forces"));
  if (!(area > 0) || !std::isfinite(area))
    throw invalid_argument(
        polygrain::detail::concat("boundary_stress: the enclosed area must be finite and > 0, got ", area));
  if (!origin.allFinite())
    throw invalid_argument(polygrain::detail::concat("boundary_stress: the origin must be finite, got (", origin.x(),
                                                     ", ", origin.y(), ")"));
  Eigen::Matrix<S, 2, 2> sum = Eigen::Matrix<S, 2, 2>::Zero();
  for (std::size_t b = 0; b < midpoints.size(); ++b)
    sum.noalias() += vec2<S>(midpoints[b] - origin) * forces[b].transpose();
  return -sum / area;
}

/// The centroid of `points`, computed about points[0] so that it carries no more round-off than one point
/// (the zero vector for no points).
template <class S>
vec2<S> local_origin(std::vector<vec2<S>> const& points) {
  if (points.empty()) return vec2<S>::Zero();
  vec2<S> sum = vec2<S>::Zero();
  for (auto const& x : points) sum += vec2<S>(x - points.front());
  return points.front() + sum / S(points.size());
}

/// boundary_stress about the centroid of the midpoints (local_origin): the same stress wherever the sample is.
template <class S>
Eigen::Matrix<S, 2, 2> boundary_stress(std::vector<vec2<S>> const& midpoints, std::vector<vec2<S>> const& forces,
                                       S area) {
  return boundary_stress(midpoints, forces, area, local_origin(midpoints));
}

}  // namespace polygrain::analysis
