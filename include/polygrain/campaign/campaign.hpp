// SPDX-License-Identifier: MIT
// campaign<Sim>: a probe campaign as a library type (docs/campaigns.md): the stress states to prepare and, for each,
// the load–unload probes to run, as a list of tasks that are pure functions of their inputs. A preparation maps
// (a fresh laboratory, p, q, parameters) to a checkpoint; a probe maps (that checkpoint, θ, |dσ|, parameters) to a
// probe_result. Executors (run_campaign on threads, run_campaign_mpi, task slices) schedule the tasks; results go
// to a campaign_store, one file per task, so any executor and any interruption give the same bits.
#pragma once

#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "polygrain/campaign/campaign_state.hpp"
#include "polygrain/campaign/campaign_task.hpp"
#include "polygrain/campaign/prepared_state.hpp"
#include "polygrain/campaign/probe_outcome.hpp"
#include "polygrain/core/error.hpp"
#include "polygrain/detail/fnv1a.hpp"
#include "polygrain/io/progress_meter.hpp"
#include "polygrain/protocol/prepare_state.hpp"
#include "polygrain/protocol/probe.hpp"
#include "polygrain/protocol/protocol_parameters.hpp"

namespace polygrain::campaign {

/// Sim: a laboratory whose boundary is a stress contour (protocol::lab_simulation, or a user's with another law or
/// integrator). NoSlip: Calvetti's μ = ∞ for its law (protocol::paper_no_slip for the paper's).
template <class Sim, class NoSlip = protocol::paper_no_slip>
class campaign {
 public:
  using simulation_type = Sim;
  using scalar_type = typename Sim::scalar_type;
  using state_type = campaign_state<scalar_type>;
  /// A fresh laboratory at zero load: the same sample and law every call (the tasks' determinism rests on it).
  using factory_type = std::function<Sim()>;
  /// Writes files about a prepared laboratory into `folder` (contacts, positions, ...: what the analysis needs
  /// besides the probes); they are kept in the state's folder of the store. Must depend on its arguments only.
  using recorder_type = std::function<void(state_type const&, Sim const&, protocol::preparation_report<scalar_type> const&,
                                           std::filesystem::path const&)>;

  /// identity: whatever determines the results and is not in the states (the sample and its seed, the law, the
  /// scalar type, ...): it enters every task's fingerprint, so a store never mixes results of two campaigns.
  campaign(std::string identity, std::vector<state_type> states, protocol::protocol_parameters<scalar_type> parameters,
           factory_type make_lab, recorder_type record = {}, NoSlip no_slip = {})
      : m_identity(std::move(identity)), m_states(std::move(states)), m_parameters(std::move(parameters)),
        m_make_lab(std::move(make_lab)), m_record(std::move(record)), m_no_slip(std::move(no_slip)) {
    if (m_identity.empty()) throw invalid_argument("campaign: the identity is empty (name the sample, law and seed)");
    if (!m_make_lab) throw invalid_argument("campaign: no laboratory factory");
    m_parameters.validate();
    std::set<std::string> labels;
    for (auto const& s : m_states) {
      s.validate();
      if (!labels.insert(s.label).second) throw invalid_argument("campaign: the state label '" + s.label + "' is used twice");
    }
    for (std::size_t k = 0; k < m_states.size(); ++k)
      m_tasks.push_back({campaign_task::kind::preparation, m_tasks.size(), k, 0});
    for (std::size_t k = 0; k < m_states.size(); ++k)
      for (std::size_t d = 0; d < m_states[k].directions.size(); ++d)
        m_tasks.push_back({campaign_task::kind::probe, m_tasks.size(), k, d});
  }

  std::string const& identity() const noexcept { return m_identity; }
  std::vector<state_type> const& states() const noexcept { return m_states; }
  protocol::protocol_parameters<scalar_type> const& parameters() const noexcept { return m_parameters; }
  /// Every task: the preparations (in state order), then the probes (by state, then direction).
  std::vector<campaign_task> const& tasks() const noexcept { return m_tasks; }
  campaign_task const& preparation_of(std::size_t state) const { return m_tasks.at(state); }

  /// "prepare <label>" or "probe <label> <direction index>": the name of a task in logs and records.
  std::string task_id(campaign_task const& t) const {
    auto const& s = m_states.at(t.state);
    return t.is_probe() ? "probe " + s.label + " " + std::to_string(t.direction) : "prepare " + s.label;
  }
  /// Where the task's record lives in the store, relative to its root.
  std::string record_path(campaign_task const& t) const {
    auto const& s = m_states.at(t.state);
    if (!t.is_probe()) return s.label + "/preparation.record";
    char name[32];
    std::snprintf(name, sizeof name, "probe-%03zu.record", t.direction);
    return s.label + "/" + name;
  }
  /// 16 hex digits over everything the task's result depends on: the identity, the parameters, the state and, for
  /// a probe, its direction, magnitude and kind.
  std::string fingerprint(campaign_task const& t) const {
    auto const& s = m_states.at(t.state);
    auto const& p = m_parameters;
    polygrain::detail::fnv1a h;
    h.text(m_identity);
    for (scalar_type x : {p.material.kn, p.material.zeta, p.material.mu, p.material.alpha1, p.material.alpha2,
                          p.material.rho, p.material.ell, p.material.min_length_fraction, p.dt, p.alpha4, p.gamma_b,
                          p.stage_fraction, p.relaxation.min_time, p.relaxation.window, p.relaxation.strain_drift,
                          p.relaxation.unbalanced_force, p.relaxation.kinetic_energy, p.relaxation.max_time,
                          p.relaxation.max_stress_error})
      h.add(x);
    h.add(int(p.material.friction));
    // Added after stores existed: it enters only when set, so the fingerprints of the default law are unchanged.
    if (p.material.bound_total_force) h.text("bound_total_force");
    h.add(int(p.damping));
    h.add(int(p.shape));
    h.add(p.relax_last_stage_only);
    h.text(s.label);
    for (scalar_type x : {s.p, s.q}) h.add(x);
    if (t.is_probe()) {
      for (scalar_type x : {s.reference.sigma1, s.reference.sigma3, s.directions.at(t.direction), s.magnitude}) h.add(x);
      h.add(int(s.probe));
    }
    char buf[20];
    std::snprintf(buf, sizeof buf, "%016" PRIx64, h.h);
    return buf;
  }

