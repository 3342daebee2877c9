// SPDX-License-Identifier: MIT
// blow_up_guard<S>: the engine's cheap check, every step, for what a numerical blow-up does long before it
// reaches NaN (docs/engine.md, "The blow-up guard"): energy created from nothing, bodies moving a large part of
// their size per step, overlaps as deep as the bodies are large. simulation::step() throws numerical_error
// naming the body, the step, the time, dt and the advisor's limit when one of them trips.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "polygrain/core/error.hpp"
#include "polygrain/detail/format.hpp"

namespace polygrain::engine {

/// The thresholds of the guard. Each criterion can be switched off alone by setting its threshold to +∞.
template <class S>
struct blow_up_guard_options {
  bool enabled = true;
  /// A free body whose fastest vertex moves more than this fraction of its bounding radius in one step:
  /// (|v| + |ω| r)·dt > f·r. Contact detection assumes motion per step small against the bodies; stable
  /// quasi-static packings move ~1e-4 of r per step, real blow-ups reach 0.1 and beyond.
  S max_step_fraction = S(0.1);
  /// An overlap whose mean depth A/L_c exceeds this fraction of the smaller body's bounding radius: the
  /// overlap model has lost its meaning (docs/model.md §1.2); packings at p/kn = 1e-2 stay below 0.05.
  S max_depth_fraction = S(0.25);
  /// Energy created beyond the external work, as a multiple of the energy present at the start plus the work
  /// put in, over the last window and over the last `long_windows` windows (fast and slow growth): mechanical
  /// energy H = E_kin + E_elastic can only grow by the work of external forces (boundary drivers, gravity,
  /// prescribed bodies); dampers and friction only take. Stable runs show a loss in every window (measured
  /// on the engine tests' packings, seeds 1–5: worst −0.013 in the first 9 t_s, −4e-4 later; docs/engine.md);
  /// blow-ups create 2–20 × the energy present.
  S max_energy_gain = S(1);
  /// Steps per energy window.
  std::uint64_t window = 100;
  /// Windows of the long comparison (window × long_windows steps).
  std::uint64_t long_windows = 10;
};

/// The accumulators of the guard. The engine calls, per step: begin_step(); contact(...) for every contact;
/// power(...) for every free body once all forces are in; body(...) for every free body after the
/// integrator's correction; end_step(dt) last. Copying a simulation copies its guard.
template <class S>
class blow_up_guard {
 public:
  using options_type = blow_up_guard_options<S>;

  blow_up_guard() = default;
  explicit blow_up_guard(options_type const& o) { set_options(o); }

  void set_options(options_type const& o) {
    auto bad = [](S v) { return !(v > 0) || std::isnan(v); };
    if (bad(o.max_step_fraction) || bad(o.max_depth_fraction) || bad(o.max_energy_gain) || o.window == 0 ||
        o.long_windows == 0 || o.long_windows > max_long_windows)
      throw invalid_argument(polygrain::detail::concat(
          "blow_up_guard_options: thresholds must be > 0 (+inf switches a criterion off), window >= 1 and "
          "1 <= long_windows <= ", max_long_windows, ", got max_step_fraction = ",
          o.max_step_fraction, ", max_depth_fraction = ", o.max_depth_fraction,
          ", max_energy_gain = ", o.max_energy_gain, ", window = ", o.window, ", long_windows = ", o.long_windows));
    m_options = o;
    restart();
  }
  options_type const& options() const noexcept { return m_options; }
  bool enabled() const noexcept { return m_options.enabled; }

  /// Forgets the energy reference (after a checkpoint is loaded, or state is changed by hand).
  void restart() noexcept {
    m_started = false;
    m_work = m_input = 0;
    m_in_window = 0;
    m_windows = 0;
  }

  void begin_step() noexcept {
    m_elastic = m_contact_power = m_free_power = 0;
    m_deepest = m_fastest = 0;
    m_kinetic = m_hottest_energy = 0;
  }

  /// One contact: its depth A/L_c over the smaller bounding radius, its elastic energy and the power of its
  /// force on the relative motion the law saw (force on i = −fn n̂ − ft t̂, relative velocity (vn, vt)).
  void contact(S depth_ratio, S elastic_energy, S fn, S ft, S vn, S vt, std::uint32_t i, std::uint32_t j) noexcept {
    m_elastic += elastic_energy;
    m_contact_power -= fn * vn + ft * vt;
    S const ratio = depth_ratio;
    if (ratio > m_deepest) {
      m_deepest = ratio;
      m_deep_i = i;
      m_deep_j = j;
    }
  }

