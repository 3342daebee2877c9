// SPDX-License-Identifier: MIT
// cell_list<S>: the default broad phase. A uniform grid of cells builds a Verlet list of pairs whose bounding
// circles come within a skin of each other; the list is reused until some body has moved more than half the
// skin since the last build, so most steps only filter the list.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "polygrain/contact/contact_table.hpp"
#include "polygrain/core/error.hpp"
#include "polygrain/core/vec2.hpp"
#include "polygrain/detail/format.hpp"

namespace polygrain::broadphase {

template <class S = double>
class cell_list {
 public:
  using scalar_type = S;

  /// `skin`: extra distance, in units of the largest bounding radius, kept in the Verlet list. Larger skins
  /// rebuild less often but filter more candidates per step; 0.3 suits quasi-static packings.
  cell_list() : cell_list(S(0.3)) {}
  explicit cell_list(S skin) : m_skin_factor(skin) {
    if (!(skin >= 0) || !std::isfinite(skin))
      throw invalid_argument(polygrain::detail::concat("cell_list: skin must be finite and >= 0, got ", skin));
  }

  /// Pairs {i < j} whose bounding circles overlap, |x_i − x_j| < r_i + r_j, as sorted canonical keys:
  /// exactly the pairs brute_force returns (tested), at O(N) cost.
  void find_pairs(std::vector<vec2<S>> const& x, std::vector<S> const& radius,
                  std::vector<contact::pair_key>& pairs) {
    if (needs_rebuild(x, radius)) rebuild(x, radius);
    pairs.clear();
    for (auto const k : m_verlet) {
      std::uint32_t const i = contact::first_of(k), j = contact::second_of(k);
      S const reach = radius[i] + radius[j];
      if ((x[i] - x[j]).squaredNorm() < reach * reach) pairs.push_back(k);
    }
  }

  std::size_t rebuild_count() const noexcept { return m_rebuilds; }
  std::size_t verlet_list_size() const noexcept { return m_verlet.size(); }
  /// Forces a rebuild at the next call (after bodies were added, removed or teleported).
  void invalidate() noexcept { m_built = false; }

 private:
  bool needs_rebuild(std::vector<vec2<S>> const& x, std::vector<S> const& radius) const {
    if (!m_built || x.size() != m_x0.size() || radius != m_r0) return true;
    S const limit2 = (m_skin / 2) * (m_skin / 2);
    for (std::size_t i = 0; i < x.size(); ++i)
      if ((x[i] - m_x0[i]).squaredNorm() > limit2) return true;
    return false;
  }

  void rebuild(std::vector<vec2<S>> const& x, std::vector<S> const& radius) {
    ++m_rebuilds;
    m_built = true;
    m_x0 = x;
    m_r0 = radius;
    m_verlet.clear();
    std::size_t const n = x.size();
    if (n == 0) return;
    S r_max = 0;
    vec2<S> lo = x[0], hi = x[0];
    for (std::size_t i = 0; i < n; ++i) {
      if (!x[i].allFinite() || !std::isfinite(radius[i]))
        throw numerical_error(polygrain::detail::concat("cell_list: body ", i, " has a non-finite position (",
                                                        x[i].x(), ", ", x[i].y(), ") or radius ", radius[i]));
      r_max = std::max(r_max, radius[i]);
      lo = lo.cwiseMin(x[i]);
      hi = hi.cwiseMax(x[i]);
    }
    m_skin = m_skin_factor * r_max;
    // A body moves at most skin/2 before the next rebuild, so two bodies come closer by at most one skin:
    // pairs within r_i + r_j + skin now contain every overlapping pair until then.
    S cell = std::max(2 * r_max + m_skin, std::numeric_limits<S>::min());
    // A sparse cloud (bodies flung apart) would need far more cells than bodies: grow the cells so that there
    // are at most ~4 per body. Memory stays O(N); only the filtering gets coarser.
    S const wx = hi.x() - lo.x(), wy = hi.y() - lo.y();
    S const max_cells = S(4 * n + 16);
    if ((wx / cell + 1) * (wy / cell + 1) > max_cells) cell = std::max(cell, std::sqrt(wx * wy / max_cells) + wx / max_cells + wy / max_cells);
    auto const cells_along = [&](S extent) { return std::size_t(std::floor(extent / cell)) + 1; };
    std::size_t const nx = cells_along(hi.x() - lo.x()), ny = cells_along(hi.y() - lo.y());
    // Counting sort of bodies by cell: m_start[c] .. m_start[c+1] index m_sorted. Keeps body order inside a
    // cell, so the build is deterministic.
    m_cell_of.resize(n);
    m_start.assign(nx * ny + 1, 0);
    for (std::size_t i = 0; i < n; ++i) {
      std::size_t const cx = std::min(nx - 1, std::size_t((x[i].x() - lo.x()) / cell));
      std::size_t const cy = std::min(ny - 1, std::size_t((x[i].y() - lo.y()) / cell));
      m_cell_of[i] = cy * nx + cx;
      ++m_start[m_cell_of[i] + 1];
    }
    for (std::size_t c = 0; c < nx * ny; ++c) m_start[c + 1] += m_start[c];
    m_sorted.resize(n);
    m_fill.assign(m_start.begin(), m_start.end() - 1);
    for (std::size_t i = 0; i < n; ++i) m_sorted[m_fill[m_cell_of[i]]++] = std::uint32_t(i);

    for (std::size_t i = 0; i < n; ++i) {
      std::size_t const cx = m_cell_of[i] % nx, cy = m_cell_of[i] / nx;
      for (std::size_t yy = (cy > 0 ? cy - 1 : 0); yy <= std::min(ny - 1, cy + 1); ++yy)
        for (std::size_t xx = (cx > 0 ? cx - 1 : 0); xx <= std::min(nx - 1, cx + 1); ++xx) {
          std::size_t const c = yy * nx + xx;
          for (std::size_t s = m_start[c]; s < m_start[c + 1]; ++s) {
            std::uint32_t const j = m_sorted[s];
            if (j <= i) continue;
            S const reach = radius[i] + radius[j] + m_skin;
            if ((x[i] - x[j]).squaredNorm() < reach * reach)
              m_verlet.push_back(contact::make_pair_key(std::uint32_t(i), j));
          }
        }
    }
    std::sort(m_verlet.begin(), m_verlet.end());
  }

  S m_skin_factor, m_skin = 0;
  bool m_built = false;
  std::size_t m_rebuilds = 0;
  std::vector<vec2<S>> m_x0;
  std::vector<S> m_r0;
  std::vector<contact::pair_key> m_verlet;
  std::vector<std::size_t> m_cell_of, m_start, m_fill;
  std::vector<std::uint32_t> m_sorted;
};

}  // namespace polygrain::broadphase
