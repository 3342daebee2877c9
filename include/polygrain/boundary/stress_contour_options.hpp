// SPDX-License-Identifier: MIT
// stress_contour_options<S>: the parameters of the stress-controlled external contour (boundary::stress_contour):
// boundary damping γb and where it acts, and when the contour is recomputed (docs/model.md §1.5, §1.7, errata 5, 26).
#pragma once

#include <cstddef>
#include <cstdint>

#include "polygrain/boundary/stress_resolution.hpp"

namespace polygrain::boundary {

/// Where the boundary damping −m_i γb v_i of Eq. (fbound) acts. The paper writes it per segment (docs/model.md erratum
/// 26); the default applies it once per boundary polygon, at its centroid, so that a polygon owning three contour
/// pieces is not damped three times as hard. Both give the same relaxed states; only transients differ.
enum class boundary_damping : std::uint8_t {
  per_polygon,  ///< once per polygon owning contour segments, at the centroid (no torque) — the default
  per_segment,  ///< once per segment, at its midpoint (the literal reading of Eq. fbound), with its torque
};

template <class S = double>
struct stress_contour_options {
  /// γb, 1/s (the paper's α3 = t_b/t_s = 0.001 read literally is γb = 1000/t_s; the other reading 0.001/t_s;
  /// docs/model.md erratum 5: a free parameter). 0 disables the boundary damping.
  S gamma_b = 0;
  boundary_damping damping = boundary_damping::per_polygon;
  /// The contour is recomputed at least every refresh_interval steps (docs/model.md §1.5: ≤ 10) ...
  std::size_t refresh_interval = 10;
  /// ... and also in any step where the set of contacts of a polygon on the contour changes.
  bool refresh_on_contact_change = true;
  /// A contour enclosing less than this fraction of the polygons' total area means the sample fell apart (an
  /// unstable time step, or tension): stress_contour then throws numerical_error instead of loading debris.
  S min_area_fraction = S(0.5);
  /// A recomputed contour whose area differs from the one applied in the last step by more than this fraction is
  /// rejected (the previous segments stay) and recomputed in the next step: a real deformation changes the area
  /// by ~p/kn per ramp, a topology change by the area of one notch (~1e-4 of a 10×10 sample).
  S max_area_jump = S(1e-3);
  /// A rejected recomputation that comes back the same (same owner-edge set, same area to max_area_jump/100) in
  /// this many consecutive steps is a lasting change of the contour, not a lost way, and is applied: a polygon
  /// that came loose from a corner of a quiescent sample (an island now) or touched it again.
  std::size_t confirmations = 10;
  /// That many rejections in a row whose results keep changing mean the sample really changed shape that fast:
  /// numerical_error ("cracked or fallen apart").
  std::size_t max_rejections = 100;
  /// Numerical resolution (boundary/stress_resolution.hpp): the contact stiffness kn in the units of σ (0: taken
  /// from the simulation's law when it exposes one, as paper_law's part<0>().kn() does) ...
  S kn = 0;
  /// ... and the stress the run is to hold and measure (e.g. the target p). With design_stress > 0 the contour
  /// refuses it at its first step, when it first sees the geometry, if the scalar type cannot resolve it:
  /// stress_error_bound(design_stress/kn, ℓ, X) > max_stress_error throws numerical_error naming the reason.
  S design_stress = 0;
  /// The largest relative stress error accepted (by the check above and by protocol::relax).
  S max_stress_error = S(default_max_stress_error);
  /// Topology changes kept in stress_contour::topology_log() (the counter keeps counting beyond).
  std::size_t max_logged_changes = 1000;
};

}  // namespace polygrain::boundary
