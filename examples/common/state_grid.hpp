// SPDX-License-Identifier: MIT
// The shared run of Figs. 4–14: every stress state of the preset's grid prepared once, its contacts recorded and
// (for the probed states) Bardet probes in every direction. It is a polygrain::campaign (docs/campaigns.md) whose
// store is out/campaign-<fidelity>-seed<N>: each figure example reuses what an earlier one (or campaign_runner, on
// threads, MPI or batch slices) computed, and an interrupted run resumes losing only the tasks in flight. Results
// never depend on the executor, the number of threads or the slicing.
#pragma once

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "common/example_cli.hpp"
#include "common/lab_presets.hpp"
#include "polygrain/analysis/boundary_stress.hpp"
#include "polygrain/campaign/campaign.hpp"
#include "polygrain/campaign/campaign_results.hpp"
#include "polygrain/campaign/campaign_store.hpp"
#include "polygrain/campaign/run_campaign.hpp"
#include "polygrain/core/error.hpp"
#include "polygrain/engine/contact_record.hpp"
#include "polygrain/io/csv_writer.hpp"
#include "polygrain/io/json_writer.hpp"
#include "polygrain/protocol/lab_simulation.hpp"
#include "polygrain/protocol/prepare_state.hpp"
#include "polygrain/protocol/probe.hpp"
#include "polygrain/protocol/probe_set.hpp"

namespace examples {

/// One stress state of the grid.
struct grid_point {
  double p = 0, q_over_p = 0;
  bool probed = true;  ///< probes in every direction (Figs. 6–11, 14), or only the contacts (Fig. 12's extra states)
  std::string name() const {
    char b[64];
    std::snprintf(b, sizeof b, "p%.0f_qp%.2f", p / 1e3, q_over_p);
    return b;
  }
};

/// What the figures need of a state.
struct grid_state {
  grid_point point;
  bool relaxed = false;      ///< the final relaxation of the preparation converged: an equilibrium
  bool all_relaxed = false;  ///< ... and so did the intermediate ones (after the isotropic phase)
  double preparation_time_ts = 0;
  std::size_t topology_changes = 0;
  double sigma11 = 0, sigma22 = 0, sigma12 = 0;  ///< boundary stress of the reference, Pa
  std::vector<polygrain::engine::contact_record<double>> contacts;
  std::vector<bool> on_contour;  ///< per polygon: owns a segment of the external contour
  std::vector<double> x, y;      ///< polygon centroids (Fig. 4)
  std::vector<polygrain::protocol::probe_result<double>> probes;  ///< Bardet, in direction order
  /// Non-empty when the preparation stopped with a numerical_error (the sample broke, or its contour could not be
  /// traced): then there is no state at all (no bodies, contacts or probes; the stress is NaN) and relaxed is false,
  /// so that every figure treats it as a state not reached, with this reason.
  std::string failure;
};

/// The states every figure of the preset draws on: p = preset.pressure at each q/p of the grid (probed); the other
/// pressures of Fig. 14 (probed, coarser grid except at full and paper fidelity); q/p = 0.35 and 0.65 for Fig. 12 (contacts
/// only; 0.1 is in the grid).
inline std::vector<grid_point> grid_points(lab_preset const& preset) {
  std::vector<grid_point> g;
  for (double qp : preset.q_over_p) g.push_back({preset.pressure, qp, true});
  bool const paper_grid = preset.fidelity == "paper" || preset.fidelity == "full";
  std::vector<double> other = paper_grid                   ? preset.q_over_p
                              : preset.fidelity == "smoke" ? std::vector<double>{0.0}
                                                           : std::vector<double>{0.0, 0.2, 0.4, 0.6};
  for (double p : {preset.pressure / 2, preset.pressure * 2})
    for (double qp : other) g.push_back({p, qp, true});
  for (double qp : {0.35, 0.65}) g.push_back({preset.pressure, qp, false});
  return g;
}

namespace detail {

inline std::vector<std::vector<double>> read_numbers(std::filesystem::path const& file) {
  std::ifstream in(file);
  if (!in) throw polygrain::io_error("state grid: cannot read '" + file.string() + "'");
  std::vector<std::vector<double>> rows;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<double> row;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) row.push_back(std::strtod(cell.c_str(), nullptr));
    rows.push_back(std::move(row));
  }
  return rows;
}

