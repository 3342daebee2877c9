// SPDX-License-Identifier: MIT
// symplectic_euler<S>: semi-implicit Euler (kick, then drift with the new velocity) in the two-phase contract.
// First order, symplectic for position-only forces, the cheapest scheme. docs/integrators.md.
#pragma once

#include <cstddef>
#include <vector>

#include "polygrain/core/body_store.hpp"
#include "polygrain/integrate/detail/check_step.hpp"

namespace polygrain::integrate {

/// Semi-implicit (symplectic) Euler for x, y and θ:
///
///   predict:  v ← v + dt · a(t);   x ← x + dt · v      (the whole step)
///   correct:  nothing — the forces just computed at (x, v)(t + dt) serve the next predict
///
/// With velocity-dependent forces the force is evaluated at the true state at t + dt, so damping is treated as
/// explicit Euler: consistent with the method's first order. Fixed degrees of freedom get a = 0.
template <class S = double>
class symplectic_euler {
 public:
  using scalar_type = S;
  static constexpr int order = 1;
  struct per_body_type {};

  void initialize(body_store<S>& b, std::vector<per_body_type>& aux, S dt) const {
    detail::check_step("symplectic_euler::initialize", dt, b.size(), aux.size());
  }

  void predict(body_store<S>& b, std::vector<per_body_type>& aux, S dt) const {
    detail::check_step("symplectic_euler::predict", dt, b.size(), aux.size());
    for (std::size_t i = 0; i < b.size(); ++i) {
      b.v[i] += (dt * b.inv_mass[i]) * b.f[i];
      b.omega[i] += dt * b.inv_inertia[i] * b.tau[i];
      b.x[i] += dt * b.v[i];
      b.theta[i] += dt * b.omega[i];
    }
  }

  void correct(body_store<S>& b, std::vector<per_body_type>& aux, S dt) const {
    detail::check_step("symplectic_euler::correct", dt, b.size(), aux.size());
  }
};

}  // namespace polygrain::integrate
