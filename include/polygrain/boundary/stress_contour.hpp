// SPDX-License-Identifier: MIT
// stress_contour<S>: the paper's stress-controlled boundary (Eq. fbound, docs/model.md §1.5): every segment of the
// sample's external contour, traversed counter-clockwise, carries f^b = −σ1·Δx2 x̂1 + σ3·Δx1 x̂2 at its
// midpoint, plus the boundary damping −m γb v; the contour is the outer boundary of the union of the polygons.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <utility>
#include <vector>

#include "polygrain/boundary/external_contour.hpp"
#include "polygrain/boundary/stress_contour_options.hpp"
#include "polygrain/boundary/stress_resolution.hpp"
#include "polygrain/contact/contact_law.hpp"
#include "polygrain/contact/contact_table.hpp"
#include "polygrain/core/error.hpp"
#include "polygrain/core/vec2.hpp"
#include "polygrain/detail/format.hpp"

namespace polygrain::boundary {

namespace detail {
// The normal stiffness of a contact law, when it exposes one: its rates() (the documented member,
// docs/concepts/contact_law.md), else a kn() of its own or of its first part (laws written before rates()
// existed); 0 otherwise.
template <class L, class = void>
struct has_kn : std::false_type {};
template <class L>
struct has_kn<L, std::void_t<decltype(std::declval<L const&>().kn())>> : std::true_type {};
template <class L, class = void>
struct has_part0_kn : std::false_type {};
template <class L>
struct has_part0_kn<L, std::void_t<decltype(std::declval<L const&>().template part<0>().kn())>> : std::true_type {};
template <class S, class L>
S normal_stiffness_of(L const& law) {
  if constexpr (contact::has_rates_v<L>) return S(law.rates().kn);
  else if constexpr (has_kn<L>::value) return S(law.kn());
  else if constexpr (has_part0_kn<L>::value) return S(law.template part<0>().kn());
  else return S(0);
}
}  // namespace detail

/// The forces the boundary applied in the last step, as the measurements of §1.8 need them: the pressure force
/// of every segment at its midpoint, the damping forces at their points of application, the segment vectors
/// (CCW) with their owners, and the area inside the contour. boundary_stress(points, forces, area) of
/// analysis/boundary_stress.hpp turns it into σ; at rest (damping forces → 0) that is diag(σ1, σ3).
template <class S>
struct boundary_load {
  std::vector<vec2<S>> points;           ///< application points: segment midpoints, then damping points
  std::vector<vec2<S>> forces;           ///< the force at each point (pressure forces first, as segments)
  std::vector<vec2<S>> segment_vectors;  ///< end − start of each contour segment, CCW
  std::vector<std::size_t> owners;       ///< the polygon owning each segment
  S area{};                              ///< area enclosed by the segments at their current positions
};

/// Boundary driver (docs/concepts/boundary_driver.md) implementing add_forces(sim). σ1 (along x̂1) and σ3
/// (along x̂2) are compression positive and set between steps by a stress path (protocol/stress_path.hpp).
///
/// The contour is recomputed from the current geometry (compute_external_contour with the broad phase's
/// candidate pairs, so that the touching shared edges of a zero-void packing count as hidden) at the first
/// step, every refresh_interval steps, whenever the contact set of a contour polygon changes, and after
/// invalidate(). Between recomputations every segment moves with its owner: it is stored as the parameter
/// interval [t0, t1] along its owner's edge, so the load follows rigid motions exactly and the loop stays
/// closed up to the relative motion of neighbours over at most refresh_interval steps.
template <class S = double>
class stress_contour {
 public:
  using scalar_type = S;
  using point_type = vec2<S>;

  /// One change of the contour's topology (the set of owner-edge pairs), for the log.
  struct topology_event {
    std::uint64_t step{};          ///< sim.step_count() of the step being computed
    S time{};                      ///< sim.time() at its start
    std::size_t segments{};        ///< segments of the new contour
    std::size_t loops{};           ///< closed loops found (1 + pores + islands)
  };

  explicit stress_contour(stress_contour_options<S> options = {}) : m_options(options) {
    if (!(options.gamma_b >= 0) || !std::isfinite(options.gamma_b))
      throw invalid_argument(
          polygrain::detail::concat("stress_contour: gamma_b must be finite and >= 0, got ", options.gamma_b));
    if (options.refresh_interval == 0)
      throw invalid_argument("stress_contour: refresh_interval must be >= 1 step (docs/model.md §1.5: at most 10)");
    if (!(options.kn >= 0) || !std::isfinite(options.kn) || !(options.design_stress >= 0) ||
        !std::isfinite(options.design_stress) || !(options.max_stress_error > 0))
      throw invalid_argument(polygrain::detail::concat(
          "stress_contour: expected finite kn >= 0, finite design_stress >= 0 and max_stress_error > 0, got kn = ",
          options.kn, ", design_stress = ", options.design_stress, ", max_stress_error = ", options.max_stress_error));
  }

