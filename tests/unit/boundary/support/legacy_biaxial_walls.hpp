// SPDX-License-Identifier: MIT
// Test reference: boundary::biaxial_walls as it was before the wall law became a policy (git 0ccf444, its
// built-in frictionless kn·A/L law), renamed polygrain_test::legacy_biaxial_walls and otherwise unchanged.
// tests/unit/boundary/biaxial_walls_test.cpp runs it beside the current driver with its default law and
// requires bit-identical forces, stresses, wall motion and body states.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

#include "polygrain/boundary/wall_control.hpp"
#include "polygrain/boundary/wall_side.hpp"
#include "polygrain/contact/detail/validate.hpp"
#include "polygrain/core/error.hpp"
#include "polygrain/core/vec2.hpp"
#include "polygrain/detail/format.hpp"
#include "polygrain/geometry/detail/area_moments.hpp"

namespace polygrain_test {

using namespace polygrain;
using polygrain::boundary::wall_control;
using polygrain::boundary::wall_side;
using polygrain::boundary::wall_sides;
using polygrain::boundary::wall_index;
using polygrain::boundary::wall_axis;
using polygrain::boundary::wall_outward_sign;
using polygrain::boundary::to_string;


/// The box [x_min, x_max] × [y_min, y_max]; each wall is the half-plane beyond its line (x < x_min for the
/// left wall, and so on), infinite along the line, so a polygon in a corner meets two walls independently.
///
/// Force of wall w on a polygon i that reaches beyond it (docs/model.md §1.4 with the wall as a body of infinite
/// mass): A = area of the part of i beyond the line, L = length of the line inside i (the chord), x_c = the
/// centroid of that part, n̂ = the wall's outward normal, v_n = (v_i + ω_i ẑ×(x_c − x_i) − v_w)·n̂ (> 0 when
/// approaching the wall),
///     fn = kn·A / max(L, min_length) + γn·m_i·v_n,    F_i = −fn·n̂ at x_c, τ_i = (x_c − x_i) × F_i.
/// No tangential force (frictionless walls: the standard biaxial box). As in the paper's contact law the
/// dashpot is not clipped, so fn may briefly be negative while a polygon leaves a wall. Bodies with zero
/// inverse mass and inverse inertia (fixed bodies) are ignored.
///
/// Servo walls (wall_control::servo) have no inertia: their outward speed is gain·(σ_e − σ_target), with σ_e the
/// elastic stress Σ fn_elastic / length(side). The dashpots are left out of the measurement on purpose: with
/// them the wall's own velocity feeds back through γn·m·v_n (loop gain ~ gain·γn·m·n_contacts/length), which
/// made a 5 × 5 sample oscillate from gain 0.1 ℓ/(kn·t_s) up; without them it was measured stable up to
/// gain·kn·dt/ℓ ≈ 1 (docs). At rest both measures agree.
///
/// Timing: begin_step(sim) (after the predictor) advances the walls from the driver's clock to sim.time(),
/// the time at the start of the step, and add_forces(sim) measures the walls' forces at the predicted
/// positions and sets the servo velocities used for the next advance. The walls therefore lag the bodies by
/// one step (a position error of v_w·dt); the hooks do not receive dt. The clock starts at the first
/// begin_step; a simulation whose time goes backwards (a checkpoint loaded without restoring this driver,
/// which the checkpoint does not contain) is refused. A copy of the simulation copies the walls.
template <class S = double>
class legacy_biaxial_walls {
 public:
  using scalar_type = S;
  using point_type = vec2<S>;
  using control_type = wall_control<S>;

  /// One polygon–wall interaction of the last force evaluation.
  struct wall_contact {
    std::size_t body{};
    wall_side side{};
    S area{};             ///< A: area of the polygon beyond the wall's line
    S length{};           ///< L: chord of the wall's line inside the polygon (before the min_length floor)
    point_type point{};   ///< x_c: centroid of the part beyond the line, where the force acts
    point_type branch{};  ///< x_c − x_i
    S fn_elastic{};       ///< kn·A / max(L, min_length)
    S fn{};               ///< fn_elastic + γn·m_i·v_n; the force on the body is −fn·n̂
  };

