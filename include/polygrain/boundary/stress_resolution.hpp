// SPDX-License-Identifier: MIT
// stress_error_bound() and require_resolved_stress(): whether the scalar type S can resolve the contact forces of a
// sample held at a boundary stress σ (docs/model.md §1.4, §1.5): the forces are kn·A/L_c, with A/L_c the overlap depth
// δ ≈ (σ/kn)·ℓ, computed from vertices known only to ε·X (X the largest |coordinate|).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include "polygrain/core/error.hpp"
#include "polygrain/detail/format.hpp"

namespace polygrain::boundary {

/// The relative error of the stress carried by a sample whose overlaps are δ = (σ/kn)·ℓ deep, with vertices at
/// coordinates up to X in scalar type S, is about stress_error_factor·ε·X/δ. Measured on the seeded 10×10 test
/// packing (X = 10 ℓ) in float after relaxation: |σ/p − 1| = 3.0e-4 at σ/kn = 1e-2 (2.5 ε·X/δ) and 3.5e-3 at 1e-3
/// (3 ε·X/δ), the residual unbalanced force 1e-4 and 3e-3 of ⟨f_n⟩; 8 keeps a factor 2 of margin.
inline constexpr double stress_error_factor = 8;

/// The largest relative stress error the stress contour and the protocols accept by default
/// (stress_contour_options::max_stress_error).
inline constexpr double default_max_stress_error = 1e-2;

/// stress_error_factor·ε·X / ((|σ|/kn)·ℓ): the relative error to expect of the stress (and of the contact forces
/// carrying it) at |σ|/kn = sigma_over_kn on polygons of size ℓ at coordinates up to X; +∞ at σ = 0.
template <class S>
S stress_error_bound(S sigma_over_kn, S ell, S coordinate_magnitude) {
  S const depth = std::abs(sigma_over_kn) * ell;
  if (!(depth > 0)) return std::numeric_limits<S>::infinity();
  // X is at least ℓ: the vertices of a polygon of size ℓ span ℓ, wherever the origin is.
  S const x = std::max(coordinate_magnitude, ell);
  return S(stress_error_factor) * std::numeric_limits<S>::epsilon() * x / depth;
}

namespace detail {
template <class S>
char const* scalar_name() {
  if constexpr (std::is_same_v<S, float>) return "float";
  else if constexpr (std::is_same_v<S, double>) return "double";
  else if constexpr (std::is_same_v<S, long double>) return "long double";
  else return "this scalar type";
}
}  // namespace detail

/// Throws numerical_error naming the reason when stress_error_bound(σ/kn, ℓ, X) > max_error: the overlap depth
/// (σ/kn)·ℓ is not well above the round-off ε·X of the coordinates, so the contact forces, and with them every
/// stress measured on the sample, would be round-off. `who` starts the message. Also rejects non-finite or
/// non-positive inputs (invalid_argument).
template <class S>
void require_resolved_stress(char const* who, S sigma, S kn, S ell, S coordinate_magnitude,
                             S max_error = S(default_max_stress_error)) {
  using polygrain::detail::concat;
  if (!(kn > 0) || !std::isfinite(kn) || !(ell > 0) || !std::isfinite(ell) || !std::isfinite(sigma) ||
      !(coordinate_magnitude >= 0) || !std::isfinite(coordinate_magnitude) || !(max_error > 0))
    throw invalid_argument(concat(who, ": the resolution check needs finite kn > 0, length scale > 0, stress, "
                                       "coordinate magnitude >= 0 and max_error > 0; got kn = ", kn, ", length scale = ",
                                  ell, ", stress = ", sigma, ", coordinate magnitude = ", coordinate_magnitude,
                                  ", max_error = ", max_error));
  S const bound = stress_error_bound(sigma / kn, ell, coordinate_magnitude);
  if (bound <= max_error) return;
  S const eps = std::numeric_limits<S>::epsilon();
  S const x = std::max(coordinate_magnitude, ell);
  throw numerical_error(concat(
      who, ": stress/kn = ", sigma / kn, " is below what ", detail::scalar_name<S>(), " resolves at coordinates of "
      "magnitude ", coordinate_magnitude, ": the overlap depth (stress/kn)·length scale = ", std::abs(sigma / kn) * ell,
      " must be at least ", stress_error_factor, "·eps·X/max_error = ", S(stress_error_factor) * eps * x / max_error,
      " (eps = ", eps, ", length scale ", ell, "), or the contact forces are round-off (expected stress error ", bound,
      " > max_error ", max_error, "). Use a wider scalar type, a larger stress/kn, or coordinates nearer the origin "
      "(docs/protocol.md, \"Numerical resolution\")"));
}

}  // namespace polygrain::boundary
