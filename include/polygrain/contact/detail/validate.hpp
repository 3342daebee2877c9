// SPDX-License-Identifier: MIT
// Private: parameter checks shared by the contact-law parts. Each throws polygrain::invalid_argument naming
// the part, the parameter, the offending value and what was expected.
#pragma once

#include <cmath>

#include "polygrain/core/error.hpp"
#include "polygrain/detail/format.hpp"

namespace polygrain::contact::detail {

/// value must be finite and ≥ 0.
template <class S>
S require_nonnegative(char const* where, char const* name, S value) {
  if (!(value >= S(0)) || !std::isfinite(value))
    throw invalid_argument(polygrain::detail::concat(where, ": ", name, " must be a finite number >= 0, got ", value));
  return value;
}

/// value must be finite and > 0.
template <class S>
S require_positive(char const* where, char const* name, S value) {
  if (!(value > S(0)) || !std::isfinite(value))
    throw invalid_argument(polygrain::detail::concat(where, ": ", name, " must be a finite number > 0, got ", value));
  return value;
}

/// A Coulomb coefficient: ≥ 0, and +∞ allowed, which means `infinity_means` (e.g. "the no-slip mode").
template <class S>
S require_friction_coefficient(char const* where, char const* name, S value, char const* infinity_means) {
  if (!(value >= S(0)))  // also rejects NaN
    throw invalid_argument(polygrain::detail::concat(where, ": ", name, " must be >= 0 (or +inf for ", infinity_means,
                                                     "), got ", value));
  return value;
}

}  // namespace polygrain::contact::detail
