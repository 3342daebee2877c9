// SPDX-License-Identifier: MIT
// follow_path(): step a simulation with a stress_contour boundary along a stress_path, setting the boundary stress
// of every step to the path's value at the step's end (where the forces are evaluated).
#pragma once

#include <cmath>
#include <limits>
#include <cstdint>

#include "polygrain/core/error.hpp"
#include "polygrain/detail/format.hpp"
#include "polygrain/protocol/stress_path.hpp"

namespace polygrain::protocol {

/// ceil(duration/dt) steps; the last one applies path.to() exactly; after step k (1-based) observer(sim, k, σ) is
/// called. Returns the number of steps.
template <class Sim, class S, class Observer>
std::uint64_t follow_path(Sim& sim, stress_path<S> const& path, S dt, Observer&& observer) {
  if (!(dt > 0) || !std::isfinite(dt))
    throw invalid_argument(polygrain::detail::concat("follow_path: dt must be finite and > 0, got ", dt));
  // duration/dt is an integer count up to the round-off of the division: a few ulps of the quotient, not an
  // absolute 1e-9 (which is below float's ulp already at 10⁷ steps and wastes a step there).
  S const steps = path.duration() / dt;
  auto const n = std::uint64_t(std::ceil(steps - 4 * std::numeric_limits<S>::epsilon() * steps));
  for (std::uint64_t k = 1; k <= n; ++k) {
    auto const s = k == n ? path.to() : path.at(S(k) * dt);
    sim.boundary().set_stress(s.sigma1, s.sigma3);
    sim.step(dt);
    observer(static_cast<Sim const&>(sim), k, s);
  }
  return n;
}

/// follow_path without an observer.
template <class Sim, class S>
std::uint64_t follow_path(Sim& sim, stress_path<S> const& path, S dt) {
  return follow_path(sim, path, dt, [](Sim const&, std::uint64_t, principal_stress<S> const&) {});
}

}  // namespace polygrain::protocol
