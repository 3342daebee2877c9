// SPDX-License-Identifier: MIT
// The contact line of docs/model.md §1.3 computed independently of the library, for the oracle and extremes
// tests: no assign_contact_line, no ordering along ∂(a ∩ b). Every edge of a against every edge of b by a plain
// parametric segment–segment intersection in long double (edge parameters half-open, [0, 1), so a crossing
// through a vertex is counted once), the crossings ordered along ∂a (edge index, then parameter), each piece of
// ∂a from an entry into b to the next exit is a chord, and C = Σ chords flipped onto the longest.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

#include "polygrain/core/vec2.hpp"

namespace polygrain_test {

struct reference_line {
  /// A crossing within 1e-9 (edge parameter) of a vertex, collinear overlapping edges, or entries and exits
  /// that do not alternate along ∂a: a touching configuration the tests do not compare.
  bool degenerate = false;
  std::size_t crossings = 0;
  polygrain::vec2<long double> line = polygrain::vec2<long double>::Zero();
};

/// a, b: convex CCW polygons, any container of points with x(), y() and operator[].
template <class Cell>
reference_line independent_contact_line(Cell const& a, Cell const& b) {
  using lp = polygrain::vec2<long double>;
  struct hit {
    std::size_t edge;
    long double t;
    bool entry;
    lp p;
  };
  std::vector<hit> hits;
  reference_line r;
  std::size_t const na = a.size(), nb = b.size();
  auto at = [](Cell const& c, std::size_t k) { return lp((long double)c[k].x(), (long double)c[k].y()); };
  auto cross2 = [](lp const& u, lp const& v) { return u.x() * v.y() - u.y() * v.x(); };
  for (std::size_t i = 0; i < na; ++i) {
    lp const a0 = at(a, i), da = at(a, (i + 1) % na) - a0;
    for (std::size_t j = 0; j < nb; ++j) {
      lp const b0 = at(b, j), db = at(b, (j + 1) % nb) - b0;
      long double const denom = cross2(da, db);
      if (denom == 0) {
        if (cross2(b0 - a0, da) == 0) r.degenerate = true;  // collinear edges
        continue;
      }
      long double const t = cross2(b0 - a0, db) / denom, u = cross2(b0 - a0, da) / denom;
      if (t < 0 || t >= 1 || u < 0 || u >= 1) continue;
      long double const margin = 1e-9L;
      if (t < margin || t > 1 - margin || u < margin || u > 1 - margin) r.degenerate = true;
      hits.push_back({i, t, denom < 0, lp(a0 + t * da)});  // a's edge heads into b iff cross(db, da) > 0
    }
  }
  std::sort(hits.begin(), hits.end(),
            [](hit const& l, hit const& h) { return l.edge < h.edge || (l.edge == h.edge && l.t < h.t); });
  r.crossings = hits.size();
  if (hits.empty() || hits.size() % 2 != 0) return r;
  std::size_t first = 0;
  while (first < hits.size() && !hits[first].entry) ++first;
  std::vector<lp> chords;
  for (std::size_t k = 0; k + 1 < hits.size(); k += 2) {
    hit const& in = hits[(first + k) % hits.size()];
    hit const& out = hits[(first + k + 1) % hits.size()];
    if (!in.entry || out.entry) {
      r.degenerate = true;
      return r;
    }
    chords.push_back(out.p - in.p);
  }
  std::size_t ref = 0;
  for (std::size_t k = 1; k < chords.size(); ++k)
    if (chords[k].squaredNorm() > chords[ref].squaredNorm()) ref = k;
  for (auto const& c : chords) r.line += c.dot(chords[ref]) >= 0 ? c : lp(-c);
  return r;
}

}  // namespace polygrain_test