  /// The principal stresses applied from the next step on, Pa (force per unit length in 2D), compression
  /// positive. Negative values pull the contour outward (tension); the sample then has nothing holding it.
  void set_stress(S sigma1, S sigma3) {
    if (!std::isfinite(sigma1) || !std::isfinite(sigma3))
      throw invalid_argument(polygrain::detail::concat("stress_contour::set_stress: expected finite stresses, got "
                                                       "sigma1 = ", sigma1, ", sigma3 = ", sigma3));
    m_sigma1 = sigma1;
    m_sigma3 = sigma3;
  }
  S sigma1() const noexcept { return m_sigma1; }
  S sigma3() const noexcept { return m_sigma3; }

  stress_contour_options<S> const& options() const noexcept { return m_options; }
  /// Changing γb mid-run (e.g. a stronger damping for relaxation) is allowed.
  void set_gamma_b(S gamma_b) {
    if (!(gamma_b >= 0) || !std::isfinite(gamma_b))
      throw invalid_argument(
          polygrain::detail::concat("stress_contour::set_gamma_b: expected finite and >= 0, got ", gamma_b));
    m_options.gamma_b = gamma_b;
  }

  /// Forces a recomputation of the contour in the next step. A probe calls it on its clone so that its result
  /// depends only on the state (positions, velocities, histories), not on when the reference last refreshed.
  void invalidate() noexcept { m_valid = false; }

  /// The contour as last computed (world coordinates of that step; the applied segments have moved since).
  external_contour<S> const& contour() const noexcept { return m_contour; }
  /// The load of the last step.
  boundary_load<S> const& load() const noexcept { return m_load; }
  /// per_body[i] = polygon i owns a segment of the current contour.
  std::vector<bool> const& on_contour() const noexcept { return m_on_contour; }
  std::size_t recomputations() const noexcept { return m_recomputations; }
  /// Recomputations whose area jumped by more than options().max_area_jump and were not applied.
  std::size_t rejected_recomputations() const noexcept { return m_rejected; }
  /// Rejected recomputations that came back the same options().confirmations times in a row and were applied.
  std::size_t confirmed_jumps() const noexcept { return m_confirmed; }
  std::size_t topology_changes() const noexcept { return m_contour.topology_changes; }

  /// The numerical resolution, known after the first step: kn (options().kn or the law's; 0 if neither), the mean
  /// polygon size ℓ and the largest |coordinate| X of the last recomputation ...
  S kn() const noexcept { return m_kn; }
  S length_scale() const noexcept { return m_contour.length_scale; }
  S coordinate_magnitude() const noexcept { return m_contour.coordinate_magnitude; }
  /// ... and the relative error to expect of the stress held now, stress_error_bound(p/kn, ℓ, X) with
  /// p = (|σ1| + |σ3|)/2 (boundary/stress_resolution.hpp): +∞ at zero stress, NaN before the first step or when
  /// kn is unknown.
  S stress_error() const noexcept {
    if (!(m_kn > 0) || !(m_contour.length_scale > 0)) return std::numeric_limits<S>::quiet_NaN();
    return stress_error_bound(S((std::abs(m_sigma1) + std::abs(m_sigma3)) / 2 / m_kn), m_contour.length_scale,
                              m_contour.coordinate_magnitude);
  }
  std::vector<topology_event> const& topology_log() const noexcept { return m_log; }

  /// The engine's hook: recompute the contour if due, then add the pressure and damping forces and torques.
  template <class Sim>
  void add_forces(Sim& sim) {
    if (!m_valid || ++m_steps_since >= m_options.refresh_interval ||
        (m_options.refresh_on_contact_change && contact_signature(sim) != m_signature))
      recompute(sim);
    apply(sim);
  }

 private:
  struct piece {
    std::size_t owner, edge;
    S t0, t1;  // the segment is a + t·(b − a), t ∈ [t0, t1], on the owner's edge a → b
  };

  // FNV-1a over the sorted keys of the contacts that touch a contour polygon: changes when one of them gains or
  // loses a contact.
  template <class Sim>
  std::uint64_t contact_signature(Sim const& sim) const {
    std::uint64_t h = 1469598103934665603ull;
    for (auto const& c : sim.contacts()) {
      std::uint32_t const i = contact::first_of(c.key), j = contact::second_of(c.key);
      if (!m_on_contour[i] && !m_on_contour[j]) continue;
      for (int b = 0; b < 8; ++b) {
        h ^= (c.key >> (8 * b)) & 0xffu;
        h *= 1099511628211ull;
      }
    }
    return h;
  }

