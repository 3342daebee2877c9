// SPDX-License-Identifier: MIT
// convex_overlap(a, b [, strategy]): the overlap of two convex counter-clockwise polygons given as world-frame
// vertex ranges. The narrow phase of every contact; the strategy is a policy (convex_clipper by default,
// boost_geometry_overlap as the exact reference).
#pragma once

#include <iterator>
#include <optional>
#include <type_traits>

#include "polygrain/geometry/convex_clipper.hpp"
#include "polygrain/geometry/overlap.hpp"

namespace polygrain::geometry {

namespace detail {
template <class Range>
using range_scalar_t = std::decay_t<decltype(std::data(std::declval<Range const&>())->x())>;
}

/// The overlap of the convex CCW polygons a and b (contiguous ranges of vec2<S>: std::vector, std::array,
/// polygon<S>::vertex_list ...), or nothing when their interiors do not overlap (touching gives nothing).
/// Preconditions, not checked in this hot path: both convex and counter-clockwise, as every polygon<S> is.
/// A strategy is any object with `std::optional<overlap<S>> operator()(vec2<S> const* a, size_t na,
/// vec2<S> const* b, size_t nb) const`.
template <class RangeA, class RangeB, class Strategy = convex_clipper>
std::optional<overlap<detail::range_scalar_t<RangeA>>> convex_overlap(RangeA const& a, RangeB const& b,
                                                                      Strategy const& strategy = {}) {
  static_assert(std::is_same_v<detail::range_scalar_t<RangeA>, detail::range_scalar_t<RangeB>>,
                "convex_overlap: both polygons must have the same scalar type");
  return strategy(std::data(a), std::size(a), std::data(b), std::size(b));
}

}  // namespace polygrain::geometry
