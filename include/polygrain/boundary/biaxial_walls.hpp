// SPDX-License-Identifier: MIT
// biaxial_walls<S, WallLaw>: a boundary driver made of four axis-aligned walls (a biaxial box), each fixed, moving
// at a prescribed velocity or servo-controlled to a target stress. Polygon–wall forces come from a contact law,
// the policy WallLaw: by default the paper's overlap-area law without friction (kn·A/L plus a normal dashpot, as
// before the policy existed, bit for bit); any ContactLaw, e.g. contact::paper_law for frictional walls with
// the grains' own law. docs/concepts/boundary_driver.md, section "Biaxial walls".
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <type_traits>
#include <utility>
#include <vector>

#include "polygrain/boundary/wall_control.hpp"
#include "polygrain/boundary/wall_side.hpp"
#include "polygrain/contact/contact_force.hpp"
#include "polygrain/contact/contact_geometry.hpp"
#include "polygrain/contact/contact_kinematics.hpp"
#include "polygrain/contact/contact_law.hpp"
#include "polygrain/contact/contact_rates.hpp"
#include "polygrain/contact/contact_table.hpp"
#include "polygrain/contact/detail/validate.hpp"
#include "polygrain/contact/frictionless_law.hpp"
#include "polygrain/core/error.hpp"
#include "polygrain/core/vec2.hpp"
#include "polygrain/detail/format.hpp"
#include "polygrain/geometry/detail/area_moments.hpp"

namespace polygrain::boundary {

/// The box [x_min, x_max] × [y_min, y_max]; each wall is the half-plane beyond its line (x < x_min for the
/// left wall, and so on), infinite along the line, so a polygon in a corner meets two walls independently.
///
/// **The wall law.** A polygon i reaching beyond wall w is a contact between body i and the wall, a body of
/// infinite mass that does not turn, and WallLaw (any ContactLaw over S) gives its force. The contact is handed
/// to the law in the pair's canonical frame with the polygon as body i and the wall as body j:
///
///   contact_geometry   normal n̂   = the wall's outward normal (±x̂ or ±ŷ exactly: from the polygon into the wall)
///                      tangent t̂  = ẑ × n̂
///                      area A     = area of the part of i beyond the line
///                      length     = max(L, min_length), L = the chord of the line inside i (the contact line)
///                      point x_c  = the centroid of the part beyond the line
///                      branch_i   = x_c − x_i;  branch_j = x_c minus its foot on the wall's line (along n̂:
///                                   the wall has no centroid; the library's laws do not read the branches)
///   contact_kinematics v^c = v_i + ω_i ẑ×(x_c − x_i) − v_w n̂ (the wall moves along its normal only), vn = v^c·n̂
///                      (> 0 approaching the wall), vt = v^c·t̂, m_eff = m_i (the limit of (1/m_i + 1/m_j)⁻¹
///                      for m_j → ∞, taken as the body's mass column, not 1/inv_mass)
///
/// and F_i = −fn·n̂ − ft·t̂ at x_c, τ_i = (x_c − x_i) × F_i. The default law, contact::frictionless_law with
/// kn, γn and the L floor min_length (make_frictionless_law(kn, γn, min_length)), gives
///     fn = kn·A / max(L, min_length) + γn·m_i·v_n,   ft = 0,
/// the driver's former built-in frictionless wall bit for bit (tests/unit/boundary/biaxial_walls_law_test.cpp
/// runs it against a copy of the former code). As in the paper's contact law the dashpot is not clipped, so fn may briefly be negative
/// while a polygon leaves a wall. Bodies with zero inverse mass and inverse inertia (fixed bodies) are ignored.
///
/// **Histories.** The walls own the law's per-contact history (history_type{} = a fresh contact), keyed by
/// (body, side) and carried from one force evaluation to the next like the engine's contact_table: a wall
/// contact present in consecutive evaluations keeps it, one that opens (no area beyond the line) loses it. A
/// second evaluation at the same sim.time() (the engine's initial force evaluation, or add_forces called by
/// hand) starts again from the histories the first one started from, so that a step commits them once. The
/// hooks receive no dt: the law is called with dt = the time since the previous evaluation, i.e. the previous
/// step's dt (the same for a run at constant dt, to the rounding of t), and dt = 0 in the driver's first
/// evaluation, so a tangential spring at a wall starts loading one step late. A copy of the driver copies them
/// (a checkpoint does not hold the walls: save and restore a copy of the driver with it).
///
/// **Servo walls** (wall_control::servo) have no inertia: their outward speed is gain·(σ_e − σ_target), with σ_e
/// the elastic stress Σ fn_elastic / length(side), fn_elastic being the elastic part the law reports (the
/// ContactLaw contract: fn − fn_elastic is its dashpot). The dashpots are left out of the measurement on
/// purpose: with them the wall's own velocity feeds back through γn·m·v_n (loop gain ~ gain·γn·m·n_contacts/
/// length), which made a 5 × 5 sample oscillate from gain 0.1 ℓ/(kn·t_s) up; without them it was measured
/// stable up to gain·kn·dt/ℓ ≈ 1 (docs). At rest both measures agree.
///
/// Timing: begin_step(sim) (after the predictor) advances the walls from the driver's clock to sim.time(),
/// the time at the start of the step, and add_forces(sim) measures the walls' forces at the predicted
/// positions and sets the servo velocities used for the next advance. The walls therefore lag the bodies by
/// one step (a position error of v_w·dt); the hooks do not receive dt. The clock starts at the first
/// begin_step; a simulation whose time goes backwards (a checkpoint loaded without restoring this driver,
/// which the checkpoint does not contain) is refused. A copy of the simulation copies the walls.
template <class S = double, class WallLaw = contact::frictionless_law<S>>
class biaxial_walls {
  static_assert(contact::check_contact_law<WallLaw>());
  static_assert(std::is_same_v<typename WallLaw::scalar_type, S>,
                "biaxial_walls<S, WallLaw>: the wall law's scalar_type must be S");

