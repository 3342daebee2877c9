// SPDX-License-Identifier: MIT
// prepare_state(): bring a sample to the stress state (p, q) as the paper does (docs/model.md §1.10): isotropic
// compression to σ1 = σ3 = p − q, then axial loading of σ1 to p + q at constant σ3, then relaxation.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "polygrain/boundary/stress_resolution.hpp"
#include "polygrain/core/error.hpp"
#include "polygrain/detail/format.hpp"
#include "polygrain/io/progress_meter.hpp"
#include "polygrain/protocol/follow_path.hpp"
#include "polygrain/protocol/principal_stress.hpp"
#include "polygrain/protocol/protocol_parameters.hpp"
#include "polygrain/protocol/relax.hpp"
#include "polygrain/protocol/stress_path.hpp"

namespace polygrain::protocol {

/// ceil(ratio), forgiving the round-off of the division that formed it (a change of exactly 10 stages computed as
/// 10·(1 + 4ε) is 10 stages): ratio = change/stage carries a few ε of relative error in any scalar type.
template <class S>
std::size_t stage_count(S ratio) {
  S const slack = 16 * std::numeric_limits<S>::epsilon() * std::max(S(1), std::abs(ratio));
  return std::size_t(std::ceil(ratio - slack));
}

template <class S = double>
struct preparation_report {
  S p{}, q{};                         ///< the state reached (Pa)
  std::size_t stages = 0;             ///< ramps of at most stage_fraction·p, each over t0
  std::uint64_t steps = 0;            ///< all steps, ramps and relaxations
  S time = 0;                         ///< all simulated time, in t_s
  relaxation_result<S> relaxation;    ///< the final relaxation
  bool all_relaxed = true;            ///< every relaxation on the way converged (none hit its cap)
  std::size_t topology_changes = 0;   ///< of the external contour, over the whole preparation
};

/// Loads `sim` (a simulation whose boundary is a stress_contour, e.g. protocol::lab_simulation) from its current
/// boundary stress to (σ1, σ3) = (p + q, p − q): first isotropically to p − q, then σ1 alone, each phase as
/// stages of at most p.stage_fraction·p over t0 = α4·t_s, relaxing at the end of each phase (or of every stage,
/// relax_last_stage_only = false). Requires p > 0 and |q| ≤ p (σ3 ≥ 0). `progress` counts ramps.
///
/// Before the first step it refuses (numerical_error, boundary::require_resolved_stress) a p that the scalar type
/// cannot resolve on this sample: the overlap depth (p/kn)·ℓ must be well above ε·X, X the largest |coordinate| of
/// a vertex, ℓ the mean polygon size, so that the stress comes out within prm.relaxation.max_stress_error (in float
/// at X = 10 ℓ: p/kn ≳ 1e-3; docs/protocol.md, "Numerical resolution").
template <class Sim, class S>
preparation_report<S> prepare_state(Sim& sim, S p, S q, protocol_parameters<S> const& prm,
                                    io::progress_meter* progress = nullptr) {
  prm.validate();
  if (!(p > 0) || !std::isfinite(p) || !std::isfinite(q) || !(std::abs(q) <= p))
    throw invalid_argument(polygrain::detail::concat("prepare_state: expected p > 0 and |q| <= p (compression "
                                                     "positive, sigma3 = p - q >= 0), got p = ", p, ", q = ", q));
  {
    S magnitude = 0, area = 0;
    for (std::size_t i = 0; i < sim.size(); ++i) {
      for (auto const& v : sim.world_vertices(i)) magnitude = std::max({magnitude, S(std::abs(v.x())), S(std::abs(v.y()))});
      area += sim.shape_of(i).area();
    }
    if (sim.size() > 0)
      boundary::require_resolved_stress<S>("prepare_state", p, prm.material.kn, std::sqrt(area / S(sim.size())),
                                           magnitude, prm.relaxation.max_stress_error);
  }
  S const dt = prm.time_step(), t0 = prm.loading_time(), t_s = prm.t_s();
  S const stage = prm.stage_fraction * p;
  preparation_report<S> r;
  r.p = p;
  r.q = q;
  std::size_t const changes0 = sim.boundary().topology_changes();
  auto relax_now = [&] {
    auto const rr = relax(sim, dt, t_s, prm.relaxation);
    r.steps += rr.steps;
    r.all_relaxed = r.all_relaxed && rr.converged;
    r.relaxation = rr;
  };
  // Ramps from the current stress to `to` in equal stages no larger than `stage`.
  auto phase = [&](principal_stress<S> to) {
    principal_stress<S> from{sim.boundary().sigma1(), sim.boundary().sigma3()};
    S const change = std::max(std::abs(to.sigma1 - from.sigma1), std::abs(to.sigma3 - from.sigma3));
    auto const n = stage_count(change / stage);
    for (std::size_t k = 1; k <= n; ++k) {
      S const f0 = S(k - 1) / S(n), f1 = S(k) / S(n);
      principal_stress<S> const a{from.sigma1 + f0 * (to.sigma1 - from.sigma1),
                                                 from.sigma3 + f0 * (to.sigma3 - from.sigma3)};
      principal_stress<S> const b = k == n ? to
          : principal_stress<S>{from.sigma1 + f1 * (to.sigma1 - from.sigma1),
                                               from.sigma3 + f1 * (to.sigma3 - from.sigma3)};
      r.steps += follow_path(sim, stress_path<S>::from_principal(a, b, t0, prm.shape), dt);
      ++r.stages;
      if (!prm.relax_last_stage_only && k < n) relax_now();
      if (progress) progress->add(1);
    }
    if (n > 0) relax_now();
  };
  phase({p - q, p - q});
  phase({p + q, p - q});
  r.time = S(r.steps) * dt / t_s;
  r.topology_changes = sim.boundary().topology_changes() - changes0;
  return r;
}

/// The number of ramps prepare_state(sim at zero stress, p, q, prm) runs: for sizing a progress_meter.
template <class S>
std::size_t preparation_stages(S p, S q, protocol_parameters<S> const& prm) {
  S const stage = prm.stage_fraction * p;
  return stage_count((p - q) / stage) + stage_count(2 * std::abs(q) / stage);
}

}  // namespace polygrain::protocol