  template <class Sim>
  void recompute(Sim const& sim) {
    std::size_t const n = sim.size();
    m_pairs.clear();
    for (auto const key : sim.candidate_pairs()) m_pairs.emplace_back(contact::first_of(key), contact::second_of(key));
    external_contour<S> const* previous = m_recomputations > 0 ? &m_contour : nullptr;
    auto vertices = [&](std::size_t i) { return sim.world_vertices(i); };
    // After the first computation only the previous owners and their neighbours can own contour segments: the
    // contour moves by far less than a polygon between two recomputations. invalidate() forces a full pass.
    bool const local = m_valid && m_on_contour.size() == n;
    if (local) {
      m_exposable = m_on_contour;
      for (auto const& [i, j] : m_pairs)
        if (m_on_contour[i] || m_on_contour[j]) m_exposable[i] = m_exposable[j] = true;
    }
    external_contour<S> next = compute_external_contour<S>(vertices, n, m_pairs, previous, local ? &m_exposable : nullptr);
    if (m_recomputations == 0) check_resolution(sim, next);
    // A recomputation that changes the enclosed area by more than max_area_jump since the last step is a contour
    // that lost its way (a chain closed through a sliver pore instead of around the sample), not a deformation:
    // keep applying the previous segments (they move with their owners) and try again in the next step. A lost
    // way is transient; a result that comes back the same `confirmations` times in a row is a lasting change of the
    // union (a corner polygon that came loose, now an island, or touched again) and is applied. Without that, a
    // quiescent sample with one loose polygon was reported as "cracked or fallen apart" (docs/protocol.md).
    if (local && m_load.area > 0 && std::abs(next.area - m_load.area) > m_options.max_area_jump * m_load.area) {
      ++m_rejected;
      ++m_consecutive_rejections;
      auto key = detail::contour_key(next);
      bool const same = m_candidate_repeats > 0 && key == m_candidate_key &&
                        std::abs(next.area - m_candidate_area) <= S(0.01) * m_options.max_area_jump * m_load.area;
      m_candidate_repeats = same ? m_candidate_repeats + 1 : 1;
      m_candidate_key = std::move(key);
      m_candidate_area = next.area;
      if (m_options.confirmations == 0 || m_candidate_repeats < m_options.confirmations) {
        if (m_consecutive_rejections > m_options.max_rejections)
          throw numerical_error(polygrain::detail::concat(
              "stress_contour: ", m_consecutive_rejections, " consecutive recomputations of the external contour up "
              "to step ", sim.step_count() + 1, " (t = ", sim.time(), ") enclose ", next.area, " instead of ~",
              m_load.area, " (", next.loop_count, " loops, ", next.open_chains, " open chains) and did not settle on "
              "one contour; the sample has cracked or fallen apart"));
        m_steps_since = m_options.refresh_interval;  // retry in the next step
        return;
      }
      ++m_confirmed;  // the same contour `confirmations` times: applied below
    }
    m_consecutive_rejections = 0;
    m_candidate_repeats = 0;
    if (!(next.area >= m_options.min_area_fraction * polygon_area(sim)))
      throw numerical_error(polygrain::detail::concat(
          "stress_contour: the external contour at step ", sim.step_count() + 1, " (t = ", sim.time(),
          ") encloses ", next.area, ", less than ", m_options.min_area_fraction, " of the polygons' area ",
          polygon_area(sim), ": the sample has fallen apart (time step beyond stability, or tension on the contour)"));
    if (next.topology_changed && m_log.size() < m_options.max_logged_changes)
      m_log.push_back({sim.step_count(), sim.time(), next.size(), next.loop_count});
    m_contour = std::move(next);
    m_pieces.clear();
    m_on_contour.assign(n, false);
    for (auto const& s : m_contour.segments) {
      auto const w = sim.world_vertices(s.owner);
      point_type const a = w[s.edge], b = w[(s.edge + 1) % w.size()];
      point_type const u = b - a;
      S const uu = u.squaredNorm();
      m_pieces.push_back({s.owner, s.edge, (s.from - a).dot(u) / uu, (s.to - a).dot(u) / uu});
      m_on_contour[s.owner] = true;
    }
    ++m_recomputations;
    m_steps_since = 0;
    m_valid = true;
    m_signature = contact_signature(sim);
  }

