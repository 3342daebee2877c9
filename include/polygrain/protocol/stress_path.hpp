// SPDX-License-Identifier: MIT
// stress_path<S>: a ramp of the principal stresses (σ1, σ3) from one state to another over a loading time t0,
// linear by default (docs/model.md §1.10, §4), as the stress-controlled boundary follows it step by step.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

#include "polygrain/core/error.hpp"
#include "polygrain/detail/format.hpp"
#include "polygrain/protocol/principal_stress.hpp"

namespace polygrain::protocol {

/// The time profile of a ramp. The paper gives only the loading time (α4); linear is the default of §4, the
/// smooth profile (zero rate at both ends) is the alternative, to test that the relaxed states do not depend on it.
enum class ramp_shape : std::uint8_t {
  linear,  ///< s(τ) = τ
  smooth,  ///< s(τ) = (1 − cos πτ)/2
};

/// σ(t) = σ_from + s(t/t0)·(σ_to − σ_from) for 0 ≤ t ≤ t0, σ_to after. A ramp linear in (p, q) is linear in
/// (σ1, σ3) as well (the map is linear), so from_pq only changes how the end points are given.
template <class S = double>
class stress_path {
 public:
  using principal = principal_stress<S>;

  static stress_path from_principal(principal from, principal to, S duration, ramp_shape shape = ramp_shape::linear) {
    return stress_path(from, to, duration, shape);
  }
  /// p = (σ1+σ3)/2, q = (σ1−σ3)/2 (docs/model.md §1.9).
  static stress_path from_pq(S p_from, S q_from, S p_to, S q_to, S duration, ramp_shape shape = ramp_shape::linear) {
    return stress_path({p_from + q_from, p_from - q_from}, {p_to + q_to, p_to - q_to}, duration, shape);
  }

  /// The stress t after the start of the ramp (t < 0 gives the start, t > duration the end).
  principal at(S t) const {
    S const tau = std::clamp(t / m_duration, S(0), S(1));
    S const s = m_shape == ramp_shape::linear ? tau : (1 - std::cos(S(3.14159265358979323846264338327950288) * tau)) / 2;
    return {m_from.sigma1 + s * (m_to.sigma1 - m_from.sigma1), m_from.sigma3 + s * (m_to.sigma3 - m_from.sigma3)};
  }
  principal from() const noexcept { return m_from; }
  principal to() const noexcept { return m_to; }
  S duration() const noexcept { return m_duration; }
  ramp_shape shape() const noexcept { return m_shape; }

 private:
  stress_path(principal from, principal to, S duration, ramp_shape shape)
      : m_from(from), m_to(to), m_duration(duration), m_shape(shape) {
    if (!std::isfinite(from.sigma1) || !std::isfinite(from.sigma3) || !std::isfinite(to.sigma1) ||
        !std::isfinite(to.sigma3))
      throw invalid_argument(polygrain::detail::concat("stress_path: expected finite end stresses, got (", from.sigma1,
                                                       ", ", from.sigma3, ") -> (", to.sigma1, ", ", to.sigma3, ")"));
    if (!(duration > 0) || !std::isfinite(duration))
      throw invalid_argument(
          polygrain::detail::concat("stress_path: the loading time must be finite and > 0, got ", duration));
  }
  principal m_from, m_to;
  S m_duration;
  ramp_shape m_shape;
};

}  // namespace polygrain::protocol
