// SPDX-License-Identifier: MIT
// simulation<Law, Integrator, Boundary, BroadPhase, S, Overlap>: one object owning all the state of a DEM run of
// convex polygons: bodies (structure of arrays), shapes, the cached world vertices, the contact table with
// the law's typed history, the integrator's auxiliary state and the policies. Copying it makes an
// independent clone (the load–unload probes of the paper rely on this).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <limits>
#include <istream>
#include <ostream>
#include <string>
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "polygrain/boundary/none.hpp"
#include "polygrain/broadphase/cell_list.hpp"
#include "polygrain/contact/contact_law.hpp"
#include "polygrain/contact/contact_table.hpp"
#include "polygrain/core/body_store.hpp"
#include "polygrain/core/error.hpp"
#include "polygrain/detail/format.hpp"
#include "polygrain/engine/blow_up_guard.hpp"
#include "polygrain/engine/checkpoint.hpp"
#include "polygrain/engine/contact_record.hpp"
#include "polygrain/engine/detail/boundary_hooks.hpp"
#include "polygrain/engine/scene.hpp"
#include "polygrain/engine/simulation_state.hpp"
#include "polygrain/engine/time_step_advisor.hpp"
#include "polygrain/geometry/clip_features.hpp"
#include "polygrain/geometry/convex_clipper.hpp"
#include "polygrain/geometry/polygon.hpp"
#include "polygrain/integrate/integrator.hpp"

namespace polygrain::engine {

/// A contiguous view of one body's world vertices (CCW).
template <class S>
struct vertex_span {
  vec2<S> const* data;
  std::size_t count;
  vec2<S> const* begin() const noexcept { return data; }
  vec2<S> const* end() const noexcept { return data + count; }
  std::size_t size() const noexcept { return count; }
  vec2<S> const& operator[](std::size_t k) const noexcept { return data[k]; }
};

template <class Law, class Integrator, class Boundary = boundary::none,
          class BroadPhase = broadphase::cell_list<typename Law::scalar_type>, class S = typename Law::scalar_type,
          class Overlap = geometry::convex_clipper>
class simulation {
  static_assert(contact::check_contact_law<Law>());
  static_assert(integrate::check_integrator<Integrator>());
  static_assert(std::is_same_v<typename Law::scalar_type, S>, "simulation: the law's scalar_type must be S");

 public:
  using scalar_type = S;
  using law_type = Law;
  using integrator_type = Integrator;
  using boundary_type = Boundary;
  using broadphase_type = BroadPhase;
  using history_type = typename Law::history_type;
  using point_type = vec2<S>;

  simulation(scene<S> sc, Law law, Integrator integrator = {}, Boundary boundary = {}, BroadPhase broad_phase = {},
             Overlap overlap = {})
      : m_shapes(std::move(sc.shapes)),
        m_bodies(std::move(sc.bodies)),
        m_law(std::move(law)),
        m_integrator(std::move(integrator)),
        m_boundary(std::move(boundary)),
        m_broad_phase(std::move(broad_phase)),
        m_overlap(std::move(overlap)) {
    for (std::size_t i = 0; i < m_bodies.size(); ++i)
      if (m_bodies.shape[i] >= m_shapes.size())
        throw invalid_argument(polygrain::detail::concat("simulation: body ", i, " uses shape ", m_bodies.shape[i],
                                                         " but the scene has ", m_shapes.size(), " shapes"));
    m_aux.resize(m_bodies.size());
    m_radius.resize(m_bodies.size());
    m_inverse_radius.resize(m_bodies.size());
    m_offset.resize(m_bodies.size() + 1);
    m_offset[0] = 0;
    for (std::size_t i = 0; i < m_bodies.size(); ++i) {
      auto const& shape = m_shapes[m_bodies.shape[i]];
      m_radius[i] = shape.radius();
      m_inverse_radius[i] = 1 / m_radius[i];
      m_offset[i + 1] = m_offset[i] + std::uint32_t(shape.size());
    }
    m_world.resize(m_offset.back());
    update_world_vertices();
  }