  /// The box from lower = (x_min, y_min) to upper = (x_max, y_max), every wall fixed. kn (the wall stiffness,
  /// Pa like the contact law's) finite > 0, gamma_n (1/s) finite ≥ 0, min_length (the floor of L, a length:
  /// pass 1e-9·ℓ) finite > 0. Throws invalid_argument naming the first bad value.
  legacy_biaxial_walls(point_type const& lower, point_type const& upper, S kn, S gamma_n, S min_length = S(1e-9))
      : m_kn(contact::detail::require_positive("biaxial_walls", "kn", kn)),
        m_gamma_n(contact::detail::require_nonnegative("biaxial_walls", "gamma_n", gamma_n)),
        m_min_length(contact::detail::require_positive("biaxial_walls", "min_length", min_length)) {
    if (!lower.allFinite() || !upper.allFinite() || !(lower.x() < upper.x()) || !(lower.y() < upper.y()))
      throw invalid_argument(polygrain::detail::concat(
          "biaxial_walls: the box must be finite with lower < upper on both axes, got lower = (", lower.x(), ", ",
          lower.y(), "), upper = (", upper.x(), ", ", upper.y(), ")"));
    m_position = {lower.x(), upper.x(), lower.y(), upper.y()};
    m_anchor_position = m_position;
  }

  // ---- configuration -------------------------------------------------------------------------------------

  /// Sets how wall `side` moves from now on. A prescribed velocity starts from the wall's current position at
  /// the driver's clock (or at the first step if the run has not started); a new servo starts at rest.
  void set_control(wall_side side, control_type const& c) {
    std::size_t const w = wall_index(side);
    m_control[w] = c;
    m_anchor_position[w] = m_position[w];
    m_anchor_time[w] = m_clock;
    m_velocity[w] = c.mode() == control_type::kind::prescribed_velocity ? c.velocity() : S(0);
  }
  control_type const& control(wall_side side) const noexcept { return m_control[wall_index(side)]; }

  /// Changes the target of a servo wall (finite, ≥ 0) without resetting it: how a protocol ramps a stress.
  /// Throws invalid_argument if the wall is not a servo.
  void set_target_stress(wall_side side, S target_stress) {
    std::size_t const w = wall_index(side);
    if (m_control[w].mode() != control_type::kind::servo)
      throw invalid_argument(polygrain::detail::concat("biaxial_walls::set_target_stress: the ", to_string(side),
                                                       " wall is not servo-controlled (set_control with "
                                                       "wall_control::servo first)"));
    m_control[w] = m_control[w].with_target_stress(target_stress);
  }

  S kn() const noexcept { return m_kn; }
  S gamma_n() const noexcept { return m_gamma_n; }
  S min_length() const noexcept { return m_min_length; }

  // ---- state ---------------------------------------------------------------------------------------------

  /// The wall's coordinate (x for left and right, y for bottom and top).
  S position(wall_side side) const noexcept { return m_position[wall_index(side)]; }
  /// The rate of that coordinate: 0 (fixed), the prescribed value, or the servo's last commanded velocity.
  S velocity(wall_side side) const noexcept { return m_velocity[wall_index(side)]; }
  point_type lower() const noexcept { return point_type(m_position[0], m_position[2]); }
  point_type upper() const noexcept { return point_type(m_position[1], m_position[3]); }
  S width() const noexcept { return m_position[1] - m_position[0]; }
  S height() const noexcept { return m_position[3] - m_position[2]; }
  /// The current length of the box side the wall closes: height() for left and right, width() for bottom/top.
  S length(wall_side side) const noexcept { return wall_axis(side) == 0 ? height() : width(); }
  /// Σ fn over the wall's contacts at the last force evaluation (compression positive).
  S force(wall_side side) const noexcept { return m_force[wall_index(side)]; }
  /// force(side) / length(side): the stress the wall measures.
  S stress(wall_side side) const noexcept { return force(side) / length(side); }
  /// Σ fn_elastic (kn·A/L without the dashpots) over the wall's contacts at the last force evaluation.
  S elastic_force(wall_side side) const noexcept { return m_elastic_force[wall_index(side)]; }
  /// elastic_force(side) / length(side): what a servo wall controls (see the class comment).
  S elastic_stress(wall_side side) const noexcept { return elastic_force(side) / length(side); }
  std::size_t contact_count(wall_side side) const noexcept { return m_count[wall_index(side)]; }
  /// Every polygon–wall interaction of the last force evaluation, by body then side.
  std::vector<wall_contact> const& contacts() const noexcept { return m_contacts; }
  /// The driver's clock: the simulation time the walls were last advanced to (0 before the first step).
  S time() const noexcept { return m_clock; }

