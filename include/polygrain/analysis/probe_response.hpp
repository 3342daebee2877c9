// SPDX-License-Identifier: MIT
// probe_response<S>: one stress probe as the envelope analysis sees it (docs/model.md §1.10–1.12): its direction θ,
// |dσ|, (dp, dq) and the total, plastic and elastic strain vectors (de, dγ), compaction positive.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numeric>
#include <vector>

#include "polygrain/analysis/strain_vector.hpp"

namespace polygrain::analysis {

/// A plain aggregate; the protocol fills it from its own probe results. dp = |dσ| cos θ, dq = |dσ| sin θ in
/// the (p, q) plane (compression positive, as protocol::stress_increment); elastic = total − plastic
/// (Bardet: dε^e = dε − dε^p, §1.10). `from_strains` fills `elastic` and `magnitude` consistently.
template <class S = double>
struct probe_response {
  S theta_degrees{};           ///< θ, degrees counter-clockwise from the dp axis (any range)
  S magnitude{};               ///< |dσ| = √(dp² + dq²) > 0
  S dp{}, dq{};                ///< the stress increment
  strain_vector<S> total{};    ///< dε (de, dγ) between the reference and the loaded state
  strain_vector<S> plastic{};  ///< dε^p between the reference and the unloaded state
  strain_vector<S> elastic{};  ///< dε^e = dε − dε^p

  /// |dσ| = hypot(dp, dq) and elastic = total − plastic (componentwise, d12 included).
  static probe_response from_strains(S theta_degrees, S dp, S dq, strain_vector<S> const& total,
                                     strain_vector<S> const& plastic) {
    strain_vector<S> const e{total.de - plastic.de, total.dgamma - plastic.dgamma, total.d12 - plastic.d12};
    return {theta_degrees, std::hypot(dp, dq), dp, dq, total, plastic, e};
  }
};

namespace detail {

template <class S>
constexpr S probe_pi() noexcept {
  return S(3.14159265358979323846264338327950288);
}

/// An angle in degrees wrapped to [0, 360).
template <class S>
S probe_wrap_360(S degrees) {
  S r = std::fmod(degrees, S(360));
  if (r < 0) r += 360;
  return r >= 360 ? S(0) : r;
}

/// An angle in degrees wrapped to (−180, 180].
template <class S>
S probe_wrap_180(S degrees) {
  S r = probe_wrap_360(degrees);
  return r > 180 ? r - 360 : r;
}

/// atan2(y, x) in degrees, in (−180, 180] (atan2(−0, x < 0) = −180 is mapped to 180).
template <class S>
S probe_atan2_degrees(S y, S x) {
  S const a = std::atan2(y, x) * 180 / probe_pi<S>();
  return a <= -180 ? a + 360 : a;
}

/// The probe indices sorted by θ wrapped to [0, 360) (stable, so equal angles keep the input order).
template <class S>
std::vector<std::size_t> probe_order_by_angle(std::vector<probe_response<S>> const& probes) {
  std::vector<std::size_t> order(probes.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return probe_wrap_360(probes[a].theta_degrees) < probe_wrap_360(probes[b].theta_degrees);
  });
  return order;
}

}  // namespace detail
}  // namespace polygrain::analysis
