// SPDX-License-Identifier: MIT
// Differential tests: convex_clipper (the fast default) against boost_geometry_overlap (the Boost.Geometry
// reference) on 1.2·10⁵ random Voronoi-like cell pairs, plus the reference's own known-answer checks.

// Before any include: Boost.Geometry without robustness rescaling (see boost_geometry_overlap.hpp). The
// CMake target defines it too, for every source file of this executable (see CMakeLists.txt for the ODR).
#ifndef BOOST_GEOMETRY_NO_ROBUSTNESS
#define BOOST_GEOMETRY_NO_ROBUSTNESS
#endif

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iomanip>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "catch.hpp"
#include "polygrain/geometry/boost_geometry_overlap.hpp"
#include "polygrain/geometry/convex_clipper.hpp"
#include "polygrain/geometry/convex_overlap.hpp"
#include "support/random_cells.hpp"
#include "support/reference_contact_line.hpp"

namespace {

using polygrain::vec2;
using polygrain::geometry::boost_geometry_overlap;
using polygrain::geometry::contact_line_kind;
using polygrain::geometry::convex_clipper;
using polygrain::geometry::convex_overlap;
using polygrain::geometry::overlap;
using polygrain_test::cell;
using polygrain_test::cell_pair;
using point = vec2<double>;

std::vector<point> box(double x0, double y0, double x1, double y1) {
  return {point(x0, y0), point(x1, y0), point(x1, y1), point(x0, y1)};
}

/// The pair as C++ source with round-trip precision, to paste into a regression test.
template <class Cell>
std::string describe(Cell const& a, Cell const& b) {
  std::ostringstream os;
  os << std::setprecision(std::numeric_limits<double>::max_digits10);
  for (auto const* c : {&a, &b}) {
    os << (c == &a ? "a = {" : "b = {");
    for (auto const& p : *c) os << "{" << double(p.x()) << ", " << double(p.y()) << "}, ";
    os << "}\n";
  }
  return os.str();
}

/// Largest distance between the crossings of f and g after the best rotation by an even offset: both lists
/// start at an entry, not necessarily the same one (−1 if the counts differ).
template <class S>
double crossing_distance(overlap<S> const& f, overlap<double> const& g) {
  std::size_t const n = g.points.size();
  if (f.points.size() != n) return -1;
  double best = n == 0 ? 0 : std::numeric_limits<double>::infinity();
  for (std::size_t r = 0; r < n; r += 2) {
    double worst = 0;
    for (std::size_t k = 0; k < n; ++k)
      worst = std::max(worst, (f.points[(k + r) % n].template cast<double>() - g.points[k]).norm());
    best = std::min(best, worst);
  }
  return best;
}

using polygrain_test::independent_contact_line;
using polygrain_test::reference_line;

/// Distance between a library contact line and the reference, up to the arbitrary overall sign (the contact law
/// orients n̂ itself), relative to the reference length. For a floored line only the direction is compared.
template <class S>
double line_error(overlap<S> const& o, reference_line const& r) {
  vec2<long double> const f(o.contact_line.x(), o.contact_line.y());
  long double const len = r.line.norm();
  if (o.line_kind == contact_line_kind::floored) {
    long double const fl = f.norm();
    return double(std::abs(f.x() * r.line.y() - f.y() * r.line.x()) / (fl * len));
  }
  return double(std::min((f - r.line).norm(), (f + r.line).norm()) / len);
}

double cell_area(cell const& c) { return polygrain_test::detail::signed_area(c); }

struct worst_error {
  double value = 0;
  std::size_t index = 0;
  void update(double v, std::size_t k) {
    if (v > value) value = v, index = k;
  }
};

}  // namespace

TEST_CASE("boost_geometry_overlap: two offset unit squares", "[geometry][oracle]") {
  auto const a = box(0, 0, 1, 1), b = box(0.5, 0.5, 1.5, 1.5);
  auto const o = convex_overlap(a, b, boost_geometry_overlap{});
  REQUIRE(o);
  CHECK(o->area == Approx(0.25).epsilon(1e-15));
  CHECK(o->centroid.x() == Approx(0.75).epsilon(1e-15));
  CHECK(o->centroid.y() == Approx(0.75).epsilon(1e-15));
  // ∂(a ∩ b) runs along b's bottom edge to (1, 0.5), where it switches to ∂a: that is the entry.
  REQUIRE(o->crossing_count() == 2);
  CHECK(o->points[0] == point(1, 0.5));
  CHECK(o->points[1] == point(0.5, 1));
  CHECK(o->line_kind == contact_line_kind::chords);
  CHECK(o->contact_line == point(-0.5, 0.5));
}

