// SPDX-License-Identifier: MIT
// cold_clipper: geometry::convex_clipper without its warm-start overload, so that a simulation using it clips every
// candidate pair in full. The reference of the warm start, in the tests (tests/unit/engine/warm_start_test.cpp) and
// as the baseline of the benchmarks (tests/bench/simulation_bench.cpp).
#pragma once

#include <cstddef>
#include <optional>

#include "polygrain/core/vec2.hpp"
#include "polygrain/geometry/convex_clipper.hpp"
#include "polygrain/geometry/overlap.hpp"

namespace polygrain_test {

struct cold_clipper {
  polygrain::geometry::convex_clipper clipper;
  template <class S>
  std::optional<polygrain::geometry::overlap<S>> operator()(polygrain::vec2<S> const* a, std::size_t na,
                                                            polygrain::vec2<S> const* b, std::size_t nb) const {
    return clipper(a, na, b, nb);
  }
};

}  // namespace polygrain_test
