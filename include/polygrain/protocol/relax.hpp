// SPDX-License-Identifier: MIT
// relax(): run a simulation at its current boundary load until relaxation_criteria hold or the cap is reached,
// and report what was measured (docs/model.md §4). Also the helpers that measure the criteria.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "polygrain/analysis/strain_gauge.hpp"
#include "polygrain/core/error.hpp"
#include "polygrain/detail/format.hpp"
#include "polygrain/protocol/relaxation_criteria.hpp"

namespace polygrain::protocol {

/// What relax() found at its last check.
template <class S = double>
struct relaxation_result {
  bool converged = false;   ///< all criteria held
  bool hit_cap = false;     ///< stopped at max_time without converging (the flag to carry into outputs)
  S time = 0;               ///< time spent relaxing, in t_s
  std::uint64_t steps = 0;
  S strain_drift = 0;       ///< max |Δε_ij| over the last window
  S unbalanced_force = 0;   ///< max_i |F_i| / ⟨f_n⟩
  S kinetic_energy = 0;     ///< kinetic / elastic energy estimate
};

/// max_i |F_i| / ⟨f_n⟩ of the last step (0 without contacts).
template <class Sim>
typename Sim::scalar_type unbalanced_force_ratio(Sim const& sim) {
  using S = typename Sim::scalar_type;
  S fn = 0, fmax = 0;
  for (auto const& c : sim.contacts()) fn += c.force.fn;
  if (sim.contacts().empty() || !(fn > 0)) return S(0);
  fn /= S(sim.contacts().size());
  auto const& b = sim.bodies();
  for (std::size_t i = 0; i < sim.size(); ++i) fmax = std::max(fmax, S(b.f[i].norm()));
  return fmax / fn;
}

/// Kinetic energy over the elastic energy estimate Σ_c ½ f_n·A/L_c (A/L_c: the mean overlap depth).
template <class Sim>
typename Sim::scalar_type kinetic_energy_ratio(Sim const& sim) {
  using S = typename Sim::scalar_type;
  auto const& b = sim.bodies();
  S kinetic = 0, elastic = 0;
  for (std::size_t i = 0; i < sim.size(); ++i)
    kinetic += (b.mass[i] * b.v[i].squaredNorm() + b.inertia[i] * b.omega[i] * b.omega[i]) / 2;
  for (auto const& c : sim.contacts())
    if (c.geometry.length > 0) elastic += c.force.fn * c.geometry.area / c.geometry.length / 2;
  if (!(elastic > 0)) return kinetic > 0 ? std::numeric_limits<S>::infinity() : S(0);
  return kinetic / elastic;
}

/// Steps `sim` by dt at whatever load its boundary applies until `c` holds at a check or c.max_time passes.
/// t_s converts the criteria's times to the simulation's time unit. The result says which; it never throws for
/// not converging (the caller flags the state), only for bad arguments.
template <class Sim, class S>
relaxation_result<S> relax(Sim& sim, S dt, S t_s, relaxation_criteria<S> const& c) {
  if (!(dt > 0) || !(t_s > 0) || !(c.window > 0) || !(c.max_time >= c.min_time) || !std::isfinite(c.max_time))
    throw invalid_argument(polygrain::detail::concat("relax: expected dt > 0, t_s > 0, window > 0 and a finite "
                                                     "max_time >= min_time; got dt = ", dt, ", t_s = ", t_s,
                                                     ", window = ", c.window, ", min_time = ", c.min_time,
                                                     ", max_time = ", c.max_time));
  relaxation_result<S> r;
  auto const window_steps = std::max<std::uint64_t>(1, std::uint64_t(std::llround(c.window * t_s / dt)));
  auto const max_steps = std::uint64_t(std::llround(c.max_time * t_s / dt));
  auto gauge = analysis::strain_gauge<S>::of(sim);
  while (true) {
    std::uint64_t const n = std::min<std::uint64_t>(window_steps, max_steps > r.steps ? max_steps - r.steps : 0);
    for (std::uint64_t k = 0; k < n; ++k) sim.step(dt);
    r.steps += n;
    r.time = S(r.steps) * dt / t_s;
    auto const d = gauge.strain(sim);
    r.strain_drift = d.cwiseAbs().maxCoeff();
    r.unbalanced_force = unbalanced_force_ratio(sim);
    r.kinetic_energy = kinetic_energy_ratio(sim);
    bool const ok = r.strain_drift <= c.strain_drift && r.unbalanced_force <= c.unbalanced_force &&
                    r.kinetic_energy <= c.kinetic_energy;
    if (ok && r.time >= c.min_time) {
      r.converged = true;
      return r;
    }
    if (r.steps >= max_steps) {
      r.hit_cap = true;
      return r;
    }
    gauge = analysis::strain_gauge<S>::of(sim);
  }
}

}  // namespace polygrain::protocol