  // At the first computation: kn from the options or the law, and the design stress refused if S cannot resolve it.
  template <class Sim>
  void check_resolution(Sim const& sim, external_contour<S> const& first) {
    m_kn = m_options.kn > 0 ? m_options.kn : detail::normal_stiffness_of<S>(sim.law());
    if (!(m_options.design_stress > 0)) return;
    if (!(m_kn > 0))
      throw invalid_argument("stress_contour: design_stress is set but kn is unknown (the law exposes none): set "
                             "stress_contour_options::kn for the resolution check");
    require_resolved_stress<S>("stress_contour", m_options.design_stress, m_kn, first.length_scale,
                               first.coordinate_magnitude, m_options.max_stress_error);
  }

  template <class Sim>
  void apply(Sim& sim) {
    auto& bodies = sim.bodies();
    m_load.points.clear();
    m_load.forces.clear();
    m_load.segment_vectors.clear();
    m_load.owners.clear();
    S area2 = 0;
    point_type ref = point_type::Zero();
    S const gamma = m_options.gamma_b;
    bool const per_segment = m_options.damping == boundary_damping::per_segment;
    for (std::size_t k = 0; k < m_pieces.size(); ++k) {
      auto const& pc = m_pieces[k];
      auto const w = sim.world_vertices(pc.owner);
      point_type const a = w[pc.edge], u = w[(pc.edge + 1) % w.size()] - a;
      point_type const from = a + pc.t0 * u, to = a + pc.t1 * u;
      point_type const d = to - from, mid = (from + to) / 2;
      if (k == 0) ref = from;
      area2 += cross(point_type(from - ref), point_type(to - ref));
      point_type const f(-m_sigma1 * d.y(), m_sigma3 * d.x());
      bodies.f[pc.owner] += f;
      bodies.tau[pc.owner] += cross(point_type(mid - bodies.x[pc.owner]), f);
      m_load.points.push_back(mid);
      m_load.forces.push_back(f);
      m_load.segment_vectors.push_back(d);
      m_load.owners.push_back(pc.owner);
    }
    m_load.area = area2 / 2;
    if (gamma == 0) return;
    std::size_t previous_owner = std::size_t(-1);
    for (std::size_t k = 0; k < m_pieces.size(); ++k) {
      std::size_t const i = m_pieces[k].owner;
      point_type const fd = -bodies.mass[i] * gamma * bodies.v[i];
      if (per_segment) {
        point_type const mid = m_load.points[k];
        bodies.f[i] += fd;
        bodies.tau[i] += cross(point_type(mid - bodies.x[i]), fd);
        m_load.points.push_back(mid);
        m_load.forces.push_back(fd);
      } else if (i != previous_owner && !already_damped(i)) {
        // Once per polygon: consecutive pieces of one owner are skipped cheaply, the rest via the mark below.
        bodies.f[i] += fd;
        m_load.points.push_back(bodies.x[i]);
        m_load.forces.push_back(fd);
      }
      previous_owner = i;
    }
    for (auto const i : m_marked) m_mark[i] = false;
    m_marked.clear();
  }

  template <class Sim>
  S polygon_area(Sim const& sim) {
    if (m_polygon_area < 0) {
      m_polygon_area = 0;
      for (std::size_t i = 0; i < sim.size(); ++i) m_polygon_area += sim.shape_of(i).area();
    }
    return m_polygon_area;
  }

  // Marks polygon i as damped in this step; true if it already was.
  bool already_damped(std::size_t i) {
    if (m_mark.size() < m_on_contour.size()) m_mark.assign(m_on_contour.size(), false);
    if (m_mark[i]) return true;
    m_mark[i] = true;
    m_marked.push_back(i);
    return false;
  }

  stress_contour_options<S> m_options;
  S m_sigma1 = 0, m_sigma3 = 0;
  external_contour<S> m_contour;
  std::vector<piece> m_pieces;
  std::vector<bool> m_on_contour;
  std::vector<std::pair<std::size_t, std::size_t>> m_pairs;  // scratch
  std::vector<bool> m_exposable;                             // scratch of the local recomputation
  std::vector<bool> m_mark;                                  // scratch of the per-polygon damping
  std::vector<std::size_t> m_marked;                         // scratch
  boundary_load<S> m_load;
  std::vector<topology_event> m_log;
  S m_polygon_area = -1;  // Σ of the shapes' areas, computed once
  S m_kn = 0;             // the resolution check's stiffness (0: unknown)
  std::vector<std::pair<std::size_t, std::size_t>> m_candidate_key;  // the last rejected recomputation's topology
  S m_candidate_area = 0;                                            // ... and area
  std::size_t m_candidate_repeats = 0, m_confirmed = 0;
  std::uint64_t m_signature = 0;
  std::size_t m_steps_since = 0, m_recomputations = 0, m_rejected = 0, m_consecutive_rejections = 0;
  bool m_valid = false;
};

}  // namespace polygrain::boundary
