// SPDX-License-Identifier: MIT
// force_dependence: what the forces of a simulation depend on, which selects Gear's corrector table and whether
// velocity Verlet predicts a full-step velocity for the force evaluation (docs/integrators.md).
#pragma once

namespace polygrain::integrate {

/// What the forces handed to an integrator depend on.
enum class force_dependence {
  /// f(x, θ) only: elastic contacts without damping, gravity. Gear uses its position-only corrector table
  /// (c0 = 3/20 for the paper's r0…r5 method) and gains one order of accuracy.
  positions,
  /// f(x, θ, v, ω): any viscous damping, such as the paper's γn, γt and γb terms. Gear uses the
  /// velocity-dependent table (c0 = 3/16 for r0…r5); the paper's default.
  positions_and_velocities,
};

}  // namespace polygrain::integrate
