// SPDX-License-Identifier: MIT
// contact_record<S>: one contact of the last step as the analysis sees it: the pair, its geometry and the
// force the law returned. simulation::contacts() lists them in ascending pair-key order.
#pragma once

#include "polygrain/contact/contact_force.hpp"
#include "polygrain/contact/contact_geometry.hpp"
#include "polygrain/contact/contact_table.hpp"
#include "polygrain/geometry/overlap.hpp"

namespace polygrain::engine {

template <class S>
struct contact_record {
  contact::pair_key key{};                  ///< canonical pair, i = first_of(key) < j = second_of(key)
  contact::contact_geometry<S> geometry{};  ///< n̂ from i to j, x_c, branch vectors, A, L_c
  contact::contact_force<S> force{};        ///< force on i = −fn n̂ − ft t̂
  unsigned crossings = 0;                   ///< boundary crossings of the overlap (2 normally; 4, 6 pathological)
  geometry::contact_line_kind line_kind = geometry::contact_line_kind::chords;
};

}  // namespace polygrain::engine