  /// Advances the state by dt (> 0, finite). One force evaluation per step: contact histories are committed
  /// exactly once.
  void step(S dt) {
    check_time_step(dt);
    if (!m_initialized) initialize(dt);
    m_guard.begin_step();
    if (m_guard.enabled()) m_inverse_kt = inverse_kt_of(m_law);
    m_integrator.predict(m_bodies, m_aux, dt);
    if constexpr (detail::has_begin_step<Boundary, simulation>::value) m_boundary.begin_step(*this);
    compute_forces(dt);
    if (m_guard.enabled()) book_power();
    m_integrator.correct(m_bodies, m_aux, dt);
    check_finite();
    if (m_guard.enabled()) check_blow_up(dt);
    ++m_steps;
    m_time += dt;
  }

  /// n steps of dt.
  void run(S dt, std::size_t n) {
    for (std::size_t k = 0; k < n; ++k) step(dt);
  }

  S time() const noexcept { return m_time; }
  std::uint64_t step_count() const noexcept { return m_steps; }
  std::size_t size() const noexcept { return m_bodies.size(); }

  body_store<S> const& bodies() const noexcept { return m_bodies; }
  /// Mutable access for drivers and set-up (prescribing velocities, fixing bodies). Changing positions by hand
  /// between steps is allowed; call invalidate_broad_phase() after teleporting bodies far.
  body_store<S>& bodies() noexcept { return m_bodies; }
  std::vector<geometry::polygon<S>> const& shapes() const noexcept { return m_shapes; }
  geometry::polygon<S> const& shape_of(std::size_t body) const noexcept { return m_shapes[m_bodies.shape[body]]; }

  /// World vertices of a body at the state where the forces of the last step were evaluated.
  vertex_span<S> world_vertices(std::size_t body) const noexcept {
    return {m_world.data() + m_offset[body], std::size_t(m_offset[body + 1] - m_offset[body])};
  }
  std::vector<contact_record<S>> const& contacts() const noexcept { return m_contacts; }
  /// Narrow-phase clips of the steps so far, and how many of them reused the pair's cached features (the warm start of
  /// geometry/clip_features.hpp; 0 with an overlap strategy that takes none). Diagnostics: the results are the same.
  std::uint64_t clip_count() const noexcept { return m_clips; }
  std::uint64_t warm_clip_count() const noexcept { return m_warm_clips; }
  /// The broad phase's candidate pairs of the last force evaluation (sorted canonical keys, bounding circles
  /// overlapping): a superset of the contacts, which also holds pairs that merely touch (the shared edges of a
  /// zero-void packing). Boundary drivers use it to find hidden edges.
  std::vector<contact::pair_key> const& candidate_pairs() const noexcept { return m_candidates; }
  contact::contact_table<history_type> const& contact_table() const noexcept { return m_table; }

  Law const& law() const noexcept { return m_law; }
  /// Changing the law's parameters mid-run is how the Calvetti (μ = ∞) probe of a clone works.
  Law& law() noexcept { return m_law; }
  Integrator const& integrator() const noexcept { return m_integrator; }
  Boundary const& boundary() const noexcept { return m_boundary; }
  Boundary& boundary() noexcept { return m_boundary; }
  BroadPhase const& broad_phase() const noexcept { return m_broad_phase; }
  void invalidate_broad_phase() noexcept {
    if constexpr (has_invalidate<BroadPhase>::value) m_broad_phase.invalidate();
  }

  /// What step() does with a dt above the limit set by set_time_step_limit().
  enum class time_step_check { error, warn };

  /// Makes step() refuse (time_step_check::error: invalid_argument naming both values) or report once on
  /// stderr (warn) any dt above dt_max, typically advise_time_step(rates).dt_critical.
  void set_time_step_limit(S dt_max, time_step_check mode = time_step_check::error) {
    if (!(dt_max > 0))
      throw invalid_argument(polygrain::detail::concat("simulation::set_time_step_limit: expected > 0, got ", dt_max));
    m_dt_limit = dt_max;
    m_dt_mode = mode;
  }
  /// The time-step advisor for this scene and integrator (engine/time_step_advisor.hpp): estimated from the
  /// contacts of the current state, with their real lever arms; when there is none yet, from the bounding
  /// radii and `coordination` contacts per body (conservative). A snapshot: advise again when the packing
  /// changes (compression adds contacts).
  time_step_advice<S> advise_time_step(contact_rates<S> const& rates, S coordination = S(6)) const {
    auto const levers = contact_levers();
    if (levers.empty()) return engine::advise_time_step<Integrator>(m_bodies, m_radius, rates, coordination);
    return engine::advise_time_step<Integrator>(m_bodies, levers, rates);
  }

