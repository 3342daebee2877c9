// SPDX-License-Identifier: MIT
// Boost.Geometry adapter: registers vec2<S> (any scalar S) as a Boost.Geometry cartesian point and names the
// ring type polygrain uses with it (counter-clockwise, open), plus helpers that build such rings.
#pragma once

#include <boost/geometry/core/access.hpp>
#include <boost/geometry/core/coordinate_dimension.hpp>
#include <boost/geometry/core/coordinate_system.hpp>
#include <boost/geometry/core/coordinate_type.hpp>
#include <boost/geometry/core/cs.hpp>
#include <boost/geometry/core/tags.hpp>
#include <boost/geometry/geometries/ring.hpp>
#include <boost/geometry/geometries/segment.hpp>
#include <boost/mpl/int.hpp>
#include <cstddef>
#include <iterator>

#include "polygrain/core/vec2.hpp"

// Traits form rather than BOOST_GEOMETRY_REGISTER_POINT_2D, so that every scalar type is registered at once
// (the macro registers one concrete type). On Boost 1.74 `dimension` must derive from boost::mpl::int_: with
// std::integral_constant the overlay algorithms fail to compile (boost::mpl::less needs the MPL `tag`).
namespace boost::geometry::traits {

template <class S>
struct tag<Eigen::Matrix<S, 2, 1>> {
  using type = point_tag;
};

template <class S>
struct dimension<Eigen::Matrix<S, 2, 1>> : boost::mpl::int_<2> {};

template <class S>
struct coordinate_type<Eigen::Matrix<S, 2, 1>> {
  using type = S;
};

template <class S>
struct coordinate_system<Eigen::Matrix<S, 2, 1>> {
  using type = cs::cartesian;
};

template <class S, std::size_t D>
struct access<Eigen::Matrix<S, 2, 1>, D> {
  static_assert(D < 2, "vec2 has two coordinates");
  static S get(Eigen::Matrix<S, 2, 1> const& p) { return p[D]; }
  static void set(Eigen::Matrix<S, 2, 1>& p, S const& v) { p[D] = v; }
};

}  // namespace boost::geometry::traits

namespace polygrain::geometry {

/// The Boost.Geometry ring of polygrain polygons: counter-clockwise and open (no repeated closing vertex).
/// Boost.Geometry's defaults are clockwise and closed; with those, bg::area of our polygons is negative and
/// overlay results are wrong, so never use bg::model::ring<vec2<S>> directly.
template <class S>
using bg_ring = boost::geometry::model::ring<vec2<S>, false, false>;

/// A segment of two vec2<S> (Boost.Geometry's segment model; used for per-edge intersections).
template <class S>
using bg_segment = boost::geometry::model::segment<vec2<S>>;

/// The ring of the vertices v[0..n), in their order (which must already be counter-clockwise).
template <class S>
bg_ring<S> make_bg_ring(vec2<S> const* v, std::size_t n) {
  return bg_ring<S>(v, v + n);
}

/// The ring of the vertices v[0..n) shifted by −origin: polygrain runs every geometric computation relative to
/// a nearby vertex (see geometry/detail/local_frame.hpp), and so does the Boost.Geometry reference.
template <class S>
bg_ring<S> make_bg_ring(vec2<S> const* v, std::size_t n, vec2<S> const& origin) {
  bg_ring<S> r;
  r.reserve(n);
  for (std::size_t k = 0; k < n; ++k) r.push_back(vec2<S>(v[k] - origin));
  return r;
}

/// The ring of a contiguous range of vec2<S> (std::vector, std::array, polygon<S>::vertex_list ...).
template <class Range>
auto make_bg_ring(Range const& vertices) {
  return make_bg_ring(std::data(vertices), std::size(vertices));
}

}  // namespace polygrain::geometry
