// SPDX-License-Identifier: MIT
// probe_result<S>: what one load–unload probe in the direction θ measured: the total strain dε of the loaded state,
// the plastic strain dε^p left after unloading (Bardet) or the no-slip strain dε^ns (Calvetti), and how well each
// relaxation converged (docs/model.md §1.10).
#pragma once

#include <cstdint>
#include <limits>

#include <Eigen/Core>

#include "polygrain/analysis/probe_response.hpp"
#include "polygrain/analysis/strain_vector.hpp"
#include "polygrain/protocol/relax.hpp"
#include "polygrain/protocol/stress_increment.hpp"

namespace polygrain::protocol {

/// The two probes of §1.10.
enum class probe_kind : unsigned char {
  bardet,    ///< load by dσ(θ), relax → dε; unload, relax → dε^p; dε^e = dε − dε^p
  calvetti,  ///< on a clone with μ = ∞: load by dσ(θ), relax → dε^ns (purely elastic); no unloading
};

template <class S = double>
struct probe_result {
  probe_kind kind = probe_kind::bardet;
  S theta{};                        ///< direction in the (dp, dq) plane, degrees
  stress_increment<S> dsigma;       ///< the increment applied
  /// Lab-frame Bagi strain tensors relative to the reference state, extension positive. For Calvetti, `loaded` is
  /// dε^ns and `unloaded` is zero.
  Eigen::Matrix<S, 2, 2> loaded = Eigen::Matrix<S, 2, 2>::Zero(), unloaded = Eigen::Matrix<S, 2, 2>::Zero();
  analysis::strain_vector<S> total;    ///< Bardet: dε; Calvetti: dε^ns
  analysis::strain_vector<S> plastic;  ///< Bardet: dε^p; Calvetti: zero (dε^p = dε_Bardet − dε^ns needs both)
  analysis::strain_vector<S> elastic;  ///< Bardet: dε − dε^p; Calvetti: dε^ns
  relaxation_result<S> loaded_relaxation, unloaded_relaxation;
  std::uint64_t steps = 0;
  /// The same dε and dε^p (Calvetti: dε^ns) on the contour of the interior polygons, those that own no segment of
  /// the reference's external contour (analysis::strain_gauge::interior_of): the bulk's share, without the layer
  /// the stress is applied to. NaN when the sample has no interior polygons, or for a result read from a store
  /// written before these were recorded.
  analysis::strain_vector<S> interior_total{nan(), nan(), nan()}, interior_plastic{nan(), nan(), nan()};
  /// Topology changes of the stress contour during the probe, both legs (boundary::stress_contour::
  /// topology_changes()): a probe whose contour changed is flagged in outputs, since a polygon joining or leaving
  /// the loaded contour moves where the stress acts. unknown_count for a result read from an older store.
  static constexpr std::uint64_t unknown_count = ~std::uint64_t(0);
  std::uint64_t contour_changes = 0;

  static constexpr S nan() { return std::numeric_limits<S>::quiet_NaN(); }

  /// Every relaxation of the probe converged (a probe that hit a cap is flagged in outputs, not dropped).
  bool converged() const {
    return loaded_relaxation.converged && (kind == probe_kind::calvetti || unloaded_relaxation.converged);
  }
};

/// The probe as the envelope analysis reads it (analysis/elastic_response.hpp, plastic_response.hpp): Bardet's
/// dε, dε^p and dε^e = dε − dε^p.
template <class S>
analysis::probe_response<S> response_of(probe_result<S> const& bardet) {
  analysis::probe_response<S> r;
  r.theta_degrees = bardet.theta;
  r.magnitude = bardet.dsigma.magnitude();
  r.dp = bardet.dsigma.dp;
  r.dq = bardet.dsigma.dq;
  r.total = bardet.total;
  r.plastic = bardet.plastic;
  r.elastic = bardet.elastic;
  return r;
}

/// Calvetti's reading of the same direction: dε from the Bardet probe, dε^e := dε^ns from the no-slip probe and
/// dε^p = dε − dε^ns (docs/model.md §1.10).
template <class S>
analysis::probe_response<S> response_of(probe_result<S> const& bardet, probe_result<S> const& calvetti) {
  analysis::probe_response<S> r = response_of(bardet);
  r.elastic = calvetti.elastic;
  r.plastic = {bardet.total.de - calvetti.elastic.de, bardet.total.dgamma - calvetti.elastic.dgamma,
               bardet.total.d12 - calvetti.elastic.d12};
  return r;
}

}  // namespace polygrain::protocol
