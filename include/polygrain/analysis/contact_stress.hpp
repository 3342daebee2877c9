// SPDX-License-Identifier: MIT
// contact_stress: the Love–Weber average stress from the contact forces of a set of bodies,
// σ = −(1/A) Σ_c (ℓ_i ⊗ f_i + ℓ_j ⊗ f_j), compression positive (docs/analysis.md derives the sign).
#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "polygrain/core/error.hpp"
#include "polygrain/detail/format.hpp"
#include "polygrain/engine/contact_record.hpp"

namespace polygrain::analysis {

/// Love–Weber stress of the contacts in `records` over the area A > 0 they are averaged on. For each
/// contact the force on i is f_i = −fn n̂ − ft t̂ and the force on j is f_j = −f_i; both bodies contribute
/// their branch vector (ℓ_i = x_c − x_i, ℓ_j = x_c − x_j): ℓ_i ⊗ f_i + ℓ_j ⊗ f_j = (x_j − x_i) ⊗ f_i.
/// With the tension-positive Love–Weber sum (1/A) Σ ℓ ⊗ f, a repulsive fn > 0 between bodies whose
/// centroids lie along n̂ gives a negative σ_nn; the leading minus makes compression positive, matching
/// boundary_stress. σ_12 − σ_21 = −(1/A) Σ_bodies (torque of the contact forces): the result is symmetric
/// exactly when the contact torques on all bodies sum to zero, so it is not symmetrised here.
template <class S>
Eigen::Matrix<S, 2, 2> contact_stress(std::vector<engine::contact_record<S>> const& records, S area) {
  if (!(area > 0) || !std::isfinite(area))
    throw invalid_argument(
        polygrain::detail::concat("contact_stress: the averaging area must be finite and > 0, got ", area));
  Eigen::Matrix<S, 2, 2> sum = Eigen::Matrix<S, 2, 2>::Zero();
  for (auto const& r : records) {
    auto const& g = r.geometry;
    vec2<S> const f_i = -r.force.fn * g.normal - r.force.ft * g.tangent;
    // Both ends kept separately rather than folded into (x_j − x_i) ⊗ f_i: the branch vectors are what the
    // record stores, and this keeps the sum literally Σ over bodies of ℓ ⊗ f.
    sum.noalias() += g.branch_i * f_i.transpose();
    sum.noalias() -= g.branch_j * f_i.transpose();
  }
  return -sum / area;
}

/// The Love–Weber stress of a subset of bodies: only the contact ends on bodies k with counted[k] contribute
/// (ℓ_k ⊗ f_k), averaged over `area` (typically the counted bodies' total area). Over the interior of a sample
/// this is the stress carried by its contacts, without the boundary polygons on which the external load acts
/// through lever arms of their own size; at equilibrium it matches the boundary stress up to the sample's
/// heterogeneity. Flags: any indexable container of values convertible to bool, one per body.
template <class S, class Flags>
Eigen::Matrix<S, 2, 2> contact_stress(std::vector<engine::contact_record<S>> const& records, Flags const& counted,
                                      S area) {
  if (!(area > 0) || !std::isfinite(area))
    throw invalid_argument(
        polygrain::detail::concat("contact_stress: the averaging area must be finite and > 0, got ", area));
  Eigen::Matrix<S, 2, 2> sum = Eigen::Matrix<S, 2, 2>::Zero();
  for (auto const& r : records) {
    std::size_t const i = contact::first_of(r.key), j = contact::second_of(r.key);
    if (i >= std::size_t(counted.size()) || j >= std::size_t(counted.size()))
      throw invalid_argument(polygrain::detail::concat("contact_stress: contact (", i, ", ", j, ") names a body beyond "
                                                       "the ", counted.size(), " flags"));
    auto const& g = r.geometry;
    vec2<S> const f_i = -r.force.fn * g.normal - r.force.ft * g.tangent;
    if (static_cast<bool>(counted[i])) sum.noalias() += g.branch_i * f_i.transpose();
    if (static_cast<bool>(counted[j])) sum.noalias() -= g.branch_j * f_i.transpose();
  }
  return -sum / area;
}

}  // namespace polygrain::analysis