/// The campaign's recorder: what the figures need of a prepared state besides its probes (state.csv: the boundary
/// stress; bodies.csv: centroids and contour flags; contacts.csv: every contact's geometry and force).
template <class Sim>
void record_state(polygrain::campaign::campaign_state<double> const& st, Sim const& sim,
                  polygrain::protocol::preparation_report<double> const& rep, std::filesystem::path const& dir) {
  auto const& load = sim.boundary().load();
  auto const sigma = polygrain::analysis::boundary_stress(load.points, load.forces, load.area);
  {
    polygrain::io::csv_writer s((dir / "state.csv").string(),
                                {"p", "q_over_p", "relaxed", "preparation_time_ts", "topology_changes", "sigma11",
                                 "sigma22", "sigma12", "all_relaxed"});
    s.row(st.p, st.q / st.p, int(rep.relaxation.converged), rep.time, rep.topology_changes, sigma(0, 0), sigma(1, 1),
          sigma(0, 1), int(rep.all_relaxed));
    polygrain::io::csv_writer b((dir / "bodies.csv").string(), {"i", "x", "y", "on_contour"});
    for (std::size_t i = 0; i < sim.size(); ++i)
      b.row(i, sim.bodies().x[i].x(), sim.bodies().x[i].y(), int(sim.boundary().on_contour()[i]));
    polygrain::io::csv_writer c((dir / "contacts.csv").string(),
                                {"i", "j", "xc", "yc", "bix", "biy", "bjx", "bjy", "nx", "ny", "area", "length", "fn",
                                 "ft", "fn_elastic", "ft_elastic", "sliding"});
    for (auto const& r : sim.contacts()) {
      auto const& g = r.geometry;
      c.row(polygrain::contact::first_of(r.key), polygrain::contact::second_of(r.key), g.point.x(), g.point.y(),
            g.branch_i.x(), g.branch_i.y(), g.branch_j.x(), g.branch_j.y(), g.normal.x(), g.normal.y(), g.area,
            g.length, r.force.fn, r.force.ft, r.force.fn_elastic, r.force.ft_elastic, int(r.force.sliding));
    }
  }
}

inline grid_state load_state(polygrain::campaign::campaign_results<double>::state const& stored, grid_point const& pt) {
  auto const& dir = stored.folder;
  grid_state s;
  s.point = pt;
  if (!stored.failure.empty()) {
    s.failure = stored.failure;
    s.sigma11 = s.sigma22 = s.sigma12 = std::numeric_limits<double>::quiet_NaN();
    std::fprintf(stderr, "state grid: the preparation of %s failed, so it is not reached: %s\n", pt.name().c_str(),
                 stored.failure.c_str());
    return s;
  }
  auto const rows = read_numbers(dir / "state.csv");
  if (rows.size() != 1 || rows[0].size() != 9)
    throw polygrain::io_error("state grid: '" + (dir / "state.csv").string() +
                              "' is not a state written by this version (expected one row of 9 numbers); delete the "
                              "folder " +
                              dir.parent_path().string() + " to recompute the grid");
  auto const& st = rows[0];
  s.relaxed = st.at(2) != 0;
  s.preparation_time_ts = st.at(3);
  s.topology_changes = std::size_t(st.at(4));
  s.sigma11 = st.at(5);
  s.sigma22 = st.at(6);
  s.sigma12 = st.at(7);
  s.all_relaxed = st.at(8) != 0;
  for (auto const& b : read_numbers(dir / "bodies.csv")) {
    s.x.push_back(b.at(1));
    s.y.push_back(b.at(2));
    s.on_contour.push_back(b.at(3) != 0);
  }
  for (auto const& c : read_numbers(dir / "contacts.csv")) {
    polygrain::engine::contact_record<double> r;
    r.key = polygrain::contact::make_pair_key(std::uint32_t(c.at(0)), std::uint32_t(c.at(1)));
    auto& g = r.geometry;
    g.point = {c.at(2), c.at(3)};
    g.branch_i = {c.at(4), c.at(5)};
    g.branch_j = {c.at(6), c.at(7)};
    g.normal = {c.at(8), c.at(9)};
    g.tangent = polygrain::perp(g.normal);
    g.area = c.at(10);
    g.length = c.at(11);
    r.force.fn = c.at(12);
    r.force.ft = c.at(13);
    r.force.fn_elastic = c.at(14);
    r.force.ft_elastic = c.at(15);
    r.force.sliding = c.at(16) != 0;
    s.contacts.push_back(r);
  }
  s.probes = stored.probes;
  return s;
}

}  // namespace detail

