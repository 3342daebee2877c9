// SPDX-License-Identifier: MIT
// boost_geometry_overlap: the reference overlap strategy, built on Boost.Geometry's general polygon overlay.
// Slow (~6–9 µs per pair of Voronoi-like cells) and meant as the oracle of the differential tests of
// convex_clipper, or as a drop-in cross-check: convex_overlap(a, b, boost_geometry_overlap{}).
//
// Requires BOOST_GEOMETRY_NO_ROBUSTNESS, for the whole program. Measured with Boost 1.74 on 10⁵ random cell
// pairs: with Boost's default robustness rescaling (overlay on a rescaled integer grid) the overlap area
// agrees with convex_clipper only to 1.7·10⁻⁵ relative and the centroid to 1.8·10⁻⁶ ℓ, useless as the
// reference of a clipper exact to round-off; without rescaling, to 5·10⁻¹⁴ and 3·10⁻¹⁵ ℓ. This header
// therefore refuses to compile when rescaling is on. The macro changes the code Boost.Geometry's inline
// templates compile to under unchanged mangled names (g++ 12: resolve_strategy::intersection::apply for two
// rings, sectionalize::enlarge_sections, the collinear turn handlers ...), so all translation units of a
// program that include Boost.Geometry must agree on it (ODR): define it for the whole target
// (target_compile_definitions), or keep the oracle in an executable of its own, as polygrain's tests do.
//
// Meant for generic configurations (what random cells produce). Near-degenerate ones, e.g. an edge of b
// lying on an edge of a to round-off, can make bg::intersection return a wrong polygon (seen: the area of a
// whole cell for a contact of area ~0) or crossings that do not alternate, reported as numerical_error
// (measured on 2·10⁴ such pairs: 0.05 % and 3 %). Exactly shared edges and vertex contacts of touching
// neighbours correctly give nothing (checked on 2·10⁴ of each).
#pragma once

#include <algorithm>
#include <boost/geometry/algorithms/area.hpp>
#include <boost/geometry/algorithms/centroid.hpp>
#include <boost/geometry/algorithms/intersection.hpp>
#include <boost/geometry/strategies/strategies.hpp>  // the default strategies (centroid: Bashein–Detmer)
#include <cmath>
#include <cstddef>
#include <optional>
#include <vector>

#include "polygrain/core/error.hpp"
#include "polygrain/core/vec2.hpp"
#include "polygrain/detail/format.hpp"
#include "polygrain/geometry/boost_geometry.hpp"
#include "polygrain/geometry/detail/area_moments.hpp"
#include "polygrain/geometry/detail/contact_line.hpp"
#include "polygrain/geometry/overlap.hpp"

// Boost's core/config.hpp derives BOOST_GEOMETRY_USE_RESCALING from BOOST_GEOMETRY_NO_ROBUSTNESS when it is
// first included (by the overlay headers), so this also catches an overlay header included before the macro.
#if defined(BOOST_GEOMETRY_USE_RESCALING)
#error "boost_geometry_overlap.hpp needs BOOST_GEOMETRY_NO_ROBUSTNESS defined for the whole program (see the header)"
#endif

namespace polygrain::geometry {

struct boost_geometry_overlap {
  /// κ of the contact-line floor, as convex_clipper::min_line_fraction.
  double min_line_fraction = 0.1;