  /// The blow-up guard (engine/blow_up_guard.hpp, docs/engine.md): on by default; step() throws
  /// numerical_error when a body moves too far in a step, an overlap gets too deep or energy is created.
  /// Set options.enabled = false to switch it off, or raise one threshold to relax it.
  void set_blow_up_guard(blow_up_guard_options<S> const& options) { m_guard.set_options(options); }
  blow_up_guard<S> const& guard() const noexcept { return m_guard; }

  /// Uniform body-force field g (acceleration, m/s²), off by default.
  void set_gravity(point_type const& g) {
    if (!g.allFinite()) throw invalid_argument("simulation::set_gravity: the field must be finite");
    m_gravity = g;
  }

  /// The body-force field set by set_gravity, if any.
  std::optional<point_type> const& gravity() const noexcept { return m_gravity; }

  /// Auxiliary integrator state (for checkpoints).
  std::vector<typename Integrator::per_body_type> const& integrator_state() const noexcept { return m_aux; }

  /// The dynamic state (engine/simulation_state.hpp) by value: what a checkpoint holds. Not the shapes, the
  /// policies or the caches, which restore() rebuilds.
  using state_type = simulation_state<S, history_type, typename Integrator::per_body_type>;
  state_type state() const { return {m_time, m_steps, m_initialized, m_gravity, m_bodies, m_aux, m_table}; }

  /// Replaces the dynamic state by `st`, typically state() of this simulation or of a clone taken earlier. The
  /// next step continues exactly as from the moment st was taken. Throws invalid_argument, with the simulation
  /// unchanged, when st does not fit: another number of bodies, a column or the integrator state of another
  /// length, another shape for a body, a contact naming a body that does not exist.
  void restore(state_type st) {
    check_fits(st);
    m_bodies = std::move(st.bodies);
    m_aux = std::move(st.integrator_state);
    m_table = std::move(st.contacts);
    m_time = st.time;
    m_steps = st.steps;
    m_initialized = st.initialized;
    m_gravity = st.gravity;
    m_contacts.clear();
    m_pair_cache.clear();
    m_guard.restart();
    invalidate_broad_phase();
    update_world_vertices();
  }

  /// The checkpoint of this state on `os` (engine::write_checkpoint; format in docs/engine.md).
  void save(std::ostream& os) const { write_checkpoint(os, *this); }
  /// Restores a checkpoint written by save() (engine::read_checkpoint): io_error naming `name` if it is
  /// truncated, corrupt, foreign, or written by another scalar type, law, integrator or scene.
  void load(std::istream& is, std::string const& name = "checkpoint") { read_checkpoint(is, *this, name); }

 private:
  template <class T, class = void>
  struct has_invalidate : std::false_type {};
  template <class T>
  struct has_invalidate<T, std::void_t<decltype(std::declval<T&>().invalidate())>> : std::true_type {};

  // Does the overlap strategy take a warm start (convex_clipper's operator() with clip_features)?
  template <class O, class = void>
  struct has_warm_start : std::false_type {};
  template <class O>
  struct has_warm_start<O, std::void_t<decltype(std::declval<O const&>()(
                               std::declval<point_type const*>(), std::size_t(), std::declval<point_type const*>(),
                               std::size_t(), std::declval<geometry::clip_features<S>&>(), bool()))>>
      : std::true_type {};
  static constexpr bool warm_start = has_warm_start<Overlap>::value;

  // The warm start of one candidate pair: the clipper's features and the poses they were recorded at.
  struct pair_cache {
    contact::pair_key key{};
    geometry::clip_features<S> features{};
    point_type separation = point_type::Zero();  // x_i − x_j
    S theta_i = 0, theta_j = 0;

    static pair_cache empty(contact::pair_key k) {
      pair_cache c;
      c.key = k;
      return c;
    }
  };

  // Does the law report its rates (the optional law.rates(), docs/concepts/contact_law.md)? Not detected through
  // rates_of, which is generic and static_asserts on a law without them.
  template <class T>
  struct has_rates : std::bool_constant<contact::has_rates_v<T>> {};

  static S inverse_kt_of(Law const& law) {
    if constexpr (has_rates<Law>::value) {
      S const kt = rates_of(law).kt;
      return kt > 0 ? 1 / kt : S(0);
    } else {
      return S(0);
    }
  }