 public:
  using scalar_type = S;
  using point_type = vec2<S>;
  using control_type = wall_control<S>;
  using law_type = WallLaw;
  /// The wall law's per-contact state, kept by the walls for each (body, side) in contact.
  using history_type = typename WallLaw::history_type;

  /// One polygon–wall interaction of the last force evaluation.
  struct wall_contact {
    std::size_t body{};
    wall_side side{};
    S area{};             ///< A: area of the polygon beyond the wall's line
    S length{};           ///< L: chord of the wall's line inside the polygon (before the min_length floor)
    point_type point{};   ///< x_c: centroid of the part beyond the line, where the force acts
    point_type branch{};  ///< x_c − x_i
    S fn_elastic{};       ///< the law's elastic normal part (default law: kn·A / max(L, min_length))
    S fn{};               ///< the law's total normal force (default: fn_elastic + γn·m_i·v_n); on the body −fn·n̂
    S ft_elastic{};       ///< the law's elastic tangential part (0 for the default, frictionless law)
    S ft{};               ///< the law's total tangential force; on the body −ft·t̂, t̂ = ẑ × n̂
    bool sliding = false;  ///< the law's Coulomb cap was active
  };

  /// The box from lower = (x_min, y_min) to upper = (x_max, y_max), every wall fixed, with the default law:
  /// kn (the wall stiffness, Pa like the contact law's) finite > 0, gamma_n (1/s) finite ≥ 0, min_length (the
  /// floor of L, a length: pass 1e-9·ℓ) finite > 0. Throws invalid_argument naming the first bad value.
  template <class L = WallLaw, std::enable_if_t<std::is_same_v<L, contact::frictionless_law<S>>, int> = 0>
  biaxial_walls(point_type const& lower, point_type const& upper, S kn, S gamma_n, S min_length = S(1e-9))
      : biaxial_walls(lower, upper, default_law(kn, gamma_n, min_length), min_length) {}

  /// The box from lower to upper, every wall fixed, with `law` at the walls (e.g. the grains' own
  /// contact::paper_law for frictional walls). min_length (finite > 0) floors the chord L handed to the law as
  /// contact_geometry::length (the contract wants L > 0; the law applies its own floor too). Throws
  /// invalid_argument naming the first bad value.
  biaxial_walls(point_type const& lower, point_type const& upper, WallLaw law, S min_length = S(1e-9))
      : m_law(std::move(law)),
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

