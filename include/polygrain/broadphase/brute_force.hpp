// SPDX-License-Identifier: MIT
// brute_force<S>: the reference broad phase. Tests every pair of bounding circles, O(N²): the oracle for
// cell_list and a fine choice below ~50 bodies.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "polygrain/contact/contact_table.hpp"
#include "polygrain/core/vec2.hpp"

namespace polygrain::broadphase {

template <class S = double>
class brute_force {
 public:
  using scalar_type = S;

  /// Every pair {i < j} whose bounding circles overlap, |x_i − x_j| < r_i + r_j, as sorted canonical keys.
  void find_pairs(std::vector<vec2<S>> const& x, std::vector<S> const& radius,
                  std::vector<contact::pair_key>& pairs) {
    pairs.clear();
    std::size_t const n = x.size();
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j) {
        S const reach = radius[i] + radius[j];
        if ((x[i] - x[j]).squaredNorm() < reach * reach)
          pairs.push_back(contact::make_pair_key(std::uint32_t(i), std::uint32_t(j)));
      }
  }
};

}  // namespace polygrain::broadphase