  /// The preparation task of `state`: a fresh laboratory loaded to (p, q) by protocol::prepare_state, saved, and
  /// described by the recorder. `progress` counts ramps. A numerical_error on the way gives a prepared_state with its
  /// `failure` and nothing else (its probes are then not applicable); any other exception propagates.
  prepared_state<scalar_type> prepare(std::size_t state, io::progress_meter* progress = nullptr) const {
    auto const& s = m_states.at(state);
    Sim sim = m_make_lab();
    prepared_state<scalar_type> out;
    try {
      out.report = protocol::prepare_state(sim, s.p, s.q, m_parameters, progress);
    } catch (numerical_error const& e) {
      // The sample broke on the way (a blow-up, a state it cannot hold): a result too, recorded and never retried.
      out.report = {};
      out.report.p = s.p;
      out.report.q = s.q;
      out.failure = e.what();
      return out;
    }
    std::ostringstream ck(std::ios::binary);
    sim.save(ck);
    out.checkpoint = ck.str();
    if (m_record) {
      namespace fs = std::filesystem;
      std::random_device rd;
      fs::path const dir = fs::temp_directory_path() / ("polygrain-record-" + std::to_string(rd()) + std::to_string(rd()));
      fs::create_directories(dir);
      try {
        m_record(s, sim, out.report, dir);
        std::vector<fs::path> names;
        for (auto const& e : fs::directory_iterator(dir))
          if (e.is_regular_file()) names.push_back(e.path());
        std::sort(names.begin(), names.end());
        for (auto const& f : names) {
          std::ifstream in(f, std::ios::binary);
          std::ostringstream bytes;
          bytes << in.rdbuf();
          out.files.emplace_back(f.filename().string(), bytes.str());
        }
      } catch (...) {
        fs::remove_all(dir);
        throw;
      }
      fs::remove_all(dir);
    }
    return out;
  }

  /// The laboratory of `state` restored from its checkpoint bytes: the reference every probe of the state copies.
  Sim reference(std::size_t state, std::string const& checkpoint) const {
    Sim sim = m_make_lab();
    std::istringstream in(checkpoint, std::ios::binary);
    sim.load(in, m_states.at(state).label + "/reference.ckpt");
    return sim;
  }

  /// The probe task `t` from the reference laboratory of its state (reference()).
  probe_outcome<scalar_type> probe(campaign_task const& t, Sim const& reference) const {
    if (!t.is_probe()) throw invalid_argument("campaign::probe: '" + task_id(t) + "' is not a probe task");
    auto const& s = m_states.at(t.state);
    scalar_type const theta = s.directions.at(t.direction);
    probe_outcome<scalar_type> out;
    try {
      out.result = s.probe == protocol::probe_kind::bardet
                       ? protocol::bardet_probe(reference, s.reference, theta, s.magnitude, m_parameters)
                       : protocol::calvetti_probe(reference, s.reference, theta, s.magnitude, m_parameters, m_no_slip);
    } catch (numerical_error const& e) {
      auto& r = out.result;
      r = {};
      r.kind = s.probe;
      r.theta = theta;
      r.dsigma = protocol::stress_increment<scalar_type>::from_direction(theta, s.magnitude);
      r.loaded.setConstant(std::numeric_limits<scalar_type>::quiet_NaN());
      r.unloaded.setConstant(std::numeric_limits<scalar_type>::quiet_NaN());
      r.total = r.plastic = r.elastic = analysis::strain_vector<scalar_type>::from_tensor(r.loaded);
      out.failure = e.what();
    }
    return out;
  }

  /// A rough cost in t_s of simulated time, to schedule the longest tasks first (never affects a result): a
  /// preparation is its ramps of α4 t_s plus its relaxations, a probe two ramps plus two relaxations, each
  /// relaxation taken as long as the state's own final one when it is known (`state_report`), else 25 windows.
  double cost(campaign_task const& t, protocol::preparation_report<scalar_type> const* state_report = nullptr) const {
    auto const& s = m_states.at(t.state);
    auto const& p = m_parameters;
    double const relaxation =
        state_report != nullptr ? double(state_report->relaxation.time) : 25 * double(p.relaxation.window);
    if (t.is_probe()) return 2 * double(p.alpha4) + 2 * relaxation;
    double const stages = double(protocol::preparation_stages(s.p, s.q, p));
    return stages * double(p.alpha4) + (p.relax_last_stage_only ? 2 : stages) * relaxation;
  }

 private:
  std::string m_identity;
  std::vector<state_type> m_states;
  protocol::protocol_parameters<scalar_type> m_parameters;
  factory_type m_make_lab;
  recorder_type m_record;
  NoSlip m_no_slip;
  std::vector<campaign_task> m_tasks;
};

}  // namespace polygrain::campaign
