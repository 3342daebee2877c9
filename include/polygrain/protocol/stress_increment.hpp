// SPDX-License-Identifier: MIT
// stress_increment<S>: the stress probe dσ̃(θ) = |dσ|(cos θ, sin θ) in the (dp, dq) plane and its principal
// components dσ1 = dp + dq (axial, along x̂1) and dσ3 = dp − dq (lateral, along x̂2) (docs/model.md §1.9).
#pragma once

#include <cmath>

#include "polygrain/core/error.hpp"
#include "polygrain/detail/format.hpp"

namespace polygrain::protocol {

template <class S = double>
struct stress_increment {
  S dp{}, dq{};            ///< p = (σ1+σ3)/2, q = (σ1−σ3)/2 (2D; q is half the deviator); compression positive
  S dsigma1{}, dsigma3{};  ///< principal components along x̂1 (axial) and x̂2 (lateral)

  S magnitude() const { return std::hypot(dp, dq); }

  /// The increment of magnitude |dσ| in the direction θ (degrees from the dp axis, counter-clockwise).
  /// At multiples of 45° the direction cosines are taken from an exact table, so that e.g. axial loading
  /// (45°) has dσ3 = 0 exactly rather than 1 ulp of cos − sin: the probes then stay on the stress axes.
  static stress_increment from_direction(S theta_degrees, S magnitude) {
    if (!std::isfinite(theta_degrees) || !std::isfinite(magnitude) || magnitude < 0)
      throw invalid_argument(polygrain::detail::concat("stress_increment: expected a finite direction and a finite "
                                                       "magnitude >= 0, got theta = ", theta_degrees,
                                                       "°, |dσ| = ", magnitude));
    S c, s;
    S const octant = theta_degrees / 45;
    if (octant == std::floor(octant)) {
      S const r = std::sqrt(S(0.5));
      S const cosines[8] = {1, r, 0, -r, -1, -r, 0, r};
      int const k = int(std::fmod(std::fmod(octant, S(8)) + 8, S(8)));
      c = cosines[k];
      s = cosines[(k + 6) % 8];  // sin θ = cos(θ − 90°)
    } else {
      S const t = theta_degrees * S(3.14159265358979323846264338327950288) / 180;
      c = std::cos(t);
      s = std::sin(t);
    }
    return from_pq(magnitude * c, magnitude * s);
  }

  static stress_increment from_pq(S dp, S dq) { return {dp, dq, dp + dq, dp - dq}; }
  static stress_increment from_principal(S dsigma1, S dsigma3) {
    return {(dsigma1 + dsigma3) / 2, (dsigma1 - dsigma3) / 2, dsigma1, dsigma3};
  }

  /// θ in degrees, in [0, 360).
  S direction_degrees() const {
    S const t = std::atan2(dq, dp) * 180 / S(3.14159265358979323846264338327950288);
    return t < 0 ? t + 360 : t;
  }
};

}  // namespace polygrain::protocol