  /// Power (per unit thickness) of the wall forces of the last evaluation on the bodies at sim's current
  /// velocities: the external_power to hand engine::energy_ledger::observe.
  template <class Sim>
  S power(Sim const& sim) const {
    auto const& b = sim.bodies();
    S p = 0;
    for (auto const& c : m_contacts) {
      point_type const F = force_vector(c);
      point_type const vc = b.v[c.body] + b.omega[c.body] * perp(c.branch);
      p += F.dot(vc);
    }
    return p;
  }

  // ---- hooks ---------------------------------------------------------------------------------------------

  /// Advances the walls from the driver's clock to sim.time(): a prescribed wall to x0 + v·(t − t0), a servo
  /// wall by its velocity times the elapsed time. Throws invalid_argument if the simulation's time is behind
  /// the clock, numerical_error if the box has collapsed (x_min ≥ x_max or y_min ≥ y_max) or is not finite.
  template <class Sim>
  void begin_step(Sim& sim) {
    S const t = sim.time();
    if (!m_started) {
      m_started = true;
      m_clock = t;
      m_anchor_time.fill(t);
      m_anchor_position = m_position;
      return;
    }
    if (!(t >= m_clock))
      throw invalid_argument(polygrain::detail::concat(
          "biaxial_walls::begin_step: the simulation's time ", t, " is before the walls' clock ", m_clock,
          "; a checkpoint does not hold the walls: restore a copy of the driver with it"));
    S const elapsed = t - m_clock;
    for (std::size_t w = 0; w < 4; ++w) {
      switch (m_control[w].mode()) {
        case control_type::kind::fixed:
          break;
        case control_type::kind::prescribed_velocity:
          m_position[w] = m_anchor_position[w] + m_control[w].velocity() * (t - m_anchor_time[w]);
          break;
        case control_type::kind::servo:
          m_position[w] += m_velocity[w] * elapsed;
          break;
      }
    }
    m_clock = t;
    if (!(width() > 0) || !(height() > 0) || !std::isfinite(width()) || !std::isfinite(height()))
      throw numerical_error(
          polygrain::detail::concat("biaxial_walls::begin_step: the box collapsed or diverged at t = ", t, ": x in [",
                                    m_position[0], ", ", m_position[1], "], y in [", m_position[2], ", ", m_position[3],
                                    "] (a servo gain or a prescribed velocity too large?)"));
  }

