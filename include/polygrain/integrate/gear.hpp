// SPDX-License-Identifier: MIT
// gear<Q, S, D>: Gear's predictor–corrector for the second-order equations of motion of x, y and θ, keeping the
// scaled derivatives r0…rQ (r_k = dt^k/k! d^k r/dt^k; Allen & Tildesley 1987, app. E). The paper's "fifth-order"
// Gear is gear<5> (six values r0…r5) with the velocity-dependent corrector (damping). docs/integrators.md.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "polygrain/core/body_store.hpp"
#include "polygrain/core/error.hpp"
#include "polygrain/detail/format.hpp"
#include "polygrain/integrate/detail/check_step.hpp"
#include "polygrain/integrate/force_dependence.hpp"

namespace polygrain::integrate {

namespace detail {

struct gear_ratio {
  long long num, den;
};

// Corrector coefficients c_0…c_Q (c_2 = 1 by convention: r2 becomes dt²/2 · a exactly).
//  * c_3…c_Q make the step matrix (1 − c e₂ᵀ)·Pascal nilpotent apart from the double eigenvalue 1 of (x, ẋ),
//    so an error in the higher derivatives dies out within Q − 1 steps;
//  * c_1 gives the velocity its full order: c_1 = 2 × the Adams–Moulton coefficient of the velocity equation;
//  * c_0 for position-only forces cancels the next term of the per-step amplification error when f = f(x)
//    (Gear's 1/6, 19/120, 3/20, 863/6048), so the phase error accumulates only as t·dt^(Q+1). When f depends
//    on ẋ no c_0 cancels that term; Gear's velocity-dependent c_0 makes it (for the corrector iterated to
//    convergence, the setting of his derivation) independent of the velocity coefficient b in
//    x'' = a x + b x': this reproduces Gear's 19/90 and 3/16 and gives 1/4 for Q = 3 and 863/5040 for Q = 6,
//    i.e. c_0(velocity) = c_0(positions)·Q/(Q − 1). Either way a non-accumulating O(dt^Q) error remains, so
//    the global order of the one-pass corrector used here is Q.
// docs/integrators.md derives the tables; tests/unit/integrate/gear_test.cpp checks them (exact values, the
// die-out property of c_3…c_Q, convergence orders, the phase error that c_0 controls, stability limits).
template <int Q>
struct gear_table;
template <>
struct gear_table<3> {
  static constexpr gear_ratio c[4] = {{1, 6}, {5, 6}, {1, 1}, {1, 3}};
  static constexpr gear_ratio c0_velocity = {1, 4};
};
template <>
struct gear_table<4> {
  static constexpr gear_ratio c[5] = {{19, 120}, {3, 4}, {1, 1}, {1, 2}, {1, 12}};
  static constexpr gear_ratio c0_velocity = {19, 90};
};
template <>
struct gear_table<5> {
  static constexpr gear_ratio c[6] = {{3, 20}, {251, 360}, {1, 1}, {11, 18}, {1, 6}, {1, 60}};
  static constexpr gear_ratio c0_velocity = {3, 16};
};
template <>
struct gear_table<6> {
  static constexpr gear_ratio c[7] = {{863, 6048}, {665, 1008}, {1, 1}, {25, 36}, {35, 144}, {1, 24}, {1, 360}};
  static constexpr gear_ratio c0_velocity = {863, 5040};
};

template <class S, int Q, force_dependence D>
constexpr std::array<S, Q + 1> gear_corrector() {
  std::array<S, Q + 1> c{};
  for (int k = 0; k <= Q; ++k) c[k] = S(gear_table<Q>::c[k].num) / S(gear_table<Q>::c[k].den);
  if (D == force_dependence::positions_and_velocities)
    c[0] = S(gear_table<Q>::c0_velocity.num) / S(gear_table<Q>::c0_velocity.den);
  return c;
}

template <int Q>
constexpr std::array<std::array<int, Q + 1>, Q + 1> binomials() {
  std::array<std::array<int, Q + 1>, Q + 1> b{};
  for (int n = 0; n <= Q; ++n) {
    b[n][0] = 1;
    for (int k = 1; k <= n; ++k) b[n][k] = b[n - 1][k - 1] + (k <= n - 1 ? b[n - 1][k] : 0);
  }
  return b;
}

}  // namespace detail

/// Gear predictor–corrector with the scaled derivatives r0…rQ of each degree of freedom (x, y, θ), 3 ≤ Q ≤ 6.
///
/// Naming: Q is the highest stored derivative, so gear<5> keeps six values r0…r5 — the method Allen & Tildesley
/// and the paper call "fifth-order Gear" (a "6-value" method). r0 = x and r1 = dt·v live in the body store (as x
/// and v); r2…rQ live in per_body_type, scaled with the step `h` recorded beside them.
///
/// D selects the corrector table (force_dependence): positions_and_velocities (the default, because the paper's
/// contacts are damped) or positions. Both converge with order Q; they differ in the error constant and the
/// stability region (docs/integrators.md has the measured tables).
///
/// Step (per degree of freedom, a = f/m):
///   predict:  r_k ← Σ_{j≥k} C(j,k) r_j      (Taylor/Pascal; uses no force)
///   correct:  Δ = dt²/2 · a(predicted state) − r2;   r_k ← r_k + c_k Δ
/// A change of dt between steps rescales r_k by (dt_new/dt_old)^k (exact for the Taylor polynomial the r_k
/// represent). Fixed degrees of freedom (inv_mass or inv_inertia = 0) advance as x ← x + dt·v and ignore forces.
template <int Q = 5, class S = double, force_dependence D = force_dependence::positions_and_velocities>
class gear {
  static_assert(Q >= 3 && Q <= 6, "gear<Q>: Q (the highest stored scaled derivative r_Q) must be 3, 4, 5 or 6");

