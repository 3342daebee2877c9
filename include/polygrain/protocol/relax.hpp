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
#include "polygrain/boundary/stress_resolution.hpp"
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
  /// ε·X/δ̄ at the last check (overlap_resolution): the round-off of the coordinates over the mean overlap depth.
  S resolution = 0;
  /// The thresholds applied at the last check: the criteria's, raised to their round-off floors where those are
  /// higher (relaxation_floors); floored = one of them was raised.
  S strain_drift_threshold = 0, unbalanced_force_threshold = 0, kinetic_energy_threshold = 0;
  bool floored = false;
};

/// What the scalar type resolves in the current state of `sim`: X = the largest |coordinate| of a vertex, ℓ = the
/// mean body size sqrt(Σ A_i / N), δ̄ = the contacts' mean overlap depth A/L_c weighted by f_n, and
/// ratio = ε·X/(2δ̄) (0 without loaded contacts: nothing to resolve). The 2: on Voronoi packings held at σ the
/// measured δ̄ is 0.46 (σ/kn)·ℓ (6×6, zero-void start), so the ratio is the ε·X/((σ/kn)·ℓ) of
/// boundary::stress_error_bound, measured on the state instead of predicted from σ/kn.
template <class S>
struct overlap_resolution_result {
  S coordinate_magnitude = 0, length_scale = 0, depth = 0, ratio = 0;
};
template <class Sim>
overlap_resolution_result<typename Sim::scalar_type> overlap_resolution(Sim const& sim) {
  using S = typename Sim::scalar_type;
  overlap_resolution_result<S> r;
  S area = 0;
  for (std::size_t i = 0; i < sim.size(); ++i) {
    for (auto const& v : sim.world_vertices(i))
      r.coordinate_magnitude = std::max({r.coordinate_magnitude, S(std::abs(v.x())), S(std::abs(v.y()))});
    area += sim.shape_of(i).area();
  }
  if (sim.size() > 0) r.length_scale = std::sqrt(area / S(sim.size()));
  S fn = 0, weighted = 0;
  for (auto const& c : sim.contacts())
    if (c.force.fn > 0 && c.geometry.length > 0) {
      fn += c.force.fn;
      weighted += c.force.fn * c.geometry.area / c.geometry.length;
    }
  if (fn > 0 && weighted > 0) {
    r.depth = weighted / fn;
    r.ratio = std::numeric_limits<S>::epsilon() * std::max(r.coordinate_magnitude, r.length_scale) / (2 * r.depth);
  }
  return r;
}

/// The round-off floors of the relaxation criteria at resolution ratio r = ε·X/δ̄ (overlap_resolution): a
/// criterion below its floor can never be met, whatever the time spent. Measured in float on 6×6 and 10×10
/// samples held at σ/kn = 1e-2 and 1e-3 (r ≈ ε·X/((σ/kn)ℓ) = 8e-5 … 1.2e-3) over 400 t_s: max |F_i|/⟨f_n⟩ ≈ 0.5 r
/// with spikes to 27 r, kinetic/elastic ≈ 35 r², boundary strain drift over 20 t_s ≤ 4 ε·X/ℓ (2e-6 … 3e-6 at
/// X = 6.6 ℓ, 20 t_s windows). The floors keep a factor ~2–4 over what was seen: 64 r, 128 r², 8 ε·X/ℓ. In
/// double near the origin they are far below the defaults and change nothing.
template <class S>
struct relaxation_floors {
  S strain_drift = 0, unbalanced_force = 0, kinetic_energy = 0;
  static relaxation_floors of(overlap_resolution_result<S> const& r) {
    relaxation_floors f;
    if (r.length_scale > 0)
      f.strain_drift = 8 * std::numeric_limits<S>::epsilon() * std::max(r.coordinate_magnitude, r.length_scale) /
                       r.length_scale;
    f.unbalanced_force = 64 * r.ratio;
    f.kinetic_energy = 128 * r.ratio * r.ratio;
    return f;
  }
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
/// not converging (the caller flags the state), only for bad arguments and for a state the scalar type cannot
/// resolve: before the first step and at every check, stress_error_factor·ε·X/δ̄ (overlap_resolution) above
/// c.max_stress_error throws numerical_error naming the reason (the contact forces would be round-off). Each
/// criterion is applied at least at its round-off floor (relaxation_floors), so float can converge at what it
/// resolves; the result reports the thresholds used.
template <class Sim, class S>
relaxation_result<S> relax(Sim& sim, S dt, S t_s, relaxation_criteria<S> const& c) {
  if (!(dt > 0) || !(t_s > 0) || !(c.window > 0) || !(c.max_time >= c.min_time) || !std::isfinite(c.max_time))
    throw invalid_argument(polygrain::detail::concat("relax: expected dt > 0, t_s > 0, window > 0 and a finite "
                                                     "max_time >= min_time; got dt = ", dt, ", t_s = ", t_s,
                                                     ", window = ", c.window, ", min_time = ", c.min_time,
                                                     ", max_time = ", c.max_time));
  if (!(c.max_stress_error > 0))
    throw invalid_argument(polygrain::detail::concat("relax: expected max_stress_error > 0, got ", c.max_stress_error));
  relaxation_result<S> r;
  auto check_resolution = [&] {
    auto const res = overlap_resolution(sim);
    r.resolution = res.ratio;
    S const error = S(boundary::stress_error_factor) * res.ratio;
    if (error > c.max_stress_error) {
      S const eps = std::numeric_limits<S>::epsilon();
      throw numerical_error(polygrain::detail::concat(
          "relax: the state at t = ", sim.time(), " is below what ", boundary::detail::scalar_name<S>(),
          " resolves: the mean overlap depth ", res.depth, " is only ", 1 / (2 * res.ratio), " times eps·X = ",
          eps * res.coordinate_magnitude, " (coordinates up to X = ", res.coordinate_magnitude, "), so the contact "
          "forces carry a relative error of ~", error, " > max_stress_error ", c.max_stress_error, "; use a wider "
          "scalar type, a larger stress/kn, or coordinates nearer the origin (docs/protocol.md, \"Numerical "
          "resolution\")"));
    }
    auto const f = relaxation_floors<S>::of(res);
    r.strain_drift_threshold = std::max(c.strain_drift, f.strain_drift);
    r.unbalanced_force_threshold = std::max(c.unbalanced_force, f.unbalanced_force);
    r.kinetic_energy_threshold = std::max(c.kinetic_energy, f.kinetic_energy);
    r.floored = r.strain_drift_threshold > c.strain_drift || r.unbalanced_force_threshold > c.unbalanced_force ||
                r.kinetic_energy_threshold > c.kinetic_energy;
  };
  check_resolution();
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
    check_resolution();
    bool const ok = r.strain_drift <= r.strain_drift_threshold && r.unbalanced_force <= r.unbalanced_force_threshold &&
                    r.kinetic_energy <= r.kinetic_energy_threshold;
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