  /// Adds the wall forces and torques to sim.bodies().f and .tau, records the contacts and the force of every
  /// wall, then sets each servo's velocity from its measured stress. Throws numerical_error if a polygon lies
  /// wholly beyond a wall (it escaped: the time step or the wall velocity is too large).
  template <class Sim>
  void add_forces(Sim& sim) {
    auto& b = sim.bodies();
    m_contacts.clear();
    m_force.fill(S(0));
    m_elastic_force.fill(S(0));
    m_count.fill(0);
    for (std::size_t i = 0; i < b.size(); ++i) {
      if (b.inv_mass[i] == 0 && b.inv_inertia[i] == 0) continue;
      S const radius = sim.shape_of(i).radius();
      for (wall_side const side : wall_sides) {
        std::size_t const w = wall_index(side);
        auto const axis = Eigen::Index(wall_axis(side));
        S const sign = S(wall_outward_sign(side));
        if (sign * (b.x[i][axis] - m_position[w]) + radius <= 0) continue;  // bounding circle inside the box
        auto const vertices = sim.world_vertices(i);
        wall_contact c;
        if (!clip(vertices.data, vertices.count, side, c)) continue;
        c.body = i;
        c.side = side;
        c.branch = c.point - b.x[i];
        point_type const vc = b.v[i] + b.omega[i] * perp(c.branch);
        S const vn = sign * (vc[axis] - m_velocity[w]);
        c.fn_elastic = m_kn * c.area / std::max(c.length, m_min_length);
        c.fn = c.fn_elastic + m_gamma_n * b.mass[i] * vn;
        point_type const F = force_vector(c);
        b.f[i] += F;
        b.tau[i] += cross(c.branch, F);
        m_force[w] += c.fn;
        m_elastic_force[w] += c.fn_elastic;
        ++m_count[w];
        m_contacts.push_back(c);
      }
    }
    for (wall_side const side : wall_sides) {
      std::size_t const w = wall_index(side);
      if (m_control[w].mode() == control_type::kind::servo)
        m_velocity[w] = S(wall_outward_sign(side)) * m_control[w].servo_speed(elastic_stress(side));
    }
  }

 private:
  // −fn·n̂ with n̂ the outward normal of c.side.
  static point_type force_vector(wall_contact const& c) {
    point_type F = point_type::Zero();
    F[Eigen::Index(wall_axis(c.side))] = -S(wall_outward_sign(c.side)) * c.fn;
    return F;
  }

  // The part of the convex CCW polygon v[0..n) beyond the line of wall `side` (strictly: a vertex on the line
  // is not beyond it): fills c.area, c.length and c.point and returns true if that part has positive area.
  bool clip(point_type const* v, std::size_t n, wall_side side, wall_contact& c) {
    std::size_t const w = wall_index(side);
    auto const axis = Eigen::Index(wall_axis(side)), other = 1 - axis;
    S const sign = S(wall_outward_sign(side)), line = m_position[w];
    m_scratch.clear();
    point_type crossing[2];
    std::size_t crossings = 0;
    bool beyond = false;
    for (std::size_t k = 0; k < n; ++k) {
      point_type const& p0 = v[k];
      point_type const& p1 = v[k + 1 == n ? 0 : k + 1];
      S const d0 = sign * (p0[axis] - line), d1 = sign * (p1[axis] - line);
      if (d0 > 0) {
        m_scratch.push_back(p0);
        beyond = true;
      }
      if ((d0 > 0) != (d1 > 0)) {
        S const t = d0 / (d0 - d1);
        point_type q;
        q[axis] = line;
        q[other] = p0[other] + t * (p1[other] - p0[other]);
        m_scratch.push_back(q);
        if (crossings < 2) crossing[crossings] = q;
        ++crossings;
      }
    }
    if (!beyond) return false;
    if (crossings < 2)
      throw numerical_error(polygrain::detail::concat(
          "biaxial_walls::add_forces: a polygon lies wholly beyond the ", to_string(side), " wall (at ", line,
          "); it escaped the box: the time step or the wall velocity is too large"));
    // Area and centroid relative to the first crossing (the part can be a thin sliver far from the origin).
    point_type const origin = crossing[0];
    for (auto& p : m_scratch) p -= origin;
    auto const m = geometry::detail::compute_area_moments(m_scratch.data(), m_scratch.size(), false);
    if (!(m.area > 0)) return false;
    c.area = m.area;
    c.length = std::abs(crossing[1][other] - crossing[0][other]);
    c.point = origin + m.centroid;
    return true;
  }

  std::array<control_type, 4> m_control{};
  std::array<S, 4> m_position{}, m_velocity{}, m_force{}, m_elastic_force{};
  std::array<S, 4> m_anchor_position{}, m_anchor_time{};
  std::array<std::size_t, 4> m_count{};
  S m_kn, m_gamma_n, m_min_length;
  S m_clock = 0;
  bool m_started = false;
  std::vector<wall_contact> m_contacts;
  std::vector<point_type> m_scratch;
};

}  // namespace polygrain_test
