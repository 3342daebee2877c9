// SPDX-License-Identifier: MIT
// protocol_parameters<S>: everything a virtual-laboratory run needs besides the sample: the material (the paper's
// contact law parameters), the time step, the loading time α4, the boundary damping, the ramp profile, the
// preparation stages and the relaxation criteria (docs/model.md §1.7, §1.10, §4). Times are in units of t_s.
#pragma once

#include <cmath>

#include "polygrain/boundary/stress_contour_options.hpp"
#include "polygrain/contact/paper_law_parameters.hpp"
#include "polygrain/core/error.hpp"
#include "polygrain/detail/format.hpp"
#include "polygrain/protocol/relaxation_criteria.hpp"
#include "polygrain/protocol/stress_path.hpp"

namespace polygrain::protocol {

template <class S = double>
struct protocol_parameters {
  contact::paper_law_parameters<S> material;  ///< kn = 160 MPa, ζ = 0.33, μ = 0.25, α1 = 0.1, α2 = 0.5, ρ, ℓ
  /// Δt in t_s. Velocity Verlet (the protocol's integrator, protocol/lab_simulation.hpp) runs a compressed
  /// 10×10 Voronoi sample with the paper's damping stably at 0.04 t_s and blows up at 0.06 (measured,
  /// docs/protocol.md); 0.02 keeps a factor 2. gear5 would need ≤ 0.002 t_s (docs/integrators.md).
  S dt = S(0.02);
  S alpha4 = S(1e4);  ///< loading time of one ramp t0 = α4·t_s (the paper's value; quick presets use less)
  /// γb·t_s (docs/model.md erratum 5: the paper's α3 = 0.001 is ambiguous; a free parameter). 1 relaxes a 10×10 sample
  /// at 160 kPa to an unbalanced force of 1e-6⟨f_n⟩ within ~200 t_s of the end of the ramp (docs/protocol.md).
  S gamma_b = S(1);
  boundary::boundary_damping damping = boundary::boundary_damping::per_polygon;
  ramp_shape shape = ramp_shape::linear;
  /// Preparation: each ramp raises σ by at most stage_fraction·p, over t0, then relaxes (docs/model.md §4: 0.1 p).
  S stage_fraction = S(0.1);
  relaxation_criteria<S> relaxation;
  /// Relax only after the last stage of a preparation (true) or after every stage (false, §4's literal text).
  bool relax_last_stage_only = true;

  S t_s() const { return material.characteristic_time(); }
  S time_step() const { return dt * t_s(); }
  S loading_time() const { return alpha4 * t_s(); }

  /// Throws invalid_argument naming the first bad value.
  void validate() const {
    auto bad = [](char const* what, S v) {
      throw invalid_argument(polygrain::detail::concat("protocol_parameters: ", what, " = ", v, " is invalid"));
    };
    if (!(dt > 0) || !std::isfinite(dt)) bad("dt (in t_s, expected finite > 0)", dt);
    if (!(alpha4 > 0) || !std::isfinite(alpha4)) bad("alpha4 (expected finite > 0)", alpha4);
    if (!(gamma_b >= 0) || !std::isfinite(gamma_b)) bad("gamma_b (in 1/t_s, expected finite >= 0)", gamma_b);
    if (!(stage_fraction > 0) || !(stage_fraction <= 1)) bad("stage_fraction (expected in (0, 1])", stage_fraction);
    if (!(t_s() > 0) || !std::isfinite(t_s())) bad("t_s (from kn, rho, ell)", t_s());
  }
};

}  // namespace polygrain::protocol