  void check_fits(state_type const& st) const {
    auto const& b = st.bodies;
    std::size_t const n = m_bodies.size();
    auto fail = [](auto const&... what) {
      throw invalid_argument(polygrain::detail::concat("simulation::restore: ", what...));
    };
    if (b.size() != n) fail("the state has ", b.size(), " bodies, this simulation ", n);
    for (std::size_t const len : {b.theta.size(), b.v.size(), b.omega.size(), b.f.size(), b.tau.size(),
                                  b.mass.size(), b.inertia.size(), b.inv_mass.size(), b.inv_inertia.size(),
                                  b.shape.size()})
      if (len != n) fail("a body column of the state has ", len, " entries for ", n, " bodies");
    for (std::size_t i = 0; i < n; ++i)
      if (b.shape[i] != m_bodies.shape[i])
        fail("body ", i, " has shape ", b.shape[i], " in the state, ", m_bodies.shape[i], " here");
    if (st.integrator_state.size() != n)
      fail("the integrator state has ", st.integrator_state.size(), " entries for ", n, " bodies");
    for (auto const key : st.contacts.keys())
      if (contact::second_of(key) >= n)
        fail("a contact names body ", contact::second_of(key), " of ", n);
  }

  void check_time_step(S dt) {
    if (!(dt > 0) || !std::isfinite(dt))
      throw invalid_argument(polygrain::detail::concat("simulation::step: dt must be finite and > 0, got ", dt));
    if (dt > m_dt_limit) {
      auto const message = polygrain::detail::concat("simulation::step: dt = ", dt,
                                                     " exceeds the stability limit ", m_dt_limit,
                                                     " (set_time_step_limit; see advise_time_step)");
      if (m_dt_mode == time_step_check::error) throw invalid_argument(message);
      if (!m_dt_warned) std::fprintf(stderr, "polygrain warning: %s\n", message.c_str());
      m_dt_warned = true;
    }
  }

  // The integrator needs the accelerations of the initial state. Their evaluation must not commit contact
  // history (that happens once per step), so the table is restored afterwards.
  void initialize(S dt) {
    auto const saved = m_table;
    compute_forces(dt);
    m_table = saved;
    m_integrator.initialize(m_bodies, m_aux, dt);
    m_initialized = true;
  }

  // The force stages of a step, in order.
  void compute_forces(S dt) {
    update_world_vertices();
    find_candidate_pairs();
    find_contacts();
    m_table.update(m_keys);
    m_bodies.clear_forces();
    apply_contact_laws(dt);
    apply_body_forces();
    if constexpr (detail::has_add_forces<Boundary, simulation>::value) m_boundary.add_forces(*this);
  }

  void update_world_vertices() {
    for (std::size_t i = 0; i < m_bodies.size(); ++i)
      m_shapes[m_bodies.shape[i]].to_world(m_bodies.x[i], m_bodies.theta[i], m_world.begin() + m_offset[i]);
  }

  void find_candidate_pairs() { m_broad_phase.find_pairs(m_bodies.x, m_radius, m_candidates); }

