// SPDX-License-Identifier: MIT
// force_statistics<S>: the contact forces of the interior contacts normalised by their mean normal force, one row
// per contact (f_n/⟨f_n⟩, f_t/⟨f_n⟩, sliding flag, orientation) for the scatter of Fig. 12, plus summary numbers.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "polygrain/core/error.hpp"
#include "polygrain/core/vec2.hpp"
#include "polygrain/detail/format.hpp"
#include "polygrain/engine/contact_record.hpp"

namespace polygrain::analysis {

/// The selected contacts are those with at least one body not on the contour (the contacts fabric counts),
/// each taken once, whatever its number of interior ends. All forces are the record's totals (elastic plus
/// viscous); the Coulomb test uses the elastic parts, which is what the law caps (|ft_e| ≤ μ·max(fn_e, 0)).
template <class S = double>
struct force_statistics {
  struct row {
    std::uint32_t i = 0, j = 0;  ///< the pair, i < j
    S fn{};                      ///< f_n/⟨f_n⟩
    S ft{};                      ///< f_t/⟨f_n⟩, signed (the force on i is −ft·t̂)
    /// Orientation of the branch vector of the first counted end (i if i is interior, else j), degrees in
    /// [0°, 180°) from x̂1 (axial: ϕ and ϕ + 180° are the same).
    S phi_deg{};
    /// |ft_e|/(μ·max(fn_e, 0)): 1 on the Coulomb line, ≤ 1 for the paper's law; 0 for μ = ∞ or ft_e = 0,
    /// +∞ when the cap is 0 but ft_e ≠ 0.
    S coulomb_ratio{};
    bool sliding = false;  ///< the record's force.sliding
  };

  std::vector<row> rows;  ///< in the order of the records
  S mean_fn{};            ///< ⟨f_n⟩ over the selected contacts, in force units: the normaliser
  S mean_abs_ft{};        ///< ⟨|f_t|⟩/⟨f_n⟩
  S max_fn{};             ///< max f_n/⟨f_n⟩
  S max_abs_ft{};         ///< max |f_t|/⟨f_n⟩
  S sliding_fraction{};   ///< sliding contacts / selected contacts (per contact, not per end as n_s)
  S coulomb_fraction{};   ///< contacts with coulomb_ratio ≥ 1 − tolerance / selected contacts

  std::size_t contacts() const noexcept { return rows.size(); }

  /// `on_contour[k]` true excludes body k; every body index in `records` must be < on_contour.size(). mu ≥ 0
  /// (+∞ allowed) is the friction coefficient, tolerance in [0, 1) the relative slack of the Coulomb test.
  /// Throws invalid_argument for bad arguments, a bad body index, non-finite forces or when no contact is
  /// selected; numerical_error when ⟨f_n⟩ ≤ 0 (nothing to normalise by).
  template <class Flags>
  static force_statistics from_records(std::vector<engine::contact_record<S>> const& records, Flags const& on_contour,
                                       S mu, S tolerance = S(1e-6)) {
    if (!(mu >= 0))
      throw invalid_argument(polygrain::detail::concat("force_statistics: mu must be >= 0 (or +inf), got ", mu));
    if (!(tolerance >= 0 && tolerance < 1))
      throw invalid_argument(
          polygrain::detail::concat("force_statistics: the Coulomb tolerance must be in [0, 1), got ", tolerance));
    force_statistics r;
    S sum_fn = 0;
    for (auto const& rec : records) {
      std::uint32_t const ends[2] = {contact::first_of(rec.key), contact::second_of(rec.key)};
      vec2<S> const* branch = nullptr;
      for (int e = 1; e >= 0; --e) {
        std::uint32_t const k = ends[e];
        if (std::size_t(k) >= std::size_t(on_contour.size()))
          throw invalid_argument(polygrain::detail::concat("force_statistics: contact (", ends[0], ", ", ends[1],
                                                           ") names body ", k, " but only ", on_contour.size(),
                                                           " bodies have a contour flag"));
        if (!static_cast<bool>(on_contour[k])) branch = e == 0 ? &rec.geometry.branch_i : &rec.geometry.branch_j;
      }
      if (branch == nullptr) continue;  // both bodies on the contour
      auto const& f = rec.force;
      if (!std::isfinite(f.fn) || !std::isfinite(f.ft) || !std::isfinite(f.fn_elastic) || !std::isfinite(f.ft_elastic))
        throw invalid_argument(polygrain::detail::concat(
            "force_statistics: contact (", ends[0], ", ", ends[1], ") has a non-finite force: fn = ", f.fn,
            ", ft = ", f.ft, ", fn_elastic = ", f.fn_elastic, ", ft_elastic = ", f.ft_elastic));
      row w;
      w.i = ends[0];
      w.j = ends[1];
      w.fn = f.fn;
      w.ft = f.ft;
      w.sliding = f.sliding;
      S const t = std::atan2(branch->y(), branch->x()) * 180 / S(3.14159265358979323846264338327950288);
      w.phi_deg = t < 0 ? t + 180 : t;
      if (w.phi_deg >= 180) w.phi_deg -= 180;
      S const cap = mu * std::max(f.fn_elastic, S(0));
      S const fte = std::abs(f.ft_elastic);
      w.coulomb_ratio = fte == 0 || mu == std::numeric_limits<S>::infinity()
                            ? S(0)
                            : (cap == 0 ? std::numeric_limits<S>::infinity() : fte / cap);
      sum_fn += f.fn;
      r.rows.push_back(w);
    }
    if (r.rows.empty())
      throw invalid_argument(polygrain::detail::concat("force_statistics: no contact has a body off the contour (",
                                                       records.size(), " records)"));
    S const n = S(r.rows.size());
    r.mean_fn = sum_fn / n;
    if (!(r.mean_fn > 0))
      throw numerical_error(polygrain::detail::concat(
          "force_statistics: the mean normal force must be > 0 to normalise by, got ", r.mean_fn));
    S sum_ft = 0;
    std::size_t sliding = 0, coulomb = 0;
    r.max_fn = -std::numeric_limits<S>::infinity();
    for (auto& w : r.rows) {
      w.fn /= r.mean_fn;
      w.ft /= r.mean_fn;
      sum_ft += std::abs(w.ft);
      r.max_fn = std::max(r.max_fn, w.fn);
      r.max_abs_ft = std::max(r.max_abs_ft, std::abs(w.ft));
      if (w.sliding) ++sliding;
      if (w.coulomb_ratio >= 1 - tolerance) ++coulomb;
    }
    r.mean_abs_ft = sum_ft / n;
    r.sliding_fraction = S(sliding) / n;
    r.coulomb_fraction = S(coulomb) / n;
    return r;
  }
};

}  // namespace polygrain::analysis
