// SPDX-License-Identifier: MIT
// loading_mode: the principal modes of loading of Table I of the paper, with the 135°/315° rows corrected
// (docs/model.md §1.9 and errata 6: 135° gives dσ1 = 0, dσ3 < 0, lateral *stretching*; 315° lateral *loading*).
#pragma once

#include <cmath>
#include <cstdint>

#include "polygrain/core/error.hpp"
#include "polygrain/detail/format.hpp"

namespace polygrain::protocol {

enum class loading_mode : std::uint8_t {
  isotropic_compression,  ///<   0°: dp > 0, dq = 0
  axial_loading,          ///<  45°: dσ1 > 0, dσ3 = 0
  pure_shear_loading,     ///<  90°: dp = 0, dq > 0
  lateral_stretching,     ///< 135°: dσ1 = 0, dσ3 < 0   (the paper's Table I says "lateral loading")
  isotropic_expansion,    ///< 180°: dp < 0, dq = 0
  axial_stretching,       ///< 225°: dσ1 < 0, dσ3 = 0
  pure_shear_unloading,   ///< 270°: dp = 0, dq < 0
  lateral_loading,        ///< 315°: dσ1 = 0, dσ3 > 0   (the paper's Table I says "lateral stretching")
};

inline char const* name(loading_mode m) noexcept {
  switch (m) {
    case loading_mode::isotropic_compression: return "isotropic compression";
    case loading_mode::axial_loading: return "axial loading";
    case loading_mode::pure_shear_loading: return "pure shear (dq > 0)";
    case loading_mode::lateral_stretching: return "lateral stretching";
    case loading_mode::isotropic_expansion: return "isotropic expansion";
    case loading_mode::axial_stretching: return "axial stretching";
    case loading_mode::pure_shear_unloading: return "pure shear (dq < 0)";
    case loading_mode::lateral_loading: return "lateral loading";
  }
  return "?";
}

/// The principal mode of the direction θ (degrees); θ must be a multiple of 45°.
template <class S>
loading_mode principal_loading_mode(S theta_degrees) {
  S const octant = theta_degrees / 45;
  if (!std::isfinite(theta_degrees) || octant != std::floor(octant))
    throw invalid_argument(polygrain::detail::concat("principal_loading_mode: expected a multiple of 45°, got ",
                                                     theta_degrees, "°"));
  return static_cast<loading_mode>(int(std::fmod(std::fmod(octant, S(8)) + 8, S(8))));
}

}  // namespace polygrain::protocol