  // The narrow phase, shared by the step (find_contacts) and the advisor (contact_levers): the overlap of every
  // candidate pair of `world` whose bodies are not both of prescribed motion, with its contact length and the
  // normal n̂ ⟂ C oriented from i to j (docs/model.md §1.3), handed to visit(key, i, j, overlap, length, n̂).
  // With `cache` (the step's own narrow phase; the advisor passes none), a strategy that takes a warm start gets
  // the features of the pair's last clip, matched by key (both lists are sorted), and is told to reuse them while
  // the relative motion since bounds every vertex's displacement below half their slack; the results are the same
  // bit for bit (geometry/clip_features.hpp, docs/geometry.md "Warm start").
  template <class Visit>
  void for_each_overlap(std::vector<point_type> const& world, std::vector<contact::pair_key> const& candidates,
                        Overlap& overlap, Visit&& visit, std::vector<pair_cache>* cache = nullptr) const {
    [[maybe_unused]] std::size_t old = 0;
    // The candidates change only when a pair of bounding circles meets or parts: usually the cache is updated in
    // place, entry by entry; otherwise it is rebuilt by a merge on the keys.
    [[maybe_unused]] bool in_place = false;
    if constexpr (warm_start) {
      if (cache) {
        in_place = cache->size() == candidates.size() &&
                   std::equal(candidates.begin(), candidates.end(), cache->begin(),
                              [](contact::pair_key k, pair_cache const& c) { return k == c.key; });
        if (!in_place) m_next_cache.clear();
      }
    }
    for (std::size_t p = 0; p < candidates.size(); ++p) {
      contact::pair_key const key = candidates[p];
      std::uint32_t const i = contact::first_of(key), j = contact::second_of(key);
      if (m_bodies.inv_mass[i] == 0 && m_bodies.inv_mass[j] == 0 && m_bodies.inv_inertia[i] == 0 &&
          m_bodies.inv_inertia[j] == 0) {
        if constexpr (warm_start)  // an empty entry keeps the cache aligned with the candidates
          if (cache && !in_place) m_next_cache.push_back(pair_cache::empty(key));
        continue;  // two bodies of prescribed motion: nothing to compute
      }
      point_type const* const wi = world.data() + m_offset[i];
      point_type const* const wj = world.data() + m_offset[j];
      std::size_t const ni = std::size_t(m_offset[i + 1] - m_offset[i]), nj = std::size_t(m_offset[j + 1] - m_offset[j]);
      std::optional<geometry::overlap<S>> ov;
      if constexpr (warm_start) {
        if (cache) {
          pair_cache* entry;
          bool reuse = false;
          if (in_place) {
            entry = &(*cache)[p];
            reuse = 2 * motion_bound(*entry, i, j) < entry->features.slack;
          } else {
            while (old < cache->size() && (*cache)[old].key < key) ++old;
            m_next_cache.push_back(pair_cache::empty(key));
            entry = &m_next_cache.back();
            if (old < cache->size() && (*cache)[old].key == key) {
              *entry = (*cache)[old];
              reuse = 2 * motion_bound(*entry, i, j) < entry->features.slack;
            }
          }
          ov = overlap(wi, ni, wj, nj, entry->features, reuse);
          m_clips += 1;
          m_warm_clips += !entry->features.fresh;
          if (entry->features.fresh)  // recorded now: the motion counts from the present poses
            entry->separation = m_bodies.x[i] - m_bodies.x[j], entry->theta_i = m_bodies.theta[i],
            entry->theta_j = m_bodies.theta[j];
        } else {
          ov = overlap(wi, ni, wj, nj);
        }
      } else {
        ov = overlap(wi, ni, wj, nj);
      }
      if (!ov) continue;
      S const length = ov->contact_length();
      point_type n = point_type(ov->contact_line.y(), -ov->contact_line.x()) / length;
      S const side = n.dot(point_type(ov->centroid - m_bodies.x[i]));
      if (side < 0 || (side == 0 && n.dot(point_type(m_bodies.x[j] - m_bodies.x[i])) < 0)) n = -n;
      visit(key, i, j, *ov, length, n);
    }
    if constexpr (warm_start)
      if (cache && !in_place) cache->swap(m_next_cache);
  }

  // An upper bound of how far any vertex of i has moved relative to j's frame, or j's relative to i's, between the
  // poses of `then` and `now`: with d = x_i − x_j, |Δd| + max|Δθ|·max|d| + |Δθ_i − Δθ_j|·max r (a rotation by α moves
  // a point at distance ρ by at most |α|ρ), plus the round-off of the world vertices at both poses. |v| ≤ |v_x| + |v_y|
  // spares the square roots.
  S motion_bound(pair_cache const& then, std::uint32_t i, std::uint32_t j) const {
    auto l1 = [](point_type const& v) { return std::abs(v.x()) + std::abs(v.y()); };
    point_type const separation = m_bodies.x[i] - m_bodies.x[j];
    S const dti = m_bodies.theta[i] - then.theta_i, dtj = m_bodies.theta[j] - then.theta_j;
    S const r = std::max(m_radius[i], m_radius[j]);
    S const reach = std::max(l1(separation), l1(then.separation));
    S const round_off = 8 * std::numeric_limits<S>::epsilon() *
                        (std::max(l1(m_bodies.x[i]), l1(m_bodies.x[j])) + r + reach);
    return l1(point_type(separation - then.separation)) + std::max(std::abs(dti), std::abs(dtj)) * reach +
           std::abs(dti - dtj) * r + round_off;
  }

