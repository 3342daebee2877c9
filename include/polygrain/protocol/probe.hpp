// SPDX-License-Identifier: MIT
// bardet_probe() and calvetti_probe(): one stress probe in the direction θ on a clone of a reference state
// (docs/model.md §1.10). Each is a pure function of (reference state, reference stress, θ, |dσ|, parameters).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "polygrain/analysis/strain_gauge.hpp"
#include "polygrain/analysis/strain_vector.hpp"
#include "polygrain/contact/paper_law.hpp"
#include "polygrain/core/error.hpp"
#include "polygrain/protocol/follow_path.hpp"
#include "polygrain/protocol/principal_stress.hpp"
#include "polygrain/protocol/probe_result.hpp"
#include "polygrain/protocol/protocol_parameters.hpp"
#include "polygrain/protocol/relax.hpp"
#include "polygrain/protocol/stress_increment.hpp"
#include "polygrain/protocol/stress_path.hpp"

namespace polygrain::protocol {

/// The principal stresses of a reference state (what its boundary applied when it was saved: a checkpoint holds
/// the bodies, not the driver's load).
template <class S = double>
using reference_stress = principal_stress<S>;

/// The path of a probe in strain space, for figures (Fig. 3): the Bagi strain every `interval` (t_s) along the
/// ramps, and at the end of each relaxation. phase 0 = loading ramp, 1 = loaded and relaxed, 2 = unloading ramp,
/// 3 = unloaded and relaxed.
template <class S = double>
struct probe_trace {
  struct point {
    int phase{};
    S time{};                       ///< since the start of the probe, t_s
    principal_stress<S> stress;     ///< applied at that step
    analysis::strain_vector<S> strain;
  };
  S interval = S(10);
  std::vector<point> points;
};

/// Calvetti's μ = ∞ for the paper's law (contact::make_no_slip). A user law passes its own callable.
struct paper_no_slip {
  template <class S>
  contact::paper_law<S> operator()(contact::paper_law<S> const& law) const {
    return contact::make_no_slip(law);
  }
};

namespace detail {

// Makes a clone's future independent of its past caches: the contour and the Verlet list are rebuilt from the
// state in the next step, exactly as after simulation::load().
template <class Sim, class S>
void start_probe(Sim& sim, reference_stress<S> const& ref) {
  sim.boundary().invalidate();
  sim.invalidate_broad_phase();
  sim.boundary().set_stress(ref.sigma1, ref.sigma3);
}

// The interior gauge of a probe (strain_gauge::interior_of): a diagnostic, so a contour of the interior polygons that
// cannot be closed leaves its strains NaN instead of failing the probe.
template <class S, class Sim>
analysis::strain_gauge<S> interior_gauge(Sim const& sim, analysis::strain_gauge<S> const& outer) {
  try {
    return analysis::strain_gauge<S>::interior_of(sim, outer);
  } catch (numerical_error const&) {
    return analysis::strain_gauge<S>{};
  }
}

template <class S>
stress_path<S> probe_path(reference_stress<S> const& from, stress_increment<S> const& d,
                          protocol_parameters<S> const& prm, bool back) {
  reference_stress<S> const to{from.sigma1 + d.dsigma1, from.sigma3 + d.dsigma3};
  return back ? stress_path<S>::from_principal(to, from, prm.loading_time(), prm.shape)
              : stress_path<S>::from_principal(from, to, prm.loading_time(), prm.shape);
}

}  // namespace detail

/// Bardet's load–unload probe: on `sim` (a clone: taken by value), ramp σ_ref → σ_ref + dσ(θ) over t0 and relax
/// (dε), ramp back over t0 and relax (dε^p); dε^e = dε − dε^p. Strains are Bagi strains relative to the reference
/// contour, computed from the state alone (analysis::strain_gauge).
/// With `trace`, the strain path is recorded as well (it does not change the result).
template <class Sim, class S>
probe_result<S> bardet_probe(Sim sim, reference_stress<S> const& ref, S theta_degrees, S magnitude,
                             protocol_parameters<S> const& prm, probe_trace<S>* trace = nullptr) {
  prm.validate();
  probe_result<S> r;
  r.kind = probe_kind::bardet;
  r.theta = theta_degrees;
  r.dsigma = stress_increment<S>::from_direction(theta_degrees, magnitude);
  detail::start_probe(sim, ref);
  auto const gauge = analysis::strain_gauge<S>::of(sim);
  auto const inner = detail::interior_gauge(sim, gauge);
  auto const changes0 = sim.boundary().topology_changes();
  S const dt = prm.time_step();
  auto const every = std::max<std::uint64_t>(1, std::uint64_t(std::llround((trace ? trace->interval : S(1)) *
                                                                           prm.t_s() / dt)));
  auto record = [&](int phase, principal_stress<S> const& s, std::uint64_t steps) {
    if (trace)
      trace->points.push_back(
          {phase, S(steps) * dt / prm.t_s(), s, analysis::strain_vector<S>::from_tensor(gauge.strain(sim))});
  };
  auto ramp = [&](bool back, int phase) {
    std::uint64_t const before = r.steps;
    r.steps += follow_path(sim, detail::probe_path(ref, r.dsigma, prm, back), dt,
                           [&](Sim const&, std::uint64_t k, principal_stress<S> const& s) {
                             if (trace && k % every == 0) record(phase, s, before + k);
                           });
  };
  record(0, ref, 0);
  ramp(false, 0);
  r.loaded_relaxation = relax(sim, dt, prm.t_s(), prm.relaxation);
  r.loaded = gauge.strain(sim);
  r.interior_total = analysis::strain_vector<S>::from_tensor(inner.strain(sim));
  r.steps += r.loaded_relaxation.steps;
  record(1, {ref.sigma1 + r.dsigma.dsigma1, ref.sigma3 + r.dsigma.dsigma3}, r.steps);
  ramp(true, 2);
  r.unloaded_relaxation = relax(sim, dt, prm.t_s(), prm.relaxation);
  r.unloaded = gauge.strain(sim);
  r.steps += r.unloaded_relaxation.steps;
  record(3, ref, r.steps);
  r.total = analysis::strain_vector<S>::from_tensor(r.loaded);
  r.plastic = analysis::strain_vector<S>::from_tensor(r.unloaded);
  r.elastic = analysis::strain_vector<S>::from_tensor(r.loaded - r.unloaded);
  r.interior_plastic = analysis::strain_vector<S>::from_tensor(inner.strain(sim));
  r.contour_changes = sim.boundary().topology_changes() - changes0;
  return r;
}

/// Calvetti's probe: on a clone whose law no longer slides (no_slip(law), μ = ∞), ramp σ_ref → σ_ref + dσ(θ) over
/// t0 and relax: dε^ns, the purely elastic response. dε^p = dε(Bardet) − dε^ns.
template <class Sim, class S, class NoSlip = paper_no_slip>
probe_result<S> calvetti_probe(Sim sim, reference_stress<S> const& ref, S theta_degrees, S magnitude,
                               protocol_parameters<S> const& prm, NoSlip no_slip = {}) {
  prm.validate();
  probe_result<S> r;
  r.kind = probe_kind::calvetti;
  r.theta = theta_degrees;
  r.dsigma = stress_increment<S>::from_direction(theta_degrees, magnitude);
  sim.law() = no_slip(sim.law());
  detail::start_probe(sim, ref);
  auto const gauge = analysis::strain_gauge<S>::of(sim);
  auto const inner = detail::interior_gauge(sim, gauge);
  auto const changes0 = sim.boundary().topology_changes();
  S const dt = prm.time_step();
  r.steps += follow_path(sim, detail::probe_path(ref, r.dsigma, prm, false), dt);
  r.loaded_relaxation = relax(sim, dt, prm.t_s(), prm.relaxation);
  r.loaded = gauge.strain(sim);
  r.steps += r.loaded_relaxation.steps;
  r.total = r.elastic = analysis::strain_vector<S>::from_tensor(r.loaded);
  r.interior_total = analysis::strain_vector<S>::from_tensor(inner.strain(sim));
  r.interior_plastic = {};
  r.contour_changes = sim.boundary().topology_changes() - changes0;
  return r;
}

}  // namespace polygrain::protocol