TEST_CASE("boost_geometry_overlap: crossed rectangles give four crossings and C = the sum of flipped chords",
          "[geometry][oracle]") {
  auto const a = box(-2, -0.5, 2, 0.5), b = box(-0.5, -2, 0.5, 2);
  auto const o = convex_overlap(a, b, boost_geometry_overlap{});
  REQUIRE(o);
  CHECK(o->area == Approx(1).epsilon(1e-15));
  REQUIRE(o->crossing_count() == 4);
  // Entries at even indices: a's top edge enters b at (0.5, 0.5), its bottom edge at (−0.5, −0.5).
  for (std::size_t k = 0; k < 4; k += 2) CHECK((o->points[k] == point(0.5, 0.5) || o->points[k] == point(-0.5, -0.5)));
  // The two chords are opposite; flipped onto the longest they add up instead of cancelling.
  CHECK(std::abs(o->contact_line.x()) == Approx(2).epsilon(1e-15));
  CHECK(o->contact_line.y() == 0);
  CHECK(o->line_kind == contact_line_kind::chords);
}

TEST_CASE("boost_geometry_overlap: disjoint, edge-sharing and contained polygons", "[geometry][oracle]") {
  auto const a = box(0, 0, 1, 1);
  CHECK_FALSE(convex_overlap(a, box(2, 0, 3, 1), boost_geometry_overlap{}));
  CHECK_FALSE(convex_overlap(a, box(1, 0, 2, 1), boost_geometry_overlap{}));  // touching neighbours
  auto const inner = box(0.25, 0.25, 0.75, 0.5);
  auto const o = convex_overlap(a, inner, boost_geometry_overlap{});
  REQUIRE(o);
  CHECK(o->area == Approx(0.125).epsilon(1e-15));
  CHECK(o->crossing_count() == 0);
  CHECK(o->line_kind == contact_line_kind::principal_axis);
  CHECK(std::abs(o->contact_line.y()) < 1e-15);  // along the long side of the inner box
  CHECK_THROWS_AS(
      convex_overlap(box(0, 0, 1, 1), std::vector<point>{point(0, 0), point(1, 0)}, boost_geometry_overlap{}),
      polygrain::invalid_polygon);
}

