// SPDX-License-Identifier: MIT
// polygon<S>: the validated shape of a rigid body. Convex, counter-clockwise, stored in its body frame about
// its centroid, with precomputed outward edge normals (as b2Polygon). Construction is the one place where
// user input is checked; everything downstream may assume a clean convex CCW shape.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <limits>
#include <type_traits>

#include "polygrain/core/error.hpp"
#include "polygrain/core/vec2.hpp"
#include "polygrain/detail/format.hpp"
#include "polygrain/detail/small_vector.hpp"
#include "polygrain/geometry/detail/area_moments.hpp"
#include "polygrain/geometry/detail/local_frame.hpp"
#include "polygrain/geometry/mass_properties.hpp"

namespace polygrain::geometry {

/// Relative tolerance used to clean polygon input, in units of the bounding-box diagonal D of the input:
/// - two consecutive vertices closer than merge_tolerance·D are one vertex;
/// - a vertex closer than merge_tolerance·D to the line through its neighbours is dropped (collinear);
/// - an area below (merge_tolerance·D)·D after cleaning is "zero area".
/// 1e-10 is ~10⁶ ulps of double at unit scale: far above the round-off of any vertex computation, far below
/// the shortest genuine Voronoi edge of a 40×40 tessellation (~1e-6 ℓ over 10 seeds). This is the value for
/// double; the scalar type's own value is merge_tolerance_for<S>() (below).
inline constexpr double merge_tolerance = 1e-10;

/// The cleaning tolerance of polygon<S>, relative to D: max(merge_tolerance, 256 ε_S). It must stay above the
/// round-off of the vertices (a few ε·D for computed coordinates, relative to the first vertex), or two copies
/// of one vertex survive as a zero-length edge whose turn has a random sign. double: 1e-10 (256 ε = 5.7e-14,
/// below it); float: 256 ε = 3.05e-5 (1e-10 would be 1e-3 ulps, meaningless). A float sliver thinner than
/// ~3e-5 of its length is therefore rejected as collinear rather than accepted with a random outline.
template <class S>
constexpr S merge_tolerance_for() noexcept {
  return std::max(S(merge_tolerance), S(256) * std::numeric_limits<S>::epsilon());
}

template <class S = double>
class polygon {
 public:
  using scalar_type = S;
  using point_type = vec2<S>;
  using vertex_list = polygrain::detail::small_vector<point_type, detail::inline_vertices>;

  /// From world-frame vertices in either orientation (clockwise input is reversed). Throws invalid_polygon
  /// for fewer than 3 vertices, non-finite coordinates, zero area or a non-convex (or self-winding) outline.
  polygon(point_type const* world, std::size_t n) { build(world, n); }

  /// Any contiguous range of vec2<S>: std::vector, std::array, std::initializer_list ...
  template <class Range, class = std::enable_if_t<!std::is_same_v<std::decay_t<Range>, polygon>>>
  explicit polygon(Range const& world) {
    build(std::data(world), std::size(world));
  }
  polygon(std::initializer_list<point_type> world) { build(world.begin(), world.size()); }

  std::size_t size() const noexcept { return m_vertices.size(); }
  /// Vertex k in the body frame (centroid at the origin, angle 0 = orientation at construction).
  point_type const& vertex(std::size_t k) const noexcept { return m_vertices[k]; }
  /// Outward unit normal of edge k, from vertex k to vertex k+1 (body frame).
  point_type const& normal(std::size_t k) const noexcept { return m_normals[k]; }
  vertex_list const& vertices() const noexcept { return m_vertices; }
  vertex_list const& normals() const noexcept { return m_normals; }

  S area() const noexcept { return m_area; }
  /// World position of the centroid of the input vertices (the body's initial position).
  point_type const& centroid() const noexcept { return m_centroid; }
  /// Polar second moment of area about the centroid, ∫|r|² dA; the moment of inertia is ρ·second_moment().
  S second_moment() const noexcept { return m_second_moment; }
  /// Largest distance from the centroid to a vertex (bounding circle for broad phases).
  S radius() const noexcept { return m_radius; }

  mass_properties<S> mass_properties_for(S rho) const {
    if (!(rho > 0) || !std::isfinite(rho))
      throw invalid_argument(polygrain::detail::concat("polygon: density must be finite and > 0, got ", rho));
    return {m_area, m_centroid, rho * m_area, rho * m_second_moment};
  }

  /// Writes the world vertices of the body at `position` (centroid) rotated by `angle` (radians, CCW).
  template <class OutputIt>
  OutputIt to_world(point_type const& position, S angle, OutputIt out) const {
    S const c = std::cos(angle), s = std::sin(angle);
    for (auto const& v : m_vertices) *out++ = position + point_type(c * v.x() - s * v.y(), s * v.x() + c * v.y());
    return out;
  }
  vertex_list world_vertices(point_type const& position, S angle) const {
    vertex_list w;
    w.resize(size());
    to_world(position, angle, w.begin());
    return w;
  }
  /// World vertices at the construction pose.
  vertex_list world_vertices() const { return world_vertices(m_centroid, S(0)); }

