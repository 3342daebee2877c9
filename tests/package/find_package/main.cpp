// SPDX-License-Identifier: MIT
// The README's usage example, compiled against the installed package by package.find_package and kept equal
// to README.md by package.readme_snippet. Exits non-zero when the overlap differs from the hand values.
// [readme-snippet]
#include <cmath>
#include <cstdio>
#include <polygrain/polygrain.hpp>

int main() {
  namespace geo = polygrain::geometry;
  geo::polygon<double> a{{0, 0}, {2, 0}, {2, 2}, {0, 2}};  // a 2×2 square
  geo::polygon<double> b{{1, 1}, {3, 1}, {3, 3}, {1, 3}};  // the same square moved by (1, 1)
  auto const ov = geo::convex_overlap(a.world_vertices(), b.world_vertices());
  if (!ov) return 1;
  std::printf("area %g, centroid (%g, %g), contact line (%g, %g)\n", ov->area, ov->centroid.x(), ov->centroid.y(),
              ov->contact_line.x(), ov->contact_line.y());

  // By hand: the overlap is the unit square [1,2]², and the boundaries cross at (2,1) and (1,2), so the contact
  // line is the chord between them: length √2, along ±(−1, 1).
  bool const ok = ov->crossing_count() == 2 && std::abs(ov->area - 1.0) < 1e-12 &&
                  (ov->centroid - polygrain::vec2<double>(1.5, 1.5)).norm() < 1e-12 &&
                  std::abs(ov->contact_length() - std::sqrt(2.0)) < 1e-12 && std::abs(ov->contact_line.sum()) < 1e-12;
  return ok ? 0 : 1;
}
// [readme-snippet-end]