TEST_CASE("convex_overlap: convex_clipper agrees with the Boost.Geometry reference on random cell pairs",
          "[geometry][oracle]") {
  // 10⁵ shallow and deep pairs of round cells (almost all 2 crossings) and 2·10⁴ crossed elongated ones
  // (mostly 4), so that the ordering of the crossings and the chord flips are exercised too.
  std::vector<cell_pair> pairs = polygrain_test::random_pairs(0x5eed'0001, 100000);
  polygrain_test::random_source rng(0x5eed'0002);
  for (int k = 0; k < 20000; ++k) pairs.push_back(polygrain_test::crossed_pair(rng));

  worst_error area, centroid, points, line, independent_line;
  std::size_t reference_checked = 0, reference_skipped = 0, reference_mismatch = 0;
  std::size_t count_mismatch = 0, presence_mismatch = 0, kind_mismatch = 0, first_bad = pairs.size();
  std::size_t crossings_hist[4] = {0, 0, 0, 0};  // 0, 2, 4, ≥ 6 crossings
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    cell const& a = pairs[k].a;
    cell const& b = pairs[k].b;
    auto const f = convex_overlap(a, b, convex_clipper{});
    auto const g = convex_overlap(a, b, boost_geometry_overlap{});
    if (!f || !g) {
      ++presence_mismatch;
      first_bad = std::min(first_bad, k);
      continue;
    }
    double const size = std::sqrt(std::min(cell_area(a), cell_area(b)));  // ≈ 1 by construction
    area.update(std::abs(f->area - g->area) / g->area, k);
    centroid.update((f->centroid - g->centroid).norm() / size, k);
    double const dp = crossing_distance(*f, *g);
    if (dp < 0) {
      ++count_mismatch;
      first_bad = std::min(first_bad, k);
      continue;
    }
    crossings_hist[std::min<std::size_t>(g->crossing_count() / 2, 3)]++;
    points.update(dp / size, k);
    line.update((f->contact_line - g->contact_line).norm() / g->contact_length(), k);
    // Both strategies against the independent chord sum (assign_contact_line is shared, so the comparison above
    // cannot see an error in it).
    reference_line const ref = independent_contact_line(a, b);
    if (ref.degenerate) {
      ++reference_skipped;
    } else if (ref.crossings != g->crossing_count() || (ref.crossings == 0) != (f->line_kind == contact_line_kind::principal_axis)) {
      ++reference_mismatch, first_bad = std::min(first_bad, k);
    } else if (ref.crossings > 0) {
      independent_line.update(std::max(line_error(*f, ref), line_error(*g, ref)), k);
      ++reference_checked;
    }
    if (f->line_kind != g->line_kind) ++kind_mismatch, first_bad = std::min(first_bad, k);
  }

  WARN("convex_clipper vs Boost.Geometry over "
       << pairs.size() << " pairs: worst relative area error " << area.value << ", centroid " << centroid.value
       << " (of the cell size), crossings " << points.value << ", contact line " << line.value
       << " (against each other), " << independent_line.value << " (against the independent chord sum, "
       << reference_checked << " pairs checked, " << reference_skipped << " near-degenerate skipped)"
       << "; pairs with 2/4/>=6 crossings: " << crossings_hist[1] << "/" << crossings_hist[2] << "/"
       << crossings_hist[3]);
  {
    INFO("first pair on which the strategies disagree in kind (#"
         << first_bad << "):\n"
         << (first_bad < pairs.size() ? describe(pairs[first_bad].a, pairs[first_bad].b) : std::string("none")));
    CHECK(presence_mismatch == 0);
    CHECK(count_mismatch == 0);
    CHECK(kind_mismatch == 0);
    CHECK(reference_mismatch == 0);
  }
  INFO("worst area pair:\n" << describe(pairs[area.index].a, pairs[area.index].b));
  INFO("worst centroid pair:\n" << describe(pairs[centroid.index].a, pairs[centroid.index].b));
  INFO("worst contact-line pair:\n" << describe(pairs[line.index].a, pairs[line.index].b));
  CHECK(area.value <= 1e-10);
  CHECK(centroid.value <= 1e-10);
  CHECK(points.value <= 1e-10);
  CHECK(line.value <= 1e-9);
  INFO("worst pair against the independent contact line:\n"
       << describe(pairs[independent_line.index].a, pairs[independent_line.index].b));
  CHECK(independent_line.value <= 1e-9);
  CHECK(reference_checked >= pairs.size() * 99 / 100);
  // The population must keep exercising multiple crossings, or the ordering checks above mean little.
  CHECK(crossings_hist[2] >= 10000);
}

TEST_CASE("convex_overlap: exactly touching neighbours overlap in neither strategy", "[geometry][oracle]") {
  // The configuration of every contact of a fresh tessellation; Boost.Geometry handles it without
  // robustness rescaling too (its failures are near-collinear edges that are not exactly shared).
  polygrain_test::random_source rng(0x5eed'0004);
  std::size_t clipper_overlaps = 0, oracle_overlaps = 0;
  for (int k = 0; k < 5000; ++k) {
    cell_pair const p = polygrain_test::edge_sharing_pair(rng);
    clipper_overlaps += convex_overlap(p.a, p.b, convex_clipper{}).has_value();
    oracle_overlaps += convex_overlap(p.a, p.b, boost_geometry_overlap{}).has_value();
  }
  CHECK(clipper_overlaps == 0);
  CHECK(oracle_overlaps == 0);
}

TEST_CASE("convex_overlap: convex_clipper in float agrees with the double reference within float round-off",
          "[geometry][oracle]") {
  // Inputs rounded to float once; the reference sees exactly the same (float-representable) polygons. The
  // area error is absolute in units of the cell area: the shoelace terms are O(cell size²) whatever the
  // overlap, so a 0.5 % overlap is only ~eps_f·200 accurate in relative terms.
  auto const pairs = polygrain_test::random_pairs(0x5eed'0003, 10000);
  double const eps = std::numeric_limits<float>::epsilon();
  double worst_area = 0, worst_centroid = 0, worst_line = 0, worst_independent = 0;
  std::size_t count_mismatch = 0, first_bad = pairs.size();
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    auto const af = polygrain_test::cast_cell<float>(pairs[k].a), bf = polygrain_test::cast_cell<float>(pairs[k].b);
    std::vector<point> a2(af.size()), b2(bf.size());
    for (std::size_t i = 0; i < af.size(); ++i) a2[i] = af[i].cast<double>();
    for (std::size_t i = 0; i < bf.size(); ++i) b2[i] = bf[i].cast<double>();
    auto const f = convex_overlap(af, bf);
    auto const g = convex_overlap(a2, b2, boost_geometry_overlap{});
    REQUIRE(f);
    REQUIRE(g);
    double const size2 = std::min(cell_area(a2), cell_area(b2));
    double const size = std::sqrt(size2);
    worst_area = std::max(worst_area, std::abs(double(f->area) - g->area) / size2);
    worst_centroid = std::max(worst_centroid, (f->centroid.cast<double>() - g->centroid).norm() / size);
    if (f->crossing_count() != g->crossing_count()) {
      ++count_mismatch, first_bad = std::min(first_bad, k);
      continue;
    }
    worst_line = std::max(worst_line, (f->contact_line.cast<double>() - g->contact_line).norm() / size);
    reference_line const ref = independent_contact_line(a2, b2);
    if (!ref.degenerate && ref.crossings == f->crossing_count() && f->line_kind == contact_line_kind::chords) {
      vec2<long double> const fl(f->contact_line.x(), f->contact_line.y());
      worst_independent =
          std::max(worst_independent, double(std::min((fl - ref.line).norm(), (fl + ref.line).norm())) / size);
    }
  }
  WARN("float convex_clipper vs double Boost.Geometry over "
       << pairs.size() << " pairs, in units of float eps: "
       << "area " << worst_area / eps << " (of the cell area), centroid " << worst_centroid / eps << ", contact line "
       << worst_line / eps << " (of the cell size), against the independent chord sum " << worst_independent / eps);
  INFO("first crossing-count mismatch (#"
       << first_bad << "):\n"
       << (first_bad < pairs.size() ? describe(pairs[first_bad].a, pairs[first_bad].b) : std::string("none")));
  CHECK(count_mismatch == 0);
  CHECK(worst_area <= 8 * eps);
  CHECK(worst_centroid <= 64 * eps);
  CHECK(worst_line <= 64 * eps);
  CHECK(worst_independent <= 64 * eps);
}
