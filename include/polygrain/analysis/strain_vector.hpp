// SPDX-License-Identifier: MIT
// strain_vector<S>: the 2D strain increment as the pair (de, dγ) = (−(dε1+dε3), −(dε1−dε3)), de > 0 for
// compaction (docs/model.md §1.9, errata 9), taken from the lab-frame components of an extension-positive tensor.
#pragma once

#include <cmath>

#include <Eigen/Core>

namespace polygrain::analysis {

template <class S = double>
struct strain_vector {
  S de{};      ///< volumetric: −(dε1 + dε3), > 0 = compaction
  S dgamma{};  ///< deviatoric: −(dε1 − dε3), > 0 = axial shortening relative to the lateral axis
  S d12{};     ///< the off-diagonal dε12 of the source tensor: |d12| ≪ |dε| is the coaxiality check (§1.8)

  S magnitude() const { return std::hypot(de, dgamma); }

  /// From the principal components along the σ1 axis (x̂1) and the σ3 axis (x̂2), extension positive.
  static strain_vector from_principal(S deps1, S deps3) { return {-(deps1 + deps3), -(deps1 - deps3), S(0)}; }

  /// From an extension-positive lab-frame tensor (e.g. bagi_strain): dε1 := dε11 and dε3 := dε22, not the
  /// sorted eigenvalues — sorting swaps 1 and 3 for some probe directions (§1.8).
  static strain_vector from_tensor(Eigen::Matrix<S, 2, 2> const& deps) {
    strain_vector r = from_principal(deps(0, 0), deps(1, 1));
    r.d12 = (deps(0, 1) + deps(1, 0)) / 2;
    return r;
  }
};

}  // namespace polygrain::analysis