  void find_contacts() {
    m_keys.clear();
    m_contacts.clear();
    for_each_overlap(m_world, m_candidates, m_overlap,
                     [&](contact::pair_key key, std::uint32_t i, std::uint32_t j, auto const& ov, S length,
                         point_type const& n) {
                       contact_record<S> r;
                       r.key = key;
                       auto& g = r.geometry;
                       g.area = ov.area;
                       g.length = length;
                       g.point = ov.centroid;
                       g.branch_i = ov.centroid - m_bodies.x[i];
                       g.branch_j = ov.centroid - m_bodies.x[j];
                       g.normal = n;
                       g.tangent = perp(n);
                       r.crossings = unsigned(ov.crossing_count());
                       r.line_kind = ov.line_kind;
                       m_keys.push_back(key);
                       m_contacts.push_back(r);
                     },
                     &m_pair_cache);

  }

  // Every contact through the law, and the forces and torques on both bodies: force on i F = −fn n̂ − ft t̂ at
  // x_c, torque ℓ_i × F; on j the opposite force, torque ℓ_j × (−F).
  void apply_contact_laws(S dt) {
    for (std::size_t c = 0; c < m_contacts.size(); ++c) {
      auto& r = m_contacts[c];
      std::uint32_t const i = contact::first_of(r.key), j = contact::second_of(r.key);
      auto const& g = r.geometry;
      point_type const vc = m_bodies.v[i] - m_bodies.v[j] + m_bodies.omega[i] * perp(g.branch_i) -
                            m_bodies.omega[j] * perp(g.branch_j);
      contact::contact_kinematics<S> k;
      k.vn = vc.dot(g.normal);
      k.vt = vc.dot(g.tangent);
      S const inv = m_bodies.inv_mass[i] + m_bodies.inv_mass[j];
      k.m_eff = inv > 0 ? 1 / inv : S(0);
      r.force = m_law(g, k, m_table.history(c), dt);
      if (m_guard.enabled()) {
        // Elastic energy: ½ fn_e·(A/L_c), exact for a normal force linear in the mean depth (the paper's law),
        // plus ft_e²/(2 kt) where the law's kt is known (rates_of); docs/engine.md.
        S const depth = g.length > 0 ? g.area / g.length : S(0);
        S const elastic = S(0.5) * std::max(r.force.fn_elastic, S(0)) * depth +
                          S(0.5) * r.force.ft_elastic * r.force.ft_elastic * m_inverse_kt;
        m_guard.contact(depth * std::max(m_inverse_radius[i], m_inverse_radius[j]), elastic, r.force.fn, r.force.ft,
                        k.vn, k.vt, i, j);
      }
      point_type const F = -r.force.fn * g.normal - r.force.ft * g.tangent;
      m_bodies.f[i] += F;
      m_bodies.tau[i] += cross(g.branch_i, F);
      m_bodies.f[j] -= F;
      m_bodies.tau[j] -= cross(g.branch_j, F);
    }
  }

  void apply_body_forces() {
    if (!m_gravity) return;
    for (std::size_t i = 0; i < m_bodies.size(); ++i) m_bodies.f[i] += m_bodies.mass[i] * *m_gravity;
  }

  // The contacts of the current state for the advisor: the narrow phase on copies of the caches, so that
  // contacts() and the broad phase's state are left as they are.
  std::vector<contact_lever<S>> contact_levers() const {
    std::vector<point_type> world(m_world.size());
    for (std::size_t i = 0; i < m_bodies.size(); ++i)
      m_shapes[m_bodies.shape[i]].to_world(m_bodies.x[i], m_bodies.theta[i], world.begin() + m_offset[i]);
    BroadPhase broad = m_broad_phase;
    std::vector<contact::pair_key> candidates;
    broad.find_pairs(m_bodies.x, m_radius, candidates);
    std::vector<contact_lever<S>> levers;
    Overlap overlap = m_overlap;
    for_each_overlap(world, candidates, overlap,
                     [&](contact::pair_key, std::uint32_t i, std::uint32_t j, auto const& ov, S length,
                         point_type const& n) {
                       if (length > 0) levers.push_back({i, j, n, ov.centroid - m_bodies.x[i], ov.centroid - m_bodies.x[j]});
                     });
    return levers;
  }