 public:
  using scalar_type = S;
  static constexpr int derivatives = Q;              ///< highest stored scaled derivative: r0…rQ
  static constexpr force_dependence dependence = D;  ///< which corrector table
  /// Global order of accuracy (error at a fixed time ∝ dt^order) of positions and velocities: Q, for both tables,
  /// with or without damping (tests/unit/integrate/gear_test.cpp). It needs consistent starting derivatives:
  /// after the plain start of initialize (r3…rQ = 0) the unknown initial jerk leaves an O(dt²) velocity error
  /// that never decays, so the observed order is 2 unless the jerk vanishes at t = 0 (a body starting from
  /// rest under position-only forces), and then at most 4. A geometric ramp of the first steps (dt/2^m, …,
  /// dt/2, dt: docs/integrators.md) restores order Q.
  static constexpr int order = Q;
  /// The corrector coefficients c_0…c_Q.
  static constexpr std::array<S, Q + 1> corrector = detail::gear_corrector<S, Q, D>();

  /// The scaled derivatives r2…rQ of one body and the step they are scaled with.
  struct per_body_type {
    std::array<std::array<S, 3>, Q - 1> r{};  ///< r[k − 2][dof] = r_k for k = 2…Q; dof = x, y, θ
    S h = 0;                                  ///< the dt of r; 0 = never initialised (all r_k = 0)
  };

  /// Starts every body from the forces of the initial state: r2 = dt²/2 · a, r3…rQ = 0 (the higher
  /// derivatives are unknown without more force evaluations; a body starting from rest under position-only
  /// forces has r3 = 0 exactly).
  void initialize(body_store<S>& b, std::vector<per_body_type>& aux, S dt) const {
    detail::check_step("gear::initialize", dt, b.size(), aux.size());
    S const half_h2 = S(0.5) * dt * dt;
    for (std::size_t i = 0; i < b.size(); ++i) {
      per_body_type& a = aux[i];
      a = per_body_type{};
      a.h = dt;
      a.r[0][0] = half_h2 * b.inv_mass[i] * b.f[i].x();
      a.r[0][1] = half_h2 * b.inv_mass[i] * b.f[i].y();
      a.r[0][2] = half_h2 * b.inv_inertia[i] * b.tau[i];
    }
  }

