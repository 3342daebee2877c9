// SPDX-License-Identifier: MIT
// contact_statistics: coordination number over interior bodies and the fraction of sliding contacts, from the
// contact records and a per-body "on the contour" flag (docs/model.md §1.13). Sliding is the law's flag, or a
// Coulomb test |ft_elastic| ≥ (1 − tolerance)·μ·F_n^e at a chosen tolerance; the count runs over the interior
// bodies, or over all bodies (flags from count_all).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "polygrain/core/error.hpp"
#include "polygrain/detail/format.hpp"
#include "polygrain/engine/contact_record.hpp"

namespace polygrain::analysis {

/// Counts over the counted (interior) bodies: each contact is counted once for each of its two bodies that
/// is interior, i.e. once per branch vector, as the fabric estimators of §1.13 do. Hence
/// coordination() = N = contact ends / Np and sliding_fraction() = n_s = N_s/N = c0/a0.
struct contact_statistics {
  std::size_t counted_bodies = 0;  ///< Np: bodies not on the contour
  std::size_t contact_ends = 0;    ///< Σ over contacts of the number of its bodies that are counted
  std::size_t sliding_ends = 0;    ///< the same over sliding contacts only

  /// N = contact ends per counted body; 0 when no body is counted.
  double coordination() const noexcept {
    return counted_bodies == 0 ? 0.0 : double(contact_ends) / double(counted_bodies);
  }
  /// n_s = sliding ends / contact ends; 0 when there are no contacts.
  double sliding_fraction() const noexcept {
    return contact_ends == 0 ? 0.0 : double(sliding_ends) / double(contact_ends);
  }

  /// `on_contour[k]` true excludes body k (it owns contour segments); Flags is any indexable container of
  /// values convertible to bool (std::vector<bool>, std::vector<std::uint8_t>, ...). Every body index in
  /// `records` must be < on_contour.size().
  template <class S, class Flags>
  static contact_statistics from_records(std::vector<engine::contact_record<S>> const& records,
                                         Flags const& on_contour) {
    return count(records, on_contour, [](engine::contact_record<S> const& rec) { return rec.force.sliding; });
  }

  /// The same counts with "sliding" decided by the Coulomb test on the record's elastic parts instead of the law's
  /// flag: |ft_elastic| ≥ (1 − tolerance)·μ·max(fn_elastic, 0). tolerance = 1e-9 is the law's own rule
  /// (contact/cundall_strack.hpp), so it reproduces the flag of a relaxed state; larger tolerances also count the
  /// contacts just below the cap. A zero cap counts as sliding (as the law flags it); μ = +∞ never slides.
  /// Throws invalid_argument for μ < 0 or NaN, a tolerance outside [0, 1), a non-finite elastic force of a
  /// counted contact, or a bad body index.
  template <class S, class Flags>
  static contact_statistics from_records_coulomb(std::vector<engine::contact_record<S>> const& records,
                                                 Flags const& on_contour, S mu, S tolerance) {
    if (!(mu >= S(0)))
      throw invalid_argument(polygrain::detail::concat("contact_statistics: mu must be >= 0 (or +inf), got ", mu));
    if (!(tolerance >= S(0) && tolerance < S(1)))
      throw invalid_argument(
          polygrain::detail::concat("contact_statistics: the Coulomb tolerance must be in [0, 1), got ", tolerance));
    return count(records, on_contour, [&](engine::contact_record<S> const& rec) {
      return on_coulomb_cap(rec, mu, tolerance);
    });
  }

  /// Flags that count every body: from_records(records, count_all(n)) counts over all n bodies instead of the
  /// interior ones (each contact then has two counted ends, so n_s = sliding contacts / contacts).
  static std::vector<bool> count_all(std::size_t bodies) { return std::vector<bool>(bodies, false); }

  /// The Coulomb test of from_records_coulomb on one record (μ and tolerance unchecked).
  template <class S>
  static bool on_coulomb_cap(engine::contact_record<S> const& rec, S mu, S tolerance) {
    auto const& f = rec.force;
    if (!std::isfinite(f.fn_elastic) || !std::isfinite(f.ft_elastic))
      throw invalid_argument(polygrain::detail::concat("contact_statistics: contact (", contact::first_of(rec.key),
                                                       ", ", contact::second_of(rec.key),
                                                       ") has a non-finite elastic force: fn_elastic = ", f.fn_elastic,
                                                       ", ft_elastic = ", f.ft_elastic));
    if (mu == std::numeric_limits<S>::infinity()) return false;
    S const cap = mu * std::max(f.fn_elastic, S(0));
    return std::abs(f.ft_elastic) >= (S(1) - tolerance) * cap;
  }

 private:
  template <class S, class Flags, class Sliding>
  static contact_statistics count(std::vector<engine::contact_record<S>> const& records, Flags const& on_contour,
                                  Sliding&& sliding) {
    contact_statistics r;
    for (std::size_t k = 0; k < on_contour.size(); ++k)
      if (!static_cast<bool>(on_contour[k])) ++r.counted_bodies;
    for (auto const& rec : records) {
      std::uint32_t const ends[2] = {contact::first_of(rec.key), contact::second_of(rec.key)};
      for (auto const k : ends) {
        if (std::size_t(k) >= std::size_t(on_contour.size()))
          throw invalid_argument(polygrain::detail::concat("contact_statistics: contact (", ends[0], ", ", ends[1],
                                                           ") names body ", k, " but only ", on_contour.size(),
                                                           " bodies have a contour flag"));
      }
      int counted = 0;
      for (auto const k : ends)
        if (!static_cast<bool>(on_contour[k])) ++counted;
      if (counted == 0) continue;
      r.contact_ends += std::size_t(counted);
      if (sliding(rec)) r.sliding_ends += std::size_t(counted);
    }
    return r;
  }
};

}  // namespace polygrain::analysis