 private:
  void build(point_type const* world, std::size_t n);

  vertex_list m_vertices, m_normals;
  point_type m_centroid{};
  S m_area{}, m_second_moment{}, m_radius{};
};

template <class Range>
polygon(Range const&) -> polygon<std::decay_t<decltype(std::data(std::declval<Range const&>())->x())>>;

template <class S>
void polygon<S>::build(point_type const* world, std::size_t n) {
  using polygrain::detail::concat;
  if (n < 3) throw invalid_polygon(concat("polygon: needs at least 3 vertices, got ", n));
  for (std::size_t k = 0; k < n; ++k)
    if (!std::isfinite(world[k].x()) || !std::isfinite(world[k].y()))
      throw invalid_polygon(concat("polygon: vertex ", k, " = (", world[k].x(), ", ", world[k].y(),
                                   ") is not finite; expected finite coordinates"));

  // Work relative to the first vertex (round-off), clean, orient, check convexity.
  point_type const origin = world[0];
  vertex_list p;
  detail::shift_into(world, n, origin, p);
  point_type lo = p[0], hi = p[0];
  for (auto const& v : p) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  S const diag = (hi - lo).norm();
  S const tol = merge_tolerance_for<S>() * diag;
  if (!(diag > 0)) throw invalid_polygon(concat("polygon: all ", n, " vertices coincide; expected a positive area"));

  // Merge duplicates and drop collinear vertices until nothing changes (a removal can expose another).
  bool changed = true;
  while (changed && p.size() >= 3) {
    changed = false;
    for (std::size_t k = 0; k < p.size() && p.size() >= 3; ++k) {
      std::size_t const m = p.size();
      point_type const& prev = p[(k + m - 1) % m];
      point_type const& next = p[(k + 1) % m];
      point_type const chord = next - prev;
      S const chord_len = chord.norm();
      bool const duplicate = (p[k] - prev).norm() <= tol;
      bool const collinear = chord_len > tol ? std::abs(cross(chord, point_type(p[k] - prev))) <= tol * chord_len
                                             : (p[k] - prev).norm() <= tol;
      if (duplicate || collinear) {
        p.erase(k);
        changed = true;
        break;
      }
    }
  }
  if (p.size() < 3)
    throw invalid_polygon(concat("polygon: the ", n, " vertices are collinear or coincide (within ", merge_tolerance_for<S>(),
                                 " of the size); expected a positive area"));

  auto const moments0 = detail::compute_area_moments(p.data(), p.size(), false);
  if (!(std::abs(moments0.area) > tol * diag))
    throw invalid_polygon(concat("polygon: area ", moments0.area, " is zero within tolerance ", tol * diag,
                                 "; expected a positive area"));
  if (moments0.area < 0) p.reverse();  // clockwise input: accepted, stored CCW

  S turning = 0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    std::size_t const m = p.size();
    point_type const e0 = p[k] - p[(k + m - 1) % m];
    point_type const e1 = p[(k + 1) % m] - p[k];
    S const turn = cross(e0, e1);
    if (!(turn > 0))
      throw invalid_polygon(concat("polygon: not convex: the outline turns clockwise at vertex (",
                                   (p[k] + origin).x(), ", ", (p[k] + origin).y(), "), cross = ", turn,
                                   "; expected a convex outline"));
    turning += std::atan2(turn, e0.dot(e1));
  }
  S const two_pi = S(6.283185307179586476925286766559);
  // A dimensionless test, not a length tolerance: a convex outline winds exactly once (2π); the alternatives
  // are whole multiples of 2π away, and the sum of n atan2 carries only ~n ulps of round-off in any precision.
  if (std::abs(turning - two_pi) > S(1e-3))
    throw invalid_polygon(concat("polygon: the outline winds ", turning / two_pi,
                                 " times around its interior (self-intersecting); expected a convex outline "
                                 "that winds once"));

  auto const moments = detail::compute_area_moments(p.data(), p.size());
  m_area = moments.area;
  m_centroid = origin + moments.centroid;
  m_second_moment = moments.ixx + moments.iyy;
  m_vertices.resize(p.size());
  m_normals.resize(p.size());
  m_radius = 0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    m_vertices[k] = p[k] - moments.centroid;
    m_radius = std::max(m_radius, m_vertices[k].norm());
  }
  for (std::size_t k = 0; k < p.size(); ++k) {
    point_type const e = m_vertices[(k + 1) % p.size()] - m_vertices[k];
    m_normals[k] = point_type(e.y(), -e.x()).normalized();
  }
}

}  // namespace polygrain::geometry
