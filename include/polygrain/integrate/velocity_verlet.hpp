// SPDX-License-Identifier: MIT
// velocity_verlet<S, D>: the kick–drift–kick velocity Verlet scheme in the two-phase contract (half kick and
// drift in predict, the second half kick in correct). Second order, symplectic and time-reversible for
// position-only forces. docs/integrators.md.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "polygrain/core/body_store.hpp"
#include "polygrain/integrate/detail/check_step.hpp"
#include "polygrain/integrate/force_dependence.hpp"

namespace polygrain::integrate {

/// Velocity Verlet for x, y and θ.
///
///   predict:  v ← v + dt/2 · a(t);   x ← x + dt · v          (v is now v(t + dt/2))
///   [engine: forces at x(t + dt) and at whatever velocity predict left in the store]
///   correct:  v ← v + dt/2 · a(t + dt)
///
/// What the force stage sees as velocity depends on D:
///  * force_dependence::positions (default, the textbook scheme, no auxiliary storage): the half-step velocity
///    v(t + dt/2). A damping force −γ m v is then evaluated half a step late, which makes the damping part of
///    the scheme explicit Euler: the method is first order (error ∝ γ dt) as soon as forces depend on v.
///  * force_dependence::positions_and_velocities: predict stores v(t + dt/2) in per_body_type and hands the
///    force stage the full-step estimate v(t) + dt · a(t); correct restarts from the stored half-step value.
///    This restores second order with damping, costs one vec2 + one scalar per body, and gives the same
///    trajectory as the textbook scheme when forces do not depend on velocity.
/// Fixed degrees of freedom (inv_mass or inv_inertia = 0) get a = 0 and move as x ← x + dt·v.
template <class S = double, force_dependence D = force_dependence::positions>
class velocity_verlet {
  static constexpr bool predicts_velocity = D == force_dependence::positions_and_velocities;
  struct half_step_velocity {
    std::array<S, 3> v{};  ///< v(t + dt/2) of x, y, θ
  };
  struct nothing {};

 public:
  using scalar_type = S;
  static constexpr int order = 2;
  static constexpr force_dependence dependence = D;
  using per_body_type = std::conditional_t<predicts_velocity, half_step_velocity, nothing>;

  /// Nothing to start: the first predict reads the initial forces from the store.
  void initialize(body_store<S>& b, std::vector<per_body_type>& aux, S dt) const {
    detail::check_step("velocity_verlet::initialize", dt, b.size(), aux.size());
  }

  void predict(body_store<S>& b, std::vector<per_body_type>& aux, S dt) const {
    detail::check_step("velocity_verlet::predict", dt, b.size(), aux.size());
    S const half = S(0.5) * dt;
    for (std::size_t i = 0; i < b.size(); ++i) {
      b.v[i] += (half * b.inv_mass[i]) * b.f[i];
      b.omega[i] += half * b.inv_inertia[i] * b.tau[i];
      b.x[i] += dt * b.v[i];
      b.theta[i] += dt * b.omega[i];
      if constexpr (predicts_velocity) {
        aux[i].v = {b.v[i].x(), b.v[i].y(), b.omega[i]};
        b.v[i] += (half * b.inv_mass[i]) * b.f[i];
        b.omega[i] += half * b.inv_inertia[i] * b.tau[i];
      }
    }
  }

  void correct(body_store<S>& b, std::vector<per_body_type>& aux, S dt) const {
    detail::check_step("velocity_verlet::correct", dt, b.size(), aux.size());
    S const half = S(0.5) * dt;
    for (std::size_t i = 0; i < b.size(); ++i) {
      if constexpr (predicts_velocity) {
        b.v[i] = vec2<S>(aux[i].v[0], aux[i].v[1]);
        b.omega[i] = aux[i].v[2];
      }
      b.v[i] += (half * b.inv_mass[i]) * b.f[i];
      b.omega[i] += half * b.inv_inertia[i] * b.tau[i];
    }
  }
};

}  // namespace polygrain::integrate
