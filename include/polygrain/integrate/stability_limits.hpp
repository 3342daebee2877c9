// SPDX-License-Identifier: MIT
// stability_limits<I>: the measured stability interval of each integrator (docs/integrators.md), read by the
// time-step advisor: ω·dt for an undamped oscillator and γ·dt for pure drag. Specialise it for your own
// integrator; the primary template is deliberately conservative.
#pragma once

#include "polygrain/integrate/force_dependence.hpp"
#include "polygrain/integrate/gear.hpp"
#include "polygrain/integrate/symplectic_euler.hpp"
#include "polygrain/integrate/velocity_verlet.hpp"

namespace polygrain::integrate {

template <class Integrator>
struct stability_limits {
  static constexpr double omega_dt = 0.1;  ///< unknown integrator: a conservative guess
  static constexpr double gamma_dt = 0.05;
};

template <class S>
struct stability_limits<symplectic_euler<S>> {
  static constexpr double omega_dt = 2.0, gamma_dt = 2.0;
};
template <class S>
struct stability_limits<velocity_verlet<S, force_dependence::positions>> {
  static constexpr double omega_dt = 2.0, gamma_dt = 2.0;
};
template <class S>
struct stability_limits<velocity_verlet<S, force_dependence::positions_and_velocities>> {
  static constexpr double omega_dt = 2.0, gamma_dt = 1.0;
};
// Gear: the drag limits are exact spectral radii (6/11, 0.3, 0.16334, 5/57); the undamped limits are the
// smaller of the two corrector tables' measured values, rounded down.
template <class S, force_dependence D>
struct stability_limits<gear<3, S, D>> {
  static constexpr double omega_dt = 0.37, gamma_dt = 6.0 / 11.0;
};
template <class S, force_dependence D>
struct stability_limits<gear<4, S, D>> {
  static constexpr double omega_dt = 0.40, gamma_dt = 0.30;
};
template <class S, force_dependence D>
struct stability_limits<gear<5, S, D>> {
  static constexpr double omega_dt = 0.50, gamma_dt = 0.163;
};
template <class S, force_dependence D>
struct stability_limits<gear<6, S, D>> {
  static constexpr double omega_dt = 0.60, gamma_dt = 5.0 / 57.0;
};

}  // namespace polygrain::integrate