  /// Taylor prediction of x, θ, v, ω and r2…rQ at t + dt. No force is read.
  void predict(body_store<S>& b, std::vector<per_body_type>& aux, S dt) const {
    detail::check_step("gear::predict", dt, b.size(), aux.size());
    S const inv_h = S(1) / dt;
    for (std::size_t i = 0; i < b.size(); ++i) {
      per_body_type& a = aux[i];
      if (a.h != dt) rescale(a, dt);
      if (b.inv_mass[i] != 0) {
        predict_dof(b.x[i].x(), b.v[i].x(), a, 0, dt, inv_h);
        predict_dof(b.x[i].y(), b.v[i].y(), a, 1, dt, inv_h);
      } else {
        b.x[i] += dt * b.v[i];
      }
      if (b.inv_inertia[i] != 0)
        predict_dof(b.theta[i], b.omega[i], a, 2, dt, inv_h);
      else
        b.theta[i] += dt * b.omega[i];
    }
  }

  /// Corrects the predicted state with the forces b.f, b.tau computed at it.
  void correct(body_store<S>& b, std::vector<per_body_type>& aux, S dt) const {
    detail::check_step("gear::correct", dt, b.size(), aux.size());
    if (!aux.empty() && aux[0].h != dt)
      throw invalid_argument(polygrain::detail::concat("gear::correct: dt = ", dt, " differs from the dt = ", aux[0].h,
                                                       " of the preceding predict; call both with the same dt"));
    S const half_h2 = S(0.5) * dt * dt;
    S const c1_over_h = corrector[1] / dt;
    for (std::size_t i = 0; i < b.size(); ++i) {
      per_body_type& a = aux[i];
      if (b.inv_mass[i] != 0) {
        correct_dof(b.x[i].x(), b.v[i].x(), a, 0, half_h2 * b.inv_mass[i] * b.f[i].x(), c1_over_h);
        correct_dof(b.x[i].y(), b.v[i].y(), a, 1, half_h2 * b.inv_mass[i] * b.f[i].y(), c1_over_h);
      }
      if (b.inv_inertia[i] != 0)
        correct_dof(b.theta[i], b.omega[i], a, 2, half_h2 * b.inv_inertia[i] * b.tau[i], c1_over_h);
    }
  }

 private:
  static constexpr auto s_binomial = detail::binomials<Q>();

  // r_k ← (h_new/h_old)^k r_k: the same Taylor polynomial, expressed in the new step. A never-initialised
  // body (h = 0, all r_k = 0) only takes the new step.
  static void rescale(per_body_type& a, S h_new) {
    if (a.h != 0) {
      S const ratio = h_new / a.h;
      S factor = ratio * ratio;
      for (int k = 2; k <= Q; ++k, factor *= ratio)
        for (int d = 0; d < 3; ++d) a.r[k - 2][d] *= factor;
    }
    a.h = h_new;
  }

  // x and v are r0 and r1/h; the higher r_k are in `a`. v is kept unscaled in the store so that the state the
  // force stage reads is the physical one, and a DOF with r2…rQ = 0 moves exactly as x + h v.
  static void predict_dof(S& x, S& v, per_body_type& a, int d, S h, S inv_h) {
    S dx = 0, dv = 0;
    for (int j = 2; j <= Q; ++j) {
      dx += a.r[j - 2][d];
      dv += S(j) * a.r[j - 2][d];
    }
    x += h * v + dx;
    v += dv * inv_h;
    // Ascending k in place: r_k^p needs the old r_j for j ≥ k only, and those are not yet overwritten.
    for (int k = 2; k <= Q; ++k) {
      S sum = a.r[k - 2][d];
      for (int j = k + 1; j <= Q; ++j) sum += S(s_binomial[j][k]) * a.r[j - 2][d];
      a.r[k - 2][d] = sum;
    }
  }

  static void correct_dof(S& x, S& v, per_body_type& a, int d, S half_h2_acc, S c1_over_h) {
    S const delta = half_h2_acc - a.r[0][d];
    x += corrector[0] * delta;
    v += c1_over_h * delta;
    for (int k = 2; k <= Q; ++k) a.r[k - 2][d] += corrector[k] * delta;
  }
};

/// The paper's integrator: six values r0…r5, corrector for velocity-dependent (damped) forces, c0 = 3/16.
template <class S = double>
using gear5 = gear<5, S, force_dependence::positions_and_velocities>;

}  // namespace polygrain::integrate
