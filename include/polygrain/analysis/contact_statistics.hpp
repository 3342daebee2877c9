// SPDX-License-Identifier: MIT
// contact_statistics: coordination number over interior bodies and the fraction of sliding contacts, from the
// contact records and a per-body "on the contour" flag (targets §1.13).
#pragma once

#include <cstddef>
#include <cstdint>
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
        if (static_cast<bool>(on_contour[k])) continue;
        ++r.contact_ends;
        if (rec.force.sliding) ++r.sliding_ends;
      }
    }
    return r;
  }
};

}  // namespace polygrain::analysis