  // The power of every force on the free degrees of freedom, at the velocities the forces were evaluated with.
  void book_power() {
    S p = 0;
    for (std::size_t i = 0; i < m_bodies.size(); ++i) {
      if (m_bodies.inv_mass[i] > 0) p += m_bodies.f[i].dot(m_bodies.v[i]);
      if (m_bodies.inv_inertia[i] > 0) p += m_bodies.tau[i] * m_bodies.omega[i];
    }
    m_guard.power(p);
  }

  void check_blow_up(S dt) {
    // Below half the threshold the cheap bound (at most √2 too large) is exact enough: it cannot trip.
    S const step_screen = m_guard.options().max_step_fraction / 2;
    for (std::size_t i = 0; i < m_bodies.size(); ++i) {
      bool const moves = m_bodies.inv_mass[i] > 0, turns = m_bodies.inv_inertia[i] > 0;
      if (!moves && !turns) continue;
      point_type const v = moves ? m_bodies.v[i] : point_type::Zero();
      S const w = turns ? m_bodies.omega[i] : S(0);
      S const kinetic = S(0.5) * (m_bodies.mass[i] * v.squaredNorm() + m_bodies.inertia[i] * w * w);
      // Motion per step over the radius, (|v|/r + |ω|)·dt: bounded first with |v| ≤ |vx| + |vy|, so that the
      // square root is taken only for the rare body near the threshold.
      S const bound = ((std::abs(v.x()) + std::abs(v.y())) * m_inverse_radius[i] + std::abs(w)) * dt;
      S const fraction = bound > step_screen ? (v.norm() * m_inverse_radius[i] + std::abs(w)) * dt : bound;
      m_guard.body(std::uint32_t(i), kinetic, fraction);
    }
    auto const what = m_guard.end_step(dt);
    if (what.empty()) return;
    std::string limit;
    if constexpr (has_rates<Law>::value)
      limit = polygrain::detail::concat("; the advisor's limit is ", advise_time_step(rates_of(m_law)).dt_critical);
    else if (m_dt_limit < std::numeric_limits<S>::infinity())
      limit = polygrain::detail::concat("; the time-step limit set is ", m_dt_limit);
    throw numerical_error(polygrain::detail::concat(
        "simulation::step: blow-up at step ", m_steps + 1, " (t = ", m_time + dt, ", dt = ", dt, limit, "): ", what,
        ". The time step is probably beyond the stability limit (engine::advise_time_step); "
        "set_blow_up_guard() relaxes or switches off the guard"));
  }

  void check_finite() const {
    for (std::size_t i = 0; i < m_bodies.size(); ++i)
      if (!m_bodies.x[i].allFinite() || !std::isfinite(m_bodies.theta[i]))
        throw numerical_error(polygrain::detail::concat(
            "simulation::step: body ", i, " reached a non-finite state at step ", m_steps + 1, " (t = ", m_time,
            "); the time step is probably beyond the stability limit: see engine::advise_time_step"));
  }

  std::vector<geometry::polygon<S>> m_shapes;
  body_store<S> m_bodies;
  Law m_law;
  Integrator m_integrator;
  Boundary m_boundary;
  BroadPhase m_broad_phase;
  Overlap m_overlap;
  blow_up_guard<S> m_guard;
  S m_inverse_kt = 0;  // 1/kt of the law for the guard's elastic energy, read each step (law() may change it)

  std::vector<typename Integrator::per_body_type> m_aux;
  std::vector<S> m_radius, m_inverse_radius;
  std::vector<std::uint32_t> m_offset;  // CSR: body i owns m_world[m_offset[i] .. m_offset[i+1])
  std::vector<point_type> m_world;
  std::vector<contact::pair_key> m_candidates, m_keys;
  std::vector<contact_record<S>> m_contacts;
  contact::contact_table<history_type> m_table;
  std::vector<pair_cache> m_pair_cache;          // the narrow phase's warm start, by candidate key (sorted)
  mutable std::vector<pair_cache> m_next_cache;  // scratch: the cache being built by this step
  mutable std::uint64_t m_clips = 0, m_warm_clips = 0;
  std::optional<point_type> m_gravity;
  S m_dt_limit = std::numeric_limits<S>::infinity();
  time_step_check m_dt_mode = time_step_check::error;
  bool m_dt_warned = false;
  S m_time = 0;
  std::uint64_t m_steps = 0;
  bool m_initialized = false;
};

}  // namespace polygrain::engine

namespace polygrain {
using engine::simulation;
}
