// SPDX-License-Identifier: MIT
// The campaign's results as campaign_records and back, every number exactly: a probe_result (with the reason of a
// failed probe), a preparation_report; and a whole prepared_state as one byte string (the MPI executor's message).
#pragma once

#include <cstdint>
#include <cstdlib>
#include <string>

#include "polygrain/campaign/campaign_record.hpp"
#include "polygrain/campaign/prepared_state.hpp"
#include "polygrain/protocol/prepare_state.hpp"
#include "polygrain/protocol/probe_result.hpp"

namespace polygrain::campaign {

namespace detail {
template <class S>
void put_relaxation(campaign_record& r, std::string const& p, protocol::relaxation_result<S> const& x) {
  r.flag(p + ".converged", x.converged)
      .flag(p + ".hit_cap", x.hit_cap)
      .number(p + ".time", x.time)
      .count(p + ".steps", x.steps)
      .number(p + ".strain_drift", x.strain_drift)
      .number(p + ".unbalanced_force", x.unbalanced_force)
      .number(p + ".kinetic_energy", x.kinetic_energy)
      .number(p + ".resolution", x.resolution)
      .number(p + ".strain_drift_threshold", x.strain_drift_threshold)
      .number(p + ".unbalanced_force_threshold", x.unbalanced_force_threshold)
      .number(p + ".kinetic_energy_threshold", x.kinetic_energy_threshold)
      .flag(p + ".floored", x.floored);
}
template <class S>
protocol::relaxation_result<S> get_relaxation(campaign_record const& r, std::string const& p) {
  protocol::relaxation_result<S> x;
  x.converged = r.flag(p + ".converged");
  x.hit_cap = r.flag(p + ".hit_cap");
  x.time = r.number<S>(p + ".time");
  x.steps = r.count(p + ".steps");
  x.strain_drift = r.number<S>(p + ".strain_drift");
  x.unbalanced_force = r.number<S>(p + ".unbalanced_force");
  x.kinetic_energy = r.number<S>(p + ".kinetic_energy");
  x.resolution = r.number<S>(p + ".resolution");
  x.strain_drift_threshold = r.number<S>(p + ".strain_drift_threshold");
  x.unbalanced_force_threshold = r.number<S>(p + ".unbalanced_force_threshold");
  x.kinetic_energy_threshold = r.number<S>(p + ".kinetic_energy_threshold");
  x.floored = r.flag(p + ".floored");
  return x;
}
template <class S>
void put_strain(campaign_record& r, std::string const& p, analysis::strain_vector<S> const& e) {
  r.number(p + ".de", e.de).number(p + ".dgamma", e.dgamma).number(p + ".d12", e.d12);
}
template <class S>
analysis::strain_vector<S> get_strain(campaign_record const& r, std::string const& p) {
  analysis::strain_vector<S> e;
  e.de = r.number<S>(p + ".de");
  e.dgamma = r.number<S>(p + ".dgamma");
  e.d12 = r.number<S>(p + ".d12");
  return e;
}
}  // namespace detail

/// `failure`: empty for a probe that ran to its end; else why it stopped (its strains are then NaN).
template <class S>
void write_probe_result(campaign_record& r, protocol::probe_result<S> const& x, std::string const& failure = {}) {
  r.text("kind", x.kind == protocol::probe_kind::bardet ? "bardet" : "calvetti")
      .number("theta", x.theta)
      .number("dsigma.dp", x.dsigma.dp)
      .number("dsigma.dq", x.dsigma.dq)
      .number("dsigma.dsigma1", x.dsigma.dsigma1)
      .number("dsigma.dsigma3", x.dsigma.dsigma3);
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) {
      std::string const ij = std::to_string(i + 1) + std::to_string(j + 1);
      r.number("loaded." + ij, x.loaded(i, j)).number("unloaded." + ij, x.unloaded(i, j));
    }
  detail::put_strain(r, "total", x.total);
  detail::put_strain(r, "plastic", x.plastic);
  detail::put_strain(r, "elastic", x.elastic);
  detail::put_relaxation(r, "loaded_relaxation", x.loaded_relaxation);
  detail::put_relaxation(r, "unloaded_relaxation", x.unloaded_relaxation);
  detail::put_strain(r, "interior_total", x.interior_total);
  detail::put_strain(r, "interior_plastic", x.interior_plastic);
  r.count("contour_changes", x.contour_changes);
  r.count("steps", x.steps).text("failure", failure.empty() ? "-" : failure);
}