  /// The power of all forces on one free body's free degrees of freedom, at the velocities the forces saw.
  void power(S p) noexcept { m_free_power += p; }

  /// One free body after the correction: its kinetic energy and its motion per step.
  void body(std::uint32_t i, S kinetic, S step_fraction) noexcept {
    m_kinetic += kinetic;
    if (step_fraction > m_fastest) {
      m_fastest = step_fraction;
      m_fast_body = i;
    }
    if (kinetic > m_hottest_energy) {
      m_hottest_energy = kinetic;
      m_hottest = i;
    }
  }

  /// Checks the step just taken: empty when it is sound, else what tripped (the engine adds the step, the
  /// time, dt and the advisor's limit and throws numerical_error).
  std::string end_step(S dt) {
    if (!m_options.enabled) return {};
    if (m_fastest > m_options.max_step_fraction)
      return polygrain::detail::concat("body ", m_fast_body, " moved ", m_fastest,
                                     " of its bounding radius in one step (max_step_fraction = ",
                                     m_options.max_step_fraction, ")");
    if (m_deepest > m_options.max_depth_fraction)
      return polygrain::detail::concat("the overlap of bodies ", m_deep_i, " and ", m_deep_j, " is ", m_deepest,
                                     " of the smaller bounding radius deep (max_depth_fraction = ",
                                     m_options.max_depth_fraction, ")");
    // External work: the power of every force on the free degrees of freedom minus the power of the contact
    // forces on the relative motion (internal), rectangle rule at the velocities the forces were evaluated with.
    S const external = (m_free_power - m_contact_power) * dt;
    S const energy = m_kinetic + m_elastic;
    if (!m_started) {
      m_started = true;
      m_history[0] = {energy, S(0), S(0)};
      return {};
    }
    m_work += external;
    m_input += std::max(external, S(0));
    if (++m_in_window < m_options.window) return {};
    // m_history[k % size]: the energy at the end of window k, and the work and input of window k.
    std::uint64_t const now = ++m_windows;
    m_history[now % m_history.size()] = {energy, m_work, m_input};
    m_work = m_input = 0;
    m_in_window = 0;
    m_last_gain = -std::numeric_limits<S>::infinity();
    for (std::uint64_t lag : {std::uint64_t(1), m_options.long_windows}) {
      if (lag > now) continue;
      S work = 0, input = 0;
      for (std::uint64_t k = now - lag + 1; k <= now; ++k) {
        work += m_history[k % m_history.size()].work;
        input += m_history[k % m_history.size()].input;
      }
      S const start = m_history[(now - lag) % m_history.size()].energy;
      S const created = energy - start - work;
      // A floor on the scale: a packing at rest and unloaded has H = 0; round-off must not read as creation.
      S const scale = start + input + std::numeric_limits<S>::min() / std::numeric_limits<S>::epsilon();
      m_last_gain = std::max(m_last_gain, created / scale);
      if (created > m_options.max_energy_gain * scale)
        return polygrain::detail::concat("the mechanical energy grew by ", created, " beyond the external work in ",
                                         lag * m_options.window, " steps (", created / scale,
                                         " × the energy present plus the work put in; max_energy_gain = ",
                                         m_options.max_energy_gain, "); the body of largest kinetic energy is ",
                                         m_hottest);
    }
    return {};
  }

  /// The energy created in the last completed window (the larger of the short and the long comparison),
  /// relative to its scale: < 0 is a loss (diagnostics, docs/engine.md).
  S last_energy_gain() const noexcept { return m_last_gain; }

 private:
  static constexpr std::uint64_t max_long_windows = 63;
  struct window_record {
    S energy, work, input;
  };

  options_type m_options{};
  std::array<window_record, max_long_windows + 1> m_history{};
  bool m_started = false;
  S m_work = 0, m_input = 0, m_last_gain = 0;
  std::uint64_t m_in_window = 0, m_windows = 0;
  S m_elastic = 0, m_contact_power = 0, m_free_power = 0, m_kinetic = 0, m_hottest_energy = 0;
  S m_deepest = 0, m_fastest = 0;
  std::uint32_t m_deep_i = 0, m_deep_j = 0, m_fast_body = 0, m_hottest = 0;
};

}  // namespace polygrain::engine
