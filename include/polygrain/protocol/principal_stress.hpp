// SPDX-License-Identifier: MIT
// principal_stress<S>: a stress state by its principal components σ1 (along x̂1, the axial direction) and σ3 (along
// x̂2, lateral), compression positive, with p = (σ1+σ3)/2 and q = (σ1−σ3)/2 (2D; docs/model.md §1.9).
#pragma once

namespace polygrain::protocol {

template <class S = double>
struct principal_stress {
  S sigma1{}, sigma3{};

  static principal_stress from_pq(S p, S q) { return {p + q, p - q}; }
  S p() const { return (sigma1 + sigma3) / 2; }
  S q() const { return (sigma1 - sigma3) / 2; }
};

}  // namespace polygrain::protocol