  /// Algorithm (everything relative to a[0], like convex_clipper):
  ///  1. P = bg::intersection of the two CCW open rings; A = bg::area(P), centroid = bg::centroid(P).
  ///  2. Crossings: bg::intersection of every edge of a with every edge of b (segment–segment), exact
  ///     duplicates dropped. A crossing of edge a_i (direction d_a) with edge b_j (d_b) is an entry into ∂a,
  ///     i.e. ∂P switches there from ∂b to ∂a, iff cross(d_b, d_a) > 0 (a's edge heads into b).
  ///  3. P is convex and its centroid is interior, so the crossings, which lie on ∂P, are ordered CCW along ∂P
  ///     by their polar angle about the centroid; the list is rotated to start at an entry.
  ///  4. Second moments of P by detail::compute_overlap_moments (as the clipper) on Boost's ring (Boost has none), then the
  ///     contact line by the same detail::assign_contact_line as convex_clipper.
  /// Area and centroid come from Boost (not from compute_area_moments on the same ring) so that the quantities
  /// the differential test compares are computed by independent code; the moments only feed the contact-line
  /// floor.
  template <class S>
  std::optional<overlap<S>> operator()(vec2<S> const* a, std::size_t na, vec2<S> const* b, std::size_t nb) const;
};

template <class S>
std::optional<overlap<S>> boost_geometry_overlap::operator()(vec2<S> const* a_world, std::size_t na,
                                                             vec2<S> const* b_world, std::size_t nb) const {
  namespace bg = boost::geometry;
  using point_type = vec2<S>;
  if (na < 3 || nb < 3)
    throw invalid_polygon(
        polygrain::detail::concat("convex_overlap: polygons need at least 3 vertices, got ", na, " and ", nb));

  point_type const origin = a_world[0];
  bg_ring<S> const a = make_bg_ring(a_world, na, origin);
  bg_ring<S> const b = make_bg_ring(b_world, nb, origin);

  // 1. The overlap polygon.
  std::vector<bg_ring<S>> rings;
  bg::intersection(a, b, rings);
  if (rings.empty()) return std::nullopt;
  if (rings.size() != 1)
    throw numerical_error(polygrain::detail::concat(
        "boost_geometry_overlap: bg::intersection returned ", rings.size(),
        " rings for two convex polygons, expected 0 or 1 (a degenerate configuration the reference does not handle)"));
  bg_ring<S>& ring = rings.front();
  if (ring.size() > 1 && ring.front() == ring.back()) ring.pop_back();  // open ring expected; be lenient
  S const area = bg::area(ring);
  if (!(area > 0)) return std::nullopt;
  point_type centroid;
  bg::centroid(ring, centroid);

  // 2. The crossings of the two boundaries, each with its entry/exit classification.
  struct crossing {
    point_type p;
    bool entry;
    S angle;
  };
  std::vector<crossing> crossings;
  std::vector<point_type> hits;
  for (std::size_t i = 0; i < na; ++i) {
    point_type const& a0 = a[i];
    point_type const& a1 = a[i + 1 == na ? 0 : i + 1];
    bg_segment<S> const sa(a0, a1);
    for (std::size_t j = 0; j < nb; ++j) {
      point_type const& b0 = b[j];
      point_type const& b1 = b[j + 1 == nb ? 0 : j + 1];
      hits.clear();
      bg::intersection(sa, bg_segment<S>(b0, b1), hits);
      bool const entry = cross(point_type(b1 - b0), point_type(a1 - a0)) > 0;
      for (point_type const& p : hits) {
        bool const seen = std::any_of(crossings.begin(), crossings.end(), [&](crossing const& c) { return c.p == p; });
        if (!seen) crossings.push_back({p, entry, std::atan2(p.y() - centroid.y(), p.x() - centroid.x())});
      }
    }
  }

  // 3. CCW order along ∂P, starting at an entry; entries and exits must then alternate.
  std::sort(crossings.begin(), crossings.end(), [](crossing const& l, crossing const& r) { return l.angle < r.angle; });
  std::size_t const nc = crossings.size();
  std::size_t first = 0;
  while (first < nc && !crossings[first].entry) ++first;
  overlap<S> o;
  for (std::size_t k = 0; k < nc; ++k) {
    crossing const& c = crossings[(first + k) % nc];
    if (c.entry != (k % 2 == 0) || nc % 2 != 0)
      throw numerical_error(polygrain::detail::concat("boost_geometry_overlap: the ", nc,
                                                      " boundary crossings do not alternate between entries and exits"
                                                      " (a degenerate configuration the reference does not handle)"));
    o.points.push_back(c.p);
  }

  // 4. Moments and the contact line.
  detail::area_moments<S> m = detail::compute_overlap_moments(ring.data(), ring.size());
  m.area = area;
  m.centroid = centroid;
  o.area = area;
  o.centroid = origin + centroid;
  detail::assign_contact_line(o, m, S(min_line_fraction));
  for (auto& p : o.points) p += origin;
  return o;
}

}  // namespace polygrain::geometry