/// The campaign store of a run: <out>/../campaign-<fidelity>-seed<seed> (…-L<N>-seed<seed> with a --lattice N other
/// than the preset's own side), shared by the figure examples that the reproduction runner writes side by side into
/// out/<name>, and by campaign_runner.
inline std::filesystem::path grid_cache(example_options const& opt) {
  example_options preset_side = opt;
  preset_side.lattice = 0;
  bool const other_side = opt.lattice > 0 && opt.lattice != make_lab_preset(preset_side).lattice;
  std::string const size = other_side ? "-L" + std::to_string(opt.lattice) : "";
  return opt.out.parent_path() / ("campaign-" + opt.fidelity + size + "-seed" + std::to_string(opt.seed));
}

/// Where seed k of an ensemble writes what a single run writes to `out`: <out>/../seeds/seed<k>/<out's name>, the
/// layout of `scripts/reproduce.sh --seeds N` (and so of `campaign_runner --seeds N`, which fills its stores).
inline std::filesystem::path ensemble_member_out(std::filesystem::path const& out, unsigned long long k) {
  return out.parent_path() / "seeds" / ("seed" + std::to_string(k)) / out.filename();
}

using grid_campaign = polygrain::campaign::campaign<polygrain::protocol::lab_simulation<double>>;

/// The preset's grid as a campaign: one state per point (probed points get Bardet probes in the preset's
/// directions), the preset's sample and parameters, record_state as the recorder. Its identity is the preset as JSON,
/// so that a store never mixes the results of two presets.
inline grid_campaign make_grid_campaign(lab_preset const& preset, std::vector<grid_point> const& points) {
  namespace protocol = polygrain::protocol;
  auto const thetas = protocol::probe_directions<double>(preset.directions);
  std::vector<polygrain::campaign::campaign_state<double>> states;
  for (auto const& pt : points)
    states.push_back(polygrain::campaign::state_at(pt.name(), pt.p, pt.q_over_p,
                                                   pt.probed ? thetas : std::vector<double>{}, preset.magnitude));
  std::ostringstream identity;
  identity << "polygrain examples state grid, lab_simulation<double, velocity_verlet>, ";
  {
    polygrain::io::json_writer j(identity);
    j.begin_object();
    preset.write(j);
    j.end_object();
  }
  auto const sample = std::make_shared<polygrain::geometry::sample<double> const>(preset.sample());
  auto const prm = preset.protocol;
  return grid_campaign(
      identity.str(), std::move(states), prm, [sample, prm] { return protocol::make_lab_simulation(*sample, prm); },
      detail::record_state<protocol::lab_simulation<double>>);
}

/// Every state of `points`: run (on opt.threads threads) whatever the store lacks, then read back.
inline std::vector<grid_state> load_or_run_grid(lab_preset const& preset, std::vector<grid_point> const& points,
                                                example_options const& opt) {
  auto const c = make_grid_campaign(preset, points);
  polygrain::campaign::campaign_store store(grid_cache(opt));
  polygrain::campaign::campaign_options o;
  o.threads = opt.threads;
  polygrain::campaign::run_campaign(c, store, o);
  auto const results = polygrain::campaign::read_results(c, store);
  std::vector<grid_state> out;
  for (std::size_t k = 0; k < points.size(); ++k) out.push_back(detail::load_state(results.states[k], points[k]));
  return out;
}

}  // namespace examples