  /// The wall law (the Calvetti mode at the walls, say: law() = contact::make_no_slip(law())).
  WallLaw const& law() const noexcept { return m_law; }
  WallLaw& law() noexcept { return m_law; }
  /// The wall law's normal stiffness and normal damping rate, from its rates() (contact::has_rates_v; the
  /// default law's kn and γn exactly).
  S kn() const { return rates().kn; }
  S gamma_n() const { return rates().gamma_n; }
  /// The floor of the chord L handed to the law.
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
  /// Σ ft over the wall's contacts at the last force evaluation: the tangential force of the bodies on the
  /// wall along its t̂ = ẑ × n̂ (0 with the default, frictionless law).
  S tangential_force(wall_side side) const noexcept { return m_tangential_force[wall_index(side)]; }
  std::size_t contact_count(wall_side side) const noexcept { return m_count[wall_index(side)]; }
  /// Every polygon–wall interaction of the last force evaluation, by body then side.
  std::vector<wall_contact> const& contacts() const noexcept { return m_contacts; }
  /// The law's history of contacts()[c] after the last force evaluation (what the next one continues from).
  history_type const& history(std::size_t c) const noexcept { return m_table.history(c); }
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
  /// wall, then sets each servo's velocity from its measured elastic stress. Throws numerical_error if a polygon
  /// lies wholly beyond a wall (it escaped: the time step or the wall velocity is too large), invalid_argument
  /// if sim.time() is before the previous evaluation (a checkpoint loaded without restoring this driver).
  template <class Sim>
  void add_forces(Sim& sim) {
    S const t = sim.time();
    if (m_evaluated && !(t >= m_evaluated_time))
      throw invalid_argument(polygrain::detail::concat(
          "biaxial_walls::add_forces: the simulation's time ", t, " is before the walls' last force evaluation at ",
          m_evaluated_time, "; a checkpoint does not hold the walls: restore a copy of the driver with it"));
    if (m_evaluated && t == m_evaluated_time) {
      // The same step again: start from the histories the previous evaluation started from, with its dt.
      if constexpr (stores_history) m_table = m_table_before;
    } else {
      if constexpr (stores_history) m_table_before = m_table;
      m_law_dt = m_evaluated ? t - m_evaluated_time : S(0);
      m_evaluated = true;
      m_evaluated_time = t;
    }
    auto& b = sim.bodies();
    m_contacts.clear();
    m_keys.clear();
    m_force.fill(S(0));
    m_elastic_force.fill(S(0));
    m_tangential_force.fill(S(0));
    m_count.fill(0);
    // Geometry first, so that the histories can be carried by key before the law runs.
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
        clip_result const clipped = clip(vertices.data, vertices.count, side, c);
        if (clipped == clip_result::escaped)
          throw numerical_error(polygrain::detail::concat(
              "biaxial_walls::add_forces: body ", i, " at (", b.x[i].x(), ", ", b.x[i].y(),
              ") lies wholly beyond the ", to_string(side), " wall (at ", m_position[w], ") at step ",
              sim.step_count() + 1, " (t = ", t, "); it escaped the box: the time step or the wall velocity is too large"));
        if (clipped == clip_result::apart) continue;
        c.body = i;
        c.side = side;
        c.branch = c.point - b.x[i];
        m_contacts.push_back(c);
        m_keys.push_back(wall_key(i, side));  // ascending: bodies in order, sides in order
      }
    }
    m_table.update(m_keys);
    for (std::size_t n = 0; n < m_contacts.size(); ++n) {
      wall_contact& c = m_contacts[n];
      std::size_t const i = c.body, w = wall_index(c.side);
      auto const axis = Eigen::Index(wall_axis(c.side)), other = 1 - axis;
      S const sign = S(wall_outward_sign(c.side));
      S const tangent_sign = axis == 0 ? sign : -sign;  // t̂ = ẑ × n̂ = tangent_sign · (unit vector of `other`)
      contact::contact_geometry<S> g;
      g.normal = point_type::Zero();
      g.normal[axis] = sign;
      g.tangent = point_type::Zero();
      g.tangent[other] = tangent_sign;
      g.point = c.point;
      g.branch_i = c.branch;
      g.branch_j = point_type::Zero();
      g.branch_j[axis] = c.point[axis] - m_position[w];
      g.area = c.area;
      g.length = std::max(c.length, m_min_length);
      point_type const vc = b.v[i] + b.omega[i] * perp(c.branch);
      contact::contact_kinematics<S> k;
      k.vn = sign * (vc[axis] - m_velocity[w]);
      k.vt = tangent_sign * vc[other];
      k.m_eff = b.mass[i];
      contact::contact_force<S> const f = m_law(g, k, m_table.history(n), m_law_dt);
      c.fn_elastic = f.fn_elastic;
      c.fn = f.fn;
      c.ft_elastic = f.ft_elastic;
      c.ft = f.ft;
      c.sliding = f.sliding;
      point_type const F = force_vector(c);
      b.f[i] += F;
      b.tau[i] += cross(c.branch, F);
      m_force[w] += c.fn;
      m_elastic_force[w] += c.fn_elastic;
      m_tangential_force[w] += c.ft;
      ++m_count[w];
    }
    for (wall_side const side : wall_sides) {
      std::size_t const w = wall_index(side);
      if (m_control[w].mode() == control_type::kind::servo)
        m_velocity[w] = S(wall_outward_sign(side)) * m_control[w].servo_speed(elastic_stress(side));
    }
  }

 private:
  static constexpr bool stores_history = !std::is_empty_v<history_type>;

  // The table key of the contact of `body` with wall `side`: ascending in (body, side).
  static contact::pair_key wall_key(std::size_t body, wall_side side) noexcept {
    return (contact::pair_key(body) << 2) | contact::pair_key(wall_index(side));
  }

  static contact::frictionless_law<S> default_law(S kn, S gamma_n, S min_length) {
    contact::detail::require_positive("biaxial_walls", "kn", kn);
    contact::detail::require_nonnegative("biaxial_walls", "gamma_n", gamma_n);
    contact::detail::require_positive("biaxial_walls", "min_length", min_length);
    return contact::make_frictionless_law(kn, gamma_n, min_length);
  }

  contact::contact_rates<S> rates() const {
    static_assert(contact::has_rates_v<WallLaw>,
                  "biaxial_walls::kn()/gamma_n(): the wall law has no rates() member (docs/concepts/contact_law.md, "
                  "\"Optional: rates\"); read its parameters from law() instead");
    if constexpr (contact::has_rates_v<WallLaw>)
      return m_law.rates();
    else
      return {};
  }

  // −fn·n̂ − ft·t̂ with n̂ the outward normal of c.side. The tangential term is added only when ft ≠ 0, so that a
  // frictionless wall's force is exactly the former −fn·n̂ (no signed zero from 0·t̂ reaches the body's force).
  static point_type force_vector(wall_contact const& c) {
    auto const axis = Eigen::Index(wall_axis(c.side));
    S const sign = S(wall_outward_sign(c.side));
    point_type F = point_type::Zero();
    F[axis] = -sign * c.fn;
    if (c.ft != 0) F[1 - axis] = -(axis == 0 ? sign : -sign) * c.ft;
    return F;
  }

  // The part of the convex CCW polygon v[0..n) beyond the line of wall `side` (strictly: a vertex on the line
  // is not beyond it): fills c.area, c.length and c.point and returns contact if that part has positive area;
  // escaped if the whole polygon lies beyond the line.
  enum class clip_result { apart, contact, escaped };
  clip_result clip(point_type const* v, std::size_t n, wall_side side, wall_contact& c) {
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
    if (!beyond) return clip_result::apart;
    if (crossings < 2) return clip_result::escaped;  // add_forces names the body, the step and the time
    // Area and centroid relative to the first crossing (the part can be a thin sliver far from the origin).
    point_type const origin = crossing[0];
    for (auto& p : m_scratch) p -= origin;
    auto const m = geometry::detail::compute_area_moments(m_scratch.data(), m_scratch.size(), false);
    if (!(m.area > 0)) return clip_result::apart;
    c.area = m.area;
    c.length = std::abs(crossing[1][other] - crossing[0][other]);
    c.point = origin + m.centroid;
    return clip_result::contact;
  }

  WallLaw m_law;
  S m_min_length;
  std::array<control_type, 4> m_control{};
  std::array<S, 4> m_position{}, m_velocity{}, m_force{}, m_elastic_force{}, m_tangential_force{};
  std::array<S, 4> m_anchor_position{}, m_anchor_time{};
  std::array<std::size_t, 4> m_count{};
  S m_clock = 0;
  bool m_started = false;
  // The last force evaluation: its time, the dt it handed the law, and the histories it started from.
  bool m_evaluated = false;
  S m_evaluated_time = 0;
  S m_law_dt = 0;
  std::vector<wall_contact> m_contacts;
  std::vector<contact::pair_key> m_keys;
  contact::contact_table<history_type> m_table, m_table_before;
  std::vector<point_type> m_scratch;
};

/// biaxial_walls(lower, upper, law[, min_length]) deduces S and the wall law from the law.
template <class Law, class = std::enable_if_t<contact::is_contact_law_v<Law>>>
biaxial_walls(vec2<typename Law::scalar_type> const&, vec2<typename Law::scalar_type> const&, Law)
    -> biaxial_walls<typename Law::scalar_type, Law>;
template <class Law, class = std::enable_if_t<contact::is_contact_law_v<Law>>>
biaxial_walls(vec2<typename Law::scalar_type> const&, vec2<typename Law::scalar_type> const&, Law,
              typename Law::scalar_type) -> biaxial_walls<typename Law::scalar_type, Law>;

}  // namespace polygrain::boundary