template <class S>
protocol::probe_result<S> read_probe_result(campaign_record const& r) {
  protocol::probe_result<S> x;
  auto const& kind = r.text("kind");
  if (kind != "bardet" && kind != "calvetti") throw io_error("campaign record '" + r.task() + "': unknown probe kind '" + kind + "'");
  x.kind = kind == "bardet" ? protocol::probe_kind::bardet : protocol::probe_kind::calvetti;
  x.theta = r.number<S>("theta");
  x.dsigma.dp = r.number<S>("dsigma.dp");
  x.dsigma.dq = r.number<S>("dsigma.dq");
  x.dsigma.dsigma1 = r.number<S>("dsigma.dsigma1");
  x.dsigma.dsigma3 = r.number<S>("dsigma.dsigma3");
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) {
      std::string const ij = std::to_string(i + 1) + std::to_string(j + 1);
      x.loaded(i, j) = r.number<S>("loaded." + ij);
      x.unloaded(i, j) = r.number<S>("unloaded." + ij);
    }
  x.total = detail::get_strain<S>(r, "total");
  x.plastic = detail::get_strain<S>(r, "plastic");
  x.elastic = detail::get_strain<S>(r, "elastic");
  x.loaded_relaxation = detail::get_relaxation<S>(r, "loaded_relaxation");
  x.unloaded_relaxation = detail::get_relaxation<S>(r, "unloaded_relaxation");
  x.steps = r.count("steps");
  // Recorded since the interior gauge and the contour's topology count exist; older stores leave them unknown.
  if (r.has("interior_total.de")) {
    x.interior_total = detail::get_strain<S>(r, "interior_total");
    x.interior_plastic = detail::get_strain<S>(r, "interior_plastic");
  }
  x.contour_changes = r.has("contour_changes") ? r.count("contour_changes") : protocol::probe_result<S>::unknown_count;
  return x;
}

template <class S>
void write_preparation_report(campaign_record& r, protocol::preparation_report<S> const& x) {
  r.number("p", x.p).number("q", x.q).count("stages", x.stages).count("steps", x.steps).number("time", x.time);
  detail::put_relaxation(r, "relaxation", x.relaxation);
  r.flag("all_relaxed", x.all_relaxed).count("topology_changes", x.topology_changes);
}

template <class S>
protocol::preparation_report<S> read_preparation_report(campaign_record const& r) {
  protocol::preparation_report<S> x;
  x.p = r.number<S>("p");
  x.q = r.number<S>("q");
  x.stages = std::size_t(r.count("stages"));
  x.steps = r.count("steps");
  x.time = r.number<S>("time");
  x.relaxation = detail::get_relaxation<S>(r, "relaxation");
  x.all_relaxed = r.flag("all_relaxed");
  x.topology_changes = std::size_t(r.count("topology_changes"));
  return x;
}

/// A prepared_state as one byte string (what an MPI worker sends its master): the report as a checksummed record
/// answering `task` of `fingerprint`, then the checkpoint and the recorder's files, each preceded by its length.
template <class S>
std::string pack_prepared_state(prepared_state<S> const& st, std::string const& fingerprint, std::string const& task) {
  campaign_record r(fingerprint, task);
  write_preparation_report(r, st.report);
  r.count("files", st.files.size()).text("failure", st.failure.empty() ? "-" : st.failure);
  std::string out;
  auto chunk = [&](std::string const& b) { out += std::to_string(b.size()) + "\n" + b; };
  chunk(r.str());
  chunk(st.checkpoint);
  for (auto const& f : st.files) {
    chunk(f.first);
    chunk(f.second);
  }
  return out;
}

/// The inverse of pack_prepared_state; io_error naming `name` when the bytes are not a whole packed state of `task`.
template <class S>
prepared_state<S> unpack_prepared_state(std::string const& bytes, std::string const& name, std::string const& fingerprint,
                                        std::string const& task) {
  std::size_t at = 0;
  auto chunk = [&]() {
    auto const nl = bytes.find('\n', at);
    if (nl == std::string::npos || nl == at || nl - at > 19) throw io_error(name + ": not a packed prepared state");
    std::size_t const n = std::strtoull(bytes.substr(at, nl - at).c_str(), nullptr, 10);
    if (n > bytes.size() - nl - 1) throw io_error(name + ": a packed prepared state cut short");
    at = nl + 1 + n;
    return bytes.substr(nl + 1, n);
  };
  auto const r = campaign_record::parse(chunk(), name, fingerprint, task);
  prepared_state<S> st;
  st.report = read_preparation_report<S>(r);
  if (r.text("failure") != "-") st.failure = r.text("failure");
  st.checkpoint = chunk();
  for (std::uint64_t k = 0, n = r.count("files"); k < n; ++k) {
    auto file = chunk();
    st.files.emplace_back(std::move(file), chunk());
  }
  if (at != bytes.size()) throw io_error(name + ": trailing bytes after a packed prepared state");
  return st;
}

}  // namespace polygrain::campaign
